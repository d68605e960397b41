"""Stage 3, result evaluation: checks against the objectives, tension envelope, run comparison."""

from __future__ import annotations

import math
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, Signal
from PySide6.QtGui import QBrush, QColor
from PySide6.QtWidgets import (
    QComboBox,
    QFileDialog,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QMessageBox,
    QPushButton,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.stored import RECORDED_PREFIX, STORED_PREFIX, is_recording, recording_text
from afc_studio.project import model
from afc_studio.qt.fatigue_panel import FatiguePanel
from afc_studio.qt.forms import ModelForm
from afc_studio.qt.lod import DIRECT_POINTS, envelope
from afc_studio.qt.measured import overlay_choice_plot
from afc_studio.qt.plots import TWO_DRIVES, add_curve, drive_text, make_plot
from afc_studio.qt.preferences import catalog_text
from afc_studio.qt.session import Session
from afc_studio.qt.stage2 import column, scroll
from afc_studio.qt.tension_surface import TensionSurfacePanel

if TYPE_CHECKING:
    from afc_studio.evaluate.run import EvaluatedRun
    from afc_studio.evaluate.summary import RunSummary

PASS_COLOUR, FAIL_COLOUR = QColor("#d7f0dd"), QColor("#f9d6d5")
STORE_FILTER = QT_TRANSLATE_NOOP("Stage3Page", "Recordings and result stores (*.h5 *.hdf5);;All files (*)")
# The list key of a kept run that a newer run of its scenario shadows (another drive type or
# design): listed apart, so the two compare. The separator cannot be typed into a name.
EARLIER = "earlier\x1f"
CHECK_COLUMNS = (
    QT_TRANSLATE_NOOP("Stage3Page", "Figure"),
    QT_TRANSLATE_NOOP("Stage3Page", "Value"),
    QT_TRANSLATE_NOOP("Stage3Page", "Unit"),
    QT_TRANSLATE_NOOP("Stage3Page", "Objective"),
    QT_TRANSLATE_NOOP("Stage3Page", "Result"),
    QT_TRANSLATE_NOOP("Stage3Page", "Margin"),
    QT_TRANSLATE_NOOP("Stage3Page", "Detail"),
)
# The names evaluate() gives its checks, so the table can show them translated; a drive's
# checks are named by its label ("Head 2 motor utilisation"), see :func:`check_text`.
CHECK_NAMES = (
    QT_TRANSLATE_NOOP("Stage3Page", "Steady chain speed"),
    QT_TRANSLATE_NOOP("Stage3Page", "Steady capacity"),
    QT_TRANSLATE_NOOP("Stage3Page", "Maximum tension safety factor"),
    QT_TRANSLATE_NOOP("Stage3Page", "Minimum tension while running"),
    QT_TRANSLATE_NOOP("Stage3Page", "Time to steady state"),
    QT_TRANSLATE_NOOP("Stage3Page", "Chain fatigue life"),
)
DRIVE_CHECKS = (
    QT_TRANSLATE_NOOP("Stage3Page", "{drive} motor utilisation"),
    QT_TRANSLATE_NOOP("Stage3Page", "{drive} load share"),
    QT_TRANSLATE_NOOP("Stage3Page", "{drive} motor stability"),
    QT_TRANSLATE_NOOP("Stage3Page", "{drive} coupler heat"),
)
# Signals offered for overlaying runs: (label, signal name, unit); a drive's signals are
# offered for each drive of the runs (``{name}`` its name, ``{drive}`` its label).
OVERLAYS_BEFORE = (
    (QT_TRANSLATE_NOOP("Stage3Page", "Mean chain speed"), "chain_speed", "m/s"),
    (QT_TRANSLATE_NOOP("Stage3Page", "Capacity at the head"), "capacity", "t/h"),
)
DRIVE_OVERLAYS = (
    (QT_TRANSLATE_NOOP("Stage3Page", "{drive} motor power"), "{name}_motor_power", "kW"),
    (QT_TRANSLATE_NOOP("Stage3Page", "{drive} motor speed"), "{name}_motor_speed", "r/min"),
    (QT_TRANSLATE_NOOP("Stage3Page", "{drive} motor torque"), "{name}_motor_torque", "N·m"),
)
# A derived series per drive, not a signal of the result: its share of the motor power of all
# drives (a gap while they deliver next to nothing, see evaluate.drive_figures.load_share).
SHARE_OVERLAY = (QT_TRANSLATE_NOOP("Stage3Page", "Load share of {drive}"), "{name}_load_share", "%")
OVERLAYS_AFTER = (
    (QT_TRANSLATE_NOOP("Stage3Page", "Tension F1 (entering the head)"), "tension:1", "kN"),
    (QT_TRANSLATE_NOOP("Stage3Page", "Tension F(n/2) (leaving the tail)"), "tension:half", "kN"),
    (QT_TRANSLATE_NOOP("Stage3Page", "Tension F(n/2+1) (entering the tail)"), "tension:half+1", "kN"),
    (QT_TRANSLATE_NOOP("Stage3Page", "Tension Fn (leaving the head)"), "tension:n", "kN"),
)
# A run's status as the comparison table shows it (the session's statuses of a run).
RUN_STATUSES = {
    "finished": QT_TRANSLATE_NOOP("Stage3Page", "finished"),
    "cancelled": QT_TRANSLATE_NOOP("Stage3Page", "cancelled"),
    "failed": QT_TRANSLATE_NOOP("Stage3Page", "failed"),
}
# The drive types as the interface names them (the stored keys are dol, vfd and cst).
DRIVE_TYPE_WORDS = {
    "dol": QT_TRANSLATE_NOOP("Stage3Page", "dol"),
    "vfd": QT_TRANSLATE_NOOP("Stage3Page", "vfd"),
    "cst": QT_TRANSLATE_NOOP("Stage3Page", "cst"),
}


def drive_types_text(types: Any) -> str:
    """A run's drive types in the interface's language: "dol + dol" (直接起动 + 直接起动)."""
    return " + ".join(QCoreApplication.translate("Stage3Page", DRIVE_TYPE_WORDS.get(t, t)) for t in types)


# Rows of the comparison table: (label, unit, how to read it from a RunSummary); the rows of
# a drive read from the summary and the index of the drive in its run (None: not in the run).
FIGURES_BEFORE: tuple[tuple[str, str, Any], ...] = (
    (QT_TRANSLATE_NOOP("Stage3Page", "Status"), "", lambda s: QCoreApplication.translate(
        "Stage3Page", RUN_STATUSES.get(s.status, s.status))),
    # RunSummary.drive; its figures are NaN ("—") in a summary kept by an older version.
    (QT_TRANSLATE_NOOP("Stage3Page", "Drive types"), "", lambda s: drive_types_text(s.drive.types) or None),
    (QT_TRANSLATE_NOOP("Stage3Page", "Simulated time"), "s", lambda s: s.simulated_time_s),
    (QT_TRANSLATE_NOOP("Stage3Page", "Steady chain speed"), "m/s", lambda s: s.steady.chain_speed_m_s),
    (QT_TRANSLATE_NOOP("Stage3Page", "Steady capacity"), "t/h", lambda s: s.steady.capacity_t_h),
)
DRIVE_FIGURES: tuple[tuple[str, str, Any], ...] = (
    (QT_TRANSLATE_NOOP("Stage3Page", "{drive} motor, % of rated"), "%",
     lambda s, d: s.steady.motor_power_pct_rated[d]),
)
SHARE_FIGURES: tuple[tuple[str, str, Any], ...] = (
    (QT_TRANSLATE_NOOP("Stage3Page", "Head load share"), "%", lambda s: s.steady.head_load_share_pct),
)
DRIVE_SHARE_FIGURES: tuple[tuple[str, str, Any], ...] = (
    (QT_TRANSLATE_NOOP("Stage3Page", "{drive} load share"), "%",
     lambda s, d: 100.0 * s.steady.motor_power_kW[d] / sum(s.steady.motor_power_kW)),
)
FIGURES_AFTER: tuple[tuple[str, str, Any], ...] = (
    (QT_TRANSLATE_NOOP("Stage3Page", "Maximum tension"), "kN", lambda s: s.extremes.max_tension_kN),
    (QT_TRANSLATE_NOOP("Stage3Page", "  at element"), "", lambda s: s.extremes.max_tension_element),
    (QT_TRANSLATE_NOOP("Stage3Page", "  at time"), "s", lambda s: s.extremes.max_tension_time_s),
    (QT_TRANSLATE_NOOP("Stage3Page", "Minimum tension"), "kN", lambda s: s.extremes.min_tension_kN),
)
DRIVE_FIGURES_AFTER: tuple[tuple[str, str, Any], ...] = (
    (QT_TRANSLATE_NOOP("Stage3Page", "Lowest motor speed after run-up, {drive}"), "r/min",
     lambda s, d: s.extremes.motor_min_speed_rpm[d]),
)
# The figures that set drive types side by side (RunSummary.drive).
START_FIGURES: tuple[tuple[str, str, Any], ...] = (
    (QT_TRANSLATE_NOOP("Stage3Page", "Start time to 95 % of steady chain speed"), "s",
     lambda s: s.drive.start_time_s),
    (QT_TRANSLATE_NOOP("Stage3Page", "Peak tension before the first event"), "kN",
     lambda s: s.drive.peak_start_tension_kN),
)
# Fixed decimals: runs side by side read down a column ("25.0", not "25" beside "25.89"), and
# a share error of 5e-10 % is 0.00 %.
ENERGY_FIGURES: tuple[tuple[str, str, Any], ...] = (
    (QT_TRANSLATE_NOOP("Stage3Page", "Energy drawn, {drive}"), "kWh",
     lambda s, d: fixed(s.drive.energy_kWh[d], 1)),
)
TOTAL_FIGURES: tuple[tuple[str, str, Any], ...] = (
    (QT_TRANSLATE_NOOP("Stage3Page", "Energy drawn, all drives"), "kWh",
     lambda s: fixed(s.drive.total_energy_kWh, 1)),
    (QT_TRANSLATE_NOOP("Stage3Page", "Load share error (steady, largest drive)"), "%",
     lambda s: fixed(s.drive.load_share_error_pct, 2)),
)


def fixed(value: float, decimals: int) -> str | None:
    """``value`` with ``decimals`` decimals; None (a dash) when it is not finite."""
    return f"{value:.{decimals}f}" if math.isfinite(value) else None


def drive_order(names: Any) -> list[str]:
    """Drive names without repeats, head drives first, each end in its number's order."""
    def key(name: str) -> tuple[str, int]:
        end, number = model.drive_end(name)
        return end, int(number or 0)

    return sorted(dict.fromkeys(names), key=key)


def summary_drives(document: dict[str, Any] | None, summary: Any, project: model.Project) -> tuple[str, ...]:
    """The drive names of a kept summary: those it was kept with, else the two drives of the
    files from before layouts, else the project's when the count matches (else drive1, …)."""
    if document is not None and isinstance(document.get("drives"), list):
        return tuple(str(n) for n in document["drives"])
    count = len(summary.steady.motor_power_kW)
    if count == 2:
        return TWO_DRIVES
    if count == len(project.drives):
        return project.drive_names
    return tuple(f"drive{k + 1}" for k in range(count))


def _text(value: Any, digits: int = 4) -> str:
    if value is None:
        return "—"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int | np.integer):
        return str(int(value))
    if isinstance(value, float | np.floating):
        if math.isnan(value):
            return "—"
        if math.isinf(value):
            return "∞" if value > 0 else "−∞"
        return f"{value:.{digits}g}"
    return str(value)


def _series(result: SimulationResult, key: str) -> np.ndarray | None:
    if key.endswith("_load_share"):
        from afc_studio.evaluate.drive_figures import load_share
        from afc_studio.evaluate.summary import drive_names

        names, drive = drive_names(result), key.removesuffix("_load_share")
        return load_share(result, names)[:, names.index(drive)] if drive in names else None
    if key.startswith("tension:"):
        n = result.elements
        which = key.split(":")[1]
        k = {"1": 1, "half": n // 2, "half+1": n // 2 + 1, "n": n}[which]
        return result.element("tension", k)
    return result.signals.get(key)


class Stage3Page(QWidget):
    """The evaluation of one run and the comparison of several: a view of the session's runs."""

    scheme_requested = Signal()

    def __init__(self, session: Session, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.session = session
        self.document = document = session.document
        self.checks: list[Any] = []
        self._summaries: dict[str, RunSummary] = {}

        self.run_choice = QComboBox()
        self.run_choice.setObjectName("evaluatedRun")
        self.run_choice.currentTextChanged.connect(session.choose)
        self.headline = QLabel(self.tr("No run yet: run a scenario in stage 2."))
        self.headline.setObjectName("evaluationHeadline")
        self.headline.setWordWrap(True)
        top = QHBoxLayout()
        top.addWidget(QLabel(self.tr("Run evaluated")))
        top.addWidget(self.run_choice, 1)
        self.scheme_button = QPushButton(self.tr("Save design as scheme…"))
        self.scheme_button.setToolTip(
            self.tr("Store this project and its key figures as a design scheme in the catalog")
        )
        self.scheme_button.clicked.connect(self.scheme_requested)
        self.open_stored_button = QPushButton(self.tr("Open recording or stored run…"))
        self.open_stored_button.setObjectName("openStoredRun")
        self.open_stored_button.setToolTip(self.tr(
            "Evaluate a monitor recording or a stored run (an .h5 result store) of this project's "
            "conveyor as a run: figures, fatigue, comparison; saved with the project"))
        self.open_stored_button.clicked.connect(self.open_stored_dialog)
        top.addWidget(self.open_stored_button)
        top.addWidget(self.scheme_button)

        self._build_checks_table()
        objectives = ModelForm(
            self.tr("Objectives (edit to re-evaluate)"), document, ("objectives",), model.Objectives
        )
        self._build_envelope()
        compare_box = self._build_comparison()

        # Left: what is evaluated (checks, comparison, objectives); right: the two plots.
        left_split = QSplitter(Qt.Orientation.Vertical)
        left_split.addWidget(self.table)
        left_split.addWidget(compare_box)
        left_split.addWidget(scroll(column(objectives)))
        left_split.setSizes([290, 330, 300])
        left = QWidget()
        left_layout = QVBoxLayout(left)
        left_layout.setContentsMargins(0, 0, 0, 0)
        left_layout.addLayout(top)
        left_layout.addWidget(self.headline)
        left_layout.addWidget(left_split, 1)

        self.fatigue = FatiguePanel()
        self.surface = TensionSurfacePanel()
        right = QSplitter(Qt.Orientation.Vertical)
        right.addWidget(self.envelope)
        right.addWidget(self.overlay)
        right.addWidget(self.fatigue)
        right.addWidget(self.surface)
        # The fatigue panel holds two plots and their text, the surface its map and a strip.
        right.setSizes([240, 240, 400, 460])

        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(left)
        splitter.addWidget(right)
        splitter.setSizes([800, 800])  # the fatigue panel sets two plots side by side
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(splitter)
        document.changed.connect(self._on_changed)
        session.runs_changed.connect(self.refresh_runs)
        session.stored_failed.connect(self._on_stored_failed)
        self.refresh_runs()

    def open_stored_dialog(self) -> None:
        """Ask for a result store (a monitor recording or a stored run) and open it as a run:
        only the file chosen is read; it is checked against the project off the GUI thread."""
        path = self.document.path
        chosen, _ = QFileDialog.getOpenFileName(
            self, self.tr("Open recording or stored run"), str(path.parent) if path else "",
            self.tr(str(STORE_FILTER)))
        if chosen:
            self.headline.setText(self.tr("Opening {file}…").format(file=chosen))
            self.headline.setStyleSheet("")
            self.session.open_stored(Path(chosen))

    def _on_stored_failed(self, message: str) -> None:
        """The store chosen cannot be evaluated with this project: the message names the file
        and what differs."""
        self.evaluate()  # the headline of the run shown, not "Opening …"
        QMessageBox.warning(self, self.tr("Open recording or stored run"), message)

    def _build_checks_table(self) -> None:
        """The checks of the evaluated run against the objectives."""
        self.table = QTableWidget(0, len(CHECK_COLUMNS))
        self.table.setObjectName("checksTable")
        self.table.setHorizontalHeaderLabels([self.tr(c) for c in CHECK_COLUMNS])
        self.table.verticalHeader().hide()
        self.table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        header = self.table.horizontalHeader()
        header.setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        header.setSectionResizeMode(len(CHECK_COLUMNS) - 1, QHeaderView.ResizeMode.Stretch)
        self.table.verticalHeader().setDefaultSectionSize(24)
        self.table.setWordWrap(True)
        self.table.setMinimumHeight(150)

    def _build_envelope(self) -> None:
        """The tension envelope along the loop and the allowed tension."""
        self.envelope = make_plot(
            self.tr("Tension envelope along the loop"),
            self.tr("Tension"),
            "kN",
            self.tr("Control volume (1 = head sprocket, n/2+1 = tail)"),
            "",
        )
        self.env_max = add_curve(self.envelope, self.tr("maximum"), 1)
        self.env_min = add_curve(self.envelope, self.tr("minimum"), 0)
        for curve in (self.env_max, self.env_min):
            curve.setSymbol("o")
            curve.setSymbolSize(5)
        self.allowed_line = pg.InfiniteLine(
            angle=0,
            pen=pg.mkPen("#c62828", width=1.2, style=Qt.PenStyle.DashLine),
            label=self.tr("breaking force / required safety factor"),
            labelOpts={"position": 0.3, "color": "#c62828", "anchors": [(0.5, 0), (0.5, 0)]},
        )
        self.envelope.addItem(self.allowed_line)
        self.zero_line = pg.InfiniteLine(angle=0, pos=0.0, pen=pg.mkPen("#777777", width=1))
        self.envelope.addItem(self.zero_line)

    def _build_comparison(self) -> QGroupBox:
        """Runs to compare, the overlaid signal and the table of figures."""
        compare_box = QGroupBox(self.tr("Compare runs"))
        self._summary_drives: dict[str, tuple[str, ...]] = {}  # the compared runs' drive names
        self.compare_list = QListWidget()
        self.compare_list.setObjectName("compareList")
        self.compare_list.setMaximumHeight(80)
        self.compare_list.itemChanged.connect(lambda _i: self._on_ticked())
        self.overlay_choice = QComboBox()
        self.overlays: list[tuple[str, str, str]] = []  # (label shown, signal key, unit)
        self._fill_overlays()
        self.overlay_choice.currentIndexChanged.connect(lambda _i: self.refresh_comparison())
        self.keep_button = QPushButton(self.tr("Keep comparison in project"))
        self.keep_button.setObjectName("keepComparison")
        self.keep_button.setToolTip(
            self.tr("Store the ticked runs' summaries in the project file (undoable)")
        )
        self.keep_button.clicked.connect(self.keep_comparison)
        self.overlay = make_plot(self.tr("Overlay"), self.tr("Value"), "")
        self._overlay_curves: list[pg.PlotDataItem] = []
        self.measured_overlay = overlay_choice_plot(  # a measured series of the chosen signal
            self.session.measured, self.overlay,
            lambda: (*self.overlays[max(self.overlay_choice.currentIndex(), 0)][1:],
                     self.document.project.discretisation.elements),
        )
        self.overlay_choice.currentIndexChanged.connect(lambda _i: self.measured_overlay.refresh())
        self.compare_table = QTableWidget(0, 1)
        self.compare_table.setObjectName("compareTable")
        self.compare_table.verticalHeader().hide()
        self.compare_table.verticalHeader().setDefaultSectionSize(22)
        self.compare_table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        # A run's name too long for its column ends in "…" (its tooltip is the whole name):
        # the header's default clips a centred name at both ends, mid-word.
        self.compare_table.horizontalHeader().setTextElideMode(Qt.TextElideMode.ElideRight)
        self._set_figure_rows(self.document.project.drive_names)
        controls = QHBoxLayout()
        controls.addWidget(QLabel(self.tr("Overlay")))
        controls.addWidget(self.overlay_choice, 1)
        controls.addWidget(self.keep_button)
        self.export_compare_button = QPushButton(self.tr("Export table…"))
        self.export_compare_button.setObjectName("exportComparison")
        self.export_compare_button.setToolTip(self.tr("The comparison table as an Excel workbook or CSV"))
        self.export_compare_button.clicked.connect(self.export_comparison)
        controls.addWidget(self.export_compare_button)
        compare_layout = QVBoxLayout(compare_box)
        compare_layout.addWidget(
            QLabel(self.tr("Tick the runs to compare (this session's runs, and runs kept in the project):"))
        )
        compare_layout.addWidget(self.compare_list)
        compare_layout.addLayout(controls)
        compare_layout.addWidget(self.compare_table, 1)
        return compare_box

    # -- runs ----------------------------------------------------------------------------
    @property
    def runs(self) -> dict[str, EvaluatedRun]:
        """The session's runs, by scenario name."""
        return self.session.runs

    @property
    def results(self) -> dict[str, SimulationResult]:
        """The session's runs' results, by scenario name."""
        return {name: run.result for name, run in self.runs.items()}

    @property
    def current_run(self) -> EvaluatedRun | None:
        return self.session.current_run

    @property
    def current_result(self) -> SimulationResult | None:
        run = self.current_run
        return None if run is None else run.result

    def failed_names(self) -> list[str]:
        """The translated names of the failed checks of the run evaluated (the navigator's)."""
        run = self.current_run
        if run is None or len(run.result) == 0:
            return []
        return [self.check_text(c.name) for c in self.session.reevaluate(run).checks if not c.passed]

    def refresh_runs(self, _added: str | None = None) -> None:
        """Show the session's runs, the current one evaluated, and those compared ticked."""
        current = self.session.current_name
        self.run_choice.blockSignals(True)
        self.run_choice.clear()
        self.run_choice.addItems(list(self.runs))
        if current in self.runs:
            self.run_choice.setCurrentText(current)
        self.run_choice.blockSignals(False)
        ticked = self.session.compared
        self.compare_list.blockSignals(True)
        self.compare_list.clear()
        saved = self.session.saved_summaries()
        kept = self.document.project.compared_runs
        names = list(dict.fromkeys([*self.runs, *saved, *kept]))
        names += [EARLIER + n for n in kept if n in self.runs and self._shadowed(n)]
        for name in names:
            item = QListWidgetItem(self._item_text(name, saved))
            item.setData(Qt.ItemDataRole.UserRole, name)
            item.setFlags(item.flags() | Qt.ItemFlag.ItemIsUserCheckable)
            checked = name in ticked or (not ticked and (name in kept or name.startswith(EARLIER)))
            item.setCheckState(Qt.CheckState.Checked if checked else Qt.CheckState.Unchecked)
            self.compare_list.addItem(item)
        self.compare_list.blockSignals(False)
        self.session.compared = self._ticked()  # runs kept in the project are ticked by default
        self.evaluate()
        self.refresh_comparison()

    def _shadowed(self, name: str) -> bool:
        """Whether the run kept as ``name`` is not this session's run of that name."""
        from afc_studio.evaluate.summary import finite_or_none

        run, kept = self.runs[name], dict(self.document.project.compared_runs[name])
        kept.pop("drives", None)
        return run.summary is None or finite_or_none(run.summary.to_json()) != kept

    def _earlier_name(self, name: str) -> str:
        """The column (and kept) name of the shadowed kept run ``name``: with its drive types."""
        types = self.document.project.compared_runs[name].get("drive", {}).get("types") or []
        label = drive_types_text(types) if types else self.tr("earlier")
        return f"{name} ({label})"

    def _item_text(self, name: str, saved: dict[str, Any]) -> str:
        """``name  (this session; out of date: …)``: where the run is kept, and if stale."""
        if name.startswith(EARLIER):
            return self.tr("{name}  (kept in the project; an earlier run)").format(
                name=self._earlier_name(name[len(EARLIER):]))
        where = (self.tr("this session") if name in self.runs
                 else self.tr("saved with the project") if name in saved
                 else self.tr("kept in the project"))
        if name.startswith(RECORDED_PREFIX):  # the name says so; said in the user's language too
            where = self.tr("monitor recording") + "; " + where
        elif name.startswith(STORED_PREFIX):
            where = self.tr("stored run from a file") + "; " + where
        if self.session.is_stale(name):
            where += self.tr("; out of date: the design or scenario changed since")
        return f"{name}  ({where})"

    def _mark_stale(self) -> None:
        saved = self.session.saved_summaries()
        for i in range(self.compare_list.count()):
            item = self.compare_list.item(i)
            item.setText(self._item_text(item.data(Qt.ItemDataRole.UserRole), saved))

    def _on_ticked(self) -> None:
        self.session.compared = self._ticked()
        self.refresh_comparison()

    def _ticked(self) -> set[str]:
        return {
            self.compare_list.item(i).data(Qt.ItemDataRole.UserRole)
            for i in range(self.compare_list.count())
            if self.compare_list.item(i).checkState() == Qt.CheckState.Checked
        }

    # -- evaluation ----------------------------------------------------------------------
    def evaluate(self) -> None:
        """Checks of the chosen run against the project's current objectives."""
        run = self.current_run
        self.table.setRowCount(0)
        self.checks = []
        if run is None or len(run.result) == 0:
            self.headline.setText(
                self.tr("No run yet: run a scenario in stage 2.")
                if not self.runs
                else self.tr("Choose a run.")
            )
            self._clear_envelope()
            self.fatigue.show_result(None, self.document.project.objectives.min_fatigue_life_h)
            self.surface.show_result(None)
            return
        # The worker checked the run off this thread; changed objectives reuse its fatigue count.
        run = self.session.reevaluate(run)
        result = run.result
        if run.error is not None:
            self.headline.setText(self.tr("This run cannot be evaluated: {error}").format(error=run.error))
            self.headline.setStyleSheet("color: #c62828;")
            self.fatigue.show_result(run, self.document.project.objectives.min_fatigue_life_h)
            self._clear_envelope()
            self.surface.show_result(None)
            return
        self.checks = run.checks
        failed = [self.check_text(c.name) for c in self.checks if not c.passed]
        applicable = [c for c in self.checks if c.applicable]
        skipped = len(self.checks) - len(applicable)
        status = result.meta.get("status", "")
        partial = (
            ""
            if status == "finished"
            else self.tr(" (run {status}: {message})").format(
                status=status, message=result.meta.get("message", "")
            )
        )
        self.headline.setText(
            self.tr("{name}: {passed} of {total} checks pass{partial}.").format(
                name=run.scenario,
                passed=len(applicable) - len(failed),
                total=len(applicable),
                partial=partial,
            )
            + (self.tr(" Failing: {names}.").format(names=", ".join(failed)) if failed else "")
            + (self.tr(" {count} not applicable to this run.").format(count=skipped) if skipped else "")
            + self._origin_text(run)
        )
        self.headline.setStyleSheet("color: #c62828;" if failed or partial else "color: #1b5e20;")
        self._fill_checks()
        self.fatigue.show_result(run, self.document.project.objectives.min_fatigue_life_h)
        self._show_envelope(run)
        self.surface.show_result(result)

    def _origin_text(self, run: EvaluatedRun) -> str:
        """Where a run opened from a file came from: a recording's tension is the monitor's
        estimate, not a simulation of a scenario; "" for a run of this session's scenarios."""
        meta = run.result.meta
        if is_recording(meta):
            where = recording_text(meta)
            return (self.tr(" A monitor recording ({where}): its tension is the monitor's estimate.")
                    .format(where=where) if where else
                    self.tr(" A monitor recording: its tension is the monitor's estimate."))
        if run.scenario.startswith(STORED_PREFIX):
            return self.tr(" A stored run of scenario {scenario}, opened from its file.").format(
                scenario=meta.get("scenario", "?"))
        return ""

    def _fill_checks(self) -> None:
        """One row a check: figure, value, unit, objective, pass or fail, margin, detail."""
        self.table.setRowCount(len(self.checks))
        for row, check in enumerate(self.checks):
            unit = "" if check.unit == "1" else check.unit
            verdict = (self.tr("n/a") if not check.applicable else
                       self.tr("PASS") if check.passed else self.tr("FAIL"))
            cells = (
                self.check_text(check.name),
                _text(float(check.value)) if check.applicable else "—",
                unit,
                catalog_text(check.limit),
                verdict,
                _text(float(check.margin), 3) if check.applicable else "—",
                catalog_text(check.detail),
            )
            for col, text in enumerate(cells):
                item = QTableWidgetItem(text)
                if col in (1, 5):
                    item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
                if col == 4 and check.applicable:
                    item.setBackground(QBrush(PASS_COLOUR if check.passed else FAIL_COLOUR))
                    item.setTextAlignment(Qt.AlignmentFlag.AlignCenter)
                self.table.setItem(row, col, item)
        self.table.resizeRowsToContents()

    def _clear_envelope(self) -> None:
        """No run shown: no envelope, and no allowed tension of a project it was drawn for."""
        self.env_max.setData([], [])
        self.env_min.setData([], [])
        self.allowed_line.hide()

    def _show_envelope(self, run: EvaluatedRun) -> None:
        """Maximum and minimum tension of each volume, and the tension the objectives allow:
        from the run's summary (the history is not read on this thread: 70 ms at n = 2000)."""
        from afc_studio.evaluate.objectives import tension_envelope

        if run.summary is not None:
            extremes = run.summary.extremes
            top = np.asarray(extremes.max_tension_kN_by_element)
            bottom = np.asarray(extremes.min_tension_kN_by_element)
        else:
            top, bottom = tension_envelope(run.result)
        volumes = np.arange(1, top.shape[0] + 1)
        self.env_max.setData(volumes, top)
        self.env_min.setData(volumes, bottom)
        factor = self.document.project.objectives.min_safety_factor
        self.allowed_line.setPos(self.document.project.chain.breaking_force_kN / factor)
        self.allowed_line.show()
        self.allowed_line.label.setFormat(
            self.tr("breaking force / {factor} = ").format(factor=f"{factor:g}") + "{value:.0f} kN"
        )

    # -- comparison ----------------------------------------------------------------------
    def check_text(self, name: str) -> str:
        """A check's name in the interface language; a drive's ("Head 2 load share") with
        its drive's label translated."""
        for template in DRIVE_CHECKS:
            suffix = template.removeprefix("{drive}")
            label = name.removesuffix(suffix)
            if label != name and label:
                return self.tr(template).format(drive=drive_text(label.lower().replace(" ", "")))
        return self.tr(name)

    def _drives_shown(self) -> list[str]:
        """The drives of the project and of the session's runs, head drives first."""
        from afc_studio.evaluate.summary import drive_names

        runs = [drive_names(r.result) for r in self.runs.values()]
        return drive_order([*self.document.project.drive_names, *(n for names in runs for n in names)])

    def _fill_overlays(self) -> None:
        """The signals to overlay: the chain's, each drive's, the tensions; the choice kept."""
        drives = self._drives_shown()
        overlays = [(self.tr(label), key, unit) for label, key, unit in OVERLAYS_BEFORE]
        overlays += [(self.tr(label).format(drive=drive_text(name)), key.format(name=name), unit)
                     for label, key, unit in DRIVE_OVERLAYS for name in drives]
        label, key, unit = SHARE_OVERLAY
        overlays += [(self.tr(label).format(drive=drive_text(name).lower()), key.format(name=name), unit)
                     for name in drives]
        overlays += [(self.tr(label), key, unit) for label, key, unit in OVERLAYS_AFTER]
        if [o[1] for o in overlays] == [o[1] for o in self.overlays]:
            return
        chosen = self.overlays[self.overlay_choice.currentIndex()][1] if self.overlays else None
        self.overlays = overlays
        self.overlay_choice.blockSignals(True)
        self.overlay_choice.clear()
        self.overlay_choice.addItems([label for label, _key, _unit in overlays])
        keys = [key for _label, key, _unit in overlays]
        self.overlay_choice.setCurrentIndex(keys.index(chosen) if chosen in keys else 0)
        self.overlay_choice.blockSignals(False)

    def _figure_rows(self, drives: list[str]) -> list[tuple[str, str, Any]]:
        """The comparison's rows for runs of these drives: (label, unit, read(summary, names))."""
        def general(read: Any) -> Any:
            return lambda summary, _names: read(summary)

        def per_drive(read: Any, name: str) -> Any:
            return lambda summary, names: read(summary, names.index(name)) if name in names else None

        def rows(figures: Any, each: bool, lower: bool = False) -> list[tuple[str, str, Any]]:
            if not each:
                return [(self.tr(label), unit, general(read)) for label, unit, read in figures]
            return [(self.tr(label).format(drive=drive_text(n).lower() if lower else drive_text(n)),
                     unit, per_drive(read, n)) for label, unit, read in figures for n in drives]

        several = any(n not in TWO_DRIVES for n in drives)  # an end with more than one drive
        return [*rows(FIGURES_BEFORE, False), *rows(DRIVE_FIGURES, True), *rows(SHARE_FIGURES, False),
                *(rows(DRIVE_SHARE_FIGURES, True) if several else []), *rows(START_FIGURES, False),
                *rows(FIGURES_AFTER, False), *rows(DRIVE_FIGURES_AFTER, True, lower=True),
                *rows(ENERGY_FIGURES, True, lower=True), *rows(TOTAL_FIGURES, False)]

    def _set_figure_rows(self, drives: Any) -> None:
        self.figure_rows = self._figure_rows(drive_order(drives))
        self.compare_table.setRowCount(len(self.figure_rows))
        for row, (label, unit, _read) in enumerate(self.figure_rows):
            self.compare_table.setItem(row, 0, QTableWidgetItem(f"{label} ({unit})" if unit else label))

    def _compared_summaries(self, names: list[str]) -> dict[str, tuple[RunSummary, tuple[str, ...]]]:
        """The ticked runs' summaries with their drive names, and their overlaid curves drawn."""
        from afc_studio.evaluate.summary import RunSummary, drive_names

        _label, key, _unit = self.overlays[max(self.overlay_choice.currentIndex(), 0)]
        summaries: dict[str, tuple[RunSummary, tuple[str, ...]]] = {}
        saved, compared = self.session.saved_summaries(), self.document.project.compared_runs
        for index, name in enumerate(names):
            run = self.runs.get(name)
            if run is not None and len(run.result):
                data = _series(run.result, key)
                if data is not None:
                    curve = add_curve(self.overlay, name, index)
                    time = run.result.time
                    # A long run: its envelope, not millions of points per compared run.
                    curve.setData(*(envelope(time, data) if len(time) > DIRECT_POINTS else (time, data)))
                    self._overlay_curves.append(curve)
                if run.summary is not None:
                    summaries[name] = (run.summary, drive_names(run.result))
            elif name in saved or name in compared or name.startswith(EARLIER):
                base = name.removeprefix(EARLIER)
                kept = compared[base] if name != base else saved.get(name) or compared[name]
                try:
                    summary = RunSummary.from_json(kept)
                except (KeyError, TypeError, ValueError):
                    continue  # kept by an older version without some figure
                shown = self._earlier_name(base) if name != base else name
                summaries[shown] = (summary, summary_drives(kept, summary, self.document.project))
        return summaries

    def refresh_comparison(self) -> None:
        names = [
            n
            for n in (
                self.compare_list.item(i).data(Qt.ItemDataRole.UserRole)
                for i in range(self.compare_list.count())
            )
            if n in self._ticked()
        ]
        self._fill_overlays()
        label, _key, unit = self.overlays[max(self.overlay_choice.currentIndex(), 0)]
        item = self.overlay.getPlotItem()
        item.setTitle(self.tr("Compared runs: {signal}").format(signal=label), size="10pt")
        item.setLabel("left", f"{label.split(' (')[0]} ({unit})")
        for curve in self._overlay_curves:
            item.removeItem(curve)
        self._overlay_curves = []
        summaries = self._compared_summaries(names)
        self._set_figure_rows([*self.document.project.drive_names,
                               *(n for _s, drives in summaries.values() for n in drives)])
        self.compare_table.setColumnCount(1 + len(summaries))
        self.compare_table.setHorizontalHeaderLabels([self.tr("Figure"), *summaries])
        for col, name in enumerate(summaries, start=1):
            header_item = self.compare_table.horizontalHeaderItem(col)
            if header_item is not None:
                header_item.setToolTip(name)  # a narrow column elides the name at its end
        header = self.compare_table.horizontalHeader()
        header.setSectionResizeMode(QHeaderView.ResizeMode.Stretch)
        header.setSectionResizeMode(0, QHeaderView.ResizeMode.ResizeToContents)
        for col, (summary, drives) in enumerate(summaries.values(), start=1):
            for row, (_label, _unit, read) in enumerate(self.figure_rows):
                try:
                    text = _text(read(summary, drives))
                except (KeyError, IndexError, TypeError, ZeroDivisionError):
                    text = "—"
                cell = QTableWidgetItem(text)
                cell.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
                self.compare_table.setItem(row, col, cell)
        self._summaries = {name: summary for name, (summary, _drives) in summaries.items()}
        self._summary_drives = {name: drives for name, (_summary, drives) in summaries.items()}

    def export_comparison(self) -> None:
        """Ask for a file and write the comparison table to it (Excel or CSV)."""
        window = self.window()
        exports = getattr(window, "exports", None)
        if exports is not None:
            exports.export_table(self.compare_table, self.tr("Export comparison"), "comparison.xlsx")

    def keep_comparison(self) -> None:
        """Store the ticked runs' summaries in the project (one undo step)."""
        self.refresh_comparison()
        from afc_studio.evaluate.summary import finite_or_none

        # Each with its drives' names: a run of another layout reads right when reopened.
        kept = {name: {**finite_or_none(summary.to_json()), "drives": list(self._summary_drives[name])}
                for name, summary in self._summaries.items()}
        if kept == self.document.project.compared_runs:
            return
        project = self.document.project.model_copy(update={"compared_runs": kept})
        self.document.replace(
            model.Project.model_validate(project.model_dump()), f"Keep comparison of {len(kept)} runs"
        )

    def _on_changed(self, path: Any) -> None:
        if path is None:
            self.refresh_runs()
            return
        self._mark_stale()
        if (path[:1] in (("objectives",), ("chain",)) or path == ("design", "power_ratio_K")
                or path[-1:] == ("end_share",)):
            self.evaluate()
