"""The vocabulary of component fields: each field's type, unit, description and bounds, once.

The project document (:mod:`afc_studio.project.model`) and the catalog records
(:mod:`afc_studio.catalog.records`) annotate their fields with these types, and the catalog
tables (:mod:`afc_studio.catalog.orm`) derive their columns from the records, so a bound or a
description changes in one place. A type is ``Annotated[float, Field(...)]`` whose metadata
carries the unit (``json_schema_extra["unit"]``, ``"1"`` for dimensionless) and the allowed
range; forms and error messages read both from there.

The types are strict, as a JSON document needs: a number field takes an integer or a real but
not ``true``, ``"1"`` or a non-finite value, a whole-number field takes no ``2.5`` nor ``true``,
a text field takes no number.
"""

from __future__ import annotations

import itertools
import json
import math
import re
from typing import Annotated, Any, ClassVar

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator
from pydantic.fields import FieldInfo

# Control characters (C0, DEL, C1) would reach terminals and reports raw (escape sequences).
_CONTROL = re.compile(r"[\x00-\x1f\x7f-\x9f]")
# Free texts (notes, descriptions) may hold line breaks and tabs, nothing else of the kind.
_CONTROL_IN_TEXT = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f]")


def described(unit: str, description: str, **limits: Any) -> Any:
    """Field metadata without a default: unit, description and the allowed range (strict)."""
    return Field(description=description, json_schema_extra={"unit": unit}, strict=True, **limits)


def control_problem(name: str, text: str, free_text: bool = False) -> str:
    """The problem of a text holding control characters (escape sequences and the like);
    ``free_text`` allows line breaks and tabs. Empty when the text is clean."""
    found = (_CONTROL_IN_TEXT if free_text else _CONTROL).search(text)
    if found is None:
        return ""
    return (f"{name} = {json.dumps(text[:40], ensure_ascii=True)}: holds the control character "
            f"{found.group()!r} at position {found.start()}; use printable characters only")


class StrictData(BaseModel):
    """A part of the document as strict as the rest: no "0.15" or true for a number, no 2.5
    for a whole number, no NaN or ±∞, no unknown key; texts without control characters (the
    fields named in ``FREE_TEXT`` may hold line breaks and tabs)."""

    FREE_TEXT: ClassVar[frozenset[str]] = frozenset({"description"})
    model_config = ConfigDict(extra="forbid", validate_assignment=True, strict=True,
                              allow_inf_nan=False)

    @field_validator("*", mode="after")
    @classmethod
    def _printable(cls, value: Any, info: ValidationInfo) -> Any:
        if isinstance(value, str) and (problem := control_problem(
                str(info.field_name), value, free_text=info.field_name in cls.FREE_TEXT)):
            raise ValueError(problem)
        return value


def quantity(default: Any, unit: str, description: str, **limits: Any) -> Any:
    """A model field with its default, unit and description in the metadata."""
    return Field(default, description=description, json_schema_extra={"unit": unit}, **limits)


def field_unit(info: FieldInfo) -> str:
    """The unit in a field's metadata; empty for dimensionless ("1") or unitless fields."""
    extra = info.json_schema_extra if isinstance(info.json_schema_extra, dict) else {}
    unit = str(extra.get("unit", ""))
    return "" if unit == "1" else unit


def field_bounds(info: FieldInfo, joiner: str = " and ") -> str:
    """``> 0 and ≤ 1000`` from a field's constraints (empty when unbounded)."""
    bounds = []
    for item in info.metadata:
        for attr, sign in (("gt", ">"), ("ge", "≥"), ("lt", "<"), ("le", "≤")):
            value = getattr(item, attr, None)
            if value is not None:
                bounds.append(f"{sign} {value:g}")
    return joiner.join(bounds)


def allowed_range(info: FieldInfo) -> str:
    """``allowed > 0 and ≤ 1000 kW`` for error messages (empty when unbounded)."""
    bounds = field_bounds(info)
    return f"allowed {bounds} {field_unit(info)}".rstrip() if bounds else ""


# Every component
Designation = Annotated[
    str, Field(min_length=1, max_length=80, strict=True, description="Catalog designation")]

# Induction motor, nameplate
# At least 1 kW: a vanishing rating makes the utilisation (power over rated) infinite.
RatedPowerKW = Annotated[float, described("kW", "Rated shaft power", ge=1, le=10000)]
RatedSpeedRpm = Annotated[float, described("r/min", "Rated speed", gt=0, le=6000)]
RatedTorqueNm = Annotated[float, described("N·m", "Rated torque", gt=0, le=1e6)]
LineVoltageV = Annotated[float, described("V", "Rated line voltage", gt=0, le=20000)]
FrequencyHz = Annotated[float, described("Hz", "Supply frequency", gt=0, le=400)]
PolePairs = Annotated[int, described("1", "Number of pole pairs", ge=1, le=12)]
PowerFactor = Annotated[float, described("1", "Rated power factor", gt=0, le=1)]
MotorEfficiency = Annotated[float, described("1", "Rated efficiency", gt=0, le=1)]
BreakdownTorqueRatio = Annotated[float, described("1", "λm = T_max / T_N", gt=1, le=6)]
StartingTorqueRatio = Annotated[float, described("1", "λst = T_start / T_N", gt=0, le=6)]
RotorInertiaKgm2 = Annotated[float, described("kg·m²", "Rotor inertia", gt=0, le=1e4)]
RotorResistanceOhm = Annotated[float, described("Ω", "Rotor resistance per phase", ge=0, le=100)]

# Fluid coupler
CouplerDiameterM = Annotated[float, described("m", "Active (turbine) diameter D", gt=0, le=3)]
FluidDensityKgM3 = Annotated[float, described("kg/m³", "Working fluid density ρ_F", gt=0, le=2000)]
ImpellerInertiaKgm2 = Annotated[float, described("kg·m²", "Impeller-shaft inertia J_Fin", ge=0, le=1e4)]
TurbineInertiaKgm2 = Annotated[float, described("kg·m²", "Turbine-shaft inertia J_Fout", ge=0, le=1e4)]

# Fluid coupler: the λ(i) table (T = λ ρ D⁵ ω_in²); λ of real couplers is of order 0.01
SpeedRatios = Annotated[
    list[Annotated[float, Field(ge=0, le=1, strict=True)]],
    described("1", "Speed ratios i = turbine/impeller of the λ table, rising from 0 to 1",
              max_length=200),
]
TorqueCoefficients = Annotated[
    list[Annotated[float, Field(ge=0, le=1, strict=True)]],
    described("1", "Torque coefficient λ(i), falling to 0 at i = 1", max_length=200),
]

# Gearbox
StageRatios = Annotated[
    # At least 0.1: a stage that speeds up more than tenfold is no conveyor gearbox, and a
    # vanishing ratio divides the reflected inertia by zero (found by make fuzz).
    list[Annotated[float, Field(ge=0.1, le=100, strict=True)]],
    described("1", "Ratio of each stage, input to output", min_length=1, max_length=10)
]
ShaftInertiasKgm2 = Annotated[
    list[Annotated[float, Field(ge=0, le=1e6, strict=True)]],
    described("kg·m²", "Effective inertia of each shaft, input first (one more than stages)",
              max_length=11),
]
GearboxEfficiency = Annotated[float, described("1", "Gearbox efficiency η_G", gt=0, le=1)]

# Hydraulic tail tensioner (the hardware; its control mode and controller are the project's)
FrameMassKg = Annotated[float, described(
    "kg", "Mass of the sliding tail frame with its sprocket (and drive)", gt=0, le=1e6)]
CylinderAreaCm2 = Annotated[float, described(
    "cm²", "Piston area of the cylinders together (two of 160 mm bore: 402 cm²)", gt=0, le=1e5)]
StrokeM = Annotated[float, described("m", "Stroke of the cylinder", gt=0, le=5)]
StopStiffnessMNm = Annotated[float, described(
    "MN/m", "Stiffness of the end stops at either end of the stroke", gt=0, le=1e5)]
FrameFrictionStaticKN = Annotated[float, described(
    "kN", "Static friction of the frame on its base", ge=0, le=1e4)]
FrameFrictionSlidingKN = Annotated[float, described(
    "kN", "Sliding friction of the frame on its base", ge=0, le=1e4)]
GasVolumeL = Annotated[float, described(
    "l", "Accumulator gas volume at the set pretension (pressure mode)", gt=0, le=1e4)]
PolytropicExponent = Annotated[float, described(
    "1", "Exponent κ of the gas law p·V^κ = const (1 isothermal, 1.4 adiabatic)", ge=1, le=1.7)]
ReliefPressureBar = Annotated[float, described(
    "bar", "Opening pressure of the relief valve on the cylinder", gt=0, le=1000)]
OilBulkModulusMPa = Annotated[float, described(
    "MPa", "Bulk modulus of the oil closed in the cylinder (automatic mode)", gt=0, le=1e4)]
DeadVolumeL = Annotated[float, described(
    "l", "Oil in hoses and cylinder ends beside the swept volume (automatic mode)", gt=0, le=1e4)]
PumpSpeedMmS = Annotated[float, described(
    "mm/s", "Fastest the controller extends or retracts (its pump's rate limit)", gt=0, le=1e4)]

# Round-link chain (all strands together) and its steel's S-N curve
LinkDiameterMm = Annotated[float, described("mm", "Round-link wire diameter d", gt=0, le=100)]
LinkPitchMm = Annotated[float, described("mm", "Link pitch p", gt=0, le=400)]
Strands = Annotated[int, described("1", "Number of chain strands", ge=1, le=3)]
ChainMassKgPerM = Annotated[
    float, described("kg/m", "Chain with scrapers, per metre of loop", gt=0, le=2000)
]
AxialStiffnessMN = Annotated[
    float, described("MN", "Axial stiffness EA of all strands together", gt=0, le=1e5)
]
BreakingForceKN = Annotated[
    float, described("kN", "Minimum breaking force of all strands together", gt=0, le=1e5)
]
Grade = Annotated[str, Field(min_length=1, max_length=8, strict=True, description="Steel grade (B, C, D)")]
FatigueReferenceRangeMPa = Annotated[float, described(
    "MPa", "S-N curve: stress range that the chain survives fatigue_reference_cycles times", gt=0, le=2000)]
FatigueReferenceCycles = Annotated[float, described(
    "1", "S-N curve: cycles to failure at the reference stress range", gt=0, le=1e12)]
FatigueSlope = Annotated[float, described("1", "S-N curve: exponent m of N ∝ Δσ^−m", gt=0, le=20)]
FatigueLimitMPa = Annotated[float, described(
    "MPa", "S-N curve: stress ranges below this cause no damage", ge=0, le=2000)]

# Sprocket
Teeth = Annotated[int, described("1", "Number of teeth (pockets)", ge=3, le=20)]
PitchRadiusM = Annotated[float, described("m", "Effective pitch radius r", gt=0, le=2)]
SprocketInertiaKgm2 = Annotated[float, described("kg·m²", "Sprocket and shaft inertia", ge=0, le=1e5)]


def synchronous_speed_rpm(frequency_Hz: float, pole_pairs: int) -> float:
    """n0 = 60·f/p [r/min] of a motor of ``pole_pairs`` on a supply of ``frequency_Hz``: the one
    place it is computed (model, catalog, engine, report)."""
    return 60.0 * frequency_Hz / pole_pairs


def below_synchronous(rated_speed_rpm: float, frequency_Hz: float, pole_pairs: int) -> str:
    """The problem of a rated speed at or above n0 = 60 f / p [r/min]; empty when below."""
    synchronous = synchronous_speed_rpm(frequency_Hz, pole_pairs)
    if rated_speed_rpm < synchronous:
        return ""
    return (f"rated_speed_rpm = {rated_speed_rpm:g}: must be below the synchronous speed "
            f"{synchronous:g} r/min (60·frequency_Hz/pole_pairs)")


def motor_slip_problems(rated_speed_rpm: float, frequency_Hz: float, pole_pairs: int,
                        breakdown_torque_ratio: float, starting_torque_ratio: float) -> list[str]:
    """What makes the simplified motor's torque curve (18)–(27) impossible, blaming the field at
    fault: a breakdown slip s_m = s_N·(λm + √(λm² − 1)) at or beyond standstill is a rated speed
    (or pole count) that does not fit, a starting torque above the curve's reach (2/3·λm·√(1.5/s_m)
    times rated) is the starting-torque ratio. Call it on a rated speed below synchronous."""
    synchronous = synchronous_speed_rpm(frequency_Hz, pole_pairs)
    rated_slip = (synchronous - rated_speed_rpm) / synchronous
    lam = breakdown_torque_ratio
    reach = lam + math.sqrt(max(lam * lam - 1.0, 0.0))
    breakdown_slip = rated_slip * reach
    if breakdown_slip >= 1.0:
        lowest = synchronous * (1.0 - 1.0 / reach)
        return [f"rated_speed_rpm = {rated_speed_rpm:g}: with pole_pairs = {pole_pairs} and "
                f"frequency_Hz = {frequency_Hz:g} (synchronous {synchronous:g} r/min) the rated slip "
                f"{rated_slip:.3g} puts the breakdown slip beyond standstill; must be above "
                f"{lowest:.0f} r/min (check rated_speed_rpm and pole_pairs)"]
    highest = 2.0 / 3.0 * lam * math.sqrt(1.5 / breakdown_slip) if breakdown_slip > 0 else math.inf
    if starting_torque_ratio >= highest * (1.0 - 1e-9):
        return [f"starting_torque_ratio = {starting_torque_ratio:g}: must be below {highest:.3g} "
                f"with breakdown_torque_ratio = {lam:g} at the breakdown slip {breakdown_slip:.3g} "
                f"(from rated_speed_rpm = {rated_speed_rpm:g})"]
    return []


# Steel round-link chain stretches well under 5 % before it breaks (its elastic strain at the
# breaking force is about 1.5 %), so EA below 5 × the breaking force is not a chain.
MAX_BREAKING_STRAIN = 0.2


def stiffness_problem(axial_stiffness_MN: float, breaking_force_kN: float) -> str:
    """The problem of an axial stiffness too low for a steel chain; empty when plausible."""
    lowest = breaking_force_kN / 1000.0 / MAX_BREAKING_STRAIN
    if axial_stiffness_MN >= lowest:
        return ""
    return (f"axial_stiffness_MN = {axial_stiffness_MN:g}: must be at least {lowest:g} MN, "
            f"breaking_force_kN / {MAX_BREAKING_STRAIN:g} (the chain would stretch more than "
            f"{100 * MAX_BREAKING_STRAIN:g} % before breaking; steel chain stretches about 1.5 %)")


def shafts_problem(stage_ratios: list[float], shaft_inertias_kgm2: list[float]) -> str:
    """The problem of a gearbox without one shaft inertia per shaft; empty when it has them."""
    if stage_ratios and len(shaft_inertias_kgm2) == len(stage_ratios) + 1:
        return ""
    return (f"shaft_inertias_kgm2 has {len(shaft_inertias_kgm2)} values for "
            f"{len(stage_ratios)} stages: give one per shaft (stages + 1)")


def torque_table_problems(speed_ratio: list[float], torque_coefficient: list[float]) -> list[str]:
    """What is wrong with a coupler's λ(i) table: equal lengths (≥ 3), i rising strictly from
    0 to 1, λ ≥ 0 ending at 0 (no torque without slip)."""
    i, lam = speed_ratio, torque_coefficient
    if len(i) != len(lam) or len(i) < 3:
        return [f"speed_ratio has {len(i)} and torque_coefficient {len(lam)} points: "
                "they must be of equal length, at least 3"]
    found = []
    if i[0] != 0.0 or i[-1] != 1.0 or any(b <= a for a, b in itertools.pairwise(i)):
        found.append(f"speed_ratio = {i}: must rise strictly from 0 to 1")
    if lam[-1] != 0.0 or any(v < 0 for v in lam):
        found.append(f"torque_coefficient = {lam}: must be ≥ 0 and end at 0 (no torque at i = 1)")
    return found
