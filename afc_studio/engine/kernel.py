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

Converter and CST drives (:mod:`afc_studio.engine.modern_drives`) add a control state per
drive (State.control: torque, controller integral, clutch pressure), written for the next step
into Work.control_next so that a follower reads its master's torque from the step's start; a
CST's motor speed is in wm like a coupled motor's. A sprocket with the polygon effect turns an
angle (State.angle) that sets its chordal radius. ``DriveParams.modern`` is False for dol drives
on round sprockets: then none of that code runs and the results stay bit for bit (measured
against the kernel before: 0.97–1.09 of its CPU time at n = 20, within the machine's noise).
Tension management rides on the chain (docs/model.md): :class:`Tail`, a tail frame on a
hydraulic cylinder whose extension lengthens the two springs at the tail sprocket
(:func:`_tail_step`, skipped when it is locked: then nothing changes), and :class:`Twin`, two
strands coupled at the flights (:func:`twin_forces` sums their tensions into the springs'
forces, :func:`_twin_step` moves their relative displacement; off for one strand). Both sit in
:class:`Chain` and keep their own state there.

The arguments come grouped in named tuples: :class:`State` is advanced in place,
:class:`Chain`, :class:`Drives` and :class:`Events` describe the model, :class:`Output`
receives the samples, :class:`Work` holds the kernel's own per-step numbers; tables carry
named rows and columns (V_*, OUT_*, B_*, L_*). Each step runs every drive from the state at
its start (:func:`_drive_step`, or :func:`_dq_drive` for a dq motor), then the chain
(:func:`_chain_step`) on the drive forces.

Why the arrays are handled as they are: in compiled code every array bound to a name of its
own (a function's array argument, an array taken out of a tuple or sliced into a local)
costs two atomic reference-count updates, unless numba's reference-count pruning removes
them, and it removes them only where no other release lies between. At n = 20 a step
takes ~0.35 µs, so a handful of such pairs shows. Measured (numba 0.68, NRT counters
patched in, CPU time best of 25, alternating with the pre-refactor kernel): a chain step
taking its seven arrays and two drive arrays as arguments cost 9 pairs per step (13 in all,
against 4 before the refactor) and ran 18–26 % slower at n = 20; ``inline="never"`` (left to
LLVM's inlining) kept them as well. Passing the named tuples themselves and indexing
their fields in place (``state.v[i]``, ``chain.volumes[V_MASS, i]``) costs none: the
pruning removes every pair. So the chain and drive step helpers take the tuples (State, Chain,
Work, Drives) and never bind an array to a local; per-drive numbers travel as tuples of
floats; the helpers are inlined (``inline="always"``: leaving them to LLVM was 1–13 % slower).
The converter's and the CST's step laws are the other way round: there, each field of a tuple
indexed in place cost ~0.1 µs (a CST jam's step took 0.63 µs, a converter's 0.79 µs), so
:func:`advance` takes their control arrays out of the tuples once per call and hands them in
(0.27 and 0.26 µs, measured).
The dq motor's helpers still take its rows: its electrical sub-steps outweigh them, and it
runs at 28 pairs per step against 36 before the refactor. ``boundscheck`` is off by default;
``fastmath`` was not tried, as it would change the results.
What remains per step are each drive's motor and coupler rows handed to
:func:`motor_torque` and :func:`coupler_torque` (4 pairs, as before the refactor);
:func:`coupler_torque` mirrors instead of recursing, so LLVM inlines it. Result, against
the pre-refactor kernel, over four runs: n = 20 coupled 0.90–1.04, rigid 0.96–1.02, shearer
0.86–0.93, n = 200 0.95–0.98, dq 0.87–0.97 of its time (``bench_engine.py --against``),
results bit-identical to the refactored kernel's.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numba
import numpy as np

from afc_studio.engine.drive_kernels import (
    CP_ALPHA,
    CP_ON,
    CS_FILL,
    CS_FLOW,
    M_MODEL,
    M_SYNC_SPEED,
    MOTOR_DQ,
    coupler_torque,
    dq_currents,
    dq_step,
    dq_torque,
    fill_control,
    flow_torque_slopes,
    gearbox_output,
    motor_torque,
    steady_flow,
    supply_voltage,
)
from afc_studio.engine.modern_drives import (
    C_PRESSURE,
    DRIVE_CST,
    DRIVE_DOL,
    DRIVE_VFD,
    K_KIND,
    SP_RADIUS,
    SP_ROTATING_MASS,
    SP_TEETH,
    cst_step,
    polygon_force,
    polygon_radius,
    vfd_step,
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
# A duty cycle's cuts follow the loading parameters, DUTY_COLUMNS entries each, in time order:
# from start to end s, feed kg/s, the shearer's position m and direction ±1 at the start,
# its speed m/s. Between cuts (idle) and after the last nothing is fed.
(D_START, D_END, D_RATE, D_POSITION, D_DIRECTION, D_SPEED) = range(6)
DUTY_COLUMNS = 6
# Columns of the surge table.
S_START, S_END, S_FACTOR = range(3)
SURGE_COLUMNS = 3

STATUS_OK, STATUS_NONFINITE, STATUS_RUNAWAY = 0, 1, 2
# Entries of State.totals and of a drive's row of State.psi.
T_FED, T_DISCHARGED = 0, 1
PSI_S, PSI_R = 0, 1


# Columns of Work.polygon: the chordal radius m (0: round), the rotating parts' extra mass
# at it kg, their force on the chain N.
P_RHO, P_MASS, P_FORCE = range(3)
POLYGON_TERMS = 3

# Rows of the per-volume chain properties (Chain.volumes).
(V_MASS, V_STIFFNESS, V_DAMPING, V_REST, V_F_STATIC, V_F_SLIDING, V_F_VISCOUS,
 V_F_GRAVITY, V_BEND) = range(9)
VOLUME_ROWS = 9

# The tail tensioner's modes, entries of Tail.state and columns of Output.tail.
TAIL_LOCKED, TAIL_PRESSURE, TAIL_AUTOMATIC = 0, 1, 2
SIGNAL_SLACK, SIGNAL_PRESSURE = 0, 1
TS_X, TS_V, TS_GAS, TS_P, TS_FLOW, TS_STOP = range(6)
TAIL_STATE = 6
TO_EXTENSION, TO_SPEED, TO_PRESSURE, TO_FLOW, TO_STOP_FORCE = range(5)
TAIL_OUTPUTS = 5


class State(NamedTuple):
    """What the kernel advances, in place."""

    x: np.ndarray  # m per volume
    v: np.ndarray  # m/s per volume
    wm: np.ndarray  # rad/s, speed of each coupled motor (unused for rigid drives)
    locked: np.ndarray  # uint8 per volume: 1 while the obstacle holds it
    force: np.ndarray  # N per spring, from the start of the last step
    psi: np.ndarray  # (drives, 2) complex V·s: ψ_s, ψ_r (PSI_*) of each dq motor
    bulk: np.ndarray  # kg carried by each volume
    totals: np.ndarray  # kg fed and discharged (T_*) since the start
    control: np.ndarray  # (drives, CONTROL_STATES): a converter's or CST's state (C_*)
    angle: np.ndarray  # rad, the head and the tail sprocket's angle (polygon effect)


class Tail(NamedTuple):
    """The tail tensioner: the tail sprocket's frame slides along the face on a cylinder.

    Its extension beyond the set position lengthens both runs' springs at the tail sprocket
    (n/2 − 1 and n/2) by the same amount. ``mode`` TAIL_LOCKED leaves the kernel as without a
    tensioner. Pressures Pa, forces N, lengths m, volumes m³.
    """

    mode: int
    mass: float  # kg, the sliding frame
    area: float  # m², the cylinders' piston area
    stroke: float  # m
    start: float  # m, extension at the set pretension (TS_X is measured from it)
    stop_k: float  # N/m, end stops
    stop_c: float  # N·s/m
    f_static: float  # N, frame friction
    f_sliding: float  # N
    gas_constant: float  # p·V^κ of the accumulator's gas, Pa·m^(3κ)
    kappa: float
    relief: float  # Pa
    oil_modulus: float  # Pa
    dead_volume: float  # m³
    signal: int  # SIGNAL_*: what the controller measures
    set_point: float  # N or Pa
    deadband: float  # N or Pa
    gain: float  # m/s per N or per Pa
    max_speed: float  # m/s
    lock_step: int  # the controller holds from this step on (a jam)
    rest: np.ndarray  # (3, 2): rest stretch of springs n/2 − 1, n/2 at the set position, m;
    # row 0 the loop's (Chain.volumes), rows 1, 2 the twin strands'
    state: np.ndarray  # TAIL_STATE entries TS_*, advanced in place


class Twin(NamedTuple):
    """Two strands coupled at every flight; State.x and State.force are then the pair's mean
    displacement and summed tension, ``d`` the strands' relative displacement x_a − x_b."""

    on: bool
    stiffness: np.ndarray  # (2, n) N/m per strand and spring
    damping: np.ndarray  # (2, n) N·s/m
    rest: np.ndarray  # (2, n) m, each strand's rest stretch
    flight_k: float  # N/m, the flights of one volume together
    flight_c: float  # N·s/m
    d: np.ndarray  # (n,) m, x_a − x_b, advanced in place
    dv: np.ndarray  # (n,) m/s
    force: np.ndarray  # (2, n) N, each strand's tension from the start of the last step


class Chain(NamedTuple):
    """The control volumes and springs."""

    # (VOLUME_ROWS, n), rows V_*: mass kg, stiffness N/m, damping N·s/m, rest stretch m,
    # static, sliding friction N, viscous drag N·s/m, gravity N, bend friction per N of
    # tension through the volume (μ·α·ℓ on a bent pan line, 0 straight; springs: j joins j, j+1).
    # With a moving load the kernel refreshes mass, friction and gravity: pass a copy.
    volumes: np.ndarray
    stick_band: float  # m/s
    bulk_coef: np.ndarray  # (BULK_ROWS, n): how mass and friction follow the bulk
    # (2, SPROCKET_PARAMS): head and tail sprocket, columns SP_*: teeth (0: round, no polygon
    # effect), pitch radius m, the rotating parts' mass reflected at that radius kg.
    sprockets: np.ndarray
    tail: Tail  # the tail tensioner (its own copy per run: it holds state)
    twin: Twin  # the twin strands (twin.on False: one equivalent strand)


class DriveParams(NamedTuple):
    """The drives, head drives first: one number per drive in each field.

    Fields are tuples, not arrays: numba reads tuples of numbers without reference counting,
    and compiles the drive loops for each drive count (a tuple's length is part of its type).
    Drives on one sprocket (the same ``element``) add their forces on its volume.
    """

    element: tuple[int, ...]  # the sprocket's volume: 0 at the head, n/2 at the tail
    motor_inertia: tuple[float, ...]  # kg·m², motor and impeller
    coupler_size: tuple[float, ...]  # N·m·s², the coupler's size factor
    ratio: tuple[float, ...]  # gearbox ratio
    radius: tuple[float, ...]  # m, sprocket pitch radius
    load_loss: tuple[float, ...]  # gearbox loss per N·m transmitted
    no_load_damping: tuple[float, ...]  # N·m·s, gearbox no-load loss at the input shaft
    loss_band: tuple[float, ...]  # rad/s, where the load-dependent loss fades at standstill
    start_step: tuple[int, ...]  # step the motor is switched on
    trip_step: tuple[int, ...]  # step the motor is switched off
    coupled: bool  # fluid couplers between motor and gearbox (the dol drives)
    modern: bool  # a converter or CST drive, or a polygon effect: run their code at all
    rated_torque: tuple[float, ...]  # N·m, the motor's (a fill control's torque signal)
    fill_control: bool  # a coupler with fill control or flow lag (Drives.coupler): run its code


class Drives(NamedTuple):
    """The drives: a row per drive in each table, and the numbers."""

    motor: np.ndarray  # (drives, MOTOR_PARAMS): parameter rows, see drive_kernels
    coupler_table: np.ndarray  # (drives, m): λ on an even grid of speed ratio 0 … 1
    params: DriveParams
    control: np.ndarray  # (drives, CONTROL_PARAMS): kind and settings, see modern_drives
    # A fill-controlled or dynamic coupler (drive_kernels CP_*, CS_*): (drives, COUPLER_PARAMS)
    # settings, CP_ON 0 for a constant-fill static coupler; (drives, COUPLER_STATES) its fill,
    # circulating flow and controller, advanced in place; (drives, m) h(i) = λ/√(1 − i²).
    coupler: np.ndarray
    coupler_state: np.ndarray
    flow_table: np.ndarray


class Jam(NamedTuple):
    """An obstacle that stops one volume."""

    element: int  # the volume, −1 when none
    step: int  # from this step on
    force: float  # N, the braking force until the volume stops, then the most it holds


class Events(NamedTuple):
    """Schedules and disturbances of the scenario."""

    fill_t: np.ndarray  # s, coupler filling schedule (empty: full all the time)
    fill_v: np.ndarray  # 1
    supply_t: np.ndarray  # s, supply level schedule of dq motors (empty: rated)
    supply_v: np.ndarray  # 1
    jam: Jam
    loading: np.ndarray  # LOADING_PARAMS entries, SI, then a duty cycle's cuts (D_*)
    surges: np.ndarray  # (k, SURGE_COLUMNS): start s, end s, feed factor


class Work(NamedTuple):
    """The kernel's own per-step numbers, grouped to reach the step helpers (see above)."""

    dt_over_m: np.ndarray  # s/kg per volume
    feed: np.ndarray  # kg/s per volume
    drive_force: np.ndarray  # N per drive
    drive_slope: np.ndarray  # N·s/m per drive
    control_next: np.ndarray  # a step's new State.control, committed after the chain step
    polygon: np.ndarray  # (2, POLYGON_TERMS) per sprocket, columns P_*


class Output(NamedTuple):
    """One row per recorded step."""

    t: np.ndarray  # s
    drive: np.ndarray  # (rows, drives, DRIVE_OUTPUTS), columns OUT_*
    v: np.ndarray  # (rows, n) m/s
    force: np.ndarray  # (rows, n) kN (the result's unit: no copy to convert)
    bulk: np.ndarray  # (rows, n) kg/m
    discharge: np.ndarray  # kg/s at the head
    tail: np.ndarray  # (rows, TAIL_OUTPUTS), columns TO_* ((rows, 0) without a tensioner)
    strand: np.ndarray  # (rows, 2, n) kN, each strand's tension ((rows, 2, 0) with one strand)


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
def twin_forces(x: np.ndarray, v: np.ndarray, twin: Twin, out: np.ndarray) -> None:
    """Both strands' tension-only Kelvin springs (into twin.force) and their sum (into out), N.

    Strand a sits at x + d/2, strand b at x − d/2; with equal halves and d = 0 each strand
    carries exactly half of what :func:`spring_forces` gives the equivalent strand."""
    n = x.shape[0]
    for j in range(n):
        b = j + 1 if j + 1 < n else 0
        total = 0.0
        for s in range(2):
            half = 0.5 if s == 0 else -0.5
            stretch = x[j] - x[b] + half * (twin.d[j] - twin.d[b]) + twin.rest[s, j]
            force = 0.0
            if stretch > 0.0:
                force = (twin.stiffness[s, j] * stretch
                         + twin.damping[s, j] * (v[j] - v[b] + half * (twin.dv[j] - twin.dv[b])))
                if force < 0.0:
                    force = 0.0
            twin.force[s, j] = force
            total += force
        out[j] = total


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _schedule(t: float, times: np.ndarray, values: np.ndarray) -> float:
    """Piecewise-linear schedule; 1 when empty."""
    m = times.shape[0]
    if m == 0:
        return 1.0
    # float(): an array element is Any to the type checker (and a no-op to numba).
    if t <= times[0]:
        return float(values[0])
    for q in range(1, m):
        if t < times[q]:
            a = (t - times[q - 1]) / (times[q] - times[q - 1])
            return float(values[q - 1] + a * (values[q] - values[q - 1]))
    return float(values[m - 1])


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
def _feed(t: float, loading: np.ndarray, surges: np.ndarray, coef: np.ndarray, half: int,
          out: np.ndarray) -> None:
    """Bulk fed onto each volume at time t, kg/s (uniform feed or the shearer's cut, which
    a duty cycle's cuts replace: ``loading`` then holds them after its LOADING_PARAMS)."""
    out[:] = 0.0
    mode = int(loading[L_MODE])
    if mode == LOAD_CONSTANT or t < loading[L_START]:
        return
    rate, begin, position, direction, speed = (loading[L_RATE], loading[L_START], loading[L_POSITION],
                                               loading[L_DIRECTION], loading[L_SPEED])
    cuts = (loading.shape[0] - LOADING_PARAMS) // DUTY_COLUMNS
    if cuts > 0:  # the first cut ending after t, by bisection; none, or t before it: idle
        lo, hi = 0, cuts
        while lo < hi:
            mid = (lo + hi) // 2
            if loading[LOADING_PARAMS + mid * DUTY_COLUMNS + D_END] <= t:
                lo = mid + 1
            else:
                hi = mid
        row = LOADING_PARAMS + lo * DUTY_COLUMNS
        if lo == cuts or t < loading[row + D_START]:
            return
        rate, begin, position, direction, speed = (loading[row + D_RATE], loading[row + D_START],
                                                   loading[row + D_POSITION],
                                                   loading[row + D_DIRECTION], loading[row + D_SPEED])
    for q in range(surges.shape[0]):
        if surges[q, S_START] <= t < surges[q, S_END]:
            rate *= surges[q, S_FACTOR]
    if mode == LOAD_UNIFORM:
        for i in range(half + 1):
            out[i] = rate * coef[B_FEED, i]
        return
    # The shearer runs to and fro along the face: unfold its path onto [0, 2L).
    face = loading[L_FACE]
    travel = speed * (t - begin)
    start = position if direction > 0 else 2.0 * face - position
    w = (start + travel) % (2.0 * face)
    position = w if w <= face else 2.0 * face - w
    out[min(int(position / loading[L_PITCH] + 0.5), half)] = rate


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _carry_bulk(v: np.ndarray, bulk: np.ndarray, totals: np.ndarray, coef: np.ndarray,
                vol: np.ndarray, feed: np.ndarray, dt: float, dt_over_m: np.ndarray) -> None:
    """Upwind transport of the bulk (kg per volume) on the loaded run (volumes 0 … n/2),
    feed in (kg/s), discharge out at the head; then the mass, friction and gravity rows of
    ``vol`` and ``dt_over_m`` follow the carried bulk.

    totals[T_FED] accumulates the fed mass, totals[T_DISCHARGED] the discharged mass (kg).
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
                totals[T_DISCHARGED] += moved[i]
            else:
                bulk[i - 1] += moved[i]
            bulk[i] -= moved[i]
        elif i < half:  # chain running backwards carries bulk toward the tail, which keeps it
            bulk[i + 1] += moved[i]
            bulk[i] -= moved[i]
    for i in range(half + 1):
        bulk[i] += feed[i] * dt
        totals[T_FED] += feed[i] * dt
        b = bulk[i]
        vol[V_MASS, i] = coef[B_BASE_MASS, i] + b
        dt_over_m[i] = dt / vol[V_MASS, i]
        vol[V_F_STATIC, i] = coef[B_FS, i] + coef[B_FS_KG, i] * b
        vol[V_F_SLIDING, i] = coef[B_FC, i] + coef[B_FC_KG, i] * b
        vol[V_F_GRAVITY, i] = coef[B_FG, i] + coef[B_FG_KG, i] * b
        vol[V_F_VISCOUS, i] = coef[B_FV, i] + coef[B_FV_KG, i] * b


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _dq_drive(
    p: np.ndarray, psi: np.ndarray, table: np.ndarray, size: float, fill: float, w: float,
    wt: float, inertia: float, coupled: bool, powered: bool, level: float, t: float, dt: float,
    substeps: int,
) -> tuple[float, float, float, float, float]:
    """A dq motor over one step: electrical sub-steps at a fixed turbine (or rigid shaft)
    speed ``wt``, the fluxes ``psi`` advanced in place; the chain sees the mean torque.

    Returns (motor torque N·m and coupler torque N·m at the step's start, mean transmitted
    torque N·m, its slope in turbine speed N·m·s, motor acceleration rad/s²).
    """
    h = 1e-4 * p[M_SYNC_SPEED]
    h_sub = dt / substeps
    tm = dq_torque(p, psi[PSI_S], psi[PSI_R])
    tf = coupler_torque(table, size, fill, w, wt) if coupled else tm
    tf_sum = 0.0
    w_end = w
    for q in range(substeps):
        tm_q = dq_torque(p, psi[PSI_S], psi[PSI_R])
        tf_q = coupler_torque(table, size, fill, w_end, wt) if coupled else tm_q
        dq_step(p, psi, w_end, t + q * h_sub, h_sub, powered, level)
        if coupled:
            w_end += h_sub * (tm_q - tf_q) / inertia
        tf_sum += tf_q
    if not coupled:
        return tm, tf, tf_sum / substeps, 0.0, 0.0  # the electrical lag makes a slope meaningless
    slope = (coupler_torque(table, size, fill, w_end, wt + h)
             - coupler_torque(table, size, fill, w_end, wt - h)) / (2.0 * h)
    return tm, tf, tf_sum / substeps, slope, (w_end - w) / dt


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _dq_sample(p: np.ndarray, psi: np.ndarray, powered: bool, level: float, t: float,
               sample: np.ndarray) -> None:
    """A dq motor's electrical outputs at time t (s) into ``sample``'s OUT_* columns."""
    i_s, _ = dq_currents(p, psi[PSI_S], psi[PSI_R])
    u_s = supply_voltage(p, t, level) if powered else 0.0j
    s_apparent = 1.5 * abs(u_s) * abs(i_s)
    p_el = 1.5 * (u_s * i_s.conjugate()).real
    sample[OUT_CURRENT_RMS] = abs(i_s) / math.sqrt(2.0)
    sample[OUT_CURRENT_A] = i_s.real
    sample[OUT_ELECTRIC_POWER] = p_el
    sample[OUT_POWER_FACTOR] = p_el / s_apparent if s_apparent > 0.0 else 0.0


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _coupled_drive(
    drives: Drives, d: int, size: float, fill: float, w: float, wt: float,
    inertia: float, powered: bool, dt: float,
) -> tuple[float, float, float, float]:
    """Drive d's simplified motor behind its coupler (rows d of ``drives``' tables).
    Returns (motor torque N·m, coupler torque N·m, coupler torque's slope in turbine speed
    N·m·s, motor acceleration rad/s²)."""
    h = 1e-4 * drives.motor[d, M_SYNC_SPEED]
    tm = motor_torque(drives.motor[d], w) if powered else 0.0
    tf = coupler_torque(drives.coupler_table[d], size, fill, w, wt)
    # Motor speed, implicit in its own slope (the motor's time constant is ms).
    tmp = motor_torque(drives.motor[d], w + h) if powered else 0.0
    tmm = motor_torque(drives.motor[d], w - h) if powered else 0.0
    tfp = coupler_torque(drives.coupler_table[d], size, fill, w + h, wt)
    tfm = coupler_torque(drives.coupler_table[d], size, fill, w - h, wt)
    rate = (tm - tf) / inertia
    slope = ((tmp - tfp) - (tmm - tfm)) / (2.0 * h * inertia)
    # Sprocket side: the coupler's slope in chain speed.
    tfo_p = coupler_torque(drives.coupler_table[d], size, fill, w, wt + h)
    tfo_m = coupler_torque(drives.coupler_table[d], size, fill, w, wt - h)
    return tm, tf, (tfo_p - tfo_m) / (2.0 * h), rate / (1.0 - dt * min(slope, 0.0))


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _flow_drive(
    drives: Drives, d: int, flow: float, w: float, wt: float, powered: bool, dt: float,
) -> tuple[float, float, float, float]:
    """Drive d's simplified motor behind a coupler whose circulating flow lags (``flow``,
    rad/s, from the step's start); as :func:`_coupled_drive`, the slopes at a fixed flow."""
    h = 1e-4 * drives.motor[d, M_SYNC_SPEED]
    inertia = drives.params.motor_inertia[d]
    tm = motor_torque(drives.motor[d], w) if powered else 0.0
    tf, tf_in, tf_out = flow_torque_slopes(drives.flow_table[d], drives.params.coupler_size[d], w, wt, flow)
    tmp = motor_torque(drives.motor[d], w + h) if powered else 0.0
    tmm = motor_torque(drives.motor[d], w - h) if powered else 0.0
    rate = (tm - tf) / inertia
    slope = ((tmp - tmm) / (2.0 * h) - tf_in) / inertia
    return tm, tf, tf_out, rate / (1.0 - dt * min(slope, 0.0))


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _controlled_coupler(
    drives: Drives, rows: np.ndarray, states: np.ndarray, d: int, fill: float, w: float,
    wt: float, step: int, dt: float,
) -> tuple[float, float, float, float, float]:
    """Drive d (a simplified motor) behind its fill-controlled or dynamic coupler over step
    ``step``, at the coupler's fill × the schedule's ``fill``: as :func:`_drive_step`; then its
    circulating flow and its controller advance (``rows``, ``states``: Drives.coupler and
    Drives.coupler_state, taken out of their tuple once in :func:`advance`)."""
    params = drives.params
    powered = params.start_step[d] <= step < params.trip_step[d]
    level = fill * states[d, CS_FILL]
    if rows[d, CP_ALPHA] >= 1.0:  # no lag: the static curve at the controlled fill
        tm, tf, slope, rate = _coupled_drive(drives, d, params.coupler_size[d], level, w, wt,
                                             params.motor_inertia[d], powered, dt)
    else:
        tm, tf, slope, rate = _flow_drive(drives, d, states[d, CS_FLOW], w, wt, powered, dt)
        # The flow relaxes toward its steady value: exact for a steady value held over the step.
        target = steady_flow(level, w, wt)
        states[d, CS_FLOW] += rows[d, CP_ALPHA] * (target - states[d, CS_FLOW])
    if rows[d, CP_ON] > 1.0:  # valves and controller fitted
        fill_control(rows, states, d, tf, params.rated_torque[d], w, wt, powered, step, dt)
    return tm, tf, tf, slope, rate


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _drive_step(
    drives: Drives, d: int, w: float, wt: float, step: int, dt: float, fill: float,
) -> tuple[float, float, float, float, float]:
    """Drive d with a simplified motor over step ``step``, from motor speed w and turbine
    speed wt (rad/s) at its start; its motor and coupler are rows d of ``drives``' tables.

    Returns (motor torque N·m, coupler torque N·m, torque transmitted to the gearbox N·m,
    its slope in turbine speed N·m·s, motor acceleration rad/s², 0 for a rigid drive).
    """
    params = drives.params
    powered = params.start_step[d] <= step < params.trip_step[d]
    if params.coupled:
        tm, tf, slope, rate = _coupled_drive(
            drives, d, params.coupler_size[d], fill, w, wt, params.motor_inertia[d], powered, dt
        )
        return tm, tf, tf, slope, rate
    h = 1e-4 * drives.motor[d, M_SYNC_SPEED]
    tm = motor_torque(drives.motor[d], w) if powered else 0.0
    tmp = motor_torque(drives.motor[d], w + h) if powered else 0.0
    tmm = motor_torque(drives.motor[d], w - h) if powered else 0.0
    return tm, tm, tm, (tmp - tmm) / (2.0 * h), 0.0


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _chain_step(
    state: State, chain: Chain, work: Work, params: DriveParams, jam: Jam, step: int, dt: float,
) -> None:
    """One step of the chain: new velocities v by velocity projection from the spring
    forces at the step's start and the drive forces (N) and slopes (N·s/m), then the
    displacements x with the new velocities (symplectic Euler)."""
    n = state.v.shape[0]
    half = n // 2
    # The sprockets (head 0, tail n/2) and an obstacle first, from the old state; then all
    # others. The forces of the drives on a sprocket add (one shaft), and their torque
    # slopes enter its mass: implicit in the chain speed. A sprocket without a drive (the
    # idler of a head-only conveyor) comes out as any other volume would.
    # Fed bulk arrives at rest, so the chain must accelerate it: a drag of feed·v.
    head_v, tail_v = 0.0, 0.0
    for end in range(2):
        e = 0 if end == 0 else half
        pushed, slope = 0.0, 0.0
        for d in range(len(params.element)):
            if params.element[d] == e:
                pushed += work.drive_force[d]
                slope += min(work.drive_slope[d], 0.0)
        extra = 0.0
        if params.modern and work.polygon[end, P_RHO] > 0.0:
            pushed += work.polygon[end, P_FORCE]
            extra = work.polygon[end, P_MASS]
        external = (state.force[e - 1 if e > 0 else n - 1] - state.force[e]
                    + chain.volumes[V_F_GRAVITY, e] + pushed - work.feed[e] * state.v[e])
        dt_m = dt / (chain.volumes[V_MASS, e] + extra - dt * slope)
        new_v, _ = _project(state.v[e], external, dt_m, chain.volumes[V_F_STATIC, e],
                            chain.volumes[V_F_SLIDING, e], chain.volumes[V_F_VISCOUS, e],
                            chain.stick_band)
        if end == 0:
            head_v = new_v
        else:
            tail_v = new_v
    e = jam.element
    jam_on = e >= 0 and step >= jam.step
    jam_v = 0.0
    if jam_on:
        external = (state.force[e - 1 if e > 0 else n - 1] - state.force[e]
                    + chain.volumes[V_F_GRAVITY, e] - work.feed[e] * state.v[e])
        m_eff = chain.volumes[V_MASS, e]
        for d in range(len(params.element)):
            if params.element[d] == e:
                external += work.drive_force[d]
                m_eff -= dt * min(work.drive_slope[d], 0.0)
        if params.modern and (e == 0 or e == half):  # a jam at a polygonal sprocket
            end = 0 if e == 0 else 1
            if work.polygon[end, P_RHO] > 0.0:
                external += work.polygon[end, P_FORCE]
                m_eff += work.polygon[end, P_MASS]
        # The obstacle brakes with its stopping force until the volume stops, then holds it
        # while the force on it stays within that force; a larger force breaks it through,
        # and the obstacle brakes it again (a friction whose limit is the stopping force).
        jam_v, stuck = _project(state.v[e], external, dt / m_eff, jam.force, jam.force,
                                chain.volumes[V_F_VISCOUS, e], chain.stick_band)
        state.locked[e] = 1 if stuck else 0
    for i in range(n):
        behind = state.force[i - 1 if i > 0 else n - 1]
        external = (behind - state.force[i]
                    + chain.volumes[V_F_GRAVITY, i] - work.feed[i] * state.v[i])
        # On a bent pan line the tension through the volume presses it against the pans'
        # sides: dT/ds = C + μ·α·T, a friction μ·α·ℓ·T (exactly 0 on a straight face).
        bend = chain.volumes[V_BEND, i] * 0.5 * (behind + state.force[i])
        state.v[i], _ = _project(state.v[i], external, work.dt_over_m[i],
                                 chain.volumes[V_F_STATIC, i] + bend, chain.volumes[V_F_SLIDING, i] + bend,
                                 chain.volumes[V_F_VISCOUS, i], chain.stick_band)
    state.v[0] = head_v
    state.v[half] = tail_v
    if jam_on:
        state.v[e] = jam_v
    for i in range(n):
        state.x[i] += dt * state.v[i]


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _polygon(state: State, chain: Chain, work: Work) -> None:
    """Each sprocket's chordal radius at its angle, and the extra mass and the force of its
    rotating parts there (Work.polygon); a round sprocket gets radius 0."""
    sprockets, polygon = chain.sprockets, work.polygon  # taken out once (see _commit)
    half = state.v.shape[0] // 2
    for end in range(2):
        teeth = int(sprockets[end, SP_TEETH])
        if teeth == 0:
            polygon[end, P_RHO] = 0.0
            continue
        radius, rotating = sprockets[end, SP_RADIUS], sprockets[end, SP_ROTATING_MASS]
        rho, slope = polygon_radius(state.angle[end], radius, teeth)
        mass, force = polygon_force(rotating, radius, rho, slope, state.v[0 if end == 0 else half])
        polygon[end, P_RHO] = rho
        polygon[end, P_MASS] = mass - rotating
        polygon[end, P_FORCE] = force


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _commit(now: np.ndarray, following: np.ndarray, kinds: np.ndarray, state: State,
            polygon: np.ndarray, dt: float) -> None:
    """After the chain step: the drives' new control states (``following`` into ``now``, for
    the drives whose ``kinds`` row is not DOL); the sprockets turn on. The control arrays
    come out of their tuples once, in :func:`advance` (see the module's docstring)."""
    v = state.v
    half = v.shape[0] // 2
    for d in range(now.shape[0]):
        if int(kinds[d, K_KIND]) != DRIVE_DOL:
            for q in range(now.shape[1]):
                now[d, q] = following[d, q]
    for end in range(2):
        if polygon[end, P_RHO] > 0.0:
            state.angle[end] += dt * v[0 if end == 0 else half] / polygon[end, P_RHO]


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _twin_step(chain: Chain, dt: float) -> None:
    """The strands' relative motion d over one step, from their tensions at its start.

    Friction, gravity and the fed bulk act on the flights, so on the pair's common motion
    (the chain step); the relative motion meets the flights' stiffness and damping, taken
    implicitly (the flights are far stiffer than a volume's chain). Both sprockets hold the
    strands together (d = 0 at volumes 0 and n/2): a shared shaft."""
    twin = chain.twin
    n = twin.d.shape[0]
    half = n // 2
    for i in range(n):
        if i == 0 or i == half:
            continue
        behind = i - 1 if i > 0 else n - 1
        pull = ((twin.force[0, behind] - twin.force[0, i])
                - (twin.force[1, behind] - twin.force[1, i]))
        # Each strand has half the volume's mass: d'' = (2/m)·(pull − 2·f_flight).
        g = 2.0 * dt / chain.volumes[V_MASS, i]
        twin.dv[i] = ((twin.dv[i] + g * (pull - 2.0 * twin.flight_k * twin.d[i]))
                      / (1.0 + 2.0 * g * (twin.flight_k * dt + twin.flight_c)))
        twin.d[i] += dt * twin.dv[i]


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _tail_command(tail: Tail, force: np.ndarray, half: int, step: int) -> float:
    """The automatic controller's cylinder speed, m/s (0 inside its deadband, while it holds
    after a jam, and at either end of the stroke)."""
    if step >= tail.lock_step:
        return 0.0
    measured = min(force[half - 1], force[half]) if tail.signal == SIGNAL_SLACK else tail.state[TS_P]
    error = tail.set_point - measured
    if abs(error) <= tail.deadband:
        return 0.0
    speed: float = max(-tail.max_speed, min(tail.max_speed, tail.gain * error))
    extension = tail.start + tail.state[TS_X]
    if (speed > 0.0 and extension >= tail.stroke) or (speed < 0.0 and extension <= 0.0):
        return 0.0
    return speed


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _tail_step(state: State, chain: Chain, step: int, dt: float) -> None:
    """The tail frame over one step (symplectic Euler, like the chain, from the tensions at
    the step's start), then its cylinder's pressure; the springs at the tail sprocket then
    follow the frame's extension."""
    tail = chain.tail
    half = state.x.shape[0] // 2
    extension = tail.start + tail.state[TS_X]
    speed = tail.state[TS_V]
    stop = 0.0  # the end stops push back (their damping only while they are compressed)
    if extension < 0.0:
        stop = -tail.stop_k * extension - tail.stop_c * min(speed, 0.0)
    elif extension > tail.stroke:
        stop = -tail.stop_k * (extension - tail.stroke) - tail.stop_c * max(speed, 0.0)
    external = tail.state[TS_P] * tail.area - state.force[half - 1] - state.force[half] + stop
    new_v, _ = _project(speed, external, dt / tail.mass, tail.f_static, tail.f_sliding, 0.0,
                        chain.stick_band)
    tail.state[TS_V] = new_v
    tail.state[TS_X] += dt * new_v
    tail.state[TS_STOP] = stop
    swept = tail.area * new_v  # m³/s drawn into the cylinder by its extension
    if tail.mode == TAIL_PRESSURE:
        # The accumulator gives up the oil: its gas expands, p·V^κ = const; oil pushed back
        # beyond the relief pressure goes to tank instead (the gas stays at that volume).
        gas = tail.state[TS_GAS] + dt * swept
        gas = max(gas, (tail.gas_constant / tail.relief) ** (1.0 / tail.kappa))
        tail.state[TS_GAS] = gas
        tail.state[TS_P] = tail.gas_constant / gas**tail.kappa
        tail.state[TS_FLOW] = swept
    else:
        # The closed cylinder's oil column; the controller's pump adds or takes oil.
        pumped = tail.area * _tail_command(tail, state.force, half, step)
        oil = tail.dead_volume + tail.area * (tail.start + tail.state[TS_X])
        pressure = tail.state[TS_P] + dt * tail.oil_modulus / oil * (pumped - swept)
        tail.state[TS_P] = min(max(pressure, 0.0), tail.relief)
        tail.state[TS_FLOW] = pumped
    shift = tail.state[TS_X]
    chain.volumes[V_REST, half - 1] = tail.rest[0, 0] + shift
    chain.volumes[V_REST, half] = tail.rest[0, 1] + shift
    if chain.twin.on:
        for s in range(2):
            chain.twin.rest[s, half - 1] = tail.rest[1 + s, 0] + shift
            chain.twin.rest[s, half] = tail.rest[1 + s, 1] + shift


@numba.njit(cache=True, nogil=True, error_model="numpy", inline="always")
def _record_tension(chain: Chain, force: np.ndarray, out: Output, row: int) -> None:
    """The tensioner's and the strands' outputs into row ``row`` (those ``out`` has room for)."""
    tail, half = chain.tail, force.shape[0] // 2
    if out.tail.shape[1] > 0:
        if tail.mode == TAIL_LOCKED:  # the locked cylinder carries both tensions at the tail
            out.tail[row, TO_PRESSURE] = (force[half - 1] + force[half]) / tail.area
        else:
            out.tail[row, TO_PRESSURE] = tail.state[TS_P]
        out.tail[row, TO_EXTENSION] = tail.start + tail.state[TS_X]
        out.tail[row, TO_SPEED] = tail.state[TS_V]
        out.tail[row, TO_FLOW] = tail.state[TS_FLOW]
        out.tail[row, TO_STOP_FORCE] = tail.state[TS_STOP]
    for s in range(2):
        for j in range(out.strand.shape[2]):
            out.strand[row, s, j] = chain.twin.force[s, j] / 1e3  # kN


@numba.njit(cache=True, nogil=True, error_model="numpy")
def _record(v: np.ndarray, force: np.ndarray, bulk: np.ndarray, coef: np.ndarray, t: float,
            sample: np.ndarray, out: Output, row: int) -> bool:
    """Write the state at time t (s) and the drives' ``sample`` into row ``row``; False (and
    the row incomplete) when the state is no longer finite."""
    out_v, out_force, out_bulk, out_drive = out.v, out.force, out.bulk, out.drive
    out.t[row] = t
    for d in range(sample.shape[0]):
        for q in range(DRIVE_OUTPUTS):
            out_drive[row, d, q] = sample[d, q]
    for i in range(v.shape[0]):
        out_v[row, i] = v[i]
        out_force[row, i] = force[i] / 1e3  # kN, as the result gives it
        carry = coef[B_CARRY, i]
        out_bulk[row, i] = bulk[i] / carry if carry > 0.0 else 0.0
        if not (np.isfinite(v[i]) and np.isfinite(force[i])):
            return False
    out.discharge[row] = max(v[0], 0.0) * bulk[0] / coef[B_CARRY, 0]
    return True


@numba.njit(cache=True, nogil=True, error_model="numpy")
def advance(
    state: State, chain: Chain, drives: Drives, events: Events, dt: float, substeps: int,
    stride: int, k_begin: int, k_end: int, record_end: bool, out: Output,
) -> tuple[int, int]:
    """Advance from step k_begin to k_end (steps of dt s, ``substeps`` electrical sub-steps
    for a dq motor), recording every ``stride`` steps into ``out`` from row 0; the state at
    k_end is recorded only when ``record_end``.

    Returns (status, step): status STATUS_OK when all went well, else the step where the
    state stopped being finite or a motor ran away.
    """
    # The loop's own code takes its arrays out of the tuples here, once (taken out inside
    # the loop, each would cost reference-count updates every step); the step helpers get
    # the tuples themselves (see the module's docstring).
    x, v, wm, force, psi = state.x, state.v, state.wm, state.force, state.psi
    bulk, totals = state.bulk, state.totals
    vol, coef = chain.volumes, chain.bulk_coef
    stiffness, damping, rest = vol[V_STIFFNESS], vol[V_DAMPING], vol[V_REST]
    motor, tables, params = drives.motor, drives.coupler_table, drives.params
    fill_t, fill_v, supply_t, supply_v = events.fill_t, events.fill_v, events.supply_t, events.supply_v
    loading, surges = events.loading, events.surges
    n = x.shape[0]
    drives_n = len(params.element)
    moving = int(loading[L_MODE]) != LOAD_CONSTANT
    twin, tail_moves = chain.twin, chain.tail.mode != TAIL_LOCKED
    # Only a run with a tensioner or twin strands records them (each record costs ~0.3 µs).
    record_tension = out.tail.shape[1] > 0 or out.strand.shape[2] > 0
    row = 0
    dt_over_m = dt / vol[V_MASS]
    drive_force = np.zeros(drives_n)
    drive_slope = np.zeros(drives_n)
    motor_rate = np.zeros(drives_n)
    sample = np.zeros((drives_n, DRIVE_OUTPUTS))
    feed = np.zeros(n)
    work = Work(dt_over_m, feed, drive_force, drive_slope, state.control.copy(),
                np.zeros((2, POLYGON_TERMS)))
    # The converter's and the CST's arrays, out of their tuples once (see vfd_step).
    control_table, control_now, control_next = drives.control, state.control, work.control_next
    coupler_rows, coupler_states = drives.coupler, drives.coupler_state
    for step in range(k_begin, k_end + 1):
        if step == k_end and not record_end:
            break
        t = step * dt
        if twin.on:
            twin_forces(x, v, twin, force)
        else:
            spring_forces(x, v, stiffness, damping, rest, force)
        fill = _schedule(t, fill_t, fill_v)
        level = _schedule(t, supply_t, supply_v)
        record = step % stride == 0
        # Every drive from the state at the step's start (a rigid drive's motor turns with
        # its sprocket): force N and slope N·s/m on the sprocket, motor acceleration rad/s².
        if params.modern:
            _polygon(state, chain, work)
        for d in range(drives_n):
            g = params.ratio[d] / params.radius[d]  # gearbox input rad/s per m/s of chain
            kind = DRIVE_DOL
            control = fill
            if params.modern:
                kind = int(control_table[d, K_KIND])
                rho = work.polygon[0 if params.element[d] == 0 else 1, P_RHO]
                if rho > 0.0:
                    g = params.ratio[d] / rho
            wt = g * v[params.element[d]]  # turbine speed
            w = wm[d] if (params.coupled and kind == DRIVE_DOL) or kind == DRIVE_CST else wt
            if kind == DRIVE_VFD:
                tm, control = vfd_step(params, control_table, control_now, control_next, d, w, step, dt)
                tf, transmitted, slope, motor_rate[d] = tm, tm, 0.0, 0.0
            elif kind == DRIVE_CST:
                tm, tf, slope, motor_rate[d] = cst_step(params, control_table, motor, control_now,
                                                        control_next, d, w, wt, v[params.element[d]],
                                                        step, dt)
                transmitted, control = tf, control_now[d, C_PRESSURE]
            elif int(motor[d, M_MODEL]) == MOTOR_DQ:
                powered = params.start_step[d] <= step < params.trip_step[d]
                held = params.fill_control and params.coupled and coupler_rows[d, CP_ON] > 1.0
                if held:  # the dq motor's coupler: the controlled fill on the static curve
                    control = fill * coupler_states[d, CS_FILL]
                tm, tf, transmitted, slope, motor_rate[d] = _dq_drive(
                    motor[d], psi[d], tables[d], params.coupler_size[d], control, w, wt,
                    params.motor_inertia[d], params.coupled, powered, level, t, dt, substeps,
                )
                if held:
                    fill_control(coupler_rows, coupler_states, d, tf, params.rated_torque[d], w,
                                 wt, powered, step, dt)
                if record:
                    _dq_sample(motor[d], psi[d], powered, level, t + dt, sample[d])
            elif params.fill_control and params.coupled and coupler_rows[d, CP_ON] > 0.0:
                control = fill * coupler_states[d, CS_FILL]
                tm, tf, transmitted, slope, motor_rate[d] = _controlled_coupler(
                    drives, coupler_rows, coupler_states, d, fill, w, wt, step, dt
                )
            else:
                tm, tf, transmitted, slope, motor_rate[d] = _drive_step(
                    drives, d, w, wt, step, dt, fill
                )
            # The gearbox's loss: in proportion to the torque it carries, and a little drag.
            passed, passed_slope = gearbox_output(params.load_loss[d], params.no_load_damping[d],
                                                  params.loss_band[d], transmitted, slope, wt)
            drive_force[d] = g * passed
            drive_slope[d] = g * g * passed_slope
            if record:
                sample[d, OUT_MOTOR_SPEED] = w
                sample[d, OUT_MOTOR_TORQUE] = tm
                sample[d, OUT_TURBINE_SPEED] = wt
                sample[d, OUT_COUPLER_TORQUE] = tf
                sample[d, OUT_FILL] = control
        if record:
            if not _record(v, force, bulk, coef, t, sample, out, row):
                return STATUS_NONFINITE, step
            if record_tension:
                _record_tension(chain, force, out, row)
            row += 1
        if step == k_end:
            break
        if moving:
            _feed(t, loading, surges, coef, n // 2, feed)
        _chain_step(state, chain, work, params, events.jam, step, dt)
        if twin.on:
            _twin_step(chain, dt)
        if tail_moves:
            _tail_step(state, chain, step, dt)
        if moving:
            _carry_bulk(v, bulk, totals, coef, vol, feed, dt, dt_over_m)
        if params.modern:
            _commit(control_now, control_next, control_table, state, work.polygon, dt)
        if params.coupled or params.modern:
            for d in range(drives_n):
                wm[d] += dt * motor_rate[d]
                if not np.isfinite(wm[d]) or abs(wm[d]) > 4.0 * motor[d, M_SYNC_SPEED]:
                    return STATUS_RUNAWAY, step
    return STATUS_OK, k_end
