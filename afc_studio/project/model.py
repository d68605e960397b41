"""The project document: every parameter of one conveyor design and its scenarios.

Field names carry their unit (``rated_power_kW``); the unit and a description also sit in
each field's metadata so forms and error messages can show them. The component fields the
catalog shares are typed with :mod:`afc_studio.project.fields`. Values are the engineering
units of catalogs and data sheets; the engine converts to SI once, in
:mod:`afc_studio.engine.assembly`.
"""

from __future__ import annotations

import math
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from afc_studio.project import consistency
from afc_studio.project import fields as f
from afc_studio.project.calibration import Calibration
from afc_studio.project.fields import allowed_range as allowed_range
from afc_studio.project.fields import field_bounds as field_bounds
from afc_studio.project.fields import field_unit as field_unit
from afc_studio.project.fields import quantity
from afc_studio.project.study import Studies

SCHEMA_VERSION = 1


class Document(BaseModel):
    """Base of every part of the project: unknown fields are errors, assignments validate."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True)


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
    """Stage-1 inputs that only the preliminary design uses (section 1 of the model); its
    targets are among the project's :class:`Objectives`."""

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

    @model_validator(mode="after")
    def _below_synchronous(self) -> Motor:
        if problem := f.below_synchronous(self.rated_speed_rpm, self.frequency_Hz, self.pole_pairs):
            raise ValueError(problem)
        return self


class FillingPoint(Document):
    time_s: float = quantity(0.0, "s", "Time of this filling level", ge=0)
    fill: float = quantity(1.0, "1", "Filling level, 1 = full working fill", ge=0, le=1)


class Coupler(Document):
    name: str = Field("562DTPKWL2-800", description="Catalog designation")
    diameter_m: f.CouplerDiameterM = 0.517
    fluid_density_kg_m3: f.FluidDensityKgM3 = 1000.0
    impeller_inertia_kgm2: f.ImpellerInertiaKgm2 = 6.92
    turbine_inertia_kgm2: f.TurbineInertiaKgm2 = 2.2
    speed_ratio: list[float] = Field(
        description="Speed ratios i = turbine/impeller of the λ table, rising from 0 to 1",
        json_schema_extra={"unit": "1"},
    )
    torque_coefficient: list[float] = Field(
        description="Torque coefficient λ(i) at full fill, falling to 0 at i = 1",
        json_schema_extra={"unit": "1"},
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


class Drive(Document):
    motor: Motor = Field(default_factory=Motor)
    coupler: Coupler
    gearbox: Gearbox
    sprocket: Sprocket = Field(default_factory=Sprocket)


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


DriveName = Literal["head", "tail"]


class Jam(Document):
    element: int = quantity(6, "1", "Control volume that jams (1-based)", ge=1, le=2000)
    time_s: float = quantity(100.0, "s", "Time the obstacle catches the chain", ge=0)
    stopping_force_kN: float = quantity(
        5000.0, "kN", "Force of the obstacle while the volume still moves", gt=0, le=1e6
    )


class Trip(Document):
    drive: DriveName = Field("tail", description="Drive whose motor trips off the supply")
    time_s: float = quantity(50.0, "s", "Time of the trip", ge=0)


class Surge(Document):
    time_s: float = quantity(60.0, "s", "Start of the surge", ge=0)
    duration_s: float = quantity(10.0, "s", "Length of the surge", gt=0)
    factor: float = quantity(1.5, "1", "Feed multiplier during the surge", ge=0, le=10)


class Loading(Document):
    """How bulk reaches the conveyor. 'constant' holds the scenario's full or empty load
    fixed; 'uniform' and 'shearer' carry the bulk with the chain from where it is fed."""

    mode: Literal["constant", "uniform", "shearer"] = Field("constant", description="Loading model")
    feed_t_h: float = quantity(
        2326.0, "t/h", "Uniform feed along the face, or the shearer's cutting rate", ge=0, le=10000
    )
    start_s: float = quantity(0.0, "s", "Feeding begins", ge=0)
    shearer_position_m: float = quantity(
        150.0, "m", "Shearer's distance from the head at the start", ge=0, le=1000
    )
    shearer_haulage_m_min: float = quantity(
        6.0, "m/min", "Shearer's haulage speed along the face", ge=0, le=60
    )
    shearer_direction: Literal["to_head", "to_tail"] = Field(
        "to_tail", description="Direction the shearer cuts in first (it turns at the face ends)"
    )
    surges: list[Surge] = Field(default_factory=list, description="Times of extra feed")


class VoltageDip(Document):
    time_s: float = quantity(60.0, "s", "Start of the dip", ge=0)
    duration_s: float = quantity(0.5, "s", "Length of the dip", gt=0, le=60)
    remaining: float = quantity(0.7, "1", "Supply voltage during the dip, share of rated", ge=0, le=1)


class Scenario(Document):
    name: str = Field(description="Unique scenario name", min_length=1, max_length=80)
    description: str = ""
    duration_s: float = quantity(100.0, "s", "Simulated time", gt=0, le=3600)
    output_interval_s: float = quantity(0.01, "s", "Interval of the stored time series", ge=1e-4, le=10)
    load: Literal["full", "empty"] = Field("full", description="Bulk on the loaded run")
    pretension_kN: float = quantity(190.0, "kN", "Chain pretension at standstill", ge=0, le=5000)
    start_delay_s: tuple[float, float] = Field(
        (0.0, 0.5), description="Motor switch-on time of head and tail", json_schema_extra={"unit": "s"}
    )
    couplers: bool = Field(True, description="Fluid couplers fitted (else rigid motor–gearbox)")
    jam: Jam | None = None
    trips: list[Trip] = Field(default_factory=list)
    filling: list[FillingPoint] = Field(
        default_factory=list, description="Coupler filling schedule (both drives); empty = full"
    )
    loading: Loading = Field(default_factory=Loading)
    voltage_dip: VoltageDip | None = Field(None, description="Supply dip seen by dq motors")

    @model_validator(mode="after")
    def _check(self) -> Scenario:
        if any(d < 0 for d in self.start_delay_s):
            raise ValueError(f"start_delay_s = {list(self.start_delay_s)}: must be ≥ 0 s")
        times = [p.time_s for p in self.filling]
        if times != sorted(times):
            raise ValueError(f"filling times = {times}: must not decrease")
        return self


# How far the GUI's stages got: a stage is out of date when an input it depends on changed since.
StageState = Literal["not started", "done", "out of date"]


class Project(Document):
    schema_version: int = Field(SCHEMA_VERSION, description="Version of this file format")
    name: str = Field("Untitled", min_length=1, max_length=200)
    notes: str = ""
    conveyor: Conveyor = Field(default_factory=Conveyor)
    material: Material = Field(default_factory=Material)
    design: DesignInputs = Field(default_factory=DesignInputs)
    objectives: Objectives = Field(default_factory=Objectives)
    drives: tuple[Drive, Drive] = Field(description="Head drive, then tail drive")
    chain: Chain = Field(default_factory=Chain)
    friction: Friction = Field(default_factory=Friction)
    discretisation: Discretisation = Field(default_factory=Discretisation)
    scenarios: list[Scenario] = Field(default_factory=list)
    compared_runs: dict[str, dict[str, Any]] = Field(
        default_factory=dict,
        description="Runs kept for comparison in stage 3: scenario name → its run summary "
        "(afc_studio.evaluate.summary.summarize, units in the key names)",
    )
    stage_states: tuple[StageState, StageState, StageState] | None = Field(
        None,
        description="The GUI's three stages (design, simulation, evaluation) when the file was "
        "saved; None in files from before they were kept",
    )
    calibrations: list[Calibration] = Field(
        default_factory=list,
        description="Fits of unknown parameters to published or measured figures, with their last result",
    )
    studies: Studies = Field(
        default_factory=list,
        description="Design studies: parameter sweeps, samples and optimisations over a base scenario",
    )

    @model_validator(mode="before")
    @classmethod
    def _earlier_layouts(cls, data: Any) -> Any:
        return consistency.follow_friction(consistency.upgrade_layout(data))

    @model_validator(mode="after")
    def _check(self) -> Project:
        names = [s.name for s in self.scenarios]
        if len(set(names)) != len(names):
            raise ValueError(f"scenarios: names {names} must be unique")
        radii = (self.head.sprocket.pitch_radius_m, self.tail.sprocket.pitch_radius_m)
        if problems := consistency.geometry_problems(self.conveyor, *radii):
            raise ValueError("; ".join(problems))
        return self

    @property
    def head(self) -> Drive:
        return self.drives[0]

    @property
    def tail(self) -> Drive:
        return self.drives[1]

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
