"""From the project document to the flat SI arrays the kernel integrates (section 2.4).

Volumes are numbered as in the spec, here 0-based: 0 is the head sprocket, 1 … n/2−1
the upper (loaded) run from head to tail, n/2 the tail sprocket, n/2+1 … n−1 the lower
(return) run from tail to head. Spring j joins volume j (ahead) and j+1 (behind).
A sprocket volume holds half a volume of each run, so both runs have the full length.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, NamedTuple

import numpy as np

from afc_studio.engine import duty, kernel, tensioning
from afc_studio.engine.components import FluidCoupler, GearboxModel, SimplifiedMotor
from afc_studio.engine.dq_motor import DqMotor
from afc_studio.engine.drive_kernels import COUPLER_PARAMS, DQ_SUBSTEP_S
from afc_studio.engine.drive_setup import control_row
from afc_studio.engine.modern_drives import (
    CONTROL_PARAMS,
    CONTROL_STATES,
    K_LAG,
    SP_RADIUS,
    SP_ROTATING_MASS,
    SP_TEETH,
    SPROCKET_PARAMS,
)
from afc_studio.project.model import Project, Scenario
from afc_studio.project.positions import volume_at

GRAVITY = 9.81  # m/s²
STEP_SAFETY = 0.5  # fraction of the explicit stability limit used as the time step
DQ_MAX_STEP_S = 1e-3  # a dq motor's torque follows the supply's electrical transients
POLYGON_STEPS = 500  # steps per link pitch at the most: the chordal action is resolved


@dataclass
class DriveModel:
    """One drive in SI: motor, coupler, gearbox and sprocket."""

    name: str  # head, tail, or head1, head2 … (Project.drive_names)
    element: int
    motor: SimplifiedMotor | DqMotor
    coupler: FluidCoupler
    gearbox: GearboxModel
    radius: float  # sprocket pitch radius, m
    sprocket_inertia: float  # kg·m²; 0 for all but the first drive on a shaft (counted once)
    drive_type: str = "dol"  # dol, vfd or cst (Drive.drive_type)
    control: np.ndarray = field(default_factory=lambda: np.zeros(CONTROL_PARAMS), repr=False)
    teeth: int = 0  # the sprocket's teeth when it has the polygon effect, else 0

    @property
    def chain_to_input(self) -> float:
        """Gearbox input speed per chain speed, (rad/s)/(m/s)."""
        return self.gearbox.ratio / self.radius

    @property
    def motor_side_inertia(self) -> float:
        """What the motor turns before the coupler or the CST's clutch, kg·m²: a converter
        or CST drive has no coupler."""
        if self.drive_type == "dol":
            return self.motor.inertia + self.coupler.impeller_inertia
        return self.motor.inertia

    def rigid(self, coupled: bool) -> bool:
        """The motor turns with the sprocket: a dol drive without coupler, or a converter's."""
        return self.drive_type == "vfd" or (self.drive_type == "dol" and not coupled)

    def reflected_mass(self, coupled: bool) -> float:
        """Rotating inertia seen by the chain at the sprocket, kg, (41), (42)."""
        if self.drive_type == "dol":  # summed in this order: results stay bit for bit
            inertia = self.coupler.turbine_inertia + self.gearbox.inertia
            if not coupled:
                inertia += self.motor.inertia + self.coupler.impeller_inertia
        else:
            inertia = self.gearbox.inertia + (self.motor.inertia if self.rigid(coupled) else 0.0)
        return (self.sprocket_inertia + inertia * self.gearbox.ratio**2) / self.radius**2


@dataclass
class AssembledModel:
    """Everything the kernel needs, in SI, for one scenario and one discretisation."""

    scenario: Scenario
    elements: int
    volume_length: float  # m
    bulk_per_m: float  # kg/m on the loaded run
    chain_mass: np.ndarray  # kg per volume, chain + bulk (without reflected inertia)
    mass: np.ndarray  # kg per volume, with reflected drive inertia at the sprockets
    stiffness: np.ndarray  # N/m per spring
    damping: np.ndarray  # N·s/m per spring
    rest_stretch: np.ndarray  # m, the pretension's stretch δ0 per spring
    f_static: np.ndarray  # N
    f_sliding: np.ndarray  # N
    f_viscous: np.ndarray  # N·s/m
    f_gravity: np.ndarray  # N along the direction of motion
    normal_force: np.ndarray  # N
    stick_band: float  # m/s
    drives: tuple[DriveModel, ...]  # head drives first
    coupled: bool
    dt: float  # s
    stride: int  # steps per stored sample
    steps: int  # steps in the whole scenario
    jam_element: int  # 0-based, −1 when none
    jam_step: int
    jam_force: float  # N
    start_step: np.ndarray
    trip_step: np.ndarray
    fill_t: np.ndarray
    fill_v: np.ndarray
    supply_t: np.ndarray  # supply level schedule for dq motors (voltage dip)
    supply_v: np.ndarray
    substeps: int  # electrical sub-steps of a dq motor per step
    bulk: np.ndarray  # kg carried by each volume at the start
    bulk_coef: np.ndarray  # (kernel.BULK_ROWS, n): how mass and friction follow the bulk
    loading: np.ndarray  # kernel.LOADING_PARAMS entries, then a duty cycle's cuts (kernel.D_*)
    surges: np.ndarray  # (k, 3): start s, end s, feed factor
    tail: kernel.Tail  # the tail tensioner (locked: a fixed loop); kernel_inputs copies its state
    twin: kernel.Twin  # the twin strands (off: one equivalent strand)
    lay_angle: np.ndarray = field(repr=False)  # rad per volume
    # Bend friction per N of tension through each volume (μ·α·ℓ of the pan line under it,
    # 1; zeros on a straight face), see bend_friction.
    bend: np.ndarray = field(repr=False)
    # What set dt: "chain" (its stiffest mode), a drive's name (that motor's time
    # constant) or "dq" (the dq motor's cap); the run guard names it.
    step_limit: str = "chain"
    # The tail idler of a head-only conveyor with the polygon effect: (teeth, pitch radius m,
    # its inertia reflected at that radius kg); teeth 0 when it is round or absent.
    idler: tuple[int, float, float] = (0, 0.0, 0.0)

    @property
    def moving_load(self) -> bool:
        return int(self.loading[kernel.L_MODE]) != kernel.LOAD_CONSTANT

    @property
    def output_interval(self) -> float:
        return self.dt * self.stride

    def initial_state(self) -> kernel.State:
        """The kernel's state of the chain at rest with the scenario's load, motors still."""
        n, drives = self.elements, len(self.drives)
        return kernel.State(
            x=np.zeros(n), v=np.zeros(n), wm=np.zeros(drives), locked=np.zeros(n, dtype=np.uint8),
            force=np.zeros(n), psi=np.zeros((drives, 2), dtype=np.complex128), bulk=self.bulk.copy(),
            totals=np.zeros(2), control=np.zeros((drives, CONTROL_STATES)), angle=np.zeros(2),
        )

    def output(self, rows: int, tensioner: bool) -> kernel.Output:
        """Arrays for ``rows`` samples of the kernel's output (zero pages: rows never written
        cost no memory); ``tensioner``: the project has a tail tensioner to record."""
        n = self.elements
        return kernel.Output(
            t=np.zeros(rows), drive=np.zeros((rows, len(self.drives), kernel.DRIVE_OUTPUTS)),
            v=np.zeros((rows, n)), force=np.zeros((rows, n)), bulk=np.zeros((rows, n)),
            discharge=np.zeros(rows), tail=np.zeros((rows, kernel.TAIL_OUTPUTS if tensioner else 0)),
            strand=np.zeros((rows, 2, n if self.twin.on else 0)),
        )

    def kernel_inputs(self) -> tuple[kernel.Chain, kernel.Drives, kernel.Events]:
        """The kernel's grouped inputs. A moving load changes mass and friction as it
        goes, so the chain's volume table is a fresh copy: one set per run."""
        volumes = np.zeros((kernel.VOLUME_ROWS, self.elements))
        volumes[kernel.V_MASS] = self.mass
        volumes[kernel.V_STIFFNESS] = self.stiffness
        volumes[kernel.V_DAMPING] = self.damping
        volumes[kernel.V_REST] = self.rest_stretch
        volumes[kernel.V_F_STATIC] = self.f_static
        volumes[kernel.V_F_SLIDING] = self.f_sliding
        volumes[kernel.V_F_VISCOUS] = self.f_viscous
        volumes[kernel.V_F_GRAVITY] = self.f_gravity
        volumes[kernel.V_BEND] = self.bend
        tail, twin = tensioning.fresh(self.tail, self.twin)
        chain = kernel.Chain(volumes=volumes, stick_band=self.stick_band, bulk_coef=self.bulk_coef,
                             sprockets=self.sprocket_table(), tail=tail, twin=twin)
        ds = self.drives

        def each(value: Callable[[DriveModel], float]) -> tuple[float, ...]:
            return tuple(float(value(d)) for d in ds)

        params = kernel.DriveParams(
            element=tuple(d.element for d in ds),
            motor_inertia=each(lambda d: d.motor_side_inertia),
            coupler_size=each(lambda d: d.coupler.size_factor),
            ratio=each(lambda d: d.gearbox.ratio),
            radius=each(lambda d: d.radius),
            load_loss=each(lambda d: d.gearbox.load_loss),
            no_load_damping=each(lambda d: d.gearbox.no_load_damping),
            loss_band=each(lambda d: d.gearbox.loss_band),
            start_step=tuple(int(s) for s in self.start_step),
            trip_step=tuple(int(s) for s in self.trip_step),
            coupled=bool(self.coupled),
            modern=self.modern,
            rated_torque=each(lambda d: d.motor.rated_torque),
            fill_control=bool(self.coupled) and any(
                d.drive_type == "dol" and d.coupler.dynamic for d in ds),
        )
        drives = kernel.Drives(
            motor=np.vstack([d.motor.params() for d in ds]),
            coupler_table=np.vstack([d.coupler.table for d in ds]),
            params=params,
            control=np.vstack([d.control for d in ds]),
            coupler=np.vstack([d.coupler.control_row(self.dt, int(s), d.motor.synchronous_speed)
                               if d.drive_type == "dol" else np.zeros(COUPLER_PARAMS)
                               for d, s in zip(ds, self.start_step, strict=True)]),
            coupler_state=np.vstack([d.coupler.initial_state() for d in ds]),
            flow_table=np.vstack([d.coupler.flow_table() for d in ds]),
        )
        jam = kernel.Jam(element=int(self.jam_element), step=int(self.jam_step),
                         force=float(self.jam_force))
        events = kernel.Events(
            fill_t=self.fill_t, fill_v=self.fill_v, supply_t=self.supply_t,
            supply_v=self.supply_v, jam=jam, loading=self.loading, surges=self.surges,
        )
        return chain, drives, events

    @property
    def modern(self) -> bool:
        """A converter or CST drive or a polygon effect: the kernel runs their code."""
        return any(d.drive_type != "dol" or d.teeth > 0 for d in self.drives) or self.idler[0] > 0

    def sprocket_table(self) -> np.ndarray:
        """(2, SPROCKET_PARAMS): the head's and the tail's sprocket for the polygon effect,
        teeth 0 when round; the rotating mass is all the mass the drives reflect there."""
        table = np.zeros((2, SPROCKET_PARAMS))
        for end, e in enumerate((0, self.elements // 2)):
            on = [d for d in self.drives if d.element == e]
            if on and on[0].teeth > 0:
                table[end, SP_TEETH] = on[0].teeth
                table[end, SP_RADIUS] = on[0].radius
                table[end, SP_ROTATING_MASS] = sum(d.reflected_mass(self.coupled) for d in on)
            elif not on and end == 1 and self.idler[0] > 0:  # an idler: only its own inertia
                table[end, SP_TEETH], table[end, SP_RADIUS], table[end, SP_ROTATING_MASS] = self.idler
        return table

    def event_times(self) -> list[float]:
        """Times of disturbances (jam, trips) in s, as placed on the step grid."""
        times = [int(s) * self.dt for s in self.trip_step if s < self.steps]
        if self.jam_element >= 0:
            times.append(self.jam_step * self.dt)
        return sorted(times)


def upper_fraction(elements: int) -> np.ndarray:
    """Share of each volume that lies on the loaded run: 1, 0, or ½ at the sprockets."""
    frac = np.zeros(elements)
    half = elements // 2
    frac[1:half] = 1.0
    frac[0] = frac[half] = 0.5
    return frac


def pan_share(elements: int, loop_length: float, centre_distance: float) -> np.ndarray:
    """Metres of pan line per metre of chain in each volume: 0 at the sprockets, which carry
    their chain, and the centre distance over the run volumes' length on a run.

    Friction and gravity act where the chain lies in the pans, along the sprocket centre
    distance on each run; the loop is longer by the chain in the drive frames. The total is
    the same at any n.
    """
    half = elements // 2
    share = np.full(elements, centre_distance / ((half - 1) * loop_length / elements))
    share[0] = share[half] = 0.0
    return share


def total_bend_angle_rad(project: Project) -> float:
    """The snaked face's total bend angle θ = 4·arcsin(√(a·sin(α′/2)/(2l))) [rad] (the
    preliminary design's (4) times its length): 0 for a straight face (no advance step or
    pan angle). Raises ValueError naming the fields when the pans cannot follow the step."""
    d = project.design
    argument = d.advance_step_m * math.sin(math.radians(d.max_pan_angle_deg) / 2.0) / (2.0 * d.pan_length_m)
    if not 0.0 <= argument <= 1.0:
        raise ValueError(
            f"design.advance_step_m = {d.advance_step_m:g}, design.max_pan_angle_deg = "
            f"{d.max_pan_angle_deg:g}, design.pan_length_m = {d.pan_length_m:g}: a·sin(α′/2)/(2 l) = "
            f"{argument:.3g} must lie in 0…1 (the advance step is too large for the pans to follow)")
    return 4.0 * math.asin(math.sqrt(argument))


def bend_friction(project: Project, elements: int) -> np.ndarray:
    """Bend friction per N of tension through each volume, μ·α·ℓ [1]: the face's total bend
    angle (:func:`total_bend_angle_rad`) spread evenly along each run's pan line (the
    sprocket centre distance), α = θ/C per m, over the pan line ℓ·pan under the volume, with
    the design's bend friction μ; 0 at the sprockets, which carry their chain, and all 0 on a
    straight face. Each run then meets dT/ds = C + μ·α·T, as the preliminary design has it."""
    conveyor = project.conveyor
    alpha = total_bend_angle_rad(project) / conveyor.sprocket_centre_distance_m
    pan = pan_share(elements, conveyor.chain_loop_length_m, conveyor.sprocket_centre_distance_m)
    return np.asarray(project.design.mu_bend * alpha * (conveyor.chain_loop_length_m / elements) * pan)


def face_position(elements: int, face_length: float) -> np.ndarray:
    """Distance of each volume's centre from the head along the face, m."""
    half = elements // 2
    pitch = face_length / half
    idx = np.arange(elements)
    return np.where(idx <= half, idx, elements - idx) * pitch


class _Loop(NamedTuple):
    """Per-volume properties of the chain loop and its load, before the drives are added."""

    ell: float  # m, volume length
    bulk: float  # kg/m on the loaded run
    lay: np.ndarray  # rad
    pan: np.ndarray  # m of pan line per m of chain, see pan_share
    chain_mass: np.ndarray  # kg
    normal: np.ndarray  # N
    f_static: np.ndarray  # N
    f_sliding: np.ndarray  # N
    f_gravity: np.ndarray  # N
    f_viscous: np.ndarray  # N·s/m
    carry: np.ndarray  # m, loaded length of each volume


def assemble(
    project: Project,
    scenario: Scenario,
    elements: int | None = None,
    step_scale: float = 1.0,
) -> AssembledModel:
    """Build the solver's arrays. ``elements`` overrides the project's n; ``step_scale``
    multiplies the automatic time step (convergence studies use ½)."""
    n = project.discretisation.elements if elements is None else elements
    if n % 2 or not 8 <= n <= 2000:
        raise ValueError(f"elements = {n}: must be even, from 8 to 2000")
    loop = _loop(project, scenario, n)
    drives = _drives(project, n)
    coupled = scenario.couplers
    mass = loop.chain_mass.copy()
    for drive in drives:
        mass[drive.element] += drive.reflected_mass(coupled)
    idler_polygon = (0, 0.0, 0.0)
    if project.layout[1] == 0:  # the tail idler of a head-only conveyor turns with the chain
        idler = project.tail_sprocket
        mass[n // 2] += idler.inertia_kgm2 / idler.pitch_radius_m**2
        if idler.polygon_effect:
            idler_polygon = (idler.teeth, idler.pitch_radius_m, idler.inertia_kgm2 / idler.pitch_radius_m**2)

    k = np.full(n, project.chain.axial_stiffness_MN * 1e6 / loop.ell)
    # Damping from a damping ratio of each spring on the reduced mass of the pair it joins.
    behind = np.roll(mass, -1)
    reduced = mass * behind / (mass + behind)
    zeta = project.chain.damping_ratio
    c = 2.0 * zeta * np.sqrt(k * reduced)
    rest = np.full(n, scenario.pretension_kN * 1e3) / k

    twin = tensioning.twin_inputs(project, scenario.pretension_kN * 1e3, k, c, loop.ell, loop.chain_mass)
    # A stiffer strand on half the mass sets the chain's limit (equal halves: k itself).
    k_step = np.maximum(k, twin.stiffness.max(axis=0) * 2.0) if twin.on else k
    more = {"tensioner": tensioning.tail_step_limit(project, scenario, k), "polygon": None}
    if idler_polygon[0] and drives:
        # A link pitch of the idler (2z links per turn) at the chain speed of the head motor's
        # synchronous speed.
        head = drives[0]
        speed = head.motor.synchronous_speed / head.gearbox.ratio * head.radius
        more["polygon"] = math.pi * idler_polygon[1] / (idler_polygon[0] * speed) / POLYGON_STEPS
    limits = _step_limits(k_step, loop.chain_mass, zeta, drives, coupled, more)
    dt, stride = _time_step(limits, scenario.output_interval_s, step_scale)
    step_limit = min(limits, key=limits.__getitem__)
    events = _events(project, scenario, n, dt)
    tail = tensioning.tail_inputs(project, scenario, rest, twin, events["jam_step"], dt)
    loading, surges = _loading(scenario, project.conveyor.sprocket_centre_distance_m, n,
                               lambda t: round(t / dt), dt)
    return AssembledModel(
        scenario=scenario, elements=n, volume_length=loop.ell, bulk_per_m=loop.bulk,
        chain_mass=loop.chain_mass, mass=mass, stiffness=k, damping=c, rest_stretch=rest,
        f_static=loop.f_static, f_sliding=loop.f_sliding, f_viscous=loop.f_viscous,
        f_gravity=loop.f_gravity, normal_force=loop.normal,
        stick_band=project.friction.stick_band_m_s, drives=drives, coupled=coupled, dt=dt,
        stride=stride, steps=round(scenario.duration_s / dt),
        substeps=max(1, math.ceil(dt / DQ_SUBSTEP_S - 1e-9)), **events,
        bulk=loop.carry * loop.bulk, bulk_coef=_bulk_coefficients(project, loop, mass),
        loading=loading, surges=surges, tail=tail, twin=twin, lay_angle=loop.lay,
        bend=bend_friction(project, n), step_limit=step_limit, idler=idler_polygon,
    )


def _loop(project: Project, scenario: Scenario, n: int) -> _Loop:
    """Mass, friction and gravity of each of the n volumes with the scenario's load."""
    conveyor, chain, friction = project.conveyor, project.chain, project.friction
    ell = conveyor.chain_loop_length_m / n
    upper = upper_fraction(n)
    lower = 1.0 - upper
    bulk = project.material.bulk_mass_per_m_kg if scenario.load == "full" else 0.0

    pos = face_position(n, conveyor.sprocket_centre_distance_m)
    lay = np.radians(
        conveyor.installation_angle_deg
        + conveyor.lay_angle_amplitude_deg
        * np.sin(2.0 * math.pi * conveyor.lay_angle_waves * pos / conveyor.sprocket_centre_distance_m)
    )
    chain_mass = ell * (chain.mass_per_m_kg + upper * bulk)
    pan = pan_share(n, conveyor.chain_loop_length_m, conveyor.sprocket_centre_distance_m)
    normal = pan * chain_mass * GRAVITY * np.cos(lay)
    loaded_normal = pan * ell * upper * (chain.mass_per_m_kg + bulk) * GRAVITY * np.cos(lay)
    unloaded_normal = normal - loaded_normal
    f_static = friction.loaded.static * loaded_normal + friction.unloaded.static * unloaded_normal
    f_sliding = friction.loaded.sliding * loaded_normal + friction.unloaded.sliding * unloaded_normal
    # The loaded run climbs toward the head when the angle is positive; the return run descends.
    f_gravity = GRAVITY * np.sin(lay) * pan * ell * (
        -upper * (chain.mass_per_m_kg + bulk) + lower * chain.mass_per_m_kg
    )
    f_viscous = friction.viscous_Ns_m_per_t * pan * chain_mass / 1000.0
    return _Loop(ell=ell, bulk=bulk, lay=lay, pan=pan, chain_mass=chain_mass, normal=normal,
                 f_static=f_static, f_sliding=f_sliding, f_gravity=f_gravity, f_viscous=f_viscous,
                 carry=ell * upper)


def _events(project: Project, scenario: Scenario, n: int, dt: float) -> dict[str, Any]:
    """Starts, trips, the jam, the filling and supply schedules, placed on the step grid of
    dt s: the AssembledModel fields of the same names."""

    def to_step(t: float) -> int:
        return round(t / dt)

    start = np.array([to_step(s) for s in scenario.start_delay_s], dtype=np.int64)
    names = project.drive_names
    trip = np.full(len(names), np.iinfo(np.int64).max // 4, dtype=np.int64)
    for tr in scenario.trips:
        which = names.index(tr.drive)
        trip[which] = min(trip[which], to_step(tr.time_s))
    jam_elem, jam_step, jam_force = -1, 0, 0.0
    if scenario.jam is not None:
        # The jam is a place on the loop: the volume nearest to it for this n.
        jam = scenario.jam
        try:
            jam_elem = volume_at(jam.run, jam.position_m, n, project.conveyor.sprocket_centre_distance_m)
        except ValueError as exc:
            raise ValueError(f"jam.{exc}") from None
        jam_step = to_step(scenario.jam.time_s)
        jam_force = scenario.jam.stopping_force_kN * 1e3
    supply_t, supply_v = np.zeros(0), np.zeros(0)
    if scenario.voltage_dip is not None:
        dip = scenario.voltage_dip
        start_dip, end_dip = to_step(dip.time_s) * dt, to_step(dip.time_s + dip.duration_s) * dt
        supply_t = np.array([start_dip, start_dip, end_dip, end_dip])
        supply_v = np.array([1.0, dip.remaining, dip.remaining, 1.0])
    return {
        "start_step": start, "trip_step": trip,
        "jam_element": jam_elem, "jam_step": jam_step, "jam_force": jam_force,
        "fill_t": np.array([p.time_s for p in scenario.filling], dtype=float),
        "fill_v": np.array([p.fill for p in scenario.filling], dtype=float),
        "supply_t": supply_t, "supply_v": supply_v,
    }


def _bulk_coefficients(project: Project, loop: _Loop, mass: np.ndarray) -> np.ndarray:
    """(kernel.BULK_ROWS, n): how mass, friction and gravity of each volume grow with its
    bulk (per kg carried), from their values with the scenario's initial load."""
    friction, carry, bulk = project.friction, loop.carry, loop.bulk
    g_cos, g_sin = GRAVITY * np.cos(loop.lay), GRAVITY * np.sin(loop.lay)
    coef = np.zeros((kernel.BULK_ROWS, carry.shape[0]))
    coef[kernel.B_CARRY] = carry
    coef[kernel.B_BASE_MASS] = mass - carry * bulk
    pan = np.where(carry > 0, loop.pan, 0.0)  # pan line under the loaded part of a volume
    coef[kernel.B_FS_KG] = pan * friction.loaded.static * g_cos
    coef[kernel.B_FC_KG] = pan * friction.loaded.sliding * g_cos
    coef[kernel.B_FG_KG] = -pan * g_sin
    coef[kernel.B_FV_KG] = pan * friction.viscous_Ns_m_per_t / 1000.0
    coef[kernel.B_FS] = loop.f_static - coef[kernel.B_FS_KG] * carry * bulk
    coef[kernel.B_FC] = loop.f_sliding - coef[kernel.B_FC_KG] * carry * bulk
    coef[kernel.B_FG] = loop.f_gravity - coef[kernel.B_FG_KG] * carry * bulk
    coef[kernel.B_FV] = loop.f_viscous - coef[kernel.B_FV_KG] * carry * bulk
    coef[kernel.B_FEED] = carry / carry.sum()
    return coef


def _loading(
    scenario: Scenario, face: float, n: int, to_step: Callable[[float], int], dt: float
) -> tuple[np.ndarray, np.ndarray]:
    """The kernel's loading parameters (SI), followed by a duty cycle's cuts, and the surge
    table; times placed on the step grid."""
    spec = scenario.loading
    mode = {"constant": kernel.LOAD_CONSTANT, "uniform": kernel.LOAD_UNIFORM,
            "shearer": kernel.LOAD_SHEARER}[spec.mode]
    loading = np.zeros(kernel.LOADING_PARAMS)
    loading[kernel.L_MODE] = mode
    loading[kernel.L_RATE] = spec.feed_t_h / 3.6  # t/h → kg/s
    loading[kernel.L_START] = to_step(spec.start_s) * dt
    loading[kernel.L_POSITION] = min(spec.shearer_position_m, face)
    loading[kernel.L_SPEED] = spec.shearer_haulage_m_min / 60.0
    loading[kernel.L_DIRECTION] = 1.0 if spec.shearer_direction == "to_tail" else -1.0
    loading[kernel.L_FACE] = face
    loading[kernel.L_PITCH] = face / (n // 2)
    surges = np.array(
        [[to_step(s.time_s) * dt, to_step(s.time_s + s.duration_s) * dt, s.factor] for s in spec.surges],
        dtype=float,
    ).reshape(-1, 3)
    if scenario.duty_cycle is not None:  # its cuts follow the parameters (kernel.D_*)
        cut_table = duty.cuts(spec, scenario.duty_cycle, face, scenario.duration_s,
                              lambda t: to_step(t) * dt)
        loading = np.concatenate([loading, cut_table.ravel()])
    return loading, surges


def _drives(project: Project, n: int) -> tuple[DriveModel, ...]:
    """The project's drives in SI, on the head (volume 0) or the tail sprocket (n/2). The
    drives at one end turn one shaft: its sprocket's inertia goes with the first of them."""
    models, ends = [], set()
    for index, (name, drive) in enumerate(zip(project.drive_names, project.drives, strict=True)):
        model = DqMotor if drive.motor.model == "dq" else SimplifiedMotor
        try:
            motor = model.from_catalog(drive.motor)
        except ValueError as exc:  # the message opens with the motor's field: name the drive too
            raise ValueError(f"drives[{index}].motor.{exc}") from None
        models.append(DriveModel(
            name=name,
            element=0 if drive.end == "head" else n // 2,
            motor=motor,
            coupler=FluidCoupler.from_catalog(drive.coupler),
            gearbox=GearboxModel.from_catalog(drive.gearbox, motor),
            radius=drive.sprocket.pitch_radius_m,
            sprocket_inertia=0.0 if drive.end in ends else drive.sprocket.inertia_kgm2,
            drive_type=drive.drive_type,
            control=control_row(drive, project.drive_names, motor.synchronous_speed,
                                motor.rated_torque, drive.gearbox.total_ratio,
                                drive.sprocket.pitch_radius_m),
            teeth=drive.sprocket.teeth if drive.sprocket.polygon_effect else 0,
        ))
        ends.add(drive.end)
    return tuple(models)


# More steps per stored sample than any run could take (the guard refuses far fewer).
MAX_STRIDE = 1e15


def _step_limits(
    k: np.ndarray, chain_mass: np.ndarray, zeta: float, drives: tuple[DriveModel, ...], coupled: bool,
    more: dict[str, float | None],
) -> dict[str, float]:
    """The largest step each part of the model allows, s, by what sets it (the keys of
    :attr:`AssembledModel.step_limit`); ``more`` adds limits of other parts (None: none)."""
    # Highest mode of a chain of equal springs: ω² = 4k/m on the lightest volume. Symplectic
    # Euler with damping ratio ζ is stable for ω·dt < 2(√(1+ζ²) − ζ).
    omega = math.sqrt(4.0 * float(k.max()) / float(chain_mass.min()))
    limits = {"chain": STEP_SAFETY * 2.0 / omega * (math.sqrt(1.0 + zeta**2) - zeta)}
    # The implicit motor update is stable at any step; accuracy wants its time constant
    # (a rigid drive also turns the coupler's and the gearbox's inertia).
    for d in drives:
        if d.drive_type == "vfd":  # its torque follows the current loop, not the curve
            limits[d.name] = float(d.control[K_LAG])
            continue
        extra = d.coupler.impeller_inertia if d.drive_type == "dol" else 0.0
        if d.rigid(coupled):
            extra += d.coupler.turbine_inertia + d.gearbox.inertia
        limits[d.name] = d.motor.time_constant(extra)
    if any(isinstance(d.motor, DqMotor) for d in drives):
        limits["dq"] = DQ_MAX_STEP_S
    if polygon := [d for d in drives if d.teeth]:
        # A link pitch (2z links per turn) at the sprocket's speed with the motor at
        # synchronous speed, in steps.
        limits["polygon"] = min(math.pi * d.gearbox.ratio / (d.teeth * d.motor.synchronous_speed)
                                for d in polygon) / POLYGON_STEPS
    for name, limit in more.items():  # a moving tail frame, a polygonal idler
        if limit is not None:
            limits[name] = min(limit, limits.get(name, math.inf))
    return limits


def _time_step(limits: dict[str, float], output_interval: float, step_scale: float) -> tuple[float, int]:
    """The step from the parts' ``limits`` (:func:`_step_limits`), fitted so that the output
    interval is a whole number of steps. Returns (dt in s, steps per sample)."""
    dt = min(limits.values()) * step_scale
    # A vanishing limit (a denormal inertia or mass) must reach the run guard as a huge step
    # count that names its fields, not fail here dividing by zero.
    ratio = output_interval / dt if dt > 0.0 else math.inf
    stride = max(1, math.ceil(min(ratio, MAX_STRIDE) - 1e-9))
    return output_interval / stride, stride
