"""The Calibrate page (Tools ▸ Calibrate…): fit unknown parameters of the project to target
figures of its scenarios or to measured series, on the session's project.

The page edits a calibration (parameters with bounds, targets), runs
:func:`afc_studio.calibrate.calibrate` on a task thread (the GUI stays live; each iteration
arrives as a partial result; Cancel keeps the best point found), shows the result, and
*Apply to project* writes the fitted values in one undo step (the calibration, with its
result, is kept in the project then too: a coupler factor is relative to the curve it was
fitted on). *Save calibration* keeps the definition in ``Project.calibrations`` without
changing a value; a calibration of the project (the example's ``paper-5.1``) opens from the
list and runs again.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Callable, Generator
from pathlib import Path
from typing import Any

from pydantic import ValidationError
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, Signal
from PySide6.QtGui import QKeySequence
from PySide6.QtWidgets import (
    QComboBox,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QPushButton,
    QSpinBox,
    QSplitter,
    QVBoxLayout,
    QWidget,
)

from afc_studio.calibrate import Fit, Iteration, apply_values, calibrate
from afc_studio.calibrate.command import notes_entry
from afc_studio.calibrate.parameters import rebase
from afc_studio.project.calibration import Calibration, CalibrationResult, Parameter
from afc_studio.project.io import format_validation_error
from afc_studio.project.model import Project
from afc_studio.qt.calibrate_inputs import ParameterPicker, TargetDialog, default_parameter
from afc_studio.qt.calibrate_views import ParameterTable, ResultView, TargetTable, make_iterations_table
from afc_studio.qt.measured_dialog import MeasuredDialog
from afc_studio.qt.session import Session
from afc_studio.qt.tasks import TaskCancelled, TaskRunner, TaskState

# How a fit ended, for the status line (the result's status).
STATUS_TEXT = {
    "converged": QT_TRANSLATE_NOOP("CalibratePage", "Converged"),
    "stopped": QT_TRANSLATE_NOOP("CalibratePage", "Stopped at the most iterations allowed"),
    "cancelled": QT_TRANSLATE_NOOP("CalibratePage", "Cancelled: the best point found is kept"),
    "failed": QT_TRANSLATE_NOOP("CalibratePage", "Not converged: the best point found is kept"),
}
POLL_S = 0.05  # how often the task looks for a cancel while the fit computes
StatusText = Callable[[], str]  # the status line, in the language installed when it is called


def fit_task(
    state: TaskState, project: Project, calibration: Calibration, base_dir: Path, max_iterations: int,
    chosen: tuple[Path, ...] = (),
) -> Generator[Iteration, None, Fit | None]:
    """The fit on its own thread, relayed: yields each :class:`Iteration`, returns the Fit.
    A cancel stops the fit at its next engine run; the Fit then holds the best point.
    ``chosen``: the measured files the user picked in this session (read wherever they are;
    any other file the calibration names must lie in the project's folder ``base_dir``)."""
    progress: queue.Queue[Iteration | None] = queue.Queue()
    cancel = threading.Event()
    outcome: dict[str, Any] = {}

    def work() -> None:
        try:
            outcome["fit"] = calibrate(project, calibration, base_dir=base_dir, progress=progress.put,
                                       cancel=cancel, max_iterations=max_iterations, chosen=chosen)
        except Exception as exc:  # handed to the task thread, which reports it
            outcome["error"] = exc
        finally:
            progress.put(None)

    thread = threading.Thread(target=work, name="calibration-fit", daemon=True)
    thread.start()
    try:
        while True:
            if state.cancelled:
                cancel.set()
            try:
                item = progress.get(timeout=POLL_S)
            except queue.Empty:
                continue
            if item is None:
                break
            yield item
    except TaskCancelled:
        cancel.set()
    thread.join()
    if "error" in outcome:
        raise outcome["error"]
    return outcome.get("fit")


class CalibratePage(QWidget):
    """Calibration of the session's project: definition, run, result, apply. A window of its
    own (Tools ▸ Calibrate…). ``fit_ended(object)`` carries the Fit (None if it failed)."""

    fit_ended = Signal(object)

    def __init__(self, session: Session, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("calibratePage")
        self.setWindowTitle(self.tr("Calibrate — AFC Studio"))
        self.session, self.document = session, session.document
        self.runner = TaskRunner("calibrate", self)
        self.chosen_files: set[Path] = set()  # measured files the user picked in a dialog
        self.fit: Fit | None = None
        self._ran: Calibration | None = None  # the calibration of self.fit
        self._iterations: list[Iteration] = []  # of the fit shown (or running)
        self._shown: CalibrationResult | None = None  # the result in the tables and plots
        self._applied: Project | None = None  # the project the fitted values were applied to
        self._status: StatusText = lambda: QCoreApplication.translate(
            "CalibratePage", "Add parameters and targets, then Run.")
        self.parameters = ParameterTable(self.document)
        self.targets = TargetTable(lambda: self.document.project.drive_names)
        self.result = ResultView(lambda: self.document.project.drive_names)
        self.iterations = make_iterations_table()
        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(self._definition())
        splitter.addWidget(self._run_and_result())
        splitter.setSizes([760, 840])
        layout = QVBoxLayout(self)
        layout.addLayout(self._header())
        layout.addWidget(splitter, 1)
        self._connect_runner()
        self.document.changed.connect(self._on_document_changed)
        self.document.loaded.connect(self._on_loaded)
        # Ctrl+Z and its kin in this window too: the edits are the project's (Edit ▸ Undo).
        for action in (self.document.undo_stack.createUndoAction(self, self.tr("Undo")),
                       self.document.undo_stack.createRedoAction(self, self.tr("Redo"))):
            action.setShortcutContext(Qt.ShortcutContext.WidgetWithChildrenShortcut)
            self.addAction(action)
        self.undo_action, self.redo_action = self.actions()
        self.undo_action.setShortcut(QKeySequence.StandardKey.Undo)
        self.redo_action.setShortcut(QKeySequence.StandardKey.Redo)
        self._refresh_choices()
        if self.document.project.calibrations:
            self.open_calibration(self.document.project.calibrations[0].name)
        self.resize(1600, 980)

    # -- layout --------------------------------------------------------------------------
    def _header(self) -> QHBoxLayout:
        self.choice = QComboBox()
        self.choice.setObjectName("calibrationChoice")
        self.choice.setToolTip(self.tr("Calibrations kept in the project: choose one to open it"))
        self.choice.activated.connect(lambda _i: self.open_calibration(self.choice.currentText()))
        new = QPushButton(self.tr("New"))
        new.setToolTip(self.tr("Start an empty calibration"))
        new.clicked.connect(self.new_calibration)
        self.name = QLineEdit("calibration")
        self.name.setObjectName("calibrationName")
        self.description = QLineEdit()
        self.description.setPlaceholderText(self.tr("What is fitted to what, and why"))
        row = QHBoxLayout()
        for widget, stretch in ((QLabel(self.tr("Calibration")), 0), (self.choice, 1), (new, 0),
                                (QLabel(self.tr("Name")), 0), (self.name, 1),
                                (QLabel(self.tr("Description")), 0), (self.description, 3)):
            row.addWidget(widget, stretch)
        return row

    def _definition(self) -> QWidget:
        params_box = QGroupBox(self.tr("Parameters to fit"))
        add = QPushButton(self.tr("Add parameter…"))
        add.setObjectName("addParameter")
        add.clicked.connect(self.pick_parameter)
        remove = QPushButton(self.tr("Remove"))
        remove.clicked.connect(self.parameters.remove_selected)
        box = QVBoxLayout(params_box)
        box.addWidget(self.parameters)
        box.addLayout(_buttons(add, remove))
        targets_box = QGroupBox(self.tr("Targets"))
        add_target = QPushButton(self.tr("Add target figure…"))
        add_target.setObjectName("addTarget")
        add_target.clicked.connect(self.pick_target)
        measured = QPushButton(self.tr("Import measured CSV…"))
        measured.setObjectName("importMeasured")
        measured.clicked.connect(self.import_measured)
        remove_target = QPushButton(self.tr("Remove"))
        remove_target.clicked.connect(self.targets.remove_selected)
        box = QVBoxLayout(targets_box)
        box.addWidget(self.targets)
        box.addLayout(_buttons(add_target, measured, remove_target))
        column = QSplitter(Qt.Orientation.Vertical)
        column.addWidget(params_box)
        column.addWidget(targets_box)
        column.addWidget(self.result.tables)
        column.setSizes([260, 300, 420])
        return column

    def _run_and_result(self) -> QWidget:
        self.run_button = QPushButton(self.tr("Run"))
        self.run_button.setObjectName("calibrateRun")
        self.run_button.clicked.connect(self.run)
        self.cancel_button = QPushButton(self.tr("Cancel"))
        self.cancel_button.setObjectName("calibrateCancel")
        self.cancel_button.setEnabled(False)
        self.cancel_button.clicked.connect(self.runner.cancel)
        self.max_iterations = QSpinBox()
        self.max_iterations.setRange(1, 200)
        self.max_iterations.setValue(40)
        self.max_iterations.setToolTip(self.tr("The fit stops after this many iterations"))
        self.apply_button = QPushButton(self.tr("Apply to project"))
        self.apply_button.setObjectName("applyCalibration")
        self.apply_button.setToolTip(self.tr("Write the fitted values into the project (undoable)"))
        self.apply_button.setEnabled(False)
        self.apply_button.clicked.connect(self.apply)
        self.save_button = QPushButton(self.tr("Save calibration in project"))
        self.save_button.setObjectName("saveCalibration")
        self.save_button.setToolTip(
            self.tr("Keep this calibration (and its last result) in the project file"))
        self.save_button.clicked.connect(self.save_calibration)
        self.status = QLabel(self._status())
        self.status.setObjectName("calibrateStatus")
        self.status.setWordWrap(True)
        bar = QGridLayout()
        bar.addWidget(QLabel(self.tr("Iterations at most")), 0, 0)
        bar.addWidget(self.max_iterations, 0, 1)
        bar.addWidget(self.run_button, 0, 2)
        bar.addWidget(self.cancel_button, 0, 3)
        bar.addWidget(self.apply_button, 0, 4)
        bar.addWidget(self.save_button, 0, 5)
        bar.addWidget(self.status, 1, 0, 1, 6)
        top = QWidget()
        top_layout = QVBoxLayout(top)
        top_layout.setContentsMargins(0, 0, 0, 0)
        top_layout.addLayout(bar)
        top_layout.addWidget(QLabel(self.tr("Iterations (cost ½ Σ (residual / tolerance)²)")))
        top_layout.addWidget(self.iterations, 1)
        column = QSplitter(Qt.Orientation.Vertical)
        column.addWidget(top)
        column.addWidget(self.result.plots)
        column.setSizes([240, 740])
        return column

    # -- the calibration being edited ----------------------------------------------------
    def _connect_runner(self) -> None:
        self.runner.yielded.connect(self._on_iteration)
        self.runner.finished.connect(self._on_end)
        self.runner.cancelled.connect(self._on_end)
        self.runner.failed.connect(self._on_failed)

    def _say(self, text: StatusText) -> None:
        """The status line, kept as ``text()`` so a page in another language says it again."""
        self._status = text
        self.status.setText(text())

    def _on_document_changed(self, _path: object) -> None:
        self._refresh_choices()
        if self._applied is not None and self.document.project != self._applied:
            self._applied = None
            self._say(lambda: QCoreApplication.translate(
                "CalibratePage", "The project changed since the fitted values were applied."))

    def _on_loaded(self) -> None:
        """Another project (File ▸ New, Open): its first calibration, or an empty one; the
        fit of the previous project stopped and forgotten."""
        self.runner.cancel()
        self.chosen_files.clear()
        self._applied = None
        self._refresh_choices()
        if self.document.project.calibrations:
            self.open_calibration(self.document.project.calibrations[0].name)
        else:
            self.new_calibration()
        self._say(lambda: QCoreApplication.translate(
            "CalibratePage", "Add parameters and targets, then Run."))

    def _refresh_choices(self) -> None:
        current = self.choice.currentText()
        self.choice.clear()
        self.choice.addItems([c.name for c in self.document.project.calibrations])
        self.choice.setCurrentText(current)

    def new_calibration(self) -> None:
        taken = {c.name for c in self.document.project.calibrations}
        name, k = "calibration", 2
        while name in taken:
            name, k = f"calibration-{k}", k + 1
        self._show_definition(name, "", [], [], None)

    def open_calibration(self, name: str) -> None:
        """Show the project's calibration ``name`` (its definition and last result)."""
        for c in self.document.project.calibrations:
            if c.name == name:
                self._show_definition(c.name, c.description, list(c.parameters), list(c.targets),
                                      c.last_result)
                self.choice.setCurrentText(name)
                return

    def _show_definition(self, name: str, description: str, parameters: list[Parameter],
                         targets: list[Any], result: CalibrationResult | None) -> None:
        self.name.setText(name)
        self.description.setText(description)
        self.description.setCursorPosition(0)  # a long description shows its beginning
        self.parameters.set_parameters(parameters)
        self.targets.set_targets(targets)
        self.iterations.setRowCount(0)
        self.result.clear_costs()  # of a fit on another calibration, or another project's
        self.fit, self._ran, self._iterations, self._shown = None, None, [], result
        self.apply_button.setEnabled(False)
        self.result.show_result(result, self.parameters.parameters)

    def calibration(self) -> Calibration:
        """The calibration on the page; raises ValueError saying what is missing or wrong."""
        try:
            return Calibration(name=self.name.text().strip() or "calibration",
                               description=self.description.text(),
                               parameters=self.parameters.parameters, targets=self.targets.targets)
        except ValidationError as exc:
            raise ValueError(format_validation_error(exc)) from None

    def pick_parameter(self) -> None:
        picker = ParameterPicker(self.document.project, {p.path for p in self.parameters.parameters}, self)
        if picker.exec() and picker.path:
            self.add_parameter(picker.path)

    def add_parameter(self, path: str) -> None:
        """Add the field at ``path`` with its default bounds and plausible range."""
        try:
            self.parameters.add(default_parameter(self.document.project, path))
        except ValueError as exc:
            self._say(lambda message=str(exc): message)

    def pick_target(self) -> None:
        dialog = TargetDialog(self.document.project, self)
        if dialog.exec():
            self.targets.add(dialog.target({t.name for t in self.targets.targets}))

    def import_measured(self) -> None:
        """A measured CSV: its columns become a series target and the session's overlay."""
        dialog = MeasuredDialog(self.document.project, self.document.path, self)
        if dialog.choose_file() and dialog.exec():
            target, measured = dialog.result_target({t.name for t in self.targets.targets})
            self.chosen_files.add(measured.file.path.resolve())  # the user's own choice
            self.targets.add(target)
            self.session.measured.set(measured)

    # -- running ------------------------------------------------------------------------
    def run(self) -> None:
        """Start the fit on the task thread (the page stays live)."""
        try:
            calibration = self.calibration()
        except ValueError as exc:
            self._say(lambda message=str(exc): QCoreApplication.translate(
                "CalibratePage", "Cannot run: {message}").format(message=message))
            return
        path = self.document.path
        self._ran, self.fit, self._iterations, self._shown = calibration, None, [], None
        self.iterations.setRowCount(0)
        self.iterations.setColumnCount(4 + len(calibration.parameters))
        self.result.start(calibration)
        self.run_button.setEnabled(False)
        self.cancel_button.setEnabled(True)
        self.apply_button.setEnabled(False)
        self._say(lambda: QCoreApplication.translate(
            "CalibratePage", "Fitting: each iteration runs every scenario the targets name…"))
        self.runner.start(fit_task, self.document.project, calibration,
                          path.parent if path else Path.cwd(), self.max_iterations.value(),
                          tuple(self.chosen_files))

    def _on_iteration(self, it: Iteration) -> None:
        self._iterations.append(it)
        self.result.add_iteration(self.iterations, it, self.parameters.parameters)
        self._say(lambda: QCoreApplication.translate(
            "CalibratePage", "Iteration {i}: cost {cost:.4g} after {runs} engine runs, {t:.0f} s")
                  .format(i=it.iteration, cost=it.cost, runs=it.runs, t=it.wall_time_s))

    def _on_end(self, fit: Fit | None) -> None:
        self.run_button.setEnabled(True)
        self.cancel_button.setEnabled(False)
        self.fit = fit
        if fit is not None:
            self._show_fit(fit)
            self._say(lambda: QCoreApplication.translate(
                "CalibratePage", "{what}: cost {cost:.4g}, {runs} engine runs, {t:.0f} s.").format(
                what=QCoreApplication.translate("CalibratePage", STATUS_TEXT[fit.result.status]),
                cost=fit.result.cost, runs=fit.result.runs, t=fit.result.wall_time_s))
        self.fit_ended.emit(fit)

    def _show_fit(self, fit: Fit) -> None:
        self._shown = fit.result
        self.result.show_result(fit.result, self._ran.parameters if self._ran else [])
        self.apply_button.setEnabled(True)

    def _on_failed(self, message: str) -> None:
        self.run_button.setEnabled(True)
        self.cancel_button.setEnabled(False)
        self._say(lambda: QCoreApplication.translate(
            "CalibratePage", "The fit failed: {message}").format(message=message))
        self.fit_ended.emit(None)

    # -- into the project ---------------------------------------------------------------
    def apply(self) -> None:
        """The fitted values into the project, and the calibration with its result: one undo step."""
        if self.fit is None or self._ran is None:
            return
        values = [p.value for p in self.fit.result.parameters]
        try:
            project = apply_values(self.document.project, self._ran.parameters, values)
        except ValueError as exc:
            self._say(lambda message=str(exc): message)
            return
        kept = self._ran.model_copy(update={"last_result": self.fit.result,
                                            "parameters": rebase(self._ran.parameters, values)})
        project.calibrations = _with(project.calibrations, kept)
        entry = notes_entry(kept.name, self.fit.result)
        project.notes = f"{project.notes.rstrip()}\n\n{entry}" if project.notes.strip() else entry
        self.document.replace(project, self.tr("Apply calibration {name}").format(name=kept.name))
        self.open_calibration(kept.name)
        self._applied = self.document.project
        self._say(lambda: QCoreApplication.translate(
            "CalibratePage", "The fitted values are in the project (Edit ▸ Undo takes them back)."))

    def save_calibration(self) -> None:
        """Keep the page's calibration (with the result of its last run) in the project."""
        try:
            calibration = self.calibration()
        except ValueError as exc:
            message = str(exc)
            self._say(lambda: QCoreApplication.translate(
                "CalibratePage", "Cannot save: {message}").format(message=message))
            return
        if self.fit is not None and self._ran is not None and self._ran.parameters == calibration.parameters:
            calibration = calibration.model_copy(update={"last_result": self.fit.result})
        project = self.document.project.model_copy(deep=True)
        project.calibrations = _with(project.calibrations, calibration)
        self.document.replace(project, self.tr("Save calibration {name}").format(name=calibration.name))
        self.choice.setCurrentText(calibration.name)
        name = calibration.name
        self._say(lambda: QCoreApplication.translate(
            "CalibratePage", "Calibration {name} is kept in the project.").format(name=name))

    def shutdown(self) -> None:
        self.runner.shutdown()

    # -- in another language -------------------------------------------------------------
    def kept(self) -> dict[str, Any]:
        """What the page shows and has not saved, for a page built in another language
        (:meth:`restore`); a fit under way goes with it (this page lets go of its runner)."""
        state = {
            "choice": self.choice.currentText(), "name": self.name.text(),
            "description": self.description.text(), "parameters": list(self.parameters.parameters),
            "targets": list(self.targets.targets), "fit": self.fit, "ran": self._ran,
            "iterations": list(self._iterations), "shown": self._shown, "applied": self._applied,
            "status": self._status, "chosen": set(self.chosen_files),
            "max_iterations": self.max_iterations.value(), "runner": None,
        }
        if self.runner.running:
            for signal in (self.runner.yielded, self.runner.finished, self.runner.cancelled,
                           self.runner.failed):
                signal.disconnect()
            state["runner"], self.runner = self.runner, TaskRunner("calibrate", self)
        return state

    def restore(self, state: dict[str, Any]) -> None:
        """Show what :meth:`kept` took from the page this one replaces."""
        self.chosen_files = state["chosen"]
        self.max_iterations.setValue(state["max_iterations"])
        self._show_definition(state["name"], state["description"], state["parameters"], state["targets"],
                              state["shown"])
        self.description.setText(state["description"])
        if state["choice"]:
            self.choice.setCurrentText(state["choice"])
        ran = self._ran = state["ran"]
        if ran is not None:
            self.iterations.setColumnCount(4 + len(ran.parameters))
            self.result.start(ran)
            self.result.show_result(state["shown"], ran.parameters)
            for it in state["iterations"]:
                self._on_iteration(it)
        if state["fit"] is not None:
            self.fit = state["fit"]
            self._show_fit(self.fit)
        self._applied = state["applied"]
        if state["runner"] is not None:
            self.runner.deleteLater()
            self.runner = state["runner"]
            self.runner.setParent(self)
            self._connect_runner()
            self.run_button.setEnabled(False)
            self.cancel_button.setEnabled(True)
        self._say(state["status"])


def _with(calibrations: list[Calibration], calibration: Calibration) -> list[Calibration]:
    """The list with ``calibration`` in place of the one of its name, or added."""
    names = [c.name for c in calibrations]
    if calibration.name in names:
        return [calibration if c.name == calibration.name else c for c in calibrations]
    return [*calibrations, calibration]


def _buttons(*buttons: QPushButton) -> QHBoxLayout:
    row = QHBoxLayout()
    for b in buttons:
        row.addWidget(b)
    row.addStretch(1)
    return row
