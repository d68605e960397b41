"""Stage 3: the figures of a run against the project's objectives, each pass, fail or not
applicable.

Every run is checked for its steady figures (chain speed, capacity, each motor's utilisation
on both sides: a motor below 0 % of rated regenerates, it is driven by the others; each drive's
load share against the design split), its peak tension and its running minimum tension. A run
with a jam is a transient, not a duty that repeats: its fatigue life does not apply (marked so,
with the reason), the running minimum tension is taken while the chain still runs (before the
jam stops it), and the jam's own checks are added: each motor ends the jam on the stable side of
its torque curve (above its breakdown speed), and each fluid coupler's slip heat from the jam on
stays within what its fill can take up to the fusible plug (:data:`COUPLER_ALLOWED_RISE_K`).
"""

from __future__ import annotations

import math

import numpy as np

from afc_studio.checks import Check, not_applicable
from afc_studio.engine.components import SimplifiedMotor
from afc_studio.engine.store import AnyResult
from afc_studio.evaluate.summary import (
    Extremes,
    RunSummary,
    SteadyFigures,
    steady_samples,
    steady_window,
    summarize,
)
from afc_studio.project.model import Project, Scenario, drive_label

SETTLE_TOLERANCE = 0.02  # the chain speed counts as settled within ±2 % of its steady value
STOPPED_FRACTION = 0.5  # below half its steady speed the chain counts as stopped (a jam, a trip)
COUPLER_FILL_PER_D3 = 0.085
"""Working fill of a fluid coupler over its profile diameter cubed [m³/m³]: 15 l in a 562 mm
coupler, 36 l in a 750 mm one (the makers' fills of mining couplers)."""
COUPLER_SPECIFIC_HEAT_J_KG_K = 4186.0
"""Specific heat of the fill [J/(kg·K)]: water, the fill of couplers underground."""
COUPLER_ALLOWED_RISE_K = 60.0
"""Temperature rise the fill may take from the slip heat of a jam [K]: from about 60 °C in
running to the 120 °C of the usual fusible plug (which empties the coupler)."""


def time_to_steady(result: AnyResult) -> float | None:
    """Time in s after which the chain speed stays within ±2 % of its steady value, up to
    the first event; None when the chain has no steady motion (e.g. it never ran)."""
    _, end = steady_window(result)
    steady = float(steady_samples(result)["chain_speed"].mean())
    if steady <= 1e-3:
        return None
    before = result.between(float(result.time[0]), end)
    outside = np.flatnonzero(np.abs(before["chain_speed"] - steady) > SETTLE_TOLERANCE * steady)
    if outside.size == 0:
        return float(before.time[0])
    last = outside[-1]
    return float(before.time[min(last + 1, len(before) - 1)])


def tension_envelope(result: AnyResult) -> tuple[np.ndarray, np.ndarray]:
    """(maximum, minimum) tension of each spring over the run, kN; index 0 is F_1 (a stored
    run is read a block at a time)."""
    parts = [(b["tension"].max(axis=0), b["tension"].min(axis=0)) for b in result.blocks(["tension"])]
    return np.max([p[0] for p in parts], axis=0), np.min([p[1] for p in parts], axis=0)


def lowest(result: AnyResult, name: str = "tension") -> tuple[float, float, int]:
    """(value, time s, volume 1-based) of the first lowest value of a per-volume signal, as
    ``np.argmin`` of the whole history finds it (a stored run is read a block at a time)."""
    best = (np.inf, np.nan, 0)
    for block in result.blocks([name]):
        values = block[name]
        row, column = np.unravel_index(int(np.argmin(values)), values.shape)
        value = float(values[row, column])
        if value < best[0] or np.isnan(value):
            best = (value, float(block.time[row]), int(column) + 1)
            if np.isnan(value):
                break  # argmin's answer: the first NaN
    return best


def evaluate(
    result: AnyResult, project: Project, summary: RunSummary | None = None
) -> list[Check]:
    """All stage-3 checks of one run, in the order an engineer reads them. Pass the run's
    :func:`summarize` when it is at hand: its fatigue count is the costly part."""
    summary = summarize(result) if summary is None else summary
    scenario = _scenario(project, result)
    jammed = scenario is not None and scenario.jam is not None
    checks = [
        *_steady_checks(project, summary.steady, scenario),
        _peak_check(project, summary.extremes),
        *_strand_checks(project, result),
        *_running_checks(project, result),
        _fatigue_check(project, summary, result.duration, jammed),
    ]
    if jammed:
        checks += [*_stability_checks(project, summary), *_coupler_heat_checks(project, result)]
    return checks


def _scenario(project: Project, result: AnyResult) -> Scenario | None:
    name = result.meta.get("scenario")
    return next((s for s in project.scenarios if s.name == name), None)


def _capacity_check(project: Project, steady: SteadyFigures, scenario: Scenario | None) -> Check:
    """The steady capacity at the head against the required capacity: what the conveyor carries
    when it runs full. A run that starts empty, or is fed less than the required capacity, shows
    its feed, not the conveyor's capacity: not applicable to it."""
    obj = project.objectives
    name, limit = "Steady capacity", f"≥ {obj.min_capacity_t_h:g} t/h"
    full = scenario is None or (scenario.load == "full" and scenario.loading.mode == "constant")
    if not full and scenario is not None and scenario.loading.feed_t_h < obj.min_capacity_t_h:
        return not_applicable(name, "t/h", limit, f"the run is fed {scenario.loading.feed_t_h:g} t/h, less "
                              "than the required capacity: it shows its feed, not the conveyor's capacity")
    capacity = steady.capacity_t_h
    return Check(name, capacity, "t/h", limit, capacity >= obj.min_capacity_t_h,
                 capacity - obj.min_capacity_t_h)


def _steady_checks(project: Project, steady: SteadyFigures, scenario: Scenario | None) -> list[Check]:
    """Chain speed, capacity, each motor's utilisation and the head's load share."""
    obj = project.objectives
    speed = steady.chain_speed_m_s
    checks = [
        Check(
            "Steady chain speed", speed, "m/s",
            f"{obj.min_chain_speed_m_s:g} … {obj.max_chain_speed_m_s:g} m/s",
            obj.min_chain_speed_m_s <= speed <= obj.max_chain_speed_m_s,
            min(speed - obj.min_chain_speed_m_s, obj.max_chain_speed_m_s - speed),
            "mean over {:.0f}–{:.0f} s".format(*steady.window_s),
        ),
        _capacity_check(project, steady, scenario),
    ]
    names = project.drive_names
    for name, pct, kw in zip(names, steady.motor_power_pct_rated, steady.motor_power_kW, strict=True):
        top = obj.max_motor_utilisation_pct
        side = (" — regenerates: the motor is driven by the others as a generator" if pct < 0 else
                " — overloaded" if pct > top else "")
        checks.append(Check(
            f"{drive_label(name)} motor utilisation", pct, "%", f"0 … {top:g} % of rated",
            0.0 <= pct <= top, min(pct, top - pct), f"{kw:.0f} kW{side}",
        ))
    if names == ("head", "tail"):
        k = project.design.power_ratio_K
        checks.append(_share_check("Head load share", steady.head_load_share_pct, 100.0 * k / (1.0 + k),
                                   obj.load_share_tolerance_pct, f"power ratio K = {k:g}"))
    elif len(names) > 1:
        # Every drive against its design share: K between the ends, its share within its end.
        total = sum(steady.motor_power_kW)
        for name, kw, share in zip(names, steady.motor_power_kW, project.drive_shares(), strict=True):
            pct = 100.0 * kw / total if total > 0 else float("nan")
            checks.append(_share_check(f"{drive_label(name)} load share", pct, 100.0 * share,
                                       obj.load_share_tolerance_pct, "of all drives' power"))
    return checks


def _share_check(label: str, share: float, expected: float, tolerance: float, note: str) -> Check:
    """A load share in % against its design value, within ± tolerance (percentage points)."""
    deviation = abs(share - expected) if np.isfinite(share) else float("inf")
    return Check(label, share, "%", f"{expected:.0f} ± {tolerance:g} %", deviation <= tolerance,
                 tolerance - deviation, note)


def _peak_check(project: Project, extremes: Extremes) -> Check:
    """The safety factor of the chain's breaking force against the run's highest tension."""
    obj = project.objectives
    peak = extremes.max_tension_kN
    breaking = project.chain.breaking_force_kN
    factor = breaking / peak if peak > 0 else float("inf")
    return Check(
        "Maximum tension safety factor", factor, "1", f"≥ {obj.min_safety_factor:g}",
        factor >= obj.min_safety_factor, factor - obj.min_safety_factor,
        f"{peak:.0f} kN at element {extremes.max_tension_element}, "
        f"t = {extremes.max_tension_time_s:.2f} s; breaking force {breaking:.0f} kN",
    )


def _strand_checks(project: Project, result: AnyResult) -> list[Check]:
    """A twin chain's safety factor: one strand's breaking force (the chain's over its
    strands) against the highest tension of either strand, since a mismatched pair can load
    one strand beyond its half of the peak. None for an equivalent strand."""
    names = ("a", "b")
    if result.meta.get("strand_model") != "twin" or any(
            f"strand_{n}_tension" not in result.signals for n in names):
        return []
    obj = project.objectives
    tensions = [np.asarray(result[f"strand_{n}_tension"]) for n in names]
    peaks = [float(t.max()) for t in tensions]
    k = int(np.argmax(peaks))
    at = np.unravel_index(int(np.argmax(tensions[k])), tensions[k].shape)
    single = project.chain.breaking_force_kN / project.chain.strands
    factor = single / peaks[k] if peaks[k] > 0 else float("inf")
    return [Check(
        "Strand safety factor", factor, "1", f"≥ {obj.min_safety_factor:g}",
        factor >= obj.min_safety_factor, factor - obj.min_safety_factor,
        f"strand {names[k]} {peaks[k]:.0f} kN at element {at[1] + 1}, t = {result.time[at[0]]:.2f} s; "
        f"one strand's breaking force {single:.0f} kN",
    )]


def _running_checks(project: Project, result: AnyResult) -> list[Check]:
    """The lowest tension once the chain runs, and the time it takes to get there."""
    obj = project.objectives
    settle = time_to_steady(result)
    return [
        _minimum_check(project, result, settle),
        Check(
            "Time to steady state", float("nan") if settle is None else settle, "s",
            f"≤ {obj.max_time_to_steady_s:g} s",
            settle is not None and settle <= obj.max_time_to_steady_s,
            float("-inf") if settle is None else obj.max_time_to_steady_s - settle,
            "chain never reached a steady speed" if settle is None
            else f"chain speed within ±{100 * SETTLE_TOLERANCE:.0f} % of steady",
        ),
    ]


def stop_time(result: AnyResult, settle: float, jam_s: float | None = None) -> float:
    """When the chain stops running after running steadily from ``settle`` [s]: the time a
    jam catches it (``jam_s``; the chain behind the obstacle slackens at once), else the first
    time its speed falls below :data:`STOPPED_FRACTION` of the steady speed (trips), else the
    end of the run."""
    if jam_s is not None:
        return min(jam_s, float(result.time[-1]))
    start, end = steady_window(result)
    steady = float(result.between(start, end)["chain_speed"].mean())
    after = result.between(settle, float(result.time[-1]))
    below = np.flatnonzero(after["chain_speed"] < STOPPED_FRACTION * steady)
    return float(after.time[below[0]]) if below.size else float(result.time[-1])


def _minimum_check(project: Project, result: AnyResult, settle: float | None) -> Check:
    """The lowest tension while the chain runs: from the end of the run-up (at standstill a
    chain without pretension is slack by definition) until it stops; not applicable to a chain
    that never ran steadily."""
    obj = project.objectives
    name, limit = "Minimum tension while running", f"> {obj.min_tension_kN:g} kN (else slack chain)"
    if settle is None:
        return not_applicable(name, "kN", limit, "the chain never ran at a steady speed")
    scenario = _scenario(project, result)
    jam = scenario.jam.time_s if scenario is not None and scenario.jam is not None else None
    stop = stop_time(result, settle, jam)
    if stop <= settle:
        ended = stop >= float(result.time[-1])  # no stop: the run ended while the chain still ran up
        return not_applicable(name, "kN", limit,
                              f"the run ended at {stop:.1f} s, before the chain ran steadily" if ended
                              else f"the chain stopped at {stop:.1f} s, before it ran steadily")
    low, low_time, low_element = lowest(result.between(settle, stop))
    until = ("the end of the run" if stop >= float(result.time[-1]) else
             f"the jam catches the chain at {stop:.2f} s" if jam is not None else
             f"the chain stops at {stop:.2f} s")
    return Check(name, low, "kN", limit, low > obj.min_tension_kN, low - obj.min_tension_kN,
                 f"element {low_element}, t = {low_time:.2f} s (from the end of run-up at {settle:.1f} s "
                 f"until {until})")


def _stability_checks(project: Project, summary: RunSummary) -> list[Check]:
    """Each motor's speed at the end of the jam against its breakdown speed n_s (1 − s_m): a
    motor pulled past its breakdown point for a moment that comes back runs stable; one that
    stays below it has stalled (a jam without couplers)."""
    checks = []
    lows, ends = summary.extremes.motor_min_speed_rpm, summary.final.motor_speed_rpm
    for name, drive, low, end in zip(project.drive_names, project.drives, lows, ends, strict=True):
        slip = SimplifiedMotor.from_catalog(drive.motor).breakdown_slip
        breakdown = drive.motor.synchronous_speed_rpm * (1.0 - slip)
        checks.append(Check(
            f"{drive_label(name)} motor stability", end, "r/min",
            f"≥ {breakdown:.0f} r/min (breakdown speed)", end >= breakdown, end - breakdown,
            f"motor speed at the end of the jam; lowest once run up {low:.0f} r/min"
            + ("" if end >= breakdown else " — stalled: below its breakdown speed")))
    return checks


def coupler_heat_J(result: AnyResult, drive: str, start_s: float,
                   limit_J: float = math.inf) -> tuple[float, float | None]:
    """Slip heat of ``drive``'s fluid coupler from ``start_s`` to the end [J], ∫ T (ω_m − ω_t) dt
    (the motor's torque passes the coupler at the slip between motor and turbine), and the
    time it first exceeds ``limit_J`` [s] (None: never)."""
    heat, crossed = 0.0, None
    names = [f"{drive}_motor_torque", f"{drive}_motor_speed", f"{drive}_turbine_speed"]
    for block in result.between(start_s, float(result.time[-1])).blocks(names):
        if len(block) < 2:
            continue
        power = block[names[0]] * (block[names[1]] - block[names[2]]) * math.pi / 30.0
        steps = np.concatenate([[0.0], np.cumsum(0.5 * (power[1:] + power[:-1]) * np.diff(block.time))])
        if crossed is None and heat + steps[-1] > limit_J:
            crossed = float(block.time[int(np.argmax(heat + steps > limit_J))])
        heat += float(steps[-1])
    return heat, crossed


def _coupler_heat_checks(project: Project, result: AnyResult) -> list[Check]:
    """Each fluid coupler's fill warming by the jam's slip heat, against the rise to the plug."""
    scenario = _scenario(project, result)
    assert scenario is not None and scenario.jam is not None
    checks = []
    for name, drive in zip(project.drive_names, project.drives, strict=True):
        if f"{name}_turbine_speed" not in result.signals:
            continue  # no coupler on this drive in this run
        coupler = drive.coupler
        mass = COUPLER_FILL_PER_D3 * coupler.diameter_m**3 * coupler.fluid_density_kg_m3
        capacity = mass * COUPLER_SPECIFIC_HEAT_J_KG_K  # J/K
        heat, crossed = coupler_heat_J(result, name, scenario.jam.time_s, COUPLER_ALLOWED_RISE_K * capacity)
        rise = heat / capacity
        plug = "" if crossed is None else f"; the fusible plug would blow at about {crossed:.1f} s"
        checks.append(Check(
            f"{drive_label(name)} coupler heat", rise, "K", f"≤ {COUPLER_ALLOWED_RISE_K:g} K",
            rise <= COUPLER_ALLOWED_RISE_K, COUPLER_ALLOWED_RISE_K - rise,
            f"{heat / 1e6:.2f} MJ of slip heat from the jam at {scenario.jam.time_s:g} s into "
            f"{mass:.0f} kg of fill{plug}"))
    return checks


def _fatigue_check(project: Project, summary: RunSummary, duration_s: float, jammed: bool) -> Check:
    """The chain's fatigue life (Miner's rule) if the simulated duty repeats; not applicable
    to a jam, a transient that no duty repeats."""
    obj = project.objectives
    if jammed:
        return not_applicable("Chain fatigue life", "h", f"≥ {obj.min_fatigue_life_h:g} h",
                              "a jam is a transient, not a duty that repeats")
    life = summary.fatigue.life_hours_min
    return Check(
        "Chain fatigue life", life, "h", f"≥ {obj.min_fatigue_life_h:g} h",
        life >= obj.min_fatigue_life_h, life - obj.min_fatigue_life_h,
        f"Miner's rule, worst at element {summary.fatigue.life_critical_element}, "
        f"if the {duration_s:g} s duty repeats",
    )
