"""Stage 3: the figures of a run against the project's objectives, each pass or fail."""

from __future__ import annotations

import numpy as np

from afc_studio.checks import Check
from afc_studio.engine.store import AnyResult
from afc_studio.evaluate.summary import (
    Extremes,
    RunSummary,
    SteadyFigures,
    steady_samples,
    steady_window,
    summarize,
)
from afc_studio.project.model import Project, drive_label

SETTLE_TOLERANCE = 0.02  # the chain speed counts as settled within ±2 % of its steady value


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
    return [
        *_steady_checks(project, summary.steady),
        _peak_check(project, summary.extremes),
        *_strand_checks(project, result),
        *_running_checks(project, result),
        _fatigue_check(project, summary, result.duration),
    ]


def _steady_checks(project: Project, steady: SteadyFigures) -> list[Check]:
    """Chain speed, capacity, each motor's utilisation and the head's load share."""
    obj = project.objectives
    speed, capacity = steady.chain_speed_m_s, steady.capacity_t_h
    checks = [
        Check(
            "Steady chain speed", speed, "m/s",
            f"{obj.min_chain_speed_m_s:g} … {obj.max_chain_speed_m_s:g} m/s",
            obj.min_chain_speed_m_s <= speed <= obj.max_chain_speed_m_s,
            min(speed - obj.min_chain_speed_m_s, obj.max_chain_speed_m_s - speed),
            "mean over {:.0f}–{:.0f} s".format(*steady.window_s),
        ),
        Check(
            "Steady capacity", capacity, "t/h", f"≥ {obj.min_capacity_t_h:g} t/h",
            capacity >= obj.min_capacity_t_h, capacity - obj.min_capacity_t_h,
        ),
    ]
    names = project.drive_names
    for name, pct, kw in zip(names, steady.motor_power_pct_rated, steady.motor_power_kW, strict=True):
        checks.append(Check(
            f"{drive_label(name)} motor utilisation", pct, "%",
            f"≤ {obj.max_motor_utilisation_pct:g} % of rated",
            pct <= obj.max_motor_utilisation_pct, obj.max_motor_utilisation_pct - pct,
            f"{kw:.0f} kW",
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
    # Slack matters once the chain runs: at standstill a chain without pretension is slack
    # by definition. So the minimum is taken from the end of the run-up on.
    settle = time_to_steady(result)
    running = result.between(settle, float(result.time[-1])) if settle is not None else result
    low, low_time, low_element = lowest(running)
    return [
        Check(
            "Minimum tension while running", low, "kN", f"> {obj.min_tension_kN:g} kN (else slack chain)",
            low > obj.min_tension_kN, low - obj.min_tension_kN,
            f"element {low_element}, t = {low_time:.2f} s"
            + (f" (from the end of run-up at {settle:.1f} s)" if settle is not None else ""),
        ),
        Check(
            "Time to steady state", float("nan") if settle is None else settle, "s",
            f"≤ {obj.max_time_to_steady_s:g} s",
            settle is not None and settle <= obj.max_time_to_steady_s,
            float("-inf") if settle is None else obj.max_time_to_steady_s - settle,
            "chain never reached a steady speed" if settle is None
            else f"chain speed within ±{100 * SETTLE_TOLERANCE:.0f} % of steady",
        ),
    ]


def _fatigue_check(project: Project, summary: RunSummary, duration_s: float) -> Check:
    """The chain's fatigue life (Miner's rule) if the simulated duty repeats."""
    obj = project.objectives
    life = summary.fatigue.life_hours_min
    return Check(
        "Chain fatigue life", life, "h", f"≥ {obj.min_fatigue_life_h:g} h",
        life >= obj.min_fatigue_life_h, life - obj.min_fatigue_life_h,
        f"Miner's rule, worst at element {summary.fatigue.life_critical_element}, "
        f"if the {duration_s:g} s duty repeats",
    )
