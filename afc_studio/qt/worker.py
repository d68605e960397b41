"""Simulation runs on the task runner, and their playback on the GUI thread.

:func:`simulation_task` runs a scenario on a task thread, yielding the engine's chunks and
returning the evaluated run. :class:`RunController` starts it on a
:class:`~afc_studio.qt.tasks.TaskRunner` and paces what the GUI sees: the engine is far faster
than anyone can watch (the 100 s example start-up takes ~30 ms), so a QTimer reveals the
received chunks at most ``EMIT_INTERVAL_S`` apart and no faster than the run's ``playback_s``:
the whole scenario is shown over at least that much wall time, and a run the engine needs
longer for is shown as fast as it is computed. Either way the user sees progress, live
curves and can cancel; a cancelled run keeps the samples shown.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
from PySide6.QtCore import QObject, QTimer, Signal

from afc_studio.engine.result import SimulationResult
from afc_studio.project.model import Project
from afc_studio.qt.tasks import TaskCancelled, TaskRunner, TaskState

if TYPE_CHECKING:
    from collections.abc import Iterator

    from afc_studio.evaluate.run import EvaluatedRun

EMIT_INTERVAL_S = 0.1  # 10 updates a second: smooth enough, and leaves the GUI thread idle
DEFAULT_PLAYBACK_S = 3.0
CATCH_UP = 1.5  # a tick reveals at most this many intervals' worth of the playback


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


def simulation_task(
    state: TaskState, project: Project, scenario: str, elements: int | None
) -> Iterator[dict[str, Any] | SimulationResult]:
    """Run ``scenario`` of ``project``: yields the run's meta (a dict) first, then each chunk
    the engine computes; returns ``(evaluated run, failure message or None)``, evaluated here
    and not on the GUI thread (a 2000-volume run takes a second or two: the fatigue count
    covers every volume).

    On :class:`TaskCancelled` the engine stops and the task ends with nothing: the controller
    keeps the samples it has shown."""
    # Imported here: NumPy's and Numba's start-up cost is paid by the first run, not at launch.
    from afc_studio.engine.simulation import Simulation, SolverError
    from afc_studio.evaluate.run import evaluate_run

    simulation = Simulation(project, scenario, elements)
    buffer = ResultBuffer(simulation.result().meta)  # cheap before the first chunk
    yield buffer.meta
    # Cancel is also looked at between kernel calls that store no sample (tiny steps).
    chunks = simulation.run(lambda: state.cancelled and simulation.cancel())
    failure: str | None = None
    try:
        for chunk in chunks:
            buffer.append(chunk)
            yield chunk
    except SolverError as exc:
        failure = str(exc)
    except TaskCancelled:
        simulation.cancel()
        chunks.close()
        raise
    if state.cancelled:
        raise TaskCancelled
    final = {
        "status": simulation.status,
        "message": simulation.message,
        "solve_wall_time_s": simulation.solve_wall_time_s,
    }
    kept = evaluate_run(buffer.result(**final), project) if len(buffer) or failure is None else None
    return kept, failure


def kept_task(
    state: TaskState, meta: dict[str, Any], chunks: list[SimulationResult], project: Project, message: str
) -> EvaluatedRun:
    """The samples shown of a cancelled run joined and evaluated, off the GUI thread."""
    from afc_studio.evaluate.run import evaluate_run

    buffer = ResultBuffer(meta)
    for chunk in chunks:
        buffer.append(chunk)
    return evaluate_run(buffer.result(status="cancelled", message=message), project)


@dataclass
class _Playback:
    """One run as the GUI shows it: chunks received, chunks revealed, and its pace."""

    run_id: int
    project: Project
    duration_s: float
    rate: float  # simulated seconds revealed per wall second (inf: as received)
    meta: dict[str, Any] = field(default_factory=dict)
    pending: list[SimulationResult] = field(default_factory=list)
    shown: list[SimulationResult] = field(default_factory=list)
    started: float | None = None  # wall clock of the first samples, s
    computed: tuple[EvaluatedRun | None, str | None] | None = None
    keeping: bool = False  # cancelled: the shown samples are being evaluated

    @property
    def shown_until(self) -> float:
        """Simulated time of the last sample revealed, s."""
        return float(self.shown[-1].time[-1]) if self.shown else 0.0


class RunController(QObject):
    """Runs simulations on a task runner and plays them back; starting one supersedes the one
    before, whose end is not news (a slow "cancelled" cannot land in the new run's plots).

    Signals: ``started(int)`` the run's id; ``chunk(SimulationResult)`` the next revealed
    samples; ``progress(float, float, float)`` fraction 0…1, simulated time s, estimated wall
    time left s (NaN while unknown); ``finished(EvaluatedRun)``;
    ``failed(str, EvaluatedRun | None)``; ``cancelled(EvaluatedRun | None)``. The runs hold
    the samples revealed, evaluated against the project the run was started with.
    """

    started = Signal(int)
    chunk = Signal(object)
    progress = Signal(float, float, float)
    finished = Signal(object)
    failed = Signal(str, object)
    cancelled = Signal(object)

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.runner = TaskRunner("simulation", self)
        self.runner.yielded.connect(self._on_yielded)
        self.runner.finished.connect(self._on_task_finished)
        self.runner.failed.connect(self._on_task_failed)
        self._run: _Playback | None = None
        self._timer = QTimer(self)
        self._timer.setInterval(round(1000 * EMIT_INTERVAL_S))
        self._timer.timeout.connect(self._reveal)

    @property
    def running(self) -> bool:
        return self._run is not None

    def start(
        self,
        project: Project,
        scenario: str,
        elements: int | None = None,
        playback_s: float = DEFAULT_PLAYBACK_S,
    ) -> int:
        """Run ``scenario`` of ``project``, shown over at least ``playback_s`` s; the run's id."""
        self._timer.stop()
        # An unknown scenario is reported by ``failed`` from the task, like any other bad input.
        duration = next((s.duration_s for s in project.scenarios if s.name == scenario), 0.0)
        rate = duration / playback_s if playback_s > 0 else math.inf
        run_id = self.runner.start(simulation_task, project, scenario, elements)
        self._run = _Playback(run_id, project, duration, rate)
        self.started.emit(run_id)
        return run_id

    def cancel(self) -> None:
        """Stop the run; ``cancelled`` follows with the samples shown, evaluated."""
        run = self._run
        if run is None or run.keeping:
            return
        self._timer.stop()
        if not run.shown:
            self.runner.cancel()
            self._run = None
            self.cancelled.emit(None)
            return
        run.keeping = True
        message = f"cancelled at {run.shown_until:.2f} s of {run.duration_s:g} s"
        self.runner.start(kept_task, run.meta, list(run.shown), run.project, message)

    def shutdown(self, timeout_ms: int = 5000) -> None:
        """Cancel everything and wait for the task threads (at window close)."""
        self._timer.stop()
        self._run = None
        self.runner.shutdown(timeout_ms)

    def _on_yielded(self, item: dict[str, Any] | SimulationResult) -> None:
        run = self._run
        if run is None or run.keeping:
            return
        if isinstance(item, dict):
            run.meta = item
            return
        run.pending.append(item)
        if run.started is None:
            # The pace clock starts with the first samples, not while the kernel loads.
            run.started = time.monotonic()
            self._timer.start()

    def _on_task_finished(self, value: Any) -> None:
        run = self._run
        if run is None:
            return
        if run.keeping:
            self._run = None
            self.cancelled.emit(value)
            return
        run.computed = value
        if run.started is None:  # no samples to show
            self._end(run)

    def _on_task_failed(self, message: str) -> None:
        if self._run is None:  # cancelled before any samples: its end was announced then
            return
        self._timer.stop()
        self._run = None
        self.failed.emit(message, None)

    def _reveal(self) -> None:
        """Hand the GUI the received samples the pace allows; end the run once all are shown."""
        run = self._run
        if run is None or run.started is None:
            return
        elapsed = time.monotonic() - run.started
        until = math.inf
        if 0 < run.rate < math.inf:
            # A late tick (the GUI thread was busy) catches up over the next ticks, not at once.
            until = min(elapsed, (run.shown_until / run.rate) + CATCH_UP * EMIT_INTERVAL_S) * run.rate
        released, run.pending = _release(run.pending, until)
        if released is not None:
            run.shown.append(released)
            self.chunk.emit(released)
            fraction = min(1.0, run.shown_until / run.duration_s) if run.duration_s else 1.0
            left = elapsed * (1.0 - fraction) / fraction if fraction > 0.02 else math.nan
            self.progress.emit(fraction, run.shown_until, left)
        if run.computed is not None and not run.pending:
            self._end(run)

    def _end(self, run: _Playback) -> None:
        self._timer.stop()
        self._run = None
        result, failure = run.computed or (None, None)
        if failure is not None:
            self.failed.emit(failure, result)
        else:
            self.progress.emit(1.0, run.shown_until, 0.0)
            self.finished.emit(result)
