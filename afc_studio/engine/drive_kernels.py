"""Compiled drive components: motor torque laws, the dq motor's electrical step, the coupler.

A motor is a row of floats whose first entry names its model, so the kernel can call
either model for either drive:

- simplified (18)–(27): [0, ω0, s_m, T_m, s_m1, T_m1, …]
- dq (14)–(17): [1, ω0, p, R_s, R_r, L_σs, L_σr, L_m, U_peak, ω_supply, k_skin, …]
  on stationary two-phase axes, amplitude-invariant, so T = 3/2·p·Im(ψ_s* i_s); the rotor
  resistance rises with slip as R_r·(1 + k_skin·|s|) (deep-bar skin effect).

Speeds are mechanical rad/s, torques N·m, fluxes V·s (peak), currents A (peak).
"""

from __future__ import annotations

import cmath
import math

import numba
import numpy as np

MOTOR_SIMPLIFIED, MOTOR_DQ = 0, 1
MOTOR_PARAMS = 12
# Entries of a motor's row: both models, then the simplified model's, then the dq model's.
M_MODEL, M_SYNC_SPEED = 0, 1
M_S_M, M_T_M, M_S_M1, M_T_M1 = 2, 3, 4, 5
(DQ_POLE_PAIRS, DQ_R_S, DQ_R_R, DQ_L_SIGMA_S, DQ_L_SIGMA_R, DQ_L_M, DQ_U_PEAK, DQ_W_SUPPLY,
 DQ_K_SKIN) = range(2, 11)
DQ_SUBSTEP_S = 2e-4  # electrical sub-step: 100 per period at 50 Hz


@numba.njit(cache=True, nogil=True, error_model="numpy")
def motor_torque(p: np.ndarray, speed: float) -> float:
    """Simplified model (18), (26): N·m at mechanical speed in rad/s."""
    w0 = p[M_SYNC_SPEED]
    # Beyond standstill (plugging) the torque stays at its locked-rotor value: the curve of
    # (26) ends at s = 1, and a deep-bar rotor keeps about that torque when driven backwards.
    s = min((w0 - speed) / w0, 1.0)
    if s == 0.0:
        return 0.0
    s_m, t_m, s_m1, t_m1 = p[M_S_M], p[M_T_M], p[M_S_M1], p[M_T_M1]
    if s > s_m:
        frac = (s - s_m) / (1.0 - s_m)
        t_c = t_m + (t_m1 - t_m) * frac
        s_c = s_m + (s_m1 - s_m) * frac
    else:
        t_c, s_c = t_m, s_m
    torque: float = 2.0 * t_c / (s_c / s + s / s_c)
    return torque


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _lambda(table: np.ndarray, i: float) -> float:
    last = table.shape[0] - 1
    pos = i * last
    j = int(pos)
    if j >= last:
        return float(table[last])
    frac = pos - j
    return float(table[j] + (table[j + 1] - table[j]) * frac)


@numba.njit(cache=True, nogil=True, error_model="numpy")
def coupler_torque(
    table: np.ndarray, size: float, fill: float, w_in: float, w_out: float
) -> float:
    """Torque from impeller to turbine in N·m, (30) with the impeller speed.

    When the turbine overruns the impeller the roles swap and the torque reverses;
    a turbine turning backwards sees the stall coefficient λ(0).
    """
    # Mirrored (not recursive), so that LLVM can inline it into the kernel.
    mirrored = w_in < 0.0 or (w_in == 0.0 and w_out < 0.0)
    if mirrored:
        w_in, w_out = -w_in, -w_out
    if w_out <= w_in:
        torque = 0.0 if w_in == 0.0 else fill * _lambda(table, max(w_out / w_in, 0.0)) * size * w_in * w_in
    else:
        torque = -fill * _lambda(table, max(w_in / w_out, 0.0)) * size * w_out * w_out
    return -torque if mirrored else torque


# A fill-controlled or dynamic coupler (docs/model.md): its row of Drives.coupler, columns CP_*,
# and its state, a row of Drives.coupler_state advanced in place, columns CS_*.
(CP_ON, CP_ALPHA, CP_FILL_RATE, CP_DRAIN_RATE, CP_INITIAL, CP_MIN_FILL, CP_HOLD_STEP,
 CP_START_SPEED, CP_SIGNAL, CP_HIGH, CP_LOW, CP_DRAIN_DELAY, CP_REFILL_DELAY) = range(13)
COUPLER_PARAMS = 13
SIGNAL_NONE, SIGNAL_TORQUE, SIGNAL_SLIP = 0, 1, 2
(CS_FILL, CS_FLOW, CS_OVER, CS_UNDER, CS_MODE, CS_STARTED) = range(6)
COUPLER_STATES = 6
FILL_HOLD, FILL_FILLING, FILL_DRAINING = 0, 1, 2


@numba.njit(cache=True, nogil=True, error_model="numpy")
def flow_frame(w_in: float, w_out: float) -> tuple[float, float, float]:
    """(speed of the faster wheel rad/s, speed ratio of the slower to it, direction ±1 of the
    torque from impeller to turbine): the roles of :func:`coupler_torque`."""
    mirrored = w_in < 0.0 or (w_in == 0.0 and w_out < 0.0)
    sign = -1.0 if mirrored else 1.0
    if mirrored:
        w_in, w_out = -w_in, -w_out
    if w_out <= w_in:
        return w_in, (max(w_out / w_in, 0.0) if w_in > 0.0 else 0.0), sign
    return w_out, max(w_in / w_out, 0.0), -sign


@numba.njit(cache=True, nogil=True, error_model="numpy")
def steady_flow(fill: float, w_in: float, w_out: float) -> float:
    """The circulating flow's steady value, rad/s: f·ω·√(1 − i²) with the faster wheel's ω,
    signed with the torque's direction (one-dimensional theory, docs/model.md)."""
    fast, i, sign = flow_frame(w_in, w_out)
    return sign * fill * fast * math.sqrt(max(1.0 - i * i, 0.0))


@numba.njit(cache=True, nogil=True, error_model="numpy")
def flow_torque(head: np.ndarray, size: float, w_in: float, w_out: float, flow: float) -> float:
    """Torque from impeller to turbine, N·m, carried by the circulating flow ``flow`` (rad/s):
    T = h(i)·ρ·D⁵·ω·q with h = λ/√(1 − i²) (the table ``head``), ω the faster wheel's speed.
    At the steady flow it is :func:`coupler_torque` exactly."""
    fast, i, _ = flow_frame(w_in, w_out)
    return _lambda(head, i) * size * fast * flow


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def flow_torque_slopes(head: np.ndarray, size: float, w_in: float, w_out: float,
                       flow: float) -> tuple[float, float, float]:
    """:func:`flow_torque` and its slopes in the impeller's and the turbine's speed at a fixed
    flow (N·m, N·m·s, N·m·s): in the driving range 0 ≤ ω_out < ω_in from one table lookup,
    T = h(i)·S·ω_in·q, dT/dω_in = S·q·(h − i·h'), dT/dω_out = S·q·h'; elsewhere (the turbine
    overrunning or reversed, standstill) by central differences."""
    if 0.0 <= w_out < w_in:
        i = w_out / w_in
        last = head.shape[0] - 1
        j = min(int(i * last), last - 1)
        slope = (head[j + 1] - head[j]) * last
        value = head[j] + slope * (i * last - j) / last
        sq = size * flow
        return value * sq * w_in, sq * (value - i * slope), sq * slope
    h = 1e-4 * max(abs(w_in), abs(w_out), 1.0)
    torque = flow_torque(head, size, w_in, w_out, flow)
    d_in = (flow_torque(head, size, w_in + h, w_out, flow)
            - flow_torque(head, size, w_in - h, w_out, flow)) / (2.0 * h)
    d_out = (flow_torque(head, size, w_in, w_out + h, flow)
             - flow_torque(head, size, w_in, w_out - h, flow)) / (2.0 * h)
    return torque, d_in, d_out


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def fill_control(rows: np.ndarray, states: np.ndarray, d: int, torque: float, rated: float,
                 w_in: float, w_out: float, powered: bool, step: int, dt: float) -> None:
    """One step of drive d's fill-controlled coupler's valves (row d of ``states``, CS_*, advanced
    in place) after a step that transmitted ``torque`` N·m (``rated`` N·m its motor's rated
    torque) at impeller and turbine speeds rad/s; row d of ``rows`` its settings CP_* (see
    FillControl). The tables come whole: a row taken out would cost reference counting."""
    if states[d, CS_STARTED] == 0.0:
        if not (powered and step >= rows[d, CP_HOLD_STEP] and w_in >= rows[d, CP_START_SPEED]):
            return
        states[d, CS_STARTED] = 1.0
        states[d, CS_MODE] = FILL_FILLING
    signal = int(rows[d, CP_SIGNAL])
    if signal != SIGNAL_NONE:
        if signal == SIGNAL_TORQUE:
            measured = abs(torque) / rated
        else:
            measured = 1.0 - w_out / w_in if w_in > 0.0 else 1.0
        states[d, CS_OVER] = states[d, CS_OVER] + dt if measured > rows[d, CP_HIGH] else 0.0
        states[d, CS_UNDER] = states[d, CS_UNDER] + dt if measured < rows[d, CP_LOW] else 0.0
        mode = states[d, CS_MODE]
        if states[d, CS_OVER] >= rows[d, CP_DRAIN_DELAY] and measured > rows[d, CP_HIGH]:
            mode = FILL_DRAINING
        elif mode == FILL_DRAINING:  # back below the threshold: hold what is left
            mode = FILL_HOLD
        cleared = states[d, CS_UNDER] >= rows[d, CP_REFILL_DELAY] and measured < rows[d, CP_LOW]
        if mode == FILL_HOLD and cleared:
            mode = FILL_FILLING
        states[d, CS_MODE] = mode
    if states[d, CS_MODE] == FILL_FILLING:
        states[d, CS_FILL] = min(states[d, CS_FILL] + dt * rows[d, CP_FILL_RATE], 1.0)
    elif states[d, CS_MODE] == FILL_DRAINING:
        states[d, CS_FILL] = max(states[d, CS_FILL] - dt * rows[d, CP_DRAIN_RATE], rows[d, CP_MIN_FILL])


@numba.njit(cache=True, nogil=True, error_model="numpy")
def gearbox_output(
    load_loss: float, no_load_damping: float, band: float, torque: float, slope: float, speed: float
) -> tuple[float, float]:
    """What the gearbox passes on, referred to its input: (torque N·m, its slope in input
    speed N·m·s) for input torque (N·m), that torque's slope in speed and the speed (rad/s).

    The load-dependent loss ``load_loss·|T|`` opposes the motion and fades out within
    ``band`` rad/s of standstill (there mesh friction is static, its direction undefined);
    the no-load loss is viscous, ``no_load_damping·ω``.
    """
    x = speed / band
    # tanh(20) = 1 − 8e-18: at running speeds the direction needs no tanh.
    if abs(x) > 20.0:
        direction, fade = math.copysign(1.0, x), 0.0
    else:
        direction = math.tanh(x)
        fade = (1.0 - direction * direction) / band
    loss = load_loss * abs(torque)
    out = torque - loss * direction - no_load_damping * speed
    out_slope = slope * (1.0 - load_loss * math.copysign(1.0, torque) * direction) - loss * fade
    return out, out_slope - no_load_damping


@numba.njit(cache=True, nogil=True, error_model="numpy")
def dq_currents(p: np.ndarray, psi_s: complex, psi_r: complex) -> tuple[complex, complex]:
    """Stator and rotor current space vectors (A) from the flux linkages (V·s)."""
    l_m = p[DQ_L_M]
    l_s, l_r = p[DQ_L_SIGMA_S] + l_m, p[DQ_L_SIGMA_R] + l_m
    det = l_s * l_r - l_m * l_m
    return (l_r * psi_s - l_m * psi_r) / det, (l_s * psi_r - l_m * psi_s) / det


@numba.njit(cache=True, nogil=True, error_model="numpy")
def dq_torque(p: np.ndarray, psi_s: complex, psi_r: complex) -> float:
    i_s, _ = dq_currents(p, psi_s, psi_r)
    torque: float = 1.5 * p[DQ_POLE_PAIRS] * (psi_s.conjugate() * i_s).imag
    return torque


@numba.njit(cache=True, nogil=True, error_model="numpy")
def supply_voltage(p: np.ndarray, t: float, level: float) -> complex:
    """u_s = √2·U_ph·e^{jωt}, scaled by the supply level (1 = rated, less in a dip)."""
    u: complex = level * p[DQ_U_PEAK] * cmath.exp(1j * p[DQ_W_SUPPLY] * t)
    return u


@numba.njit(cache=True, nogil=True, error_model="numpy")
def rotor_resistance(p: np.ndarray, speed: float) -> float:
    """Rotor resistance in Ω at mechanical speed (rad/s). The skin effect grows with the
    rotor's frequency |s|·f, also beyond standstill when the chain drives the motor back."""
    w0 = p[M_SYNC_SPEED]
    r_r: float = p[DQ_R_R] * (1.0 + p[DQ_K_SKIN] * abs((w0 - speed) / w0))
    return r_r


@numba.njit(cache=True, nogil=True, error_model="numpy")
def dq_step(p: np.ndarray, psi: np.ndarray, speed: float, t: float, h: float,
            powered: bool, level: float) -> None:
    """Advance the fluxes ``psi`` = [ψ_s, ψ_r] by h seconds at a fixed rotor speed.

    Powered, the linear flux equations are stepped by Crank–Nicolson (A-stable, no damping
    of the supply's oscillation); off the supply the stator carries no current and the
    rotor flux decays exactly, ψ_r·exp((−R_r/L_r + jω_r)h), with ψ_s = (L_m/L_r)·ψ_r.
    """
    r_s, l_m = p[DQ_R_S], p[DQ_L_M]
    r_r = rotor_resistance(p, speed)
    l_s, l_r = p[DQ_L_SIGMA_S] + l_m, p[DQ_L_SIGMA_R] + l_m
    w_r = p[DQ_POLE_PAIRS] * speed
    if not powered:
        psi[1] = psi[1] * cmath.exp((-r_r / l_r + 1j * w_r) * h)
        psi[0] = l_m / l_r * psi[1]
        return
    det = l_s * l_r - l_m * l_m
    a11, a12 = -r_s * l_r / det, r_s * l_m / det
    a21, a22 = r_r * l_m / det, -r_r * l_s / det + 1j * w_r
    k = 0.5 * h
    u = k * (supply_voltage(p, t, level) + supply_voltage(p, t + h, level))
    b0 = psi[0] + k * (a11 * psi[0] + a12 * psi[1]) + u
    b1 = psi[1] + k * (a21 * psi[0] + a22 * psi[1])
    m11, m12, m21, m22 = 1.0 - k * a11, -k * a12, -k * a21, 1.0 - k * a22
    inv = 1.0 / (m11 * m22 - m12 * m21)
    psi[0] = (m22 * b0 - m12 * b1) * inv
    psi[1] = (m11 * b1 - m21 * b0) * inv


def dq_steady_state(
    p: np.ndarray, speed: float | np.ndarray, level: float = 1.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The dq model's equivalent circuit at steady mechanical speed(s) in rad/s:
    (torque N·m, power factor, stator current A RMS)."""
    w_supply = p[DQ_W_SUPPLY]
    r_s, x_s = p[DQ_R_S], p[DQ_L_SIGMA_S] * w_supply
    x_r, x_m = p[DQ_L_SIGMA_R] * w_supply, p[DQ_L_M] * w_supply
    w_sync = w_supply / p[DQ_POLE_PAIRS]
    slip = (w_sync - np.asarray(speed, dtype=float)) / w_sync
    r_r = p[DQ_R_R] * (1.0 + p[DQ_K_SKIN] * np.abs(slip))
    u_rms = level * p[DQ_U_PEAK] / math.sqrt(2.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        z_r = r_r / slip + 1j * x_r
        z = r_s + 1j * x_s + (1j * x_m * z_r) / (1j * x_m + z_r)
        i_s = u_rms / z
        i_r = i_s * (1j * x_m) / (1j * x_m + z_r)
        torque = 3.0 * np.abs(i_r) ** 2 * r_r / (slip * w_sync)
    torque = np.where(slip == 0.0, 0.0, torque)
    return torque, np.cos(np.angle(z)), np.abs(i_s)


def dq_steady_torque(p: np.ndarray, speed: float | np.ndarray, level: float = 1.0) -> np.ndarray:
    """Steady-state torque of the dq model's equivalent circuit at mechanical speed (N·m)."""
    return dq_steady_state(p, speed, level)[0]
