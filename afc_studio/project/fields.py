"""The vocabulary of component fields: each field's type, unit, description and bounds, once.

The project document (:mod:`afc_studio.project.model`) and the catalog records
(:mod:`afc_studio.catalog.records`) annotate their fields with these types, and the catalog
tables (:mod:`afc_studio.catalog.orm`) derive their columns from the records, so a bound or a
description changes in one place. A type is ``Annotated[float, Field(...)]`` whose metadata
carries the unit (``json_schema_extra["unit"]``, ``"1"`` for dimensionless) and the allowed
range; forms and error messages read both from there.
"""

from __future__ import annotations

import itertools
from typing import Annotated, Any

from pydantic import Field
from pydantic.fields import FieldInfo


def described(unit: str, description: str, **limits: Any) -> Any:
    """Field metadata without a default: unit, description and the allowed range."""
    return Field(description=description, json_schema_extra={"unit": unit}, **limits)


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
Designation = Annotated[str, Field(min_length=1, max_length=80, description="Catalog designation")]

# Induction motor, nameplate
RatedPowerKW = Annotated[float, described("kW", "Rated shaft power", gt=0, le=10000)]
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

# Gearbox
StageRatios = Annotated[
    list[Annotated[float, Field(gt=0, le=100)]], described("1", "Ratio of each stage, input to output")
]
ShaftInertiasKgm2 = Annotated[
    list[Annotated[float, Field(ge=0, le=1e6)]],
    described("kg·m²", "Effective inertia of each shaft, input first (one more than stages)"),
]
GearboxEfficiency = Annotated[float, described("1", "Gearbox efficiency η_G", gt=0, le=1)]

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
Grade = Annotated[str, Field(min_length=1, max_length=8, description="Steel grade (B, C, D)")]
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


def below_synchronous(rated_speed_rpm: float, frequency_Hz: float, pole_pairs: int) -> str:
    """The problem of a rated speed at or above n0 = 60 f / p [r/min]; empty when below."""
    synchronous = 60.0 * frequency_Hz / pole_pairs
    if rated_speed_rpm < synchronous:
        return ""
    return (f"rated_speed_rpm = {rated_speed_rpm:g}: must be below the synchronous speed "
            f"{synchronous:g} r/min (60·frequency_Hz/pole_pairs)")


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
