"""Figures that compare drive types (dol, converter, CST) on one run: load share over time,
the electrical energy drawn, the peak tension and when, the start time.

Apart from :mod:`afc_studio.evaluate.summary` (whose JSON keys stay as they are): a run of
any drive type has these figures, and stage 3 or a script can set them side by side.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.summary import steady_window

START_FRACTION = 0.95  # of the steady chain speed: the chain counts as started


@dataclass(frozen=True)
class DriveFigures:
    """One run's drive-type figures; per-drive tuples in the order of ``meta["drives"]``."""

    start_time_s: float  # first reaching 95 % of the steady chain speed (NaN: never)
    peak_start_tension_kN: float  # before the first event (jam, trip)
    peak_tension_kN: float
    peak_tension_time_s: float
    energy_kWh: tuple[float, ...]  # drawn from the supply over the run
    load_share_pct: tuple[float, ...]  # steady means
    load_share_error_pct: float  # mean over the steady window of the largest |share − rated share|


def electric_power(result: SimulationResult, k: int) -> np.ndarray:
    """Drive k's power drawn from the supply, kW: a line-fed motor (dol, CST) draws
    T·ω_N/η (its air-gap power at the stator's losses, so a start's slip heat counts); a
    converter T·ω/(η·η_VFD) while motoring and T·ω·η·η_VFD when it feeds back."""
    meta, name = result.meta, result.meta["drives"][k]
    torque = result[f"{name}_motor_torque"]
    eta = meta["motor_efficiency"][k]
    if meta["drive_types"][k] != "vfd":
        return np.asarray(torque * (meta["rated_speed_rpm"][k] * math.pi / 30.0 / eta / 1e3))
    power = result[f"{name}_motor_power"]
    eta *= meta["converter_efficiency"][k]
    return np.asarray(np.where(power >= 0.0, power / eta, power * eta))


def load_share(result: SimulationResult) -> np.ndarray:
    """(samples, drives): each drive's share of the motor power, %; NaN while none drives."""
    power = np.column_stack([result[f"{n}_motor_power"] for n in result.meta["drives"]])
    total = power.sum(axis=1, keepdims=True)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(total > 0.0, 100.0 * power / total, np.nan)


def drive_figures(result: SimulationResult) -> DriveFigures:
    """The figures of one run (at least two samples)."""
    start, end = steady_window(result)
    window = result.between(start, end)
    steady_speed = float(window["chain_speed"].mean())
    reached = np.flatnonzero(result["chain_speed"] >= START_FRACTION * steady_speed)
    tension = result["tension"]
    before = result.time <= end
    t_max = int(np.argmax(tension.max(axis=1)))
    rated = np.asarray(result.meta["rated_power_kW"], dtype=float)
    share = load_share(window)
    error = np.nanmax(np.abs(share - 100.0 * rated / rated.sum()), axis=1)
    energy = tuple(float(np.trapezoid(electric_power(result, k), result.time)) / 3600.0
                   for k in range(len(rated)))
    return DriveFigures(
        start_time_s=float(result.time[reached[0]]) if reached.size else math.nan,
        peak_start_tension_kN=float(tension[before].max()),
        peak_tension_kN=float(tension[t_max].max()),
        peak_tension_time_s=float(result.time[t_max]),
        energy_kWh=energy,
        load_share_pct=tuple(float(x) for x in np.nanmean(share, axis=0)),
        load_share_error_pct=float(np.nanmean(error)) if np.isfinite(error).any() else math.nan,
    )
