"""Setting a calibration's parameters on a copy of the project.

The path handling is :mod:`afc_studio.project.field_paths` (shared with design studies).
Values are written into the project's JSON form and the whole document is validated once,
so that coupled constraints (static ≥ sliding friction) are checked on the final set and
not on each assignment. Paths: ``friction.loaded.sliding``, ``chain.damping_ratio``,
``drives[*].sprocket.inertia_kgm2`` (every drive), ``drives[k]…`` (drive k of the
project's drives; a sprocket field also for the other drives on its shaft), and the coupler
factors ``drives[*].coupler.lambda_scale`` / ``stall_scale`` (or ``drives[k]…``). A
catalogued part's dimensions (a sprocket's teeth and pitch radius, the chain's link size)
are set by applying values but refused as a calibration's parameters (:data:`CATALOGUED`).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
from pydantic import ValidationError

from afc_studio.project import field_paths
from afc_studio.project.calibration import COUPLER_FACTORS, Parameter
from afc_studio.project.consistency import follow_geometry
from afc_studio.project.field_paths import ALL, FieldPathError
from afc_studio.project.io import format_validation_error
from afc_studio.project.model import Project

# Where a coupler's running end begins: it passes its rated torque at 3–5 % slip.
STALL_KNEE = 0.96
# Dimensions a catalogued part fixes (a sprocket's teeth and pitch radius, the chain's link
# pitch, wire and strands): choosing another part is a discrete choice, not a fit.
CATALOGUED = {
    "sprocket": ("teeth", "pitch_radius_m"),
    "tail_sprocket": ("teeth", "pitch_radius_m"),
    "return_sprocket": ("teeth", "pitch_radius_m"),
    "chain": ("link_diameter_mm", "link_pitch_mm", "strands"),
}
Values = Sequence[float] | np.ndarray


class CalibrationInputError(ValueError):
    """A calibration that cannot be run; ``field`` names the offending entry."""

    def __init__(self, message: str, field: str = "") -> None:
        super().__init__(message)
        self.field = field


def parse_path(path: str) -> list[str | int]:
    """``drives[*].sprocket.r`` → ['drives', ALL, 'sprocket', 'r'] (``[k]`` gives k)."""
    try:
        return field_paths.parse_path(path)
    except FieldPathError as exc:
        raise CalibrationInputError(str(exc)) from None


def _targets(data: Any, tokens: Sequence[str | int], path: str) -> list[tuple[Any, str | int]]:
    """Every (container, key) the path reaches in the JSON data ([*] fans out)."""
    try:
        return field_paths.targets(data, tokens, path)
    except FieldPathError as exc:
        raise CalibrationInputError(str(exc)) from None


def coupler_factor(path: str) -> str | None:
    """``lambda_scale`` or ``stall_scale`` when the path is a coupler factor, else None."""
    tokens = parse_path(path)
    if len(tokens) == 4 and tokens[0] == "drives" and tokens[2] == "coupler" and tokens[3] in COUPLER_FACTORS:
        return str(tokens[3])
    return None


def current_value(project: Project, path: str) -> float:
    """The project's value at ``path`` (the first drive's with ``[*]``; 1 for a coupler factor)."""
    data = project.model_dump(mode="json")
    if coupler_factor(path):
        _targets(data, parse_path(path)[:3], path)  # the drive must exist
        return 1.0
    node, key = _targets(data, parse_path(path), path)[0]
    value = node[key]
    if isinstance(value, int) and not isinstance(value, bool):
        raise CalibrationInputError(f"path = {path!r}: a whole number; only real-valued fields are fitted")
    if not isinstance(value, float):
        raise CalibrationInputError(f"path = {path!r}: {value!r} is not a number")
    return value


def catalogued_dimension(path: str) -> str | None:
    """Why ``path`` may not be fitted when it is a dimension of a catalogued part, else None."""
    try:
        tokens = [t for t in field_paths.parse_path(path) if isinstance(t, str)]
    except FieldPathError:
        return None  # not a path at all: current_value names it
    if len(tokens) >= 2 and tokens[-1] in CATALOGUED.get(tokens[-2], ()):
        part = "chain" if tokens[-2] == "chain" else "sprocket"
        return (f"path = {path!r}: a catalogued {part} dimension; the calibration may not move "
                f"it (a discrete choice is a choice, not a fit parameter): choose the catalogued "
                f"{part} in the project instead")
    return None


def check_parameters(project: Project, parameters: Sequence[Parameter]) -> None:
    """Raise :class:`CalibrationInputError` for a path the project does not have, or a
    dimension of a catalogued part (:func:`catalogued_dimension`)."""
    for k, p in enumerate(parameters):
        for path in (p.path, *(tie.path for tie in p.tied)):
            if (problem := catalogued_dimension(path)) is not None:
                field = f"parameters[{k}].path" if path == p.path else f"parameters[{k}].tied"
                raise CalibrationInputError(problem, field)
        try:
            current_value(project, p.path)
            for tie in p.tied:
                current_value(project, tie.path)
        except CalibrationInputError as exc:
            raise CalibrationInputError(str(exc), f"parameters[{k}].path") from None
    apply_values(project, parameters, [p.lower for p in parameters])
    apply_values(project, parameters, [p.upper for p in parameters])


def scaled_curve(
    speed_ratio: Sequence[float], curve: Sequence[float], lam: float, stall: float
) -> list[float]:
    """A coupler's λ table with the whole curve times ``lam`` and λ(0) times ``stall``.

    The stall factor leaves the running end (i ≥ :data:`STALL_KNEE`) alone and moves the
    rest of the curve toward λ(knee) in proportion, λ' = λ_k + e·(λ − λ_k), with e such that
    λ'(0) = stall·λ(0): the curve stays falling, so its highest torque remains at stall.
    """
    knee = float(np.interp(STALL_KNEE, speed_ratio, curve))
    excess = curve[0] - knee
    if stall * curve[0] < knee or excess <= 0.0:
        raise CalibrationInputError(
            f"stall_scale = {stall:g}: λ(0) would fall below λ({STALL_KNEE:g}) = {knee:.4g}, "
            f"or the table does not fall toward i = 1"
        )
    share = (stall * curve[0] - knee) / excess
    return [lam * (knee + share * (v - knee) if i < STALL_KNEE and v > knee else v)
            for i, v in zip(speed_ratio, curve, strict=True)]


def apply_values(project: Project, parameters: Sequence[Parameter], values: Values) -> Project:
    """A validated copy of ``project`` with each parameter (and its ties) set to its value."""
    data = project.model_dump(mode="json")
    factors: dict[tuple[int, str], float] = {}
    for p, value in zip(parameters, values, strict=True):
        name = coupler_factor(p.path)
        if name is not None:
            index = parse_path(p.path)[1]
            for d in range(len(data["drives"])) if index == ALL else [int(index)]:
                factors[(d, name)] = float(value)
            continue
        _set(data, p.path, float(value))
        for tie in p.tied:
            _set(data, tie.path, float(value) * tie.factor)
    for d, drive in enumerate(data["drives"]):
        lam, stall = factors.get((d, "lambda_scale"), 1.0), factors.get((d, "stall_scale"), 1.0)
        if lam != 1.0 or stall != 1.0:
            c = drive["coupler"]
            c["torque_coefficient"] = scaled_curve(c["speed_ratio"], c["torque_coefficient"], lam, stall)
    try:
        # A fitted sprocket radius keeps the chain's length: the extra chain takes the wrap.
        return Project.model_validate(follow_geometry(data, "chain_loop_length_m"))
    except ValidationError as exc:
        shown = ", ".join(f"{p.path} = {v:g}" for p, v in zip(parameters, values, strict=True))
        raise CalibrationInputError(
            f"parameters ({shown}) make an invalid project: {format_validation_error(exc)}", "parameters"
        ) from None


def _set(data: Any, path: str, value: float) -> None:
    try:
        field_paths.set_value(data, path, value)
    except FieldPathError as exc:
        raise CalibrationInputError(str(exc)) from None


def rebase(parameters: Sequence[Parameter], values: Values) -> list[Parameter]:
    """The parameters for the project once ``values`` are applied: a coupler factor is
    relative to the curve it starts from, so its bounds, range and start are divided by the
    fitted factor (the same λ limits on the new curve); field parameters stay as they are."""
    out = []
    for p, value in zip(parameters, values, strict=True):
        if coupler_factor(p.path) is None or value <= 0.0:
            out.append(p)
            continue
        out.append(p.model_copy(update={
            "lower": p.lower / value, "upper": p.upper / value, "initial": None,
            "plausible": (p.plausible[0] / value, p.plausible[1] / value),
        }))
    return out
