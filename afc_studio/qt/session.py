"""The session: the open project document and what was done with it in this window.

The pages are views of a :class:`Session`; a language switch rebuilds the views and keeps the
session, so the document (with its undo history), the runs and the stage states stay as they
are. The logic is plain Python over the document's project (tests drive it without widgets);
the QObject only announces changes.

Stage states: stage 1 is done when the design inputs match those the catalog selection was
applied to (the *design baseline*), stage 2 when the simulated inputs match those of the last
finished run (the *run baseline*) and stage 1 is not out of date, stage 3 when a run is
evaluated and stage 2 is done. They are saved in the project file (``Project.stage_states``)
and restored when it is opened.
"""

from __future__ import annotations

import warnings
from pathlib import Path
from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QObject, Signal

from afc_studio.project.consistency import DESIGN_OBJECTIVES
from afc_studio.project.model import Project
from afc_studio.qt.document import ProjectDocument
from afc_studio.qt.measured import MeasuredSeries
from afc_studio.qt.tasks import TaskRunner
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
# What a run depends on: everything but the evaluation's objectives and bookkeeping.
NOT_SIMULATED = {"objectives", "compared_runs", "name", "notes", "stage_states"}
DESIGN_INPUTS = ("conveyor", "material", "design")
# A baseline no project matches: the stage was saved out of date.
STALE: dict[str, Any] = {"stale": True}

Basis = dict[str, Any]


def design_basis(project: Project) -> Basis:
    """What stage 1's selection depends on: conveyor, material and design inputs, and the
    objectives stage 1 checks."""
    basis = {part: getattr(project, part).model_dump() for part in DESIGN_INPUTS}
    basis["objectives"] = {key: getattr(project.objectives, key) for key in DESIGN_OBJECTIVES}
    return basis


def run_basis(project: Project) -> Basis:
    """What a run depends on: every input but objectives and bookkeeping."""
    return project.model_dump(exclude=NOT_SIMULATED)


def _restored(state: str | None, basis: Basis) -> Basis | None:
    """A baseline from a saved stage state: done → the file's inputs, out of date → STALE."""
    return {DONE: basis, OUT_OF_DATE: STALE}.get(state or NOT_STARTED)


class Session(QObject):
    """A project document, the runs of this session and the stage baselines.

    Signals: ``runs_changed(str | None)`` a run was added (its scenario's name) or another run
    became current (None);
    ``states_changed()`` the stage states may have changed (after every document change, run
    start and run end).
    """

    runs_changed = Signal(object)
    states_changed = Signal()

    def __init__(self, project: Project, path: Path | None = None, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.document = ProjectDocument(project, path, self)
        self.controller = RunController(self)
        self.reports = TaskRunner("report", self)
        self.measured = MeasuredSeries(self)  # a measured CSV overlaid on the plots
        self.runs: dict[str, EvaluatedRun] = {}
        self.current_name: str | None = None
        self.last_run: EvaluatedRun | None = None  # the run stage 2 showed last
        self.compared: set[str] = set()  # runs ticked for comparison in stage 3 (scenario names)
        self.design_basis: Basis | None = None
        self.run_basis: Basis | None = None
        self._restore_stages(project)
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
            self.measured.changed,
        ):
            with warnings.catch_warnings():  # a signal no view listened to has nothing to drop
                warnings.simplefilter("ignore", RuntimeWarning)
                signal.disconnect()
        document.clear_invalid()  # the editors holding them go with the views
        self._link()

    def _on_document_changed(self, _path: object) -> None:
        self.states_changed.emit()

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
        the session's run of its scenario and the current run."""
        if run is not None:
            self.last_run = run
        if run is not None and len(run.result):
            if run.result.meta.get("status") == "finished":
                self.run_basis = run_basis(self.document.project)
            self.runs[run.scenario] = run
            self.current_name = run.scenario
            self.compared.add(run.scenario)  # a new run is compared with those before
            self.runs_changed.emit(run.scenario)
        self.states_changed.emit()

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
        self.runs.clear()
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
        elif run_basis(project) == self.run_basis and first != OUT_OF_DATE:
            second = DONE
        else:
            second = OUT_OF_DATE
        third = NOT_STARTED if self.current_run is None else (DONE if second == DONE else OUT_OF_DATE)
        return [first, second, third]

    def project_to_save(self) -> Project:
        """The document's project with the stage states, as it is written to a file."""
        return self.document.project.model_copy(update={"stage_states": self.saved_states()})

    def load(self, project: Project, path: Path | None) -> None:
        """Start over on ``project`` (opened, new or recovered): no runs; the stages as the file
        saved them, or stage 1 done when it saved none (its design is the file's)."""
        self.clear_runs()
        self._restore_stages(project)
        self.document.load(project, path)

    def _restore_stages(self, project: Project) -> None:
        saved = project.stage_states or (DONE, NOT_STARTED, NOT_STARTED)
        self.design_basis = _restored(saved[0], design_basis(project))
        self.run_basis = _restored(saved[1], run_basis(project))

    def shutdown(self) -> None:
        """Stop every task and wait for its thread (at window close)."""
        self.controller.shutdown()
        self.reports.shutdown()
