"""The one worker abstraction: a QObject on a QThread that runs a simulation and streams it.

The worker paces what it hands to the GUI. The engine is far faster than anyone can watch
(the 100 s example start-up takes ~30 ms), so the worker releases the computed samples at most
``EMIT_INTERVAL_S`` apart and no faster than the run's ``playback_s``: the whole scenario is
shown over at least that much wall time, and a run the engine needs longer for is shown as
fast as it is computed. Either way the user sees progress, live curves and can cancel.

Signals (all queued to the GUI thread):
``chunk(SimulationResult)`` the next released samples; ``progress(float, float, float)``
fraction 0…1, simulated time s, estimated wall time left s (NaN while unknown);
``finished(EvaluatedRun)``; ``failed(str, EvaluatedRun | None)``;
``cancelled(EvaluatedRun | None)``. The runs hold the samples released so far, evaluated
against the project the run was started with.
"""

from __future__ import annotations

import math
import threading
import time
import traceback
from typing import TYPE_CHECKING, Any

import numpy as np
from PySide6.QtCore import QObject, QThread, Signal, Slot

from afc_studio.engine.result import SimulationResult
from afc_studio.project.model import Project

if TYPE_CHECKING:
    from afc_studio.engine.simulation import Simulation
    from afc_studio.evaluate.run import EvaluatedRun

EMIT_INTERVAL_S = 0.1  # 10 updates a second: smooth enough, and leaves the GUI thread idle
DEFAULT_PLAYBACK_S = 3.0


class ResultBuffer:
    """Chunks of one run joined into growing arrays (amortised O(1) appends)."""

    def __init__(self, meta: dict[str, Any]) -> None:
        self.meta = dict(meta)
        self._time = np.zeros(0)
        self._signals: dict[str, np.ndarray] = {}
        self._units: dict[str, str] = {}
        self._descriptions: dict[str, str] = {}
        self._length = 0

    def __len__(self) -> int:
        return self._length

    @property
    def end_time(self) -> float:
        """Simulated time of the last sample, s (0 when empty)."""
        return float(self._time[self._length - 1]) if self._length else 0.0

    def append(self, chunk: SimulationResult) -> None:
        rows = len(chunk)
        if rows == 0:
            return
        if not self._signals:
            self._units, self._descriptions = dict(chunk.units), dict(chunk.descriptions)
        needed = self._length + rows
        if needed > self._time.shape[0]:
            capacity = max(needed, 2 * self._time.shape[0], 1024)
            self._time = _grow(self._time, capacity, self._length)
            for name, data in chunk.signals.items():
                old = self._signals.get(name)
                self._signals[name] = (
                    np.zeros((capacity, *data.shape[1:]))
                    if old is None
                    else _grow(old, capacity, self._length)
                )
        self._time[self._length : needed] = chunk.time
        for name, data in chunk.signals.items():
            self._signals[name][self._length : needed] = data
        self._length = needed

    def result(self, **meta: Any) -> SimulationResult:
        """A copy of the samples so far, ``meta`` updated with the given keys."""
        n = self._length
        info = {**self.meta, **meta, "simulated_time_s": self.end_time}
        return SimulationResult(
            self._time[:n].copy(),
            {k: v[:n].copy() for k, v in self._signals.items()},
            dict(self._units),
            dict(self._descriptions),
            info,
        )


def _grow(array: np.ndarray, capacity: int, used: int) -> np.ndarray:
    bigger = np.zeros((capacity, *array.shape[1:]))
    bigger[:used] = array[:used]
    return bigger


def _split(chunk: SimulationResult, until_s: float) -> tuple[SimulationResult, SimulationResult]:
    """(samples with t ≤ until_s, the rest)."""
    cut = int(np.searchsorted(chunk.time, until_s + 1e-12, side="right"))

    def part(rows: slice) -> SimulationResult:
        return SimulationResult(
            chunk.time[rows], {k: v[rows] for k, v in chunk.signals.items()}, chunk.units, chunk.descriptions
        )

    return part(slice(0, cut)), part(slice(cut, None))


def _join(parts: list[SimulationResult]) -> SimulationResult:
    if len(parts) == 1:
        return parts[0]
    first = parts[0]
    return SimulationResult(
        np.concatenate([p.time for p in parts]),
        {k: np.concatenate([p.signals[k] for p in parts]) for k in first.signals},
        first.units,
        first.descriptions,
    )


class SimulationWorker(QObject):
    """Runs one scenario on its thread and streams it out as signals; not reusable.

    The compiled kernel releases the GIL while it integrates, so the GUI thread keeps running
    Python while this thread waits for the next chunk.
    """

    chunk = Signal(int, object)
    progress = Signal(int, float, float, float)
    finished = Signal(int, object)
    failed = Signal(int, str, object)
    cancelled = Signal(int, object)

    def __init__(
        self,
        run_id: int,
        project: Project,
        scenario: str,
        elements: int | None = None,
        playback_s: float = DEFAULT_PLAYBACK_S,
    ) -> None:
        super().__init__()
        self.run_id = run_id
        self._project = project
        self._scenario = scenario
        self._elements = elements
        self._playback_s = max(0.0, playback_s)
        self._stop = threading.Event()
        # An unknown scenario is reported by ``failed`` from the run, like any other bad input.
        self.duration_s = next((s.duration_s for s in project.scenarios if s.name == scenario), 0.0)

    def cancel(self) -> None:
        """Stop soon (safe from any thread); ``cancelled`` follows with what was shown."""
        self._stop.set()

    @Slot()
    def run(self) -> None:
        # Imported here: NumPy's and Numba's start-up cost is paid by the first run, not at launch.
        from afc_studio.engine.simulation import Simulation

        try:
            simulation = Simulation(self._project, self._scenario, self._elements)
        except (KeyError, ValueError) as exc:
            self.failed.emit(self.run_id, str(exc).strip("'\""), None)
            return
        try:
            self._relay(simulation)
        except Exception:  # an engine bug must not leave the GUI waiting forever
            self.failed.emit(self.run_id, traceback.format_exc(limit=6), None)

    def _relay(self, simulation: Simulation) -> None:
        from afc_studio.engine.simulation import SolverError

        buffer = ResultBuffer(simulation.result().meta)  # cheap before the first chunk
        chunks = simulation.run()
        pending: list[SimulationResult] = []
        failure: Exception | None = None
        computing = True
        started = last_emit = time.monotonic()
        rate = self.duration_s / self._playback_s if self._playback_s > 0 else math.inf
        while True:
            if self._stop.is_set():
                simulation.cancel()
                chunks.close()
                kept = None
                if len(buffer):
                    kept = self._evaluated(
                        buffer.result(
                            status="cancelled",
                            message=f"cancelled at {buffer.end_time:.2f} s of {self.duration_s:g} s",
                        )
                    )
                self.cancelled.emit(self.run_id, kept)
                return
            now = time.monotonic()
            due = last_emit + EMIT_INTERVAL_S
            short = not pending or (now < due and pending[-1].time[-1] < (due - started) * rate)
            if computing and short:
                try:
                    chunk = next(chunks)
                except StopIteration:
                    computing = False
                except SolverError as exc:
                    computing, failure = False, exc
                else:
                    if not len(buffer) and not pending:
                        # The pace clock starts with the first samples, not while the kernel loads.
                        started = last_emit = time.monotonic()
                    pending.append(chunk)
                continue
            if now < due:
                self._stop.wait(due - now)
                continue
            last_emit = now
            if pending:
                released, pending = _release(pending, (now - started) * rate)
                if released is not None:
                    buffer.append(released)
                    self.chunk.emit(self.run_id, released)
                    self._report(buffer, now - started)
            if not computing and not pending:
                final = {
                    "status": simulation.status,
                    "message": simulation.message,
                    "solve_wall_time_s": simulation.solve_wall_time_s,
                }
                if failure is not None:
                    kept = self._evaluated(buffer.result(**final)) if len(buffer) else None
                    self.failed.emit(self.run_id, str(failure), kept)
                else:
                    self.progress.emit(self.run_id, 1.0, buffer.end_time, 0.0)
                    self.finished.emit(self.run_id, self._evaluated(buffer.result(**final)))
                return

    def _evaluated(self, result: SimulationResult) -> EvaluatedRun:
        """The run's summary, stage-3 checks and load spectrum, computed here and not on the GUI
        thread (a 2000-volume run takes a second or two: the fatigue count covers every volume)."""
        from afc_studio.evaluate.run import evaluate_run

        return evaluate_run(result, self._project)

    def _report(self, buffer: ResultBuffer, elapsed_s: float) -> None:
        fraction = min(1.0, buffer.end_time / self.duration_s) if self.duration_s else 1.0
        left = elapsed_s * (1.0 - fraction) / fraction if fraction > 0.02 else math.nan
        self.progress.emit(self.run_id, fraction, buffer.end_time, left)


def _release(
    pending: list[SimulationResult], until_s: float
) -> tuple[SimulationResult | None, list[SimulationResult]]:
    """The pending samples up to ``until_s`` joined into one chunk, and what is left."""
    out: list[SimulationResult] = []
    rest: list[SimulationResult] = []
    for index, chunk in enumerate(pending):
        if chunk.time[-1] <= until_s:
            out.append(chunk)
            continue
        head, tail = _split(chunk, until_s)
        if len(head):
            out.append(head)
        rest = [tail, *pending[index + 1 :]]
        break
    return (_join(out) if out else None), rest


class RunController(QObject):
    """Starts runs on their own QThread; starting one cancels the one before.

    Re-emits the current worker's signals and drops those of superseded runs, so a slow
    "cancelled" of an old run cannot land in the new run's plots.
    """

    started = Signal(int)
    chunk = Signal(object)
    progress = Signal(float, float, float)
    finished = Signal(object)
    failed = Signal(str, object)
    cancelled = Signal(object)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._next_id = 0
        self._current: SimulationWorker | None = None
        self._threads: dict[int, tuple[QThread, SimulationWorker]] = {}

    @property
    def running(self) -> bool:
        return self._current is not None

    def start(
        self,
        project: Project,
        scenario: str,
        elements: int | None = None,
        playback_s: float = DEFAULT_PLAYBACK_S,
    ) -> int:
        """Run ``scenario`` of ``project``; returns the run's id."""
        self.cancel()
        self._next_id += 1
        run_id = self._next_id
        worker = SimulationWorker(run_id, project, scenario, elements, playback_s)
        thread = QThread()
        thread.setObjectName(f"simulation-{run_id}")
        worker.moveToThread(thread)
        thread.started.connect(worker.run)
        worker.chunk.connect(self._on_chunk)
        worker.progress.connect(self._on_progress)
        worker.finished.connect(self._on_finished)
        worker.failed.connect(self._on_failed)
        worker.cancelled.connect(self._on_cancelled)
        self._threads[run_id] = (thread, worker)
        self._current = worker
        thread.start()
        self.started.emit(run_id)
        return run_id

    def cancel(self) -> None:
        """Ask the current run to stop; its ``cancelled`` signal follows."""
        if self._current is not None:
            self._current.cancel()

    def shutdown(self, timeout_ms: int = 5000) -> None:
        """Cancel everything and wait for the threads (at window close)."""
        for thread, worker in list(self._threads.values()):
            worker.cancel()
            thread.quit()
            thread.wait(timeout_ms)
        self._threads.clear()
        self._current = None

    def _is_current(self, run_id: int) -> bool:
        return self._current is not None and self._current.run_id == run_id

    @Slot(int, object)
    def _on_chunk(self, run_id: int, chunk: SimulationResult) -> None:
        if self._is_current(run_id):
            self.chunk.emit(chunk)

    @Slot(int, float, float, float)
    def _on_progress(self, run_id: int, fraction: float, simulated_s: float, left_s: float) -> None:
        if self._is_current(run_id):
            self.progress.emit(fraction, simulated_s, left_s)

    @Slot(int, object)
    def _on_finished(self, run_id: int, run: EvaluatedRun) -> None:
        if self._end(run_id):
            self.finished.emit(run)

    @Slot(int, str, object)
    def _on_failed(self, run_id: int, message: str, run: EvaluatedRun | None) -> None:
        if self._end(run_id):
            self.failed.emit(message, run)

    @Slot(int, object)
    def _on_cancelled(self, run_id: int, run: EvaluatedRun | None) -> None:
        if self._end(run_id):
            self.cancelled.emit(run)

    def _end(self, run_id: int) -> bool:
        """Retire the run's thread; whether it was the current run (whose end is news)."""
        is_current = self._is_current(run_id)
        if is_current:
            self._current = None
        thread, _worker = self._threads.pop(run_id, (None, None))
        if thread is not None:
            thread.quit()
            thread.wait()
        return is_current


class ReportWorker(QObject):
    """Writes one report on its own QThread (figures take seconds), forwarding
    ``write_report``'s progress calls as signals queued to the GUI thread.

    Signals: ``progress(float, str)`` fraction 0…1 and the step; ``finished(str)`` the path;
    ``failed(str)`` what went wrong. Not reusable."""

    progress = Signal(float, str)
    finished = Signal(str)
    failed = Signal(str)

    def __init__(
        self, project: Project, results: dict[str, SimulationResult], path: str
    ) -> None:
        super().__init__()
        self._project, self._results, self.path = project, dict(results), path

    @Slot()
    def run(self) -> None:
        from afc_studio.report import write_report

        try:
            write_report(self._project, self._results, self.path, self.progress.emit)
        except (OSError, ValueError) as exc:
            self.failed.emit(str(exc))
        except Exception:  # a bug in the report must reach the user, not end the thread silently
            self.failed.emit(traceback.format_exc(limit=6))
        else:
            self.finished.emit(self.path)
