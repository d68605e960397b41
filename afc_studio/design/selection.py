"""Drawing the power train from the catalog for a preliminary design.

Per drive: a motor covering its share of the demand with the user's margin, a coupler rated
for that motor, and the sprocket + gearbox pair whose ratio gives the target chain speed. For
the loop: a chain whose breaking force gives the required safety factor, with the fatigue S-N
curve of its steel grade from the catalog's ``chain_grades``. Every pick carries its
reason; the user may force any pick by catalog name (or id), which is then checked and the
check reported, never refused. When nothing in the catalog fits, the pick is empty and the
reason says what was needed and what the catalog offers.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

from afc_studio.catalog.records import (
    ChainGradeRecord,
    ChainRecord,
    CouplerRecord,
    GearboxRecord,
    MotorRecord,
    SprocketRecord,
    record_to_dict,
)
from afc_studio.catalog.repository import CatalogRepository
from afc_studio.design.preliminary import DesignResult
from afc_studio.engine.components import rated_chain_speed_m_s
from afc_studio.project import model
from afc_studio.project.consistency import follow_geometry

DRIVE_PARTS = ("motor", "coupler", "gearbox", "sprocket")
_KIND_OF = {"motor": "motors", "coupler": "couplers", "gearbox": "gearboxes",
            "sprocket": "sprockets", "chain": "chains"}
OVERRIDE_KEYS = ("chain", *DRIVE_PARTS, *(f"{d}.{p}" for d in ("head", "tail") for p in DRIVE_PARTS))


class SelectionError(ValueError):
    """An override that names no catalog item or no component; names the key and value."""


@dataclass(frozen=True)
class Pick:
    """One chosen component, or none, and why."""

    part: str
    """``chain`` or ``head.motor``, ``tail.gearbox``, …"""
    record: Any
    """The catalog record, or None when nothing fits."""
    reason: str
    overridden: bool = False

    @property
    def name(self) -> str | None:
        return self.record.name if self.record is not None else None

    def to_json(self) -> dict[str, Any]:
        return {"item": self.name, "id": getattr(self.record, "id", None), "reason": self.reason,
                "overridden": self.overridden,
                "record": record_to_dict(self.record) if self.record is not None else None}


@dataclass(frozen=True)
class DriveSelection:
    """The picks of one drive and the chain speed they give."""

    drive: str
    """``head`` or ``tail``."""
    demand_W: float
    """This drive's share of the power demand [W]."""
    motor: Pick
    coupler: Pick
    gearbox: Pick
    sprocket: Pick
    chain_speed_m_s: float | None
    """Chain speed at the motor's rated speed (coupler slip neglected) [m/s]."""
    speed_error: float | None
    """(chain speed − target)/target [1]; None without motor, gearbox and sprocket."""

    def picks(self) -> list[Pick]:
        return [self.motor, self.coupler, self.gearbox, self.sprocket]


@dataclass(frozen=True)
class Selection:
    """The whole power train drawn from the catalog."""

    chain: Pick
    drives: tuple[DriveSelection, ...]
    """Head first, then the tail when the design has two drives."""
    chain_grade: ChainGradeRecord | None = None
    """The catalog's grade row of the chosen chain (its S-N curve), or None when none matches."""

    @property
    def complete(self) -> bool:
        """Whether every component was found."""
        return self.chain.record is not None and all(
            p.record is not None for d in self.drives for p in d.picks())

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "complete": self.complete, "chain": self.chain.to_json(),
            "chain_grade": record_to_dict(self.chain_grade) if self.chain_grade is not None else None,
        }
        for drive in self.drives:
            out[drive.drive] = {
                **{part: getattr(drive, part).to_json() for part in DRIVE_PARTS},
                "demand_kW": drive.demand_W / 1e3,
                "chain_speed_m_s": drive.chain_speed_m_s,
                "speed_error_percent": None if drive.speed_error is None else 100 * drive.speed_error,
            }
        return out


def _override(overrides: Mapping[str, str | int], drive: str | None, part: str) -> str | int | None:
    key = f"{drive}.{part}" if drive else part
    return overrides.get(key, overrides.get(part) if drive else None)


def _forced(catalog: CatalogRepository, key: str, value: str | int) -> Any:
    kind = _KIND_OF[key.rsplit(".", 1)[-1]]
    record = catalog.find(kind, value)
    if record is None:
        names = ", ".join(r.name for r in catalog.list(kind)) or "none"
        raise SelectionError(f"{key} = {value!r}: not in the catalog's {kind} (it has {names})")
    return record


def _check_overrides(overrides: Mapping[str, str | int], drives: int) -> None:
    allowed = [k for k in OVERRIDE_KEYS if drives == 2 or not k.startswith("tail.")]
    for key in overrides:
        if key not in allowed:
            raise SelectionError(f"override {key!r}: not a component (allowed: {', '.join(allowed)})")


# -- the chain ------------------------------------------------------------------------------

def _chain_check(chain: ChainRecord, design: DesignResult) -> tuple[bool, str]:
    tension = design.max_static_tension_N
    factor = chain.breaking_force_kN * 1e3 / tension
    need = design.required_chain_safety_factor
    sharing = (f"{chain.strands} strands share it equally, {tension / chain.strands / 1e3:.0f} kN each "
               f"against {chain.breaking_force_kN / chain.strands:.0f} kN per strand"
               if chain.strands > 1 else "single strand")
    text = (f"breaking force {chain.breaking_force_kN:.0f} kN / maximum static tension "
            f"{tension / 1e3:.0f} kN = safety factor {factor:.2f} "
            f"{'≥' if factor >= need else '<'} required {need:g} ({sharing})")
    return factor >= need, text


def _pick_chain(catalog: CatalogRepository, design: DesignResult, forced: str | int | None) -> Pick:
    if forced is not None:
        chain = _forced(catalog, "chain", forced)
        ok, text = _chain_check(chain, design)
        return Pick("chain", chain, f"chosen by the user; {text}" + ("" if ok else " — too weak"), True)
    chains: list[ChainRecord] = catalog.list("chains")  # type: ignore[assignment]
    fit = [c for c in chains if _chain_check(c, design)[0]]
    if not fit:
        strongest = max(chains, key=lambda c: c.breaking_force_kN, default=None)
        need = design.required_chain_safety_factor * design.max_static_tension_N / 1e3
        offer = (f"the strongest is {strongest.name}, {strongest.breaking_force_kN:.0f} kN"
                 if strongest else "it has none")
        return Pick("chain", None, f"no chain in the catalog breaks above {need:.0f} kN; {offer}")
    # The lightest adequate chain: mass per metre costs power on every metre of the loop.
    chain = min(fit, key=lambda c: (c.mass_per_m_kg, c.breaking_force_kN))
    reason = (f"lightest chain ({chain.mass_per_m_kg:g} kg/m) that is strong enough: "
              f"{_chain_check(chain, design)[1]}")
    return Pick("chain", chain, reason)


def _with_grade(catalog: CatalogRepository, pick: Pick) -> tuple[Pick, ChainGradeRecord | None]:
    """The chain pick with its grade's S-N curve named in the reason, and that grade row."""
    chain: ChainRecord | None = pick.record
    if chain is None:
        return pick, None
    grade = catalog.grade_for(chain)
    if grade is None:
        note = (f"no chain_grades row for grade {chain.grade!r}: the project's fatigue S-N curve is "
                "kept; add the grade to the catalog to use its curve")
    else:
        note = (f"fatigue S-N curve of {grade.name!r}: Δσ_ref {grade.fatigue_reference_range_MPa:g} MPa "
                f"at {grade.fatigue_reference_cycles:g} cycles, m = {grade.fatigue_slope:g}, "
                f"limit {grade.fatigue_limit_MPa:g} MPa")
    return dataclasses.replace(pick, reason=f"{pick.reason}; {note}"), grade


# -- motor and coupler ----------------------------------------------------------------------

def _motor_check(motor: MotorRecord, design: DesignResult, demand_W: float) -> tuple[bool, str]:
    need = design.power_margin * demand_W / 1e3
    ok_power = motor.rated_power_kW >= need
    ok_supply = motor.frequency_Hz == design.supply_frequency_Hz
    text = (f"rated {motor.rated_power_kW:g} kW {'≥' if ok_power else '<'} {design.power_margin:g} × "
            f"{demand_W / 1e3:.0f} kW = {need:.0f} kW, {motor.line_voltage_V:g} V {motor.frequency_Hz:g} Hz")
    if not ok_supply:
        text += f" (the supply is {design.supply_frequency_Hz:g} Hz)"
    return ok_power and ok_supply, text


def _pick_motor(catalog: CatalogRepository, design: DesignResult, part: str, demand_W: float,
                forced: str | int | None) -> Pick:
    if forced is not None:
        motor = _forced(catalog, part, forced)
        ok, text = _motor_check(motor, design, demand_W)
        return Pick(part, motor, f"chosen by the user; {text}" + ("" if ok else " — does not fit"), True)
    motors: list[MotorRecord] = catalog.list("motors")  # type: ignore[assignment]
    fit = [m for m in motors if _motor_check(m, design, demand_W)[0]]
    if not fit:
        need = design.power_margin * demand_W / 1e3
        largest = max((m.rated_power_kW for m in motors), default=0.0)
        return Pick(part, None, f"no {design.supply_frequency_Hz:g} Hz motor in the catalog is rated "
                                f"≥ {need:.0f} kW (largest: {largest:g} kW); consider a third drive")
    same_voltage = [m for m in fit if m.line_voltage_V == design.supply_voltage_V]
    motor = min(same_voltage or fit, key=lambda m: (m.rated_power_kW, m.name))
    note = (f"smallest at the supply's {design.supply_voltage_V:g} V" if same_voltage else
            f"smallest; none at the supply's {design.supply_voltage_V:g} V fits")
    return Pick(part, motor, f"{note}: {_motor_check(motor, design, demand_W)[1]}")


def _coupler_check(coupler: CouplerRecord, motor: MotorRecord) -> tuple[bool, str]:
    low, high = coupler.power_range_kW(motor.rated_speed_rpm)
    ok = low <= motor.rated_power_kW <= high
    text = (f"rated {low:.0f}–{high:.0f} kW at {motor.rated_speed_rpm:g} r/min "
            f"{'covers' if ok else 'does not cover'} the {motor.rated_power_kW:g} kW motor")
    return ok, text


def _pick_coupler(catalog: CatalogRepository, motor: MotorRecord | None, part: str,
                  forced: str | int | None) -> Pick:
    if forced is not None:
        coupler = _forced(catalog, part, forced)
        if motor is None:
            return Pick(part, coupler, "chosen by the user; not checked (no motor)", True)
        return Pick(part, coupler, f"chosen by the user; {_coupler_check(coupler, motor)[1]}", True)
    if motor is None:
        return Pick(part, None, "needs a motor first")
    couplers: list[CouplerRecord] = catalog.list("couplers")  # type: ignore[assignment]
    fit = [c for c in couplers if _coupler_check(c, motor)[0]]
    if not fit:
        return Pick(part, None, f"no coupler in the catalog is rated for {motor.rated_power_kW:g} kW at "
                                f"{motor.rated_speed_rpm:g} r/min")
    # Prefer valve-regulated couplers (soft start, load sharing), then the smallest that fits.
    coupler = min(fit, key=lambda c: (c.fill_control != "valve", c.diameter_m, c.name))
    control = "valve-regulated" if coupler.fill_control == "valve" else "constant fill"
    return Pick(part, coupler, f"{control}, smallest that fits: {_coupler_check(coupler, motor)[1]}")


# -- sprocket and gearbox -------------------------------------------------------------------

def _chain_speed(motor: MotorRecord, gearbox: GearboxRecord, sprocket: SprocketRecord) -> float:
    return rated_chain_speed_m_s(motor.rated_speed_rpm, gearbox.total_ratio, sprocket.pitch_radius_m)


def _gearbox_torque(motor: MotorRecord, gearbox: GearboxRecord) -> tuple[bool, str]:
    torque = motor.rated_torque_Nm * gearbox.total_ratio * gearbox.efficiency / 1e3
    ok = gearbox.rated_output_torque_kNm >= torque
    return ok, (f"rated output {gearbox.rated_output_torque_kNm:g} kN·m {'≥' if ok else '<'} motor "
                f"torque × ratio × η = {torque:.0f} kN·m")


def _speed_text(motor: MotorRecord, gearbox: GearboxRecord, sprocket: SprocketRecord, target: float) -> str:
    speed = _chain_speed(motor, gearbox, sprocket)
    return (f"ratio {gearbox.total_ratio:.2f} with pitch radius {sprocket.pitch_radius_m:g} m gives "
            f"{speed:.3f} m/s at {motor.rated_speed_rpm:g} r/min, {100 * (speed / target - 1):+.1f} % "
            f"from the target {target:g} m/s")


def _pick_gear_and_sprocket(catalog: CatalogRepository, design: DesignResult, drive: str,
                            motor: MotorRecord | None, chain: ChainRecord | None,
                            forced_gearbox: str | int | None,
                            forced_sprocket: str | int | None) -> tuple[Pick, Pick]:
    g_part, s_part = f"{drive}.gearbox", f"{drive}.sprocket"
    target = design.chain_speed_m_s
    sprockets: Sequence[SprocketRecord] = (
        [_forced(catalog, s_part, forced_sprocket)] if forced_sprocket is not None
        else [s for s in catalog.list("sprockets") if chain is not None and s.fits(chain)])  # type: ignore[union-attr]
    gearboxes: Sequence[GearboxRecord] = (
        [_forced(catalog, g_part, forced_gearbox)] if forced_gearbox is not None
        else catalog.list("gearboxes"))  # type: ignore[assignment]
    if motor is None:
        return Pick(g_part, None, "needs a motor first"), Pick(s_part, None, "needs a motor first")
    if not sprockets:
        why = "needs a chain first" if chain is None else f"no sprocket in the catalog takes the {chain.name}"
        return Pick(g_part, None, "needs a sprocket first"), Pick(s_part, None, why)
    strong = [g for g in gearboxes if forced_gearbox is not None or _gearbox_torque(motor, g)[0]]
    if not strong:
        largest = max(g.rated_output_torque_kNm for g in gearboxes)
        return (Pick(g_part, None, f"no gearbox in the catalog carries the {motor.rated_power_kW:g} kW "
                                   f"motor's torque (largest rated output {largest:g} kN·m)"),
                Pick(s_part, None, "needs a gearbox first"))
    # The pair whose chain speed is closest to the target. Ties go to fewer teeth: the smaller
    # sprocket needs less gearbox torque for the same chain force.
    gearbox, sprocket = min(((g, s) for g in strong for s in sprockets),
                            key=lambda gs: (abs(_chain_speed(motor, *gs) - target), gs[1].teeth, gs[0].name))
    speed = _speed_text(motor, gearbox, sprocket, target)
    torque_ok, torque = _gearbox_torque(motor, gearbox)
    g_reason = (f"chosen by the user; {speed}; {torque}" + ("" if torque_ok else " — overloaded")
                if forced_gearbox is not None else f"closest to the target chain speed: {speed}; {torque}")
    takes = chain is None or sprocket.fits(chain)
    s_reason = (f"chosen by the user; {'takes' if takes else 'does not take'} the "
                f"{chain.name if chain else 'chain'}; pitch radius {sprocket.pitch_radius_m:g} m"
                if forced_sprocket is not None else
                f"takes the {chain.name if chain else 'chain'}, {sprocket.teeth} teeth; pitch radius "
                f"{sprocket.pitch_radius_m:g} m gives the chain speed closest to {target:g} m/s")
    return (Pick(g_part, gearbox, g_reason, forced_gearbox is not None),
            Pick(s_part, sprocket, s_reason, forced_sprocket is not None))


def fits(part: str, record: Any, design: DesignResult, chosen: Mapping[str, Any]) -> bool:
    """Whether catalog ``record`` can serve as ``part`` ("chain", "head.motor", "tail.coupler"
    …) of ``design``, by the checks of the automatic selection; ``chosen`` maps parts to the
    records picked so far (a coupler is checked against its drive's motor, a sprocket against
    the chain; without them it fits). Gearboxes always fit: their check needs the sprocket."""
    drive = part.split(".")[0]
    kind = record.KIND
    if kind == "motors":
        return _motor_check(record, design, design.drive_power_W[0 if drive == "head" else 1])[0]
    if kind == "chains":
        return _chain_check(record, design)[0]
    if kind == "couplers":
        motor = chosen.get(f"{drive}.motor")
        return motor is None or _coupler_check(record, motor)[0]
    if kind == "sprockets":
        chain = chosen.get("chain")
        return chain is None or bool(record.fits(chain))
    return True


def select_components(design: DesignResult, catalog: CatalogRepository,
                      overrides: Mapping[str, str | int] | None = None) -> Selection:
    """Pick the power train from ``catalog`` for ``design``.

    ``overrides`` maps a component to a catalog name or id: ``chain``, ``head.motor``,
    ``tail.gearbox``, …, or ``motor`` (etc.) for both drives. Unknown keys or names raise
    :class:`SelectionError`; a forced item is used even when it does not fit, and its reason
    says so.
    """
    overrides = dict(overrides or {})
    _check_overrides(overrides, design.drives)
    chain, grade = _with_grade(catalog, _pick_chain(catalog, design, overrides.get("chain")))
    drives = []
    for index, drive in enumerate(("head", "tail")[: design.drives]):
        demand = design.drive_power_W[index]
        motor = _pick_motor(catalog, design, f"{drive}.motor", demand, _override(overrides, drive, "motor"))
        coupler = _pick_coupler(catalog, motor.record, f"{drive}.coupler",
                                _override(overrides, drive, "coupler"))
        gearbox, sprocket = _pick_gear_and_sprocket(
            catalog, design, drive, motor.record, chain.record,
            _override(overrides, drive, "gearbox"), _override(overrides, drive, "sprocket"))
        speed = (_chain_speed(motor.record, gearbox.record, sprocket.record)
                 if None not in (motor.record, gearbox.record, sprocket.record) else None)
        drives.append(DriveSelection(
            drive, demand, motor, coupler, gearbox, sprocket, speed,
            None if speed is None else speed / design.chain_speed_m_s - 1.0))
    return Selection(chain, tuple(drives), grade)


def apply_selection(project: model.Project, selection: Selection) -> model.Project:
    """A copy of ``project`` with the selected components in place of its own.

    Parts the selection left empty keep the project's component. Couplers take their
    full-fill λ(i) curve; the chain keeps the project's damping ratio and takes its grade and
    the S-N curve of the selection's ``chain_grade`` (the project's S-N curve stays when the
    catalog has no row for the grade). The centre distance and loop follow the new sprockets.
    """
    drives = list(project.drives)
    for index, chosen in enumerate(selection.drives):
        drive = drives[index]
        motor, coupler = chosen.motor.record, chosen.coupler.record
        gearbox, sprocket = chosen.gearbox.record, chosen.sprocket.record
        updates: dict[str, Any] = {}
        if motor is not None:
            updates["motor"] = model.Motor(**{f: getattr(motor, f) for f in model.Motor.model_fields
                                              if f != "model" and hasattr(motor, f)})
        if coupler is not None:
            curve = coupler.full_fill_curve()
            updates["coupler"] = model.Coupler(
                name=coupler.name, diameter_m=coupler.diameter_m,
                fluid_density_kg_m3=coupler.fluid_density_kg_m3,
                impeller_inertia_kgm2=coupler.impeller_inertia_kgm2,
                turbine_inertia_kgm2=coupler.turbine_inertia_kgm2,
                speed_ratio=curve.speed_ratio, torque_coefficient=curve.torque_coefficient)
        if gearbox is not None:
            updates["gearbox"] = model.Gearbox(name=gearbox.name, stage_ratios=gearbox.stage_ratios,
                                               shaft_inertias_kgm2=gearbox.shaft_inertias_kgm2,
                                               efficiency=gearbox.efficiency)
        if sprocket is not None:
            updates["sprocket"] = model.Sprocket(name=sprocket.name, teeth=sprocket.teeth,
                                                 pitch_radius_m=sprocket.pitch_radius_m,
                                                 inertia_kgm2=sprocket.inertia_kgm2)
        drives[index] = drive.model_copy(update=updates)
    chain = selection.chain.record
    curve_from = project.chain if selection.chain_grade is None else selection.chain_grade
    new_chain = project.chain if chain is None else model.Chain(
        name=chain.name, link_diameter_mm=chain.link_diameter_mm, link_pitch_mm=chain.link_pitch_mm,
        strands=chain.strands, mass_per_m_kg=chain.mass_per_m_kg,
        axial_stiffness_MN=chain.axial_stiffness_MN, damping_ratio=project.chain.damping_ratio,
        breaking_force_kN=chain.breaking_force_kN, grade=chain.grade,
        **{f: getattr(curve_from, f) for f in ChainGradeRecord.SN_FIELDS})
    data = project.model_dump()
    data["drives"] = [d.model_dump() for d in drives]
    data["chain"] = new_chain.model_dump()
    return model.Project.model_validate(follow_geometry(data))  # the loop follows the sprockets


__all__ = ["OVERRIDE_KEYS", "DriveSelection", "Pick", "Selection", "SelectionError",
           "apply_selection", "select_components"]
