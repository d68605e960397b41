"""What a design study can vary and collect, named for people: the numeric fields of the
project and of the base scenario by path, labelled from the model's field descriptions with
their units, and the figures of the study vocabulary.

The paths are those of :mod:`afc_studio.project.field_paths` (``friction.loaded.sliding``,
``drives[1].motor.rated_power_kW``, ``scenario.pretension_kN``); a label is never the path.
"""

from __future__ import annotations

import types
import typing
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from pydantic import BaseModel
from pydantic.fields import FieldInfo
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication

from afc_studio.project.field_paths import parse_path
from afc_studio.project.model import Project, Scenario, field_unit
from afc_studio.qt.forms import field_text
from afc_studio.qt.plots import TWO_DRIVES, drive_text
from afc_studio.study import figure_unit

SCENARIO_PREFIX = "scenario."
# Parts of the project that are not design inputs a study varies.
SKIPPED = {
    "schema_version",
    "name",
    "notes",
    "scenarios",
    "compared_runs",
    "stage_states",
    "calibrations",
    "studies",
    "objectives",
    "description",
}
EVERY_DRIVE = (QT_TRANSLATE_NOOP("study", "both drives"), QT_TRANSLATE_NOOP("study", "all drives"))
# The study vocabulary (afc_studio.study.VOCABULARY) in words; units come from figure_unit.
FIGURE_LABELS = {
    "tail_tension_kN": QT_TRANSLATE_NOOP("study", "Tail tension (steady, leaving the tail)"),
    "max_tension_kN": QT_TRANSLATE_NOOP("study", "Maximum chain tension"),
    "min_tension_kN": QT_TRANSLATE_NOOP("study", "Minimum chain tension"),
    "min_running_tension_kN": QT_TRANSLATE_NOOP("study", "Minimum running tension"),
    "max_tension_safety_factor": QT_TRANSLATE_NOOP("study", "Safety factor at the maximum tension"),
    "fatigue_life_h": QT_TRANSLATE_NOOP("study", "Chain fatigue life"),
    "chain_speed_m_s": QT_TRANSLATE_NOOP("study", "Steady chain speed"),
    "capacity_t_h": QT_TRANSLATE_NOOP("study", "Steady capacity"),
    "head_load_share_pct": QT_TRANSLATE_NOOP("study", "Head drive's share of the load"),
    "time_to_steady_s": QT_TRANSLATE_NOOP("study", "Time to steady running"),
    "motor_power_pct_rated": QT_TRANSLATE_NOOP("study", "Steady motor power, share of rated"),
    "motor_power_kW": QT_TRANSLATE_NOOP("study", "Steady motor power"),
    "motor_max_torque_Nm": QT_TRANSLATE_NOOP("study", "Maximum motor torque"),
}


def _tr(text: str) -> str:
    return QCoreApplication.translate("study", text)


def with_unit(label: str, unit: str) -> str:
    """``Pretension (kN)``; the label alone without a unit."""
    return f"{label} ({unit})" if unit else label


@dataclass
class FieldNode:
    """A node of the field tree: a group (``children``) or a numeric field (``path``)."""

    label: str
    path: str = ""
    unit: str = ""
    children: list[FieldNode] = field(default_factory=list)


def _model_in(annotation: Any) -> type[BaseModel] | None:
    """The model class in ``X``, ``X | None``, ``list[X]`` or ``tuple[X, X]``."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in typing.get_args(annotation):
        inner = _model_in(arg)
        if inner is not None:
            return inner
    return None


def _numeric(annotation: Any) -> bool:
    """A float, int or bool field (also when optional or annotated with its bounds)."""
    if annotation in (float, int, bool):
        return True
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return _numeric(typing.get_args(annotation)[0])
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        return len(args) == 1 and _numeric(args[0])
    return False


def _per_drive(annotation: Any) -> Any:
    """The item type of a tuple of one value per drive (``tuple[X, ...]``), else None."""
    if typing.get_origin(annotation) is tuple:
        args = typing.get_args(annotation)
        if len(args) == 2 and args[1] is Ellipsis:
            return args[0]
    return None


def drive_word(name: str) -> str:
    """A drive in running text: "head", "tail", "head 2" (translated)."""
    text = drive_text(name)
    return text[:1].lower() + text[1:]


def _label(name: str, info: FieldInfo) -> str:
    return field_text(info.description) if info.description else name.replace("_", " ")


def field_tree(model: type[BaseModel], prefix: str, depth: int = 0,
               drives: Sequence[str] = TWO_DRIVES) -> list[FieldNode]:
    """The numeric fields of ``model`` under ``prefix`` (a path ending in "." or empty), for
    a project with the drives ``drives`` (their names)."""
    nodes = []
    for name, info in model.model_fields.items():
        if name in SKIPPED or depth > 4:
            continue
        path, annotation = f"{prefix}{name}", info.annotation
        inner, item = _model_in(annotation), _per_drive(annotation)
        if _numeric(annotation):
            nodes.append(FieldNode(_label(name, info), path, field_unit(info)))
        elif item is not None and _numeric(item):  # e.g. the start delays, one per drive
            nodes.append(FieldNode(_label(name, info), children=[
                FieldNode(drive_word(drive), f"{path}[{k}]", field_unit(info))
                for k, drive in enumerate(drives)]))
        elif inner is not None and name == "drives":  # all drives at once, or one of them
            every = _tr(EVERY_DRIVE[0] if len(drives) == 2 else EVERY_DRIVE[1])
            groups = [FieldNode(label, children=field_tree(inner, f"{path}[{key}].", depth + 1, drives))
                      for key, label in (("*", every), *((k, drive_word(d)) for k, d in enumerate(drives)))]
            nodes.append(FieldNode(_label(name, info), children=groups))
        elif inner is not None and typing.get_origin(annotation) is not list:
            children = field_tree(inner, f"{path}.", depth + 1, drives)
            if children:
                nodes.append(
                    FieldNode(_label(name, info) if info.description else _part(name), children=children)
                )
    return nodes


def _part(name: str) -> str:
    return name.replace("_", " ").capitalize()


def study_field_tree(drives: Sequence[str] = TWO_DRIVES) -> list[FieldNode]:
    """Two roots: the project's numeric fields, and the base scenario's (``drives``: the
    project's drive names)."""
    return [
        FieldNode(_tr("Project"), children=field_tree(Project, "", drives=drives)),
        FieldNode(_tr("Base scenario"), children=field_tree(Scenario, SCENARIO_PREFIX, drives=drives)),
    ]


def _field_info(path: str, names: Sequence[str]) -> tuple[FieldInfo | None, list[str]]:
    """The field a path names and the drives (of ``names``) met on the way ("head", "tail")."""
    scenario = path.startswith(SCENARIO_PREFIX)
    model: Any = Scenario if scenario else Project
    tokens = parse_path(path[len(SCENARIO_PREFIX) :] if scenario else path)
    info, drives = None, []
    for token in tokens:
        if isinstance(token, int):
            if 0 <= token < len(names):
                drives.append(drive_word(names[token]))
            continue
        if not (isinstance(model, type) and issubclass(model, BaseModel)) or token not in model.model_fields:
            return None, drives
        info = model.model_fields[token]
        model = _model_in(info.annotation)
    return info, drives


def parameter_label(path: str, unit: bool = True, names: Sequence[str] = TWO_DRIVES) -> str:
    """A parameter in words with its unit: ``Chain pretension at standstill (kN)``,
    ``Motor switch-on time of each drive …, tail (s)`` (the drives named by ``names``); the
    path if the model has no such field."""
    info, drives = _field_info(path, names)
    if info is None:
        return path
    text = _label(path, info)
    if drives:
        text = f"{text}, {' / '.join(drives)}"
    return with_unit(text, field_unit(info)) if unit else text


def _is_bool(annotation: Any) -> bool:
    """``bool``, also when optional or annotated with its bounds."""
    if annotation is bool:
        return True
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return _is_bool(typing.get_args(annotation)[0])
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(annotation) if a is not type(None)]
        return len(args) == 1 and _is_bool(args[0])
    return False


def is_switch(path: str) -> bool:
    """Whether a parameter's field is a switch (a bool, such as the couplers fitted): its
    values are categories, not points of a continuous axis."""
    info, _drives = _field_info(path, TWO_DRIVES)
    return info is not None and _is_bool(info.annotation)


def figure_label(name: str, source: str = "", unit: bool = True) -> str:
    """A study figure in words with its unit (the column name when it is not in the vocabulary)."""
    source = source or name
    text = _tr(FIGURE_LABELS[source]) if source in FIGURE_LABELS else name
    return with_unit(text, shown_unit(source)) if unit else text


def shown_unit(source: str) -> str:
    """A figure's unit as the labels write it: none for a ratio ("1")."""
    unit = figure_unit(source)
    return "" if unit == "1" else unit
