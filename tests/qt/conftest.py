"""GUI test fixtures: offscreen windows on the example project, Qt warnings fail the test."""

from __future__ import annotations

import gc
from collections.abc import Iterator

import pytest
from PySide6.QtCore import QEvent, QtMsgType
from PySide6.QtWidgets import QApplication

from afc_studio.project import load_project
from afc_studio.project.model import Project
from afc_studio.qt.app import create_application
from afc_studio.qt.main_window import MainWindow

# The offscreen platform cannot pass size hints to a window manager it does not have; that
# message says nothing about our code.
HARMLESS = ("This plugin does not support propagateSizeHints()",)


@pytest.fixture(autouse=True)
def qt_warnings_fail(qtlog: pytest.FixtureRequest) -> Iterator[None]:
    yield
    bad = [
        r.message
        for r in qtlog.records
        if r.type in (QtMsgType.QtWarningMsg, QtMsgType.QtCriticalMsg, QtMsgType.QtFatalMsg)
        and not r.message.startswith(HARMLESS)
    ]
    assert not bad, f"Qt warnings: {bad}"


@pytest.fixture(autouse=True)
def no_unexpected_dialogs(monkeypatch: pytest.MonkeyPatch) -> None:
    """A modal dialog nobody answers would hang the run: fail instead. Tests that expect a
    dialog patch it again with their answer."""
    from PySide6.QtWidgets import QFileDialog, QInputDialog, QMessageBox

    def unexpected(*args, **kwargs):
        raise AssertionError(f"unexpected dialog: {args[1:3]}")

    for name in ("question", "warning", "critical", "information", "about"):
        monkeypatch.setattr(QMessageBox, name, unexpected)
    monkeypatch.setattr(QInputDialog, "getText", unexpected)
    monkeypatch.setattr(QFileDialog, "getOpenFileName", unexpected)
    monkeypatch.setattr(QFileDialog, "getSaveFileName", unexpected)


@pytest.fixture
def example(example_path) -> Project:
    return load_project(example_path)


@pytest.fixture
def short_project(example: Project) -> Project:
    """The example with its scenarios cut to 12 s, so runs finish quickly."""
    data = example.model_dump()
    for scenario in data["scenarios"]:
        scenario["duration_s"] = 12.0
        if scenario.get("jam"):
            scenario["jam"]["time_s"] = 8.0
    return Project.model_validate(data)


@pytest.fixture
def make_window(qtbot):
    """Factory of main windows; closed without prompts at the end of the test.

    Not registered with ``qtbot.addWidget``: pytest-qt closes those before fixtures tear down,
    which would ask about unsaved changes."""
    create_application()
    windows: list[MainWindow] = []

    def make(project: Project | None = None, path=None) -> MainWindow:
        window = MainWindow(project, path)
        window.show()
        windows.append(window)
        return window

    yield make
    while windows:
        _close(windows.pop())
    # Free the windows here, on the GUI thread, not in a later test's simulation thread.
    QApplication.sendPostedEvents(None, QEvent.Type.DeferredDelete)
    gc.collect()


def _close(window: MainWindow) -> None:
    """Close a test's window without prompts (in a function: no local keeps it alive)."""
    window.controller.shutdown()
    window.document.undo_stack.setClean()
    window.close()
    window.deleteLater()


@pytest.fixture
def type_text(qtbot):
    """Type into the line edit called ``name`` (its field path) as a user would."""
    from PySide6.QtWidgets import QLineEdit

    def type_into(window, name: str, text: str) -> QLineEdit:
        editor = window.findChild(QLineEdit, name)
        assert editor is not None, name
        editor.setFocus()
        editor.selectAll()
        qtbot.keyClicks(editor, text)
        return editor

    return type_into
