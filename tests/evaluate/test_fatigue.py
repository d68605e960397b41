"""Fatigue: the S-N curve, Miner's sum against hand counts, and the example's spectra."""

from __future__ import annotations

import math

import numpy as np
import pytest

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.fatigue import cycles_to_failure, fatigue, link_section_mm2, spectrum
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project


def test_link_section_of_a_twin_42_mm_chain(example: Project) -> None:
    assert link_section_mm2(example.chain) == pytest.approx(2 * 2 * math.pi * 42**2 / 4)


def test_sn_curve_passes_its_reference_point_and_limit(example: Project) -> None:
    chain = example.chain
    ref = cycles_to_failure(chain, np.array([chain.fatigue_reference_range_MPa]), np.array([0.0]))
    assert ref[0] == pytest.approx(chain.fatigue_reference_cycles)
    double = cycles_to_failure(chain, np.array([2 * chain.fatigue_reference_range_MPa]), np.array([0.0]))
    assert double[0] == pytest.approx(chain.fatigue_reference_cycles / 2**chain.fatigue_slope)
    below = cycles_to_failure(chain, np.array([0.9 * chain.fatigue_limit_MPa]), np.array([0.0]))
    assert math.isinf(below[0])
    # A tensile mean stress shortens the life (Goodman).
    with_mean = cycles_to_failure(chain, np.array([chain.fatigue_reference_range_MPa]), np.array([200.0]))
    assert with_mean[0] < ref[0]


def _history(tension: np.ndarray, dt: float = 0.01) -> SimulationResult:
    time = np.arange(tension.shape[0]) * dt
    return SimulationResult(time, {"tension": tension}, {"tension": "kN"})


def test_miner_sum_equals_a_hand_count_of_a_square_wave(example: Project) -> None:
    chain = example.chain
    area = link_section_mm2(chain)
    low, high, cycles = 100.0, 100.0 + 1.5 * chain.fatigue_reference_range_MPa * area / 1e3, 50
    wave = np.tile([low, high], cycles + 1)[: 2 * cycles + 1]
    column = np.column_stack([wave, np.full_like(wave, low)])  # the second volume never cycles
    result = _history(column)
    got = fatigue(result, chain, 602.0, np.array([low, low]), 0.0)
    mean = (low + high) / 2 * 1e3 / area
    per_cycle = 1.0 / cycles_to_failure(chain, np.array([(high - low) * 1e3 / area]), np.array([mean]))[0]
    hours = result.duration / 3600.0
    assert got.damage_per_hour_by_element[0] == pytest.approx(cycles * per_cycle / hours, rel=0.02)
    assert got.damage_per_hour_by_element[1] == 0.0
    assert got.life_critical_element == 1
    assert got.life_hours_min == pytest.approx(1.0 / got.damage_per_hour_by_element[0])


def test_circulation_counts_one_cycle_per_revolution(example: Project) -> None:
    chain = example.chain
    flat = _history(np.full((100, 2), 200.0))
    steady = np.array([400.0, 50.0])
    got = fatigue(flat, chain, 600.0, steady, 1.5)
    area = link_section_mm2(chain)
    per_cycle = 1.0 / cycles_to_failure(chain, np.array([350e3 / area]), np.array([225e3 / area]))[0]
    assert got.circulation_damage_per_hour == pytest.approx(per_cycle * 3600 * 1.5 / 600.0)
    assert got.life_hours_min == pytest.approx(1.0 / got.circulation_damage_per_hour)


def test_spectrum_counts_every_cycle() -> None:
    wave = np.tile([0.0, 10.0, 2.0, 8.0], 25)
    histogram = spectrum(wave, bins=4)
    assert histogram.counts.sum() == pytest.approx(49.5)


def test_summary_reports_fatigue_and_the_jam_shortens_life(run) -> None:
    start = summarize(run("start-pretension-190")).to_json()["fatigue"]
    jam = summarize(run("jam-with-couplers")).to_json()["fatigue"]
    for figures in (start, jam):
        assert set(figures) >= {"damage_per_hour_by_element", "life_hours_min", "life_critical_element"}
        assert len(figures["damage_per_hour_by_element"]) == 20
        assert figures["life_hours_min"] > 0
    assert jam["life_hours_min"] < start["life_hours_min"]


def test_fatigue_life_is_an_evaluation_check(run, example: Project) -> None:
    from afc_studio.evaluate.objectives import evaluate

    checks = {c.name: c for c in evaluate(run("start-pretension-190"), example)}
    life = checks["Chain fatigue life"]
    assert life.value == pytest.approx(summarize(run("start-pretension-190")).fatigue.life_hours_min)
    assert life.passed is (life.value >= example.objectives.min_fatigue_life_h)
    assert life.margin == pytest.approx(life.value - example.objectives.min_fatigue_life_h)
    # A jam repeats no duty: its life is not judged (the damage stays in the summary).
    jam = {c.name: c for c in evaluate(run("jam-with-couplers"), example)}["Chain fatigue life"]
    assert not jam.applicable and jam.passed and "not a duty that repeats" in jam.detail
