"""The run summary of the command-line contract (``simulate --summary``), from a result.

:func:`summarize` gives a typed :class:`RunSummary`; :meth:`RunSummary.to_json` is the
contract's document (units in the key names) and :meth:`RunSummary.from_json` reads it back,
e.g. from the runs a project keeps for comparison.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass, fields
from typing import Any, overload

import numpy as np

from afc_studio.engine.result import SimulationResult
from afc_studio.engine.store import AnyResult, StoredResult
from afc_studio.evaluate.drive_figures import DRIVES, DriveFigures, drive_figures
from afc_studio.evaluate.fatigue import FatigueResult, LoadSpectrum

STEADY_WINDOW_S = 10.0
RUN_UP_FRACTION = 0.95  # of synchronous speed: after this the motor counts as run up

Pair = tuple[float, float]  # (start, end)
PerDrive = tuple[float, ...]  # one per drive, in the order of result.meta["drives"]
PerVolume = tuple[float, ...]  # volume 1 first


class EvaluationError(ValueError):
    """A run that cannot be summarized or checked (e.g. it computed no samples)."""


@dataclass(frozen=True)
class SteadyFigures:
    """Means over the steady window (s), before any event."""

    window_s: Pair
    chain_speed_m_s: float
    capacity_t_h: float
    motor_power_kW: PerDrive
    motor_power_pct_rated: PerDrive
    head_load_share_pct: float  # the head drives' share; NaN when no motor delivers power
    tension_kN: PerVolume


@dataclass(frozen=True)
class Extremes:
    """Extremes over the whole run; elements are 1-based."""

    max_tension_kN: float
    max_tension_element: int
    max_tension_time_s: float
    min_tension_kN: float
    min_tension_element: int
    min_tension_time_s: float
    max_tension_kN_by_element: PerVolume
    min_tension_kN_by_element: PerVolume
    motor_min_speed_rpm: PerDrive  # once run up, see motor_min_speed_after_run_up
    motor_max_torque_Nm: PerDrive
    motor_max_power_kW: PerDrive


@dataclass(frozen=True)
class FatigueFigures:
    """Miner's damage per hour of the simulated duty; ``life_hours_min`` is ∞ when unlimited."""

    damage_per_hour_by_element: PerVolume
    circulation_damage_per_hour: float
    life_hours_min: float
    life_critical_element: int  # 1-based

    @classmethod
    def of(cls, fatigue: FatigueResult) -> FatigueFigures:
        """The figures of a fatigue count (its spectrum is not part of the summary)."""
        return cls(tuple(fatigue.damage_per_hour_by_element.tolist()),
                   float(fatigue.circulation_damage_per_hour), float(fatigue.life_hours_min),
                   int(fatigue.life_critical_element))


@dataclass(frozen=True)
class FinalState:
    """The last sample of the run."""

    chain_speed_m_s: float
    motor_speed_rpm: PerDrive
    motor_torque_Nm: PerDrive
    turbine_speed_rpm: PerDrive
    tension_kN: PerVolume


@dataclass(frozen=True)
class RunSummary:
    """Steady figures, extremes, fatigue, final state and drive-type figures of one run."""

    scenario: str
    elements: int
    simulated_time_s: float
    solve_wall_time_s: float
    status: str
    steady: SteadyFigures
    extremes: Extremes
    fatigue: FatigueFigures
    final: FinalState
    drive: DriveFigures

    def to_json(self) -> dict[str, Any]:
        """The ``simulate --summary`` document (lists for tuples; an unlimited life is null).
        NaN stays NaN here: :func:`finite_or_none` makes it null."""
        document: dict[str, Any] = _lists(asdict(self))
        if not math.isfinite(self.fatigue.life_hours_min):
            document["fatigue"]["life_hours_min"] = None
        return document

    @classmethod
    def from_json(cls, document: dict[str, Any]) -> RunSummary:
        """The summary of a :meth:`to_json` document (null read as NaN, a null life as ∞; a
        document kept before the ``drive`` figures has them NaN). Raises ``KeyError`` or
        ``TypeError`` for a document that is not one."""
        fatigue = dict(document["fatigue"])
        if fatigue["life_hours_min"] is None:
            fatigue["life_hours_min"] = math.inf
        return cls(
            scenario=str(document["scenario"]),
            elements=int(document["elements"]),
            simulated_time_s=_number(document["simulated_time_s"]),
            solve_wall_time_s=_number(document["solve_wall_time_s"]),
            status=str(document["status"]),
            steady=_read(SteadyFigures, document["steady"]),
            extremes=_read(Extremes, document["extremes"]),
            fatigue=_read(FatigueFigures, fatigue),
            final=_read(FinalState, document["final"]),
            drive=(_read(DriveFigures, document["drive"]) if "drive" in document
                   else DriveFigures.unknown(len(document["steady"]["motor_power_kW"]))),
        )


def finite_or_none(value: Any) -> Any:
    """JSON has no NaN or infinity: they become null (recursively through lists and dicts)."""
    if isinstance(value, dict):
        return {k: finite_or_none(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [finite_or_none(v) for v in value]
    if isinstance(value, np.generic):
        value = value.item()
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def _lists(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _lists(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_lists(v) for v in value]
    return value


def _number(value: Any) -> float:
    return math.nan if value is None else float(value)


def _read(cls: Any, entry: dict[str, Any]) -> Any:
    """One figures dataclass from its JSON entry: ints stay ints, lists become tuples."""
    values: dict[str, Any] = {}
    for item in fields(cls):
        raw = entry[item.name]
        if item.type == "int":  # annotations are strings here (postponed evaluation)
            values[item.name] = int(raw)
        elif item.type == "tuple[str, ...]":
            values[item.name] = tuple(str(v) for v in raw)
        elif isinstance(raw, list):
            values[item.name] = tuple(_number(v) for v in raw)
        else:
            values[item.name] = _number(raw)
    return cls(**values)


def steady_window(result: AnyResult) -> tuple[float, float]:
    """(start, end) in s: the 10 s before the first event (jam, trip), else the last 10 s."""
    end = float(result.time[-1])
    events = [t for t in result.meta.get("event_times_s", []) if t <= end]
    if events:
        end = min(events)
    return max(float(result.time[0]), end - STEADY_WINDOW_S), end


def event_ends_window(result: AnyResult) -> bool:
    """Whether an event (jam, trip) ends the steady window, which is then half-open."""
    return any(t <= float(result.time[-1]) for t in result.meta.get("event_times_s", []))


@overload
def steady_samples(result: SimulationResult) -> SimulationResult: ...
@overload
def steady_samples(result: StoredResult) -> StoredResult: ...
@overload
def steady_samples(result: AnyResult) -> AnyResult: ...
def steady_samples(result: AnyResult) -> AnyResult:
    """The samples of the steady window (:func:`steady_window`): [start, end) when an event
    ends it, since the event's own sample may already show it (a drive's sample is taken
    after its step's drive law: a motor tripped at t reads 0 kW at t), [start, end] when the
    run's end does."""
    start, end = steady_window(result)
    return result.between(start, end, before_end=event_ends_window(result))


def drive_names(result: SimulationResult | StoredResult) -> tuple[str, ...]:
    """The names of a result's drives, which prefix its per-drive signals (head, tail, or
    head1, head2, tail …)."""
    return tuple(result.meta.get("drives", DRIVES))


def head_share_pct(powers: PerDrive, names: tuple[str, ...]) -> float:
    """The head drives' share of the power of all drives, %; NaN when none delivers power."""
    total = sum(powers)
    head = sum(p for p, name in zip(powers, names, strict=True) if name.startswith("head"))
    return 100.0 * head / total if total > 0 else float("nan")


def motor_min_speed_after_run_up(result: SimulationResult, drive: str) -> float:
    """Lowest motor speed in r/min once the motor has first reached 95 % of synchronous
    speed (a start-up always begins at zero); the whole run if it never got there."""
    speed = result[f"{drive}_motor_speed"]
    n0 = result.meta["synchronous_speed_rpm"][drive_names(result).index(drive)]
    reached = np.flatnonzero(speed >= RUN_UP_FRACTION * n0)
    return float(speed[reached[0]:].min() if reached.size else speed.min())


def summarize(result: AnyResult) -> RunSummary:
    """Steady figures, extremes, fatigue and final values of one run. Raises
    :class:`EvaluationError` for a run without samples."""
    return summarize_with_spectrum(result)[0]


def summarize_with_spectrum(result: AnyResult) -> tuple[RunSummary, LoadSpectrum]:
    """:func:`summarize` and the load spectrum of the most damaged volume, counted together.
    A stored run is summarized online over its blocks (its history is never in memory)."""
    if len(result) == 0:
        raise EvaluationError("the run computed no samples")
    if isinstance(result, StoredResult):
        from afc_studio.evaluate.online import summarize_blocks

        names = [n for n in result.signals if n not in ("velocity", "bulk")]
        return summarize_blocks(result.meta, result.blocks(names),
                                lambda j: result.element_blocks("tension", j + 1))
    start, end = steady_window(result)
    window = result.between(start, end, before_end=event_ends_window(result))  # as steady_samples
    fatigue = _fatigue(result, window)
    summary = RunSummary(
        scenario=str(result.meta["scenario"]),
        elements=result.elements,
        simulated_time_s=float(result.time[-1]),
        solve_wall_time_s=float(result.meta["solve_wall_time_s"]),
        status=str(result.meta["status"]),
        steady=_steady(result, window, (start, end)),
        extremes=_extremes(result),
        fatigue=FatigueFigures.of(fatigue),
        final=_final(result),
        drive=drive_figures(result, window),
    )
    return summary, fatigue.critical_spectrum


def _each(result: SimulationResult, value: Callable[[str], float]) -> PerDrive:
    return tuple(float(value(d)) for d in drive_names(result))


def _steady(result: SimulationResult, window: SimulationResult, span: Pair) -> SteadyFigures:
    power = _each(result, lambda d: window[f"{d}_motor_power"].mean())
    rated = result.meta["rated_power_kW"]
    return SteadyFigures(
        window_s=(float(span[0]), float(span[1])),
        chain_speed_m_s=float(window["chain_speed"].mean()),
        capacity_t_h=float(window["capacity"].mean()),
        motor_power_kW=power,
        motor_power_pct_rated=tuple(100.0 * p / r for p, r in zip(power, rated, strict=True)),
        head_load_share_pct=head_share_pct(power, drive_names(result)),
        tension_kN=tuple(window["tension"].mean(axis=0).tolist()),
    )


def _extremes(result: SimulationResult) -> Extremes:
    tension = result["tension"]
    max_flat, min_flat = int(np.argmax(tension)), int(np.argmin(tension))
    t_max, e_max = np.unravel_index(max_flat, tension.shape)
    t_min, e_min = np.unravel_index(min_flat, tension.shape)
    return Extremes(
        max_tension_kN=float(tension.flat[max_flat]),
        max_tension_element=int(e_max) + 1,
        max_tension_time_s=float(result.time[t_max]),
        min_tension_kN=float(tension.flat[min_flat]),
        min_tension_element=int(e_min) + 1,
        min_tension_time_s=float(result.time[t_min]),
        max_tension_kN_by_element=tuple(tension.max(axis=0).tolist()),
        min_tension_kN_by_element=tuple(tension.min(axis=0).tolist()),
        motor_min_speed_rpm=_each(result, lambda d: motor_min_speed_after_run_up(result, d)),
        motor_max_torque_Nm=_each(result, lambda d: result[f"{d}_motor_torque"].max()),
        motor_max_power_kW=_each(result, lambda d: result[f"{d}_motor_power"].max()),
    )


def _final(result: SimulationResult) -> FinalState:
    last = -1
    return FinalState(
        chain_speed_m_s=float(result["chain_speed"][last]),
        motor_speed_rpm=_each(result, lambda d: result[f"{d}_motor_speed"][last]),
        motor_torque_Nm=_each(result, lambda d: result[f"{d}_motor_torque"][last]),
        turbine_speed_rpm=_each(result, lambda d: _turbine(result, d)[last]),
        tension_kN=tuple(result["tension"][last].tolist()),
    )


def _turbine(result: SimulationResult, drive: str) -> np.ndarray:
    """Turbine speed; a drive without coupler turns its gearbox input with the motor, a CST's
    clutch turns it (its gearbox speed)."""
    for name in (f"{drive}_turbine_speed", f"{drive}_gearbox_speed"):
        if name in result.signals:
            return result[name]
    return result[f"{drive}_motor_speed"]


def _fatigue(result: SimulationResult, window: SimulationResult) -> FatigueResult:
    from afc_studio.evaluate.fatigue import fatigue
    from afc_studio.project.model import Chain

    return fatigue(
        result,
        Chain.model_validate(result.meta["chain"]),
        result.meta["loop_length_m"],
        window["tension"].mean(axis=0),
        float(window["chain_speed"].mean()),
    )
