"""Exports from the window: the evaluated run's data, and the report written on the task runner
(drawing its figures takes seconds) with a progress dialog that does not block the window."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import TYPE_CHECKING

from PySide6.QtCore import QObject, Qt, Signal
from PySide6.QtWidgets import QFileDialog, QMessageBox, QProgressDialog

from afc_studio.engine.result import SimulationResult
from afc_studio.outputs import OutputError, check_outputs, write_error
from afc_studio.project.model import Project
from afc_studio.qt.preferences import current_language
from afc_studio.qt.tasks import TaskState
from afc_studio.report.files import safe_file_stem

if TYPE_CHECKING:
    from afc_studio.qt.main_window import MainWindow


def report_task(
    state: TaskState, project: Project, results: Mapping[str, SimulationResult], path: str,
    language: str = "en",
) -> str:
    """Write the report of ``project`` and ``results`` to ``path`` in ``language`` (a task);
    returns the path. An ``OSError`` becomes the output policy's message (which says
    whether the disk is full)."""
    from afc_studio import report

    try:
        report.write_report(project, results, path, state.set_progress, language)
    except OSError as exc:
        raise ValueError(str(write_error("report", Path(path), exc))) from None
    return path


class Exports(QObject):
    """Run data and report exports of a window's session.

    Signals: ``report_finished(str)`` the report's path, once written; ``report_failed(str)``
    the message shown to the user."""

    report_finished = Signal(str)
    report_failed = Signal(str)

    def __init__(self, window: MainWindow) -> None:
        super().__init__(window)
        self.window = window
        self.session = window.session
        self.dialog: QProgressDialog | None = None  # while a report is being written
        reports = self.session.reports
        reports.progress.connect(self._on_report_progress)
        reports.finished.connect(self._on_report_finished)
        reports.failed.connect(self._on_report_failed)

    def export_run(self) -> None:
        from afc_studio.report.exports import export_result

        run = self.session.current_run
        if run is None:
            QMessageBox.information(
                self.window, self.tr("Export run"), self.tr("Run a scenario first (stage 2).")
            )
            return
        path, _ = QFileDialog.getSaveFileName(
            self.window,
            self.tr("Export run"),
            f"{safe_file_stem(run.scenario, 'run')}.csv",
            self.tr("Time series (*.csv);;MATLAB (*.mat);;Summary with evaluation (*.json)"),
        )
        if not path or not self._writable(path, self.tr("Export failed")):
            return
        try:
            export_result(run.result, path, self.session.document.project)
        except OSError as exc:
            QMessageBox.critical(self.window, self.tr("Export failed"),
                                 str(write_error("export", Path(path), exc)))
            return
        except ValueError as exc:
            QMessageBox.critical(self.window, self.tr("Export failed"), str(exc))
            return
        self.window.statusBar().showMessage(self.tr("Exported {path}").format(path=path), 5000)

    def export_report(self) -> None:
        """Ask for a file and write the report in the background."""
        if self.dialog is not None:
            self.dialog.raise_()
            self.window.statusBar().showMessage(
                self.tr("A report is being written; wait for it first."), 5000
            )
            return
        path, _ = QFileDialog.getSaveFileName(
            self.window,
            self.tr("Write report"),
            f"{safe_file_stem(self.session.document.project.name)}.pdf",
            "PDF (*.pdf);;HTML (*.html)",
        )
        if path and self._writable(path, self.tr("Report failed")):
            self.write_report_in_background(path)

    def _writable(self, path: str, title: str) -> bool:
        """The output policy for a file chosen in a dialog: its folder writable, and not the
        project's own file; else a message box and False."""
        project_file = self.session.document.path
        try:
            check_outputs({"file": Path(path)}, () if project_file is None else (project_file,))
        except OutputError as exc:
            QMessageBox.critical(self.window, title, str(exc))
            return False
        return True

    def write_report_in_background(self, path: str) -> None:
        """Write the report of the project and this session's runs to ``path`` off the GUI
        thread; ``report_finished`` or ``report_failed`` follows."""
        dialog = QProgressDialog(self.tr("Writing the report…"), "", 0, 100, self.window)
        dialog.setObjectName("reportProgress")
        dialog.setWindowTitle(self.tr("Write report"))
        dialog.setCancelButton(None)  # a half-written report is never left behind; nothing to cancel
        dialog.setWindowModality(Qt.WindowModality.NonModal)  # the project stays usable meanwhile
        dialog.setMinimumDuration(0)
        dialog.setAutoClose(False)
        dialog.setAutoReset(False)
        self.dialog = dialog
        dialog.show()
        # A cancelled or failed run is no result to hand over: only finished runs are reported.
        results = {name: run.result for name, run in self.session.runs.items()
                   if run.result.meta.get("status", "finished") == "finished"}
        self.session.reports.start(report_task, self.session.document.project, results, path,
                                   current_language())  # the report speaks the interface's language
        self.window.statusBar().showMessage(self.tr("Writing the report…"))

    def _on_report_progress(self, fraction: float, step: str) -> None:
        if self.dialog is not None:
            self.dialog.setValue(round(100 * fraction))
            self.dialog.setLabelText(self.tr("Writing the report: {step}").format(step=step))

    def _end_report(self) -> None:
        if self.dialog is not None:
            self.dialog.close()
            self.dialog.deleteLater()
            self.dialog = None

    def _on_report_finished(self, path: str) -> None:
        self._end_report()
        self.window.statusBar().showMessage(self.tr("Wrote {path}").format(path=path), 5000)
        self.report_finished.emit(path)

    def _on_report_failed(self, message: str) -> None:
        self._end_report()
        self.window.statusBar().clearMessage()
        QMessageBox.critical(self.window, self.tr("Report failed"), message)
        self.report_failed.emit(message)

    def close(self) -> None:
        """At window close: a report being written is finished first (a thread left running
        would crash the interpreter's exit)."""
        self.session.reports.shutdown(timeout_ms=120_000)
        self._end_report()
