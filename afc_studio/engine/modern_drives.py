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
- Polygon effect: a wheel of z pockets carries 2z links per turn, so the chain leaves it at
  the chordal radius of a 2z-gon, ρ(θ) = r·cos φ, φ = (θ mod π/z) − π/2z, between
  r·cos(π/2z) and r over each link pitch π/z.
"""

from __future__ import annotations

import math

import numba

from afc_studio.engine.drive_kernels import M_SYNC_SPEED, motor_torque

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

    A round-link chain wheel of z pockets carries 2z links per turn (the horizontal links in
    the pockets, the vertical ones between them), so the chain leaves it from a 2z-gon: over
    each link pitch π/z the radius goes from r·cos(π/2z) as a link seats, up to r at mid-pitch
    and back as the next one seats."""
    pitch = math.pi / teeth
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


# Entries of a drive's row of the kernel's control table (Drives.control), SI.
(K_KIND, K_MASTER, K_MODE, K_SHARE, K_LIMIT, K_SPEED_SET, K_RAMP, K_S_CURVE, K_LAG, K_GAIN,
 K_INTEGRAL_TIME, K_DROOP, K_RATED_TORQUE, K_CAPACITY, K_ENGAGE, K_RATED_CHAIN_SPEED,
 K_BAND) = range(17)
CONTROL_PARAMS = 17
DRIVE_DOL, DRIVE_VFD, DRIVE_CST = 0, 1, 2
DRIVE_KINDS = {"dol": DRIVE_DOL, "vfd": DRIVE_VFD, "cst": DRIVE_CST}
MODE_TORQUE, MODE_DROOP = 0, 1  # a converter follower's control
MODE_RAMP, MODE_SPEED = 0, 1  # a CST's pressure control
# Entries of a drive's row of the kernel's control state (State.control).
C_TORQUE, C_INTEGRAL, C_PRESSURE = range(3)
CONTROL_STATES = 3
# Entries of an end's row of the sprocket table (Chain.sprockets).
SP_TEETH, SP_RADIUS, SP_ROTATING_MASS = range(3)
SPROCKET_PARAMS = 3


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _master_on(params, control, d: int, step: int) -> int:  # type: ignore[no-untyped-def]
    """Drive d's master when it runs (switched on, not tripped), else −1: a follower whose
    master is off controls its own speed."""
    master = int(control[d, K_MASTER])
    if master < 0:
        return master
    return master if params.start_step[master] <= step < params.trip_step[master] else -1


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def vfd_step(params, control, now, following, d: int, w: float,  # type: ignore[no-untyped-def]
             step: int, dt: float) -> tuple[float, float]:
    """Converter drive d over one step from motor speed w (rad/s) at its start. ``params``
    are the kernel's drive parameters; ``control``, ``now`` and ``following`` its control
    table and control states now and after the step (arrays, not the tuples that hold them:
    taken out of a tuple inside the step, each would cost ~0.1 µs, measured).

    Returns (motor torque N·m at the step's start, speed set rad/s); the next torque and the
    controller's integral go to ``following``."""
    start_step = params.start_step
    powered = start_step[d] <= step < params.trip_step[d]
    torque = now[d, C_TORQUE]
    integral = now[d, C_INTEGRAL]
    limit = control[d, K_LIMIT]
    master = _master_on(params, control, d, step)
    # The speed set ramps from the drive's switch-on; a torque follower's from its master's.
    follows = master >= 0 and int(control[d, K_MODE]) == MODE_TORQUE
    started = start_step[master] if follows else start_step[d]
    reference = control[d, K_SPEED_SET] * ramp_fraction(
        (step - started) * dt, control[d, K_RAMP], control[d, K_S_CURVE] > 0.0
    )
    if not powered:
        command, integral, reference = 0.0, 0.0, 0.0
    elif follows:
        # The master's torque at the step's start (its new value is only in control_next),
        # and a proportional speed term: it damps the follower's sprocket, which the chain
        # alone leaves to swing, and adds nothing on average (the master holds the set speed).
        command = (control[d, K_SHARE] * now[master, C_TORQUE]
                   + control[d, K_GAIN] * (reference - w))
        command = min(max(command, -limit), limit)
    else:
        command, integral = vfd_command(w, reference, integral, control[d, K_GAIN],
                                        control[d, K_INTEGRAL_TIME], limit,
                                        control[d, K_DROOP],
                                        control[d, K_RATED_TORQUE], torque, dt)
    following[d, C_TORQUE] = first_order(torque, command, dt, control[d, K_LAG])
    following[d, C_INTEGRAL] = integral
    return torque, reference


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _cst_pressure_command(params, control, now, d: int, step: int,  # type: ignore[no-untyped-def]
                          clutch: float, v: float, dt: float) -> tuple[float, float]:
    """CST drive d's pressure command (0 … 1) and its loop's new integral, for clutch torque
    ``clutch`` (N·m) and chain speed v (m/s) at its sprocket (arrays as :func:`vfd_step`'s)."""
    start = params.start_step[d]
    engaged = (step - start) * dt - control[d, K_ENGAGE]
    integral = now[d, C_INTEGRAL]
    if not start <= step < params.trip_step[d] or engaged < 0.0:
        return 0.0, 0.0
    master = _master_on(params, control, d, step)
    if master >= 0:
        error = (control[d, K_SHARE] * now[master, C_TORQUE] - clutch) \
            / control[d, K_CAPACITY]
    elif engaged >= control[d, K_RAMP]:
        return 1.0, integral  # the start is over: full pressure, the clutch locks
    elif int(control[d, K_MODE]) == MODE_SPEED:
        rated = control[d, K_RATED_CHAIN_SPEED]
        error = (rated * ramp_fraction(engaged, control[d, K_RAMP], True) - v) / rated
    else:
        return engaged / control[d, K_RAMP], integral
    command, integral = pi_control(error, integral, control[d, K_GAIN],
                                   control[d, K_INTEGRAL_TIME], 1.0, dt)
    return max(command, 0.0), integral


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def cst_step(params, control, motors, now, following, d: int,  # type: ignore[no-untyped-def]
             w: float, wt: float, v: float, step: int, dt: float) -> tuple[float, float, float, float]:
    """CST drive d over one step from motor speed w, gearbox speed wt (rad/s, the clutch's
    output referred to the motor shaft) and chain speed v (m/s) at its start; ``motors`` is
    the kernel's motor table, the other arrays as :func:`vfd_step`'s.

    Returns (motor torque N·m, clutch torque N·m, its slope in wt N·m·s, motor acceleration
    rad/s², implicit in the motor's and the clutch's slopes); the clutch torque, the next
    pressure and the loop's integral go to ``following``."""
    motor = motors[d]
    powered = params.start_step[d] <= step < params.trip_step[d]
    h = 1e-4 * motor[M_SYNC_SPEED]
    tm, motor_slope = 0.0, 0.0
    if powered:
        tm = motor_torque(motor, w)
        motor_slope = (motor_torque(motor, w + h) - motor_torque(motor, w - h)) / (2.0 * h)
    pressure = now[d, C_PRESSURE]
    clutch, slope = clutch_torque(control[d, K_CAPACITY], pressure, w, wt,
                                  control[d, K_BAND])
    inertia = params.motor_inertia[d]
    rate = (tm - clutch) / inertia
    rate_slope = (motor_slope + slope) / inertia  # the clutch's slope in w is −slope
    command, integral = _cst_pressure_command(params, control, now, d, step, clutch, v, dt)
    following[d, C_PRESSURE] = first_order(pressure, command, dt, control[d, K_LAG])
    following[d, C_INTEGRAL] = integral
    following[d, C_TORQUE] = clutch
    return tm, clutch, slope, rate / (1.0 - dt * min(rate_slope, 0.0))
