"""The dq induction motor: nameplate estimate, steady curve, transient integration, scenarios."""

from __future__ import annotations

import math

import numpy as np
import pytest

from afc_studio.engine.components import SimplifiedMotor
from afc_studio.engine.dq_motor import DqMotor, estimate_dq_parameters, rated_current
from afc_studio.engine.drive_kernels import dq_currents, dq_steady_state, dq_step, dq_torque
from afc_studio.engine.simulation import Simulation, simulate
from afc_studio.project import Project
from afc_studio.project.model import VoltageDip


@pytest.fixture(scope="module")
def motors(example: Project) -> tuple[DqMotor, SimplifiedMotor]:
    spec = example.head.motor
    return DqMotor.from_catalog(spec), SimplifiedMotor.from_catalog(spec)


def _dq_project(example: Project) -> Project:
    project = example.model_copy(deep=True)
    for drive in project.drives:
        drive.motor.model = "dq"
    return project


def test_steady_curve_matches_the_simplified_model_at_rated_point_and_breakdown(
    motors: tuple[DqMotor, SimplifiedMotor], example: Project
) -> None:
    dq, simple = motors
    rated = example.head.motor.rated_speed_rpm * math.pi / 30
    assert float(dq.torque(rated)) == pytest.approx(float(simple.torque(rated)), rel=0.10)
    speeds = np.linspace(0.5, 0.9999, 5000) * dq.synchronous_speed
    assert dq.torque(speeds).max() == pytest.approx(simple.breakdown_torque, rel=0.10)


def test_estimate_reaches_the_nameplate_figures(example: Project) -> None:
    spec = example.head.motor
    row = DqMotor.from_catalog(spec).row
    rated = spec.rated_speed_rpm * math.pi / 30
    torque, pf, current = dq_steady_state(row, np.array([rated, 0.0]))
    assert torque[0] == pytest.approx(spec.rated_torque_Nm, rel=0.02)
    assert torque[1] == pytest.approx(spec.starting_torque_ratio * spec.rated_torque_Nm, rel=0.02)
    assert pf[0] == pytest.approx(spec.power_factor, abs=0.02)
    assert current[0] == pytest.approx(rated_current(spec), rel=0.1)
    assert 4.0 < current[1] / current[0] < 8.0, "locked-rotor current of a cage motor"


def test_a_given_circuit_overrides_the_estimate(example: Project) -> None:
    spec = example.head.motor.model_copy(deep=True)
    given = estimate_dq_parameters(spec).model_copy(update={"magnetizing_reactance_ohm": 20.0})
    spec.dq = given
    assert DqMotor.from_catalog(spec).circuit == given


@pytest.mark.parametrize("speed_rpm", [0.0, 900.0, 1440.0])
def test_integrated_fluxes_settle_to_the_equivalent_circuit(
    motors: tuple[DqMotor, SimplifiedMotor], speed_rpm: float
) -> None:
    row = motors[0].row
    w = speed_rpm * math.pi / 30
    psi = np.zeros(2, dtype=np.complex128)
    # The slowest electrical mode decays with L_s/R_s, about 2 s: integrate five of them.
    h, t, torque, current = 2e-4, 0.0, [], []
    for _ in range(int(10.0 / h)):
        dq_step(row, psi, w, t, h, True, 1.0)
        t += h
        if t > 9.5:
            torque.append(dq_torque(row, psi[0], psi[1]))
            current.append(abs(dq_currents(row, psi[0], psi[1])[0]) / math.sqrt(2))
    closed_torque, _, closed_current = dq_steady_state(row, w)
    assert np.mean(torque) == pytest.approx(float(closed_torque), rel=0.01)
    assert np.mean(current) == pytest.approx(float(closed_current), rel=0.01)
    assert np.std(torque) < 0.03 * abs(np.mean(torque)), "a balanced supply gives a steady torque"


def test_halving_the_electrical_substep_changes_little(motors: tuple[DqMotor, SimplifiedMotor]) -> None:
    row = motors[0].row

    def run_up(h: float) -> float:
        psi, w, t = np.zeros(2, dtype=np.complex128), 0.0, 0.0
        for _ in range(round(0.5 / h)):
            torque = dq_torque(row, psi[0], psi[1])
            dq_step(row, psi, w, t, h, True, 1.0)
            w += h * torque / 32.9
            t += h
        return w

    assert run_up(1e-4) == pytest.approx(run_up(2e-4), rel=5e-3)


def test_dq_drives_run_the_jam_with_couplers(example: Project) -> None:
    result = Simulation(_dq_project(example), "jam-with-couplers").run_to_end()
    steady = result.between(90.0, 100.0)
    # The two-axis motors drive the chain at the simplified motors' speed: the slip is the couplers'.
    simplified = simulate(example, "jam-with-couplers").between(90.0, 100.0)
    assert steady["chain_speed"].mean() == pytest.approx(simplified["chain_speed"].mean(), rel=0.01)
    for drive in ("head", "tail"):
        current = result[f"{drive}_stator_current"]
        assert current.max() > 4 * steady[f"{drive}_stator_current"].mean(), "start-up current"
        pf = steady[f"{drive}_power_factor"].mean()
        assert 0.3 < pf < 0.95
        # Electrical input covers the shaft power (copper losses), at steady state.
        assert steady[f"{drive}_electric_power"].mean() > steady[f"{drive}_motor_power"].mean()
        after = result.between(100.5, 140.0)
        assert after[f"{drive}_motor_speed"].min() > result.meta["breakdown_speed_rpm"][0]
        assert abs(result[f"{drive}_turbine_speed"][-1]) < 1.0


def test_a_voltage_dip_slows_the_motors(example: Project) -> None:
    project = _dq_project(example)
    scenario = project.scenario("start-pretension-190")
    scenario.duration_s = 40.0
    plain = Simulation(project, scenario.name).run_to_end()
    scenario.voltage_dip = VoltageDip(time_s=30.0, duration_s=1.0, remaining=0.6)
    dipped = Simulation(project, scenario.name).run_to_end()
    before = dipped.between(20.0, 29.9)
    assert np.allclose(before["head_motor_speed"], plain.between(20.0, 29.9)["head_motor_speed"])
    during = dipped.between(30.0, 31.0)["head_motor_speed"].min()
    assert during < plain.between(30.0, 31.0)["head_motor_speed"].min() - 1.0
    # The stator current drops with the voltage at light load, before the slip takes over.
    assert dipped.between(30.05, 30.2)["head_stator_current"].mean() != pytest.approx(
        plain.between(30.05, 30.2)["head_stator_current"].mean(), rel=0.02
    )
