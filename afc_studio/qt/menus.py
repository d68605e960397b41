"""The window's menu bar: File, Edit, Stage, Tools, Settings and Help, on the window's helpers.

Built again with the views in another language: ``setMenuBar`` deletes the previous bar with
its menus and actions, and every action is owned by its menu, so no stale shortcut is left.
Its texts are translated in the context ``MainMenuBar``."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QCoreApplication
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import QMenu, QMenuBar

from afc_studio.qt.navigator import STAGES

if TYPE_CHECKING:
    from afc_studio.qt.main_window import MainWindow

Keys = QKeySequence.StandardKey


def add_action(
    menu: QMenu, text: str, slot: Callable[..., Any], shortcut: Any = None, tip: str = ""
) -> QAction:
    action = QAction(text, menu)
    if shortcut is not None:
        action.setShortcut(QKeySequence(shortcut))
    if tip:
        action.setStatusTip(tip)
    action.triggered.connect(slot)
    menu.addAction(action)
    return action


class MainMenuBar(QMenuBar):
    """The menus of ``window`` in the installed language, on the window's helpers."""

    def __init__(self, window: MainWindow) -> None:
        super().__init__(window)
        self._build(window)

    def _build(self, window: MainWindow) -> None:
        self._file_menu(window, self.addMenu(self.tr("&File")))
        self._edit_menu(window, self.addMenu(self.tr("&Edit")))
        stage = self.addMenu(self.tr("Sta&ge"))
        for index, name in enumerate(STAGES):
            add_action(
                stage,
                f"&{index + 1} {QCoreApplication.translate('MainWindow', name)}",
                lambda _c=False, i=index: window.navigator.setCurrentRow(i),
                f"Ctrl+{index + 1}",
            )
        tools = self.addMenu(self.tr("&Tools"))
        add_action(
            tools,
            self.tr("&Catalog…"),
            window.tools.show_catalog,
            "Ctrl+Shift+K",
            self.tr("Browse, add, edit and import components"),
        )
        add_action(
            tools,
            self.tr("C&alibrate…"),
            window.show_calibrate,
            "Ctrl+Shift+L",
            self.tr("Fit unknown parameters to published or measured figures (from the stage 2 runs)"),
        )
        add_action(
            tools,
            self.tr("&Overlay measured CSV…"),
            window.load_measured,
            tip=self.tr("Show a measured series as dashed curves on the stage 2 and stage 3 plots"),
        )
        add_action(tools, self.tr("Clear measured overlay"), lambda: window.session.measured.set(None))
        settings_menu = self.addMenu(self.tr("&Settings"))
        add_action(
            settings_menu,
            self.tr("&Preferences…"),
            window.guide.show_preferences,
            Keys.Preferences,
            self.tr("Language of the interface"),
        )
        self._help_menu(window, self.addMenu(self.tr("&Help")))

    def _file_menu(self, window: MainWindow, menu: QMenu) -> None:
        files = window.files
        add_action(
            menu,
            self.tr("&New"),
            files.new_project,
            Keys.New,
            self.tr("A new project from the SGZ1000/2000 template"),
        )
        add_action(menu, self.tr("&Open…"), files.open_dialog, Keys.Open)
        recent = menu.addMenu(self.tr("Open &Recent"))
        recent.aboutToShow.connect(lambda: files.fill_recent(recent))
        add_action(menu, self.tr("Open Recor&ding or Stored Run…"), window.open_stored,
                   tip=self.tr("Evaluate a monitor recording or a stored run (.h5) in stage 3"))
        menu.addSeparator()
        add_action(menu, self.tr("&Save"), files.save, Keys.Save)
        add_action(menu, self.tr("Save &As…"), files.save_as, Keys.SaveAs)
        keep = add_action(
            menu, self.tr("Save the Runs' Time Series Too"),
            lambda checked: setattr(window.session, "keep_series", bool(checked)),
            tip=self.tr("Saving also writes every run's time series to name.runs.npz beside the "
                        "project (summaries are always saved)"))
        keep.setObjectName("keepSeriesAction")
        keep.setCheckable(True)
        keep.setChecked(window.session.keep_series)
        menu.aboutToShow.connect(lambda: keep.setChecked(window.session.keep_series))
        add_action(menu, self.tr("Project &Properties…"), files.show_properties,
                   tip=self.tr("Name, customer, site, revision, engineer: the report's title page"))
        export = menu.addMenu(self.tr("&Export"))
        add_action(
            export,
            self.tr("Run results (CSV, MAT, JSON summary or Excel)…"),
            window.exports.export_run,
            "Ctrl+E",
            self.tr("The evaluated run's time series or summary, by the file's extension"),
        )
        add_action(
            export,
            self.tr("Report (PDF or HTML)…"),
            window.exports.export_report,
            "Ctrl+Shift+E",
            self.tr("The project, its design and every run of this session"),
        )
        add_action(
            export,
            self.tr("Study table (Parquet, CSV or Excel)…"),
            lambda: window.study_page.ask_export_table(),
            tip=self.tr("The cases of the last design study with their figures"),
        )
        add_action(export, self.tr("Study plot (PNG or SVG)…"), lambda: window.study_page.ask_export_plot())
        add_action(
            export,
            self.tr("Design workbook (Excel)…"),
            window.exports.export_design,
            tip=self.tr("Stage 1's design table, its checks and the selection from the catalog"),
        )
        menu.addSeparator()
        add_action(menu, self.tr("&Quit"), window.close, Keys.Quit)

    def _edit_menu(self, window: MainWindow, menu: QMenu) -> None:
        stack = window.document.undo_stack
        undo = stack.createUndoAction(menu, self.tr("&Undo"))
        undo.setShortcut(Keys.Undo)
        redo = stack.createRedoAction(menu, self.tr("&Redo"))
        redo.setShortcut(Keys.Redo)
        menu.addAction(undo)
        menu.addAction(redo)
        window.undo_action, window.redo_action = undo, redo

    def _help_menu(self, window: MainWindow, menu: QMenu) -> None:
        guide = window.guide
        add_action(menu, self.tr("&Getting started"), lambda: guide.show_getting_started())
        add_action(menu, self.tr("&Model reference"), guide.show_model_reference, Keys.HelpContents)
        add_action(menu, self.tr("&About AFC Studio"), guide.show_about)
