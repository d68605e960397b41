"""Stage 1's checks: every shortfall of the preliminary design against the objectives.

The design's figures and the project's own components (what stage 2 simulates) are checked:
capacity, the chain's static safety factor, installed over demanded power per drive and the
drives' chain speed against the target, and the motors and chain oversized for the job
(more than :data:`OVERSIZE_FACTOR` × their need). Each check has the shape of stage 3's (name, value,
unit, limit, passed, margin in the unit; positive passes), so the table, the navigator and the
report treat both alike. Names are English; the GUI translates them (context ``design``), and
the details, which are phrases (:class:`DesignCheck`), template by template.
"""

from __future__ import annotations

from dataclasses import dataclass

from afc_studio.checks import Check
from afc_studio.design.preliminary import DesignResult
from afc_studio.design.wording import Phrase, phrase, template
from afc_studio.engine.components import rated_chain_speed_m_s
from afc_studio.project.model import Project

OVERSIZE_FACTOR = 2.0
"""A component offering more than this × its need (motor power, coupler power, gearbox torque,
chain breaking force) is oversized: twice the need is more than any margin asks, so the design
pays for a component the catalog has nothing smaller in place of (or the user forced). The
selection flags such picks; the checks flag such project components."""
# The check names of a head-and-tail conveyor, in the order of design_checks (translation
# sources of context "design"); other layouts name their drives head1, head2, … the same way.
CHECK_NAMES = (
    "Capacity", "Chain static safety factor",
    "Head drive installed / demanded power", "Tail drive installed / demanded power",
    "Head drive chain speed", "Tail drive chain speed",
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
CAPACITY_DETAIL = template("Q = 3.6 m_b V with {mass:.1f} kg/m at {speed:g} m/s")
SAFETY_DETAIL = template("{chain}: {breaking:.0f} kN breaking over {tension:.0f} kN maximum static tension")
INSTALLED_DETAIL = template("{motor}: {installed:g} kW installed for {demand:.0f} kW demanded")
SPEED_DETAIL = template("{rpm:g} r/min, ratio {ratio:.2f}, pitch radius {radius:g} m")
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
    return DesignCheck(name, value, unit, limit, passed, margin, str(detail), detail)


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


def _at_most(name: str, value: float, limit: float, detail: Phrase) -> DesignCheck:
    return _check(name, value, "", f"≤ {limit:g}", value <= limit, limit - value, detail)


def _drive_checks(project: Project, design: DesignResult, index: int) -> list[Check]:
    drive, name = project.drives[index], project.drive_names[index].capitalize()
    demand_kW = design.drive_power_W[index] / 1e3
    installed = drive.motor.rated_power_kW
    installed_name, speed_name, oversize_name = (pattern.format(drive=name) for pattern in DRIVE_CHECKS)
    power = _at_least(installed_name, installed / demand_kW, "",
                      design.power_margin,
                      phrase(INSTALLED_DETAIL, motor=drive.motor.name, installed=installed, demand=demand_kW))
    target, tolerance = design.chain_speed_m_s, design.chain_speed_tolerance
    speed = rated_chain_speed_m_s(drive.motor.rated_speed_rpm, drive.gearbox.total_ratio,
                                  drive.sprocket.pitch_radius_m)
    low, high = target * (1.0 - tolerance), target * (1.0 + tolerance)
    margin = min(speed - low, high - speed)
    chain_speed = _check(
        speed_name, speed, "m/s",
        f"{target:g} m/s ± {100 * tolerance:g} % ({low:.3f} … {high:.3f})", margin >= 0, margin,
        phrase(SPEED_DETAIL, rpm=drive.motor.rated_speed_rpm, ratio=drive.gearbox.total_ratio,
               radius=drive.sprocket.pitch_radius_m))
    need_kW = design.drive_need_W(index) / 1e3
    oversize = _at_most(oversize_name, installed / need_kW, OVERSIZE_FACTOR,
                        phrase(MOTOR_SIZE_DETAIL, motor=drive.motor.name, installed=installed, need=need_kW,
                               margin=design.power_margin, demand=demand_kW))
    return [power, chain_speed, oversize]


def design_checks(project: Project, design: DesignResult) -> list[Check]:
    """Every check of ``design`` (computed from ``project``) with the project's components."""
    checks = [
        _at_least("Capacity", design.capacity_t_h, "t/h", design.target_capacity_t_h,
                  phrase(CAPACITY_DETAIL, mass=design.bulk_mass_per_m_kg, speed=design.chain_speed_m_s)),
        _at_least("Chain static safety factor", design.chain_safety_factor, "",
                  design.required_chain_safety_factor,
                  phrase(SAFETY_DETAIL, chain=project.chain.name,
                         breaking=design.chain_breaking_force_N / 1e3,
                         tension=design.max_static_tension_N / 1e3)),
    ]
    per_drive = [c for index in range(design.drives) for c in _drive_checks(project, design, index)]
    need_kN = design.required_chain_safety_factor * design.max_static_tension_N / 1e3
    breaking = design.chain_breaking_force_N / 1e3
    chain = _at_most("Chain breaking force / needed", breaking / need_kN, OVERSIZE_FACTOR,
                     phrase(CHAIN_SIZE_DETAIL, chain=project.chain.name, breaking=breaking, need=need_kN))
    # Power checks first, then chain speeds, then the sizes: the order of CHECK_NAMES.
    return checks + per_drive[0::3] + per_drive[1::3] + [chain] + per_drive[2::3]


def failed(checks: list[Check]) -> list[Check]:
    """The checks that do not pass."""
    return [c for c in checks if not c.passed]
