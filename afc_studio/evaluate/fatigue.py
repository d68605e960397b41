"""Chain load spectrum and fatigue: rainflow counting, Miner's rule, life in hours.

Stress is the tension over the link's two-leg cross-section, σ = F / (strands·2·πd²/4), so
one S-N curve per chain grade serves every chain size. The S-N curve is Basquin's,
N = N_ref·(Δσ_ref/Δσ)^m, with no damage below the fatigue limit; mean stress is taken into
account by Goodman's rule against the grade's tensile stress (breaking force over the
section). Two kinds of cycles load a link:

- the dynamic cycles seen at each place along the loop (rainflow of each control volume's
  tension history: start-up, stick-slip, jams);
- the circulation cycle: every link runs once round the loop per revolution, from the
  highest steady tension (entering the head) to the lowest, one cycle per loop time.

Damage is scaled from the simulated duty to one hour of operation of that duty.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass

import numpy as np
import rainflow

from afc_studio.engine.result import SimulationResult
from afc_studio.project.model import Chain

HISTOGRAM_BINS = 12


@dataclass(frozen=True)
class LoadSpectrum:
    """Rainflow histogram of one volume: ranges and means in kN, cycle counts per bin."""

    range_edges_kN: np.ndarray
    mean_edges_kN: np.ndarray
    counts: np.ndarray  # (range bins, mean bins)


@dataclass(frozen=True)
class FatigueResult:
    damage_per_hour_by_element: np.ndarray  # Miner's damage per hour of this duty, per volume
    circulation_damage_per_hour: float  # of the loop-revolution cycle, the same for every link
    life_hours_min: float  # hours of this duty to failure of the worst loaded link
    life_critical_element: int  # 1-based, where the dynamic damage is largest
    critical_spectrum: LoadSpectrum


def link_section_mm2(chain: Chain) -> float:
    """Load-bearing section of one link across all strands: strands·2·πd²/4, mm²."""
    return chain.strands * 2.0 * math.pi * chain.link_diameter_mm**2 / 4.0


def cycles_to_failure(chain: Chain, stress_range: np.ndarray, stress_mean: np.ndarray) -> np.ndarray:
    """Cycles to failure at stress ranges and means in MPa (∞ below the fatigue limit)."""
    ultimate = chain.breaking_force_kN * 1e3 / link_section_mm2(chain)
    # Goodman: the range that does the same damage at zero mean stress.
    margin = np.clip(1.0 - np.maximum(stress_mean, 0.0) / ultimate, 1e-6, None)
    equivalent = np.asarray(stress_range, dtype=float) / margin
    with np.errstate(divide="ignore"):
        cycles = chain.fatigue_reference_cycles * (
            chain.fatigue_reference_range_MPa / equivalent
        ) ** chain.fatigue_slope
    return np.where(equivalent > chain.fatigue_limit_MPa, cycles, np.inf)


def _damage(chain: Chain, history_kN: np.ndarray) -> float:
    to_mpa = 1e3 / link_section_mm2(chain)
    cycles = list(rainflow.extract_cycles(history_kN))
    if not cycles:
        return 0.0
    rng, mean, count, _, _ = (np.array(c) for c in zip(*cycles, strict=True))
    return float(np.sum(count / cycles_to_failure(chain, rng * to_mpa, mean * to_mpa)))


def _turning_points(series: np.ndarray) -> np.ndarray:
    """The series reduced to its reversals (rainflow needs nothing else; it is much faster)."""
    if series.size < 3:
        return series
    slope = np.sign(np.diff(series))
    keep = np.concatenate(([True], slope[1:] != slope[:-1], [True]))
    return series[keep]


def spectrum(history_kN: np.ndarray, bins: int = HISTOGRAM_BINS) -> LoadSpectrum:
    """Range/mean histogram of a tension history (kN)."""
    cycles = list(rainflow.extract_cycles(_turning_points(history_kN)))
    if not cycles:
        edges = np.array([0.0, 1.0])
        return LoadSpectrum(edges, edges, np.zeros((1, 1)))
    rng, mean, count, _, _ = (np.array(c) for c in zip(*cycles, strict=True))
    counts, r_edges, m_edges = np.histogram2d(rng, mean, bins=bins, weights=count)
    return LoadSpectrum(r_edges, m_edges, counts)


def rounding_step_kN(chain: Chain) -> float:
    """The tension is rounded to this (kN) before counting: a hundredth of the force at the
    fatigue limit, which removes the solver's tiny ripples (several times faster to count);
    such cycles do no damage anyway."""
    limit_kN = chain.fatigue_limit_MPa * link_section_mm2(chain) / 1e3
    return 0.01 * (limit_kN if limit_kN > 0 else 0.1 * chain.breaking_force_kN)


def cycle_damage(chain: Chain, cycles: np.ndarray) -> np.ndarray:
    """Miner's damage of each cycle, rows (range kN, mean kN, count, …)."""
    to_mpa = 1e3 / link_section_mm2(chain)
    damage: np.ndarray = cycles[:, 2] / cycles_to_failure(chain, cycles[:, 0] * to_mpa, cycles[:, 1] * to_mpa)
    return damage


def streamed_spectrum(pieces: Callable[[], Iterable[np.ndarray]], bins: int = HISTOGRAM_BINS) -> LoadSpectrum:
    """:func:`spectrum` of a tension history (kN) read in consecutive ``pieces()`` (called
    twice: the bins' extent, then the counts), so the history is never whole in memory.
    The same histogram as :func:`spectrum` of the joined history."""
    from afc_studio.evaluate.streaming_rainflow import StreamingRainflow

    def cycles() -> Iterator[np.ndarray]:
        counter = StreamingRainflow(1)
        for piece in pieces():
            yield counter.add(piece.reshape(-1, 1))
        yield counter.finish()

    low, high = np.full(2, np.inf), np.full(2, -np.inf)
    for found in cycles():
        if found.shape[0]:
            low, high = np.minimum(low, found[:, :2].min(axis=0)), np.maximum(high, found[:, :2].max(axis=0))
    if not np.isfinite(low[0]):
        edges = np.array([0.0, 1.0])
        return LoadSpectrum(edges, edges, np.zeros((1, 1)))
    # The edges np.histogram2d chooses for these extremes (a single value: ±0.5 around it).
    r_edges, m_edges = (np.histogram_bin_edges(np.array([low[k], high[k]]), bins) for k in (0, 1))
    counts = np.zeros((bins, bins))
    for found in cycles():
        counts += np.histogram2d(found[:, 0], found[:, 1], bins=[r_edges, m_edges], weights=found[:, 2])[0]
    return LoadSpectrum(r_edges, m_edges, counts)


def fatigue(result: SimulationResult, chain: Chain, loop_length_m: float,
            steady_tension_kN: np.ndarray, chain_speed_m_s: float) -> FatigueResult:
    """Miner's damage per hour of the simulated duty, per volume and for the circulation."""
    duration_h = max(result.duration, 1e-9) / 3600.0
    tension = result["tension"]
    step = rounding_step_kN(chain)
    damage = np.array([
        _damage(chain, _turning_points(np.round(tension[:, j] / step) * step))
        for j in range(tension.shape[1])
    ]) / duration_h
    return fatigue_of(chain, loop_length_m, damage, steady_tension_kN, chain_speed_m_s,
                      lambda worst: spectrum(tension[:, worst]))


def fatigue_of(chain: Chain, loop_length_m: float, damage_per_hour: np.ndarray,
               steady_tension_kN: np.ndarray, chain_speed_m_s: float,
               critical: Callable[[int], LoadSpectrum]) -> FatigueResult:
    """The fatigue result from the dynamic damage per hour of each volume, the steady
    tensions and chain speed (circulation cycle) and ``critical(j)``, the load spectrum of
    volume j (0-based), asked for the most damaged volume only."""
    circulation = 0.0
    if chain_speed_m_s > 0:
        to_mpa = 1e3 / link_section_mm2(chain)
        high, low = float(np.max(steady_tension_kN)), float(np.min(steady_tension_kN))
        per_cycle = 1.0 / cycles_to_failure(
            chain, np.array([(high - low) * to_mpa]), np.array([(high + low) / 2 * to_mpa])
        )[0]
        circulation = per_cycle * 3600.0 * chain_speed_m_s / loop_length_m
    worst = int(np.argmax(damage_per_hour))
    total = damage_per_hour[worst] + circulation
    return FatigueResult(
        damage_per_hour_by_element=damage_per_hour,
        circulation_damage_per_hour=circulation,
        life_hours_min=1.0 / total if total > 0 else math.inf,
        life_critical_element=worst + 1,
        critical_spectrum=critical(worst),
    )
