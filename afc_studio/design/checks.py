"""Stage 1's checks: every shortfall of the preliminary design against the objectives.

The design's figures and the project's own components (what stage 2 simulates) are checked:
capacity at the chain speed the project's drives give (the target speed only sizes the
design), the chain's static safety factor, installed over demanded power per drive, the
drives' chain speed against the target, the spread of the drives' no-load chain speeds (all
drives pull one chain: above :data:`SPEED_SPREAD_LIMIT` the fastest drives carry the load and
the others are dragged along as generators), and the motors and chain against their need on
both sides (too small below 1 ×, oversized above :data:`OVERSIZE_FACTOR` ×). Each check has
the shape of stage 3's (name, value, unit, limit, passed, margin in the unit; positive passes),
so the table, the navigator and the report treat both alike. Names are English; the GUI
translates them (context ``design``), and the details, which are phrases
(:class:`DesignCheck`), template by template.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from afc_studio.checks import Check
from afc_studio.design.physics import capacity_from_bulk_mass_t_h
from afc_studio.design.preliminary import DesignResult
from afc_studio.design.wording import Phrase, phrase, template
from afc_studio.engine.components import pchip, rated_chain_speed_m_s
from afc_studio.project.model import Drive, Project, drive_end

OVERSIZE_FACTOR = 2.0
"""A component offering more than this × its need (motor power, coupler power, gearbox torque,
chain breaking force) is oversized: twice the need is more than any margin asks, so the design
pays for a component the catalog has nothing smaller in place of (or the user forced). The
selection flags such picks; the checks flag such project components."""
SPEED_SPREAD_LIMIT = 0.01
"""Largest spread (fastest − slowest)/slowest of the drives' no-load chain speeds [1]. The drives
of one chain run at one speed; a drive whose no-load speed is 1 % above another's takes the
load of a motor slip (about 1 % at rated power) more, so beyond it the load shares leave the
design split and the slow drives can be driven as generators."""
# The check names of a head-and-tail conveyor, in the order of design_checks (translation
# sources of context "design"); other layouts name their drives head1, head2, … the same way.
CHECK_NAMES = (
    "Capacity", "Chain static safety factor",
    "Head drive installed / demanded power", "Tail drive installed / demanded power",
    "Head drive chain speed", "Tail drive chain speed", "Spread of the drives' no-load chain speeds",
    "Chain breaking force / needed", "Head drive motor rated / needed power",
    "Tail drive motor rated / needed power",
)
# The per-drive checks' names: {drive} is the drive's name capitalised ("Head", "Head2"). The GUI
# translates the template and the drive's label apart (any layout's names have a translation).
DRIVE_CHECKS = (
    "{drive} drive installed / demanded power", "{drive} drive chain speed",
    "{drive} drive motor rated / needed power",
)


# The details' wording (translation sources of context "design").
CAPACITY_DETAIL = template("Q = 3.6 m_b V with {mass:.1f} kg/m at {speed:.3f} m/s, the mean chain speed "
                           "of the project's drives running with its friction (the target {target:g} m/s "
                           "only sizes the design)")
SPREAD_DETAIL = template("no-load chain speeds (synchronous motor speed, ratio, pitch radius): {speeds}")
SPREAD_FAST = template("; {fast} {compare} {slow}: the fastest drives take the load and the "
                       "slowest are dragged as generators")
THEN_CLAUSE = template("{first}{then}")
LISTED = template("{first}, {then}")
DRIVE_SPEED = template("{drive} {speed:.3f} m/s")
DRIVE_LABELS = {"head": template("Head"), "tail": template("Tail")}
NUMBERED = template("{label} {number}")
TOO_SMALL = template("{detail} — too small (below 1 ×)")
TOO_BIG = template("{detail} — oversized (above {factor:g} ×)")
SAFETY_DETAIL = template("{chain}: {breaking:.0f} kN breaking over {tension:.0f} kN maximum static tension")
INSTALLED_DETAIL = template("{motor}: {installed:g} kW installed for {demand:.0f} kW demanded")
SPEED_DETAIL = template("running with the project's friction: motor {rpm:.0f} r/min, coupler slip "
                        "{slip:.1f} %, ratio {ratio:.2f}, pitch radius {radius:g} m")
MOTOR_SIZE_DETAIL = template("{motor}: {installed:g} kW for {need:.0f} kW needed "
                             "({margin:g} × {demand:.0f} kW demanded)")
CHAIN_SIZE_DETAIL = template("{chain}: {breaking:.0f} kN breaking for {need:.0f} kN needed")


@dataclass(frozen=True)
class DesignCheck(Check):
    """A check of the design whose ``detail`` is :attr:`wording` in English."""

    wording: Phrase | None = None
    """The detail as a phrase (the GUI translates it)."""


def _check(name: str, value: float, unit: str, limit: str, passed: bool, margin: float,
           detail: Phrase) -> DesignCheck:
    return DesignCheck(name, value, unit, limit, passed, margin, str(detail), wording=detail)


def drive_check(name: str) -> tuple[str, str] | None:
    """A per-drive check's name split into its template of :data:`DRIVE_CHECKS` and the drive's
    name ("head2"); None for a check of the whole conveyor."""
    for pattern in DRIVE_CHECKS:
        suffix = pattern.removeprefix("{drive}")
        if name.endswith(suffix) and (drive := name.removesuffix(suffix)).isalnum():
            return pattern, drive.lower()
    return None


def _at_least(name: str, value: float, unit: str, limit: float, detail: Phrase) -> DesignCheck:
    shown = f"≥ {limit:g} {unit}".rstrip()
    return _check(name, value, unit, shown, value >= limit, value - limit, detail)


def _sized(name: str, value: float, detail: Phrase) -> DesignCheck:
    """A part's offer over its need, both sides: 1 … :data:`OVERSIZE_FACTOR`; the detail of a
    failing one names its side (too small or oversized)."""
    low, high = 1.0, OVERSIZE_FACTOR
    if value < low:
        detail = phrase(TOO_SMALL, detail=detail)
    elif value > high:
        detail = phrase(TOO_BIG, detail=detail, factor=high)
    return _check(name, value, "", f"{low:g} … {high:g}", low <= value <= high,
                  min(value - low, high - value), detail)


def no_load_chain_speed_m_s(drive: Drive) -> float:
    """The chain speed ``drive`` gives at its motor's synchronous speed 60 f/p [m/s]: where
    the drives of one chain agree when none pulls (slip and coupler slip added under load)."""
    motor = drive.motor
    return rated_chain_speed_m_s(60.0 * motor.frequency_Hz / motor.pole_pairs, drive.gearbox.total_ratio,
                                 drive.sprocket.pitch_radius_m)


def speed_spread(speeds: Sequence[float]) -> float:
    """(fastest − slowest)/slowest of ``speeds`` [1]; 0 for one speed."""
    return max(speeds) / min(speeds) - 1.0


def motor_torque_Nm(project: Project, design: DesignResult, index: int) -> float:
    """The motor torque drive ``index`` of ``project`` carries running with the project's own
    friction [N·m]: its share of the runs' resistance (C0 + Cu)·L as the simulation sees them,
    times r/(N·η). A run of the project settles near it; it does not depend on the speed."""
    drive = project.drives[index]
    loaded, unloaded = design.simulation_resistance_N_per_m
    share = design.drive_power_W[index] / design.power_demand_W
    force = (loaded + unloaded) * design.simulation_length_m * share
    return force * drive.sprocket.pitch_radius_m / (drive.gearbox.total_ratio * design.drive_efficiency)


def loaded_speeds(drive: Drive, torque_Nm: float) -> tuple[float, float]:
    """(motor speed [r/min], coupler speed ratio i [1]) of a direct-on-line ``drive`` carrying
    ``torque_Nm``: the motor's slip in proportion to its torque (its curve below rated torque)
    and the coupler's ratio from its λ(i) at that motor speed (i = 0: the coupler cannot carry
    the torque and stalls). A converter or a CST drive sets its speed itself: the rated speed
    and no coupler slip, as the selection assumes."""
    motor = drive.motor
    if drive.drive_type != "dol":
        return motor.rated_speed_rpm, 1.0
    synchronous = 60.0 * motor.frequency_Hz / motor.pole_pairs
    slip = (1.0 - motor.rated_speed_rpm / synchronous) * torque_Nm / motor.rated_torque_Nm
    rpm = synchronous * (1.0 - slip)
    coupler, grid = drive.coupler, np.linspace(0.0, 1.0, 2001)
    # T(i) = λ(i)·ρ·D⁵·ω² falls with i: read i where it equals the torque.
    carried = (np.clip(pchip(coupler.speed_ratio, coupler.torque_coefficient, grid), 0.0, None)
               * coupler.fluid_density_kg_m3 * coupler.diameter_m**5 * (rpm * math.pi / 30.0) ** 2)
    ratio = 0.0 if torque_Nm >= carried[0] else float(np.interp(torque_Nm, carried[::-1], grid[::-1]))
    return rpm, ratio


def loaded_chain_speed_m_s(drive: Drive, torque_Nm: float) -> float:
    """The chain speed ``drive`` gives carrying ``torque_Nm`` at its motor [m/s]
    (:func:`loaded_speeds`)."""
    rpm, ratio = loaded_speeds(drive, torque_Nm)
    return rated_chain_speed_m_s(rpm * ratio, drive.gearbox.total_ratio, drive.sprocket.pitch_radius_m)


def drives_speed(project: Project, design: DesignResult) -> float:
    """The mean chain speed of the project's drives running with the project's friction [m/s]:
    the speed the design's capacity is checked at, with the motors' and the couplers' slip
    (where a run of the project settles, :func:`motor_torque_Nm`)."""
    speeds = [loaded_chain_speed_m_s(drive, motor_torque_Nm(project, design, k))
              for k, drive in enumerate(project.drives)]
    return sum(speeds) / len(speeds)


def _label(name: str) -> Phrase:
    """A drive's label as a phrase ("Head", "Head 2"), so the GUI translates it."""
    end, number = drive_end(name)
    label = phrase(DRIVE_LABELS[end])
    return phrase(NUMBERED, label=label, number=number) if number else label


def _speed_of(name: str, speed: float) -> Phrase:
    return phrase(DRIVE_SPEED, drive=_label(name), speed=speed)


def _spread_check(project: Project) -> DesignCheck:
    names = project.drive_names
    speeds = [no_load_chain_speed_m_s(d) for d in project.drives]
    spread = speed_spread(speeds)
    listed = _speed_of(names[-1], speeds[-1])
    for name, speed in zip(names[-2::-1], speeds[-2::-1], strict=True):
        listed = phrase(LISTED, first=_speed_of(name, speed), then=listed)
    detail = phrase(SPREAD_DETAIL, speeds=listed)
    if spread > SPEED_SPREAD_LIMIT:
        fast, slow = speeds.index(max(speeds)), speeds.index(min(speeds))
        detail = phrase(THEN_CLAUSE, first=detail, then=phrase(
            SPREAD_FAST, fast=_speed_of(names[fast], speeds[fast]), compare=">",
            slow=_speed_of(names[slow], speeds[slow])))
    limit = 100 * SPEED_SPREAD_LIMIT
    return _check("Spread of the drives' no-load chain speeds", 100 * spread, "%", f"≤ {limit:g} %",
                  spread <= SPEED_SPREAD_LIMIT, limit - 100 * spread, detail)


def _drive_checks(project: Project, design: DesignResult, index: int) -> list[Check]:
    drive, name = project.drives[index], project.drive_names[index].capitalize()
    demand_kW = design.drive_power_W[index] / 1e3
    installed = drive.motor.rated_power_kW
    installed_name, speed_name, oversize_name = (pattern.format(drive=name) for pattern in DRIVE_CHECKS)
    power = _at_least(installed_name, installed / demand_kW, "",
                      design.power_margin,
                      phrase(INSTALLED_DETAIL, motor=drive.motor.name, installed=installed, demand=demand_kW))
    target, tolerance = design.chain_speed_m_s, design.chain_speed_tolerance
    rpm, ratio = loaded_speeds(drive, motor_torque_Nm(project, design, index))
    speed = rated_chain_speed_m_s(rpm * ratio, drive.gearbox.total_ratio, drive.sprocket.pitch_radius_m)
    low, high = target * (1.0 - tolerance), target * (1.0 + tolerance)
    margin = min(speed - low, high - speed)
    chain_speed = _check(
        speed_name, speed, "m/s",
        f"{target:g} m/s ± {100 * tolerance:g} % ({low:.3f} … {high:.3f})", margin >= 0, margin,
        phrase(SPEED_DETAIL, rpm=rpm, slip=100 * (1.0 - ratio), ratio=drive.gearbox.total_ratio,
               radius=drive.sprocket.pitch_radius_m))
    need_kW = design.drive_need_W(index) / 1e3
    oversize = _sized(oversize_name, installed / need_kW,
                      phrase(MOTOR_SIZE_DETAIL, motor=drive.motor.name, installed=installed, need=need_kW,
                             margin=design.power_margin, demand=demand_kW))
    return [power, chain_speed, oversize]


def design_checks(project: Project, design: DesignResult) -> list[Check]:
    """Every check of ``design`` (computed from ``project``) with the project's components."""
    speed = drives_speed(project, design)
    checks = [
        _at_least("Capacity", capacity_from_bulk_mass_t_h(design.bulk_mass_per_m_kg, speed), "t/h",
                  design.target_capacity_t_h,
                  phrase(CAPACITY_DETAIL, mass=design.bulk_mass_per_m_kg, speed=speed,
                         target=design.chain_speed_m_s)),
        _at_least("Chain static safety factor", design.chain_safety_factor, "",
                  design.required_chain_safety_factor,
                  phrase(SAFETY_DETAIL, chain=project.chain.name,
                         breaking=design.chain_breaking_force_N / 1e3,
                         tension=design.max_static_tension_N / 1e3)),
    ]
    per_drive = [c for index in range(design.drives) for c in _drive_checks(project, design, index)]
    need_kN = design.required_chain_safety_factor * design.max_static_tension_N / 1e3
    breaking = design.chain_breaking_force_N / 1e3
    chain = _sized("Chain breaking force / needed", breaking / need_kN,
                   phrase(CHAIN_SIZE_DETAIL, chain=project.chain.name, breaking=breaking, need=need_kN))
    spread = [_spread_check(project)] if len(project.drives) > 1 else []
    # Power checks first, then chain speeds and their spread, then the sizes: the order of CHECK_NAMES.
    return checks + per_drive[0::3] + per_drive[1::3] + spread + [chain] + per_drive[2::3]


def failed(checks: list[Check]) -> list[Check]:
    """The checks that do not pass."""
    return [c for c in checks if not c.passed]
