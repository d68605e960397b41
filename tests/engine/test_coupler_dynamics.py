"""The fill-controlled, dynamic coupler: its controller, its circulating flow's lag, its energy
balance over a jam, and the one-dimensional λ(i) family (docs/model.md)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from afc_studio.engine import drive_kernels as dk
from afc_studio.engine.components import FluidCoupler, one_dimensional_lambda
from afc_studio.engine.simulation import simulate
from afc_studio.project import Project
from afc_studio.project.model import FillControl

RPM = math.pi / 30.0
GRID = [0.0, 0.2, 0.4, 0.6, 0.7, 0.8, 0.85, 0.9, 0.93, 0.95, 0.96, 0.97, 0.98, 0.99, 0.995, 1.0]


def controlled(example: Project, tau: float, control: FillControl | None, interval: float = 0.01) -> Project:
    """The example with couplers of the one-dimensional family (stall λ 0.012), the flow lag
    ``tau`` s and ``control`` on every drive, its jam stored every ``interval`` s from 95 s."""
    project = example.model_copy(deep=True)
    for drive in project.drives:
        drive.coupler = drive.coupler.model_copy(update={
            "speed_ratio": GRID,
            "torque_coefficient": [float(x) for x in one_dimensional_lambda(GRID, 0.012)],
            "flow_time_constant_s": tau, "control": control,
        })
    jam = project.scenario("jam-with-couplers")
    jam.output_interval_s = interval
    jam.duration_s = 110.0
    return project


def step(row: np.ndarray, state: np.ndarray, torque: float, steps: int, dt: float) -> list[float]:
    """The controller over ``steps`` steps at a steady torque (rated 1000 N·m, speeds 150 and
    140 rad/s, the motor on); the fill after each step."""
    fills = []
    rows, states = row.reshape(1, -1), state.reshape(1, -1)  # drive 0's rows, the same memory
    for k in range(steps):
        dk.fill_control(rows, states, 0, torque, 1000.0, 150.0, 140.0, True, k, dt)
        fills.append(float(state[dk.CS_FILL]))
    return fills


def test_the_controller_drains_under_a_sustained_overload_and_refills_after_it_clears() -> None:
    control = FillControl(fill_rate_per_s=0.2, drain_rate_per_s=0.5, initial_fill=1.0, limit_pct=100.0,
                          hysteresis_pct=30.0, drain_delay_s=0.5, refill_delay_s=2.0)
    dt = 1e-3
    coupler = FluidCoupler(size_factor=1.0, impeller_inertia=1.0, turbine_inertia=1.0,
                           table=np.zeros(3), fill_control=control)
    row, state = coupler.control_row(dt, 0, 157.0), coupler.initial_state()
    # Started, full: a stall at 150 % of rated torque for 1.5 s. The drain valve opens after
    # the delay (500 steps) and empties at 0.5/s: 0.5 lost in the second second.
    fills = step(row, state, 1500.0, 1500, dt)
    assert fills[498] == 1.0
    assert fills[1499] == pytest.approx(1.0 - 0.5 * (1.5 - 0.5), abs=2 * 0.5 * dt)
    # The torque falls to 90 %: below the threshold, above threshold − hysteresis: it holds.
    held = step(row, state, 900.0, 3000, dt)
    assert held[0] == held[-1] == fills[-1]
    # The overload clears (20 %): after the refill delay the fill valve refills at 0.2/s.
    refill = step(row, state, 200.0, 5000, dt)
    assert refill[1998] == fills[-1]
    assert refill[3999] == pytest.approx(fills[-1] + 0.2 * (4.0 - 2.0), abs=2 * 0.2 * dt)
    assert refill[-1] == 1.0  # and stops at the working fill


def test_start_sequencing_holds_the_fill_until_the_time_and_the_speed() -> None:
    control = FillControl(fill_rate_per_s=0.1, start_hold_s=2.0, start_speed_pct=95.0)
    coupler = FluidCoupler(size_factor=1.0, impeller_inertia=1.0, turbine_inertia=1.0,
                           table=np.zeros(3), fill_control=control)
    dt = 0.01
    row, state = coupler.control_row(dt, 100, 100.0), coupler.initial_state()
    assert row[dk.CP_HOLD_STEP] == 100 + 200
    rows, states = row.reshape(1, -1), state.reshape(1, -1)
    dk.fill_control(rows, states, 0, 0.0, 1.0, 90.0, 0.0, True, 400, dt)  # late enough, too slow
    assert state[dk.CS_STARTED] == 0.0 and state[dk.CS_FILL] == 0.0
    dk.fill_control(rows, states, 0, 0.0, 1.0, 96.0, 0.0, True, 299, dt)  # fast enough, too early
    assert state[dk.CS_STARTED] == 0.0
    dk.fill_control(rows, states, 0, 0.0, 1.0, 96.0, 0.0, True, 300, dt)
    assert state[dk.CS_STARTED] == 1.0 and state[dk.CS_FILL] == pytest.approx(0.1 * dt)


@pytest.mark.parametrize("w_in, w_out", [(150.0, 140.0), (150.0, 0.0), (150.0, -20.0), (100.0, 130.0),
                                         (-150.0, -140.0), (-100.0, 30.0), (0.0, 50.0)])
def test_the_flow_torque_at_its_steady_flow_is_the_static_curve(w_in: float, w_out: float) -> None:
    lam = one_dimensional_lambda(np.linspace(0.0, 1.0, 2001), 0.012)
    coupler = FluidCoupler(size_factor=37.0, impeller_inertia=1.0, turbine_inertia=1.0, table=lam)
    flow = dk.steady_flow(0.7, w_in, w_out)
    static = dk.coupler_torque(coupler.table, 37.0, 0.7, w_in, w_out)
    # Equal at the table's points; between them each table is interpolated on its own.
    assert dk.flow_torque(coupler.flow_table(), 37.0, w_in, w_out, flow) == pytest.approx(static, rel=1e-5)
    # The kernel's torque with its slopes: the same torque, the slopes those of differences.
    torque, d_in, d_out = dk.flow_torque_slopes(coupler.flow_table(), 37.0, w_in, w_out, flow)
    assert torque == pytest.approx(dk.flow_torque(coupler.flow_table(), 37.0, w_in, w_out, flow), rel=1e-12)
    h, table = 1e-3, coupler.flow_table()
    if 0.0 <= w_out < w_in:  # the driving range, where they come from the table (else differences)
        for slope, (a, b) in ((d_in, (w_in + h, w_out)), (d_out, (w_in, w_out + h))):
            forward = (dk.flow_torque(table, 37.0, a, b, flow) - torque) / h
            assert slope == pytest.approx(forward, rel=1e-2, abs=1e-6 * abs(torque))


def test_the_flow_lag_steps_like_its_closed_form() -> None:
    """A step of the steady flow at fixed speeds: the kernel's update q += α(q_ss − q),
    α = 1 − exp(−dt/τ), is the first-order response 1 − exp(−t/τ) at every step."""
    tau, dt = 0.02, 2e-4
    coupler = FluidCoupler(size_factor=1.0, impeller_inertia=1.0, turbine_inertia=1.0,
                           table=np.zeros(3), flow_time_constant=tau)
    alpha = coupler.control_row(dt, 0, 157.0)[dk.CP_ALPHA]
    target, flow = dk.steady_flow(1.0, 150.0, 0.0), 0.0
    for k in range(1, 501):
        flow += alpha * (target - flow)
        assert flow / target == pytest.approx(1.0 - math.exp(-k * dt / tau), abs=1e-12)


def test_after_a_sudden_stall_the_torque_lags_the_static_curve_and_relaxes_to_it(example: Project) -> None:
    tau = 0.05
    result = simulate(controlled(example, tau, None, interval=0.002), "jam-with-couplers")
    jam = result.between(100.0, 110.0)
    w_in, w_out = jam["head_motor_speed"] * RPM, jam["head_turbine_speed"] * RPM
    coupler = FluidCoupler.from_catalog(controlled(example, tau, None).head.coupler)
    static = np.array([dk.coupler_torque(coupler.table, coupler.size_factor, 1.0, a, b)
                       for a, b in zip(w_in, w_out, strict=True)])
    dynamic = jam["head_coupler_torque"]
    gap = np.abs(dynamic - static) / np.abs(static).max()
    # While the turbine slows the flow grows behind its steady value; relaxed, within 1 %.
    assert gap.max() > 0.02
    assert np.all(dynamic[gap > 0.02] < static[gap > 0.02])
    assert gap[-500:].max() < 0.01


def test_a_fill_controlled_coupler_drains_under_a_jam_and_holds_at_its_threshold(example: Project) -> None:
    control = FillControl(fill_rate_per_s=0.1, drain_rate_per_s=0.25, initial_fill=1.0, limit_pct=90.0,
                          hysteresis_pct=20.0, drain_delay_s=0.5, refill_delay_s=5.0)
    result = simulate(controlled(example, 0.01, control), "jam-with-couplers")
    before, after = result.between(95.0, 100.0), result.between(108.0, 110.0)
    assert before["head_coupler_fill"].min() == 1.0
    assert after["head_coupler_fill"].max() < 0.9
    rated = example.head.motor.rated_torque_Nm
    # Drained until the torque fell below 90 % of rated, then held: not below 70 % (no refill).
    assert 0.7 * rated < after["head_coupler_torque"].mean() <= 0.9 * rated


def test_the_coupler_balances_its_energy_over_a_jam(example: Project) -> None:
    """Motor-side work into the coupler (motor work less the motor's and impeller's kinetic
    energy gained) = turbine work + heat (torque × slip speed), integrated over the jam."""
    control = FillControl(fill_rate_per_s=0.1, drain_rate_per_s=0.25, initial_fill=1.0, limit_pct=90.0,
                          drain_delay_s=0.5)
    project = controlled(example, 0.01, control, interval=0.0005)
    result = simulate(project, "jam-with-couplers").between(99.0, 106.0)
    t = result.time
    w_m, w_t = result["head_motor_speed"] * RPM, result["head_turbine_speed"] * RPM
    tm, tc = result["head_motor_torque"], result["head_coupler_torque"]
    inertia = project.head.motor.rotor_inertia_kgm2 + project.head.coupler.impeller_inertia_kgm2
    motor_side = np.trapezoid(tm * w_m, t) - 0.5 * inertia * (w_m[-1] ** 2 - w_m[0] ** 2)
    turbine, heat = np.trapezoid(tc * w_t, t), np.trapezoid(tc * (w_m - w_t), t)
    assert heat > 0.5 * motor_side  # the jam turns most of the motor's work into heat
    assert turbine + heat == pytest.approx(motor_side, rel=0.005)


def test_the_one_dimensional_family_has_the_theory_ratios() -> None:
    """λ ∝ √(1 − i²)(1 − a·i), a = 1/4: ×1.59 from 4 % to 10 % slip (√(0.19/0.0784) times the
    angular-momentum factor), ×4.7 from 4 % slip to stall; λ(1) = 0; falling throughout."""
    lam = one_dimensional_lambda(np.array([0.0, 0.9, 0.96, 1.0]), 1.0)
    assert lam[1] / lam[2] == pytest.approx(math.sqrt(0.19 / 0.0784) * 0.775 / 0.76, rel=1e-12)
    assert 1.5 < lam[1] / lam[2] < 1.7 and 4.0 < lam[0] / lam[2] < 5.0
    assert lam[3] == 0.0 and lam[0] == 1.0
    fine = one_dimensional_lambda(np.linspace(0.0, 1.0, 1001), 1.0)
    assert np.all(np.diff(fine) < 0.0)


def test_the_catalog_couplers_are_of_the_family_with_fills_in_proportion() -> None:
    """Every seeded coupler's full-fill curve is the one-dimensional family at one λ(0) (the
    scaled siblings share the curve of the 562DTPKWL2-800), a partial fill f is f × full."""
    import json

    from afc_studio import paths

    rows = json.loads((paths.database_dir() / "couplers.json").read_text(encoding="utf-8"))
    stalls = set()
    for row in rows:
        full = next(c for c in row["torque_curves"] if c["fill"] == 1.0)
        stall = full["torque_coefficient"][0]
        stalls.add(stall)
        family = one_dimensional_lambda(full["speed_ratio"], stall)
        assert full["torque_coefficient"] == pytest.approx(list(family), abs=1e-7), row["name"]
        for curve in row["torque_curves"]:
            assert curve["torque_coefficient"] == pytest.approx(
                [curve["fill"] * x for x in full["torque_coefficient"]], abs=1e-7), row["name"]
    assert len(stalls) == 1
