"""The run summary and the stage-3 checks of a hand-built run, against figures worked out by hand.

The run: 4 volumes, 0…20 s every 0.5 s, an event at 18 s (so the steady window is 8…18 s).
The chain stands until 4 s, then runs at 1.5 m/s; the tensions are 100, 50, 20, 80 kN, and
volume 4 steps to 90 kN at 15 s. Head motor: 0 r/min before 2 s, then 1490 r/min with one
sample at 1400 r/min (t = 10 s); tail motor 1480 r/min throughout. Head power 300 kW (350 kW at
t = 2 s), tail 200 kW, both rated 400 kW at 1480 r/min with 95 % efficiency.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.objectives import evaluate, time_to_steady
from afc_studio.evaluate.run import EvaluationError, evaluate_run, evaluation_basis
from afc_studio.evaluate.summary import RunSummary, finite_or_none, steady_samples, summarize
from afc_studio.project import Project
from afc_studio.project.model import Chain

TIME = np.arange(41) * 0.5
SECTION_MM2 = 2 * 2 * math.pi * 42.0**2 / 4  # two strands of 42 mm links, two legs each
CHAIN = Chain(link_diameter_mm=42.0, strands=2, breaking_force_kN=2000.0, fatigue_limit_MPa=5.0,
              fatigue_reference_range_MPa=100.0, fatigue_reference_cycles=1.2e5, fatigue_slope=3.0)
LOOP_M = 600.0


def hand_run(speed_m_s: float = 1.5, status: str = "finished") -> SimulationResult:
    n = TIME.shape[0]
    chain_speed = np.where(TIME >= 4.0, speed_m_s, 0.0)
    tension = np.tile([100.0, 50.0, 20.0, 80.0], (n, 1))
    tension[TIME >= 15.0, 3] = 90.0
    head_speed = np.where(TIME >= 2.0, 1490.0, 0.0)
    head_speed[TIME == 10.0] = 1400.0
    head_torque = np.where(TIME == 2.0, 5000.0, 2000.0)
    head_power = np.where(TIME == 2.0, 350.0, 300.0)
    signals = {
        "chain_speed": chain_speed, "capacity": np.full(n, 2000.0), "tension": tension,
        "head_motor_speed": head_speed, "tail_motor_speed": np.full(n, 1480.0),
        "head_motor_torque": head_torque, "tail_motor_torque": np.full(n, 1800.0),
        "head_motor_power": head_power, "tail_motor_power": np.full(n, 200.0),
    }
    units = dict.fromkeys(signals, "1")
    meta = {"scenario": "hand", "status": status, "solve_wall_time_s": 0.25, "event_times_s": [18.0],
            "rated_power_kW": [400.0, 400.0], "synchronous_speed_rpm": [1500.0, 1500.0],
            "rated_speed_rpm": [1480.0, 1480.0], "motor_efficiency": [0.95, 0.95],
            "chain": CHAIN.model_dump(), "loop_length_m": LOOP_M}
    return SimulationResult(TIME.copy(), signals, units, {}, meta)


def circulation_damage_per_hour() -> float:
    """One cycle 20 → 100 kN per loop revolution (600 m at 1.5 m/s), Basquin with Goodman."""
    stress_range = 80.0e3 / SECTION_MM2
    stress_mean = 60.0e3 / SECTION_MM2
    ultimate = 2000.0e3 / SECTION_MM2
    equivalent = stress_range / (1.0 - stress_mean / ultimate)
    cycles = 1.2e5 * (100.0 / equivalent) ** 3
    return 3600.0 * 1.5 / LOOP_M / cycles


def test_every_figure_of_the_hand_run() -> None:
    s = summarize(hand_run())
    assert (s.scenario, s.elements, s.status) == ("hand", 4, "finished")
    assert s.simulated_time_s == 20.0 and s.solve_wall_time_s == 0.25
    steady = s.steady
    assert steady.window_s == (8.0, 18.0)  # the 10 s before the event
    assert steady.chain_speed_m_s == pytest.approx(1.5)
    assert steady.capacity_t_h == pytest.approx(2000.0)
    assert steady.motor_power_kW == pytest.approx((300.0, 200.0))
    assert steady.motor_power_pct_rated == pytest.approx((75.0, 50.0))
    assert steady.head_load_share_pct == pytest.approx(60.0)
    # Volume 4 over 8…18 s, half-open (the event's own sample at 18 s is not in it): 14
    # samples at 80 kN (8…14.5 s), 6 at 90 kN (15…17.5 s).
    assert steady.tension_kN == pytest.approx((100.0, 50.0, 20.0, (14 * 80.0 + 6 * 90.0) / 20))
    ext = s.extremes
    assert (ext.max_tension_kN, ext.max_tension_element, ext.max_tension_time_s) == (100.0, 1, 0.0)
    assert (ext.min_tension_kN, ext.min_tension_element, ext.min_tension_time_s) == (20.0, 3, 0.0)
    assert ext.max_tension_kN_by_element == (100.0, 50.0, 20.0, 90.0)
    assert ext.min_tension_kN_by_element == (100.0, 50.0, 20.0, 80.0)
    assert ext.motor_min_speed_rpm == (1400.0, 1480.0)  # the standstill before run-up is left out
    assert ext.motor_max_torque_Nm == (5000.0, 1800.0)
    assert ext.motor_max_power_kW == (350.0, 200.0)
    final = s.final
    assert final.chain_speed_m_s == 1.5
    assert final.motor_speed_rpm == (1490.0, 1480.0)
    assert final.motor_torque_Nm == (2000.0, 1800.0)
    assert final.turbine_speed_rpm == (1490.0, 1480.0)  # no couplers: the motor speeds
    assert final.tension_kN == (100.0, 50.0, 20.0, 90.0)


def test_the_steady_window_ends_before_the_events_sample() -> None:
    """A motor tripped at 18 s already reads 0 kW in the sample at 18 s (a drive's sample is
    taken after its step's drive law): the window [8, 18) leaves it out, so the head's power
    and share are those of the running face, exactly."""
    result = hand_run()
    tripped = TIME >= 18.0
    for name in ("head_motor_power", "head_motor_torque"):
        result.signals[name][tripped] = 0.0
    steady = summarize(result).steady
    assert steady.window_s == (8.0, 18.0)
    assert steady.motor_power_kW == (300.0, 200.0)
    assert steady.head_load_share_pct == pytest.approx(60.0, abs=1e-12)
    assert steady_samples(result).time[-1] == 17.5
    # Without an event the window is closed: the run's last sample is in it.
    result.meta["event_times_s"] = []
    assert steady_samples(result).time[-1] == 20.0


def test_fatigue_of_the_hand_run() -> None:
    fatigue = summarize(hand_run()).fatigue
    # The only dynamic range, 10 kN, is 1.8 MPa: below the 5 MPa limit, so no dynamic damage.
    assert fatigue.damage_per_hour_by_element == (0.0, 0.0, 0.0, 0.0)
    assert fatigue.life_critical_element == 1
    assert fatigue.circulation_damage_per_hour == pytest.approx(circulation_damage_per_hour())
    assert fatigue.life_hours_min == pytest.approx(1.0 / circulation_damage_per_hour())


def test_a_chain_that_stands_has_no_steady_state_and_unlimited_life() -> None:
    result = hand_run(speed_m_s=0.0)
    assert time_to_steady(result) is None
    s = summarize(result)
    assert s.fatigue.circulation_damage_per_hour == 0.0 and math.isinf(s.fatigue.life_hours_min)
    assert s.to_json()["fatigue"]["life_hours_min"] is None
    assert RunSummary.from_json(s.to_json()).fatigue.life_hours_min == math.inf


def test_to_json_is_the_summary_contract() -> None:
    document = summarize(hand_run()).to_json()
    assert list(document) == ["scenario", "elements", "simulated_time_s", "solve_wall_time_s", "status",
                              "steady", "extremes", "fatigue", "final", "drive"]
    assert document["steady"]["window_s"] == [8.0, 18.0]
    assert document["steady"]["motor_power_kW"] == [300.0, 200.0]
    assert set(document["extremes"]) == {
        "max_tension_kN", "max_tension_element", "max_tension_time_s", "min_tension_kN",
        "min_tension_element", "min_tension_time_s", "max_tension_kN_by_element",
        "min_tension_kN_by_element", "motor_min_speed_rpm", "motor_max_torque_Nm", "motor_max_power_kW"}
    assert set(document["fatigue"]) == {"damage_per_hour_by_element", "circulation_damage_per_hour",
                                        "life_hours_min", "life_critical_element"}
    assert set(document["final"]) == {"chain_speed_m_s", "motor_speed_rpm", "motor_torque_Nm",
                                      "turbine_speed_rpm", "tension_kN"}
    assert document["final"]["tension_kN"] == [100.0, 50.0, 20.0, 90.0]
    assert set(document["drive"]) == {"types", "start_time_s", "peak_start_tension_kN", "energy_kWh",
                                      "load_share_pct", "load_share_error_pct"}
    assert document["drive"]["types"] == ["dol", "dol"] and document["drive"]["start_time_s"] == 4.0


def test_json_round_trip() -> None:
    summary = summarize(hand_run())
    text = json.dumps(finite_or_none(summary.to_json()), allow_nan=False)
    back = RunSummary.from_json(json.loads(text))
    assert back == summary
    assert isinstance(back.extremes.max_tension_element, int)
    assert isinstance(back.steady.tension_kN, tuple)


def test_a_null_figure_reads_back_as_nan() -> None:
    document = finite_or_none(summarize(hand_run()).to_json())
    document["steady"]["head_load_share_pct"] = None  # as written for a run whose motors gave nothing
    assert math.isnan(RunSummary.from_json(document).steady.head_load_share_pct)
    with pytest.raises(KeyError):
        RunSummary.from_json({key: value for key, value in document.items() if key != "steady"})


def hand_project(example: Project) -> Project:
    return example.model_copy(update={"chain": CHAIN})


def test_every_check_of_the_hand_run(example: Project) -> None:
    project = hand_project(example)
    obj, k = project.objectives, project.design.power_ratio_K
    checks = {c.name: c for c in evaluate(hand_run(), project)}
    assert list(checks) == [
        "Steady chain speed", "Steady capacity", "Head motor utilisation", "Tail motor utilisation",
        "Head load share", "Maximum tension safety factor", "Minimum tension while running",
        "Time to steady state", "Chain fatigue life"]
    expected = {  # value, margin
        "Steady chain speed": (1.5, min(1.5 - obj.min_chain_speed_m_s, obj.max_chain_speed_m_s - 1.5)),
        "Steady capacity": (2000.0, 2000.0 - obj.min_capacity_t_h),
        "Head motor utilisation": (75.0, obj.max_motor_utilisation_pct - 75.0),
        "Tail motor utilisation": (50.0, obj.max_motor_utilisation_pct - 50.0),
        "Head load share": (60.0, obj.load_share_tolerance_pct - abs(60.0 - 100.0 * k / (1.0 + k))),
        "Maximum tension safety factor": (20.0, 20.0 - obj.min_safety_factor),  # 2000 kN / 100 kN
        "Minimum tension while running": (20.0, 20.0 - obj.min_tension_kN),
        "Time to steady state": (4.0, obj.max_time_to_steady_s - 4.0),  # the chain starts at 4 s
        "Chain fatigue life": (1.0 / circulation_damage_per_hour(),
                               1.0 / circulation_damage_per_hour() - obj.min_fatigue_life_h),
    }
    for name, (value, margin) in expected.items():
        check = checks[name]
        assert check.value == pytest.approx(value), name
        assert check.margin == pytest.approx(margin), name
        assert check.passed is (margin >= 0 if name not in ("Minimum tension while running",) else margin > 0)
    assert checks["Steady chain speed"].detail == "mean over 8–18 s"
    assert checks["Maximum tension safety factor"].detail.startswith("100 kN at element 1, t = 0.00 s")
    assert checks["Minimum tension while running"].detail.startswith("element 3, t = 4.00 s")
    assert checks["Head motor utilisation"].detail == "300 kW"


def test_evaluated_run_keeps_the_result_untouched_and_reuses_its_summary(example: Project) -> None:
    project = hand_project(example)
    result = hand_run()
    meta = dict(result.meta)
    run = evaluate_run(result, project)
    assert run.error is None and run.result is result and result.meta == meta
    assert run.basis == evaluation_basis(project)
    assert run.checks == evaluate(result, project)
    assert run.summary == summarize(result) and run.spectrum is not None
    assert run.reevaluated(project) is run
    stricter = project.model_copy(update={"objectives": project.objectives.model_copy(
        update={"min_capacity_t_h": 2500.0})})
    again = run.reevaluated(stricter)
    assert again.summary is run.summary  # the fatigue count is not repeated
    assert again.basis == evaluation_basis(stricter)
    capacity = next(c for c in again.checks if c.name == "Steady capacity")
    assert not capacity.passed and capacity.margin == pytest.approx(-500.0)


def test_a_run_without_samples_is_recorded_not_raised(example: Project) -> None:
    result = hand_run()
    empty = SimulationResult(result.time[:0], {k: v[:0] for k, v in result.signals.items()},
                             result.units, {}, result.meta)
    with pytest.raises(EvaluationError, match="no samples"):
        summarize(empty)
    run = evaluate_run(empty, example)
    assert run.summary is None and run.spectrum is None and run.checks == []
    assert run.error == "the run computed no samples"
