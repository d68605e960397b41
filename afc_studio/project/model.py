"""The project document: every parameter of one conveyor design and its scenarios.

Field names carry their unit (``rated_power_kW``); the unit and a description also sit in
each field's metadata so forms and error messages can show them. The component fields the
catalog shares are typed with :mod:`afc_studio.project.fields`. Values are the engineering
units of catalogs and data sheets; the engine converts to SI once, in
:mod:`afc_studio.engine.assembly`.
"""

from __future__ import annotations

import math
import re
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator, model_validator

from afc_studio.project import consistency
from afc_studio.project import fields as f
from afc_studio.project.calibration import Calibration
from afc_studio.project.calibration import element_problems as calibration_element_problems
from afc_studio.project.drive_types import CstSettings, DriveType, VfdSettings
from afc_studio.project.fields import allowed_range as allowed_range
from afc_studio.project.fields import field_bounds as field_bounds
from afc_studio.project.fields import field_unit as field_unit
from afc_studio.project.fields import quantity
from afc_studio.project.study import Studies

SCHEMA_VERSION = 4
SELECTION_PART = re.compile(r"chain|(head|tail)\.(motor|coupler|gearbox|sprocket)")
"""A part stage 1's selection lets the user choose (:attr:`Project.selection_choices`)."""


# Free texts that may hold line breaks; every other text (names) holds no control character.
FREE_TEXTS = ("notes", "description")
# The stated maximum of every time in a scenario [s], also the longest duration_s: a day, so
# that a day of shifts is one scenario (the run guard decides what a long run costs).
MAX_TIME_S = 24 * 3600.0
# A duty cycle's segments per cycle and most repeats of it.
MAX_DUTY_SEGMENTS = 20
MAX_DUTY_REPEATS = 10_000
# Most drives a conveyor may have (e.g. 3 + 3 on the largest faces).
MAX_DRIVES = 6
DriveEnd = Literal["head", "tail"]


class Document(BaseModel):
    """Base of every part of the project: unknown fields are errors, assignments validate.

    Strict, as a JSON document needs: no true for a number, no "1" for a number or true, no
    2.5 for a whole number (an integer is a valid real); NaN and ±∞ are refused by field name.
    """

    model_config = ConfigDict(extra="forbid", validate_assignment=True, strict=True,
                              allow_inf_nan=False)

    @field_validator("*", mode="after")
    @classmethod
    def _printable(cls, value: Any, info: ValidationInfo) -> Any:
        if isinstance(value, str) and (problem := f.control_problem(
                str(info.field_name), value, free_text=info.field_name in FREE_TEXTS)):
            raise ValueError(problem)
        return value


class Conveyor(Document):
    type_name: str = Field("SGZ1000/2000", description="Conveyor type designation")
    conveying_length_m: float = quantity(299.0, "m", "Conveying length along the face", gt=0, le=1000)
    sprocket_centre_distance_m: float = quantity(
        280.0, "m", "Distance between head and tail sprocket centres (follows length − overhangs)",
        gt=0, le=1000
    )
    chain_loop_length_m: float = quantity(
        602.0, "m", "Length of the closed chain loop (follows 2 × centres + wraps + extra)", gt=0, le=2500
    )
    installation_angle_deg: float = quantity(
        0.0, "°", "Mean inclination of the face; > 0 climbs toward the head", ge=-30, le=30
    )
    lay_angle_amplitude_deg: float = quantity(
        5.0, "°", "Amplitude of the pan line's undulation about the mean angle", ge=0, le=20
    )
    lay_angle_waves: float = quantity(
        1.0, "1", "Number of full undulation waves along the face", ge=0, le=50
    )
    # The geometry's inputs; the centre distance and loop above follow from them
    # (afc_studio.project.consistency).
    head_overhang_m: float = quantity(
        consistency.DEFAULT_OVERHANG_M, "m",
        "Head overhang: conveying length beyond the head sprocket centre", ge=-100, le=100
    )
    tail_overhang_m: float = quantity(
        consistency.DEFAULT_OVERHANG_M, "m",
        "Tail overhang: conveying length beyond the tail sprocket centre", ge=-100, le=100
    )
    chain_extra_length_m: float = quantity(
        consistency.DEFAULT_EXTRA_M, "m",
        "Extra chain in the loop beyond 2 × centre distance + sprocket wraps (slack at the drives)",
        ge=-100, le=1000,
    )


class Material(Document):
    bulk_mass_per_m_kg: float = quantity(
        461.5, "kg/m", "Bulk mass per metre of the loaded run at full load", ge=0, le=5000
    )
    bulk_density_t_m3: float = quantity(1.0, "t/m³", "Loose bulk density of the coal", gt=0, le=3)
    loading_coefficient: float = quantity(
        0.9, "1", "Loading coefficient ψ of the chute cross-section", ge=0.3, le=1.0
    )
    bulk_thickness_m: float = quantity(0.441, "m", "Height of the bulk on the pans", gt=0, le=2)


class DesignInputs(Document):
    """Stage-1 inputs of the preliminary design (section 1 of the model); its targets are among
    the project's :class:`Objectives`. The face's snake (advance step, pan angle, pan length and
    the bend friction μ) also sets the dynamic model's bend friction."""

    chute_area_m2: float = quantity(
        0.2, "m²", "Usable chute cross-section for the bulk", gt=0, le=5
    )
    mu_loaded: float = quantity(0.4, "1", "Resistance coefficient μ0 of the loaded run", ge=0, le=2)
    mu_unloaded: float = quantity(0.3, "1", "Resistance coefficient μx of the return run", ge=0, le=2)
    mu_bend: float = quantity(0.4, "1", "Friction μ between chain/bulk and chute in bends", ge=0, le=2)
    advance_step_m: float = quantity(0.8, "m", "Advance step a of the face per push-over", ge=0, le=5)
    max_pan_angle_deg: float = quantity(1.0, "°", "Maximum angle α′ between adjacent pans", ge=0, le=10)
    pan_length_m: float = quantity(1.75, "m", "Length l of one line pan", gt=0, le=5)
    power_ratio_K: float = quantity(1.0, "1", "Power ratio K = P_head / P_tail", gt=0, le=20)
    drive_efficiency: float = quantity(0.85, "1", "Overall drive efficiency η", gt=0, le=1)
    power_margin: float = quantity(1.2, "1", "Installed / demanded power per drive", ge=1, le=5)


class DqParameters(Document):
    """Per-phase equivalent circuit (star), referred to the stator, reactances at rated frequency."""

    stator_resistance_ohm: float = quantity(0.06, "Ω", "Stator resistance R_s", gt=0, le=100)
    rotor_resistance_ohm: float = quantity(0.06, "Ω", "Rotor resistance R_r′", gt=0, le=100)
    stator_leakage_reactance_ohm: float = quantity(0.9, "Ω", "Stator leakage reactance X_σs", gt=0, le=1000)
    rotor_leakage_reactance_ohm: float = quantity(0.9, "Ω", "Rotor leakage reactance X_σr′", gt=0, le=1000)
    magnetizing_reactance_ohm: float = quantity(40.0, "Ω", "Magnetizing reactance X_m", gt=0, le=10000)
    rotor_resistance_standstill_ratio: float = quantity(
        1.0, "1", "Rotor resistance at standstill / at zero slip (deep-bar skin effect, linear in slip)",
        ge=1, le=50,
    )


class Motor(Document):
    name: str = Field("YBSS2-1000G", description="Catalog designation")
    model: Literal["simplified", "dq"] = Field(
        "simplified",
        description="Motor model: 'simplified' (catalog torque curve) or 'dq' (two-axis electrical)",
    )
    dq: DqParameters | None = Field(
        None, description="Equivalent circuit of the dq model; empty = estimated from the nameplate"
    )
    rated_power_kW: f.RatedPowerKW = 1000.0
    rated_speed_rpm: f.RatedSpeedRpm = 1489.0
    rated_torque_Nm: f.RatedTorqueNm = 6410.0
    line_voltage_V: f.LineVoltageV = 3300.0
    frequency_Hz: f.FrequencyHz = 50.0
    pole_pairs: f.PolePairs = 2
    power_factor: f.PowerFactor = 0.89
    efficiency: f.MotorEfficiency = 0.95
    breakdown_torque_ratio: f.BreakdownTorqueRatio = 2.5
    starting_torque_ratio: f.StartingTorqueRatio = 1.7
    rotor_inertia_kgm2: f.RotorInertiaKgm2 = 26.0
    rotor_resistance_ohm: f.RotorResistanceOhm = 0.0638

    @property
    def synchronous_speed_rpm(self) -> float:
        """n0 = 60 f / p [r/min]."""
        return f.synchronous_speed_rpm(self.frequency_Hz, self.pole_pairs)

    @model_validator(mode="after")
    def _below_synchronous(self) -> Motor:
        if problem := f.below_synchronous(self.rated_speed_rpm, self.frequency_Hz, self.pole_pairs):
            raise ValueError(problem)
        if problems := f.motor_slip_problems(self.rated_speed_rpm, self.frequency_Hz, self.pole_pairs,
                                             self.breakdown_torque_ratio, self.starting_torque_ratio):
            raise ValueError(problems[0])
        return self


class FillingPoint(Document):
    time_s: float = quantity(0.0, "s", "Time of this filling level", ge=0, le=MAX_TIME_S)
    fill: float = quantity(1.0, "1", "Filling level, 1 = full working fill", ge=0, le=1)


class FillControl(Document):
    """A valve-regulated (fill-controlled) coupler's valves and controller (docs/model.md).

    The fill f (0 empty … 1 the working fill) scales the torque, T = f·λ(i)·ρ·D⁵·ω_in². The
    fill valve raises f at ``fill_rate_per_s`` and the drain valve lowers it at
    ``drain_rate_per_s``. Start sequencing: the coupler holds ``initial_fill`` until its motor
    has been on for ``start_hold_s`` and turns at ``start_speed_pct`` of synchronous speed,
    then fills. Limitation: when the measured ``limit_signal`` (transmitted torque as a share
    of the motor's rated torque, or slip) stays above ``limit_pct`` for ``drain_delay_s``, the
    coupler drains until it falls back below it (then holds); when it stays below
    ``limit_pct − hysteresis_pct`` for ``refill_delay_s``, it fills again.
    """

    fill_rate_per_s: float = quantity(0.05, "1/s", "Fill valve: fill gained per second", gt=0, le=10)
    drain_rate_per_s: float = quantity(0.1, "1/s", "Drain valve: fill lost per second", gt=0, le=10)
    initial_fill: float = quantity(0.0, "1", "Fill at the start of a run (0 = empty)", ge=0, le=1)
    minimum_fill: float = quantity(0.0, "1", "Fill the drain valve leaves (residual)", ge=0, lt=1)
    start_hold_s: float = quantity(0.0, "s", "Fill held after the motor's switch-on", ge=0, le=600)
    start_speed_pct: float = quantity(
        0.0, "%", "Motor speed, share of synchronous, before filling starts (0 = none)", ge=0, le=100
    )
    limit_signal: Literal["none", "transmitted_torque", "slip"] = Field(
        "transmitted_torque", description="What the limitation measures: the coupler's "
        "transmitted torque (share of the motor's rated torque), its slip, or none (no limitation)",
    )
    limit_pct: float = quantity(120.0, "%", "Limitation threshold: drain above it", gt=0, le=500)
    hysteresis_pct: float = quantity(
        20.0, "%", "Refill below the threshold less this (same unit as the threshold)", ge=0, le=500
    )
    drain_delay_s: float = quantity(1.0, "s", "Time above the threshold before draining", ge=0, le=600)
    refill_delay_s: float = quantity(5.0, "s", "Time below threshold − hysteresis before refilling",
                                     ge=0, le=3600)

    @model_validator(mode="after")
    def _check(self) -> FillControl:
        if self.minimum_fill > self.initial_fill and self.initial_fill > 0.0:
            raise ValueError(f"initial_fill = {self.initial_fill:g}: must be 0 or at least "
                             f"minimum_fill = {self.minimum_fill:g}")
        if self.hysteresis_pct >= self.limit_pct:
            raise ValueError(f"hysteresis_pct = {self.hysteresis_pct:g}: must be below "
                             f"limit_pct = {self.limit_pct:g} %")
        return self


class Coupler(Document):
    name: str = Field("562DTPKWL2-800", description="Catalog designation")
    diameter_m: f.CouplerDiameterM = 0.517
    fluid_density_kg_m3: f.FluidDensityKgM3 = 1000.0
    impeller_inertia_kgm2: f.ImpellerInertiaKgm2 = 6.92
    turbine_inertia_kgm2: f.TurbineInertiaKgm2 = 2.2
    speed_ratio: f.SpeedRatios
    torque_coefficient: f.TorqueCoefficients
    flow_time_constant_s: float = quantity(
        0.0, "s", "Lag of the circulating flow in the torus (its fluid's inertia); 0 = the "
        "static curve at every instant", ge=0, le=2,
    )
    control: FillControl | None = Field(
        None, description="Valves and controller of a fill-controlled (valve-regulated) coupler; "
        "none = constant fill (the scenario's filling schedule only)",
    )

    @model_validator(mode="after")
    def _check_table(self) -> Coupler:
        if problems := f.torque_table_problems(self.speed_ratio, self.torque_coefficient):
            raise ValueError(problems[0])
        return self


class Gearbox(Document):
    name: str = Field("PKPL-65Z", description="Catalog designation")
    stage_ratios: f.StageRatios
    shaft_inertias_kgm2: f.ShaftInertiasKgm2
    efficiency: f.GearboxEfficiency = 0.97
    loss_law: Literal["load", "viscous"] = Field(
        "load", description="Gearbox loss law: load (a loss in proportion to the torque carried, "
        "plus the no-load share as drag in proportion to speed) or viscous (the paper's (38): the "
        "whole rated loss as damping c_eq = (1 − η)·T_N/ω_N)",
    )
    no_load_loss_share: float = quantity(
        0.2, "1", "Share of the gearbox's rated loss that does not depend on the load (the load law)",
        ge=0, le=1,
    )

    @model_validator(mode="after")
    def _check_shafts(self) -> Gearbox:
        if problem := f.shafts_problem(self.stage_ratios, self.shaft_inertias_kgm2):
            raise ValueError(problem)
        return self

    @property
    def total_ratio(self) -> float:
        return math.prod(self.stage_ratios)


class Sprocket(Document):
    name: str = Field("", description="Catalog designation")
    teeth: f.Teeth = 6
    pitch_radius_m: f.PitchRadiusM = 0.257
    inertia_kgm2: f.SprocketInertiaKgm2 = 60.0
    polygon_effect: bool = Field(
        False, description="Chordal action: the chain speed pulses with the sprocket's angle "
        "over each link pitch, 2z links per turn of z pockets (pitch radius between r·cos(π/2z) and r)",
    )


class Drive(Document):
    """One drive: motor, fluid coupler (or rigid coupling), gearbox, on a sprocket shaft.

    Drives at the same end turn one shaft: their torques add through their own gearboxes, and
    their sprockets are one sprocket (same pitch radius; its inertia is counted once)."""

    end: DriveEnd = Field("head", description="Sprocket shaft the drive turns: head (main gate) or tail")
    end_share: float | None = quantity(
        None, "1", "Share of its end's power (all drives at an end give one, summing to 1; "
        "none = equal shares)", gt=0, le=1,
    )
    motor: Motor = Field(default_factory=Motor)
    coupler: Coupler
    gearbox: Gearbox
    sprocket: Sprocket = Field(default_factory=Sprocket)
    drive_type: DriveType = Field(
        "dol", description="'dol' (motor on the supply, with or without coupler as the scenario "
        "says), 'vfd' (frequency converter) or 'cst' (controlled-start transmission)",
    )
    vfd: VfdSettings | None = Field(None, description="Converter settings; none = the defaults")
    cst: CstSettings | None = Field(None, description="CST clutch settings; none = the defaults")

    @model_validator(mode="after")
    def _simplified_motor(self) -> Drive:
        if self.drive_type == "cst" and self.motor.model == "dq":
            raise ValueError("motor.model = 'dq': a CST drive takes the simplified motor model")
        return self

    @property
    def vfd_settings(self) -> VfdSettings:
        """The converter's settings (the defaults when none are given)."""
        return self.vfd if self.vfd is not None else VfdSettings()

    @property
    def cst_settings(self) -> CstSettings:
        """The CST's settings (the defaults when none are given)."""
        return self.cst if self.cst is not None else CstSettings()

    @property
    def follows(self) -> str | None:
        """Name of the drive this one follows (a VFD or CST follower), else None."""
        if self.drive_type == "vfd":
            return self.vfd_settings.follow or None
        return (self.cst_settings.follow or None) if self.drive_type == "cst" else None


class Strand(Document):
    """One strand of a twin chain: its share of the chain's stiffness and how much longer it is."""

    stiffness_share: float = quantity(
        0.5, "1", "Share of the chain's axial stiffness EA this strand has", gt=0, le=1
    )
    length_offset_pct: float = quantity(
        0.0, "%", "Length beyond the nominal loop (a replaced section, a mismatched pair)", ge=-2, le=2
    )
    wear_elongation_pct: float = quantity(0.0, "%", "Wear elongation of the strand", ge=0, le=5)

    @property
    def extra_length_fraction(self) -> float:
        """How much longer than nominal the strand is, per metre of loop (offset and wear)."""
        return (self.length_offset_pct + self.wear_elongation_pct) / 100.0


class Chain(Document):
    name: str = Field("42x152 twin", description="Chain designation")
    link_diameter_mm: f.LinkDiameterMm = 42.0
    link_pitch_mm: f.LinkPitchMm = 152.0
    strands: f.Strands = 2
    mass_per_m_kg: f.ChainMassKgPerM = 172.9
    axial_stiffness_MN: f.AxialStiffnessMN = 301.0
    damping_ratio: float = quantity(
        0.1, "1", "Damping ratio of one control volume's spring–damper", ge=0, le=2
    )
    breaking_force_kN: f.BreakingForceKN = 4480.0
    grade: f.Grade = "C"
    fatigue_reference_range_MPa: f.FatigueReferenceRangeMPa = 100.0
    fatigue_reference_cycles: f.FatigueReferenceCycles = 1.2e5
    fatigue_slope: f.FatigueSlope = 3.0
    fatigue_limit_MPa: f.FatigueLimitMPa = 20.0
    strand_model: Literal["equivalent", "twin"] = Field(
        "equivalent", description="Chain model: one equivalent strand, or two strands coupled "
        "at every flight (each with its own stiffness and length)",
    )
    twin_strands: list[Strand] = Field(
        default_factory=lambda: [Strand(), Strand()], min_length=2, max_length=2,
        description="The two strands a and b of the twin model (used when strand_model is twin)",
        strict=False,  # a JSON array (or a tuple in code); each strand stays strict
    )
    flight_spacing_m: float = quantity(
        0.912, "m", "Distance between flights along the chain (twin model)", gt=0, le=20
    )
    flight_stiffness_MN_m: float = quantity(
        20.0, "MN/m", "Stiffness of one flight against the two strands' relative displacement "
        "(twin model)", gt=0, le=1e5,
    )

    @model_validator(mode="after")
    def _stiff_enough(self) -> Chain:
        if problem := f.stiffness_problem(self.axial_stiffness_MN, self.breaking_force_kN):
            raise ValueError(problem)
        if self.strand_model == "twin":
            if self.strands < 2:
                raise ValueError(f"strand_model = 'twin': needs strands = 2 or more (has "
                                 f"{self.strands}); a one-strand chain is the equivalent model")
            shares = [s.stiffness_share for s in self.twin_strands]
            if abs(sum(shares) - 1.0) > 1e-6:
                raise ValueError(f"twin_strands: stiffness shares {' + '.join(f'{x:g}' for x in shares)} "
                                 f"= {sum(shares):g}: must sum to 1 (each strand's share of EA)")
        return self


class FrictionRun(Document):
    static: float = quantity(0.25, "1", "Static friction coefficient μ_s", ge=0, le=2)
    sliding: float = quantity(0.2, "1", "Sliding friction coefficient μ_c", ge=0, le=2)

    @model_validator(mode="after")
    def _static_covers_sliding(self) -> FrictionRun:
        if self.static < self.sliding:
            raise ValueError(
                f"static = {self.static:g}: must be ≥ sliding = {self.sliding:g}"
            )
        return self


class Friction(Document):
    loaded: FrictionRun = Field(default_factory=FrictionRun)
    unloaded: FrictionRun = Field(default_factory=FrictionRun)
    viscous_Ns_m_per_t: float = quantity(
        50.0, "N·s/m per t", "Viscous friction per tonne of volume mass", ge=0, le=1e5
    )
    stick_band_m_s: float = quantity(
        1e-3, "m/s", "Karnopp zero-velocity band DV", gt=0, le=0.1
    )
    basis: Literal["own", "design", "calibration"] = Field(
        "own",
        description="Where the sliding friction comes from: 'own' (these values), 'design' "
        "(stage 1's coefficients μ0 and μx) or 'calibration' (the project's fitted values, else "
        "μ0 and μx); static keeps its ratio to sliding",
    )


class Discretisation(Document):
    elements: int = quantity(20, "1", "Control volumes in the chain loop (even)", ge=8, le=2000)

    @model_validator(mode="after")
    def _even(self) -> Discretisation:
        if self.elements % 2:
            raise ValueError(f"elements = {self.elements}: must be even (8 to 2000)")
        return self


class Objectives(Document):
    """What the design (stage 1's checks) and a simulated run (stage 3's evaluation) must
    achieve: one set for both. The chain has two safety factors: on the static tension of the
    design and on the peak tension of a run."""

    min_chain_speed_m_s: float = quantity(1.3, "m/s", "Lowest acceptable steady chain speed", ge=0, le=5)
    max_chain_speed_m_s: float = quantity(1.6, "m/s", "Highest acceptable steady chain speed", gt=0, le=5)
    min_capacity_t_h: float = quantity(
        2500.0, "t/h", "Required capacity: the design's (stage 1) and a run's steady capacity (stage 3)",
        ge=0, le=10000,
    )
    max_motor_utilisation_pct: float = quantity(
        100.0, "%", "Highest steady motor power as a share of rated", gt=0, le=200
    )
    load_share_tolerance_pct: float = quantity(
        10.0, "%", "Allowed deviation of the head's load share from the power ratio K", ge=0, le=50
    )
    min_safety_factor: float = quantity(
        1.5, "1", "Lowest acceptable safety factor, breaking force over maximum dynamic tension",
        ge=1, le=20,
    )
    min_tension_kN: float = quantity(
        0.0, "kN", "The minimum tension must stay above this (≤ 0 is slack chain)", ge=0, le=5000
    )
    max_time_to_steady_s: float = quantity(
        30.0, "s", "Longest acceptable time until the chain speed settles", gt=0, le=3600
    )
    min_fatigue_life_h: float = quantity(
        1000.0, "h", "Shortest acceptable chain fatigue life when the scenario's duty repeats",
        gt=0, le=1e7,
    )
    target_chain_speed_m_s: float = quantity(
        1.537, "m/s", "Chain speed aimed at by the drive selection", gt=0, le=5
    )
    chain_speed_tolerance_pct: float = quantity(
        10.0, "%", "Allowed deviation of the selected drives' chain speed from the target", ge=0, le=50
    )
    min_static_safety_factor: float = quantity(
        2.5, "1", "Lowest acceptable safety factor, breaking force over maximum static tension "
        "(stage 1)", ge=1, le=20,
    )

    @model_validator(mode="after")
    def _speed_band(self) -> Objectives:
        if self.min_chain_speed_m_s >= self.max_chain_speed_m_s:
            raise ValueError(
                f"min_chain_speed_m_s = {self.min_chain_speed_m_s:g}: must be below "
                f"max_chain_speed_m_s = {self.max_chain_speed_m_s:g}"
            )
        return self


class Jam(Document):
    """An obstacle catching the chain at a place on the loop, whatever the n of a run."""

    run: Literal["upper", "return"] = Field(
        "upper", description="Run of the chain that jams: the upper (loaded) run or the return run"
    )
    position_m: float = quantity(
        140.0, "m", "Place of the jam: distance from the head sprocket along the face", ge=0, le=1000
    )
    time_s: float = quantity(100.0, "s", "Time the obstacle catches the chain", ge=0, le=MAX_TIME_S)
    stopping_force_kN: float = quantity(
        5000.0, "kN", "Force of the obstacle: it brakes the volume to rest, then holds it while the "
        "force on it stays within this", gt=0, le=1e6
    )


class Trip(Document):
    drive: str = Field("tail", description="Drive whose motor trips off the supply (its name: "
                       "head, tail, or head1, head2 … when an end has several)",
                       min_length=1, max_length=20)
    time_s: float = quantity(50.0, "s", "Time of the trip", ge=0, le=MAX_TIME_S)


class Surge(Document):
    time_s: float = quantity(60.0, "s", "Start of the surge", ge=0, le=MAX_TIME_S)
    duration_s: float = quantity(10.0, "s", "Length of the surge", gt=0, le=MAX_TIME_S)
    factor: float = quantity(1.5, "1", "Feed multiplier during the surge", ge=0, le=10)


class Loading(Document):
    """How bulk reaches the conveyor. 'constant' holds the scenario's full or empty load
    fixed; 'uniform' and 'shearer' carry the bulk with the chain from where it is fed."""

    mode: Literal["constant", "uniform", "shearer"] = Field("constant", description="Loading model")
    feed_t_h: float = quantity(
        2326.0, "t/h", "Uniform feed along the face, or the shearer's cutting rate", ge=0, le=10000
    )
    start_s: float = quantity(0.0, "s", "Feeding begins", ge=0, le=MAX_TIME_S)
    shearer_position_m: float = quantity(
        150.0, "m", "Shearer's distance from the head at the start", ge=0, le=1000
    )
    shearer_haulage_m_min: float = quantity(
        6.0, "m/min", "Shearer's haulage speed along the face", ge=0, le=60
    )
    shearer_direction: Literal["to_head", "to_tail"] = Field(
        "to_tail", description="Direction the shearer cuts in first (it turns at the face ends)"
    )
    surges: list[Surge] = Field(default_factory=list, description="Times of extra feed", max_length=100)


class DutySegment(Document):
    """One part of a duty cycle: the shearer cutting toward an end of the face, or idle (no feed,
    the chain running empty)."""

    kind: Literal["cut_to_head", "cut_to_tail", "idle"] = Field(
        "cut_to_head", description="What the shearer does: cut toward the head, toward the tail, or idle"
    )
    duration_s: float = quantity(
        0.0, "s", "Length of the segment; 0 = a cut until the shearer reaches the face end "
        "(its distance over the haulage speed)", ge=0, le=MAX_TIME_S,
    )
    haulage_m_min: float = quantity(6.0, "m/min", "Shearer's haulage speed while it cuts", gt=0, le=60)


def _standard_cycle() -> list[DutySegment]:
    return [DutySegment(kind="cut_to_head"), DutySegment(kind="cut_to_tail"),
            DutySegment(kind="idle", duration_s=600.0)]


class DutyCycle(Document):
    """A pattern of the shearer's work, repeated from loading.start_s: a given number of times,
    or for a given number of hours (the last cycle cut short); then nothing is fed. The shearer
    starts at loading.shearer_position_m and cuts at loading.feed_t_h; it turns at the face ends."""

    segments: list[DutySegment] = Field(
        default_factory=_standard_cycle, min_length=1, max_length=MAX_DUTY_SEGMENTS,
        description="The pattern: cuts toward the head or tail and idle times, in order",
    )
    repeats: int = quantity(1, "1", "Times the pattern runs (0 = for the given hours)", ge=0,
                            le=MAX_DUTY_REPEATS)
    hours: float = quantity(0.0, "h", "Hours the pattern repeats for (0 = the given repeats)",
                            ge=0, le=MAX_TIME_S / 3600.0)

    @model_validator(mode="after")
    def _check(self) -> DutyCycle:
        if (self.repeats == 0) == (self.hours == 0):
            raise ValueError(f"repeats = {self.repeats}, hours = {self.hours:g}: give one of them "
                             "(the other 0): a number of cycles or the hours to repeat for")
        for k, segment in enumerate(self.segments):
            if segment.kind == "idle" and segment.duration_s == 0:
                raise ValueError(f"segments[{k}].duration_s = 0: an idle segment needs a duration "
                                 f"(> 0 to {MAX_TIME_S:g} s)")
        return self


class VoltageDip(Document):
    time_s: float = quantity(60.0, "s", "Start of the dip", ge=0, le=MAX_TIME_S)
    duration_s: float = quantity(0.5, "s", "Length of the dip", gt=0, le=60)
    remaining: float = quantity(0.7, "1", "Supply voltage during the dip, share of rated", ge=0, le=1)


TensionerMode = Literal["locked", "pressure", "automatic"]


class Tensioner(Document):
    """The hydraulic tail tensioner: the tail frame slides along the face on a cylinder.

    *locked*: set to the scenario's pretension and held (a fixed loop); *pressure*: held by an
    accumulator (gas spring p·V^κ = const) behind a relief valve; *automatic*: a controller
    pumps oil into or out of the closed cylinder from a measured signal.
    """

    name: str = Field("", description="Catalog designation")
    mode: TensionerMode = Field("locked", description="Control mode")
    frame_mass_kg: f.FrameMassKg = 8000.0
    cylinder_area_cm2: f.CylinderAreaCm2 = 402.0
    stroke_m: f.StrokeM = 0.8
    start_extension_m: float = quantity(
        0.4, "m", "Extension of the cylinder when the pretension is set", ge=0, le=5
    )
    stop_stiffness_MN_m: f.StopStiffnessMNm = 200.0
    friction_static_kN: f.FrameFrictionStaticKN = 20.0
    friction_sliding_kN: f.FrameFrictionSlidingKN = 15.0
    gas_volume_l: f.GasVolumeL = 20.0
    polytropic_exponent: f.PolytropicExponent = 1.4
    relief_pressure_bar: f.ReliefPressureBar = 300.0
    oil_bulk_modulus_MPa: f.OilBulkModulusMPa = 1400.0
    dead_volume_l: f.DeadVolumeL = 5.0
    signal: Literal["slack_tension", "pressure"] = Field(
        "slack_tension", description="What the automatic controller measures: the lower of the "
        "two tensions at the tail sprocket, or the cylinder pressure",
    )
    set_point_kN: float = quantity(
        60.0, "kN", "Slack tension the controller holds (signal slack_tension)", ge=0, le=1e4
    )
    deadband_kN: float = quantity(
        10.0, "kN", "Half width of the band round the set point where it does nothing", ge=0, le=1e4
    )
    gain_mm_s_per_kN: float = quantity(
        0.5, "mm/s per kN", "Cylinder speed commanded per kN of tension error", ge=0, le=1e4
    )
    set_point_bar: float = quantity(
        100.0, "bar", "Cylinder pressure the controller holds (signal pressure)", ge=0, le=1000
    )
    deadband_bar: float = quantity(5.0, "bar", "Half width of the pressure deadband", ge=0, le=1000)
    gain_mm_s_per_bar: float = quantity(
        1.0, "mm/s per bar", "Cylinder speed commanded per bar of pressure error", ge=0, le=1e4
    )
    max_speed_mm_s: f.PumpSpeedMmS = 20.0
    lock_in_jam: bool = Field(True, description="The controller holds once a jam is caught (signalled "
                              "by the face's control), for the rest of the run")
    jam_lock_delay_s: float = quantity(
        0.5, "s", "Time from catching the jam until the controller holds", ge=0, le=MAX_TIME_S,
    )

    @model_validator(mode="after")
    def _within_stroke(self) -> Tensioner:
        if self.start_extension_m > self.stroke_m:
            raise ValueError(f"start_extension_m = {self.start_extension_m:g}: must be ≤ stroke_m = "
                             f"{self.stroke_m:g} m")
        if self.friction_sliding_kN > self.friction_static_kN:
            raise ValueError(f"friction_sliding_kN = {self.friction_sliding_kN:g}: must be ≤ "
                             f"friction_static_kN = {self.friction_static_kN:g} kN")
        return self


class Scenario(Document):
    name: str = Field(description="Unique scenario name", min_length=1, max_length=80)
    description: str = ""
    duration_s: float = quantity(100.0, "s", "Simulated time (at least one output_interval_s)",
                                 gt=0, le=MAX_TIME_S)
    output_interval_s: float = quantity(0.01, "s", "Interval of the stored time series", ge=1e-4, le=10)
    load: Literal["full", "empty"] = Field("full", description="Bulk on the loaded run")
    pretension_kN: float = quantity(190.0, "kN", "Chain pretension at standstill", ge=0, le=5000)
    start_delay_s: tuple[Annotated[float, Field(ge=0, le=MAX_TIME_S)], ...] = Field(
        (0.0, 0.5), min_length=1, max_length=MAX_DRIVES,
        description="Motor switch-on time of each drive (in the order of the drives)",
        json_schema_extra={"unit": "s"},
        strict=False,  # a JSON array; its numbers stay strict
    )
    couplers: bool = Field(True, description="Fluid couplers fitted (else rigid motor–gearbox)")
    jam: Jam | None = None
    trips: list[Trip] = Field(default_factory=list, max_length=100)
    filling: list[FillingPoint] = Field(
        default_factory=list, description="Coupler filling schedule (all drives); empty = full",
        max_length=1000,
    )
    loading: Loading = Field(default_factory=Loading)
    voltage_dip: VoltageDip | None = Field(None, description="Supply dip seen by dq motors")
    duty_cycle: DutyCycle | None = Field(
        None, description="A shift as one scenario: the shearer's pattern (cut to the head, cut "
        "back, idle) repeated (needs loading.mode 'shearer')",
    )
    tensioner_mode: Literal["project", "locked", "pressure", "automatic"] = Field(
        "project", description="Mode of the tail tensioner in this scenario (project: the "
        "tensioner's own mode)",
    )

    @model_validator(mode="after")
    def _check(self) -> Scenario:
        if any(d < 0 for d in self.start_delay_s):
            raise ValueError(f"start_delay_s = {list(self.start_delay_s)}: must be ≥ 0 s")
        times = [p.time_s for p in self.filling]
        if times != sorted(times):
            raise ValueError(f"filling times = {times}: must not decrease")
        if problems := self.timing_problems():
            raise ValueError(problems[0])
        if self.duty_cycle is not None and self.loading.mode != "shearer":
            raise ValueError(f"duty_cycle: drives the shearer, so loading.mode must be 'shearer' "
                             f"(is {self.loading.mode!r})")
        return self

    def event_times(self) -> list[tuple[str, float]]:
        """(field path within the scenario, time in s) of every event, each within the run.
        Schedules are not events and have only the stated maximum MAX_TIME_S: a motor switched
        on after the end stays off (a standstill run), feed or a filling level from after the
        end changes nothing in the run (a scenario shortened for a quick look keeps them)."""
        times = [(f"trips[{k}].time_s", t.time_s) for k, t in enumerate(self.trips)]
        if self.jam is not None:
            times.append(("jam.time_s", self.jam.time_s))
        if self.voltage_dip is not None:
            times.append(("voltage_dip.time_s", self.voltage_dip.time_s))
        return times

    def timing_problems(self) -> list[str]:
        """Times beyond the run, a run too short for one stored sample, and a jam or trip
        before all motors are on: the steady figures are the means over the 10 s before the
        first jam or trip, so one at switch-on leaves no steady state to report."""
        found = []
        if self.duration_s < self.output_interval_s:
            found.append(f"duration_s = {self.duration_s:g}: must be at least output_interval_s = "
                         f"{self.output_interval_s:g} s (one stored sample)")
        found += [f"{name} = {t:g}: must be ≤ duration_s = {self.duration_s:g} s (the scenario's end)"
                  for name, t in self.event_times() if t > self.duration_s]
        running = max(self.start_delay_s)
        stops = [(f"trips[{k}].time_s", t.time_s) for k, t in enumerate(self.trips)]
        stops += [("jam.time_s", self.jam.time_s)] if self.jam is not None else []
        found += [f"{name} = {t:g}: must be after all motors are switched on (start_delay_s up to "
                  f"{running:g} s); the steady figures are the means over the 10 s before the "
                  "first jam or trip" for name, t in stops if t <= running]
        return found


# How far the GUI's stages got: a stage is out of date when an input it depends on changed since.
StageState = Literal["not started", "done", "out of date"]


class ProjectInfo(Document):
    """Who the design is for and who made and checked it: the report's title page."""

    customer: str = Field("", description="Customer", max_length=200)
    site: str = Field("", description="Site (mine, face)", max_length=200)
    revision: str = Field("", description="Revision of the design", max_length=40)
    engineer: str = Field("", description="Engineer", max_length=120)
    checked_by: str = Field("", description="Checked by", max_length=120)
    approved_by: str = Field("", description="Approved by", max_length=120)
    date: str = Field("", description="Date of this revision (e.g. 2026-12-15)", max_length=40)


class KeptRun(Document):
    """A run saved with the project: what it ran (a hash of its inputs) and its summary."""

    scenario: str = Field(description="Scenario the run belongs to (follows a rename)", min_length=1)
    status: Literal["finished", "cancelled", "failed"] = Field(
        "finished", description="How the run ended"
    )
    started: str = Field("", description="Local time the run started (ISO 8601)")
    inputs_sha256: str = Field(
        "", description="SHA-256 of the project inputs and the scenario the run simulated"
    )
    summary: dict[str, Any] | None = Field(
        None, description="Run summary (afc_studio.evaluate.summary.summarize), units in the key names"
    )
    series: bool = Field(False, description="Its time series are in the sidecar file next to the project")


class Project(Document):
    schema_version: int = Field(SCHEMA_VERSION, description="Version of this file format")
    name: str = Field("Untitled", min_length=1, max_length=200)
    notes: str = ""
    conveyor: Conveyor = Field(default_factory=Conveyor)
    material: Material = Field(default_factory=Material)
    design: DesignInputs = Field(default_factory=DesignInputs)
    objectives: Objectives = Field(default_factory=Objectives)
    drives: list[Drive] = Field(
        min_length=1, max_length=MAX_DRIVES,
        description="The drives: those at the head first, then those at the tail",
        strict=False,  # a JSON array (or a tuple in code); each drive stays strict
    )
    return_sprocket: Sprocket | None = Field(
        None, description="Tail sprocket of a conveyor without tail drive (an idler); "
        "required then, unused otherwise",
    )
    chain: Chain = Field(default_factory=Chain)
    tensioner: Tensioner | None = Field(
        None, description="Hydraulic tail tensioner (None: a fixed tail, the loop length set once)"
    )
    friction: Friction = Field(default_factory=Friction)
    discretisation: Discretisation = Field(default_factory=Discretisation)
    scenarios: list[Scenario] = Field(default_factory=list, max_length=200)
    compared_runs: dict[str, dict[str, Any]] = Field(
        default_factory=dict,
        description="Runs kept for comparison in stage 3: scenario name → its run summary "
        "(afc_studio.evaluate.summary.summarize, units in the key names)",
    )
    stage_states: tuple[StageState, StageState, StageState] | None = Field(
        None,
        description="The GUI's three stages (design, simulation, evaluation) when the file was "
        "saved; None in files from before they were kept",
        strict=False,  # a JSON array
    )
    calibrations: list[Calibration] = Field(
        default_factory=list,
        description="Fits of unknown parameters to published or measured figures, with their last result",
    )
    studies: Studies = Field(
        default_factory=list,
        description="Design studies: parameter sweeps, samples and optimisations over a base scenario",
    )

    selection_choices: dict[str, str] = Field(
        default_factory=dict,
        description="Components the user chose by hand in stage 1's catalog selection: part "
        "(chain, head.motor, tail.gearbox, …) → catalog name; every other part is picked by the "
        "selection's rules",
    )
    info: ProjectInfo = Field(default_factory=ProjectInfo, description="Project metadata for the report")
    kept_runs: list[KeptRun] = Field(
        default_factory=list, description="Runs saved with the project, the last one run last"
    )

    @model_validator(mode="before")
    @classmethod
    def _earlier_layouts(cls, data: Any) -> Any:
        return consistency.follow_friction(consistency.upgrade_layout(data))

    @field_validator("selection_choices")
    @classmethod
    def _choice_parts(cls, choices: dict[str, str]) -> dict[str, str]:
        for part, name in choices.items():
            if not SELECTION_PART.fullmatch(part):
                raise ValueError(f"selection_choices: part {part!r} must be 'chain' or an end and a part "
                                 "('head.motor', 'tail.gearbox', …: motor, coupler, gearbox or sprocket)")
            if not name.strip():
                raise ValueError(f"selection_choices[{part!r}] = {name!r}: must name a catalog component")
        return choices

    @model_validator(mode="after")
    def _check(self) -> Project:
        names = [s.name for s in self.scenarios]
        if len(set(names)) != len(names):
            raise ValueError(f"scenarios: names {names} must be unique")
        if problems := self._layout_problems():
            raise ValueError(problems[0])
        radii = (self.head.sprocket.pitch_radius_m, self.tail_sprocket.pitch_radius_m)
        if problems := consistency.geometry_problems(self.conveyor, *radii):
            raise ValueError("; ".join(problems))
        centres = self.conveyor.sprocket_centre_distance_m
        for k, s in enumerate(self.scenarios):
            if s.tensioner_mode != "project" and self.tensioner is None:
                raise ValueError(f"scenarios[{k}].tensioner_mode = {s.tensioner_mode!r}: the project "
                                 "has no tensioner (fit one, or leave the mode 'project')")
            if s.jam is not None and s.jam.position_m > centres:
                raise ValueError(f"scenarios[{k}].jam.position_m = {s.jam.position_m:g}: must be from 0 to "
                                 f"conveyor.sprocket_centre_distance_m = {centres:g} m")
        for k, c in enumerate(self.calibrations):
            if problems := calibration_element_problems(c, self.discretisation.elements):
                raise ValueError(f"calibrations[{k}].{problems[0]}")
        return self

    def _layout_problems(self) -> list[str]:
        """The drive layout's contradictions, each naming its field."""
        ends = [d.end for d in self.drives]
        found = []
        if "head" not in ends:
            found.append(f"drives: ends {ends}: at least one drive must be at the head")
        if ends != sorted(ends):  # "head" < "tail"
            found.append(f"drives: ends {ends}: the head drives come first, then the tail drives")
        if "tail" not in ends and self.return_sprocket is None:
            found.append("return_sprocket: required when no drive is at the tail (the idler's "
                         "pitch radius sets the loop)")
        for end in ("head", "tail"):
            at = [(k, d) for k, d in enumerate(self.drives) if d.end == end]
            for k, d in at[1:]:
                r0 = at[0][1].sprocket.pitch_radius_m
                if abs(d.sprocket.pitch_radius_m - r0) > 1e-9:
                    found.append(f"drives[{k}].sprocket.pitch_radius_m = {d.sprocket.pitch_radius_m:g}: "
                                 f"must equal drives[{at[0][0]}]'s {r0:g} m (one shaft at the {end})")
            shares = [d.end_share for _, d in at]
            given = [x for x in shares if x is not None]
            if given and (len(given) != len(shares) or abs(sum(given) - 1.0) > 1e-6):
                found.append(f"drives[{at[0][0]}].end_share: the {end} drives' shares {shares} must "
                             "all be given and sum to 1, or none be given (equal shares)")
        names = self.drive_names
        found += _follow_problems(self.drives, names)
        for k, s in enumerate(self.scenarios):
            if len(s.start_delay_s) != len(self.drives):
                found.append(f"scenarios[{k}].start_delay_s = {list(s.start_delay_s)}: needs one time "
                             f"per drive ({len(self.drives)}: {', '.join(names)})")
            found += [f"scenarios[{k}].trips[{q}].drive = {t.drive!r}: must be one of "
                      f"{', '.join(names)}" for q, t in enumerate(s.trips) if t.drive not in names]
        return found

    @property
    def drive_names(self) -> tuple[str, ...]:
        """Each drive's name: its end, numbered when the end has several (head1, head2, tail)."""
        return drive_names([d.end for d in self.drives])

    @property
    def layout(self) -> tuple[int, int]:
        """(drives at the head, drives at the tail)."""
        heads = sum(d.end == "head" for d in self.drives)
        return heads, len(self.drives) - heads

    def drive_shares(self) -> tuple[float, ...]:
        """Each drive's design share of the total power (fractions summing to 1): the head
        drives together K/(1 + K) and the tail drives 1/(1 + K) with the power ratio K
        (all at the head without tail drives), split within an end by the drives'
        ``end_share``, else equally."""
        heads, tails = self.layout
        k = self.design.power_ratio_K
        end_part = {"head": k / (1.0 + k) if tails else 1.0, "tail": 1.0 / (1.0 + k)}
        count = {"head": heads, "tail": tails}
        return tuple(end_part[d.end] * (d.end_share if d.end_share is not None else 1.0 / count[d.end])
                     for d in self.drives)

    @property
    def head(self) -> Drive:
        """The first head drive."""
        return next(d for d in self.drives if d.end == "head")

    @property
    def tail(self) -> Drive:
        """The first tail drive; LookupError when there is none (see :attr:`tail_sprocket`)."""
        for d in self.drives:
            if d.end == "tail":
                return d
        raise LookupError("the conveyor has no tail drive")

    @property
    def tail_sprocket(self) -> Sprocket:
        """The tail sprocket: the tail drives' one, or the return sprocket of a head-only layout."""
        for d in self.drives:
            if d.end == "tail":
                return d.sprocket
        assert self.return_sprocket is not None  # the validation requires it
        return self.return_sprocket

    def tensioner_mode(self, scenario: Scenario) -> TensionerMode | None:
        """The tail tensioner's mode in a scenario; None when the project has no tensioner."""
        if self.tensioner is None:
            return None
        return self.tensioner.mode if scenario.tensioner_mode == "project" else scenario.tensioner_mode

    def scenario(self, name: str | None = None) -> Scenario:
        """The scenario called ``name``, or the first one."""
        if not self.scenarios:
            raise KeyError("the project has no scenarios")
        if name is None:
            return self.scenarios[0]
        for s in self.scenarios:
            if s.name == name:
                return s
        raise KeyError(
            f"scenario = {name!r}: not in the project (has {', '.join(s.name for s in self.scenarios)})"
        )


# What a project file must hold: these sections (a missing one is an error naming it, never a
# built-in part), each with these fields, the physics the first release wrote. Every other field
# is optional in a file and takes its documented default: the texts and names, the fields added
# since (objectives, motor.model and dq, the chain's grade and S-N curve, a scenario's loading,
# surges and voltage dip), and whatever a scenario leaves out (its model defaults above).
DOCUMENT_SECTIONS: dict[str, type[Document]] = {
    "conveyor": Conveyor, "material": Material, "design": DesignInputs, "chain": Chain,
    "friction": Friction, "discretisation": Discretisation,
}
DRIVE_PARTS: dict[str, type[Document]] = {
    "motor": Motor, "coupler": Coupler, "gearbox": Gearbox, "sprocket": Sprocket,
}
DOCUMENT_REQUIRED: dict[type[Document], tuple[str, ...]] = {
    Conveyor: ("conveying_length_m", "sprocket_centre_distance_m", "chain_loop_length_m",
               "installation_angle_deg", "lay_angle_amplitude_deg", "lay_angle_waves"),
    Material: ("bulk_mass_per_m_kg", "bulk_density_t_m3", "loading_coefficient", "bulk_thickness_m"),
    DesignInputs: (),
    Motor: ("rated_power_kW", "rated_speed_rpm", "rated_torque_Nm", "line_voltage_V",
            "frequency_Hz", "pole_pairs", "power_factor", "efficiency", "breakdown_torque_ratio",
            "starting_torque_ratio", "rotor_inertia_kgm2", "rotor_resistance_ohm"),
    Coupler: ("diameter_m", "fluid_density_kg_m3", "impeller_inertia_kgm2", "turbine_inertia_kgm2",
              "speed_ratio", "torque_coefficient"),
    Gearbox: ("stage_ratios", "shaft_inertias_kgm2", "efficiency"),
    Sprocket: ("teeth", "pitch_radius_m", "inertia_kgm2"),
    Chain: ("link_diameter_mm", "link_pitch_mm", "strands", "mass_per_m_kg", "axial_stiffness_MN",
            "damping_ratio", "breaking_force_kN"),
    Friction: ("loaded", "unloaded", "viscous_Ns_m_per_t", "stick_band_m_s"),
    FrictionRun: ("static", "sliding"),
    Discretisation: ("elements",),
}


def _follow_problems(drives: list[Drive], names: tuple[str, ...]) -> list[str]:
    """A follower must follow a master of its own drive type that follows nobody."""
    found = []
    for k, d in enumerate(drives):
        if (master := d.follows) is None:
            continue
        field = f"drives[{k}].{d.drive_type}.follow = {master!r}"
        if master not in names or master == names[k]:
            found.append(f"{field}: must name another drive ({', '.join(names)})")
            continue
        m = drives[names.index(master)]
        if m.drive_type != d.drive_type or m.follows is not None:
            found.append(f"{field}: the master must be a {d.drive_type} drive that follows none")
    return found


def drive_end(name: str) -> tuple[str, str]:
    """A drive's name split into its end and its number: ("head", "2"), ("tail", "")."""
    end = name.rstrip("0123456789")
    return end, name[len(end):]


def drive_label(name: str) -> str:
    """A drive's name as a label: "Head", "Tail", "Head 2"."""
    end, number = drive_end(name)
    return end.capitalize() + (f" {number}" if number else "")


def drive_names(ends: list[str]) -> tuple[str, ...]:
    """Names of drives at the given ends, in order: the end, numbered when it has several."""
    names, seen = [], dict.fromkeys(ends, 0)
    for end in ends:
        seen[end] += 1
        names.append(end if ends.count(end) == 1 else f"{end}{seen[end]}")
    return tuple(names)


def missing_in_document(data: dict[str, Any]) -> list[str]:
    """The paths of required sections and fields a raw project document lacks (in order)."""
    missing: list[str] = []

    def need(part: Any, path: str, cls: type[Document]) -> None:
        if not isinstance(part, dict):
            return  # a section of the wrong type: the validation names it
        for name in DOCUMENT_REQUIRED[cls]:
            if name not in part:
                missing.append(f"{path}.{name}")
        if cls is Friction:
            for run in ("loaded", "unloaded"):
                if run in part:
                    need(part[run], f"{path}.{run}", FrictionRun)

    for name, cls in DOCUMENT_SECTIONS.items():
        if name not in data:
            missing.append(name)
        else:
            need(data[name], name, cls)
    drives = data.get("drives")
    if "drives" not in data:
        missing.append("drives")
    elif isinstance(drives, list):
        for k, drive in enumerate(drives):
            for name, cls in DRIVE_PARTS.items():
                if not isinstance(drive, dict):
                    continue
                if name not in drive:
                    missing.append(f"drives[{k}].{name}")
                else:
                    need(drive[name], f"drives[{k}].{name}", cls)
    return missing
