"""What a calibration can fit and fit to, for the Calibrate page: the tree of the project's
numeric fields, the labelled figures of a run summary, and the dialogs that add them.

Labels are the model's field descriptions (translated in the context ``fields``), never the
internal names; a path is shown beside its label only where the user needs to tell fields
apart.
"""

from __future__ import annotations

import types
import typing
from collections.abc import Sequence
from typing import Any

from pydantic import BaseModel
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtWidgets import (
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QDoubleSpinBox,
    QFormLayout,
    QLabel,
    QListWidget,
    QListWidgetItem,
    QSpinBox,
    QTreeWidget,
    QTreeWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.calibrate.parameters import current_value
from afc_studio.project.calibration import Parameter, SignalTarget, SummaryTarget
from afc_studio.project.model import Project, field_unit
from afc_studio.qt.forms import field_text
from afc_studio.qt.plots import TWO_DRIVES, drive_text

# Parts of the project a calibration does not fit (scenarios are what the targets come from).
NOT_FITTED = {
    "schema_version",
    "scenarios",
    "compared_runs",
    "stage_states",
    "calibrations",
    "discretisation",
    "objectives",
    "design",
}
ALL_DRIVES = QT_TRANSLATE_NOOP("calibrate", "All drives")
BOTH_DRIVES = QT_TRANSLATE_NOOP("calibrate", "Both drives")
ONE_DRIVE = QT_TRANSLATE_NOOP("calibrate", "{drive} drive")
COUPLER_FACTORS = (
    ("lambda_scale", QT_TRANSLATE_NOOP("calibrate", "Factor on the coupler's whole λ(i) curve"), ""),
    ("stall_scale", QT_TRANSLATE_NOOP("calibrate", "Factor on the coupler's stall end λ(0)"), ""),
)
# Names of the project's parts (the model gives its fields descriptions, not its parts).
PARTS = {
    "conveyor": QT_TRANSLATE_NOOP("calibrate", "conveyor"),
    "material": QT_TRANSLATE_NOOP("calibrate", "material"),
    "chain": QT_TRANSLATE_NOOP("calibrate", "chain"),
    "friction": QT_TRANSLATE_NOOP("calibrate", "friction"),
    "loaded": QT_TRANSLATE_NOOP("calibrate", "loaded run"),
    "unloaded": QT_TRANSLATE_NOOP("calibrate", "return run"),
    "motor": QT_TRANSLATE_NOOP("calibrate", "motor"),
    "coupler": QT_TRANSLATE_NOOP("calibrate", "fluid coupler"),
    "gearbox": QT_TRANSLATE_NOOP("calibrate", "gearbox"),
    "sprocket": QT_TRANSLATE_NOOP("calibrate", "sprocket"),
}
# Summary figures a target can name: (label, JSON key path with {d} drive or {k} volume, unit).
FIGURES: tuple[tuple[str, str, str], ...] = (
    (QT_TRANSLATE_NOOP("calibrate", "Steady chain speed"), "steady.chain_speed_m_s", "m/s"),
    (QT_TRANSLATE_NOOP("calibrate", "Steady capacity"), "steady.capacity_t_h", "t/h"),
    (QT_TRANSLATE_NOOP("calibrate", "Steady motor power"), "steady.motor_power_kW[{d}]", "kW"),
    (
        QT_TRANSLATE_NOOP("calibrate", "Steady motor power, share of rated"),
        "steady.motor_power_pct_rated[{d}]",
        "%",
    ),
    (QT_TRANSLATE_NOOP("calibrate", "Steady head load share"), "steady.head_load_share_pct", "%"),
    (QT_TRANSLATE_NOOP("calibrate", "Steady tension of a volume"), "steady.tension_kN[{k}]", "kN"),
    (QT_TRANSLATE_NOOP("calibrate", "Highest tension"), "extremes.max_tension_kN", "kN"),
    (QT_TRANSLATE_NOOP("calibrate", "Lowest tension"), "extremes.min_tension_kN", "kN"),
    (
        QT_TRANSLATE_NOOP("calibrate", "Highest tension of a volume"),
        "extremes.max_tension_kN_by_element[{k}]",
        "kN",
    ),
    (QT_TRANSLATE_NOOP("calibrate", "Highest motor torque"), "extremes.motor_max_torque_Nm[{d}]", "N·m"),
    (QT_TRANSLATE_NOOP("calibrate", "Highest motor power"), "extremes.motor_max_power_kW[{d}]", "kW"),
    (
        QT_TRANSLATE_NOOP("calibrate", "Lowest motor speed once run up"),
        "extremes.motor_min_speed_rpm[{d}]",
        "r/min",
    ),
    (QT_TRANSLATE_NOOP("calibrate", "Final chain speed"), "final.chain_speed_m_s", "m/s"),
)
# Extremes of a drive's signal after a given time (SignalTarget): (label, signal of drive
# {name}, unit).
SIGNAL_FIGURES: tuple[tuple[str, str, str], ...] = (
    (QT_TRANSLATE_NOOP("calibrate", "Highest motor torque after a time"), "{name}_motor_torque", "N·m"),
    (QT_TRANSLATE_NOOP("calibrate", "Highest motor power after a time"), "{name}_motor_power", "kW"),
)

_OK_CANCEL = QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel


def tr(text: str) -> str:
    """A label marked with QT_TRANSLATE_NOOP("calibrate", …), in the interface language."""
    return QCoreApplication.translate("calibrate", text)


def drive_choices(names: Sequence[str]) -> list[tuple[str, str]]:
    """(path prefix, label) of "every drive" and of each drive: ``drives[*]``, ``drives[0]`` …"""
    every = tr(BOTH_DRIVES if len(names) == 2 else ALL_DRIVES)
    each = [(f"drives[{k}]", tr(ONE_DRIVE).format(drive=drive_text(n))) for k, n in enumerate(names)]
    return ([("drives[*]", every)] if len(names) > 1 else []) + each


def _float_field(annotation: Any) -> bool:
    return annotation is float


def _submodel(annotation: Any) -> type[BaseModel] | None:
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    if typing.get_origin(annotation) in (typing.Union, types.UnionType):
        models = [a for a in typing.get_args(annotation) if isinstance(a, type) and issubclass(a, BaseModel)]
        return models[0] if len(models) == 1 else None
    return None


def numeric_fields(model: type[BaseModel], prefix: str) -> list[tuple[str, str, str, list[Any]]]:
    """(path, label, unit, children) of every real-valued field under ``model``; a part is a
    node whose children are its fields (leaves have no children)."""
    out: list[tuple[str, str, str, list[Any]]] = []
    for name, info in model.model_fields.items():
        path = f"{prefix}.{name}" if prefix else name
        sub = _submodel(info.annotation)
        if sub is not None or not info.description:
            label = tr(PARTS[name]) if name in PARTS else name.replace("_", " ")
            label = label[:1].upper() + label[1:]
        else:
            label = field_text(info.description)
        if sub is not None:
            children = numeric_fields(sub, path)
            if children:
                out.append((path, label, "", children))
        elif _float_field(info.annotation):
            out.append((path, label, field_unit(info), []))
    return out


def parameter_label(path: str, names: Sequence[str] = TWO_DRIVES) -> tuple[str, str]:
    """(label, unit) of a parameter path: the field's description, with the part (and the
    drive, of the drives ``names``) it belongs to: ``Sliding friction coefficient μ_c
    (friction, loaded run)``."""
    parts = path.split(".")
    where = [tr(PARTS[p]) for p in parts[:-1] if p in PARTS]
    if parts[0].startswith("drives["):
        drive = dict(drive_choices(names)).get(parts[0], parts[0])
        where.append(drive[:1].lower() + drive[1:])
        for name, label, unit in COUPLER_FACTORS:
            if parts[-1] == name:
                return f"{tr(label)} ({where[-1]})", unit
    drive = ", ".join(where)
    model: type[BaseModel] = Project
    label, unit = path, ""
    for part in parts:
        name = part.split("[")[0]
        info = model.model_fields.get(name)
        if info is None:
            return path, ""
        annotation = info.annotation
        if name == "drives":
            annotation = typing.get_args(annotation)[0]
        sub = _submodel(annotation)
        if sub is not None:
            model = sub
            continue
        label = field_text(info.description) if info.description else name
        unit = field_unit(info)
    return (f"{label} ({drive})" if drive else label), unit


def default_parameter(project: Project, path: str) -> Parameter:
    """A new parameter at ``path``: the plausible range and bounds of a calibration of the
    project that fits it already, else ½ to 2 × the project's value (±1 about 0), narrowed to
    the field's own limits."""
    for calibration in project.calibrations:
        for p in calibration.parameters:
            if p.path == path:
                return p.model_copy(update={"initial": None})
    value = current_value(project, path)
    low, high = sorted((0.5 * value, 2.0 * value)) if value else (-1.0, 1.0)
    info = _field_info(path)
    for item in info.metadata if info is not None else []:
        for attr in ("ge", "gt"):
            if getattr(item, attr, None) is not None:
                low = max(low, float(getattr(item, attr)))
        for attr in ("le", "lt"):
            if getattr(item, attr, None) is not None:
                high = min(high, float(getattr(item, attr)))
    return Parameter(path=path, lower=low, upper=high, plausible=(low, high))


def _field_info(path: str) -> Any:
    model: type[BaseModel] = Project
    info = None
    for part in path.split("."):
        name = part.split("[")[0]
        info = model.model_fields.get(name)
        if info is None:
            return None
        annotation = typing.get_args(info.annotation)[0] if name == "drives" else info.annotation
        model = _submodel(annotation) or model
    return info


class ParameterPicker(QDialog):
    """A tree of the project's real-valued fields by part; the chosen leaf's path is ``path``."""

    def __init__(self, project: Project, taken: set[str], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Add a parameter to fit"))
        self.tree = QTreeWidget()
        self.tree.setObjectName("parameterTree")
        self.tree.setHeaderLabels([self.tr("Field"), self.tr("Unit"), self.tr("Value")])
        self._project = project
        for path, label, unit, children in numeric_fields(Project, ""):
            if path.split(".")[0] in NOT_FITTED:
                continue
            self._add(self.tree.invisibleRootItem(), path, label, unit, children, taken)
        drive_model = typing.get_args(Project.model_fields["drives"].annotation)[0]
        for key, label in drive_choices(project.drive_names):
            node = QTreeWidgetItem(self.tree, [label])
            for path, sub_label, unit, children in numeric_fields(drive_model, key):
                self._add(node, path, sub_label, unit, children, taken)
            for name, factor_label, unit in COUPLER_FACTORS:
                path = f"{key}.coupler.{name}"
                if path not in taken:
                    leaf = QTreeWidgetItem(node, [tr(factor_label), unit, "1"])
                    leaf.setData(0, Qt.ItemDataRole.UserRole, path)
                    leaf.setToolTip(0, path)
        self.tree.header().resizeSection(0, 420)
        self.tree.itemDoubleClicked.connect(lambda item, _c: self._accept_leaf(item))
        buttons = QDialogButtonBox(_OK_CANCEL)
        buttons.accepted.connect(lambda: self._accept_leaf(self.tree.currentItem()))
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(QLabel(self.tr("Choose the field whose value is unknown (double-click):")))
        layout.addWidget(self.tree)
        layout.addWidget(buttons)
        self.resize(640, 560)
        self.path: str | None = None

    def _add(
        self, parent: QTreeWidgetItem, path: str, label: str, unit: str, children: list[Any], taken: set[str]
    ) -> None:
        if children:
            node = QTreeWidgetItem(parent, [label])
            for child in children:
                self._add(node, *child, taken)
            return
        if path in taken:
            return
        try:
            value = f"{current_value(self._project, path):.6g}"
        except ValueError:
            return  # not a number in this project (an empty optional value)
        leaf = QTreeWidgetItem(parent, [label, unit, value])
        leaf.setData(0, Qt.ItemDataRole.UserRole, path)
        leaf.setToolTip(0, path)

    def leaf(self, path: str) -> QTreeWidgetItem | None:
        """The tree's item of ``path`` (tests pick through it)."""
        for item in self.tree.findItems("", Qt.MatchFlag.MatchContains | Qt.MatchFlag.MatchRecursive):
            if item.data(0, Qt.ItemDataRole.UserRole) == path:
                return item
        return None

    def _accept_leaf(self, item: QTreeWidgetItem | None) -> None:
        path = None if item is None else item.data(0, Qt.ItemDataRole.UserRole)
        if path:
            self.path = str(path)
            self.accept()


def figure_key(template: str, drive: int, volume: int) -> str:
    return template.format(d=drive, k=volume - 1)


def target_label(target: Any, names: Sequence[str] = TWO_DRIVES) -> str:
    """What a target compares, in words: its figure's label with drive (of the drives
    ``names``) or volume."""
    if isinstance(target, SummaryTarget):
        for label, template, _unit in FIGURES:
            if target.figure == template:
                return tr(label)
            head, bracket, _rest = template.partition("[")
            if bracket and target.figure.startswith(head + "["):
                index = int(target.figure[len(head) + 1 : -1])
                which = (drive_text(names[index]) if index < len(names) else str(index + 1)) \
                    if "{d}" in template else f"F{index + 1}"
                return f"{tr(label)}, {which}"
        return target.figure
    if isinstance(target, SignalTarget):
        return QCoreApplication.translate("calibrate", "{statistic} of {signal} from {start:g} s").format(
            statistic=target.statistic, signal=target.signal, start=target.start_s
        )
    return QCoreApplication.translate("calibrate", "measured series {file}").format(file=target.file)


class TargetDialog(QDialog):
    """A target figure: scenario, figure (with drive or volume), value, tolerance."""

    def __init__(self, project: Project, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Add a target figure"))
        self.scenario = QComboBox()
        self.scenario.setObjectName("targetScenario")
        self.scenario.addItems([s.name for s in project.scenarios])
        self.figure = QListWidget()
        self.figure.setObjectName("targetFigure")
        for label, template, unit in FIGURES:
            item = QListWidgetItem(f"{tr(label)} ({unit})")
            item.setData(Qt.ItemDataRole.UserRole, ("summary", template, unit))
            self.figure.addItem(item)
        for label, signal, unit in SIGNAL_FIGURES:
            item = QListWidgetItem(f"{tr(label)} ({unit})")
            item.setData(Qt.ItemDataRole.UserRole, ("signal", signal, unit))
            self.figure.addItem(item)
        self.figure.setCurrentRow(0)
        self.drive = QComboBox()
        self.drive.setObjectName("targetDrive")
        self.names = project.drive_names
        self.drive.addItems([drive_text(n) for n in self.names])
        self.volume = QSpinBox()
        self.volume.setRange(1, project.discretisation.elements)
        self.after = QDoubleSpinBox()
        self.after.setRange(0.0, 1e5)
        self.after.setSuffix(" s")
        self.value = QDoubleSpinBox()
        self.value.setObjectName("targetValue")
        self.value.setRange(-1e9, 1e9)
        self.value.setDecimals(4)
        self.tolerance = QDoubleSpinBox()
        self.tolerance.setObjectName("targetTolerance")
        self.tolerance.setRange(1e-6, 1e9)
        self.tolerance.setDecimals(4)
        self.tolerance.setValue(1.0)
        self.figure.currentRowChanged.connect(lambda _r: self._show_units())
        form = QFormLayout(self)
        form.addRow(self.tr("Scenario"), self.scenario)
        form.addRow(self.tr("Figure"), self.figure)
        form.addRow(self.tr("Drive"), self.drive)
        form.addRow(self.tr("Control volume"), self.volume)
        form.addRow(self.tr("After"), self.after)
        form.addRow(self.tr("Target value"), self.value)
        form.addRow(self.tr("Tolerance (its weight)"), self.tolerance)
        buttons = QDialogButtonBox(_OK_CANCEL)
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        form.addRow(buttons)
        self._show_units()

    def _show_units(self) -> None:
        kind, template, unit = self.figure.currentItem().data(Qt.ItemDataRole.UserRole)
        for box in (self.value, self.tolerance):
            box.setSuffix(f" {unit}")
        self.drive.setEnabled("{d}" in template or "{name}" in template)
        self.volume.setEnabled(kind == "summary" and "{k}" in template)
        self.after.setEnabled(kind == "signal")

    def target(self, taken: set[str]) -> SummaryTarget | SignalTarget:
        """The target entered, named uniquely among ``taken``."""
        kind, template, unit = self.figure.currentItem().data(Qt.ItemDataRole.UserRole)
        label = self.figure.currentItem().text().rsplit(" (", 1)[0]
        if "{d}" in template or "{name}" in template:
            label += f", {self.drive.currentText()}"
        if kind == "summary" and "{k}" in template:
            label += f", F{self.volume.value()}"
        name = f"{label} ({self.scenario.currentText()})"
        base, k = name, 2
        while name in taken:
            name, k = f"{base} {k}", k + 1
        common = {
            "name": name,
            "scenario": self.scenario.currentText(),
            "value": self.value.value(),
            "tolerance": self.tolerance.value(),
            "unit": unit,
        }
        if kind == "signal":
            signal = template.format(name=self.names[self.drive.currentIndex()])
            return SignalTarget(signal=signal, statistic="max", start_s=self.after.value(), **common)
        figure = figure_key(template, self.drive.currentIndex(), self.volume.value())
        return SummaryTarget(figure=figure, **common)
