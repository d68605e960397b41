"""Settings of the drive types beside the direct-on-line motor: frequency converter and CST.

A drive's ``drive_type`` chooses its law (:mod:`afc_studio.engine.modern_drives`):

- ``dol``: today's motor on the supply, behind a fluid coupler or rigid (``Scenario.couplers``);
- ``vfd``: a frequency converter feeding the motor, field-oriented: the torque follows a
  commanded value; the motor turns its gearbox rigidly (the drive's coupler is not fitted);
- ``cst``: a controlled-start transmission: the motor turns the gearbox's input, a wet
  multi-disc clutch in the gearbox slips until it locks (the coupler is not fitted).

A follower names the drive it follows (its master) by drive name (``head``, ``tail``, …).
Every field has a default, so files without these settings load unchanged (schema 3).
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationInfo, field_validator

from afc_studio.project.fields import control_problem, quantity

DriveType = Literal["dol", "vfd", "cst"]


class _Settings(BaseModel):
    """Strict like every project part (see :class:`afc_studio.project.model.Document`)."""

    model_config = ConfigDict(extra="forbid", validate_assignment=True, strict=True,
                              allow_inf_nan=False)

    @field_validator("*", mode="after")
    @classmethod
    def _printable(cls, value: object, info: ValidationInfo) -> object:
        if isinstance(value, str) and (problem := control_problem(str(info.field_name), value)):
            raise ValueError(problem)
        return value


class VfdSettings(_Settings):
    """A frequency converter with field-oriented control of its motor."""

    name: str = Field("", description="Catalog designation of the converter", max_length=80)
    follow: str = Field(
        "", description="Drive whose torque or speed this one follows (a follower); "
        "empty = speed-controlled master", max_length=20,
    )
    follower_mode: Literal["torque", "droop"] = Field(
        "torque", description="A follower's control: 'torque' (the master's torque × share) or "
        "'droop' (own speed control, the speed set falling with torque)",
    )
    torque_share: float = quantity(
        1.0, "1", "A torque follower's torque set as a share of its master's motor torque", gt=0, le=5
    )
    droop_pct: float = quantity(
        0.0, "%", "Speed set's fall at rated torque in speed control (give a droop follower and "
        "its master the same: they share alike)", ge=0, le=20
    )
    torque_limit_pct: float = quantity(
        150.0, "%", "Converter's torque limit, share of the motor's rated torque", gt=0, le=400
    )
    speed_setpoint_pct: float = quantity(
        100.0, "%", "Motor speed set, share of its rated speed", gt=0, le=150
    )
    ramp_time_s: float = quantity(10.0, "s", "Speed ramp from standstill to the speed set", gt=0, le=600)
    s_curve: bool = Field(True, description="Round the ramp's ends (S-curve: no jerk at start and end)")
    current_time_constant_ms: float = quantity(
        10.0, "ms", "Current loop's lag: the torque follows its command with this time constant",
        gt=0, le=1000,
    )
    speed_gain_pu: float = quantity(
        20.0, "1", "Speed controller's gain: rated torques per rated speed of error", gt=0, le=1000
    )
    speed_integral_time_s: float = quantity(
        0.5, "s", "Speed controller's integral time", gt=0, le=100
    )
    efficiency: float = quantity(0.97, "1", "Converter efficiency", gt=0, le=1)


class CstSettings(_Settings):
    """A controlled-start transmission: the gearbox's wet multi-disc output clutch."""

    name: str = Field("", description="Catalog designation of the CST gearbox", max_length=80)
    follow: str = Field(
        "", description="Drive whose torque this one shares (closed loop on load share); "
        "empty = its own control", max_length=20,
    )
    control: Literal["ramp", "speed"] = Field(
        "ramp", description="Clutch pressure: 'ramp' (rises over the ramp time) or 'speed' "
        "(closed loop on the chain speed following a ramp); a follower closes its loop on load share",
    )
    torque_share: float = quantity(
        1.0, "1", "A follower's clutch torque set as a share of its master's", gt=0, le=5
    )
    friction_coefficient: float = quantity(0.1, "1", "Friction coefficient μ of the wet discs", gt=0, le=1)
    friction_faces: int = quantity(24, "1", "Friction faces of the disc pack", ge=1, le=200)
    mean_radius_m: float = quantity(0.42, "m", "Mean friction radius of the discs", gt=0, le=3)
    face_area_m2: float = quantity(0.2, "m²", "Friction area of one face", gt=0, le=10)
    max_pressure_bar: float = quantity(14.0, "bar", "Highest clutch pressure", gt=0, le=500)
    engage_delay_s: float = quantity(
        4.0, "s", "The motor runs up unloaded; the clutch starts to close this long after switch-on",
        ge=0, le=600,
    )
    ramp_time_s: float = quantity(
        15.0, "s", "Pressure ramp to full, or the chain speed reference's ramp", gt=0, le=600
    )
    pressure_time_constant_s: float = quantity(
        0.2, "s", "Hydraulic lag: the pressure follows its command with this time constant", gt=0, le=10
    )
    speed_gain_pu: float = quantity(
        2.0, "1", "Closed loop's gain: full pressures per rated chain speed (or rated torque) of error",
        gt=0, le=1000,
    )
    integral_time_s: float = quantity(1.0, "s", "Closed loop's integral time", gt=0, le=100)

    @property
    def capacity_Nm(self) -> float:
        """Torque the clutch transmits at full pressure, N·m at the gearbox output:
        μ · faces · r_mean · p · A."""
        return (self.friction_coefficient * self.friction_faces * self.mean_radius_m
                * self.max_pressure_bar * 1e5 * self.face_area_m2)
