"""Motor, coupler and gearbox against their closed forms and the case study's figures."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError

from afc_studio.engine import drive_kernels
from afc_studio.engine.components import (
    FluidCoupler,
    GearboxModel,
    SimplifiedMotor,
    equivalent_inertia,
    pchip,
    solve_slot_depth_factor,
)
from afc_studio.project import Project


@pytest.fixture
def motor(example: Project) -> SimplifiedMotor:
    return SimplifiedMotor.from_catalog(example.head.motor)


def test_motor_parameters_match_the_case_study(motor: SimplifiedMotor) -> None:
    assert motor.slot_depth_factor == pytest.approx(2.82, abs=0.01)
    assert motor.breakdown_slip == pytest.approx(0.0351, abs=2e-4)
    assert motor.breakdown_torque == pytest.approx(16.0e3, rel=0.01)
    assert motor.start_critical_slip == pytest.approx(0.187, abs=2e-3)
    assert motor.start_critical_torque == pytest.approx(30.2e3, rel=0.01)


def test_motor_gives_rated_torque_at_rated_speed_and_starting_torque_at_standstill(
    motor: SimplifiedMotor, example: Project
) -> None:
    m = example.head.motor
    rated = m.rated_speed_rpm * math.pi / 30
    assert float(motor.torque(rated)) == pytest.approx(m.rated_torque_Nm, rel=1e-3)
    assert float(motor.torque(0.0)) == pytest.approx(m.starting_torque_ratio * m.rated_torque_Nm, rel=1e-6)
    assert float(motor.torque(motor.synchronous_speed)) == 0.0


def test_motor_curve_has_the_pull_up_dip_near_900_rpm(motor: SimplifiedMotor, example: Project) -> None:
    speeds = np.linspace(0.0, 1300.0, 1301) * math.pi / 30
    torque = motor.torque(speeds)
    dip = int(np.argmin(torque[200:])) + 200  # the minimum after the start
    assert 800 <= dip <= 1000
    assert torque[dip] / example.head.motor.rated_torque_Nm == pytest.approx(1.46, abs=0.03)


def test_breakdown_torque_is_the_maximum_of_the_running_branch(motor: SimplifiedMotor) -> None:
    # Just past s_m the moving critical point of (26) lifts the curve by under 0.1 %.
    speeds = np.linspace(0.9, 1.0, 20001) * motor.synchronous_speed
    assert motor.torque(speeds).max() == pytest.approx(motor.breakdown_torque, rel=1e-3)


def test_compiled_motor_torque_equals_the_vectorised_curve(motor: SimplifiedMotor) -> None:
    p = motor.params()
    for speed in np.linspace(-50.0, 1.05 * motor.synchronous_speed, 97):
        assert drive_kernels.motor_torque(p, speed) == pytest.approx(float(motor.torque(speed)), rel=1e-12)


def test_slot_depth_factor_rejects_an_unreachable_starting_torque() -> None:
    with pytest.raises(ValueError, match="starting_torque_ratio"):
        solve_slot_depth_factor(0.035, 16000.0, 1e6)


def test_gearbox_equivalent_inertia_of_pkpl_65z(example: Project, motor: SimplifiedMotor) -> None:
    g = example.head.gearbox
    assert equivalent_inertia(g.stage_ratios, g.shaft_inertias_kgm2) == pytest.approx(8.76, abs=0.01)
    model = GearboxModel.from_catalog(g, motor)
    assert model.ratio == pytest.approx(28.39, abs=0.01)
    # The loss law dissipates (1 − η) of rated torque at rated torque and speed.
    rated = motor.synchronous_speed * (1 - motor.rated_slip)
    t_n = motor.rated_torque
    assert t_n - float(model.output(t_n, rated)) == pytest.approx(0.03 * t_n, rel=1e-9)
    # At a third of rated torque the loss is mostly load-dependent: about 4 % of the
    # transmitted power, where (38)'s viscous damping gave 9 %.
    third = t_n / 3
    share = (third - float(model.output(third, rated))) / third
    assert 0.035 < share < 0.05
    # The loss opposes the motion in either direction of power flow, and fades at standstill.
    assert float(model.output(-third, rated)) < -third
    assert float(model.output(third, 0.0)) == third
    # The compiled law is the same, with its slope in speed.
    for torque, slope, speed in ((third, -40.0, rated), (-third, 5.0, 0.3), (t_n, 0.0, -0.01 * rated)):
        out, out_slope = drive_kernels.gearbox_output(
            model.load_loss, model.no_load_damping, model.loss_band, torque, slope, speed)
        assert out == pytest.approx(float(model.output(torque, speed)), rel=1e-12, abs=1e-9)
        h = 1e-6 * model.loss_band
        numeric = (float(model.output(torque + slope * h, speed + h))
                   - float(model.output(torque - slope * h, speed - h))) / (2 * h)
        assert out_slope == pytest.approx(numeric, rel=1e-6, abs=1e-6)


def test_the_gearbox_loss_law_is_selectable(example: Project, motor: SimplifiedMotor) -> None:
    """The viscous law is the paper's (38), c_eq = (1 − η)·T_N/ω_N; the load law's no-load
    share is a field whose default 1/5 is the law before it was one."""
    g = example.head.gearbox
    assert (g.loss_law, g.no_load_loss_share) == ("load", 0.2)
    rated = motor.synchronous_speed * (1 - motor.rated_slip)
    viscous = GearboxModel.from_catalog(g.model_copy(update={"loss_law": "viscous"}), motor)
    assert viscous.load_loss == 0.0
    c_eq = (1 - g.efficiency) * motor.rated_torque / rated
    assert viscous.no_load_damping == pytest.approx(c_eq, rel=1e-12)
    third = motor.rated_torque / 3
    assert (third - float(viscous.output(third, rated))) / third == pytest.approx(0.09, rel=1e-9)
    for share in (0.0, 0.5, 1.0):
        model = GearboxModel.from_catalog(g.model_copy(update={"no_load_loss_share": share}), motor)
        loss = 1 - g.efficiency
        assert (model.load_loss, model.no_load_damping * rated / motor.rated_torque) == pytest.approx(
            ((1 - share) * loss, share * loss), rel=1e-12)
        # Whatever the share, η holds at rated torque and speed.
        t_n = motor.rated_torque
        assert t_n - float(model.output(t_n, rated)) == pytest.approx(loss * t_n, rel=1e-9)
    with pytest.raises(ValidationError, match="no_load_loss_share"):
        g.model_validate({**g.model_dump(), "no_load_loss_share": 1.5})


def test_coupler_follows_its_table_and_reverses_when_the_turbine_overruns(example: Project) -> None:
    spec = example.head.coupler
    coupler = FluidCoupler.from_catalog(spec)
    w = 150.0
    size = spec.fluid_density_kg_m3 * spec.diameter_m**5
    for i, lam in zip(spec.speed_ratio, spec.torque_coefficient, strict=True):
        assert coupler.torque(w, i * w) == pytest.approx(lam * size * w * w, rel=1e-6, abs=1e-9)
    assert coupler.torque(w, w) == 0.0
    assert coupler.torque(w, 0.9 * w) > 0.0
    # Roles swap: the overrunning turbine drives the impeller with the mirrored torque.
    assert coupler.torque(0.9 * w, w) == pytest.approx(-coupler.torque(w, 0.9 * w), rel=1e-12)
    ratios = np.linspace(0, 1, 501)
    torques = [coupler.torque(w, r * w) for r in ratios]
    assert np.all(np.diff(torques) <= 1e-9), "λ(i) must fall monotonically"


@pytest.mark.parametrize(
    ("x", "y"),
    [
        ([0, 0.2, 0.4, 0.6, 0.7, 0.8, 0.85, 0.9, 0.93, 0.96, 0.98, 1.0],
         [14.2, 14.0, 13.5, 12.6, 11.8, 10.6, 9.8, 8.8, 8.0, 7.09, 3.55, 0.0]),
        ([0, 0.5, 0.6, 1.0], [1.0, 1.0, 0.2, 0.0]),  # flat start: a zero slope
        ([0, 0.3, 0.5, 1.0], [0.0, 2.0, 1.0, 3.0]),  # not monotone: extrema keep zero slope
    ],
)
def test_pchip_matches_scipy(x: list[float], y: list[float]) -> None:
    from scipy.interpolate import PchipInterpolator

    at = np.linspace(0.0, 1.0, 1001)
    assert np.allclose(pchip(x, y, at), PchipInterpolator(x, y)(at), rtol=1e-12, atol=1e-12)
