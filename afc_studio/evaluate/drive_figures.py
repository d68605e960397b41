"""Figures that compare drive types (dol, converter, CST) on one run: load share over time,
the electrical energy drawn, the peak tension before the first event, the start time.

They are the ``drive`` group of the run summary (:class:`DriveFigures`); the run's peak
tension and its time are the summary's ``extremes.max_tension_kN`` / ``max_tension_time_s``.
One counter, :class:`DriveCounter`, computes them both from a whole history (fed as one
piece) and online while a run streams (fed chunk by chunk), so there is one definition.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from afc_studio.engine.result import SimulationResult
from afc_studio.engine.store import AnyResult

START_FRACTION = 0.95  # of the steady chain speed: the chain counts as started
DRIVING_FRACTION = 0.05  # of the drives' rated power: below it their load share is not defined
DRIVES = ("head", "tail")  # the drives of a result from before layouts named none


@dataclass(frozen=True)
class DriveFigures:
    """One run's drive-type figures; per-drive tuples in the order of ``meta["drives"]``.
    NaN where a figure is not known (a summary kept by an older version, a run without the
    motors' efficiencies)."""

    types: tuple[str, ...]  # each drive's type: dol, vfd, cst (empty: kept by an older version)
    start_time_s: float  # the first sample at ≥ 95 % of the steady chain speed (NaN: never)
    peak_start_tension_kN: float  # the largest tension up to the first event (jam, trip)
    energy_kWh: tuple[float, ...]  # drawn from the supply over the run
    load_share_pct: tuple[float, ...]  # each drive's share of the motor power, steady mean
    load_share_error_pct: float  # steady mean of the largest |share − rated share| of a drive

    @classmethod
    def unknown(cls, drives: int) -> DriveFigures:
        """The figures of a summary kept before they existed: all NaN, no types."""
        nan = (math.nan,) * drives
        return cls((), math.nan, math.nan, nan, nan, math.nan)

    @property
    def total_energy_kWh(self) -> float:
        """Energy of all drives, kWh."""
        return float(sum(self.energy_kWh))


def electric_power(result: SimulationResult, k: int) -> np.ndarray:
    """Drive k's power drawn from the supply, kW: a line-fed motor (dol, CST) draws
    T·ω_N/η (its air-gap power at the stator's losses, so a start's slip heat counts); a
    converter T·ω/(η·η_VFD) while motoring and T·ω·η·η_VFD when it feeds back.
    ``result.meta`` gives motor_efficiency, rated_speed_rpm (a result without them:
    ``KeyError``), drives and drive_types (default head and tail, dol) and for a converter
    converter_efficiency."""
    meta = result.meta
    name = meta.get("drives", DRIVES)[k]
    eta = meta["motor_efficiency"][k]
    if meta.get("drive_types", ["dol"] * (k + 1))[k] != "vfd":
        torque = result[f"{name}_motor_torque"]
        return np.asarray(torque * (meta["rated_speed_rpm"][k] * math.pi / 30.0 / eta / 1e3))
    power = result[f"{name}_motor_power"]
    eta *= meta["converter_efficiency"][k]
    return np.asarray(np.where(power >= 0.0, power / eta, power * eta))


def load_share(result: AnyResult, drives: Sequence[str] | None = None) -> np.ndarray:
    """(samples, drives): each drive's share of the motor power, %; NaN while the drives
    together deliver less than 5 % of their rated power (standstill, a jam's stop: a share
    of next to nothing says nothing). ``drives`` default ``result.meta["drives"]``."""
    names = drives if drives is not None else result.meta.get("drives", DRIVES)
    power = np.column_stack([result[f"{n}_motor_power"] for n in names])
    total = power.sum(axis=1, keepdims=True)
    driving = DRIVING_FRACTION * float(sum(result.meta.get("rated_power_kW", [0.0])))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(total > driving, 100.0 * power / total, np.nan)


def steady_share(window: SimulationResult, drives: Sequence[str],
                 rated_kW: Sequence[float]) -> tuple[tuple[float, ...], float]:
    """Each drive's mean share over the steady ``window`` (%) and the mean of the largest
    deviation of a drive's share from its rated share (%), over the samples where the share
    is defined (see :func:`load_share`; none: NaN)."""
    share = load_share(window, drives)
    driving = np.isfinite(share).all(axis=1)
    if not driving.any():
        return (math.nan,) * len(drives), math.nan
    rated = np.asarray(rated_kW, dtype=float)
    share = share[driving]
    error = np.abs(share - 100.0 * rated / rated.sum()).max(axis=1)
    return tuple(float(x) for x in share.mean(axis=0)), float(error.mean())


class DriveCounter:
    """Feed :meth:`add` the pieces of one run in order (or its whole history at once), then
    ask :meth:`figures` with the steady window's samples.

    What it keeps: the energy integrated so far and each drive's last power, the largest
    tension up to the first event, and the chain speed's new highs (time, value). The first
    sample at or above any threshold is the first new high that reaches it, so the start
    time is exact once the steady mean is known; the new highs are the start's ramp and the
    rare later records of a steady speed, not the run's history."""

    def __init__(self, meta: Mapping[str, Any]) -> None:
        self.meta = dict(meta)
        self.drives: tuple[str, ...] = tuple(meta.get("drives", DRIVES))
        self.types = tuple(str(t) for t in meta.get("drive_types", ("dol",) * len(self.drives)))
        events = [float(t) for t in meta.get("event_times_s", [])]
        self._event = min(events) if events else math.inf
        self._energy = np.zeros(len(self.drives))  # kW·s
        self._last: tuple[float, np.ndarray] | None = None  # time, electric power per drive
        self._known_power = all(k in meta for k in ("motor_efficiency", "rated_speed_rpm"))
        self._peak_start = -math.inf
        self._high = -math.inf
        self._highs_t: list[np.ndarray] = []
        self._highs_v: list[np.ndarray] = []

    def add(self, chunk: SimulationResult) -> None:
        """The next samples of the run (chain_speed, tension, each drive's motor torque and power)."""
        if len(chunk) == 0:
            return
        time = chunk.time
        # The rows up to the first event, as a slice: no copy of a (rows × volumes) chunk.
        before = int(np.searchsorted(time, self._event, side="right"))
        if before:
            self._peak_start = max(self._peak_start, float(chunk["tension"][:before].max()))
        speed = chunk["chain_speed"]
        highest = np.fmax.accumulate(np.concatenate(([self._high], speed)))
        new = speed > highest[:-1]
        if new.any():
            self._highs_t.append(time[new])
            self._highs_v.append(speed[new])
        self._high = float(highest[-1])
        if self._known_power:
            self._integrate(replace(chunk, meta=self.meta))

    def _integrate(self, chunk: SimulationResult) -> None:
        """The trapezoidal energy of the chunk and of the step joining it to the last one."""
        power = np.stack([electric_power(chunk, k) for k in range(len(self.drives))])
        self._energy += np.trapezoid(power, chunk.time, axis=1)
        if self._last is not None:
            t, p = self._last
            self._energy += 0.5 * (float(chunk.time[0]) - t) * (p + power[:, 0])
        self._last = float(chunk.time[-1]), power[:, -1].copy()

    def start_time(self, steady_speed_m_s: float) -> float:
        """The time of the first sample at ≥ 95 % of ``steady_speed_m_s``, s (NaN: never)."""
        if not self._highs_v:
            return math.nan
        values, times = np.concatenate(self._highs_v), np.concatenate(self._highs_t)
        reached = np.flatnonzero(values >= START_FRACTION * steady_speed_m_s)
        return float(times[reached[0]]) if reached.size else math.nan

    def figures(self, window: SimulationResult) -> DriveFigures:
        """The figures, ``window`` holding the steady window's samples (chain_speed and each
        drive's motor power)."""
        steady_speed = float(window["chain_speed"].mean()) if len(window) else math.nan
        share, error = steady_share(window, self.drives, self.meta["rated_power_kW"])
        energy = self._energy / 3600.0 if self._known_power else np.full(len(self.drives), np.nan)
        return DriveFigures(
            types=self.types,
            start_time_s=self.start_time(steady_speed),
            peak_start_tension_kN=self._peak_start if math.isfinite(self._peak_start) else math.nan,
            energy_kWh=tuple(float(e) for e in energy),
            load_share_pct=share,
            load_share_error_pct=error,
        )


def drive_figures(result: SimulationResult, window: SimulationResult) -> DriveFigures:
    """The figures of a whole history ``result`` whose steady window's samples are ``window``
    (see :func:`afc_studio.evaluate.summary.steady_window`)."""
    counter = DriveCounter(result.meta)
    counter.add(result)
    return counter.figures(window)
