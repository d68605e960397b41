"""Power-train components, reduced from catalog data to the few numbers the solver needs.

Each class turns one part of the project document into SI parameters once, before the
integration; the compiled kernel (:mod:`afc_studio.engine.kernel`) evaluates them.
Equation numbers are the paper's, as in ``docs/model.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from afc_studio.engine.dq_motor import DqMotor
from afc_studio.engine.drive_kernels import (
    COUPLER_PARAMS,
    COUPLER_STATES,
    CP_ALPHA,
    CP_DRAIN_DELAY,
    CP_DRAIN_RATE,
    CP_FILL_RATE,
    CP_HIGH,
    CP_HOLD_STEP,
    CP_INITIAL,
    CP_LOW,
    CP_MIN_FILL,
    CP_ON,
    CP_REFILL_DELAY,
    CP_SIGNAL,
    CP_START_SPEED,
    CS_FILL,
    MOTOR_PARAMS,
    MOTOR_SIMPLIFIED,
    SIGNAL_NONE,
    SIGNAL_SLIP,
    SIGNAL_TORQUE,
)
from afc_studio.project.model import Coupler, FillControl, Gearbox, Motor

COUPLER_TABLE_POINTS = 2001


@dataclass(frozen=True)
class SimplifiedMotor:
    """Catalog-data motor, (18)–(27): Kloss curve with a skin-effect branch for start-up.

    Speeds in rad/s (mechanical), torques in N·m, slips dimensionless.
    """

    synchronous_speed: float
    rated_torque: float
    rated_slip: float
    breakdown_slip: float
    breakdown_torque: float
    slot_depth_factor: float
    start_critical_slip: float
    start_critical_torque: float
    rated_power: float
    inertia: float

    @classmethod
    def from_catalog(cls, motor: Motor) -> SimplifiedMotor:
        n0 = motor.synchronous_speed_rpm
        s_n = (n0 - motor.rated_speed_rpm) / n0
        lam_m = motor.breakdown_torque_ratio
        s_m = s_n * (lam_m + math.sqrt(lam_m**2 - 1.0))  # (21)
        t_m = lam_m * motor.rated_torque_Nm
        h = solve_slot_depth_factor(s_m, t_m, motor.starting_torque_ratio * motor.rated_torque_Nm)
        return cls(
            synchronous_speed=n0 * math.pi / 30.0,
            rated_torque=motor.rated_torque_Nm,
            rated_slip=s_n,
            breakdown_slip=s_m,
            breakdown_torque=t_m,
            slot_depth_factor=h,
            start_critical_slip=2.0 / 3.0 * h * h * s_m,
            start_critical_torque=2.0 / 3.0 * h * t_m,
            rated_power=motor.rated_power_kW * 1e3,
            inertia=motor.rotor_inertia_kgm2,
        )

    def params(self) -> np.ndarray:
        """The kernel's parameter row (see ``drive_kernels.motor_torque``)."""
        row = np.zeros(MOTOR_PARAMS)
        row[:6] = (
            MOTOR_SIMPLIFIED,
            self.synchronous_speed,
            self.breakdown_slip,
            self.breakdown_torque,
            self.start_critical_slip,
            self.start_critical_torque,
        )
        return row

    def torque(self, speed: float | np.ndarray) -> np.ndarray:
        """Electromagnetic torque in N·m at mechanical speed(s) in rad/s (vectorised)."""
        s = (self.synchronous_speed - np.asarray(speed, dtype=float)) / self.synchronous_speed
        return simplified_torque(
            s, self.breakdown_slip, self.breakdown_torque,
            self.start_critical_slip, self.start_critical_torque,
        )

    def time_constant(self, extra_inertia: float = 0.0) -> float:
        """Mechanical time constant (J + extra)/(dT/dω) near synchronous speed, in s."""
        slope = 2.0 * self.breakdown_torque / (self.breakdown_slip * self.synchronous_speed)
        return (self.inertia + extra_inertia) / slope


def simplified_torque(
    s: np.ndarray | float, s_m: float, t_m: float, s_m1: float, t_m1: float
) -> np.ndarray:
    """Torque of the simplified model at slip ``s`` (18), (26); s > 1 keeps the locked-rotor torque."""
    s = np.minimum(np.asarray(s, dtype=float), 1.0)
    frac = np.clip((s - s_m) / (1.0 - s_m), 0.0, None)
    t_c = np.where(s > s_m, t_m + (t_m1 - t_m) * frac, t_m)
    s_c = np.where(s > s_m, s_m + (s_m1 - s_m) * frac, s_m)
    with np.errstate(divide="ignore", invalid="ignore"):
        torque = 2.0 * t_c / (s_c / s + s / s_c)
    return np.where(s == 0.0, 0.0, torque)


def solve_slot_depth_factor(s_m: float, t_m: float, t_start: float) -> float:
    """The rotor-slot depth factor h with T(s=1) = t_start, on the branch s_m1 < 1.

    T(1) = 2 T_m1 / (s_m1 + 1/s_m1) with T_m1 = 2/3·h·T_m and s_m1 = 2/3·h²·s_m rises
    monotonically with h while s_m1 < 1, so bisection finds the one root.
    """

    def start_torque(h: float) -> float:
        s_m1 = 2.0 / 3.0 * h * h * s_m
        return 2.0 * (2.0 / 3.0 * h * t_m) / (s_m1 + 1.0 / s_m1)

    lo, hi = 1e-6, math.sqrt(1.5 / s_m)  # hi: s_m1 = 1, the end of the admissible branch
    if not start_torque(lo) < t_start < start_torque(hi):
        raise ValueError(
            f"starting_torque_ratio: a starting torque of {t_start:.0f} N·m cannot be reached "
            f"with breakdown torque {t_m:.0f} N·m at slip {s_m:.4f} (allowed up to "
            f"{start_torque(hi):.0f} N·m)"
        )
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if start_torque(mid) < t_start:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


@dataclass(frozen=True)
class FluidCoupler:
    """Hydrodynamic coupler (28)–(32): T = λ(i)·ρ·D⁵·ω_in², i = ω_turbine/ω_impeller.

    λ is sampled from a monotone (PCHIP) interpolation of the catalog table onto a fine
    uniform grid, which the kernel reads with linear interpolation: monotone, and cheap.
    """

    size_factor: float  # ρ·D⁵ in kg·m²
    impeller_inertia: float
    turbine_inertia: float
    table: np.ndarray  # λ at i = 0 … 1, COUPLER_TABLE_POINTS values
    flow_time_constant: float = 0.0  # s, the circulating flow's lag (0: static)
    fill_control: FillControl | None = None  # valves and controller (None: constant fill)

    @classmethod
    def from_catalog(cls, coupler: Coupler) -> FluidCoupler:
        grid = np.linspace(0.0, 1.0, COUPLER_TABLE_POINTS)
        table = np.clip(pchip(coupler.speed_ratio, coupler.torque_coefficient, grid), 0.0, None)
        table[-1] = 0.0  # exactly no torque without slip (the spline leaves ~1e-16)
        return cls(
            size_factor=coupler.fluid_density_kg_m3 * coupler.diameter_m**5,
            impeller_inertia=coupler.impeller_inertia_kgm2,
            turbine_inertia=coupler.turbine_inertia_kgm2,
            table=table,
            flow_time_constant=coupler.flow_time_constant_s,
            fill_control=coupler.control,
        )

    @property
    def dynamic(self) -> bool:
        """The kernel runs the coupler's own states: a fill control, or a lagging flow."""
        return self.fill_control is not None or self.flow_time_constant > 0.0

    def flow_table(self) -> np.ndarray:
        """h(i) = λ(i)/√(1 − i²) on the table's grid (the torque per unit of circulating flow,
        :func:`~afc_studio.engine.drive_kernels.flow_torque`); at i = 1, where both vanish,
        the line through the two points before (exact for the one-dimensional family)."""
        grid = np.linspace(0.0, 1.0, self.table.shape[0])
        head = np.zeros_like(self.table)
        head[:-1] = self.table[:-1] / np.sqrt(1.0 - grid[:-1] ** 2)
        head[-1] = 2.0 * head[-2] - head[-3]
        return head

    def control_row(self, dt: float, start_step: int, synchronous_speed: float) -> np.ndarray:
        """The kernel's settings row (drive_kernels CP_*) for steps of dt s, the motor switched
        on at ``start_step``, its synchronous speed rad/s."""
        row = np.zeros(COUPLER_PARAMS)
        if not self.dynamic:
            return row
        tau = self.flow_time_constant
        row[CP_ALPHA] = 1.0 if tau == 0.0 else -math.expm1(-dt / tau)
        control = self.fill_control
        if control is None:  # a lagging flow at constant fill
            row[CP_ON] = 1.0
            return row
        row[CP_ON] = 2.0
        row[CP_FILL_RATE], row[CP_DRAIN_RATE] = control.fill_rate_per_s, control.drain_rate_per_s
        row[CP_INITIAL], row[CP_MIN_FILL] = control.initial_fill, control.minimum_fill
        row[CP_HOLD_STEP] = start_step + round(control.start_hold_s / dt)
        row[CP_START_SPEED] = control.start_speed_pct / 100.0 * synchronous_speed
        signals = {"none": SIGNAL_NONE, "transmitted_torque": SIGNAL_TORQUE, "slip": SIGNAL_SLIP}
        row[CP_SIGNAL] = signals[control.limit_signal]
        row[CP_HIGH] = control.limit_pct / 100.0
        row[CP_LOW] = (control.limit_pct - control.hysteresis_pct) / 100.0
        row[CP_DRAIN_DELAY], row[CP_REFILL_DELAY] = control.drain_delay_s, control.refill_delay_s
        return row

    def initial_state(self) -> np.ndarray:
        """The coupler's state at a run's start (drive_kernels CS_*): the fill control's initial
        fill (full without one), no circulating flow, the controller waiting for the start."""
        state = np.zeros(COUPLER_STATES)
        state[CS_FILL] = 1.0 if self.fill_control is None else self.fill_control.initial_fill
        return state

    def torque(self, impeller_speed: float, turbine_speed: float) -> float:
        """Transmitted torque in N·m for speeds in rad/s, at full fill."""
        from afc_studio.engine.drive_kernels import coupler_torque

        return coupler_torque(self.table, self.size_factor, 1.0, impeller_speed, turbine_speed)


# One-dimensional coupling theory (docs/model.md): (r_i/r_o)², the turbine's exit radius over
# the pump's exit radius squared, for the usual torus of a coupling (r_i ≈ r_o/2).
RADIUS_RATIO_SQUARED = 0.25


def one_dimensional_lambda(speed_ratio: float | np.ndarray, stall: float,
                           radius_ratio_squared: float = RADIUS_RATIO_SQUARED) -> np.ndarray:
    """λ(i) = λ(0)·√(1 − i²)·(1 − a·i) of a hydrodynamic coupling at one fill (docs/model.md):
    the circulating flow ∝ √(1 − i²) (centrifugal head against a turbulent loss), each unit of
    it carrying the angular momentum r_o²·ω_p − r_i²·ω_t = r_o²·ω_p·(1 − a·i), a = (r_i/r_o)²."""
    i = np.asarray(speed_ratio, dtype=float)
    return np.asarray(stall * np.sqrt(np.clip(1.0 - i * i, 0.0, None)) * (1.0 - radius_ratio_squared * i))


# Share of a gearbox's rated loss that does not depend on the load (oil churning, seals,
# bearing drag): about a fifth for an oil-bath planetary gearbox at rated speed (the default
# of the project's gearbox.no_load_loss_share).
NO_LOAD_LOSS_SHARE = 0.2
# The load-dependent loss fades out within this share of rated speed of standstill.
LOSS_SPEED_BAND = 0.01


@dataclass(frozen=True)
class GearboxModel:
    """Multi-stage gearbox reduced to its input shaft, (33)–(37), with a loss law.

    The catalog's efficiency η holds at rated load and speed. With the ``load`` law (the
    default) most of the loss is tooth and bearing friction, in proportion to the transmitted
    torque (so η holds at any load), and the gearbox's ``no_load_loss_share`` (a fifth by
    default) is drag that does not depend on the load, in proportion to speed. The ``viscous``
    law is the paper's (38), c_eq = (1 − η)·T_N/ω_N: the whole rated loss on the speed as
    viscous damping, 9 % of the power at a third of rated load, where a gearbox of η = 0.97
    loses about 4 % by the load law.
    """

    ratio: float
    inertia: float  # J_eq referred to the input shaft, kg·m²
    load_loss: float  # loss per N·m transmitted, 1
    no_load_damping: float  # N·m·s/rad at the input shaft
    loss_band: float  # rad/s at the input shaft

    @classmethod
    def from_catalog(cls, gearbox: Gearbox, motor: SimplifiedMotor | DqMotor) -> GearboxModel:
        rated_speed = motor.synchronous_speed * (1.0 - motor.rated_slip)
        loss = 1.0 - gearbox.efficiency
        share = 1.0 if gearbox.loss_law == "viscous" else gearbox.no_load_loss_share
        return cls(
            ratio=gearbox.total_ratio,
            inertia=equivalent_inertia(gearbox.stage_ratios, gearbox.shaft_inertias_kgm2),
            load_loss=(1.0 - share) * loss,
            no_load_damping=share * loss * motor.rated_torque / rated_speed,
            loss_band=LOSS_SPEED_BAND * rated_speed,
        )

    def output(self, torque: float | np.ndarray, speed: float | np.ndarray) -> np.ndarray:
        """Torque passed on (N·m at the input shaft) for input torque (N·m) and speed (rad/s),
        the same law as the kernel's ``gearbox_output``."""
        t, w = np.asarray(torque, dtype=float), np.asarray(speed, dtype=float)
        return np.asarray(
            t - self.load_loss * np.abs(t) * np.tanh(w / self.loss_band) - self.no_load_damping * w
        )


def equivalent_inertia(stage_ratios: list[float], shaft_inertias: list[float]) -> float:
    """(33) J_eq = J_1 + Σ J_k / (N_12·…·N_(k−1)k)², in kg·m² at the input shaft."""
    total, ratio = shaft_inertias[0], 1.0
    for stage, inertia in zip(stage_ratios, shaft_inertias[1:], strict=True):
        ratio *= stage
        total += inertia / ratio**2
    return total


def pchip(x: list[float] | np.ndarray, y: list[float] | np.ndarray, at: np.ndarray) -> np.ndarray:
    """Monotone piecewise-cubic (Fritsch–Carlson) interpolation, as SciPy's PchipInterpolator.

    Written out here because importing scipy.interpolate costs a third of a second at every
    start of the command line; the tests check it against SciPy's implementation.
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    h = np.diff(x)
    delta = np.diff(y) / h
    d = np.zeros_like(y)
    # Interior: weighted harmonic mean of the neighbouring slopes, zero at a local extremum.
    w1, w2 = 2 * h[1:] + h[:-1], h[1:] + 2 * h[:-1]
    same = (np.sign(delta[:-1]) * np.sign(delta[1:])) > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        harmonic = (w1 + w2) / (w1 / delta[:-1] + w2 / delta[1:])
    d[1:-1] = np.where(same, harmonic, 0.0)
    d[0] = _pchip_end(h[0], h[1], delta[0], delta[1])
    d[-1] = _pchip_end(h[-1], h[-2], delta[-1], delta[-2])
    k = np.clip(np.searchsorted(x, at, side="right") - 1, 0, len(x) - 2)
    t = (at - x[k]) / h[k]
    interpolated: np.ndarray = (
        (2 * t**3 - 3 * t**2 + 1) * y[k]
        + (t**3 - 2 * t**2 + t) * h[k] * d[k]
        + (-2 * t**3 + 3 * t**2) * y[k + 1]
        + (t**3 - t**2) * h[k] * d[k + 1]
    )
    return interpolated


def _pchip_end(h0: float, h1: float, m0: float, m1: float) -> float:
    """Shape-preserving one-sided end slope (SciPy's ``_edge_case``)."""
    d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1)
    if np.sign(d) != np.sign(m0):
        return 0.0
    if np.sign(m0) != np.sign(m1) and abs(d) > abs(3 * m0):
        return 3 * m0
    return float(d)


# -- nameplate figures the design and the report state --------------------------------------

def stall_torque_Nm(coupler: Coupler, impeller_speed_rpm: float) -> float:
    """λ(0)·ρ·D⁵·ω² [N·m]: the torque a full coupler passes with its turbine held."""
    omega = impeller_speed_rpm * math.pi / 30.0
    return coupler.torque_coefficient[0] * coupler.fluid_density_kg_m3 * coupler.diameter_m**5 * omega**2


def rated_chain_speed_m_s(motor_speed_rpm: float, total_ratio: float, pitch_radius_m: float) -> float:
    """V = ω·r/N_eq [m/s]: the chain speed at ``motor_speed_rpm`` without coupler slip."""
    return motor_speed_rpm * math.pi / 30.0 / total_ratio * pitch_radius_m
