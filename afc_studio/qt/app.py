"""Starting the graphical application."""

from __future__ import annotations

import contextlib
import sys
from pathlib import Path

from afc_studio import __version__, paths


def create_application(argv: list[str] | None = None):  # -> QApplication (lazy import)
    """The QApplication with AFC Studio's name, style and plot settings (one per process)."""
    from PySide6.QtWidgets import QApplication

    from afc_studio.qt.plots import configure_pyqtgraph

    app = QApplication.instance() or QApplication(argv if argv is not None else sys.argv[:1])
    app.setApplicationName("AFC Studio")
    app.setApplicationVersion(__version__)
    app.setOrganizationName("AFC Studio")
    app.setStyle("Fusion")
    style = paths.resources_dir() / "styles" / "afc-studio.qss"
    if style.is_file():
        app.setStyleSheet(style.read_text(encoding="utf-8"))
    configure_pyqtgraph()
    if getattr(app, "_afc_language_installed", None) is None:
        from afc_studio.qt import preferences

        # Once per process: a later call (tests, a second window) keeps the language chosen since.
        preferences.apply_stored_language()
        app._afc_language_installed = True
    if getattr(app, "_afc_garbage_collector", None) is None:
        # Python's cycle collector runs in whichever thread happens to allocate. Collecting
        # Qt widgets on the simulation thread deadlocks against the GUI thread, so collect on
        # a timer in the GUI thread only (the collector disables the automatic one).
        from pyqtgraph.util.garbage_collector import GarbageCollector

        app._afc_garbage_collector = GarbageCollector(interval=0.5)
    return app


def _say_why_qt_aborts() -> None:
    """Before Qt's own fatal "could not load the platform plugin" and abort, say it in our words
    (from what Qt said before it) and end with exit code 1 instead of a core dump."""
    import os

    from PySide6.QtCore import QtMsgType, qInstallMessageHandler

    from afc_studio.qt.platform_check import explain_fatal

    said: list[str] = []  # Qt's first messages: a platform plugin fails while the application starts

    def handler(kind: QtMsgType, _context: object, message: str) -> None:
        print(message, file=sys.stderr)
        if len(said) < 100:
            said.append(message)
        if kind == QtMsgType.QtFatalMsg and (explanation := explain_fatal(message, said)):
            print(explanation, file=sys.stderr, flush=True)
            os._exit(1)  # Qt would abort(); nothing of ours has started that needs cleaning up

    qInstallMessageHandler(handler)


def run_gui(project_path: Path | None) -> int:
    """Open the main window on ``project_path`` (the example project when None); exit code
    (1 with the reason on standard error where this machine cannot show a window)."""
    from afc_studio.qt.platform_check import platform_problem

    if problem := platform_problem():
        print(problem, file=sys.stderr)
        return 1
    _say_why_qt_aborts()
    from PySide6.QtCore import QCoreApplication
    from PySide6.QtWidgets import QMessageBox

    from afc_studio.project.io import ProjectError, load_project
    from afc_studio.qt.engine_warm import EngineWarmer
    from afc_studio.qt.main_window import MainWindow
    from afc_studio.qt.run_store import runs_folder

    app = create_application()
    with contextlib.suppress(OSError):  # no data folder: the first run says so
        runs_folder()  # this session's folder for its runs; crashed sessions' stores go
    path = project_path or paths.example_project()
    try:
        project = load_project(path)
    except ProjectError as exc:
        QMessageBox.critical(
            None,
            QCoreApplication.translate("MainWindow", "Cannot open the project"),
            f"{exc}\n\n" + QCoreApplication.translate("MainWindow", "The example project opens instead."),
        )
        path = paths.example_project()
        project = load_project(path)
    # The shipped example is read-only data: editing it starts a new, unsaved file.
    window = MainWindow(project, None if path == paths.example_project() else Path(path).resolve())
    window.show()
    # The engine compiled while the window waits for the user, if its cache lacks it.
    window.engine_warmer = EngineWarmer(window.statusBar(), window)
    window.engine_warmer.start_when_idle()
    if not window.files.offer_recovery():
        window.guide.offer_getting_started()
    return int(app.exec())
