"""The session: the open project document and what was done with it in this window.

The pages are views of a :class:`Session`; a language switch rebuilds the views and keeps the
session, so the document (with its undo history), the runs and the stage states stay as they
are. The logic is plain Python over the document's project (tests drive it without widgets);
the QObject only announces changes.

Stage states, each from its own inputs only: stage 1 is done when the design inputs (and the
user's choices in the selection) match those the catalog selection (or a reference conveyor)
was applied to (the *design baseline*), stage 2 when the simulated inputs match those of the
last finished run (the *run baseline*: the design studies, objectives and selection choices
are no inputs of a run), stage 3 when a run is evaluated and stage 2 is done. They are saved
in the project file (``Project.stage_states``) and restored when it is opened.
"""

from __future__ import annotations

import warnings
from datetime import datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, Signal

from afc_studio.project.consistency import DESIGN_OBJECTIVES
from afc_studio.project.model import KeptRun, Project
from afc_studio.qt.document import ProjectDocument
from afc_studio.qt.measured import MeasuredSeries
from afc_studio.qt.run_store import (
    NOT_SIMULATED,
    discard,
    inputs_hash,
    load_runs,
    old_sidecar_path,
    save_series,
    sidecar_path,
)
from afc_studio.qt.tasks import TaskRunner, TaskState
from afc_studio.qt.worker import RunController

if TYPE_CHECKING:
    from afc_studio.evaluate.run import EvaluatedRun

# English names are the keys; the views show them translated (context MainWindow).
NOT_STARTED, DONE, OUT_OF_DATE, RUNNING = (
    QT_TRANSLATE_NOOP("MainWindow", "not started"),
    QT_TRANSLATE_NOOP("MainWindow", "done"),
    QT_TRANSLATE_NOOP("MainWindow", "out of date"),
    QT_TRANSLATE_NOOP("MainWindow", "running…"),
)
DESIGN_INPUTS = ("conveyor", "material", "design")
# A baseline no project matches: the stage was saved out of date.
STALE: dict[str, Any] = {"stale": True}

Basis = dict[str, Any]


def design_basis(project: Project) -> Basis:
    """What stage 1's selection depends on: conveyor, material and design inputs, and the
    objectives stage 1 checks."""
    basis = {part: getattr(project, part).model_dump() for part in DESIGN_INPUTS}
    basis["objectives"] = {key: getattr(project.objectives, key) for key in DESIGN_OBJECTIVES}
    basis["selection_choices"] = dict(project.selection_choices)
    return basis


def run_basis(project: Project) -> Basis:
    """What a run depends on: every input but objectives, bookkeeping, the selection's choices
    and the design studies."""
    return project.model_dump(exclude=NOT_SIMULATED)


def stored_run_task(_state: TaskState, path: Path, project: Project) -> EvaluatedRun:
    """The result store ``path`` (a monitor recording or a stored run) checked against
    ``project`` and evaluated as a run named after its file, on the task's thread (an hour's
    fatigue count takes a while). Raises ValueError naming the file and what differs."""
    from afc_studio.evaluate.run import evaluate_run
    from afc_studio.evaluate.stored import open_stored_run, stored_run_name

    result = open_stored_run(path, project)
    return evaluate_run(result, project, label=stored_run_name(path, result.meta))


def _restored(state: str | None, basis: Basis) -> Basis | None:
    """A baseline from a saved stage state: done → the file's inputs, out of date → STALE."""
    return {DONE: basis, OUT_OF_DATE: STALE}.get(state or NOT_STARTED)


class Session(QObject):
    """A project document, the runs of this session and the stage baselines.

    Signals: ``runs_changed(str | None)`` a run was added (its scenario's name) or another run
    became current (None);
    ``states_changed()`` the stage states may have changed (after every document change, run
    start and run end);
    ``stored_failed(str)`` a result store asked for (:meth:`open_stored`) cannot be used: why.
    """

    runs_changed = Signal(object)
    states_changed = Signal()
    stored_failed = Signal(str)

    def __init__(self, project: Project, path: Path | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.document = ProjectDocument(project, path, self)
        self.controller = RunController(self)
        self.reports = TaskRunner("report", self)
        # Result stores opened as runs, evaluated off the GUI thread; connected here, not in
        # _link, as no view listens to the runner itself (release_views leaves it alone).
        self.opening = TaskRunner("stored run", self)
        self.opening.finished.connect(self.add_stored)
        self.opening.failed.connect(self.stored_failed.emit)
        self.measured = MeasuredSeries(self)  # a measured CSV overlaid on the plots
        self.runs: dict[str, EvaluatedRun] = {}
        self.current_name: str | None = None
        self.last_run: EvaluatedRun | None = None  # the run stage 2 showed last
        self.compared: set[str] = set()  # runs ticked for comparison in stage 3 (scenario names)
        self.design_basis: Basis | None = None
        self.run_basis: Basis | None = None
        # Per scenario name: where its run came from (hash, start time, status); runs saved
        # with the project without their time series are here and not in ``runs``.
        self.records: dict[str, KeptRun] = {}
        self._starting: KeptRun | None = None
        self._scenario_names = [sc.name for sc in project.scenarios]
        self.keep_series = False  # save the runs' time series in the sidecar file
        self._held: list[Any] = []  # every result the session received, until freed
        self.load_problem: str | None = None  # why the sidecar of the file opened was not read
        self._restore_stages(project)
        self._restore_runs(project, path)
        self._link()

    def _link(self) -> None:
        """The session's own handlers: runs end into the session, changes move the states."""
        self.document.changed.connect(self._on_document_changed)
        self.controller.started.connect(self._on_run_started)
        self.controller.finished.connect(self.add_run)
        self.controller.cancelled.connect(self.add_run)
        self.controller.failed.connect(self._on_run_failed)

    def release_views(self) -> None:
        """Disconnect every view from the signals of the session, its document and its run
        controller (the views are about to be rebuilt, e.g. in another language); the
        session's own handlers are connected again."""
        document, controller = self.document, self.controller
        for signal in (
            document.changed,
            document.dirty_changed,
            document.file_changed,
            document.validity_changed,
            controller.started,
            controller.chunk,
            controller.progress,
            controller.finished,
            controller.failed,
            controller.cancelled,
            self.runs_changed,
            self.states_changed,
            self.stored_failed,
            self.measured.changed,
        ):
            with warnings.catch_warnings():  # a signal no view listened to has nothing to drop
                warnings.simplefilter("ignore", RuntimeWarning)
                signal.disconnect()
        document.clear_invalid()  # the editors holding them go with the views
        self._link()

    def _on_document_changed(self, _path: object) -> None:
        self._follow_renames()
        self.states_changed.emit()

    def _follow_renames(self) -> None:
        """A scenario renamed (or a rename undone) takes its run along: one name replaced by
        another in the same place of the scenario list."""
        names = [sc.name for sc in self.document.project.scenarios]
        before, self._scenario_names = self._scenario_names, names
        if len(before) != len(names):
            return
        changed = [(a, b) for a, b in zip(before, names, strict=True) if a != b]
        if len(changed) != 1:
            return
        old, new = changed[0]
        moved = False
        for table in (self.runs, self.records):
            if old in table and new not in table:
                table[new] = table.pop(old)  # type: ignore[assignment]
                moved = True
        if old in self.compared:
            self.compared = (self.compared - {old}) | {new}
        if self.current_name == old:
            self.current_name = new
        if moved:
            self.runs_changed.emit(None)

    def _on_run_started(self, _run_id: int) -> None:
        self.states_changed.emit()

    def _on_run_failed(self, _message: str, run: EvaluatedRun | None) -> None:
        self.add_run(run)

    # -- runs ----------------------------------------------------------------------------
    @property
    def current_run(self) -> EvaluatedRun | None:
        """The run evaluated in stage 3, if any."""
        return self.runs.get(self.current_name) if self.current_name else None

    def add_run(self, run: EvaluatedRun | None) -> None:
        """A run ended (finished, cancelled or failed): the last one shown, and, with samples,
        the session's run of its scenario and the current run. The run it replaces is freed
        (its store closed, and deleted when the session's own)."""
        if run is not None:
            self._held.append(run.result)
            self.last_run = run
        if run is not None and len(run.result):
            if run.result.meta.get("status") == "finished":
                self.run_basis = run_basis(self.document.project)
            self._keep(run, self._record(run))
        self.states_changed.emit()

    def open_stored(self, path: Path) -> None:
        """Open the result store ``path`` (the file the user chose) as a run: checked and
        evaluated off the GUI thread, then :meth:`add_stored`, or ``stored_failed``."""
        self.opening.start(stored_run_task, Path(path), self.document.project)

    def add_stored(self, run: EvaluatedRun) -> None:
        """A result store opened as a run (a monitor recording, a stored run): the session's
        run of its name and the current run, compared and saved like the others. It is no run
        of stage 2 (not its last run, no run baseline: it simulated nothing of this session).
        The project's runs are saved with their time series from now on, or the recording
        would be back as a summary only, its file being elsewhere."""
        from afc_studio.evaluate.stored import is_recording

        self._held.append(run.result)
        meta = run.result.meta
        recording = meta.get("recording") if is_recording(meta) else None
        started = str(recording.get("start", "")) if isinstance(recording, dict) else ""
        status = meta.get("status", "finished")
        self._keep(run, KeptRun(
            scenario=run.scenario, started=started,
            status=status if status in ("finished", "cancelled", "failed") else "finished"))
        self.keep_series = True
        self.states_changed.emit()

    def _keep(self, run: EvaluatedRun, record: KeptRun) -> None:
        """``run`` the session's run of its name (replacing and freeing an earlier one), with
        ``record``, current and compared."""
        self.runs.pop(run.scenario, None)  # the newest run last
        self.runs[run.scenario] = run
        self.records.pop(run.scenario, None)
        self.records[run.scenario] = record
        self.current_name = run.scenario
        self.compared.add(run.scenario)  # a new run is compared with those before
        self._release_unused()
        self.runs_changed.emit(run.scenario)

    def _release_unused(self, keep_none: bool = False) -> None:
        """Free the results no run of the session (nor stage 2's last run) holds any more."""
        held = [] if keep_none else [r.result for r in (*self.runs.values(), self.last_run) if r is not None]
        for result in list(self._held):
            if not any(result is h for h in held):
                self._held.remove(result)
                discard(result)

    def start_run(self, scenario: str, playback_s: float) -> None:
        """Run ``scenario`` of the document's project, noting what it simulates."""
        project = self.document.project
        self._starting = KeptRun(
            scenario=scenario,
            started=datetime.now().isoformat(timespec="seconds"),
            inputs_sha256=inputs_hash(project, scenario),
        )
        self.controller.start(project, scenario, None, playback_s)

    def _record(self, run: EvaluatedRun) -> KeptRun:
        """The record of a run that ended: its origin (noted at its start) and status."""
        origin = self._starting
        if origin is None or origin.scenario != run.scenario:
            origin = KeptRun(scenario=run.scenario, inputs_sha256=inputs_hash(self.document.project,
                                                                              run.scenario))
        status = run.result.meta.get("status", "finished")
        return origin.model_copy(update={
            "status": status if status in ("finished", "cancelled", "failed") else "failed"})

    def is_stale(self, scenario: str) -> bool:
        """True when the design or the scenario changed since ``scenario``'s run."""
        record = self.records.get(scenario)
        if record is None:
            return False
        return record.inputs_sha256 != inputs_hash(self.document.project, scenario)

    def saved_summaries(self) -> dict[str, dict[str, Any]]:
        """Summaries of the runs reopened without their time series (scenario → summary)."""
        return {name: r.summary for name, r in self.records.items()
                if name not in self.runs and r.summary is not None}

    def reevaluate(self, run: EvaluatedRun) -> EvaluatedRun:
        """``run`` checked against the document's current objectives and kept in its place
        (its summary, the costly fatigue count, is reused)."""
        run = run.reevaluated(self.document.project)
        if run.scenario in self.runs:
            self.runs[run.scenario] = run
        if self.last_run is not None and self.last_run.result is run.result:
            self.last_run = run
        return run

    def choose(self, name: str | None) -> None:
        """Make the session's run of scenario ``name`` current (None or unknown: none)."""
        name = name if name in self.runs else None
        if name != self.current_name:
            self.current_name = name
            self.runs_changed.emit(None)
            self.states_changed.emit()

    def clear_runs(self) -> None:
        """Forget every run, freeing their stores (a project closed, another opened)."""
        self._release_unused(keep_none=True)
        self.runs.clear()
        self.records.clear()
        self.compared.clear()
        self.current_name = None
        self.last_run = None
        self.runs_changed.emit(None)

    # -- stages --------------------------------------------------------------------------
    def design_applied(self) -> None:
        """The catalog selection is in the project: stage 1 is done for these inputs."""
        self.design_basis = design_basis(self.document.project)
        self.states_changed.emit()

    def stage_states(self) -> list[str]:
        """State of each stage: not started, done, out of date after an upstream edit, or
        (stage 2) running."""
        return self._states(running=self.controller.running)

    def saved_states(self) -> tuple[str, str, str]:
        """The stage states to write into the file: a running stage as it was before the run."""
        first, second, third = self._states(running=False)
        return first, second, third

    def _states(self, running: bool) -> list[str]:
        project = self.document.project
        if self.design_basis is None:
            first = NOT_STARTED
        else:
            first = DONE if design_basis(project) == self.design_basis else OUT_OF_DATE
        if running:
            second = RUNNING
        elif self.run_basis is None:
            second = NOT_STARTED
        elif run_basis(project) == self.run_basis:
            second = DONE
        else:
            second = OUT_OF_DATE
        third = NOT_STARTED if self.current_run is None else (DONE if second == DONE else OUT_OF_DATE)
        return [first, second, third]

    def project_to_save(self) -> Project:
        """The document's project with the stage states and its runs' records and summaries,
        as it is written to a file."""
        return self.document.project.model_copy(
            update={"stage_states": self.saved_states(), "kept_runs": self._kept_runs()}
        )

    def _kept_runs(self) -> list[KeptRun]:
        from afc_studio.evaluate.summary import finite_or_none

        kept = []
        for name, record in self.records.items():
            run = self.runs.get(name)
            summary = record.summary
            if run is not None and run.summary is not None:
                summary = finite_or_none(run.summary.to_json())
            kept.append(record.model_copy(update={
                "summary": summary, "series": bool(self.keep_series and run is not None)}))
        return kept

    def save_series(self, project_path: Path) -> None:
        """Write the runs' time series beside ``project_path`` when asked to (else remove a
        sidecar left from before, which would no longer match; an older NumPy sidecar goes
        either way). Raises OSError."""
        target = sidecar_path(project_path)
        if self.keep_series and self.runs:
            save_series(target, {name: run.result for name, run in self.runs.items()})
        else:
            target.unlink(missing_ok=True)
        old_sidecar_path(project_path).unlink(missing_ok=True)

    def load(self, project: Project, path: Path | None) -> None:
        """Start over on ``project`` (opened, new or recovered): the stages as the file saved
        them, or stage 1 done when it saved none (its design is the file's); its kept runs."""
        self.clear_runs()
        self._restore_stages(project)
        self._scenario_names = [sc.name for sc in project.scenarios]
        self._restore_runs(project, path)
        self.document.load(project, path)
        if self.runs or self.records:
            self.runs_changed.emit(None)

    def _restore_runs(self, project: Project, path: Path | None) -> None:
        """The file's kept runs: records and summaries; with the sidecar's time series, whole
        evaluated runs (the last one is stage 2's last run)."""
        from afc_studio.evaluate.run import evaluate_run

        self.load_problem = None
        self.records = {r.scenario: r for r in project.kept_runs}
        if path is None or not any(r.series for r in project.kept_runs):
            return
        try:
            series = load_runs(path)
        except ValueError as exc:
            self.load_problem = str(exc)
            return
        for name, record in self.records.items():
            if record.series and name in series:
                try:  # reads the run through: a damaged chunk is reported here, not later
                    # Named as it was kept: a store opened as a run is no scenario's.
                    run = evaluate_run(series[name], project, label=name)
                except ValueError as exc:  # StoreError: the run and signal named
                    self.load_problem = str(exc)
                    continue
                series.pop(name)
                self._held.append(run.result)
                self.runs[name] = run
                self.last_run = run
                self.current_name = name
                self.compared.add(name)
        for unused in series.values():
            discard(unused)
        self.keep_series = bool(self.runs)

    def _restore_stages(self, project: Project) -> None:
        saved = project.stage_states or (DONE, NOT_STARTED, NOT_STARTED)
        self.design_basis = _restored(saved[0], design_basis(project))
        self.run_basis = _restored(saved[1], run_basis(project))

    def shutdown(self) -> None:
        """Stop every task and wait for its thread (at window close); free every run's store."""
        self.controller.shutdown()
        self.reports.shutdown()
        self.opening.shutdown()
        self.close_runs()

    def close_runs(self) -> None:
        """Free every run's store (the window closes): closed, and deleted when the session's own."""
        self._release_unused(keep_none=True)
