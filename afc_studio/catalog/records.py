"""Plain catalog records: what the repository hands out and takes in.

Each record is a frozen dataclass with the units in its field names and in the field metadata
(the fields a project's components share come typed from :mod:`afc_studio.project.fields`);
:func:`validate_record` turns raw data (a JSON object, a CSV row, a database row) into a
record and reports every problem as ``field = value: what is wrong (allowed range)``.
The ORM classes in :mod:`afc_studio.catalog.orm` never leave the repository.

Validation is strict (every field type is): no true for a number or "1" for a number, no 2.5
for a whole number, no number for a text, no NaN or ±∞, no control character in a text; a CSV
reader converts its cells to numbers itself (:mod:`afc_studio.catalog.files`).
"""

from __future__ import annotations

import dataclasses
import functools
import json
import math
import types
import typing
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Annotated, Any, ClassVar, Literal

from pydantic import ConfigDict, Field, Strict, TypeAdapter, ValidationError
from pydantic.fields import FieldInfo

from afc_studio.project import fields as f
from afc_studio.project.drive_types import CstSettings, VfdSettings
from afc_studio.project.fields import allowed_range, described
from afc_studio.project.model import MAX_DRIVES, Tensioner

Source = Literal["seed", "user"]
# How the strands of a round-link chain run: one in the pan's centre, two at its sides (twin,
# outboard), or two close together in the centre (double-centre).
Arrangement = Literal["single-centre", "twin", "double-centre"]
ARRANGEMENT_STRANDS: dict[str, int] = {"single-centre": 1, "twin": 2, "double-centre": 2}
# Finite values only, in the records and in the curves and figures they hold.
_FINITE: Any = ConfigDict(allow_inf_nan=False)
REPRESENTATIVE = "representative value, verify with the manufacturer"


class RecordError(ValueError):
    """Raw data that does not make a valid record; one line per problem."""

    def __init__(self, problems: list[str]) -> None:
        super().__init__("\n".join(problems))
        self.problems = problems


@dataclass(frozen=True, kw_only=True)
class CatalogRecord:
    """Fields every catalog row has. ``name`` is the stable key seeding upserts by."""

    KIND: ClassVar[str] = ""
    ORDER: ClassVar[tuple[str, ...]] = ("name",)
    LEGACY_FIELDS: ClassVar[tuple[str, ...]] = ()
    """Fields of earlier forms of the record that :meth:`upgraded` still reads (old CSV columns)."""
    __pydantic_config__: ClassVar[Any] = _FINITE

    name: f.Designation
    provenance: Annotated[
        str, Field(max_length=500, strict=True,
                   description="Standard, catalogue or note on where values come from")
    ] = ""
    source: Source = "user"
    id: int | None = None

    def problems(self) -> list[str]:
        """Cross-field checks the per-field ranges cannot express."""
        return []

    @classmethod
    def upgraded(cls, data: dict[str, Any]) -> dict[str, Any]:
        """Raw data of an earlier form of the record (an old CSV or database row) in today's
        fields; today's data passes unchanged."""
        return data


@dataclass(frozen=True, kw_only=True)
class MotorRecord(CatalogRecord):
    """Squirrel-cage induction motor, nameplate data."""

    KIND: ClassVar[str] = "motors"
    ORDER: ClassVar[tuple[str, ...]] = ("rated_power_kW", "line_voltage_V", "name")

    rated_power_kW: f.RatedPowerKW
    line_voltage_V: f.LineVoltageV
    frequency_Hz: f.FrequencyHz
    pole_pairs: f.PolePairs
    rated_speed_rpm: f.RatedSpeedRpm
    rated_torque_Nm: f.RatedTorqueNm
    breakdown_torque_ratio: f.BreakdownTorqueRatio
    starting_torque_ratio: f.StartingTorqueRatio
    efficiency: f.MotorEfficiency
    power_factor: f.PowerFactor
    rotor_inertia_kgm2: f.RotorInertiaKgm2
    rotor_resistance_ohm: f.RotorResistanceOhm
    # A two-speed (pole-changing) motor's low-speed winding; all three or none (single speed).
    # The fields above are the high-speed (rated) winding's, as on a single-speed motor.
    low_speed_pole_pairs: Annotated[int, described(
        "1", "Two-speed motor: pole pairs of the low-speed winding (empty = single speed)",
        ge=1, le=12)] | None = None
    low_speed_rpm: Annotated[float, described(
        "r/min", "Two-speed motor: rated speed on the low-speed winding", gt=0, le=6000)] | None = None
    low_speed_power_kW: Annotated[float, described(
        "kW", "Two-speed motor: rated power on the low-speed winding", gt=0, le=10000)] | None = None

    LOW_SPEED: ClassVar[tuple[str, ...]] = ("low_speed_pole_pairs", "low_speed_rpm", "low_speed_power_kW")

    @property
    def synchronous_speed_rpm(self) -> float:
        """n0 = 60 f / pole pairs [r/min]."""
        return f.synchronous_speed_rpm(self.frequency_Hz, self.pole_pairs)

    @property
    def two_speed(self) -> bool:
        """Whether the motor has a low-speed winding."""
        return self.low_speed_pole_pairs is not None

    def problems(self) -> list[str]:
        below = f.below_synchronous(self.rated_speed_rpm, self.frequency_Hz, self.pole_pairs)
        found = [below] if below else f.motor_slip_problems(
            self.rated_speed_rpm, self.frequency_Hz, self.pole_pairs, self.breakdown_torque_ratio,
            self.starting_torque_ratio)
        # A typo in power, speed or torque shows as a nameplate that does not add up.
        torque = self.rated_power_kW * 1e3 / (self.rated_speed_rpm * math.pi / 30.0)
        if abs(self.rated_torque_Nm - torque) > 0.05 * torque:
            found.append(
                f"rated_torque_Nm = {self.rated_torque_Nm:g}: must be within 5 % of "
                f"rated_power_kW / rated speed = {torque:.0f} N·m"
            )
        return found + self._low_speed_problems()

    def _low_speed_problems(self) -> list[str]:
        given = [name for name in self.LOW_SPEED if getattr(self, name) is not None]
        if not given:
            return []
        if len(given) < len(self.LOW_SPEED):
            return [f"{', '.join(given)}: a two-speed motor gives all of {', '.join(self.LOW_SPEED)}, "
                    "a single-speed motor none"]
        poles, speed, power = self.low_speed_pole_pairs, self.low_speed_rpm, self.low_speed_power_kW
        assert poles is not None and speed is not None and power is not None
        found = []
        if poles <= self.pole_pairs:
            found.append(f"low_speed_pole_pairs = {poles}: must exceed pole_pairs = {self.pole_pairs} "
                         "(the low speed has more poles)")
        elif below := f.below_synchronous(speed, self.frequency_Hz, poles):
            found.append(below.replace("rated_speed_rpm", "low_speed_rpm", 1))
        if power >= self.rated_power_kW:
            found.append(f"low_speed_power_kW = {power:g}: must be below rated_power_kW = "
                         f"{self.rated_power_kW:g}")
        return found


@dataclass(frozen=True, kw_only=True)
class TorqueCurve:
    """λ(i) of a fluid coupler at one filling level (T = λ ρ D⁵ ω_in²)."""

    __pydantic_config__: ClassVar[Any] = _FINITE

    fill: Annotated[float, described("1", "Filling level, 1 = full working fill", gt=0, le=1)]
    speed_ratio: f.SpeedRatios
    torque_coefficient: f.TorqueCoefficients


def _curve_problems(index: int, curve: TorqueCurve) -> list[str]:
    where = f"torque_curves[{index}] (fill {curve.fill:g})"
    return [f"{where}: {problem}" for problem in f.torque_table_problems(curve.speed_ratio,
                                                                         curve.torque_coefficient)]


@dataclass(frozen=True, kw_only=True)
class CouplerRecord(CatalogRecord):
    """Hydrodynamic (fluid) coupler with its λ(i) curves per filling level."""

    KIND: ClassVar[str] = "couplers"
    ORDER: ClassVar[tuple[str, ...]] = ("max_power_kW", "name")

    diameter_m: f.CouplerDiameterM
    fluid_density_kg_m3: f.FluidDensityKgM3
    impeller_inertia_kgm2: f.ImpellerInertiaKgm2
    turbine_inertia_kgm2: f.TurbineInertiaKgm2
    min_power_kW: Annotated[
        float, described("kW", "Lowest rated power at the reference speed", gt=0, le=10000)
    ]
    max_power_kW: Annotated[
        float, described("kW", "Highest rated power at the reference speed", gt=0, le=10000)
    ]
    reference_speed_rpm: Annotated[
        float, described("r/min", "Input speed the power range applies at (power ∝ speed³)", gt=0, le=6000)
    ]
    fill_control: Literal["valve", "constant"] = "constant"
    torque_curves: list[TorqueCurve]

    def full_fill_curve(self) -> TorqueCurve:
        """The λ(i) curve at full working fill (fill = 1)."""
        return next(c for c in self.torque_curves if c.fill == 1.0)

    def power_range_kW(self, input_speed_rpm: float) -> tuple[float, float]:
        """Rated power range at another input speed [kW]: P ∝ ρ D⁵ ω³ at a given slip."""
        scale = (input_speed_rpm / self.reference_speed_rpm) ** 3
        return self.min_power_kW * scale, self.max_power_kW * scale

    def problems(self) -> list[str]:
        found = []
        if self.min_power_kW > self.max_power_kW:
            found.append(f"min_power_kW = {self.min_power_kW:g}: must not exceed "
                         f"max_power_kW = {self.max_power_kW:g}")
        if not any(c.fill == 1.0 for c in self.torque_curves):
            fills = [c.fill for c in self.torque_curves]
            found.append(f"torque_curves: fills {fills} must include the full fill 1.0")
        for index, curve in enumerate(self.torque_curves):
            found.extend(_curve_problems(index, curve))
        return found


@dataclass(frozen=True, kw_only=True)
class GearboxRecord(CatalogRecord):
    """Multi-stage reduction gearbox; shafts numbered from the input."""

    KIND: ClassVar[str] = "gearboxes"
    ORDER: ClassVar[tuple[str, ...]] = ("rated_output_torque_kNm", "name")

    stage_ratios: f.StageRatios
    shaft_inertias_kgm2: f.ShaftInertiasKgm2
    efficiency: f.GearboxEfficiency
    rated_output_torque_kNm: Annotated[float, described("kN·m", "Rated output torque", gt=0, le=1e4)]

    @property
    def total_ratio(self) -> float:
        """N_eq, the product of the stage ratios."""
        return math.prod(self.stage_ratios)

    def problems(self) -> list[str]:
        problem = f.shafts_problem(self.stage_ratios, self.shaft_inertias_kgm2)
        return [problem] if problem else []


@dataclass(frozen=True, kw_only=True)
class ChainRecord(CatalogRecord):
    """Round-link scraper chain (all strands together)."""

    KIND: ClassVar[str] = "chains"
    ORDER: ClassVar[tuple[str, ...]] = ("breaking_force_kN", "name")

    link_diameter_mm: f.LinkDiameterMm
    link_pitch_mm: f.LinkPitchMm
    grade: f.Grade
    strands: f.Strands
    arrangement: Annotated[Arrangement, Field(
        description="Strands in the pan: single-centre (1), twin outboard (2), double-centre (2); "
                    "empty for other strand counts")] | None = None
    breaking_force_kN: f.BreakingForceKN
    mass_per_m_kg: f.ChainMassKgPerM
    axial_stiffness_MN: f.AxialStiffnessMN

    @property
    def size(self) -> str:
        """The d×p designation, e.g. ``42x152``."""
        return f"{self.link_diameter_mm:g}x{self.link_pitch_mm:g}"

    def problems(self) -> list[str]:
        problem = f.stiffness_problem(self.axial_stiffness_MN, self.breaking_force_kN)
        return ([problem] if problem else []) + _arrangement_problems(self.arrangement, self.strands)

    @classmethod
    def upgraded(cls, data: dict[str, Any]) -> dict[str, Any]:
        return _with_arrangement(data)


def _with_arrangement(data: dict[str, Any]) -> dict[str, Any]:
    """Rows from before arrangements were kept: one strand runs in the centre, two are twin
    (the only two-strand chains the catalog held); other strand counts stay unnamed."""
    if "arrangement" in data or not isinstance(data.get("strands"), int):
        return data
    guessed = {1: "single-centre", 2: "twin"}.get(data["strands"])
    return {**data, "arrangement": guessed} if guessed else data


def _arrangement_problems(arrangement: str | None, strands: int) -> list[str]:
    if arrangement is None or ARRANGEMENT_STRANDS[arrangement] == strands:
        return []
    return [f"arrangement = {arrangement!r}: has {ARRANGEMENT_STRANDS[arrangement]} strand(s), "
            f"not strands = {strands}"]


@dataclass(frozen=True, kw_only=True)
class ChainGradeRecord(CatalogRecord):
    """Round-link chain steel grade: breaking stress and the fatigue S-N curve.

    Stresses are on a link's two-leg cross-section, 2·πd²/4 per strand (strands·2·πd²/4 for
    the chain). The S-N curve is N = N_ref·(Δσ_ref/Δσ)^m for a stress range Δσ above the
    fatigue limit; ranges below the limit do no damage. The S-N fields are named as in the
    project's :class:`afc_studio.project.model.Chain`, which takes them from the grade.
    """

    KIND: ClassVar[str] = "chain_grades"
    ORDER: ClassVar[tuple[str, ...]] = ("min_tensile_stress_MPa", "name")
    SN_FIELDS: ClassVar[tuple[str, ...]] = (
        "fatigue_reference_range_MPa", "fatigue_reference_cycles", "fatigue_slope", "fatigue_limit_MPa")

    grade: Annotated[
        str, Field(min_length=1, max_length=8, strict=True,
                   description="Steel grade (B, C, D) as the chains name it")
    ]
    min_tensile_stress_MPa: Annotated[
        float,
        described("MPa", "Minimum tensile (breaking) stress σ: F_min = 2·(πd²/4)·σ per strand",
                  gt=0, le=2000),
    ]
    fatigue_reference_range_MPa: f.FatigueReferenceRangeMPa
    fatigue_reference_cycles: f.FatigueReferenceCycles
    fatigue_slope: f.FatigueSlope
    fatigue_limit_MPa: f.FatigueLimitMPa

    def problems(self) -> list[str]:
        found = []
        # A limit at or above the reference range would make the reference point damage-free.
        if not self.fatigue_limit_MPa < self.fatigue_reference_range_MPa:
            found.append(f"fatigue_limit_MPa = {self.fatigue_limit_MPa:g}: must be below "
                         f"fatigue_reference_range_MPa = {self.fatigue_reference_range_MPa:g}")
        # A stress range above the breaking stress would break the link in the first cycle.
        if self.fatigue_reference_range_MPa > self.min_tensile_stress_MPa:
            found.append(f"fatigue_reference_range_MPa = {self.fatigue_reference_range_MPa:g}: must not "
                         f"exceed min_tensile_stress_MPa = {self.min_tensile_stress_MPa:g}")
        return found


@dataclass(frozen=True, kw_only=True)
class SprocketRecord(CatalogRecord):
    """Chain sprocket (drive wheel) for one chain size and strand count."""

    KIND: ClassVar[str] = "sprockets"
    ORDER: ClassVar[tuple[str, ...]] = ("link_diameter_mm", "link_pitch_mm", "strands", "teeth", "name")

    link_diameter_mm: Annotated[float, described("mm", "Chain wire diameter d it takes", gt=0, le=100)]
    link_pitch_mm: Annotated[float, described("mm", "Chain link pitch p it takes", gt=0, le=400)]
    strands: Annotated[int, described("1", "Chain strands it takes", ge=1, le=3)]
    arrangement: Annotated[Arrangement, Field(
        description="Chain arrangement it takes (single-centre, twin, double-centre); empty = any "
                    "of its strand count")] | None = None
    teeth: f.Teeth
    pitch_radius_m: f.PitchRadiusM
    inertia_kgm2: f.SprocketInertiaKgm2

    def fits(self, chain: ChainRecord) -> bool:
        """Whether this sprocket takes ``chain``: same d×p and strand count, and the same
        arrangement when both name one (a twin wheel has its rings far apart, a double-centre
        wheel close together)."""
        same = (self.link_diameter_mm, self.link_pitch_mm, self.strands) == (
            chain.link_diameter_mm, chain.link_pitch_mm, chain.strands)
        return same and (None in (self.arrangement, chain.arrangement)
                         or self.arrangement == chain.arrangement)

    def problems(self) -> list[str]:
        return _arrangement_problems(self.arrangement, self.strands)

    @classmethod
    def upgraded(cls, data: dict[str, Any]) -> dict[str, Any]:
        return _with_arrangement(data)


@dataclass(frozen=True, kw_only=True)
class ConverterRecord(CatalogRecord):
    """Frequency converter for one drive motor (drive_type "vfd")."""

    KIND: ClassVar[str] = "converters"
    ORDER: ClassVar[tuple[str, ...]] = ("rated_power_kW", "line_voltage_V", "name")

    rated_power_kW: f.RatedPowerKW
    line_voltage_V: f.LineVoltageV
    rated_current_A: Annotated[float, described("A", "Rated output current", gt=0, le=10000)]
    torque_limit_pct: Annotated[
        float, described("%", "Overload: torque limit, share of the motor's rated torque", gt=0, le=400)
    ]
    current_time_constant_ms: Annotated[
        float, described("ms", "Current loop's time constant", gt=0, le=1000)
    ]
    efficiency: Annotated[float, described("1", "Converter efficiency", gt=0, le=1)]

    def settings(self, **control: Any) -> VfdSettings:
        """The project's converter settings from this record; ``control`` sets the rest
        (follow, ramp, gains …)."""
        return VfdSettings(name=self.name, torque_limit_pct=self.torque_limit_pct,
                           current_time_constant_ms=self.current_time_constant_ms,
                           efficiency=self.efficiency, **control)


@dataclass(frozen=True, kw_only=True)
class CstRecord(CatalogRecord):
    """Controlled-start transmission: a gearbox with a wet multi-disc output clutch
    (drive_type "cst")."""

    KIND: ClassVar[str] = "cst_gearboxes"
    ORDER: ClassVar[tuple[str, ...]] = ("rated_output_torque_kNm", "name")

    stage_ratios: f.StageRatios
    shaft_inertias_kgm2: f.ShaftInertiasKgm2
    efficiency: f.GearboxEfficiency
    rated_output_torque_kNm: Annotated[float, described("kN·m", "Rated output torque", gt=0, le=1e4)]
    friction_coefficient: Annotated[float, described("1", "Friction coefficient μ of the wet discs",
                                                     gt=0, le=1)]
    friction_faces: Annotated[int, described("1", "Friction faces of the disc pack", ge=1, le=200)]
    mean_radius_m: Annotated[float, described("m", "Mean friction radius of the discs", gt=0, le=3)]
    face_area_m2: Annotated[float, described("m²", "Friction area of one face", gt=0, le=10)]
    max_pressure_bar: Annotated[float, described("bar", "Highest clutch pressure", gt=0, le=500)]

    @property
    def total_ratio(self) -> float:
        """N_eq, the product of the stage ratios."""
        return math.prod(self.stage_ratios)

    @property
    def clutch_capacity_kNm(self) -> float:
        """The clutch's torque at full pressure, μ·faces·r_mean·p·A, kN·m at the output."""
        return (self.friction_coefficient * self.friction_faces * self.mean_radius_m
                * self.max_pressure_bar * 1e5 * self.face_area_m2 / 1e3)

    def settings(self, **control: Any) -> CstSettings:
        """The project's CST settings from this record; ``control`` sets the rest."""
        return CstSettings(name=self.name, friction_coefficient=self.friction_coefficient,
                           friction_faces=self.friction_faces, mean_radius_m=self.mean_radius_m,
                           face_area_m2=self.face_area_m2, max_pressure_bar=self.max_pressure_bar,
                           **control)

    def problems(self) -> list[str]:
        problem = f.shafts_problem(self.stage_ratios, self.shaft_inertias_kgm2)
        found = [problem] if problem else []
        if self.clutch_capacity_kNm < self.rated_output_torque_kNm:
            found.append(f"max_pressure_bar = {self.max_pressure_bar:g}: the clutch's capacity "
                         f"{self.clutch_capacity_kNm:.0f} kN·m must reach rated_output_torque_kNm = "
                         f"{self.rated_output_torque_kNm:g}")
        return found


@dataclass(frozen=True, kw_only=True)
class TensionerRecord(CatalogRecord):
    """Hydraulic tail tensioner: the sliding tail frame, its cylinders and accumulator (the
    project's :class:`~afc_studio.project.model.Tensioner` without its control settings)."""

    KIND: ClassVar[str] = "tensioners"
    ORDER: ClassVar[tuple[str, ...]] = ("stroke_m", "cylinder_area_cm2", "name")

    frame_mass_kg: f.FrameMassKg
    cylinder_area_cm2: f.CylinderAreaCm2
    stroke_m: f.StrokeM
    stop_stiffness_MN_m: f.StopStiffnessMNm
    friction_static_kN: f.FrameFrictionStaticKN
    friction_sliding_kN: f.FrameFrictionSlidingKN
    gas_volume_l: f.GasVolumeL
    polytropic_exponent: f.PolytropicExponent
    relief_pressure_bar: f.ReliefPressureBar
    oil_bulk_modulus_MPa: f.OilBulkModulusMPa
    dead_volume_l: f.DeadVolumeL
    max_speed_mm_s: f.PumpSpeedMmS

    @property
    def max_force_kN(self) -> float:
        """The cylinders' force at the relief pressure, kN: p · A."""
        return self.relief_pressure_bar * 1e5 * self.cylinder_area_cm2 * 1e-4 / 1e3

    def settings(self, **control: Any) -> Tensioner:
        """The project's tensioner from this record; ``control`` sets the rest (mode, start
        extension, controller …)."""
        hardware = {k.name: getattr(self, k.name) for k in dataclasses.fields(self)
                    if k.name in Tensioner.model_fields}
        return Tensioner(**{**hardware, "name": self.name, **control})

    def problems(self) -> list[str]:
        if self.friction_sliding_kN > self.friction_static_kN:
            return [f"friction_sliding_kN = {self.friction_sliding_kN:g}: must be ≤ "
                    f"friction_static_kN = {self.friction_static_kN:g} kN"]
        return []


@dataclass(frozen=True, kw_only=True)
class ConveyorRecord(CatalogRecord):
    """An existing conveyor product, for reference and comparison."""

    KIND: ClassVar[str] = "conveyors"
    ORDER: ClassVar[tuple[str, ...]] = ("installed_power_kW", "name")

    length_m: Annotated[float, described("m", "Conveying length", gt=0, le=1000)]
    capacity_t_h: Annotated[float, described("t/h", "Rated capacity", gt=0, le=10000)]
    chain_speed_m_s: Annotated[float, described("m/s", "Chain speed", gt=0, le=5)]
    installed_power_kW: Annotated[float, described("kW", "Installed power, all drives", gt=0, le=20000)]
    head_drives: Annotated[int, described("1", "Drives at the head (main gate)", ge=1, le=MAX_DRIVES)]
    tail_drives: Annotated[int, described(
        "1", "Drives at the tail; 0 = a head-only conveyor (an idler sprocket at the tail)",
        ge=0, le=MAX_DRIVES - 1)]
    chain: Annotated[str, Field(min_length=1, max_length=80, strict=True, description="Chain designation")]
    # The power train of every drive, by catalog name; empty = not stated (rows from before
    # they were kept): starting a project from the conveyor keeps the project's own part.
    motor: Annotated[str, Field(max_length=80, strict=True, description="Motor of each drive")] = ""
    coupler: Annotated[str, Field(max_length=80, strict=True, description="Fluid coupler of each drive")] = ""
    gearbox: Annotated[str, Field(max_length=80, strict=True, description="Gearbox of each drive")] = ""
    sprocket: Annotated[str, Field(max_length=80, strict=True, description="Sprocket of the drives")] = ""

    COMPONENTS: ClassVar[dict[str, str]] = {
        "motor": "motors", "coupler": "couplers", "gearbox": "gearboxes", "sprocket": "sprockets"}
    LEGACY_FIELDS: ClassVar[tuple[str, ...]] = ("drive_count",)

    @property
    def drive_count(self) -> int:
        """Drives in all."""
        return self.head_drives + self.tail_drives

    @property
    def layout(self) -> str:
        """Drives at the head + drives at the tail, e.g. ``2+1``."""
        return f"{self.head_drives}+{self.tail_drives}"

    def problems(self) -> list[str]:
        if self.drive_count <= MAX_DRIVES:
            return []
        return [f"head_drives = {self.head_drives}, tail_drives = {self.tail_drives}: at most "
                f"{MAX_DRIVES} drives in all"]

    @classmethod
    def upgraded(cls, data: dict[str, Any]) -> dict[str, Any]:
        """An old row's ``drive_count``: one drive at the head, two as 1+1, three as 2+1, four
        as 2+2 (the tail takes the smaller half)."""
        if "drive_count" not in data:
            return data
        data = dict(data)
        count = data.pop("drive_count")
        if isinstance(count, bool) or not isinstance(count, int | float) or count != int(count) \
                or not 1 <= count <= MAX_DRIVES:
            raise RecordError([f"drive_count = {json.dumps(count, default=str)}: must be a whole "
                               f"number from 1 to {MAX_DRIVES} (it becomes head_drives and tail_drives)"])
        if "head_drives" in data or "tail_drives" in data:
            raise RecordError(["drive_count: give either drive_count (old form) or head_drives and "
                               "tail_drives, not both"])
        tail = int(count) // 2
        return {**data, "head_drives": int(count) - tail, "tail_drives": tail}


@dataclass(frozen=True, kw_only=True)
class SchemeRecord(CatalogRecord):
    """A saved design scheme: the project snapshot and its key figures."""

    KIND: ClassVar[str] = "schemes"
    ORDER: ClassVar[tuple[str, ...]] = ("created_at", "name")

    created_at: Annotated[str, Field(min_length=10, max_length=40, strict=True,
                                     description="ISO 8601 time, UTC")]
    project_json: Annotated[str, Field(min_length=2, strict=True, description="The project file text")]
    key_figures: Annotated[dict[str, Annotated[float, Strict()]],
                           Field(description="Headline figures, units in the keys")]


RECORD_TYPES: dict[str, type[CatalogRecord]] = {
    cls.KIND: cls
    for cls in (MotorRecord, CouplerRecord, GearboxRecord, ChainRecord, ChainGradeRecord,
                SprocketRecord, ConveyorRecord, SchemeRecord, ConverterRecord, CstRecord,
                TensionerRecord)
}
KINDS = tuple(RECORD_TYPES)
_ADAPTERS: dict[type, TypeAdapter[Any]] = {}


def record_type(kind: str) -> type[CatalogRecord]:
    """The record class of a catalog kind; unknown kinds name the allowed ones."""
    try:
        return RECORD_TYPES[kind]
    except KeyError:
        raise RecordError([f"kind = {kind!r}: must be one of {', '.join(KINDS)}"]) from None


def record_fields(cls: type[CatalogRecord]) -> list[str]:
    """Field names of a record class, in declaration order."""
    return [f.name for f in dataclasses.fields(cls)]


def optional_type(hint: Any) -> tuple[Any, bool]:
    """The type of a field's hint without ``| None``, and whether it had it (the field may be empty)."""
    if typing.get_origin(hint) in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        if len(args) == 1 and len(typing.get_args(hint)) == 2:
            return args[0], True
    return hint, False


@functools.cache
def type_hints(cls: type, include_extras: bool = False) -> dict[str, Any]:
    """``typing.get_type_hints`` of a record class, once per class: evaluating the annotations
    costs milliseconds, and reading the seed data asked for them per cell (2 s per new catalog).
    The result is shared: read it, do not change it."""
    return typing.get_type_hints(cls, include_extras=include_extras)


@functools.cache
def structured_fields(cls: type[CatalogRecord]) -> frozenset[str]:
    """Fields holding lists or mappings (JSON in a CSV cell or a database column)."""
    hints = type_hints(cls)
    fields = record_fields(cls)
    return frozenset(name for name, hint in hints.items()
                     if typing.get_origin(optional_type(hint)[0]) in (list, dict) and name in fields)


def _limits(cls: type, field: str) -> str:
    hint = optional_type(type_hints(cls, include_extras=True).get(field))[0]
    for info in getattr(hint, "__metadata__", ()):
        if isinstance(info, FieldInfo) and (text := allowed_range(info)):
            return text
    return ""


def _describe(cls: type[CatalogRecord], error: Mapping[str, Any]) -> str:
    loc = tuple(error["loc"])
    field = "".join(f"[{p}]" if isinstance(p, int) else (f".{p}" if i else str(p))
                    for i, p in enumerate(loc))
    value = error.get("input")
    if error["type"] == "missing":
        return f"{field}: is required"
    shown = json.dumps(value, ensure_ascii=False, default=str)
    limits = _limits(cls, str(loc[0])) if len(loc) == 1 else ""
    return f"{field} = {shown}: {error['msg']}" + (f" ({limits})" if limits else "")


def validate_record(kind: str, data: Mapping[str, Any]) -> CatalogRecord:
    """A record of ``kind`` from raw data; raises :class:`RecordError` listing every problem."""
    cls = record_type(kind)
    data = cls.upgraded(dict(data))
    known = set(record_fields(cls))
    unknown = sorted(set(data) - known)
    if unknown:
        raise RecordError([f"{name}: unknown field for {kind} (fields: {', '.join(sorted(known))})"
                           for name in unknown])
    adapter = _ADAPTERS.get(cls)
    if adapter is None:
        adapter = _ADAPTERS[cls] = TypeAdapter(cls)
    try:
        record = adapter.validate_python(dict(data))
    except ValidationError as exc:
        raise RecordError([_describe(cls, e) for e in exc.errors()]) from None
    # Texts reach terminals and reports: no escape sequences. Tabs and line breaks stay allowed
    # (spreadsheets hold them, the CSV export quotes them); a scheme's project JSON is checked
    # when it is loaded as a project.
    found = [problem for name in record_fields(cls) if name != "project_json"
             and isinstance(value := getattr(record, name), str)
             and (problem := f.control_problem(name, value, free_text=True))]
    found += record.problems()
    if found:
        raise RecordError(found)
    return record


def record_to_dict(record: CatalogRecord) -> dict[str, Any]:
    """Every field of a record as JSON-ready data (nested curves become objects)."""
    return dataclasses.asdict(record)


def same_content(a: CatalogRecord, b: CatalogRecord) -> bool:
    """Equal in everything but the database id and the seed/user source."""
    return dataclasses.replace(a, id=None, source="user") == dataclasses.replace(b, id=None, source="user")
