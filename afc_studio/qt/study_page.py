"""The *Design studies* page (the navigator's fourth stage): the project's studies, the study
editor, running a study on a local pool or a Dask cluster with the results table and the plot
filling as cases finish, the summary, exports, and opening a case as a run in stages 2 and 3.

The study runs as a generator task on the page's :class:`~afc_studio.qt.tasks.TaskRunner`:
each :class:`~afc_studio.study.CaseResult` that :meth:`StudyRun.run` yields reaches the GUI
thread as a partial result; Cancel asks the run to stop at its next result, so the finished
cases stay in the table.

The cases that arrive are shown together, at most every :data:`FLUSH_INTERVAL_MS` (the rows
in one go, the plot's curves moved at most every :data:`REDRAW_INTERVAL_S`): on a machine whose
cores the workers fill, a redraw per case took the workers' time and let the cases queue up
behind the GUI. The progress counts the rows shown. The local pool stays up between runs (its
workers have the engine loaded); a Dask scheduler is connected to on the task's thread, so an
unreachable one leaves the window responsive until the connection times out.
"""

from __future__ import annotations

import math
import textwrap
import time
from collections.abc import Callable, Generator
from pathlib import Path
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt, QTimer, Signal
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QFileDialog,
    QGridLayout,
    QHBoxLayout,
    QLabel,
    QLineEdit,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QScrollArea,
    QSpinBox,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.project.model import Project
from afc_studio.project.study import Study
from afc_studio.qt.forms import format_number
from afc_studio.qt.preferences import catalog_text
from afc_studio.qt.session import DONE, NOT_STARTED, OUT_OF_DATE, RUNNING, Session, run_basis
from afc_studio.qt.study_editor import StudyEditor, StudyList
from afc_studio.qt.study_fields import figure_label, parameter_label
from afc_studio.qt.study_plot import StudyPlot
from afc_studio.qt.tasks import TaskCancelled, TaskRunner, TaskState
from afc_studio.study import CaseResult, Executor, StudyInputError, StudyRun, default_cache_dir, make_executor
from afc_studio.study import results as study_results
from afc_studio.study.cases import apply_case, scenario_index
from afc_studio.study.executor import max_workers, resolve_scheduler
from afc_studio.study.optimise import best_case
from afc_studio.study.results import parameter_unit

TABLE_FILTER = QT_TRANSLATE_NOOP("StudyPage",
                                 "Parquet table (*.parquet);;CSV table (*.csv);;Excel workbook (*.xlsx)")
PLOT_FILTER = QT_TRANSLATE_NOOP("StudyPage", "PNG image (*.png);;SVG drawing (*.svg)")
HEADER_WIDTH = 16  # characters a line of a column's header
REDRAW_INTERVAL_S = 0.3  # a study of many quick cases redraws its plot at most this often
FLUSH_INTERVAL_MS = 100  # the cases that arrived are added to the table at most this often
CONNECT_TIMEOUT_S = 10.0  # a Dask scheduler that does not answer within this is unreachable
CONNECTED = "connected"  # the task's progress text once its executor is made
FAILED_COLOUR = QColor("#fdecea")
ExecutorFactory = Callable[[int, str], Executor]


class SchedulerUnreachableError(OSError):
    """The study's executor could not be made: its Dask scheduler did not answer."""


def study_task(
    state: TaskState, run: StudyRun, connect: Callable[[], Executor] | None = None
) -> Generator[CaseResult, None, StudyRun]:
    """Yield each case as it finishes; the run when it ends (finished or cancelled).
    ``connect`` makes the run's executor here, on the task's thread (a Dask client waits for
    its scheduler), reports :data:`CONNECTED`, and closes it when the run ends."""
    if connect is not None:
        try:
            run.executor = connect()
        except Exception as exc:  # whatever the client raised: the scheduler is not usable
            raise SchedulerUnreachableError(f"{type(exc).__name__}: {exc}") from exc
        state.set_progress(0.0, CONNECTED)
    cases = run.run()
    try:
        yield from cases
    except TaskCancelled:  # the window closes: stop the workers, keep what is done
        run.cancel()
        cases.close()
    finally:
        if connect is not None and run.executor is not None:
            run.executor.close()
    return run


def case_name(study: Study, result: CaseResult) -> str:
    """The run's name in stages 2 and 3: which study and which case."""
    return f"{study.name} · case {result.index}"


def study_basis(project: Project, name: str) -> dict[str, Any]:
    """What the state of study ``name`` depends on: the inputs of its runs (the design and the
    scenarios, not the other studies nor the objectives) and its own definition."""
    study = next((s for s in project.studies if s.name == name), None)
    return {**run_basis(project), "study_name": name,
            "study": None if study is None else study.model_dump()}


def case_project(project: Project, study: Study, result: CaseResult) -> Project:
    """``project`` with the case's values, its base scenario named after the case (the
    studies left out: the case is one run, not a study)."""
    index = scenario_index(project, study.scenario)
    changed = apply_case(
        project.model_dump(mode="json"), index, [p.path for p in study.parameters], result.values
    )
    data = changed.model_dump(mode="json")
    data["scenarios"][index]["name"] = case_name(study, result)
    data["studies"] = []
    return Project.model_validate(data)


def _share(indices: dict[str, float]) -> float:
    """A parameter's share of a figure's variance: the regression's, else Sobol's total index."""
    return indices.get("share", indices.get("ST", 0.0))


class _NumberItem(QTableWidgetItem):
    """A table cell that sorts by its number (NaN last)."""

    def __init__(self, value: float, text: str) -> None:
        super().__init__(text)
        self.value = value

    def __lt__(self, other: QTableWidgetItem) -> bool:
        mine, theirs = self.value, getattr(other, "value", math.inf)
        return (math.isnan(theirs) and not math.isnan(mine)) or mine < theirs


class StudyPage(QWidget):
    """The design studies of the session's project.

    Signals: ``case_finished(CaseResult)`` a case is in the table; ``study_ended(str)``
    finished, cancelled or failed (the status text); ``open_stage(int)`` show that stage
    (0-based) — stage 2 while a case runs, stage 3 once it is evaluated.
    """

    case_finished = Signal(object)
    study_ended = Signal(str)
    open_stage = Signal(int)

    def __init__(self, session: Session, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("studyPage")
        self.session = session
        self.document = session.document
        self.runner = TaskRunner("study", self)
        self.connect_timeout_s = CONNECT_TIMEOUT_S
        self.executor_factory: ExecutorFactory = self.make_executor
        # The local pool kept between runs, and what it was made from (factory, workers).
        self._pool: Executor | None = None
        self._pool_key: tuple[ExecutorFactory, int] | None = None
        self._connecting = ""  # the scheduler being connected to
        self._arrived: list[CaseResult] = []  # cases not in the table yet
        self._flush = QTimer(self)
        self._flush.setSingleShot(True)
        self._flush.timeout.connect(self._show_arrived)
        self.cache_dir: Path | None = default_cache_dir()
        self.run: StudyRun | None = None
        self.results: list[CaseResult] = []
        self._basis: dict[str, Any] | None = None  # the inputs the last study ran on
        self._pending_case: str | None = None
        self._last_redraw = 0.0
        self._plot_behind = False  # rows in the table that the plot does not show yet
        self.studies = StudyList(self.document)
        self.editor = StudyEditor(self.document)
        self.plot = StudyPlot(lambda: self.document.project.drive_names)
        self._build()
        self.studies.current_changed.connect(self._on_study_chosen)
        self.document.changed.connect(self._on_document_changed)
        self._connect_runner()
        session.runs_changed.connect(self._on_run_added)
        self._on_study_chosen(self.studies.current)

    def make_executor(self, workers: int, scheduler: str) -> Executor:
        """The executor of a run (the default ``executor_factory``): a local pool of
        ``workers`` processes, or a Dask client on ``scheduler`` (it waits up to
        ``connect_timeout_s`` for it)."""
        return make_executor(workers, scheduler or None, timeout_s=self.connect_timeout_s)

    @property
    def running(self) -> bool:
        return self.runner.running

    @property
    def study(self) -> Study | None:
        return self.editor.study

    def state(self) -> str:
        """The stage's state: not started, running, done, or out of date once the inputs the
        last study ran on changed."""
        if self.running:
            return RUNNING
        if self._basis is None:
            return NOT_STARTED
        return DONE if study_basis(self.document.project, self._basis["study_name"]) == self._basis \
            else OUT_OF_DATE

    def _connect_runner(self) -> None:
        self.runner.yielded.connect(self._on_case)
        self.runner.finished.connect(self._on_finished)
        self.runner.failed.connect(self._on_failed)
        self.runner.cancelled.connect(self._on_finished)
        self.runner.progress.connect(self._on_task_progress)

    def kept(self) -> tuple[int, StudyRun | None, list[CaseResult], dict[str, Any] | None,
                            TaskRunner | None, tuple[Any, ...]]:
        """What a rebuilt page (another language) takes over: the study shown, its last run,
        the runner of a study under way (this page lets go of it: the study goes on) and the
        local pool."""
        runner = None
        if self.runner.running:
            for signal in (self.runner.yielded, self.runner.finished, self.runner.failed,
                           self.runner.cancelled, self.runner.progress):
                signal.disconnect()
            runner, self.runner = self.runner, TaskRunner("study", self)
        pool = (self._pool, self._pool_key)
        self._pool = self._pool_key = None  # the new page's now
        return self.studies.current, self.run, self.results, self._basis, runner, pool

    def restore(
        self, row: int, run: StudyRun | None, results: list[CaseResult], basis: dict[str, Any] | None,
        runner: TaskRunner | None = None, pool: tuple[Any, ...] = (None, None),
    ) -> None:
        self.run, self.results, self._basis = run, results, basis
        self._pool, self._pool_key = pool
        if runner is not None:
            self.runner.deleteLater()
            self.runner = runner
            runner.setParent(self)
            self._connect_runner()
        self.studies.list.setCurrentRow(row)
        self._on_study_chosen(self.studies.current)
        if self.running and run is not None:  # the cases so far, and the progress
            self._show_results(run.study)
            self._show_progress(run)

    # -- building ----------------------------------------------------------------------
    def _build(self) -> None:
        left = QWidget()
        column = QVBoxLayout(left)
        column.addWidget(QLabel(self.tr("<b>Studies of the project</b>")))
        self.studies.setMaximumHeight(120)
        column.addWidget(self.studies)
        scroll = QScrollArea()
        scroll.setWidgetResizable(True)
        scroll.setWidget(self.editor)
        column.addWidget(scroll, 1)
        right = QWidget()
        side = QVBoxLayout(right)
        side.addLayout(self._run_bar())
        results = QSplitter(Qt.Orientation.Vertical)
        results.addWidget(self.plot)
        results.addWidget(self._results_box())
        results.setStretchFactor(0, 3)
        results.setStretchFactor(1, 2)
        results.setSizes([560, 340])  # room for a dozen cases under the plot
        side.addWidget(results, 1)
        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(left)
        splitter.addWidget(right)
        splitter.setStretchFactor(1, 1)
        splitter.setSizes([520, 880])
        layout = QVBoxLayout(self)
        layout.addWidget(splitter)

    def _run_bar(self) -> QGridLayout:
        self.workers = QSpinBox()
        self.workers.setRange(1, max_workers())  # one case fills a core; more is a cluster's job
        self.workers.setValue(min(2, max_workers()))
        self.workers.setToolTip(self.tr("Processes of the local pool"))
        self.scheduler = QLineEdit()
        self.scheduler.setPlaceholderText(self.tr("tcp://host:8786 or a scheduler file (empty: local pool)"))
        self.elements = QSpinBox()
        self.elements.setRange(0, 2000)
        self.elements.setSpecialValueText(self.tr("project's"))
        self.elements.setToolTip(self.tr("Control volumes of each run (0: the project's)"))
        self.run_button = QPushButton(self.tr("Run study"))
        self.run_button.setObjectName("runStudyButton")
        self.run_button.clicked.connect(self.start)
        self.cancel_button = QPushButton(self.tr("Cancel"))
        self.cancel_button.setEnabled(False)
        self.cancel_button.clicked.connect(self.cancel)
        self.progress = QProgressBar()
        self.progress.setFormat(self.tr("%v of %m cases"))
        self.status = QLabel(self.tr("Pick a study and press Run study."))
        self.status.setObjectName("studyStatus")
        self.status.setWordWrap(True)
        grid = QGridLayout()
        grid.addWidget(QLabel(self.tr("Local workers")), 0, 0)
        grid.addWidget(self.workers, 0, 1)
        grid.addWidget(QLabel(self.tr("or Dask scheduler")), 0, 2)
        grid.addWidget(self.scheduler, 0, 3)
        grid.addWidget(QLabel(self.tr("Control volumes")), 0, 4)
        grid.addWidget(self.elements, 0, 5)
        grid.addWidget(self.run_button, 0, 6)
        grid.addWidget(self.cancel_button, 0, 7)
        grid.addWidget(self.progress, 1, 0, 1, 8)
        grid.addWidget(self.status, 2, 0, 1, 8)
        grid.setColumnStretch(3, 1)
        return grid

    def _results_box(self) -> QWidget:
        box = QWidget()
        layout = QVBoxLayout(box)
        layout.setContentsMargins(0, 0, 0, 0)
        self.table = QTableWidget()
        self.table.setObjectName("studyTable")
        self.table.setSortingEnabled(True)
        self.table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        self.table.setSelectionBehavior(QTableWidget.SelectionBehavior.SelectRows)
        self.table.verticalHeader().setVisible(False)
        self.table.horizontalHeader().setMaximumSectionSize(280)  # a long message is in the tooltip
        self.table.setToolTip(self.tr("Double-click a case to open it as a run in stages 2 and 3"))
        self.table.cellDoubleClicked.connect(lambda row, _col: self.open_case(self._row_result(row)))
        self.summary = QLabel()
        self.summary.setObjectName("studySummary")
        self.summary.setWordWrap(True)
        self.summary.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        export_table = QPushButton(self.tr("Export table…"))
        export_table.clicked.connect(self.ask_export_table)
        export_plot = QPushButton(self.tr("Export plot…"))
        export_plot.clicked.connect(self.ask_export_plot)
        buttons = QHBoxLayout()
        buttons.addWidget(self.summary, 1)
        buttons.addWidget(export_table)
        buttons.addWidget(export_plot)
        layout.addWidget(self.table, 1)
        layout.addLayout(buttons)
        return box

    # -- the study shown ---------------------------------------------------------------
    def _on_study_chosen(self, index: int) -> None:
        self.editor.set_index(index)
        if not self.running:
            study = self.study
            keep = self.run is not None and study is not None and self.run.study.name == study.name
            if not keep:
                self.run, self.results = None, []
            self._show_results(self.run.study if self.run is not None else study)
        self._update_buttons()

    def _on_document_changed(self, _path: object) -> None:
        self.studies.refresh()
        self.editor.refresh()
        self._update_buttons()

    def _update_buttons(self) -> None:
        self.run_button.setEnabled(not self.running and self.study is not None)
        self.cancel_button.setEnabled(self.running)

    def _columns(self, study: Study) -> list[str]:
        return [
            self.tr("Case"),
            *(parameter_label(p.path, names=self.document.project.drive_names) for p in study.parameters),
            *(figure_label(f.name, f.source) for f in study.figures),
            self.tr("Status"),
            self.tr("Message"),
            self.tr("Wall time (s)"),
        ]

    def _show_results(self, study: Study | None, fresh: bool = True) -> None:
        """The table from scratch and the plot (from scratch if ``fresh``: another study, or a
        new run; else the curves of the one shown moved, see :meth:`StudyPlot.show_results`)."""
        self.table.setSortingEnabled(False)
        self.table.clear()
        self.table.setRowCount(0)
        if study is not None:
            self.table.setColumnCount(len(self._columns(study)))
            # Wrapped headers: the labels are the fields' descriptions, often long.
            titles = self._columns(study)
            self.table.setHorizontalHeaderLabels([textwrap.fill(t, HEADER_WIDTH) for t in titles])
            for col, title in enumerate(titles):
                self.table.horizontalHeaderItem(col).setToolTip(title)
            for result in self.results:
                self._add_row(study, result)
            self.plot.show_results(study, self.results, fresh)
            self.table.resizeColumnsToContents()
        else:
            self.plot.clear()
        self.table.setSortingEnabled(True)
        finished = self.run is not None and not self.running
        self.summary.setText(self._summary_text() if finished else "")
        if finished and study is not None and study.optimisation is not None:
            self.plot.mark_best(study, best_case(study, self.results))

    def _add_row(self, study: Study, result: CaseResult) -> None:
        row = self.table.rowCount()
        self.table.insertRow(row)
        numbers = [
            float(result.index),
            *result.values,
            *(result.figures.get(f.name, math.nan) for f in study.figures),
        ]
        items: list[QTableWidgetItem] = [
            _NumberItem(v, "" if math.isnan(v) else format_number(v)) for v in numbers
        ]
        items[0].setData(Qt.ItemDataRole.UserRole, result)
        items += [
            QTableWidgetItem(self._status_text(result)),
            QTableWidgetItem(result.message),
            _NumberItem(result.wall_time_s, f"{result.wall_time_s:.2f}"),
        ]
        for col, item in enumerate(items):
            if result.status != "ok":
                item.setBackground(FAILED_COLOUR)
                item.setToolTip(result.message)
            self.table.setItem(row, col, item)

    def _status_text(self, result: CaseResult) -> str:
        text = {
            "ok": self.tr("ok"),
            "failed": self.tr("failed"),
            "error": self.tr("worker lost"),
            "cancelled": self.tr("cancelled"),
        }[result.status]
        if result.cached:
            text += self.tr(" (cached)")
        if result.origin == "optimisation":
            text += self.tr(", optimisation")
        return text

    def _row_result(self, row: int) -> CaseResult | None:
        item = self.table.item(row, 0)
        return item.data(Qt.ItemDataRole.UserRole) if item is not None else None

    # -- running -----------------------------------------------------------------------
    def start(self) -> bool:
        """Run the current study; False (and the reason shown) if it cannot start."""
        study = self.study
        if study is None or self.running:
            return False
        if self.document.invalid_inputs:
            self.status.setText(self.tr("Fix the marked inputs first."))
            return False
        project = self.document.project
        workers, scheduler = self.workers.value(), self.scheduler.text().strip()
        try:
            run = StudyRun(
                project,
                study,
                executor=None,
                elements=self.elements.value() or None,
                cache_dir=self.cache_dir,
            )
            if scheduler:
                resolve_scheduler(scheduler)  # a malformed address or file is refused here
            else:
                run.executor = self._local_pool(workers)
        except (StudyInputError, OSError, ValueError) as exc:
            self.status.setText(self.tr("The study cannot run: {message}").format(message=exc))
            return False
        if not self._confirm_long_study(run):
            return False
        self.run, self.results, self._basis = run, [], study_basis(project, study.name)
        self._arrived = []
        self._show_results(study)
        self.progress.setRange(0, len(run.cases))
        self.progress.setValue(0)
        self._connecting = scheduler
        if scheduler:
            self.status.setText(
                self.tr("Connecting to the Dask scheduler {address}…").format(address=scheduler)
            )
            factory = self.executor_factory
            self.runner.start(study_task, run, lambda: factory(workers, scheduler))
        else:
            self._show_running(run)
            self.runner.start(study_task, run)
        self._update_buttons()
        self.session.states_changed.emit()
        return True

    def _local_pool(self, workers: int) -> Executor:
        """The local pool of ``workers`` processes: the one kept from the last run if it has
        as many (its workers are up, the engine loaded), else a new one."""
        key = (self.executor_factory, workers)
        if self._pool is None or self._pool_key != key:
            self._close_pool()
            self._pool, self._pool_key = self.executor_factory(workers, ""), key
        return self._pool

    def _close_pool(self) -> None:
        if self._pool is not None:
            self._pool.close()
        self._pool = self._pool_key = None

    def _show_running(self, run: StudyRun) -> None:
        self.status.setText(
            self.tr("Running {name} ({count} cases)…").format(name=run.study.name, count=len(run.cases))
        )

    def _on_task_progress(self, _fraction: float, text: str) -> None:
        if text == CONNECTED and self.run is not None:
            self._connecting = ""
            self._show_running(self.run)

    def _confirm_long_study(self, run: StudyRun) -> bool:
        """Ask before a study estimated at more than CONFIRM_COMPUTE_S of computing."""
        from afc_studio.study.budget import CONFIRM_COMPUTE_S

        if run.estimate.compute_s <= CONFIRM_COMPUTE_S:
            return True
        answer = QMessageBox.question(
            self, self.tr("Long study"),
            self.tr("{name}: {estimate}. Run it?").format(name=run.study.name,
                                                          estimate=run.estimate.describe()))
        return answer == QMessageBox.StandardButton.Yes

    def cancel(self) -> None:
        """Stop at the next finished case; the finished cases stay."""
        if self.run is not None and self.running:
            self.run.cancel()
            self.status.setText(self.tr("Cancelling: waiting for the cases under way…"))

    def shutdown(self) -> None:
        """Stop the study and wait for its thread (at window close)."""
        if self.run is not None:
            self.run.cancel()
        self.runner.shutdown()
        self._flush.stop()
        self._close_pool()

    def _on_case(self, result: CaseResult) -> None:
        """A case arrived: shown with the others that arrive within FLUSH_INTERVAL_MS."""
        if self.run is None:
            return
        self._arrived.append(result)
        if not self._flush.isActive():
            self._flush.start(FLUSH_INTERVAL_MS)

    def _show_arrived(self, final: bool = False) -> None:
        """The cases that arrived since the last time: their rows, the progress, a signal
        each, and the plot once REDRAW_INTERVAL_S have passed since it was drawn (a later
        call draws it if not yet; none when ``final``: the run ended, the caller draws it)."""
        run, arrived = self.run, self._arrived
        if run is None:
            return
        self._arrived = []
        if arrived:
            self.results.extend(arrived)
            self.table.setUpdatesEnabled(False)
            self.table.setSortingEnabled(False)
            for result in arrived:
                self._add_row(run.study, result)
            self.table.setSortingEnabled(True)
            self.table.setUpdatesEnabled(True)
            self._show_progress(run)
            self._plot_behind = True
        wait_s = REDRAW_INTERVAL_S - (time.monotonic() - self._last_redraw)
        if final:
            self._plot_behind = False
        elif self._plot_behind and wait_s <= 0:
            self.plot.show_results(run.study, self.results, fresh=False)
            self._last_redraw = time.monotonic()
            self._plot_behind = False
        elif self._plot_behind and not self._flush.isActive():
            self._flush.start(math.ceil(wait_s * 1000))
        for result in arrived:
            self.case_finished.emit(result)

    def _show_progress(self, run: StudyRun) -> None:
        """The cases in the table of the run's cases so far (the run's own count runs ahead
        of what the GUI has shown)."""
        total = run.progress.total
        done = len(self.results)
        failed = sum(1 for r in self.results if r.status in ("failed", "error"))
        cached = sum(1 for r in self.results if r.cached)
        remaining = run.progress.remaining_s
        self.progress.setRange(0, max(total, 1))
        self.progress.setValue(done)
        left = (
            self.tr("time left unknown")
            if remaining is None
            else self.tr("about {s} s left").format(s=f"{remaining:.0f}")
        )
        self.status.setText(
            self.tr("{done} of {total} cases, {failed} failed, {cached} from the cache; {left}").format(
                done=done,
                total=total,
                failed=failed,
                cached=cached,
                left=left,
            )
        )

    def _on_finished(self, run: StudyRun | None) -> None:
        self._flush.stop()
        self._show_arrived(final=True)  # the signals of the cases not shown yet
        run = run or self.run
        if run is None:
            return
        if run.cancelled and run.executor is self._pool:
            self._close_pool()  # its workers may still run cancelled cases: a new pool next time
        self.run = run
        self.results = [r for r in run.ordered_results() if r.status != "cancelled"]
        self._show_results(run.study, fresh=False)
        progress = run.progress
        text = (
            self.tr("Cancelled: {done} of {total} cases finished, {failed} failed.")
            if run.cancelled
            else self.tr("Finished: {done} of {total} cases, {failed} failed, in {s} s.")
        )
        self.status.setText(
            text.format(
                done=progress.done,
                total=progress.total,
                failed=progress.failed,
                s=f"{progress.elapsed_s:.1f}",
            )
        )
        self._end(self.status.text())

    def _on_failed(self, message: str) -> None:
        self._flush.stop()
        self._show_arrived(final=True)
        if self.run is not None:
            self.plot.show_results(self.run.study, self.results, fresh=False)
        if self._connecting:
            text = self.tr("Cannot reach the Dask scheduler {address}: {message}").format(
                address=self._connecting, message=message)
        else:
            text = self.tr("The study stopped: {message}").format(message=message)
        self._connecting = ""
        self.status.setText(text)
        self._end(self.status.text())

    def _end(self, text: str) -> None:
        self._update_buttons()
        self.session.states_changed.emit()
        self.study_ended.emit(text)

    # -- summary -----------------------------------------------------------------------
    def _summary_text(self) -> str:
        """Best case, constraint violations and sensitivity of the last run, in a few lines."""
        assert self.run is not None
        study = self.run.study
        document = study_results.summary(self.run)
        names = self.document.project.drive_names
        lines = []
        best = document.get("best_case")
        if study.optimisation is not None:
            if best is None:
                lines.append(self.tr("No case meets the constraints."))
            else:
                values = ", ".join(
                    f"{parameter_label(p.path, False, names)} = "
                    f"{format_number(best[p.path])} {parameter_unit(p.path)}".rstrip()
                    for p in study.parameters
                )
                lines.append(self.tr("Best case {case}: {values}.").format(case=best["case"], values=values))
            report = document.get("optimisation") or {}
            if report.get("message"):
                message = catalog_text(report["message"])
                lines.append(self.tr("Optimisation: {message}.").format(message=message))
            violated = {v["case"] for v in document.get("constraint_violations", [])}
            lines.append(self.tr("{count} cases violate a constraint.").format(count=len(violated)))
        for name, indices in (document.get("sensitivity") or {}).get("figures", {}).items():
            shares = [
                f"{parameter_label(p.path, False, names)} {100 * _share(indices[p.path]):.0f} %"
                for p in study.parameters
                if isinstance(indices.get(p.path), dict)
            ]
            if shares:
                lines.append(
                    self.tr("Variance of {figure}: {shares}.").format(
                        figure=figure_label(name, unit=False), shares=", ".join(shares)
                    )
                )
        return "<br>".join(lines)

    # -- exports -----------------------------------------------------------------------
    def export_table(self, path: Path) -> None:
        """The results so far as Parquet, CSV or Excel (by the suffix); raises ValueError, OSError."""
        if self.run is None:
            raise ValueError(self.tr("Run the study first: there is no result to export."))
        study_results.write_table(study_results.table(self.run.study, self.results), path,
                                  study_results.table_heads(self.run.study))

    def ask_export_table(self) -> None:
        if self.run is None:
            self.status.setText(self.tr("Run the study first: there is no result to export."))
            return
        self._ask(
            self.tr("Export study table"),
            f"{self.run.study.name}.parquet",
            self.tr(TABLE_FILTER),
            self.export_table,
        )

    def ask_export_plot(self) -> None:
        name = self.run.study.name if self.run is not None else "study"
        self._ask(self.tr("Export study plot"), f"{name}.png", self.tr(PLOT_FILTER), self.plot.export)

    def _ask(self, caption: str, suggested: str, filters: str, write: Callable[[Path], None]) -> None:
        path, _ = QFileDialog.getSaveFileName(self, caption, suggested, filters)
        if not path:
            return
        try:
            write(Path(path))
        except (OSError, ValueError) as exc:
            QMessageBox.critical(self, caption, str(exc))
            return
        self.status.setText(self.tr("Written {file}.").format(file=path))

    # -- a case as a run -----------------------------------------------------------------
    def open_case(self, result: CaseResult | None) -> bool:
        """Run the case's scenario on the case's project through the session's run controller
        (stage 2 shows it live, stage 3 evaluates it, named after the case); False if not."""
        if result is None or self.run is None:
            return False
        if self.session.controller.running:
            self.status.setText(self.tr("A simulation is running: open the case when it ends."))
            return False
        study = self.run.study
        try:
            project = case_project(self.run.project, study, result)
        except ValueError as exc:
            self.status.setText(
                self.tr("Case {case} cannot run: {message}").format(case=result.index, message=exc)
            )
            return False
        name = case_name(study, result)
        self._pending_case = name
        self.session.controller.start(project, name, self.run.elements, playback_s=0.0)
        self.status.setText(self.tr("Simulating {name}: see stages 2 and 3.").format(name=name))
        self.open_stage.emit(1)
        return True

    def _on_run_added(self, name: str | None) -> None:
        if name is not None and name == self._pending_case:
            self._pending_case = None
            self.open_stage.emit(2)
