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
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from PySide6.QtCore import QObject, QTimer, Signal

from afc_studio.engine.result import SimulationResult
from afc_studio.project.model import Project
from afc_studio.qt.run_store import new_store_path
from afc_studio.qt.tasks import TaskCancelled, TaskRunner, TaskState

if TYPE_CHECKING:
    from collections.abc import Generator, Iterator

    from afc_studio.evaluate.run import EvaluatedRun

EMIT_INTERVAL_S = 0.1  # 10 updates a second: smooth enough, and leaves the GUI thread idle
DEFAULT_PLAYBACK_S = 3.0
CATCH_UP = 1.5  # a tick reveals at most this many intervals' worth of the playback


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


@dataclass(frozen=True)
class StoreHandoff:
    """A GUI run's store: its file, ``closed`` once complete (set however the run ends),
    ``keep``, set by a cancel that keeps the samples shown (else a cancelled run's store is
    deleted), and ``superseded`` by a newer run: whichever of the task and the controller
    sees the other's flag deletes the store (a superseded run leaves no file)."""

    path: Path
    closed: threading.Event = field(default_factory=threading.Event)
    keep: threading.Event = field(default_factory=threading.Event)
    superseded: threading.Event = field(default_factory=threading.Event)

    def supersede(self, result: EvaluatedRun | None = None) -> None:
        """A newer run replaces this one: its store goes, now if the run has ended."""
        self.superseded.set()
        if self.closed.is_set():
            if result is not None:
                result.result.close()
            self.path.unlink(missing_ok=True)


def simulation_task(
    state: TaskState, project: Project, scenario: str, elements: int | None, store: StoreHandoff
) -> Iterator[dict[str, Any] | SimulationResult]:
    """Run ``scenario`` of ``project`` streamed to the result store ``store``: yields the
    run's meta (a dict) first, then each chunk the engine computes; returns ``(evaluated
    run, failure message or None)``. The summary is computed online while the run streams
    (a 2000-volume run's fatigue count covers every volume), so nothing but the store holds
    the history.

    On :class:`TaskCancelled` the engine stops, the store is closed as a cancelled run (or
    deleted) and the task ends with nothing: the controller keeps the samples it has shown."""
    try:
        outcome = yield from _stream(state, project, scenario, elements, store.path)
    except TaskCancelled:
        if not store.keep.is_set():
            store.path.unlink(missing_ok=True)
        raise
    finally:
        store.closed.set()
    if store.superseded.is_set():  # nobody will show this run
        if outcome[0] is not None:
            outcome[0].result.close()
        store.path.unlink(missing_ok=True)
    return outcome


def _stream(
    state: TaskState, project: Project, scenario: str, elements: int | None, store: Path
) -> Generator[dict[str, Any] | SimulationResult, None, tuple[EvaluatedRun | None, str | None]]:
    # Imported here: NumPy's and Numba's start-up cost is paid by the first run, not at launch.
    from afc_studio.engine.simulation import Simulation, SolverError
    from afc_studio.evaluate.online import OnlineSummary
    from afc_studio.evaluate.run import evaluate_run

    simulation = Simulation(project, scenario, elements, store=store)
    yield simulation.meta
    online = OnlineSummary(simulation.meta)
    # Cancel is also looked at between kernel calls that store no sample (tiny steps).
    chunks = simulation.run(lambda: state.cancelled and simulation.cancel())
    failure: str | None = None
    try:
        for chunk in chunks:
            online.add(chunk)
            yield chunk
        if state.cancelled:
            raise TaskCancelled
    except SolverError as exc:
        failure = str(exc)
    except TaskCancelled:
        simulation.cancel()
        chunks.close()
        simulation.interrupted("cancelled")
        simulation.result()  # the store is complete, as a cancelled run
        raise
    result = simulation.result()
    if not len(result):
        return (evaluate_run(result, project) if failure is None else None), failure
    computed = online.summary(result.meta, lambda j: result.element_blocks("tension", j + 1))
    return evaluate_run(result, project, computed), failure


def kept_task(
    state: TaskState, store: StoreHandoff, until_s: float, project: Project, message: str
) -> EvaluatedRun:
    """The samples shown of a cancelled run (up to ``until_s``) read from its store, once the
    cancelled run has closed it, and evaluated, off the GUI thread."""
    from afc_studio.engine.store import open_store
    from afc_studio.evaluate.run import evaluate_run

    while not store.closed.is_set():
        state.wait(0.02)
    stored = open_store(store.path)
    shown = stored.between(-math.inf, until_s)
    shown.meta = {**stored.meta, "status": "cancelled", "message": message, "simulated_time_s": until_s}
    return evaluate_run(shown, project)


@dataclass
class _Playback:
    """One run as the GUI shows it: chunks received, chunks revealed, and its pace."""

    run_id: int
    project: Project
    duration_s: float
    rate: float  # simulated seconds revealed per wall second (inf: as received)
    store: StoreHandoff
    meta: dict[str, Any] = field(default_factory=dict)
    pending: list[SimulationResult] = field(default_factory=list)
    shown_until: float = 0.0  # simulated time of the last sample revealed, s
    shown: bool = False  # some samples were revealed
    started: float | None = None  # wall clock of the first samples, s
    computed: tuple[EvaluatedRun | None, str | None] | None = None
    keeping: bool = False  # cancelled: the shown samples are being evaluated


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
        if self._run is not None and not self._run.keeping:
            self._run.store.supersede(self._run.computed[0] if self._run.computed else None)
        # An unknown scenario is reported by ``failed`` from the task, like any other bad input.
        duration = next((s.duration_s for s in project.scenarios if s.name == scenario), 0.0)
        rate = duration / playback_s if playback_s > 0 else math.inf
        store = StoreHandoff(new_store_path())
        run_id = self.runner.start(simulation_task, project, scenario, elements, store)
        self._run = _Playback(run_id, project, duration, rate, store)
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
        run.store.keep.set()
        message = f"cancelled at {run.shown_until:.2f} s of {run.duration_s:g} s"
        self.runner.start(kept_task, run.store, run.shown_until, run.project, message)

    def shutdown(self, timeout_ms: int = 5000) -> None:
        """Cancel everything and wait for the task threads (at window close); the store of
        a run not yet handed out is deleted."""
        self._timer.stop()
        run, self._run = self._run, None
        self.runner.shutdown(timeout_ms)
        if run is not None:
            run.store.supersede(run.computed[0] if run.computed else None)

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
            run.shown, run.shown_until = True, float(released.time[-1])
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
