"""The figures a study collects from each run: a small vocabulary, or any run-summary number.

Vocabulary (unit in the name; per-drive figures take the study figure's ``drive``: the mean
of both drives, ``head``, ``tail`` or the ``max``):

- ``tail_tension_kN``: steady tension of volume n/2, the chain leaving the tail sprocket
- ``max_tension_kN`` / ``min_tension_kN``: extremes over the whole run, any volume
- ``min_running_tension_kN``: lowest tension from the end of the run-up on (slack check)
- ``max_tension_safety_factor``: chain breaking force / maximum tension
- ``fatigue_life_h``: Miner's life of the most damaged volume if the duty repeats (∞ unlimited)
- ``chain_speed_m_s``, ``capacity_t_h``, ``head_load_share_pct``: steady means
- ``time_to_steady_s``: when the chain speed settles (NaN when it never does)
- ``motor_power_pct_rated``, ``motor_power_kW``: steady motor power (per drive)
- ``motor_max_torque_Nm``: peak motor torque (per drive)

Anything else is a JSON key path into the run summary (``steady.motor_power_kW[1]``).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.objectives import time_to_steady
from afc_studio.evaluate.summary import Pair, RunSummary
from afc_studio.project.field_paths import FieldPathError, get_value
from afc_studio.project.model import Project
from afc_studio.project.study import DriveChoice, StudyFigure

Reader = Callable[[SimulationResult, RunSummary, Project], float]
PerDrive = Callable[[RunSummary], Pair]


def _min_running_tension(result: SimulationResult, summary: RunSummary, project: Project) -> float:
    # As the stage-3 check: at standstill an unpretensioned chain is slack by definition.
    settle = time_to_steady(result)
    running = result.between(settle, float(result.time[-1])) if settle is not None else result
    return float(np.min(running["tension"]))


def _safety_factor(result: SimulationResult, summary: RunSummary, project: Project) -> float:
    peak = summary.extremes.max_tension_kN
    return project.chain.breaking_force_kN / peak if peak > 0 else math.inf


def _time_to_steady(result: SimulationResult, summary: RunSummary, project: Project) -> float:
    settle = time_to_steady(result)
    return math.nan if settle is None else settle


SCALARS: dict[str, tuple[str, Reader]] = {
    "tail_tension_kN": ("kN", lambda r, s, p: s.steady.tension_kN[s.elements // 2 - 1]),
    "max_tension_kN": ("kN", lambda r, s, p: s.extremes.max_tension_kN),
    "min_tension_kN": ("kN", lambda r, s, p: s.extremes.min_tension_kN),
    "min_running_tension_kN": ("kN", _min_running_tension),
    "max_tension_safety_factor": ("1", _safety_factor),
    "fatigue_life_h": ("h", lambda r, s, p: s.fatigue.life_hours_min),
    "chain_speed_m_s": ("m/s", lambda r, s, p: s.steady.chain_speed_m_s),
    "capacity_t_h": ("t/h", lambda r, s, p: s.steady.capacity_t_h),
    "head_load_share_pct": ("%", lambda r, s, p: s.steady.head_load_share_pct),
    "time_to_steady_s": ("s", _time_to_steady),
}
PER_DRIVE: dict[str, tuple[str, PerDrive]] = {
    "motor_power_pct_rated": ("%", lambda s: s.steady.motor_power_pct_rated),
    "motor_power_kW": ("kW", lambda s: s.steady.motor_power_kW),
    "motor_max_torque_Nm": ("N·m", lambda s: s.extremes.motor_max_torque_Nm),
}
VOCABULARY = (*SCALARS, *PER_DRIVE)
# Unit suffixes of the summary's key names, longest first.
_SUFFIXES = (("_pct_rated", "% of rated"), ("_m_s", "m/s"), ("_t_h", "t/h"), ("_kN", "kN"),
             ("_kW", "kW"), ("_Nm", "N·m"), ("_rpm", "r/min"), ("_pct", "%"), ("_hours", "h"),
             ("_h", "h"), ("_s", "s"), ("_m", "m"))


def _choose(pair: Pair, drive: DriveChoice) -> float:
    if drive == "head":
        return pair[0]
    if drive == "tail":
        return pair[1]
    return max(pair) if drive == "max" else 0.5 * (pair[0] + pair[1])


def check_figure(figure: StudyFigure) -> None:
    """Raise :class:`FieldPathError` for a figure that is neither vocabulary nor a path."""
    source = figure.source
    if source not in VOCABULARY and "." not in source:
        raise FieldPathError(
            f"figure {figure.name}: {source!r} is not one of {', '.join(VOCABULARY)} nor a summary path"
        )


def read_figure(figure: StudyFigure, result: SimulationResult, summary: RunSummary,
                project: Project, document: dict[str, Any] | None = None) -> float:
    """The figure's value for one run; ``document`` is ``summary.to_json()`` if already made."""
    source = figure.source
    if source in SCALARS:
        return float(SCALARS[source][1](result, summary, project))
    if source in PER_DRIVE:
        return float(_choose(PER_DRIVE[source][1](summary), figure.drive))
    value = get_value(summary.to_json() if document is None else document, source)
    if value is None:  # an unlimited life or a NaN in the JSON form
        return math.inf if source.endswith("life_hours_min") else math.nan
    if isinstance(value, list):
        return float(_choose((float(value[0]), float(value[1])), figure.drive)) if len(value) == 2 \
            else math.nan
    return float(value)


def figure_unit(source: str) -> str:
    """The unit of a vocabulary figure or of a summary key (from its name); "" if unknown."""
    if source in SCALARS:
        return SCALARS[source][0]
    if source in PER_DRIVE:
        return PER_DRIVE[source][0]
    name = source.split(".")[-1].split("[")[0]
    return next((unit for suffix, unit in _SUFFIXES if name.endswith(suffix)), "")
