"""Physical laws the solver must keep: balance, conservation, no compression, stiction."""

from __future__ import annotations

import math

import numpy as np
import pytest

from afc_studio.calibrate.validation import MISMATCHES
from afc_studio.engine.simulation import Simulation, simulate
from afc_studio.evaluate.summary import steady_window, summarize
from afc_studio.project import Project


def _variant(project: Project, **scenario_changes) -> Project:
    """A copy of the project whose first scenario is changed."""
    copy = project.model_copy(deep=True)
    copy.scenarios = [copy.scenarios[1].model_copy(update=scenario_changes)]
    return copy


def test_steady_state_reproduces_the_case_study(run, example: Project) -> None:
    steady = summarize(run("start-pretension-190")).to_json()["steady"]
    # The chain speed is docs/validation.md's stated mismatch: the catalogued 5-pocket wheel (its
    # radius not fitted) and the couplers' running slip at their working fill put it 5–10 %
    # below the paper's 1.4 m/s; capacity follows it as 3.6·m_b·v.
    assert "steady chain speed" in MISMATCHES
    assert 0.90 * 1.4 < steady["chain_speed_m_s"] < 0.95 * 1.4
    assert steady["capacity_t_h"] == pytest.approx(3.6 * 461.5 * steady["chain_speed_m_s"], rel=2e-3)
    # The paper's 30–35 %, within the 3 % acceptance of issue 11: fitted to the published
    # figures, the example draws 35.7 % (docs/validation.md says why).
    for pct in steady["motor_power_pct_rated"]:
        assert 0.97 * 30.0 <= pct <= 1.03 * 35.0
    f = steady["tension_kN"]
    n = example.discretisation.elements
    assert f[0] > f[n // 2] > f[n - 1] > f[n // 2 - 1], "F_1 > F_11 > F_20 > F_10"


def test_drive_forces_balance_friction_and_gravity_at_steady_state(example: Project) -> None:
    sim = Simulation(example, "start-pretension-190")
    result = sim.run_to_end()
    m = sim.model
    window = result.between(*steady_window(result))
    drive = 0.0
    for d in m.drives:
        turbine = window[f"{d.name}_turbine_speed"] * math.pi / 30
        torque = window[f"{d.name}_coupler_torque"]
        drive += float(np.mean(d.chain_to_input * d.gearbox.output(torque, turbine)))
    v = window["velocity"].mean(axis=0)
    assert np.all(v > 0), "every volume slides at steady state"
    # The bend friction μ·α·ℓ·T from the mean tension through each volume (N; kN recorded).
    tension = 1e3 * window["tension"].mean(axis=0)
    bend = m.bend * 0.5 * (np.roll(tension, 1) + tension)
    resistance = float(np.sum(m.f_sliding + bend + m.f_viscous * v) - np.sum(m.f_gravity))
    assert drive == pytest.approx(resistance, rel=0.005)


def test_mean_tension_of_a_taut_loop_equals_the_pretension(run, example: Project) -> None:
    # Σ stretch around the loop is conserved; at steady state F = k·δ, so mean F = F_pre.
    result = run("start-pretension-190")
    window = result.between(*steady_window(result))
    tension = window["tension"]
    assert tension.min() > 0, "the loop must be taut for this law"
    assert tension.mean() == pytest.approx(example.scenario("start-pretension-190").pretension_kN, rel=2e-3)


def test_total_stretch_is_conserved_through_a_jam(example: Project) -> None:
    sim = Simulation(example, "jam-with-couplers")
    sim.run_to_end()
    x, _, _ = sim.state
    stretch = x - np.roll(x, -1) + sim.model.rest_stretch
    assert stretch.sum() == pytest.approx(sim.model.rest_stretch.sum(), rel=1e-9)
    assert stretch.min() < 0, "the jam leaves chain bunched up (negative stretch)"


@pytest.mark.parametrize("scenario", ["jam-with-couplers", "jam-without-couplers", "start-pretension-0"])
def test_no_spring_ever_pushes(run, scenario: str) -> None:
    tension = run(scenario)["tension"]
    assert tension.min() >= 0.0
    assert np.any(tension == 0.0), "slack springs occur and carry exactly nothing"


def _standstill(example: Project, angle_deg: float) -> Project:
    project = _variant(example, duration_s=5.0, start_delay_s=(10.0, 10.0))
    project.conveyor.lay_angle_amplitude_deg = 0.0
    project.conveyor.installation_angle_deg = angle_deg
    return project


def test_pretensioned_chain_at_standstill_stays_put_below_static_friction(example: Project) -> None:
    # Below the static friction of both runs (they differ in the calibrated example).
    mu = min(example.friction.loaded.static, example.friction.unloaded.static)
    below = math.degrees(math.atan(mu)) - 0.5
    result = simulate(_standstill(example, below))
    assert np.all(result["velocity"] == 0.0)
    assert np.allclose(result["tension"], example.scenarios[1].pretension_kN, rtol=1e-12)


def test_chain_slides_once_gravity_exceeds_static_friction(example: Project) -> None:
    mu = max(example.friction.loaded.static, example.friction.unloaded.static)
    above = math.degrees(math.atan(mu)) + 0.5
    result = simulate(_standstill(example, above))
    assert np.abs(result["velocity"]).max() > 1e-3


@pytest.mark.parametrize("scenario", ["start-pretension-190", "jam-with-couplers"])
def test_halving_the_step_changes_little(run, scenario: str) -> None:
    coarse, fine = summarize(run(scenario)).to_json(), summarize(run(scenario, 0.5)).to_json()
    assert fine["steady"]["chain_speed_m_s"] == pytest.approx(coarse["steady"]["chain_speed_m_s"], rel=1e-3)
    assert fine["extremes"]["max_tension_kN"] == pytest.approx(coarse["extremes"]["max_tension_kN"], rel=1e-2)


def test_jam_with_couplers_stops_the_turbines_but_not_the_motors(run) -> None:
    result = run("jam-with-couplers")
    after = result.between(100.5, 140.0)
    assert np.all(after.element("velocity", 6) == 0.0), "the jammed volume stays stopped"
    late = result.between(130.0, 140.0)
    breakdown = result.meta["breakdown_speed_rpm"]
    for d, drive in enumerate(("head", "tail")):
        assert np.abs(late[f"{drive}_turbine_speed"]).max() < 1.0
        assert after[f"{drive}_motor_speed"].min() > breakdown[d]


def test_jam_without_couplers_drags_the_motors_below_breakdown(run) -> None:
    result = run("jam-without-couplers")
    after = result.between(100.0, 140.0)
    breakdown = result.meta["breakdown_speed_rpm"]
    for d, drive in enumerate(("head", "tail")):
        assert after[f"{drive}_motor_speed"].min() < breakdown[d]
    assert np.all(after.between(100.5, 140.0).element("velocity", 6) == 0.0)


def test_results_do_not_depend_on_chunking(example: Project, monkeypatch: pytest.MonkeyPatch) -> None:
    from afc_studio.engine import simulation

    whole = simulate(example, "jam-with-couplers")
    monkeypatch.setattr(simulation, "CHUNK_WALL_TIME_S", 1e-5)
    sim = Simulation(example, "jam-with-couplers")
    chunks = list(sim.run())
    assert len(chunks) > 20
    chunked = sim.result()
    assert np.array_equal(whole.time, chunked.time)
    for name in whole.signals:
        assert np.array_equal(whole[name], chunked[name]), name


def test_more_control_volumes_give_the_same_steady_state(example: Project) -> None:
    base = summarize(simulate(example, "start-pretension-190")).to_json()["steady"]
    fine = summarize(simulate(example, "start-pretension-190", elements=80)).to_json()["steady"]
    assert fine["chain_speed_m_s"] == pytest.approx(base["chain_speed_m_s"], rel=5e-3)
    assert sum(fine["motor_power_kW"]) == pytest.approx(sum(base["motor_power_kW"]), rel=0.03)
