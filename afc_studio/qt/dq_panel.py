"""The dq motor's equivalent circuit in stage 2: the estimate from the nameplate, the user's own
circuit, the torque, power-factor figures both give against the nameplate, and the torque–speed
curves of the simplified and the dq model side by side.

The circuit is estimated by the engine (:func:`estimate_dq_parameters`, a few milliseconds once
SciPy is loaded) and evaluated with its steady-state equations; nothing is recomputed here.
"""

from __future__ import annotations

import json
import math

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtWidgets import (
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.project.model import DqParameters, Motor
from afc_studio.qt.document import FieldPath, ProjectDocument
from afc_studio.qt.forms import ModelForm, field_text, field_unit, format_number
from afc_studio.qt.plots import add_curve, make_plot

CURVE_POINTS = 400


def _cell(text: str, numeric: bool = False) -> QTableWidgetItem:
    item = QTableWidgetItem(text)
    if numeric:
        item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
    return item


def _read_only_table(columns: list[str], rows: int) -> QTableWidget:
    table = QTableWidget(rows, len(columns))
    table.setHorizontalHeaderLabels(columns)
    table.verticalHeader().hide()
    table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
    table.setFocusPolicy(Qt.FocusPolicy.NoFocus)
    table.verticalHeader().setDefaultSectionSize(22)
    header = table.horizontalHeader()
    header.setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
    header.setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
    table.setFixedHeight(24 + 22 * rows + 4)
    return table


class DqCircuitPanel(QGroupBox):
    """One drive's dq circuit: shown while its motor model is 'dq'.

    With ``motor.dq`` empty the engine estimates the circuit from the nameplate at every run;
    the panel shows that estimate read-only. "Use the estimate as my circuit" stores it in
    ``motor.dq`` (one undo step) and makes it editable; "Back to the estimate" empties it.
    """

    def __init__(
        self, document: ProjectDocument, drive: int, drive_name: str, parent: QWidget | None = None
    ) -> None:
        super().__init__(self.tr("{0} motor: dq equivalent circuit").format(drive_name), parent)
        self.setObjectName(f"dqPanel{drive}")
        self.document = document
        self.motor_path: FieldPath = ("drives", drive, "motor")
        self._estimates: dict[str, DqParameters] = {}

        self.status = QLabel()
        self.status.setObjectName("dqStatus")
        self.status.setWordWrap(True)
        self.estimate_table = _read_only_table(
            [self.tr("Circuit parameter (per phase, star)"), self.tr("Estimate"), self.tr("Unit")],
            len(DqParameters.model_fields),
        )
        self.estimate_table.setObjectName("dqEstimate")
        for row, (name, info) in enumerate(DqParameters.model_fields.items()):
            text = field_text(info.description) if info.description else name
            label = _cell(text)
            label.setToolTip(text)  # the longest is cut in the column
            self.estimate_table.setItem(row, 0, label)
            self.estimate_table.setItem(row, 2, _cell(field_unit(info) or "–"))
        self.circuit_form = ModelForm(
            self.tr("My circuit (edit to change the run)"), document, (*self.motor_path, "dq"), DqParameters
        )
        self.figures_table = _read_only_table(
            [self.tr("Figure"), self.tr("Circuit"), self.tr("Nameplate"), self.tr("Deviation")], 4
        )
        self.figures_table.setObjectName("dqFigures")
        self.message = QLabel()
        self.message.setStyleSheet("color: #c62828;")
        self.message.setWordWrap(True)
        self.message.hide()

        buttons = self._buttons()
        self._build_curve_plot()

        layout = QVBoxLayout(self)
        layout.addWidget(self.status)
        layout.addWidget(self.estimate_table)
        layout.addWidget(self.circuit_form)
        layout.addLayout(buttons)
        layout.addWidget(self.figures_table)
        layout.addWidget(self.message)
        layout.addWidget(self.curve_plot)
        document.changed.connect(self._on_changed)
        self.refresh()

    def _buttons(self) -> QHBoxLayout:
        """Use the estimate as the circuit, or go back to the estimate."""
        self.use_button = QPushButton(self.tr("Use the estimate as my circuit"))
        self.use_button.setObjectName("useDqEstimate")
        self.use_button.setToolTip(
            self.tr("Store the estimated circuit in the project so its values can be edited (undoable)")
        )
        self.use_button.clicked.connect(self.use_estimate)
        self.back_button = QPushButton(self.tr("Back to the estimate"))
        self.back_button.setObjectName("backToDqEstimate")
        self.back_button.setToolTip(
            self.tr("Discard my circuit: the run estimates it from the nameplate again (undoable)")
        )
        self.back_button.clicked.connect(self.back_to_estimate)
        buttons = QHBoxLayout()
        buttons.addWidget(self.use_button)
        buttons.addWidget(self.back_button)
        buttons.addStretch(1)
        return buttons

    def _build_curve_plot(self) -> None:
        """The steady torque–speed curves, simplified and dq, with the nameplate points."""
        self.curve_plot = make_plot(
            self.tr("Steady torque–speed curve"),
            self.tr("Torque"),
            "kN·m",
            self.tr("Motor speed"),
            "r/min",
            legend_columns=1,
        )
        self.curve_plot.setObjectName("dqTorqueSpeed")
        # Bottom left is below both curves at any slip; the top right holds the breakdown peak.
        self.curve_plot.getPlotItem().legend.setOffset((8, -8))
        self.curve_plot.setMinimumHeight(230)
        self.simplified_curve = add_curve(self.curve_plot, self.tr("simplified (catalog curve)"), 0)
        self.dq_curve = add_curve(self.curve_plot, self.tr("dq circuit, steady state"), 1, dashed=True)
        self.nameplate_points = self.curve_plot.getPlotItem().plot(
            name=self.tr("nameplate: starting, rated torque"),
            pen=None,
            symbol="o",
            symbolSize=7,
            symbolBrush="#000000",
        )

    @property
    def motor(self) -> Motor:
        return self.document.value(self.motor_path)

    def estimate(self) -> DqParameters:
        """The engine's estimate for the current nameplate (cached per nameplate)."""
        from afc_studio.engine.dq_motor import estimate_dq_parameters

        nameplate = self.motor.model_dump(exclude={"dq", "model", "name"})
        key = json.dumps(nameplate, sort_keys=True)
        if key not in self._estimates:
            self._estimates[key] = estimate_dq_parameters(self.motor)
        return self._estimates[key]

    def use_estimate(self) -> None:
        self._set_circuit(self.estimate().model_dump(), self.tr("dq circuit from the estimate"))

    def back_to_estimate(self) -> None:
        # A value typed wrong into the discarded circuit must not keep blocking the run.
        self.circuit_form.retarget(self.circuit_form.base_path)
        self._set_circuit(None, self.tr("dq circuit back to the estimate"))

    def _set_circuit(self, value: dict | None, label: str) -> None:
        problem = self.document.set_value((*self.motor_path, "dq"), value, label)
        self.message.setText(problem or "")
        self.message.setVisible(bool(problem))

    def _on_changed(self, path: FieldPath | None) -> None:
        if path is None or path[: len(self.motor_path)] == self.motor_path:
            self.refresh()

    def refresh(self) -> None:
        """Show the panel for a dq motor only, with the estimate or the user's circuit."""
        try:
            motor = self.motor
        except (AttributeError, IndexError):
            return
        self.setVisible(motor.model == "dq")
        if motor.model != "dq":
            return  # the estimate costs a fit: only made when it is shown
        own = motor.dq is not None
        self.estimate_table.setVisible(not own)
        self.circuit_form.setVisible(own)
        self.use_button.setEnabled(not own)
        self.back_button.setEnabled(own)
        self.status.setText(
            self.tr("Your circuit is used for the run. Its figures below are compared with the nameplate.")
            if own
            else self.tr(
                "No circuit given: the run uses this estimate, fitted to the nameplate's rated, "
                "breakdown and starting torque and power factor. Use it as your circuit to edit it."
            )
        )
        try:
            circuit = motor.dq if own else self.estimate()
        except (ValueError, ArithmeticError) as exc:
            text = self.tr("The circuit cannot be estimated from this nameplate: {0}")
            self.message.setText(text.format(exc))
            self.message.show()
            return
        self.message.hide()
        if not own:
            for row, name in enumerate(DqParameters.model_fields):
                self.estimate_table.setItem(row, 1, _cell(format_number(getattr(circuit, name)), True))
        self._show_figures(motor, circuit)

    def _show_figures(self, motor: Motor, circuit: DqParameters) -> None:
        from afc_studio.engine.components import SimplifiedMotor
        from afc_studio.engine.dq_motor import DqMotor
        from afc_studio.engine.drive_kernels import dq_steady_state

        dq = DqMotor.from_catalog(motor.model_copy(update={"dq": circuit}))
        simplified = SimplifiedMotor.from_catalog(motor)
        rated = motor.rated_speed_rpm * math.pi / 30.0
        speeds = np.linspace(0.0, dq.synchronous_speed, CURVE_POINTS)
        dq_torque = dq.torque(speeds)
        torque, power_factor, _current = dq_steady_state(dq.row, np.array([rated, 0.0]))
        rows = (
            (self.tr("Rated torque (kN·m)"), torque[0] / 1e3, motor.rated_torque_Nm / 1e3),
            (
                self.tr("Breakdown torque (kN·m)"),
                float(dq_torque.max()) / 1e3,
                motor.breakdown_torque_ratio * motor.rated_torque_Nm / 1e3,
            ),
            (
                self.tr("Starting torque (kN·m)"),
                torque[1] / 1e3,
                motor.starting_torque_ratio * motor.rated_torque_Nm / 1e3,
            ),
            (self.tr("Power factor at rated speed"), power_factor[0], motor.power_factor),
        )
        for row, (label, found, nameplate) in enumerate(rows):
            deviation = round(100.0 * (found / nameplate - 1.0), 1) + 0.0  # + 0.0: no "-0.0 %"
            self.figures_table.setItem(row, 0, _cell(label))
            self.figures_table.setItem(row, 1, _cell(f"{found:.4g}", True))
            self.figures_table.setItem(row, 2, _cell(f"{nameplate:.4g}", True))
            self.figures_table.setItem(row, 3, _cell(f"{deviation:+.1f} %", True))
        rpm = speeds * 30.0 / math.pi
        self.simplified_curve.setData(rpm, simplified.torque(speeds) / 1e3)
        self.dq_curve.setData(rpm, dq_torque / 1e3)
        self.nameplate_points.setData(
            [0.0, motor.rated_speed_rpm],
            [motor.starting_torque_ratio * motor.rated_torque_Nm / 1e3, motor.rated_torque_Nm / 1e3],
        )
