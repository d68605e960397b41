"""The compiled hot loop: fixed-step semi-implicit Euler over the whole power train.

Why this scheme (and not an adaptive ODE solver): the model is stiff only through a few
diagonal terms (motor slope, coupler slope, gearbox loss) and non-smooth through friction
and slack springs. A symplectic Euler step for the chain, with those diagonal terms
linearised implicitly and friction applied by velocity projection, is stable at the
chain's explicit limit, holds stuck volumes exactly without chattering, and keeps every
event on a step boundary. It runs the 140 s jam case some hundreds of times faster
than SciPy's LSODA. A dq motor's electrical transients are sub-stepped inside each step.

State: displacement x and velocity v of every control volume (index 0 = head sprocket,
n/2 = tail sprocket, as in the spec but 0-based), the motor speed of each drive that has
a coupler (a rigid drive's motor turns with its sprocket), the dq motors' flux linkages,
and the bulk carried by each volume when the load moves.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from afc_studio.engine.drive_kernels import (
    MOTOR_DQ,
    coupler_torque,
    dq_currents,
    dq_step,
    dq_torque,
    motor_torque,
    supply_voltage,
)

# Columns of the per-drive output block.
(OUT_MOTOR_SPEED, OUT_MOTOR_TORQUE, OUT_TURBINE_SPEED, OUT_COUPLER_TORQUE, OUT_FILL,
 OUT_CURRENT_RMS, OUT_CURRENT_A, OUT_ELECTRIC_POWER, OUT_POWER_FACTOR) = range(9)
DRIVE_OUTPUTS = 9

# Rows of the per-volume bulk coefficients (moving load).
(B_CARRY, B_BASE_MASS, B_FS, B_FC, B_FG, B_FV, B_FS_KG, B_FC_KG, B_FG_KG, B_FV_KG,
 B_FEED) = range(11)
BULK_ROWS = 11
# Entries of the loading parameters.
(L_MODE, L_RATE, L_START, L_POSITION, L_SPEED, L_DIRECTION, L_FACE, L_PITCH) = range(8)
LOADING_PARAMS = 8
LOAD_CONSTANT, LOAD_UNIFORM, LOAD_SHEARER = 0, 1, 2

STATUS_OK, STATUS_NONFINITE, STATUS_RUNAWAY = 0, 1, 2


@numba.njit(cache=True, nogil=True, error_model="numpy")
def spring_forces(
    x: np.ndarray, v: np.ndarray, k: np.ndarray, c: np.ndarray, rest: np.ndarray, out: np.ndarray
) -> None:
    """Tension-only Kelvin springs: out[j] joins j (ahead) and j+1 (behind), mod n; N."""
    n = x.shape[0]
    for j in range(n):
        b = j + 1 if j + 1 < n else 0
        stretch = x[j] - x[b] + rest[j]
        force = 0.0
        if stretch > 0.0:
            force = k[j] * stretch + c[j] * (v[j] - v[b])
            if force < 0.0:
                force = 0.0
        out[j] = force


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _schedule(t: float, times: np.ndarray, values: np.ndarray) -> float:
    """Piecewise-linear schedule; 1 when empty."""
    m = times.shape[0]
    if m == 0:
        return 1.0
    if t <= times[0]:
        return values[0]
    for q in range(1, m):
        if t < times[q]:
            a = (t - times[q - 1]) / (times[q] - times[q - 1])
            return values[q - 1] + a * (values[q] - values[q - 1])
    return values[m - 1]


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _project(
    v: float, external: float, dt_m: float, f_static: float, f_sliding: float,
    f_viscous: float, stick_band: float,
) -> tuple[float, bool]:
    """One volume's new velocity by velocity projection; returns (velocity, stuck).

    Compute the velocity without friction; if static friction can hold it within the step,
    the volume sticks exactly; else sliding friction slows it (and viscous drag, implicitly).
    Karnopp's band also sticks a creeping volume whose load is below the static limit.
    ``dt_m`` is the step over the volume's effective mass, s/kg.
    """
    free = v + dt_m * external
    if abs(free) <= dt_m * f_static or (abs(free) < stick_band and abs(external) <= f_static):
        return 0.0, True
    slow = abs(free) - dt_m * f_sliding
    if slow < 0.0:
        slow = 0.0
    return math.copysign(slow, free) / (1.0 + dt_m * f_viscous), False


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _feed(t: float, loading: np.ndarray, surges: np.ndarray, coef: np.ndarray,
          half: int, out: np.ndarray) -> None:
    """Bulk fed onto each volume at time t, kg/s (uniform feed or the shearer's cut)."""
    out[:] = 0.0
    mode = int(loading[L_MODE])
    if mode == LOAD_CONSTANT or t < loading[L_START]:
        return
    rate = loading[L_RATE]
    for q in range(surges.shape[0]):
        if surges[q, 0] <= t < surges[q, 1]:
            rate *= surges[q, 2]
    if mode == LOAD_UNIFORM:
        for i in range(half + 1):
            out[i] = rate * coef[B_FEED, i]
        return
    # The shearer runs to and fro along the face: unfold its path onto [0, 2L).
    face = loading[L_FACE]
    travel = loading[L_SPEED] * (t - loading[L_START])
    start = loading[L_POSITION] if loading[L_DIRECTION] > 0 else 2.0 * face - loading[L_POSITION]
    w = (start + travel) % (2.0 * face)
    position = w if w <= face else 2.0 * face - w
    out[min(int(position / loading[L_PITCH] + 0.5), half)] = rate


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _carry_bulk(v, bulk, coef, feed, dt, totals, mass, dt_over_m, f_static, f_sliding,
                f_gravity, f_viscous):
    """Upwind transport of the bulk on the loaded run (volumes 0 … n/2), feed in,
    discharge out at the head; then mass and friction follow the carried bulk.

    totals[0] accumulates the fed mass, totals[1] the discharged mass (kg).
    """
    half = v.shape[0] // 2
    moved = np.zeros(half + 1)
    for i in range(half + 1):
        if bulk[i] > 0.0 and v[i] != 0.0:
            moved[i] = min(bulk[i], bulk[i] / coef[B_CARRY, i] * abs(v[i]) * dt)
    for i in range(half + 1):
        if moved[i] == 0.0:
            continue
        if v[i] > 0.0:  # toward the head; the head volume discharges
            if i == 0:
                totals[1] += moved[i]
            else:
                bulk[i - 1] += moved[i]
            bulk[i] -= moved[i]
        elif i < half:  # chain running backwards carries bulk toward the tail, which keeps it
            bulk[i + 1] += moved[i]
            bulk[i] -= moved[i]
    for i in range(half + 1):
        bulk[i] += feed[i] * dt
        totals[0] += feed[i] * dt
        b = bulk[i]
        mass[i] = coef[B_BASE_MASS, i] + b
        dt_over_m[i] = dt / mass[i]
        f_static[i] = coef[B_FS, i] + coef[B_FS_KG, i] * b
        f_sliding[i] = coef[B_FC, i] + coef[B_FC_KG, i] * b
        f_gravity[i] = coef[B_FG, i] + coef[B_FG_KG, i] * b
        f_viscous[i] = coef[B_FV, i] + coef[B_FV_KG, i] * b


@numba.njit(cache=True, nogil=True, error_model="numpy")
def advance(
    x, v, wm, locked, force, psi, bulk, totals,  # state, modified in place
    mass, k, c, rest, f_static, f_sliding, f_viscous, f_gravity, stick_band,
    drive_elem, motor_p, motor_inertia, coupler_table, coupler_size, coupled,
    ratio, radius, loss_damping, start_step, trip_step,
    fill_t, fill_v, supply_t, supply_v, jam_elem, jam_step, jam_force,
    bulk_coef, loading, surges,
    dt, substeps, stride, k_begin, k_end, record_end,
    out_t, out_drive, out_v, out_f, out_bulk, out_discharge, out_begin,
):
    """Advance from step k_begin to k_end, recording every ``stride`` steps.

    With a moving load, ``mass`` and the friction and gravity arrays are refreshed in place
    every step, so the caller passes its own copies. Returns (status, step): status 0 when
    all went well, else the step where the state stopped being finite or a speed ran away.
    Rows are written from ``out_begin``.
    """
    n = x.shape[0]
    half = n // 2
    moving = int(loading[L_MODE]) != LOAD_CONSTANT
    row = out_begin
    dt_over_m = dt / mass
    special_v = np.zeros(2)
    drive_force = np.zeros(2)
    drive_slope = np.zeros(2)
    motor_rate = np.zeros(2)
    feed = np.zeros(n)
    h_sub = dt / substeps
    for step in range(k_begin, k_end + 1):
        if step == k_end and not record_end:
            break
        t = step * dt
        spring_forces(x, v, k, c, rest, force)
        fill = _schedule(t, fill_t, fill_v)
        level = _schedule(t, supply_t, supply_v)
        record = step % stride == 0
        for d in range(2):
            e = drive_elem[d]
            p = motor_p[d]
            g = ratio[d] / radius[d]  # gearbox input rad/s per m/s of chain
            powered = start_step[d] <= step < trip_step[d]
            h = 1e-4 * p[1]
            table = coupler_table[d]
            size = coupler_size[d]
            w = wm[d] if coupled else g * v[e]
            wt = g * v[e] if coupled else w
            if int(p[0]) == MOTOR_DQ:
                # Electrical sub-steps at a fixed turbine (or rigid shaft) speed; the chain
                # sees the mean transmitted torque of the step.
                tm = dq_torque(p, psi[d, 0], psi[d, 1])
                tf = coupler_torque(table, size, fill, w, wt) if coupled else tm
                tm_sum = 0.0
                tf_sum = 0.0
                for q in range(substeps):
                    ts = t + q * h_sub
                    tm_q = dq_torque(p, psi[d, 0], psi[d, 1])
                    tf_q = coupler_torque(table, size, fill, w, wt) if coupled else tm_q
                    dq_step(p, psi[d], w, ts, h_sub, powered, level)
                    if coupled:
                        w += h_sub * (tm_q - tf_q) / motor_inertia[d]
                    tm_sum += tm_q
                    tf_sum += tf_q
                transmitted = tf_sum / substeps
                if coupled:
                    motor_rate[d] = (w - wm[d]) / dt
                    slope = (coupler_torque(table, size, fill, w, wt + h)
                             - coupler_torque(table, size, fill, w, wt - h)) / (2.0 * h)
                else:
                    slope = 0.0  # the electrical lag makes an instantaneous slope meaningless
                drive_force[d] = g * (transmitted - loss_damping[d] * wt)
                drive_slope[d] = g * g * (slope - loss_damping[d])
                if record:
                    i_s, _ = dq_currents(p, psi[d, 0], psi[d, 1])
                    u_s = supply_voltage(p, t + dt, level) if powered else 0.0j
                    s_apparent = 1.5 * abs(u_s) * abs(i_s)
                    p_el = 1.5 * (u_s * i_s.conjugate()).real
                    out_drive[row, d, 5] = abs(i_s) / math.sqrt(2.0)
                    out_drive[row, d, 6] = i_s.real
                    out_drive[row, d, 7] = p_el
                    out_drive[row, d, 8] = p_el / s_apparent if s_apparent > 0.0 else 0.0
                w = wm[d] if coupled else g * v[e]  # report the state at the step's start
            elif coupled:
                tm = motor_torque(p, w) if powered else 0.0
                tf = coupler_torque(table, size, fill, w, wt)
                # Motor speed, implicit in its own slope (the motor's time constant is ms).
                tmp = motor_torque(p, w + h) if powered else 0.0
                tmm = motor_torque(p, w - h) if powered else 0.0
                tfp = coupler_torque(table, size, fill, w + h, wt)
                tfm = coupler_torque(table, size, fill, w - h, wt)
                rate = (tm - tf) / motor_inertia[d]
                slope = ((tmp - tfp) - (tmm - tfm)) / (2.0 * h * motor_inertia[d])
                motor_rate[d] = rate / (1.0 - dt * min(slope, 0.0))
                # Sprocket side: the coupler's and the gearbox loss's slope in chain speed.
                tfo_p = coupler_torque(table, size, fill, w, wt + h)
                tfo_m = coupler_torque(table, size, fill, w, wt - h)
                drive_force[d] = g * (tf - loss_damping[d] * wt)
                drive_slope[d] = g * g * ((tfo_p - tfo_m) / (2.0 * h) - loss_damping[d])
            else:
                tm = motor_torque(p, w) if powered else 0.0
                tf = tm
                tmp = motor_torque(p, w + h) if powered else 0.0
                tmm = motor_torque(p, w - h) if powered else 0.0
                drive_force[d] = g * (tm - loss_damping[d] * w)
                drive_slope[d] = g * g * ((tmp - tmm) / (2.0 * h) - loss_damping[d])
            if record:
                out_drive[row, d, 0] = w
                out_drive[row, d, 1] = tm
                out_drive[row, d, 2] = wt
                out_drive[row, d, 3] = tf
                out_drive[row, d, 4] = fill
        if record:
            out_t[row] = t
            for i in range(n):
                out_v[row, i] = v[i]
                out_f[row, i] = force[i]
                carry = bulk_coef[B_CARRY, i]
                out_bulk[row, i] = bulk[i] / carry if carry > 0.0 else 0.0
                if not (np.isfinite(v[i]) and np.isfinite(force[i])):
                    return STATUS_NONFINITE, step
            out_discharge[row] = max(v[0], 0.0) * bulk[0] / bulk_coef[B_CARRY, 0]
            row += 1
        if step == k_end:
            break
        if moving:
            _feed(t, loading, surges, bulk_coef, half, feed)
        # Volumes with a drive or an obstacle first, from the old state; then all others.
        # Fed bulk arrives at rest, so the chain must accelerate it: a drag of feed·v.
        for d in range(2):
            e = drive_elem[d]
            external = (force[e - 1 if e > 0 else n - 1] - force[e] + f_gravity[e] + drive_force[d]
                        - feed[e] * v[e])
            dt_m = dt / (mass[e] - dt * min(drive_slope[d], 0.0))
            special_v[d], _ = _project(
                v[e], external, dt_m, f_static[e], f_sliding[e], f_viscous[e], stick_band
            )
        jam_on = jam_elem >= 0 and step >= jam_step
        if jam_on:
            e = jam_elem
            external = force[e - 1 if e > 0 else n - 1] - force[e] + f_gravity[e] - feed[e] * v[e]
            m_eff = mass[e]
            for d in range(2):
                if drive_elem[d] == e:
                    external += drive_force[d]
                    m_eff -= dt * min(drive_slope[d], 0.0)
            jam_v = 0.0
            if not locked[e]:
                # The obstacle brakes with a large force, then holds without limit.
                jam_v, stuck = _project(
                    v[e], external, dt / m_eff, jam_force, jam_force, f_viscous[e], stick_band
                )
                if stuck:
                    locked[e] = 1
        for i in range(n):
            external = force[i - 1 if i > 0 else n - 1] - force[i] + f_gravity[i] - feed[i] * v[i]
            v[i], _ = _project(
                v[i], external, dt_over_m[i], f_static[i], f_sliding[i], f_viscous[i], stick_band
            )
        for d in range(2):
            v[drive_elem[d]] = special_v[d]
        if jam_on:
            v[jam_elem] = jam_v
        for i in range(n):
            x[i] += dt * v[i]
        if moving:
            _carry_bulk(v, bulk, bulk_coef, feed, dt, totals, mass, dt_over_m, f_static,
                        f_sliding, f_gravity, f_viscous)
        if coupled:
            for d in range(2):
                wm[d] += dt * motor_rate[d]
                if not np.isfinite(wm[d]) or abs(wm[d]) > 4.0 * motor_p[d][1]:
                    return STATUS_RUNAWAY, step
    return STATUS_OK, k_end
