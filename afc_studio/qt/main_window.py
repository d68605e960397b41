"""The main window: menus, the stage navigator, the three stage pages, files and autosave."""

from __future__ import annotations

import json
from datetime import UTC, datetime
from pathlib import Path
from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt, QThread, QTimer, Signal
from PySide6.QtGui import QAction, QCloseEvent, QColor, QIcon, QKeySequence
from PySide6.QtWidgets import (
    QDialog,
    QFileDialog,
    QInputDialog,
    QListWidget,
    QListWidgetItem,
    QMainWindow,
    QMenuBar,
    QMessageBox,
    QProgressDialog,
    QSplitter,
    QStackedWidget,
)

from afc_studio import __version__, paths
from afc_studio.engine.result import UNIT_SUFFIX
from afc_studio.project.io import ProjectError, load_project, project_from_dict, project_to_json, save_project
from afc_studio.project.model import Project
from afc_studio.qt import preferences
from afc_studio.qt.document import ProjectDocument
from afc_studio.qt.help import GettingStartedDialog, ModelReferenceDialog
from afc_studio.qt.preferences import PreferencesDialog, settings
from afc_studio.qt.stage1 import Stage1Page
from afc_studio.qt.stage2 import Stage2Page
from afc_studio.qt.stage3 import Stage3Page
from afc_studio.qt.worker import ReportWorker, RunController

if TYPE_CHECKING:
    from afc_studio.evaluate.run import EvaluatedRun

AUTOSAVE_FILE = "autosave.json"
AUTOSAVE_INTERVAL_MS = 60_000
MAX_RECENT = 8
# English names are the keys; the navigator and menus show them translated (context MainWindow).
STAGES = (
    QT_TRANSLATE_NOOP("MainWindow", "Preliminary design"),
    QT_TRANSLATE_NOOP("MainWindow", "Dynamic simulation"),
    QT_TRANSLATE_NOOP("MainWindow", "Result evaluation"),
)
NOT_STARTED, DONE, OUT_OF_DATE, RUNNING = (
    QT_TRANSLATE_NOOP("MainWindow", "not started"),
    QT_TRANSLATE_NOOP("MainWindow", "done"),
    QT_TRANSLATE_NOOP("MainWindow", "out of date"),
    QT_TRANSLATE_NOOP("MainWindow", "running…"),
)
STATE_MARK = {NOT_STARTED: "○", DONE: "✔", OUT_OF_DATE: "⚠", RUNNING: "▶"}
STATE_COLOUR = {NOT_STARTED: "#666666", DONE: "#1b5e20", OUT_OF_DATE: "#b26a00", RUNNING: "#0d47a1"}
STATE_TIP = {
    NOT_STARTED: QT_TRANSLATE_NOOP("MainWindow", "Not started yet"),
    DONE: QT_TRANSLATE_NOOP("MainWindow", "Done and up to date"),
    RUNNING: QT_TRANSLATE_NOOP("MainWindow", "A simulation is running"),
    OUT_OF_DATE: QT_TRANSLATE_NOOP("MainWindow", "An input it depends on changed since: redo this stage"),
}
PROJECT_FILTER = QT_TRANSLATE_NOOP("MainWindow", "AFC Studio project (*.afc);;All files (*)")
# What a run depends on: everything but the evaluation's objectives and bookkeeping.
NOT_SIMULATED = {"objectives", "compared_runs", "name", "notes"}
DESIGN_INPUTS = ("conveyor", "material", "design")


def autosave_path() -> Path:
    return paths.user_data_dir() / AUTOSAVE_FILE


def _design_basis(project: Project) -> dict[str, Any]:
    return {part: getattr(project, part).model_dump() for part in DESIGN_INPUTS}


def _run_basis(project: Project) -> dict[str, Any]:
    return project.model_dump(exclude=NOT_SIMULATED)


class MainWindow(QMainWindow):
    """AFC Studio's window on one project document."""

    stage_states_changed = Signal()
    report_finished = Signal(str)  # the report's path, once it is written
    report_failed = Signal(str)  # the message shown to the user

    def __init__(self, project: Project | None = None, path: Path | None = None) -> None:
        super().__init__()
        self.setObjectName("mainWindow")
        if project is None:
            project = load_project(paths.example_project())
        self.document = ProjectDocument(project, path, self)
        self.controller = RunController(self)
        self._catalog: Any = None
        self._catalog_window: Any = None
        self._design_basis: dict[str, Any] | None = _design_basis(project)
        self._run_basis: dict[str, Any] | None = None
        self._run_scenario: str | None = None
        self._report: tuple[QThread, ReportWorker, QProgressDialog] | None = None
        self._language_pending = False
        self.getting_started: GettingStartedDialog | None = None
        self.model_reference: ModelReferenceDialog | None = None
        self.setWindowIcon(QIcon(str(paths.resources_dir() / "icons" / "afc-studio.svg")))
        self._build_ui()
        self.autosave_timer = QTimer(self)
        self.autosave_timer.setInterval(AUTOSAVE_INTERVAL_MS)
        self.autosave_timer.timeout.connect(self.autosave)
        self.autosave_timer.start()
        self._update_states()
        self._update_title()
        self.resize(1600, 1000)

    def _build_ui(self) -> None:
        """Stage pages, navigator and menus in the installed language, on this window's document."""
        self.stage1 = Stage1Page(self.document, self.catalog)
        self.stage2 = Stage2Page(self.document, self.controller)
        self.stage3 = Stage3Page(self.document)
        self.pages = QStackedWidget()
        for page in (self.stage1, self.stage2, self.stage3):
            self.pages.addWidget(page)
        self.navigator = QListWidget()
        self.navigator.setObjectName("stageNavigator")
        self.navigator.setMaximumWidth(230)
        self.navigator.setMinimumWidth(190)
        self.navigator.setSpacing(3)
        for _ in STAGES:
            self.navigator.addItem(QListWidgetItem())
        self.navigator.currentRowChanged.connect(self.pages.setCurrentIndex)
        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(self.navigator)
        splitter.addWidget(self.pages)
        splitter.setStretchFactor(1, 1)
        splitter.setSizes([210, 1390])
        self.setCentralWidget(splitter)

        self._build_menus()
        self.stage1.design_applied.connect(self._on_design_applied)
        self.stage1.catalog_requested.connect(self.show_catalog)
        self.stage2.run_started.connect(self._on_run_started)
        self.stage2.run_ended.connect(self._on_run_ended)
        self.stage3.scheme_requested.connect(self.save_scheme)
        self.document.changed.connect(lambda _path: self._update_states())
        self.document.dirty_changed.connect(lambda _dirty: self._update_title())
        self.document.file_changed.connect(lambda _path: self._update_title())
        self.navigator.setCurrentRow(0)

    def retranslate_ui(self) -> None:
        """Show the window in the newly installed language, keeping the document (with its undo
        history), the runs of this session and the current stage.

        Every text is set when a widget is built (forms come from the model's metadata), so the
        stage pages are built again rather than each re-labelled. A run in progress is not
        interrupted: the window changes language when it ends."""
        if self.controller.running:
            self._language_pending = True
            return
        self._language_pending = False
        row = self.navigator.currentRow()
        runs = dict(self.stage3.runs)
        evaluated = self.stage3.run_choice.currentText()
        last_result = self.stage2.last_result
        scenario, tab = self.stage2.scenarios.current, self.stage2.tabs.currentIndex()
        # The old pages' handlers of the document's signals go with the pages.
        for signal in (
            self.document.changed,
            self.document.dirty_changed,
            self.document.file_changed,
            self.document.validity_changed,
        ):
            signal.disconnect()
        self.document.clear_invalid()
        if self._catalog_window is not None:
            self._catalog_window.close()
            self._catalog_window.deleteLater()
            self._catalog_window = None
        self.controller.shutdown()
        self.controller.deleteLater()
        self.controller = RunController(self)
        # Out of the window at once (findChild must not meet them), deleted when idle; the new
        # menu bar replaces and deletes the old menus.
        self.takeCentralWidget().deleteLater()
        self._build_ui()
        self.stage2.last_result = last_result
        if last_result is not None:
            self.stage2.plots.show(last_result)
        for run in runs.values():
            self.stage3.add_result(run)
        self.stage3.run_choice.setCurrentText(evaluated)
        self.stage2.scenarios.list.setCurrentRow(scenario)
        self.stage2.tabs.setCurrentIndex(tab)
        self.navigator.setCurrentRow(max(row, 0))
        self._update_states()
        self._update_title()

    # -- menus ---------------------------------------------------------------------------
    def _action(self, menu: Any, text: str, slot: Any, shortcut: Any = None, tip: str = "") -> QAction:
        # Owned by the menu, so rebuilding the menus (another language) leaves no stale shortcut.
        action = QAction(text, menu)
        if shortcut is not None:
            action.setShortcut(QKeySequence(shortcut))
        if tip:
            action.setStatusTip(tip)
        action.triggered.connect(slot)
        menu.addAction(action)
        return action

    def _build_menus(self) -> None:
        bar = QMenuBar(self)
        self.setMenuBar(bar)  # deletes the previous bar with its menus and actions
        file = bar.addMenu(self.tr("&File"))
        self._action(
            file,
            self.tr("&New"),
            self.new_project,
            QKeySequence.StandardKey.New,
            self.tr("A new project from the SGZ1000/2000 template"),
        )
        self._action(file, self.tr("&Open…"), self.open_dialog, QKeySequence.StandardKey.Open)
        self.recent_menu = file.addMenu(self.tr("Open &Recent"))
        self.recent_menu.aboutToShow.connect(self._fill_recent)
        file.addSeparator()
        self._action(file, self.tr("&Save"), self.save, QKeySequence.StandardKey.Save)
        self._action(file, self.tr("Save &As…"), self.save_as, QKeySequence.StandardKey.SaveAs)
        export = file.addMenu(self.tr("&Export"))
        self._action(
            export,
            self.tr("Run results (CSV, MAT or JSON summary)…"),
            self.export_run,
            "Ctrl+E",
            self.tr("The evaluated run's time series or summary, by the file's extension"),
        )
        self._action(
            export,
            self.tr("Report (PDF or HTML)…"),
            self.export_report,
            "Ctrl+Shift+E",
            self.tr("The project, its design and every run of this session"),
        )
        file.addSeparator()
        self._action(file, self.tr("&Quit"), self.close, QKeySequence.StandardKey.Quit)

        edit = bar.addMenu(self.tr("&Edit"))
        undo = self.document.undo_stack.createUndoAction(edit, self.tr("&Undo"))
        undo.setShortcut(QKeySequence.StandardKey.Undo)
        redo = self.document.undo_stack.createRedoAction(edit, self.tr("&Redo"))
        redo.setShortcut(QKeySequence.StandardKey.Redo)
        edit.addAction(undo)
        edit.addAction(redo)
        self.undo_action, self.redo_action = undo, redo

        view = bar.addMenu(self.tr("&Stage"))
        for index, name in enumerate(STAGES):
            self._action(
                view,
                f"&{index + 1} {self.tr(name)}",
                lambda _c=False, i=index: self.navigator.setCurrentRow(i),
                f"Ctrl+{index + 1}",
            )
        tools = bar.addMenu(self.tr("&Tools"))
        self._action(
            tools,
            self.tr("&Catalog…"),
            self.show_catalog,
            "Ctrl+Shift+K",
            self.tr("Browse, add, edit and import components"),
        )
        settings_menu = bar.addMenu(self.tr("Setti&ngs"))
        self._action(
            settings_menu,
            self.tr("&Preferences…"),
            self.show_preferences,
            QKeySequence.StandardKey.Preferences,
            self.tr("Language of the interface"),
        )
        help_menu = bar.addMenu(self.tr("&Help"))
        self._action(help_menu, self.tr("&Getting started"), lambda: self.show_getting_started())
        self._action(
            help_menu,
            self.tr("&Model reference"),
            self.show_model_reference,
            QKeySequence.StandardKey.HelpContents,
        )
        self._action(help_menu, self.tr("&About AFC Studio"), self.show_about)

    # -- stages --------------------------------------------------------------------------
    def stage_states(self) -> list[str]:
        """State of each stage: not started, done, or out of date after an upstream edit."""
        project = self.document.project
        if self._design_basis is None:
            first = NOT_STARTED
        else:
            first = DONE if _design_basis(project) == self._design_basis else OUT_OF_DATE
        if self.controller.running:
            second = RUNNING
        elif self._run_basis is None:
            second = NOT_STARTED
        elif _run_basis(project) == self._run_basis and first != OUT_OF_DATE:
            second = DONE
        else:
            second = OUT_OF_DATE
        third = (
            NOT_STARTED if self.stage3.current_result is None else (DONE if second == DONE else OUT_OF_DATE)
        )
        return [first, second, third]

    def _update_states(self) -> None:
        for index, (name, state) in enumerate(zip(STAGES, self.stage_states(), strict=True)):
            item = self.navigator.item(index)
            item.setText(f"{index + 1}  {self.tr(name)}\n     {STATE_MARK[state]} {self.tr(state)}")
            item.setToolTip(self.tr(STATE_TIP[state]))
            item.setData(Qt.ItemDataRole.UserRole, state)
            item.setForeground(QColor(STATE_COLOUR[state]))
        self.stage_states_changed.emit()

    def _on_design_applied(self) -> None:
        self._design_basis = _design_basis(self.document.project)
        self._update_states()
        self.statusBar().showMessage(
            self.tr("The catalog selection is in the project: stage 2 starts from it."), 5000
        )

    def _on_run_started(self, scenario: str) -> None:
        self.statusBar().showMessage(self.tr("Simulating {scenario}…").format(scenario=scenario))
        self._update_states()

    def _on_run_ended(self, run: EvaluatedRun | None) -> None:
        if run is not None and len(run.result):
            if run.result.meta.get("status") == "finished":
                self._run_basis = _run_basis(self.document.project)
            self.stage3.add_result(run)
        self.statusBar().showMessage(self.stage2.status.text(), 8000)
        self._update_states()
        if self._language_pending:
            # After the controller's own handlers of this run: the pages are rebuilt.
            QTimer.singleShot(0, self.retranslate_ui)

    # -- files ---------------------------------------------------------------------------
    def _update_title(self) -> None:
        where = self.document.path.name if self.document.path else self.tr("not saved yet")
        self.setWindowTitle(f"{self.document.project.name} ({where})[*] — AFC Studio")
        self.setWindowModified(self.document.dirty)

    def _confirm_discard(self) -> bool:
        """True when the current document may be replaced (saved, discarded or unchanged)."""
        if not self.document.dirty:
            return True
        answer = QMessageBox.question(
            self,
            self.tr("Unsaved changes"),
            self.tr("Save the changes to {project} before closing it?").format(
                project=self.document.project.name
            ),
            QMessageBox.StandardButton.Save
            | QMessageBox.StandardButton.Discard
            | QMessageBox.StandardButton.Cancel,
            QMessageBox.StandardButton.Save,
        )
        if answer == QMessageBox.StandardButton.Save:
            return self.save()
        return answer == QMessageBox.StandardButton.Discard

    def _load(self, project: Project, path: Path | None, design_done: bool) -> None:
        self.controller.cancel()
        self.document.load(project, path)
        self.stage2.last_result = None
        self.stage2.plots.clear()
        self.stage3.clear_results()
        self._design_basis = _design_basis(project) if design_done else None
        self._run_basis = None
        self._update_states()
        self._update_title()

    def new_project(self) -> None:
        if not self._confirm_discard():
            return
        template = load_project(paths.example_project())
        self._load(
            template.model_copy(update={"name": "Untitled", "notes": "", "compared_runs": {}}),
            None,
            design_done=False,
        )
        self.navigator.setCurrentRow(0)
        remove_autosave()

    def open_dialog(self) -> None:
        if not self._confirm_discard():
            return
        start = str(self.document.path.parent) if self.document.path else str(Path.home())
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Open project"), start, self.tr(PROJECT_FILTER))
        if path:
            self.open_path(Path(path), confirm=False)

    def open_path(self, path: Path, confirm: bool = True) -> bool:
        """Open a project file; a broken file is reported and the current project kept."""
        if confirm and not self._confirm_discard():
            return False
        try:
            project = load_project(path)
        except ProjectError as exc:
            QMessageBox.critical(self, self.tr("Cannot open the project"), str(exc))
            return False
        self._load(project, Path(path).resolve(), design_done=True)
        self._add_recent(Path(path).resolve())
        remove_autosave()
        return True

    def save(self) -> bool:
        if self.document.path is None:
            return self.save_as()
        return self._write(self.document.path)

    def save_as(self) -> bool:
        start = (
            str(self.document.path)
            if self.document.path
            else str(Path.home() / f"{self.document.project.name.replace('/', '-')}.afc")
        )
        path, _ = QFileDialog.getSaveFileName(
            self, self.tr("Save project as"), start, self.tr(PROJECT_FILTER)
        )
        if not path:
            return False
        target = Path(path)
        if not target.suffix:
            target = target.with_suffix(".afc")
        return self._write(target)

    def _write(self, path: Path) -> bool:
        try:
            save_project(self.document.project, path)
        except OSError as exc:
            QMessageBox.critical(self, self.tr("Cannot save the project"), f"{path}: {exc.strerror or exc}")
            return False
        self.document.mark_saved(path.resolve())
        self._add_recent(path.resolve())
        remove_autosave()
        self.statusBar().showMessage(self.tr("Saved {path}").format(path=path), 5000)
        return True

    def _add_recent(self, path: Path) -> None:
        store = settings()
        recent = [p for p in store.value("recent", [], list) if p != str(path)]
        store.setValue("recent", [str(path), *recent][:MAX_RECENT])

    def recent_files(self) -> list[str]:
        return [p for p in settings().value("recent", [], list) if Path(p).is_file()]

    def _fill_recent(self) -> None:
        self.recent_menu.clear()
        files = self.recent_files()
        if not files:
            action = self.recent_menu.addAction(self.tr("(no recent projects)"))
            action.setEnabled(False)
        for path in files:
            self.recent_menu.addAction(path, lambda p=path: self.open_path(Path(p)))

    # -- autosave ------------------------------------------------------------------------
    def autosave(self) -> None:
        """Write the unsaved document to the user data folder (a crash then loses little)."""
        if not self.document.dirty:
            return
        from afc_studio.project.io import atomic_write_text

        payload = {
            "saved_at": datetime.now(UTC).isoformat(timespec="seconds"),
            "original_path": str(self.document.path) if self.document.path else None,
            "project": json.loads(project_to_json(self.document.project)),
        }
        try:
            atomic_write_text(autosave_path(), json.dumps(payload, ensure_ascii=False))
        except OSError as exc:
            self.statusBar().showMessage(self.tr("Autosave failed: {error}").format(error=exc), 8000)

    def offer_recovery(self) -> bool:
        """After a crash, offer the autosaved document; True if it was restored."""
        path = autosave_path()
        if not path.is_file():
            return False
        try:
            payload = json.loads(path.read_text(encoding="utf-8"))
            project = project_from_dict(payload["project"], "autosaved project")
        except (OSError, ValueError, KeyError, TypeError) as exc:
            QMessageBox.warning(
                self,
                self.tr("Autosave unusable"),
                self.tr("The autosaved project cannot be read ({error}); it is removed.").format(error=exc),
            )
            remove_autosave()
            return False
        original = payload.get("original_path")
        answer = QMessageBox.question(
            self,
            self.tr("Recover unsaved changes"),
            self.tr(
                "AFC Studio was closed without saving {project} ({file}); its changes were "
                "autosaved at {time}.\n\nRecover them?"
            ).format(
                project=project.name,
                file=original or self.tr("a new project"),
                time=payload.get("saved_at"),
            ),
            QMessageBox.StandardButton.Yes | QMessageBox.StandardButton.No,
            QMessageBox.StandardButton.Yes,
        )
        if answer != QMessageBox.StandardButton.Yes:
            remove_autosave()
            return False
        self._load(project, Path(original) if original else None, design_done=True)
        # Recovered edits are in no file yet: the document starts unsaved.
        self.document.undo_stack.resetClean()
        self._update_title()
        return True

    # -- tools and help ------------------------------------------------------------------
    def catalog(self) -> Any:
        """The component catalog, opened on first use."""
        if self._catalog is None:
            from afc_studio.catalog.repository import open_catalog

            self._catalog = open_catalog()
        return self._catalog

    def show_catalog(self) -> None:
        from afc_studio.catalog.repository import CatalogError
        from afc_studio.qt.catalog_window import CatalogWindow

        if self._catalog_window is None:
            try:
                self.catalog()
            except CatalogError as exc:
                QMessageBox.critical(self, self.tr("Catalog unavailable"), str(exc))
                return
            self._catalog_window = CatalogWindow(self.catalog, self)
            self._catalog_window.changed.connect(self.stage1.reload_catalog)
        self._catalog_window.show()
        self._catalog_window.raise_()

    def save_scheme(self) -> None:
        """Store the project and its key figures as a design scheme in the catalog."""
        from afc_studio.catalog.repository import CatalogError, CatalogInputError

        name, ok = QInputDialog.getText(
            self, self.tr("Save design as scheme"), self.tr("Scheme name:"), text=self.document.project.name
        )
        name = name.strip()
        if not ok or not name:
            return
        figures = self.key_figures()
        try:
            catalog = self.catalog()
            replace = False
            if any(s.name == name for s in catalog.list("schemes")):
                answer = QMessageBox.question(
                    self,
                    self.tr("Save design as scheme"),
                    self.tr("A scheme called {name} exists. Replace it?").format(name=name),
                )
                if answer != QMessageBox.StandardButton.Yes:
                    return
                replace = True
            catalog.save_scheme(name, self.document.project, figures, replace=replace)
        except (CatalogError, CatalogInputError) as exc:
            QMessageBox.critical(self, self.tr("Cannot save the scheme"), str(exc))
            return
        if self._catalog_window is not None:
            self._catalog_window.refresh()
        self.statusBar().showMessage(
            self.tr("Saved scheme {name} with {count} key figures").format(name=name, count=len(figures)),
            6000,
        )

    def key_figures(self) -> dict[str, float]:
        """Headline figures of the design and of the evaluated run, units in the names."""
        figures: dict[str, float] = {}
        if self.stage1.design is not None:
            figures.update(self.stage1.design.key_figures())
        for check in self.stage3.checks:
            key = check.name.lower().replace(" ", "_")
            unit = UNIT_SUFFIX.get(check.unit, check.unit)
            value = float(check.value)
            if value == value and abs(value) != float("inf"):
                figures[f"run_{key}_{unit}".rstrip("_")] = value
        return figures

    def export_run(self) -> None:
        from afc_studio.report.exports import export_result

        result = self.stage3.current_result
        if result is None:
            QMessageBox.information(self, self.tr("Export run"), self.tr("Run a scenario first (stage 2)."))
            return
        path, _ = QFileDialog.getSaveFileName(
            self,
            self.tr("Export run"),
            f"{result.meta['scenario']}.csv",
            self.tr("Time series (*.csv);;MATLAB (*.mat);;Summary with evaluation (*.json)"),
        )
        if not path:
            return
        try:
            export_result(result, path, self.document.project)
        except (OSError, ValueError) as exc:
            QMessageBox.critical(self, self.tr("Export failed"), str(exc))
            return
        self.statusBar().showMessage(self.tr("Exported {path}").format(path=path), 5000)

    def export_report(self) -> None:
        """Ask for a file and write the report on a thread of its own, with a progress dialog
        that does not block the window (drawing the figures takes seconds)."""
        if self._report is not None:
            self._report[2].raise_()
            self.statusBar().showMessage(self.tr("A report is being written; wait for it first."), 5000)
            return
        path, _ = QFileDialog.getSaveFileName(
            self, self.tr("Write report"), f"{self.document.project.name}.pdf", "PDF (*.pdf);;HTML (*.html)"
        )
        if path:
            self.write_report_in_background(path)

    def write_report_in_background(self, path: str) -> None:
        """Write the report of the project and this session's runs to ``path`` off the GUI
        thread; ``report_finished`` or ``report_failed`` follows."""
        dialog = QProgressDialog(self.tr("Writing the report…"), "", 0, 100, self)
        dialog.setObjectName("reportProgress")
        dialog.setWindowTitle(self.tr("Write report"))
        dialog.setCancelButton(None)  # a half-written report is never left behind; nothing to cancel
        dialog.setWindowModality(Qt.WindowModality.NonModal)  # the project stays usable meanwhile
        dialog.setMinimumDuration(0)
        dialog.setAutoClose(False)
        dialog.setAutoReset(False)
        worker = ReportWorker(self.document.project, dict(self.stage3.results), path)
        thread = QThread()
        thread.setObjectName("report")
        worker.moveToThread(thread)
        thread.started.connect(worker.run)
        worker.progress.connect(self._on_report_progress)
        worker.finished.connect(self._on_report_finished)
        worker.failed.connect(self._on_report_failed)
        self._report = (thread, worker, dialog)
        dialog.show()
        thread.start()
        self.statusBar().showMessage(self.tr("Writing the report…"))

    def _on_report_progress(self, fraction: float, step: str) -> None:
        if self._report is not None:
            dialog = self._report[2]
            dialog.setValue(round(100 * fraction))
            dialog.setLabelText(self.tr("Writing the report: {step}").format(step=step))

    def _end_report(self) -> None:
        if self._report is not None:
            thread, _worker, dialog = self._report
            self._report = None
            thread.quit()
            thread.wait()
            dialog.close()
            dialog.deleteLater()

    def _on_report_finished(self, path: str) -> None:
        self._end_report()
        self.statusBar().showMessage(self.tr("Wrote {path}").format(path=path), 5000)
        self.report_finished.emit(path)

    def _on_report_failed(self, message: str) -> None:
        self._end_report()
        self.statusBar().clearMessage()
        QMessageBox.critical(self, self.tr("Report failed"), message)
        self.report_failed.emit(message)

    def show_model_reference(self) -> None:
        """Help ▸ Model reference, beside the window (not modal: one reads it while working)."""
        dialog = ModelReferenceDialog(self)
        dialog.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        dialog.show()
        self.model_reference = dialog

    def show_getting_started(self, at_start: bool = False) -> GettingStartedDialog:
        """Help ▸ Getting started (not modal). Its "Don't show again" box, ticked at the first
        start so a new user sees the panel once, decides whether the next start shows it."""
        dialog = GettingStartedDialog(self)
        dialog.dont_show_again.setChecked(
            at_start or not settings().value("show_getting_started", True, bool)
        )
        dialog.finished.connect(
            lambda _r: settings().setValue("show_getting_started", not dialog.dont_show_again.isChecked())
        )
        dialog.setAttribute(Qt.WidgetAttribute.WA_DeleteOnClose)
        dialog.show()
        self.getting_started = dialog
        return dialog

    def offer_getting_started(self) -> bool:
        """At start: the getting-started panel unless the user asked not to see it; True if shown."""
        if not settings().value("show_getting_started", True, bool):
            return False
        self.show_getting_started(at_start=True)
        return True

    def show_preferences(self) -> None:
        dialog = PreferencesDialog(self)
        if dialog.exec() == QDialog.DialogCode.Accepted:
            self.change_language(dialog.chosen)

    def change_language(self, choice: str) -> None:
        """Store the language choice ("system", "en", "zh_CN") and show the window in it."""
        preferences.set_language_choice(choice)
        language = preferences.resolve_language(choice)
        if language == preferences.current_language():
            return
        if not preferences.install_language(language):
            self.statusBar().showMessage(
                self.tr("The translation is missing: the interface stays in English."), 8000
            )
        self.retranslate_ui()
        if self._language_pending:
            self.statusBar().showMessage(self.tr("The language changes when the run ends."), 8000)

    def show_about(self) -> None:
        QMessageBox.about(
            self,
            self.tr("About AFC Studio"),
            f"<b>AFC Studio {__version__}</b><br>"
            + self.tr(
                "Design and dynamic analysis of armored face conveyor power trains, after Nie et al., "
                "Sci China Tech Sci 58 (2015) 2153–2168."
            )
            + "<br>"
            + self.tr("Open source under the MIT licence."),
        )

    # -- closing -------------------------------------------------------------------------
    def closeEvent(self, event: QCloseEvent) -> None:
        if not self._confirm_discard():
            event.ignore()
            return
        self.controller.shutdown()
        self._end_report()  # waits for a report being written: a thread left running would crash
        self.autosave_timer.stop()
        remove_autosave()
        if self._catalog is not None:
            self._catalog.close()
        if self._catalog_window is not None:
            self._catalog_window.close()
        event.accept()


def remove_autosave() -> None:
    autosave_path().unlink(missing_ok=True)
