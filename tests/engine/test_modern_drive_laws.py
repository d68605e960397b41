"""The modern drives' laws on their own: ramp, current lag, PI, clutch, polygon effect."""

from __future__ import annotations

import math

import numpy as np
import pytest

from afc_studio.engine.modern_drives import (
    clutch_torque,
    first_order,
    pi_control,
    polygon_force,
    polygon_radius,
    ramp_fraction,
)


@pytest.mark.parametrize("s_curve", [False, True])
def test_ramp_runs_from_zero_to_one_without_overshoot(s_curve: bool) -> None:
    t = np.linspace(-1.0, 12.0, 1301)
    u = np.array([ramp_fraction(x, 10.0, s_curve) for x in t])
    assert u[0] == 0.0 and u[-1] == 1.0
    assert np.all(np.diff(u) >= 0.0)
    slope_start = ramp_fraction(0.1, 10.0, s_curve) / 0.1
    assert slope_start == pytest.approx(0.003 if s_curve else 0.1, rel=0.05)


def test_first_order_lag_is_exact_for_a_constant_target() -> None:
    value = 0.0
    for _ in range(100):
        value = first_order(value, 2.0, 1e-3, 0.05)
    assert value == pytest.approx(2.0 * (1.0 - math.exp(-0.1 / 0.05)), rel=1e-12)


def test_pi_output_and_integral_stay_within_the_limit() -> None:
    integral = 0.0
    for _ in range(10_000):
        out, integral = pi_control(5.0, integral, 10.0, 0.1, 30.0, 1e-3)
        assert abs(out) <= 30.0 and abs(integral) <= 30.0
    # Saturated for long, it answers a reversed error at once (no wound-up integral).
    out, _ = pi_control(-5.0, integral, 10.0, 0.1, 30.0, 1e-3)
    assert out == pytest.approx(-20.0)


def test_open_clutch_transmits_nothing_and_a_slipping_one_its_capacity() -> None:
    assert clutch_torque(1e4, 0.0, 150.0, 0.0, 0.15) == (0.0, 0.0)
    torque, slope = clutch_torque(1e4, 0.5, 150.0, 10.0, 0.15)
    assert torque == 5e3 and slope == 0.0
    torque, slope = clutch_torque(1e4, 0.5, 10.0, 150.0, 0.15)
    assert torque == -5e3
    # Within its band the clutch holds: the torque's slope in output speed matches a difference.
    t0, s0 = clutch_torque(1e4, 1.0, 150.0, 150.0 - 0.02, 0.15)
    t1, _ = clutch_torque(1e4, 1.0, 150.0, 150.0 - 0.02 + 1e-6, 0.15)
    assert 0.0 < t0 < 1e4 and (t1 - t0) / 1e-6 == pytest.approx(s0, rel=1e-4)


@pytest.mark.parametrize("teeth", [5, 6, 7])
def test_chordal_radius_gives_the_closed_form_speed_ripple(teeth: int) -> None:
    """A wheel of z pockets carries 2z links per turn: the chain leaves it from a 2z-gon,
    2z pulses per turn, each of 1 − cos(π/2z), and a mean of r·sin(π/2z)/(π/2z)."""
    angles = np.linspace(0.0, 2.0 * math.pi, 200_001)
    rho = np.array([polygon_radius(a, 0.257, teeth)[0] for a in angles])
    speed = 3.0 * rho  # v = ω·ρ at ω = 3 rad/s
    ripple = (speed.max() - speed.min()) / speed.max()
    half = math.pi / (2 * teeth)
    assert ripple == pytest.approx(1.0 - math.cos(half), rel=1e-4)
    assert rho.min() == pytest.approx(0.257 * math.cos(half), rel=1e-9)
    assert rho.mean() == pytest.approx(0.257 * math.sin(half) / half, rel=1e-5)
    # A link seats at each minimum of ρ: inside (0, 2π) at kπ/z, k = 1 … 2z − 1.
    seats = np.flatnonzero((rho[1:-1] < rho[:-2]) & (rho[1:-1] <= rho[2:])) + 1
    assert angles[seats] == pytest.approx(np.arange(1, 2 * teeth) * math.pi / teeth, abs=1e-4)
    # dρ/dθ is the derivative of ρ (away from the tooth change).
    a, h = 0.2, 1e-7
    slope = polygon_radius(a, 0.257, teeth)[1]
    diff = (polygon_radius(a + h, 0.257, teeth)[0] - polygon_radius(a - h, 0.257, teeth)[0]) / (2 * h)
    assert slope == pytest.approx(diff, rel=1e-5)


def test_polygon_force_keeps_the_kinetic_energy_of_chain_and_sprocket() -> None:
    # A free sprocket (J = m·r²) with a chain mass on it: no external force, so
    # ½·m_c·v² + ½·J·ω² stays, while v pulses with the chordal radius.
    m_c, m_rot, r, z = 500.0, 2e4, 0.257, 6
    v, theta, dt = 1.5, 0.0, 2e-6
    rho, _ = polygon_radius(theta, r, z)
    energy0 = 0.5 * m_c * v * v + 0.5 * m_rot * r * r * (v / rho) ** 2
    speeds = []
    for _ in range(400_000):
        rho, slope = polygon_radius(theta, r, z)
        m, force = polygon_force(m_rot, r, rho, slope, v)
        v += dt * force / (m_c + m)
        theta += dt * v / rho
        speeds.append(v)
    rho, _ = polygon_radius(theta, r, z)
    energy = 0.5 * m_c * v * v + 0.5 * m_rot * r * r * (v / rho) ** 2
    assert theta > 2.0 * 2.0 * math.pi / z, "the test spans two tooth pitches"
    assert energy == pytest.approx(energy0, rel=1e-4)
    assert (max(speeds) - min(speeds)) / max(speeds) > 0.9 * (1.0 - math.cos(math.pi / (2 * z)))
