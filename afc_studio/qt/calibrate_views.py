"""The tables and plots of the Calibrate page: parameters (editable bounds), targets, the live
iterations, and the result (fitted values ± standard error, residuals, correlations,
warnings; targets against the model and the cost per iteration)."""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Sequence
from typing import Any

import numpy as np
import pyqtgraph as pg
from pydantic import ValidationError
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtGui import QFont, QFontMetrics
from PySide6.QtWidgets import (
    QAbstractItemView,
    QFrame,
    QHeaderView,
    QLabel,
    QScrollArea,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from afc_studio.calibrate import Iteration
from afc_studio.calibrate.parameters import current_value
from afc_studio.project.calibration import Calibration, CalibrationResult, Parameter, SeriesTarget
from afc_studio.project.io import format_validation_error
from afc_studio.qt.calibrate_inputs import parameter_label, target_label
from afc_studio.qt.document import ProjectDocument
from afc_studio.qt.files import local_time_text
from afc_studio.qt.plots import add_curve, make_plot, pen
from afc_studio.qt.preferences import catalog_text

# A stored result's status as its summary line words it (the status is a key in the file).
RESULT_STATUS = {
    "converged": QT_TRANSLATE_NOOP("calibrate", "Converged"),
    "stopped": QT_TRANSLATE_NOOP("calibrate", "Stopped at the most iterations"),
    "cancelled": QT_TRANSLATE_NOOP("calibrate", "Cancelled"),
    "failed": QT_TRANSLATE_NOOP("calibrate", "Not converged"),
}

INVALID = "#fdecea"
FITTED_COLUMNS = (
    QT_TRANSLATE_NOOP("calibrate", "Parameter"),
    QT_TRANSLATE_NOOP("calibrate", "Fitted"),
    QT_TRANSLATE_NOOP("calibrate", "± standard error"),
    QT_TRANSLATE_NOOP("calibrate", "Unit"),
    QT_TRANSLATE_NOOP("calibrate", "Start"),
    QT_TRANSLATE_NOOP("calibrate", "Bounds"),
)
RESIDUAL_COLUMNS = (
    QT_TRANSLATE_NOOP("calibrate", "Target"),
    QT_TRANSLATE_NOOP("calibrate", "Target value"),
    QT_TRANSLATE_NOOP("calibrate", "Model"),
    QT_TRANSLATE_NOOP("calibrate", "Residual"),
    QT_TRANSLATE_NOOP("calibrate", "Residual / tolerance"),
)
_RANGE = re.compile(r"\s*(-?[\d.eE+-]+)\s*(?:–|-|,|to)\s*(-?[\d.eE+-]+)\s*$")


def tr(text: str) -> str:
    """A label marked with QT_TRANSLATE_NOOP("calibrate", …), in the interface language."""
    return QCoreApplication.translate("calibrate", text)


def _set_up(table: QTableWidget, columns: list[str], name: str) -> None:
    """The page's table look: named, headed by ``columns``, whole rows selected, columns
    sized to their contents with the last one stretched."""
    table.setObjectName(name)
    table.setHorizontalHeaderLabels(columns)
    table.verticalHeader().hide()
    table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
    table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
    table.horizontalHeader().setStretchLastSection(True)


def _table(columns: list[str], name: str) -> QTableWidget:
    table = QTableWidget(0, len(columns))
    _set_up(table, columns, name)
    table.verticalHeader().setDefaultSectionSize(22)
    return table


def _item(text: str, editable: bool = False, tip: str = "") -> QTableWidgetItem:
    item = QTableWidgetItem(text)
    if not editable:
        item.setFlags(item.flags() & ~Qt.ItemFlag.ItemIsEditable)
    if tip:
        item.setToolTip(tip)
    return item


# What a target that is not an independent figure is called in the residuals table.
DEPENDENCE_LABELS = {
    "refused": QT_TRANSLATE_NOOP("calibrate", "refused"),
    "merged": QT_TRANSLATE_NOOP("calibrate", "merged"),
}


def _g(value: float | None) -> str:
    return "—" if value is None or (isinstance(value, float) and math.isnan(value)) else f"{value:.5g}"


def _mark(item: QTableWidgetItem, problem: str | None) -> None:
    """Mark a cell whose entry was refused (``problem`` says why), or clear the mark."""
    item.setBackground(pg.mkColor(INVALID) if problem else Qt.GlobalColor.transparent)
    item.setToolTip(problem or "")


class ParameterTable(QTableWidget):
    """The parameters: label, unit, start, lower, upper, plausible range, path; start and the
    ranges are edited in place, an invalid entry is marked and left as it was."""

    COLUMNS = (
        QT_TRANSLATE_NOOP("calibrate", "Parameter"),
        QT_TRANSLATE_NOOP("calibrate", "Unit"),
        QT_TRANSLATE_NOOP("calibrate", "Start"),
        QT_TRANSLATE_NOOP("calibrate", "Lower"),
        QT_TRANSLATE_NOOP("calibrate", "Upper"),
        QT_TRANSLATE_NOOP("calibrate", "Plausible range"),
        QT_TRANSLATE_NOOP("calibrate", "Path"),
    )

    def __init__(self, document: ProjectDocument) -> None:
        super().__init__(0, len(self.COLUMNS))
        _set_up(self, [tr(c) for c in self.COLUMNS], "parameterTable")
        self.document = document
        self.parameters: list[Parameter] = []
        self.itemChanged.connect(self._edited)

    def set_parameters(self, parameters: list[Parameter]) -> None:
        self.parameters = list(parameters)
        self.blockSignals(True)
        self.setRowCount(0)
        for p in self.parameters:
            self._append_row(p)
        self.blockSignals(False)

    def add(self, parameter: Parameter) -> None:
        self.parameters.append(parameter)
        self.blockSignals(True)
        self._append_row(parameter)
        self.blockSignals(False)

    def remove_selected(self) -> None:
        rows = sorted({i.row() for i in self.selectedIndexes()}, reverse=True)
        for row in rows:
            del self.parameters[row]
            self.removeRow(row)

    def _append_row(self, p: Parameter) -> None:
        row = self.rowCount()
        self.insertRow(row)
        label, unit = parameter_label(p.path, self.document.project.drive_names)
        start = p.initial if p.initial is not None else current_value(self.document.project, p.path)
        cells = [
            _item(label, tip=p.reason or p.path),
            _item(unit),
            _item(f"{start:.6g}", True),
            _item(f"{p.lower:.6g}", True),
            _item(f"{p.upper:.6g}", True),
            _item(f"{p.plausible[0]:.4g} – {p.plausible[1]:.4g}", True),
            _item(p.path),
        ]
        for col, cell in enumerate(cells):
            self.setItem(row, col, cell)

    def _edited(self, item: QTableWidgetItem) -> None:
        row, col = item.row(), item.column()
        data = self.parameters[row].model_dump()
        try:
            text = item.text().replace(",", ".") if col != 5 else item.text()
            if col == 2:
                data["initial"] = float(text)
            elif col in (3, 4):
                data["lower" if col == 3 else "upper"] = float(text)
            elif col == 5:
                match = _RANGE.match(text)
                if not match:
                    raise ValueError(QCoreApplication.translate("calibrate", "write the range as low – high"))
                data["plausible"] = (float(match.group(1)), float(match.group(2)))
            self.parameters[row] = Parameter.model_validate(data)
        except ValidationError as exc:
            _mark(item, format_validation_error(exc))
        except ValueError as exc:
            _mark(item, str(exc))
        else:
            _mark(item, None)


class TargetTable(QTableWidget):
    """The targets: name, scenario, what is compared, unit, value, tolerance."""

    COLUMNS = (
        QT_TRANSLATE_NOOP("calibrate", "Target"),
        QT_TRANSLATE_NOOP("calibrate", "Scenario"),
        QT_TRANSLATE_NOOP("calibrate", "Figure"),
        QT_TRANSLATE_NOOP("calibrate", "Value"),
        QT_TRANSLATE_NOOP("calibrate", "Tolerance"),
        QT_TRANSLATE_NOOP("calibrate", "Unit"),
    )

    def __init__(self, drive_names: Callable[[], Sequence[str]]) -> None:
        """``drive_names()`` names the project's drives (a target's drive is shown by them)."""
        super().__init__(0, len(self.COLUMNS))
        _set_up(self, [tr(c) for c in self.COLUMNS], "targetTable")
        self.drive_names = drive_names
        self.targets: list[Any] = []
        self.itemChanged.connect(self._edited)

    def set_targets(self, targets: list[Any]) -> None:
        self.targets = []
        self.setRowCount(0)
        for t in targets:
            self.add(t)

    def add(self, target: Any) -> None:
        self.targets.append(target)
        self.blockSignals(True)
        row = self.rowCount()
        self.insertRow(row)
        series = isinstance(target, SeriesTarget)
        value = "—" if series else f"{target.value:.6g}"
        tolerance = (
            ", ".join(f"{c.tolerance:g} {c.unit}" for c in target.columns)
            if series
            else (f"{target.tolerance:.6g}")
        )
        unit = "" if series else target.unit
        cells = [
            _item(target.name),
            _item(target.scenario),
            _item(target_label(target, self.drive_names())),
            _item(value, not series),
            _item(tolerance, not series),
            _item(unit),
        ]
        for col, cell in enumerate(cells):
            self.setItem(row, col, cell)
        self.blockSignals(False)

    def remove_selected(self) -> None:
        for row in sorted({i.row() for i in self.selectedIndexes()}, reverse=True):
            del self.targets[row]
            self.removeRow(row)

    def _edited(self, item: QTableWidgetItem) -> None:
        row, col = item.row(), item.column()
        key = {3: "value", 4: "tolerance"}.get(col)
        if key is None:
            return
        target = self.targets[row]
        try:
            self.targets[row] = type(target).model_validate(
                {**target.model_dump(), key: float(item.text().replace(",", "."))}
            )
        except ValidationError as exc:
            _mark(item, format_validation_error(exc))
        except ValueError as exc:
            _mark(item, str(exc))
        else:
            _mark(item, None)


def make_iterations_table() -> QTableWidget:
    table = _table(
        [
            QCoreApplication.translate("calibrate", "Iteration"),
            QCoreApplication.translate("calibrate", "Cost"),
            QCoreApplication.translate("calibrate", "Engine runs"),
            QCoreApplication.translate("calibrate", "Time (s)"),
        ],
        "iterationsTable",
    )
    table.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
    return table


class ResultView:
    """The result's tables (``tables``: fitted values, targets, correlation, warnings) and
    plots (``plots``: targets against the model, cost per iteration)."""

    def __init__(self, drive_names: Callable[[], Sequence[str]]) -> None:
        """``drive_names()`` names the project's drives (a parameter's drive is shown by them)."""
        self.drive_names = drive_names
        self.fitted = _table(
            [tr(c) for c in FITTED_COLUMNS],
            "fittedTable",
        )
        self.residuals = _table(
            [tr(c) for c in RESIDUAL_COLUMNS],
            "residualTable",
        )
        self.correlation = _table([], "correlationTable")
        self.warnings = QLabel()
        self.warnings.setObjectName("calibrationWarnings")
        self.warnings.setWordWrap(True)
        self.warnings.setStyleSheet("color: #8a4b00;")
        self.summary = QLabel()
        self.summary.setWordWrap(True)
        tabs = QTabWidget()
        for widget, title in (
            (self.fitted, QCoreApplication.translate("calibrate", "Fitted values")),
            (self.residuals, QCoreApplication.translate("calibrate", "Residuals")),
            (self.correlation, QCoreApplication.translate("calibrate", "Correlation")),
        ):
            widget.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
            tabs.addTab(widget, title)
        self.tables = QWidget()
        layout = QVBoxLayout(self.tables)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(QLabel(QCoreApplication.translate("calibrate", "<b>Result</b>")))
        layout.addWidget(self.summary)
        layout.addWidget(tabs, 2)
        # A long list of warnings scrolls under the tables rather than running off a laptop's
        # screen; the area is hidden while there are none.
        self.warnings_area = QScrollArea()
        self.warnings_area.setWidgetResizable(True)
        self.warnings_area.setFrameShape(QFrame.Shape.NoFrame)
        self.warnings_area.setWidget(self.warnings)
        self.warnings_area.hide()
        layout.addWidget(self.warnings_area, 1)
        self._build_plots()

    def _build_plots(self) -> None:
        # Targets down the side, where their names have room; the deviation along the bottom.
        self.targets_plot = make_plot(
            QCoreApplication.translate("calibrate", "Targets and the model"),
            QCoreApplication.translate("calibrate", "Target"),
            "",
            QCoreApplication.translate("calibrate", "(model − target) / tolerance"),
            "1",
            legend_columns=2,
        )
        self.targets_plot.setObjectName("targetsPlot")
        self.targets_plot.getPlotItem().invertY(True)  # the first target at the top, as in the table
        band = pg.LinearRegionItem(
            (-1.0, 1.0),
            orientation="vertical",
            movable=False,
            brush=pg.mkBrush(0, 158, 115, 40),
            pen=pg.mkPen(None),
        )
        self.targets_plot.addItem(band)
        # Scatter items: a curve would clip its points to the view as if x rose along them.
        self.target_points = pg.ScatterPlotItem(
            name=QCoreApplication.translate("calibrate", "target ± tolerance (band)"),
            symbol="s",
            size=9,
            brush=pg.mkBrush("#009E73"),
            pen=pen(2),
        )
        self.model_points = pg.ScatterPlotItem(
            name=QCoreApplication.translate("calibrate", "model"),
            symbol="o",
            size=9,
            brush=pg.mkBrush("#D55E00"),
            pen=pen(1),
        )
        for points in (self.target_points, self.model_points):
            self.targets_plot.addItem(points)
        self.cost_plot = make_plot(
            QCoreApplication.translate("calibrate", "Cost per iteration"),
            QCoreApplication.translate("calibrate", "Cost ½ Σ (residual / tolerance)²"),
            "1",
            QCoreApplication.translate("calibrate", "Iteration"),
            "",
        )
        self.cost_plot.setObjectName("costPlot")
        self.cost_plot.getPlotItem().setLogMode(y=True)
        self.cost_curve = add_curve(self.cost_plot, QCoreApplication.translate("calibrate", "cost"), 0)
        self.cost_curve.setSymbol("o")
        self.cost_curve.setSymbolSize(6)
        self.plots = QSplitter(Qt.Orientation.Vertical)
        self.plots.addWidget(self.targets_plot)
        self.plots.addWidget(self.cost_plot)
        self.plots.setSizes([440, 260])  # the targets' names need the height more than the cost
        self._costs: list[tuple[int, float]] = []

    def start(self, calibration: Calibration) -> None:
        """A fit of ``calibration`` starts: the plots and tables empty."""
        self.clear_costs()
        self.show_result(None, list(calibration.parameters))

    def clear_costs(self) -> None:
        """No iteration drawn in the cost plot."""
        self._costs = []
        self.cost_curve.setData([], [])

    def add_iteration(self, table: QTableWidget, it: Iteration, parameters: list[Parameter]) -> None:
        """A row of the iterations table and a point of the cost plot."""
        if table.columnCount() != 4 + len(it.values):
            table.setColumnCount(4 + len(it.values))
        headers = [
            QCoreApplication.translate("calibrate", "Iteration"),
            QCoreApplication.translate("calibrate", "Cost"),
            QCoreApplication.translate("calibrate", "Engine runs"),
            QCoreApplication.translate("calibrate", "Time (s)"),
        ]
        for path in it.values:
            label, unit = parameter_label(path, self.drive_names())
            headers.append(f"{label} ({unit})" if unit else label)
        table.setHorizontalHeaderLabels(headers)
        row = table.rowCount()
        table.insertRow(row)
        cells = [str(it.iteration), f"{it.cost:.5g}", str(it.runs), f"{it.wall_time_s:.1f}"]
        cells += [f"{v:.6g}" for v in it.values.values()]
        for col, text in enumerate(cells):
            table.setItem(row, col, _item(text))
        table.scrollToBottom()
        self._costs.append((it.iteration, max(it.cost, 1e-12)))
        x, y = zip(*self._costs, strict=True)
        self.cost_curve.setData(np.array(x, dtype=float), np.array(y))
        item = self.cost_plot.getPlotItem()
        item.getAxis("bottom").setTickSpacing(max(1, len(x) // 8), 1)  # whole iterations
        # At least a decade of cost: a nearly flat cost must look flat, not fill the plot.
        low, high = np.log10(min(y)), np.log10(max(y))
        middle = 0.5 * (low + high)
        item.setYRange(min(low, middle - 0.5), max(high, middle + 0.5))

    def show_result(self, result: CalibrationResult | None, parameters: list[Parameter]) -> None:
        """Fill tables and the targets plot from ``result`` (None: empty them)."""
        for table in (self.fitted, self.residuals, self.correlation):
            table.setRowCount(0)
        self.target_points.setData([], [])
        self.model_points.setData([], [])
        if result is None:
            self.summary.setText(QCoreApplication.translate("calibrate", "No result yet."))
            self.warnings.setText("")
            self.warnings_area.hide()
            return
        self.summary.setText(
            QCoreApplication.translate(
                "calibrate",
                "{status} at {date}: cost {cost:.4g}, {iterations} iterations, {runs} engine runs, {t:.0f} s",
            ).format(
                status=QCoreApplication.translate("calibrate",
                                                  RESULT_STATUS.get(result.status, result.status)),
                date=local_time_text(result.date),  # kept as ISO UTC, shown in local time
                cost=result.cost,
                iterations=result.iterations,
                runs=result.runs,
                t=result.wall_time_s,
            )
        )
        if result.degrees_of_freedom is not None:
            self.summary.setText(self.summary.text() + "\n" + QCoreApplication.translate(
                "calibrate", "{independent} independent targets of {targets} for {parameters} parameters: "
                "{dof} degrees of freedom").format(
                    independent=result.independent_targets, targets=len(result.targets),
                    parameters=len(result.parameters), dof=result.degrees_of_freedom))
        self._fill_fitted(result)
        self._fill_residuals(result)
        self._fill_correlation(result)
        self.warnings.setText(
            "\n".join(
                QCoreApplication.translate("calibrate", "Warning: {w}").format(w=catalog_text(w))
                for w in result.warnings
            )
        )
        self.warnings_area.setVisible(bool(result.warnings))

    def _fill_fitted(self, result: CalibrationResult) -> None:
        for p in result.parameters:
            label, unit = parameter_label(p.path, self.drive_names())
            row = self.fitted.rowCount()
            self.fitted.insertRow(row)
            bound = QCoreApplication.translate("calibrate", " (on a bound)") if p.on_bound else ""
            # On a bound the value is no fit: a mismatch, with what the targets want beyond it.
            error = _g(p.std_error) if not p.on_bound else QCoreApplication.translate(
                "calibrate", "mismatch, wants {wanted}").format(wanted=_g(p.wanted))
            for col, text in enumerate(
                (
                    label,
                    f"{p.value:.6g}",
                    error,
                    unit,
                    f"{p.initial:.6g}",
                    f"{p.lower:.4g} – {p.upper:.4g}{bound}",
                )
            ):
                self.fitted.setItem(row, col, _item(text, tip=p.path))

    def _fill_residuals(self, result: CalibrationResult) -> None:
        names = []
        roles = {d.target: d for d in result.dependences}
        for k, t in enumerate(result.targets):
            self.residuals.insertRow(k)
            role = roles.get(t.name)
            name = t.name if role is None else QCoreApplication.translate(
                "calibrate", "{name} ({action})").format(
                    name=t.name,
                    action=QCoreApplication.translate("calibrate", DEPENDENCE_LABELS[role.action]))
            cells = (name, _g(t.target), _g(t.model), _g(t.residual), f"{t.normalized:+.3g}")
            for col, text in enumerate(cells):
                self.residuals.setItem(k, col, _item(text))
            names.append((k, t.name if len(t.name) <= 32 else t.name[:31] + "…"))
        y = np.arange(len(result.targets), dtype=float)
        self.target_points.setData(np.zeros_like(y), y)
        deviation = np.array([t.normalized for t in result.targets])
        self.model_points.setData(deviation, y)
        item = self.targets_plot.getPlotItem()
        reach = max(1.5, float(np.max(np.abs(deviation), initial=0.0)) + 0.3)
        item.setXRange(-reach, reach, padding=0)
        axis = item.getAxis("left")
        axis.setTicks([names])
        # Every name shown, at a size its row has room for, and the axis as wide as the longest
        # (pyqtgraph would drop the labels that touch and let the longest run into the title).
        font = QFont(axis.font())
        if len(names) > 6:  # a dozen names in the plot's height: the small size that reads
            font.setPointSizeF(7.5)
        axis.setStyle(tickFont=font, textFillLimits=[(0, 1.0)])
        longest = max((QFontMetrics(font).horizontalAdvance(text) for _, text in names), default=0)
        axis.setWidth(longest + 36)  # the ticks and the axis title beside the names
        item.setYRange(-1.6, max(len(names) - 0.3, 0.5), padding=0)  # a free row for the legend

    def _fill_correlation(self, result: CalibrationResult) -> None:
        labels = [parameter_label(p.path, self.drive_names())[0] for p in result.parameters]
        short = [s if len(s) <= 24 else s[:23] + "…" for s in labels]
        self.correlation.setColumnCount(1 + len(labels))
        self.correlation.setHorizontalHeaderLabels(["", *short])
        for i, row in enumerate(result.correlation):
            self.correlation.insertRow(i)
            self.correlation.setItem(i, 0, _item(short[i], tip=labels[i]))
            for j, value in enumerate(row):
                self.correlation.setItem(i, j + 1, _item("—" if value is None else f"{value:+.3f}"))
