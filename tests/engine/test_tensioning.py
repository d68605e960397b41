"""Tension management: the tail tensioner's modes and the twin strands (issue 16)."""

from __future__ import annotations

import numpy as np
import pytest

from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import simulate
from afc_studio.engine.tensioning import strand_rest
from afc_studio.project.model import Project, Strand, Tensioner

START = "start-pretension-190"
JAM = "jam-with-couplers"
HALF = 10  # the tail sprocket's volume at n = 20 (0-based): springs 9 and 10 meet there


def _short(project: Project, name: str, duration: float, **changes: object) -> Project:
    """A copy of the project with only the scenario ``name``, ``duration`` s long."""
    scenario = project.scenario(name).model_copy(update={"duration_s": duration, **changes})
    return project.model_copy(update={"scenarios": [scenario]}, deep=True)


def _with_tensioner(project: Project, **fields: object) -> Project:
    tensioned = project.model_copy(deep=True)
    tensioned.tensioner = Tensioner(**fields)
    return tensioned


def _tail_pull(result: SimulationResult) -> np.ndarray:
    """The two tensions at the tail sprocket together, kN: what pulls the frame in."""
    tension = result["tension"]
    return tension[:, HALF - 1] + tension[:, HALF]


def _last(signal: np.ndarray, result: SimulationResult, seconds: float = 5.0) -> np.ndarray:
    return signal[result.time >= result.time[-1] - seconds]


@pytest.fixture(scope="module")
def start(example: Project) -> Project:
    return _short(example, START, 60.0)


@pytest.fixture(scope="module")
def fixed(start: Project) -> SimulationResult:
    return simulate(start)


def test_a_locked_tensioner_is_the_fixed_loop_bit_for_bit(start: Project, fixed: SimulationResult) -> None:
    locked = simulate(_with_tensioner(start, mode="locked"))
    for name, data in fixed.signals.items():
        assert np.array_equal(locked[name], data), name
    assert np.all(locked["tail_frame_extension"] == 0.4)
    # The locked cylinder carries both tensions at the tail.
    area = Tensioner().cylinder_area_cm2 * 1e-4
    assert np.allclose(locked["tail_cylinder_pressure"] * 1e5 * area, _tail_pull(fixed) * 1e3)


def test_at_constant_pressure_the_tail_tension_follows_the_cylinder_force(start: Project) -> None:
    result = simulate(_with_tensioner(start, mode="pressure"))
    tensioner = Tensioner()
    cylinder_kN = _last(result["tail_cylinder_pressure"], result) * 1e5 * tensioner.cylinder_area_cm2 * 1e-7
    pull = _last(_tail_pull(result), result)
    # The frame stands still in the steady state: the cylinder's force and the two tensions
    # balance up to its friction (mean tail tension = half the cylinder force).
    assert abs(pull.mean() - cylinder_kN.mean()) <= tensioner.friction_static_kN
    assert abs(pull.mean() / 2 - cylinder_kN.mean() / 2) < 0.05 * cylinder_kN.mean() / 2
    # The accumulator gave oil and lost pressure: the frame moved out as the chain stretched.
    extension = result["tail_frame_extension"]
    assert extension[-1] > tensioner.start_extension_m + 0.01
    assert result["tail_cylinder_pressure"][-1] < result["tail_cylinder_pressure"][0]
    assert np.max(result["tail_cylinder_flow"]) > 0.0


def test_the_frame_stays_within_its_stroke_and_the_end_stop_takes_the_load(start: Project) -> None:
    project = _with_tensioner(start, mode="pressure", stroke_m=0.42)
    tensioner = project.tensioner
    assert tensioner is not None
    result = simulate(project)
    extension = result["tail_frame_extension"]
    stop = result["tail_stop_force"]
    overshoot = np.max(np.abs(stop)) * 1e3 / (tensioner.stop_stiffness_MN_m * 1e6)
    assert extension.max() <= tensioner.stroke_m + overshoot + 1e-6
    assert extension.max() > tensioner.stroke_m - 1e-3, "it reaches the stop"
    held = _last(stop, result)
    assert np.all(held < -10.0), "the extended stop holds the frame in"
    cylinder = _last(result["tail_cylinder_pressure"], result) * tensioner.cylinder_area_cm2 * 1e-2
    balance = cylinder + held - _last(_tail_pull(result), result)
    assert np.abs(balance.mean()) <= tensioner.friction_static_kN


def test_the_automatic_tensioner_brings_the_slack_tension_into_its_band(
    start: Project, fixed: SimulationResult
) -> None:
    tensioner = Tensioner(mode="automatic", set_point_kN=80.0, deadband_kN=10.0)
    result = simulate(_with_tensioner(start, **tensioner.model_dump()))
    slack = np.minimum(result["tension"][:, HALF - 1], result["tension"][:, HALF])
    fixed_slack = np.minimum(fixed["tension"][:, HALF - 1], fixed["tension"][:, HALF])
    assert abs(_last(fixed_slack, fixed).mean() - 80.0) > 10.0, "the fixed loop is outside the band"
    assert abs(_last(slack, result).mean() - 80.0) <= 10.0
    assert result["tail_frame_extension"][-1] > tensioner.start_extension_m
    # The rate limit: the pump never meters more than the cylinder's area at the top speed.
    top_flow = tensioner.cylinder_area_cm2 * 1e-4 * tensioner.max_speed_mm_s * 1e-3 * 6e4  # l/min
    flow = np.abs(result["tail_cylinder_flow"])
    assert flow.max() == pytest.approx(top_flow) and np.all(flow <= top_flow * (1 + 1e-12))


def test_the_automatic_tensioner_holds_during_a_jam(example: Project) -> None:
    project = _short(example, JAM, 110.0)
    tensioner = Tensioner(mode="automatic", set_point_kN=80.0)
    result = simulate(_with_tensioner(project, **tensioner.model_dump()))
    after = result.time >= 100.0 + tensioner.jam_lock_delay_s + 0.02
    assert np.all(result["tail_cylinder_flow"][after] == 0.0)


def test_twin_equal_halves_are_the_equivalent_strand_bit_for_bit(
    start: Project, fixed: SimulationResult
) -> None:
    twin = start.model_copy(deep=True)
    twin.chain.strand_model = "twin"
    result = simulate(twin)
    for name, data in fixed.signals.items():
        assert np.array_equal(result[name], data), name
    assert np.array_equal(result["strand_a_tension"], result["strand_b_tension"])
    assert np.array_equal(result["strand_a_tension"] * 2, fixed["tension"])


@pytest.mark.parametrize("offset_pct", [0.01, 0.03])
def test_a_longer_strand_carries_less_in_proportion_to_its_offset(start: Project, offset_pct: float) -> None:
    twin = start.model_copy(deep=True)
    twin.chain.strand_model = "twin"
    twin.chain.twin_strands = (Strand(), Strand(length_offset_pct=offset_pct))
    result = simulate(twin)
    a, b = result["strand_a_tension"], result["strand_b_tension"]
    # Static hand calculation: both strands span the same sprockets, so while both are taut
    # their tensions differ by the longer one's extra length on its stiffness, EA_b·ΔL/L.
    expected = 0.5 * twin.chain.axial_stiffness_MN * 1e3 * offset_pct / 100.0
    assert a[0] - b[0] == pytest.approx(np.full(20, expected), rel=1e-9)
    assert np.allclose(a[0] + b[0], 190.0), "the pretension is the pair's"
    taut = (a > 10.0) & (b > 10.0)  # well clear of slack (and of the clamped damping)
    assert taut[-1, :5].all(), "the loaded run near the head stays taut while it runs"
    # While they run, the flights let the strands shift a little against each other.
    assert np.allclose((a - b)[taut], expected, rtol=2e-2)
    # In the steady state the hand calculation holds exactly where no neighbouring spring of
    # either strand is slack (next to a slack one the flights take up the difference).
    steady = taut[-1] & np.roll(taut[-1], 1) & np.roll(taut[-1], -1)
    assert steady.sum() >= 10
    assert np.allclose(_last(a - b, result)[:, steady].mean(axis=0), expected, rtol=1e-3)


def test_a_strand_longer_than_the_pretension_stretches_is_slack_at_rest() -> None:
    # 1 MN/m each, the second strand 0.3 m longer per spring: 190 kN stretches the pair 0.19 m
    # only, so the short strand carries all of it.
    rest = strand_rest(190e3, (1e6, 1e6), (0.0, 0.3))
    assert rest[0] == pytest.approx(0.19) and rest[1] < 0.0
    assert strand_rest(190e3, (1e6, 1e6), (0.0, 0.1)) == pytest.approx((0.145, 0.045))


def test_a_tensioner_mode_needs_a_tensioner(example: Project) -> None:
    scenario = example.scenario(START).model_copy(update={"tensioner_mode": "pressure"})
    with pytest.raises(ValueError, match="tensioner_mode"):
        Project.model_validate({**example.model_dump(), "scenarios": [scenario.model_dump()]})


def test_the_scenario_chooses_the_mode(start: Project) -> None:
    project = _with_tensioner(start, mode="locked")
    project.scenarios[0].tensioner_mode = "pressure"
    assert project.tensioner_mode(project.scenarios[0]) == "pressure"
    moved = simulate(project)
    assert moved["tail_frame_extension"][-1] > 0.41
