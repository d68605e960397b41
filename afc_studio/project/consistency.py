"""One design across the stages: the conveyor's geometry and the objectives, kept in one place.

Geometry. The user gives the conveying length L, the drive frames' overhangs (conveying
length beyond each sprocket centre) and the chain's extra length (chain in the loop beyond the
sprocket-to-sprocket path and the wraps: slack held at the drive frames, or a measured chain
length); the sprocket pitch radii come with the drives. From them:

    centre distance C = L − head overhang − tail overhang
    loop length       = 2·C + π·(r_head + r_tail) + extra length

(the chain wraps half of each sprocket's pitch circle). The file keeps C and the loop too (the
engine and the positions along the loop read them); :func:`follow_geometry` recomputes them
after an edit, and :func:`geometry_problems` names both fields of any mismatch in a file.

The SGZ1000/2000 example (299 m conveying, 280 m centres, 602 m loop, pitch radius 0.253 m)
reads as 9.5 m overhang at each end and 602 − 560 − 2π·0.253 = 40.4 m of extra chain: the
602 m is the chain's length as given, 42 m more than the two 280 m runs need.

Files from before these inputs existed carry only C and the loop: :func:`upgrade_layout`
derives the overhangs (split evenly) and the extra length from them, so they load unchanged.
It also moves the design targets that stage 1 kept apart (``design.target_capacity_t_h``,
``design.target_chain_speed_m_s``, ``design.required_chain_safety_factor``) into the one set
of objectives.
"""

from __future__ import annotations

import json
import math
from typing import Any

# A stored centre distance or loop length may differ from what its inputs give by this much
# (rounding in hand-edited files); more is a contradiction the file must not carry.
TOLERANCE_M = 0.01
DEFAULT_PITCH_RADIUS_M = 0.257
DEFAULT_CENTRES_M = 280.0
DEFAULT_CONVEYING_M = 299.0
DEFAULT_LOOP_M = 602.0
DEFAULT_OVERHANG_M = (DEFAULT_CONVEYING_M - DEFAULT_CENTRES_M) / 2.0
DEFAULT_EXTRA_M = DEFAULT_LOOP_M - 2.0 * DEFAULT_CENTRES_M - 2.0 * math.pi * DEFAULT_PITCH_RADIUS_M

INPUTS = ("conveying_length_m", "head_overhang_m", "tail_overhang_m", "chain_extra_length_m")
DERIVED = ("sprocket_centre_distance_m", "chain_loop_length_m")
# The objectives stage 1 designs and checks against (the rest are stage 3's).
DESIGN_OBJECTIVES = ("min_capacity_t_h", "target_chain_speed_m_s", "chain_speed_tolerance_pct",
                     "min_static_safety_factor")
# Stage 1's old targets and the objective each became.
MOVED_OBJECTIVES = {
    "target_chain_speed_m_s": "target_chain_speed_m_s",
    "required_chain_safety_factor": "min_static_safety_factor",
}


def centre_distance_m(conveying_length_m: float, head_overhang_m: float, tail_overhang_m: float) -> float:
    """C = L − overhangs [m]."""
    return conveying_length_m - head_overhang_m - tail_overhang_m


def wrap_m(head_radius_m: float, tail_radius_m: float) -> float:
    """Chain on the sprockets: half of each pitch circle, π·(r_head + r_tail) [m]."""
    return math.pi * (head_radius_m + tail_radius_m)


def loop_length_m(centre_m: float, head_radius_m: float, tail_radius_m: float, extra_m: float) -> float:
    """2·C + π·(r_head + r_tail) + extra chain [m]."""
    return 2.0 * centre_m + wrap_m(head_radius_m, tail_radius_m) + extra_m


def _as_dict(value: Any) -> dict[str, Any]:
    if isinstance(value, dict):
        return dict(value)
    dump = getattr(value, "model_dump", None)
    return dict(dump()) if dump is not None else {}


def _radii(data: dict[str, Any]) -> tuple[float, float]:
    """Pitch radii of the head and tail sprockets in raw project data (defaults when absent):
    the first drive at each end (a drive without an end is the head's when first, else the
    tail's, as in files before layouts), or the return sprocket of a head-only conveyor."""
    drives = data.get("drives")
    drives = list(drives) if isinstance(drives, list | tuple) else []
    sprockets: dict[str, Any] = {}
    for index, drive in enumerate(drives):
        d = _as_dict(drive)
        end = d.get("end", "head" if index == 0 else "tail")
        sprockets.setdefault(end, d.get("sprocket"))
    sprockets.setdefault("tail", data.get("return_sprocket"))
    radii = []
    for end in ("head", "tail"):
        radius = _as_dict(sprockets.get(end)).get("pitch_radius_m", DEFAULT_PITCH_RADIUS_M)
        radii.append(float(radius) if isinstance(radius, int | float) else DEFAULT_PITCH_RADIUS_M)
    return radii[0], radii[1]


def _number(conveyor: dict[str, Any], key: str, default: float) -> float | None:
    value = conveyor.get(key, default)
    return float(value) if isinstance(value, int | float) and not isinstance(value, bool) else None


def follow_geometry(data: dict[str, Any], edited: str | None = None) -> dict[str, Any]:
    """Raw project ``data`` with the derived geometry following its inputs (in place, returned).

    ``edited`` is the conveyor field the user just changed: a centre distance moves the tail
    overhang (and the loop), a loop length the extra chain; anything else (or None) recomputes the centre
    distance and the loop from the inputs and the sprocket radii. Non-numbers are left for
    validation to name.
    """
    conveyor = _as_dict(data.get("conveyor"))
    head_r, tail_r = _radii(data)
    values = {key: _number(conveyor, key, default) for key, default in (
        ("conveying_length_m", DEFAULT_CONVEYING_M), ("head_overhang_m", DEFAULT_OVERHANG_M),
        ("tail_overhang_m", DEFAULT_OVERHANG_M), ("chain_extra_length_m", DEFAULT_EXTRA_M),
        ("sprocket_centre_distance_m", DEFAULT_CENTRES_M), ("chain_loop_length_m", DEFAULT_LOOP_M))}
    if None in values.values():
        return data
    v: dict[str, float] = {k: x for k, x in values.items() if x is not None}
    if edited == "sprocket_centre_distance_m":
        conveyor["tail_overhang_m"] = v["conveying_length_m"] - v["head_overhang_m"] - v[edited]
        conveyor["chain_loop_length_m"] = loop_length_m(v[edited], head_r, tail_r, v["chain_extra_length_m"])
    elif edited == "chain_loop_length_m":
        conveyor["chain_extra_length_m"] = v[edited] - 2.0 * v["sprocket_centre_distance_m"] - wrap_m(
            head_r, tail_r)
    else:
        centre = centre_distance_m(v["conveying_length_m"], v["head_overhang_m"], v["tail_overhang_m"])
        conveyor["sprocket_centre_distance_m"] = centre
        conveyor["chain_loop_length_m"] = loop_length_m(centre, head_r, tail_r, v["chain_extra_length_m"])
    data["conveyor"] = conveyor
    return data


def follow_masters(data: dict[str, Any], renamed: dict[str, str] | None = None,
                   copies: set[int] | None = None) -> dict[str, Any]:
    """A project document whose drives changed (another layout): each converter or CST
    follower follows its master under the master's new name (``renamed``: old name → new),
    else the first drive, which follows none; a new drive copied from a master (``copies``:
    their indexes; default every drive but the first) follows the first drive. Without this
    the copied followers named drives of the old layout ("head" in a 2+1) and the project
    was refused, and a copied master ran its own speed loop on a shared shaft."""
    from afc_studio.project.model import drive_names  # here: the model imports this module

    drives = data["drives"]
    names = drive_names([d["end"] for d in drives])
    renamed = renamed or {}
    copies = set(range(1, len(drives))) if copies is None else copies
    for k, drive in enumerate(drives):
        kind = drive.get("drive_type", "dol")
        if kind not in ("vfd", "cst"):
            continue
        settings = drive.get(kind) or {}
        master = renamed.get(settings.get("follow", ""), settings.get("follow", ""))
        if k == 0:
            master = ""
        elif master in ("", names[k]) or master not in names:
            master = names[0] if master or k in copies else ""
        drive[kind] = {**settings, "follow": master}
    return data


def _upgrade_geometry(data: dict[str, Any]) -> None:
    """Fill the geometry inputs a file lacks (from its centre distance and loop) and the
    derived values it lacks (from its inputs)."""
    if not isinstance(data.get("conveyor", {}), dict):
        return  # a Conveyor already (a constructor's argument, an assignment): complete as it is
    conveyor = dict(data.get("conveyor", {}))
    if not any(key in conveyor for key in INPUTS[1:]):
        length = _number(conveyor, "conveying_length_m", DEFAULT_CONVEYING_M)
        centre = _number(conveyor, "sprocket_centre_distance_m", DEFAULT_CENTRES_M)
        loop = _number(conveyor, "chain_loop_length_m", DEFAULT_LOOP_M)
        if length is None or centre is None or loop is None:
            return
        conveyor["head_overhang_m"] = conveyor["tail_overhang_m"] = (length - centre) / 2.0
        conveyor["chain_extra_length_m"] = loop - 2.0 * centre - wrap_m(*_radii(data))
    data["conveyor"] = conveyor
    if not all(key in conveyor for key in DERIVED):
        follow_geometry(data)


def _upgrade_objectives(data: dict[str, Any]) -> None:
    """Move stage 1's old targets into the objectives. The old stage-3 capacity floor and
    stage 1's target become one required capacity: the higher of the two."""
    design = data.get("design")
    if not isinstance(design, dict) or not (set(design) & {"target_capacity_t_h", *MOVED_OBJECTIVES}):
        return
    if not isinstance(data.get("objectives", {}), dict):
        raise ValueError("design: holds targets of an older layout beside objectives given as a model")
    design, objectives = dict(design), _as_dict(data.get("objectives"))  # the caller's stay as they are
    if "target_capacity_t_h" in design:
        target = design.pop("target_capacity_t_h")
        if not _capacity(target):
            raise ValueError(f"design.target_capacity_t_h = {_shown(target)}: must be a number from "
                             f"0 to {MAX_CAPACITY_T_H:g} t/h (an older layout's required capacity)")
        floor = objectives.get("min_capacity_t_h", 2200.0)
        # A floor that is no capacity is left for validation to name, never replaced by the target.
        objectives["min_capacity_t_h"] = max(target, floor) if _capacity(floor) else floor
    for old, new in MOVED_OBJECTIVES.items():
        if old in design:
            objectives.setdefault(new, design.pop(old))
    data["design"], data["objectives"] = design, objectives


MAX_CAPACITY_T_H = 10000.0  # objectives.min_capacity_t_h's upper bound


def _capacity(value: Any) -> bool:
    """Whether ``value`` is a required capacity a file may give: a finite number in range."""
    return (isinstance(value, int | float) and not isinstance(value, bool)
            and math.isfinite(value) and 0 <= value <= MAX_CAPACITY_T_H)


def _shown(value: Any) -> str:
    """A raw JSON value for a message (short)."""
    try:
        return json.dumps(value)[:60]
    except ValueError:
        return repr(value)[:60]


def upgrade_layout(data: Any) -> Any:
    """Raw project data of any earlier layout in the current one (a copy; other input as is)."""
    if not isinstance(data, dict):
        return data
    data = dict(data)
    _upgrade_geometry(data)
    _upgrade_objectives(data)
    return data


def geometry_problems(conveyor: Any, head_radius_m: float, tail_radius_m: float) -> list[str]:
    """Each stored derived value that contradicts its inputs, naming both fields."""
    c = conveyor
    centre = centre_distance_m(c.conveying_length_m, c.head_overhang_m, c.tail_overhang_m)
    loop = loop_length_m(c.sprocket_centre_distance_m, head_radius_m, tail_radius_m, c.chain_extra_length_m)
    problems = []
    if abs(c.sprocket_centre_distance_m - centre) > TOLERANCE_M:
        problems.append(
            f"conveyor.sprocket_centre_distance_m = {c.sprocket_centre_distance_m:g}: does not follow "
            f"from conveyor.conveying_length_m = {c.conveying_length_m:g} less the overhangs "
            f"{c.head_overhang_m:g} + {c.tail_overhang_m:g} m = {centre:.3f} m (±{TOLERANCE_M:g} m)")
    if abs(c.chain_loop_length_m - loop) > TOLERANCE_M:
        problems.append(
            f"conveyor.chain_loop_length_m = {c.chain_loop_length_m:g}: does not follow from "
            f"conveyor.sprocket_centre_distance_m = {c.sprocket_centre_distance_m:g} (2·C + "
            f"π·(r_head + r_tail) + chain_extra_length_m {c.chain_extra_length_m:g} m = {loop:.3f} m, "
            f"±{TOLERANCE_M:g} m)")
    return problems


FRICTION_PATHS = {"loaded": "friction.loaded.sliding", "unloaded": "friction.unloaded.sliding"}


def calibrated_friction(data: dict[str, Any]) -> dict[str, float]:
    """The sliding friction per run ("loaded", "unloaded") fitted by the project's last
    converged calibration that fitted it (raw ``calibrations`` data); empty when none did."""
    fitted: dict[str, float] = {}
    calibrations = data.get("calibrations")
    for calibration in calibrations if isinstance(calibrations, list) else []:
        result = _as_dict(_as_dict(calibration).get("last_result"))
        if result.get("status") != "converged":
            continue
        for parameter in result.get("parameters") or []:
            parameter = _as_dict(parameter)
            for run, path in FRICTION_PATHS.items():
                value = _number(parameter, "value", math.nan)
                if parameter.get("path") == path and value is not None and math.isfinite(value):
                    fitted[run] = value
    return fitted


def follow_friction(data: Any) -> Any:
    """Raw project ``data`` with the simulation's sliding friction derived when
    ``friction.basis`` asks for it: ``design`` takes stage 1's coefficients (loaded run μ0,
    return run μx); ``calibration`` the values the project's calibration fitted, and the design
    coefficients for a run it did not fit. Each run's static coefficient keeps its ratio to
    sliding. Other data (basis ``own``) is returned as is."""
    if not isinstance(data, dict):
        return data
    if not isinstance(data.get("friction"), dict):
        return data  # a Friction already: its own values stand
    friction = dict(data["friction"])
    basis = friction.get("basis")
    if basis not in ("design", "calibration"):
        return data
    design = _as_dict(data.get("design"))
    fitted = calibrated_friction(data) if basis == "calibration" else {}
    for run, key, default in (("loaded", "mu_loaded", 0.4), ("unloaded", "mu_unloaded", 0.3)):
        values = _as_dict(friction.get(run)) or {"static": 0.25, "sliding": 0.2}
        mu = fitted[run] if run in fitted else _number(design, key, default)
        static, sliding = _number(values, "static", 0.25), _number(values, "sliding", 0.2)
        if mu is None or static is None or sliding is None:
            continue  # validation names what is not a number
        ratio = static / sliding if sliding > 0 else 1.0
        friction[run] = {**values, "sliding": mu, "static": max(ratio, 1.0) * mu}
    data["friction"] = friction
    return data
