"""Exports from the window: the evaluated run's data, and the report written on the task runner
(drawing its figures takes seconds) with a progress dialog that does not block the window."""

from __future__ import annotations

import csv
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

from PySide6.QtCore import QObject, Qt, Signal
from PySide6.QtWidgets import QFileDialog, QMessageBox, QProgressDialog, QTableWidget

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


def widget_cells(table: QTableWidget) -> tuple[list[str], list[list[Any]]]:
    """The header and the cells of a table widget; a cell that reads as a number is one."""
    heads = [table.horizontalHeaderItem(c).text() if table.horizontalHeaderItem(c) else ""
             for c in range(table.columnCount())]
    rows = []
    for r in range(table.rowCount()):
        row: list[Any] = []
        for c in range(table.columnCount()):
            item = table.item(r, c)
            text = item.text() if item is not None else ""
            try:
                row.append(float(text.replace("−", "-")))
            except ValueError:
                row.append(text)
        rows.append(row)
    return heads, rows


def write_widget_table(table: QTableWidget, path: str) -> None:
    """The cells of ``table`` to ``path``: an Excel workbook (.xlsx) or CSV (otherwise), atomic;
    text cells that a spreadsheet would take for formulas are neutralised in both."""
    from afc_studio.atomic import atomic_output
    from afc_studio.catalog.files import neutralise
    from afc_studio.workbook import Sheet, write_workbook

    heads, rows = widget_cells(table)
    if Path(path).suffix.lower() == ".xlsx":
        write_workbook(path, [Sheet(table.objectName() or "table", heads, rows)])
        return
    with atomic_output(path) as tmp, open(tmp, "w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow([neutralise(h) for h in heads])
        writer.writerows([[v if isinstance(v, float) else neutralise(v) for v in row] for row in rows])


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
            self.tr("Time series (*.csv);;MATLAB (*.mat);;Summary with evaluation (*.json);;"
                    "Excel workbook: summary, checks, time series (*.xlsx)"),
        )
        if not path or not self._writable(path, self.tr("Export failed")):
            return
        self._write(path, lambda: export_result(run.result, path, self.session.document.project))

    def export_design(self) -> None:
        """Ask for a file and write stage 1's design table, checks and selection as a workbook."""
        from afc_studio.report.workbook import selection_sheet, write_design_workbook

        project = self.session.document.project
        path, _ = QFileDialog.getSaveFileName(
            self.window, self.tr("Export design"), f"{safe_file_stem(project.name)}-design.xlsx",
            self.tr("Excel workbook (*.xlsx)"),
        )
        if not path or not self._writable(path, self.tr("Export failed")):
            return
        selection = getattr(self.window.stage1, "selection", None)
        extra = [selection_sheet(selection)] if selection is not None else []
        self._write(path, lambda: write_design_workbook(project, path, extra))

    def export_table(self, table: QTableWidget, caption: str, suggested: str) -> None:
        """Ask for a file and write the cells of ``table`` (its header row first) as CSV or Excel."""
        path, _ = QFileDialog.getSaveFileName(
            self.window, caption, suggested, self.tr("Excel workbook (*.xlsx);;CSV table (*.csv)"),
        )
        if path and self._writable(path, self.tr("Export failed")):
            self._write(path, lambda: write_widget_table(table, path))

    def _write(self, path: str, write: Callable[[], None]) -> None:
        """Run ``write``; a failure in a message box, success in the status bar."""
        try:
            write()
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
