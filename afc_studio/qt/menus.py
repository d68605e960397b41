"""The window's menu bar: File, Edit, Stage, Tools, Settings and Help, on the window's helpers.

Built again with the views in another language: ``setMenuBar`` deletes the previous bar with
its menus and actions, and every action is owned by its menu, so no stale shortcut is left."""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, Any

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


def build_menus(window: MainWindow) -> None:
    """A new menu bar for ``window`` in the installed language."""
    bar = QMenuBar(window)
    window.setMenuBar(bar)
    _file_menu(window, bar.addMenu(window.tr("&File")))
    _edit_menu(window, bar.addMenu(window.tr("&Edit")))
    stage = bar.addMenu(window.tr("&Stage"))
    for index, name in enumerate(STAGES):
        add_action(
            stage,
            f"&{index + 1} {window.tr(name)}",
            lambda _c=False, i=index: window.navigator.setCurrentRow(i),
            f"Ctrl+{index + 1}",
        )
    tools = bar.addMenu(window.tr("&Tools"))
    add_action(
        tools,
        window.tr("&Catalog…"),
        window.tools.show_catalog,
        "Ctrl+Shift+K",
        window.tr("Browse, add, edit and import components"),
    )
    settings_menu = bar.addMenu(window.tr("Setti&ngs"))
    add_action(
        settings_menu,
        window.tr("&Preferences…"),
        window.guide.show_preferences,
        Keys.Preferences,
        window.tr("Language of the interface"),
    )
    _help_menu(window, bar.addMenu(window.tr("&Help")))


def _file_menu(window: MainWindow, menu: QMenu) -> None:
    files = window.files
    add_action(
        menu,
        window.tr("&New"),
        files.new_project,
        Keys.New,
        window.tr("A new project from the SGZ1000/2000 template"),
    )
    add_action(menu, window.tr("&Open…"), files.open_dialog, Keys.Open)
    recent = menu.addMenu(window.tr("Open &Recent"))
    recent.aboutToShow.connect(lambda: files.fill_recent(recent))
    menu.addSeparator()
    add_action(menu, window.tr("&Save"), files.save, Keys.Save)
    add_action(menu, window.tr("Save &As…"), files.save_as, Keys.SaveAs)
    export = menu.addMenu(window.tr("&Export"))
    add_action(
        export,
        window.tr("Run results (CSV, MAT or JSON summary)…"),
        window.exports.export_run,
        "Ctrl+E",
        window.tr("The evaluated run's time series or summary, by the file's extension"),
    )
    add_action(
        export,
        window.tr("Report (PDF or HTML)…"),
        window.exports.export_report,
        "Ctrl+Shift+E",
        window.tr("The project, its design and every run of this session"),
    )
    menu.addSeparator()
    add_action(menu, window.tr("&Quit"), window.close, Keys.Quit)


def _edit_menu(window: MainWindow, menu: QMenu) -> None:
    stack = window.document.undo_stack
    undo = stack.createUndoAction(menu, window.tr("&Undo"))
    undo.setShortcut(Keys.Undo)
    redo = stack.createRedoAction(menu, window.tr("&Redo"))
    redo.setShortcut(Keys.Redo)
    menu.addAction(undo)
    menu.addAction(redo)
    window.undo_action, window.redo_action = undo, redo


def _help_menu(window: MainWindow, menu: QMenu) -> None:
    guide = window.guide
    add_action(menu, window.tr("&Getting started"), lambda: guide.show_getting_started())
    add_action(menu, window.tr("&Model reference"), guide.show_model_reference, Keys.HelpContents)
    add_action(menu, window.tr("&About AFC Studio"), guide.show_about)
