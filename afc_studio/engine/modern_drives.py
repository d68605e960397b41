"""Compiled laws of the modern drives (docs/model.md, "Drive types") and the polygon effect.

Every law takes and returns numbers only (no arrays), so the kernel calls them per drive and
step without reference counting. Speeds are rad/s, torques N·m, times s; a pressure is a
share of the clutch's highest pressure, 0 … 1.

- Frequency converter, field-oriented: the motor torque follows its command with the current
  loop's first-order lag; the command is the speed controller's (PI, master and droop
  follower) or the master's torque × share (torque follower), within the converter's limit.
- CST: the wet multi-disc clutch is a slip element between the motor side and the gearbox
  output; it transmits T = C·p·tanh(slip/band), C = μ·faces·r_mean·p_max·A, so nothing when
  open, the pressure's capacity while it slips, and what the load asks (|T| < C·p) once the
  slip has closed to the band (locked).
- Polygon effect: the chain leaves the sprocket at the chordal radius ρ(θ) = r·cos φ,
  φ = (θ mod 2π/z) − π/z, between r·cos(π/z) and r over each tooth pitch.
"""

from __future__ import annotations

import math

import numba

# Locked clutch: its slip band, a share of synchronous speed (0.1 %: at half its capacity a
# locked clutch slips 0.05 % of the motor's speed).
CLUTCH_BAND = 1e-3


@numba.njit(cache=True, nogil=True, error_model="numpy")
def ramp_fraction(t: float, ramp_time: float, s_curve: bool) -> float:
    """Speed reference as a share of the set speed, t s after the start: a linear ramp over
    ``ramp_time`` s, or with ``s_curve`` the cubic 3u² − 2u³ (no jerk at its ends, the peak
    slope 1.5 times the linear one)."""
    if t <= 0.0:
        return 0.0
    u = t / ramp_time
    if u >= 1.0:
        return 1.0
    if s_curve:
        return u * u * (3.0 - 2.0 * u)
    return u


@numba.njit(cache=True, nogil=True, error_model="numpy")
def first_order(value: float, target: float, dt: float, time_constant: float) -> float:
    """``value`` after dt s of a first-order lag toward ``target`` (exact for a constant target)."""
    return target + (value - target) * math.exp(-dt / time_constant)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def pi_control(error: float, integral: float, gain: float, integral_time: float,
               limit: float, dt: float) -> tuple[float, float]:
    """A PI controller's output and its integral after dt s, both within ±limit.

    Output = gain·error + integral, clamped; the integral grows by gain·error·dt/T_i and is
    clamped to the same limit (anti-windup: a saturated controller recovers at once)."""
    out = gain * error + integral
    out = min(max(out, -limit), limit)
    integral += gain * error * dt / integral_time
    integral = min(max(integral, -limit), limit)
    return out, integral


@numba.njit(cache=True, nogil=True, error_model="numpy")
def vfd_command(speed: float, reference: float, integral: float, gain: float,
                integral_time: float, limit: float, droop: float, rated_torque: float,
                torque: float, dt: float) -> tuple[float, float]:
    """A speed-controlled converter's torque command (N·m) and its new integral.

    The speed set falls with the motor's torque by ``droop`` (share of the set at rated
    torque; 0 for a master) so that drives in speed control share the load."""
    target = reference * (1.0 - droop * torque / rated_torque)
    return pi_control(target - speed, integral, gain, integral_time, limit, dt)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def clutch_torque(capacity: float, pressure: float, w_motor: float, w_out: float,
                  band: float) -> tuple[float, float]:
    """Torque the CST clutch passes from motor side to output (N·m, both referred to the
    motor shaft) and its slope in the output speed (N·m·s, ≤ 0).

    ``capacity`` is the torque at full pressure, ``pressure`` 0 … 1, ``band`` rad/s the slip
    within which it counts as locked."""
    c = capacity * pressure
    if c <= 0.0:
        return 0.0, 0.0
    x = (w_motor - w_out) / band
    if abs(x) > 20.0:  # tanh(20) = 1 − 8e-18: slipping, the torque is the capacity
        return math.copysign(c, x), 0.0
    th = math.tanh(x)
    return c * th, -c * (1.0 - th * th) / band


@numba.njit(cache=True, nogil=True, error_model="numpy")
def polygon_radius(angle: float, radius: float, teeth: int) -> tuple[float, float]:
    """The sprocket's chordal radius ρ (m) at angle θ (rad) and its derivative dρ/dθ (m).

    θ = 0 is a tooth engaging: the link leaves at r·cos(π/z), rises to r at mid-pitch and
    falls back as the next tooth engages."""
    pitch = 2.0 * math.pi / teeth
    phi = angle - pitch * math.floor(angle / pitch) - 0.5 * pitch
    return radius * math.cos(phi), -radius * math.sin(phi)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def polygon_force(rotating_mass: float, radius: float, rho: float, slope: float,
                  v: float) -> tuple[float, float]:
    """The rotating parts' mass at the chordal radius (kg) and the force (N) they exert on
    the chain as the radius changes, for the mass ``rotating_mass`` reflected at ``radius``.

    With J = m·r² turning at ω = v/ρ: (m_c + J/ρ²)·dv/dt = F + T/ρ + (J/ρ²)·v²·(dρ/dθ)/ρ²;
    at constant ω that is dv/dt = ω²·dρ/dθ, the chain following v = ω·ρ(θ)."""
    m = rotating_mass * (radius / rho) ** 2
    return m, m * v * v * slope / (rho * rho)
