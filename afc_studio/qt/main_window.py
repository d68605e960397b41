"""The main window: a view of one :class:`~afc_studio.qt.session.Session` (the stage pages and
the navigator) and the helpers behind its menus (files, exports, catalog tools, language and
help)."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import Qt, QTimer, Signal
from PySide6.QtGui import QAction, QCloseEvent, QGuiApplication, QIcon
from PySide6.QtWidgets import (
    QFrame,
    QMainWindow,
    QScrollArea,
    QSizePolicy,
    QSplitter,
    QStackedWidget,
    QTabWidget,
)

from afc_studio import paths
from afc_studio.project.io import load_project
from afc_studio.project.model import Project
from afc_studio.qt.calibrate_page import CalibratePage
from afc_studio.qt.document import ProjectDocument
from afc_studio.qt.engine_warm import EngineWarmer
from afc_studio.qt.exports import Exports
from afc_studio.qt.files import ProjectFiles
from afc_studio.qt.guide import LanguageAndHelp
from afc_studio.qt.menus import MainMenuBar
from afc_studio.qt.monitor_page import MonitorPage
from afc_studio.qt.navigator import StageNavigator
from afc_studio.qt.session import DONE, NOT_STARTED, OUT_OF_DATE, RUNNING, Session
from afc_studio.qt.stage1 import Stage1Page
from afc_studio.qt.stage2 import Stage2Page
from afc_studio.qt.stage3 import Stage3Page
from afc_studio.qt.study_page import StudyPage
from afc_studio.qt.tools import CatalogTools
from afc_studio.qt.worker import RunController

if TYPE_CHECKING:
    from afc_studio.evaluate.run import EvaluatedRun

__all__ = ["DONE", "NOT_STARTED", "OUT_OF_DATE", "RUNNING", "MainWindow"]


class MainWindow(QMainWindow):
    """AFC Studio's window on one project: ``session`` holds the document and the runs, the
    helpers ``files``, ``exports``, ``tools`` and ``guide`` do the menus' work."""

    stage_states_changed = Signal()
    report_finished = Signal(str)  # the report's path, once it is written
    report_failed = Signal(str)  # the message shown to the user
    undo_action: QAction  # Edit ▸ Undo and Redo, set by the menu bar
    redo_action: QAction

    def __init__(self, project: Project | None = None, path: Path | None = None) -> None:
        super().__init__()
        self.setObjectName("mainWindow")
        if project is None:
            project = load_project(paths.example_project())
        self.session = Session(project, path, self)
        self.files = ProjectFiles(self)
        self.exports = Exports(self)
        self.exports.report_finished.connect(self.report_finished)
        self.exports.report_failed.connect(self.report_failed)
        self.tools = CatalogTools(self)
        self.guide = LanguageAndHelp(self)
        self._language_pending = False
        self.calibrate_page: CalibratePage | None = None
        self.engine_warmer: EngineWarmer | None = None  # the application's first window has one
        self.setWindowIcon(QIcon(str(paths.resources_dir() / "icons" / "afc-studio.svg")))
        self._build_views()
        self.resize(1600, 1000)

    @property
    def document(self) -> ProjectDocument:
        return self.session.document

    @property
    def controller(self) -> RunController:
        return self.session.controller

    def stage_states(self) -> list[str]:
        """State of each stage (see :meth:`Session.stage_states`)."""
        return self.session.stage_states()

    # -- views ---------------------------------------------------------------------------
    def _build_views(self) -> None:
        """Stage pages, navigator and menus in the installed language, on the session."""
        self.stage1 = Stage1Page(self.document, self.tools.catalog)
        self.stage2 = Stage2Page(self.session)
        self.stage3 = Stage3Page(self.session)
        self.study_page = StudyPage(self.session)
        self.monitor_page = MonitorPage(self.session)
        self.pages = QStackedWidget()
        for page in (self.stage1, self.stage2, self.stage3, self.study_page, self.monitor_page):
            self.pages.addWidget(page)
        self.pages.currentChanged.connect(self._size_pages)
        self._size_pages(self.pages.currentIndex())
        # The pages scroll where the window is smaller than the page shown (a laptop's
        # 1366×768 screen), so the window's minimum is not the largest page's.
        page_scroll = QScrollArea()
        page_scroll.setObjectName("pageScroll")
        page_scroll.setWidgetResizable(True)
        page_scroll.setFrameShape(QFrame.Shape.NoFrame)
        page_scroll.setWidget(self.pages)
        self.navigator = StageNavigator()
        self.navigator.currentRowChanged.connect(self.pages.setCurrentIndex)
        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(self.navigator)
        splitter.addWidget(page_scroll)
        splitter.setStretchFactor(1, 1)
        splitter.setSizes([210, 1390])
        self.setCentralWidget(splitter)
        self.setMenuBar(MainMenuBar(self))  # deletes the previous bar with its menus
        self.stage1.design_applied.connect(self._on_design_applied)
        self.stage1.catalog_requested.connect(self.tools.show_catalog)
        self.stage1.checks_changed.connect(self.update_states)
        self.stage2.run_started.connect(self._on_run_started)
        self.stage2.run_ended.connect(self._on_run_ended)
        self.stage3.scheme_requested.connect(self.tools.save_scheme)
        self.study_page.open_stage.connect(self.navigator.setCurrentRow)
        self.study_page.study_ended.connect(self._on_page_ended)
        self.monitor_page.monitor_ended.connect(self._on_page_ended)
        self.monitor_page.open_stage.connect(self.navigator.setCurrentRow)
        self.session.states_changed.connect(self.update_states)
        self.document.dirty_changed.connect(lambda _dirty: self.update_title())
        self.document.file_changed.connect(lambda _path: self.update_title())
        self.navigator.setCurrentRow(0)
        self.update_states()
        self.update_title()

    def _size_pages(self, current: int) -> None:
        """Only the page shown sizes the stack (the others' size policy is Ignored): the page
        scroll area then scrolls as far as that page needs, not as the largest page would."""
        for index in range(self.pages.count()):
            policy = QSizePolicy.Policy.Preferred if index == current else QSizePolicy.Policy.Ignored
            page = self.pages.widget(index)
            assert page is not None  # every index below count() holds a page
            page.setSizePolicy(policy, policy)

    def _drive_tab_index(self) -> int | None:
        """The drive shown inside stage 2's Drives tab (a layout of many drives), else None."""
        inner = self.stage2.findChild(QTabWidget, "driveTabs")
        return None if inner is None else inner.currentIndex()

    def retranslate_ui(self) -> bool:
        """Show the window in the newly installed language; False if that waits for stage 2's
        simulation in progress to end (it is not interrupted).

        Every text is set when a widget is built (forms come from the model's metadata), so the
        views are built again rather than each re-labelled; the session (document, undo
        history, runs, stage baselines) stays as it is, and what the views hold that is not
        in it goes across: a study under way goes on in the new Studies page, the Calibrate
        window is built again with its unsaved calibration, its result and a fit under way."""
        if self.controller.running:
            self._language_pending = True
            return False
        self._language_pending = False
        row = self.navigator.currentRow()
        scenario, tab = self.stage2.scenarios.current, self.stage2.tabs.currentIndex()
        drive = self._drive_tab_index()
        study = self.study_page.kept()
        monitor = self.monitor_page.kept()
        self.session.release_views()
        self.tools.close_catalog_window()
        self._rebuild_calibrate()
        # Out of the window at once (findChild must not meet them), deleted when idle; the new
        # menu bar replaces and deletes the old menus.
        central = self.takeCentralWidget()
        assert central is not None  # the splitter _build_views set
        central.deleteLater()
        self._build_views()
        self.stage2.scenarios.list.setCurrentRow(scenario)
        self.stage2.tabs.setCurrentIndex(tab)
        if drive is not None and (inner := self.stage2.findChild(QTabWidget, "driveTabs")) is not None:
            inner.setCurrentIndex(drive)
        self.study_page.restore(*study)
        self.monitor_page.restore(monitor)
        self.navigator.setCurrentRow(max(row, 0))
        self.update_states()  # the studies' states came back with restore, after the views' first
        return True

    def update_states(self) -> None:
        failed = [check.name for check in self.stage1.failed_checks]
        self.navigator.show_states([*self.stage_states(), self.study_page.state(), self.monitor_page.state()],
                                   [failed],
                                   self.stage3.failed_names())
        self.stage_states_changed.emit()

    def update_title(self) -> None:
        document = self.document
        where = document.path.name if document.path else self.tr("not saved yet")
        self.setWindowTitle(f"{document.project.name} ({where})[*] — AFC Studio")
        self.setWindowModified(document.dirty)

    # -- stage events --------------------------------------------------------------------
    def _on_design_applied(self) -> None:
        self.session.design_applied()
        self.statusBar().showMessage(
            self.tr("The catalog selection is in the project: stage 2 starts from it."), 5000
        )

    def _on_run_started(self, scenario: str) -> None:
        self.statusBar().showMessage(self.tr("Simulating {scenario}…").format(scenario=scenario))

    def _on_run_ended(self, _run: EvaluatedRun | None) -> None:
        self.statusBar().showMessage(self.stage2.status.text(), 8000)
        self.update_states()
        if self._language_pending:
            # After the other handlers of this run's end: the views are rebuilt.
            QTimer.singleShot(0, self.retranslate_ui)

    def _on_page_ended(self, text: str) -> None:
        self.statusBar().showMessage(text, 8000)

    # -- reports (the window's signals and state of the report being written) -------------
    def export_report(self) -> None:
        self.exports.export_report()

    @property
    def _report(self) -> object | None:
        """The progress dialog of the report being written, None when none is."""
        return self.exports.dialog

    # -- calibration ---------------------------------------------------------------------
    def show_calibrate(self) -> CalibratePage:
        """Tools ▸ Calibrate…: the Calibrate page, a window of its own on the session."""
        if self.calibrate_page is None:
            self.calibrate_page = CalibratePage(self.session, self)
            self.calibrate_page.setWindowFlag(Qt.WindowType.Window)
        self.calibrate_page.show()
        if QGuiApplication.platformName() != "offscreen":  # which has no window stack to raise in
            self.calibrate_page.raise_()
        return self.calibrate_page

    def open_stored(self) -> None:
        """File ▸ Open Recording or Stored Run…: stage 3, which asks for the file."""
        self.navigator.setCurrentRow(2)
        self.stage3.open_stored_dialog()

    def load_measured(self) -> None:
        """Tools ▸ Overlay measured CSV…: a measured series on the plots of stages 2 and 3."""
        from afc_studio.qt.measured_dialog import MeasuredDialog

        dialog = MeasuredDialog(self.document.project, self.document.path, self)
        if dialog.choose_file() and dialog.exec():
            try:
                _target, measured = dialog.result_target(set())
            except ValueError as exc:
                self.statusBar().showMessage(str(exc), 8000)
                return
            self.session.measured.set(measured)

    def _rebuild_calibrate(self) -> None:
        """The Calibrate window in the installed language, where and as it was, showing what
        the one it replaces showed (nothing of it saved or lost)."""
        old = self.calibrate_page
        if old is None:
            return
        state, geometry, visible = old.kept(), old.geometry(), old.isVisible()
        self.calibrate_page = None
        self.close_calibrate_page(old)
        page = self.calibrate_page = CalibratePage(self.session, self)
        page.setWindowFlag(Qt.WindowType.Window)
        page.restore(state)
        page.setGeometry(geometry)
        page.setVisible(visible)

    def close_calibrate(self) -> None:
        """Close the Calibrate page (its fit stopped): the window closes."""
        if self.calibrate_page is not None:
            self.close_calibrate_page(self.calibrate_page)
            self.calibrate_page = None

    @staticmethod
    def close_calibrate_page(page: CalibratePage) -> None:
        page.shutdown()
        page.close()
        page.deleteLater()

    # -- closing -------------------------------------------------------------------------
    def closeEvent(self, event: QCloseEvent) -> None:
        if not self.files.confirm_discard():
            event.ignore()
            return
        self.controller.shutdown()
        self.session.opening.shutdown()  # a store being opened: its thread ended first
        self.session.close_runs()
        self.study_page.shutdown()
        self.monitor_page.shutdown()
        self.close_calibrate()
        if self.engine_warmer is not None:
            self.engine_warmer.shutdown()
        self.exports.close()
        self.files.close()
        self.tools.close()
        event.accept()
