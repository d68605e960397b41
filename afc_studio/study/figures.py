"""The figures a study collects from each run: a small vocabulary, or any run-summary number.

Vocabulary (unit in the name; per-drive figures take the study figure's ``drive``: the
``mean`` or the ``max`` over the drives, or one drive by its name, ``head``, ``tail``,
``head1`` … as :attr:`afc_studio.project.model.Project.drive_names` names them):

- ``tail_tension_kN``: steady tension of volume n/2, the chain leaving the tail sprocket
- ``max_tension_kN`` / ``min_tension_kN``: extremes over the whole run, any volume
- ``min_running_tension_kN``: lowest tension from the end of the run-up on (slack check)
- ``max_tension_safety_factor``: chain breaking force / maximum tension
- ``fatigue_life_h``: Miner's life of the most damaged volume if the duty repeats (∞ unlimited)
- ``chain_speed_m_s``, ``capacity_t_h``: steady means
- ``head_load_share_pct``: the head drives' share of the steady power of all drives
- ``time_to_steady_s``: when the chain speed settles (NaN when it never does)
- ``motor_power_pct_rated``, ``motor_power_kW``: steady motor power (per drive)
- ``motor_max_torque_Nm``: peak motor torque (per drive)

Anything else is a JSON key path into the run summary (``steady.motor_power_kW[1]``); a
path to a per-drive list takes the figure's ``drive`` too.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from collections.abc import Callable, Iterable, Mapping
from typing import Any

import numpy as np

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.drive_figures import DRIVES
from afc_studio.evaluate.kept import SteadyKeeper, WindowKeeper
from afc_studio.evaluate.objectives import time_to_steady
from afc_studio.evaluate.summary import (
    EvaluationError,
    PerDrive,
    RunSummary,
    drive_names,
    head_share_pct,
    steady_samples,
    summarize,
)
from afc_studio.project.field_paths import FieldPathError, get_value
from afc_studio.project.model import Project
from afc_studio.project.study import DriveChoice, StudyFigure


class RunFigures:
    """What the figures read from one run, each computed once when first asked for.

    ``result`` holds the whole run's few series the figures read (:func:`_series_names`, with the
    tension's highest and lowest over the volumes at each sample as ``tension_max`` and
    ``tension_min``), ``tension`` the steady window's tensions, ``full`` the whole history
    when the case kept it: the full summary (with its costly fatigue count) is read from it,
    only for ``fatigue_life_h`` and summary paths (:func:`needs_history`). Made from a whole
    history by :meth:`of_history`, or from a run without history by :class:`CaseKeeper`."""

    def __init__(self, result: SimulationResult, tension: SimulationResult, project: Project,
                 full: SimulationResult | None = None) -> None:
        self.project = project
        self.result = result
        self._tension = tension
        self._full = full
        self.drives = drive_names(result)

    @classmethod
    def of_history(cls, full: SimulationResult, project: Project) -> RunFigures:
        """The figures of a run's whole history."""
        tension = full["tension"]
        series = {n: full[n] for n in _series_names(drive_names(full))}
        series["tension_max"], series["tension_min"] = tension.max(axis=1), tension.min(axis=1)
        result = dataclasses.replace(full, signals=series)
        window = steady_samples(dataclasses.replace(full, signals={"tension": tension}))
        return cls(result, window, project, full)

    @functools.cached_property
    def summary(self) -> RunSummary:
        if self._full is None:
            raise RuntimeError("the case kept no history: its figures do not read the summary")
        return summarize(self._full)

    @functools.cached_property
    def document(self) -> dict[str, object]:
        return self.summary.to_json()

    @functools.cached_property
    def window(self) -> SimulationResult:
        window = steady_samples(self.result)
        tension = self._tension["tension"]
        assert len(tension) == len(window), "the steady window's tension is that of its samples"
        return dataclasses.replace(window, signals={**window.signals, "tension": tension})

    @functools.cached_property
    def steady_tension_kN(self) -> np.ndarray:
        return np.asarray(self.window["tension"].mean(axis=0))

    @functools.cached_property
    def motor_power_kW(self) -> PerDrive:
        return tuple(float(self.window[f"{d}_motor_power"].mean()) for d in self.drives)

    def motor_power_pct_rated(self) -> PerDrive:
        rated = self.result.meta["rated_power_kW"]
        return tuple(100.0 * p / r for p, r in zip(self.motor_power_kW, rated, strict=True))

    def max_torque_Nm(self) -> PerDrive:
        return tuple(float(self.result[f"{d}_motor_torque"].max()) for d in self.drives)

    def mean(self, signal: str) -> float:
        return float(self.window[signal].mean())

    def max_tension_kN(self) -> float:
        return float(np.max(self.result["tension_max"]))

    def min_tension_kN(self) -> float:
        return float(np.min(self.result["tension_min"]))

    def min_running_tension_kN(self) -> float:
        # As the stage-3 check: at standstill an unpretensioned chain is slack by definition.
        settle = time_to_steady(self.result)
        result = self.result
        running = result.between(settle, float(result.time[-1])) if settle is not None else result
        return float(np.min(running["tension_min"]))

    def safety_factor(self) -> float:
        peak = self.max_tension_kN()
        return self.project.chain.breaking_force_kN / peak if peak > 0 else math.inf

    def head_load_share_pct(self) -> float:
        return head_share_pct(self.motor_power_kW, self.drives)

    def time_to_steady_s(self) -> float:
        settle = time_to_steady(self.result)
        return math.nan if settle is None else settle


def _series_names(drives: tuple[str, ...]) -> tuple[str, ...]:
    """The whole-run series the figures read besides the tension's range."""
    return ("chain_speed", "capacity", *(f"{d}_motor_{q}" for d in drives for q in ("power", "torque")))


def _tension_range(chunk: SimulationResult) -> SimulationResult:
    """The chunk with each sample's highest and lowest tension over the volumes."""
    tension = chunk["tension"]
    return dataclasses.replace(chunk, signals={**chunk.signals, "tension_max": tension.max(axis=1),
                                               "tension_min": tension.min(axis=1)})


class CaseKeeper:
    """Fed the chunks of a case's run without history (``Simulation(..., history=False)``),
    keeps what the vocabulary figures other than ``fatigue_life_h`` read: the series of
    :func:`_series_names` and the tension's range at each sample over the whole run, the
    tensions of the steady window only. ``meta`` is the run's (known before it starts)."""

    def __init__(self, meta: Mapping[str, Any]) -> None:
        drives = tuple(meta.get("drives", DRIVES))
        self._whole = WindowKeeper((*_series_names(drives), "tension_max", "tension_min"))
        self._steady = SteadyKeeper(meta, ("tension",))

    def add(self, chunk: SimulationResult) -> None:
        """The next samples of the run."""
        if len(chunk):
            self._whole.add(_tension_range(chunk))
            self._steady.add(chunk)

    def figures(self, meta: Mapping[str, Any], project: Project) -> RunFigures:
        """The run's figures once it has ended, with its final ``meta``."""
        if self._steady.first_time is None:
            raise EvaluationError("the run computed no samples")
        return RunFigures(self._whole.result(meta), self._steady.window(meta), project)


def needs_history(figures: Iterable[StudyFigure]) -> bool:
    """Whether a figure reads the full run summary (``fatigue_life_h``, a summary path): the
    case then keeps the run's whole history, else only what :class:`CaseKeeper` keeps."""
    return any(f.source == "fatigue_life_h" or f.source not in VOCABULARY for f in figures)


Reader = Callable[[RunFigures], float]
PerDriveReader = Callable[[RunFigures], PerDrive]

SCALARS: dict[str, tuple[str, Reader]] = {
    "tail_tension_kN": ("kN", lambda r: float(r.steady_tension_kN[r.steady_tension_kN.shape[0] // 2 - 1])),
    "max_tension_kN": ("kN", RunFigures.max_tension_kN),
    "min_tension_kN": ("kN", RunFigures.min_tension_kN),
    "min_running_tension_kN": ("kN", RunFigures.min_running_tension_kN),
    "max_tension_safety_factor": ("1", RunFigures.safety_factor),
    "fatigue_life_h": ("h", lambda r: r.summary.fatigue.life_hours_min),
    "chain_speed_m_s": ("m/s", lambda r: r.mean("chain_speed")),
    "capacity_t_h": ("t/h", lambda r: r.mean("capacity")),
    "head_load_share_pct": ("%", RunFigures.head_load_share_pct),
    "time_to_steady_s": ("s", RunFigures.time_to_steady_s),
}
PER_DRIVE: dict[str, tuple[str, PerDriveReader]] = {
    "motor_power_pct_rated": ("% of rated", RunFigures.motor_power_pct_rated),
    "motor_power_kW": ("kW", lambda r: r.motor_power_kW),
    "motor_max_torque_Nm": ("N·m", RunFigures.max_torque_Nm),
}
VOCABULARY = (*SCALARS, *PER_DRIVE)
# Unit suffixes of the summary's key names, longest first.
_SUFFIXES = (("_pct_rated", "% of rated"), ("_m_s", "m/s"), ("_t_h", "t/h"), ("_kN", "kN"),
             ("_kW", "kW"), ("_Nm", "N·m"), ("_rpm", "r/min"), ("_pct", "%"), ("_hours", "h"),
             ("_h", "h"), ("_s", "s"), ("_m", "m"))


def _choose(values: PerDrive, drive: DriveChoice, names: tuple[str, ...]) -> float:
    """One number of a per-drive figure: the mean or max over the drives, or the named drive's."""
    if drive == "max":
        return max(values)
    if drive == "mean":
        return sum(values) / len(values)
    if drive not in names:
        raise FieldPathError(f"drive = {drive!r}: not a drive of the run (has {', '.join(names)})")
    return values[names.index(drive)]


def check_figure(figure: StudyFigure) -> None:
    """Raise :class:`FieldPathError` for a figure that is neither vocabulary nor a path."""
    source = figure.source
    if source not in VOCABULARY and "." not in source:
        raise FieldPathError(
            f"figure {figure.name}: {source!r} is not one of {', '.join(VOCABULARY)} nor a summary path"
        )


def read_figure(figure: StudyFigure, run: RunFigures) -> float:
    """The figure's value for one run."""
    source = figure.source
    if source in SCALARS:
        return float(SCALARS[source][1](run))
    if source in PER_DRIVE:
        return float(_choose(PER_DRIVE[source][1](run), figure.drive, run.drives))
    value = get_value(run.document, source)
    if value is None:  # an unlimited life or a NaN in the JSON form
        return math.inf if source.endswith("life_hours_min") else math.nan
    if isinstance(value, list):
        if len(value) != len(run.drives):
            raise FieldPathError(f"figure {figure.name}: {source} is one value per volume; give the index")
        return float(_choose(tuple(float(v) for v in value), figure.drive, run.drives))
    return float(value)


def figure_label(name: str, source: str) -> str:
    """An axis label: ``tail_tension_kN`` → ``tail tension [kN]`` (the unit suffix as unit)."""
    unit = figure_unit(source)
    for suffix, known in _SUFFIXES:
        if known == unit and name.endswith(suffix):
            name = name[: -len(suffix)]
            break
    text = name.replace("_", " ")
    return f"{text} [{unit}]" if unit else text


def figure_unit(source: str) -> str:
    """The unit of a vocabulary figure or of a summary key (from its name); "" if unknown."""
    if source in SCALARS:
        return SCALARS[source][0]
    if source in PER_DRIVE:
        return PER_DRIVE[source][0]
    name = source.split(".")[-1].split("[")[0]
    return next((unit for suffix, unit in _SUFFIXES if name.endswith(suffix)), "")
