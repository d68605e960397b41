"""Drawing the power train from the catalog for a preliminary design.

Per drive (any layout: head1, head2, tail, …): the smallest motor at the supply voltage and
frequency covering its share of the demand with the user's margin, the smallest coupler rated
for that motor, and the smallest gearbox strong enough for the motor that, with a sprocket,
gives the target chain speed within the tolerance (drives at one end share their end's
sprocket). For the loop: the lightest chain whose breaking force gives the required safety
factor and that a catalog sprocket takes, with the fatigue S-N curve of its steel grade from
the catalog's ``chain_grades``. Every pick carries its reason and what it had to meet (its
:class:`Need`); a pick offering more than :data:`OVERSIZE_FACTOR` × its need carries a warning.
The user may force any pick by catalog name (or id), which is then checked and the check
reported, never refused. When nothing in the catalog fits, the pick is empty and the reason
says what was needed and what the catalog offers; :meth:`Selection.require_complete` turns
that into a :class:`SelectionError`.
"""

from __future__ import annotations

import dataclasses
import itertools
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
from afc_studio.design.checks import OVERSIZE_FACTOR, SPEED_SPREAD_LIMIT
from afc_studio.design.layout import layout_name, project_for_layout
from afc_studio.design.preliminary import DesignResult
from afc_studio.design.wording import Phrase, phrase, template
from afc_studio.engine.components import rated_chain_speed_m_s
from afc_studio.project import model
from afc_studio.project.consistency import follow_geometry

DRIVE_PARTS = ("motor", "coupler", "gearbox", "sprocket")

# The reasons' wording (translation sources of context "design", see afc_studio.design.wording).
THEN = template("{first}; {then}")
FLAGGED = template("{reason} — {warning}")
BY_USER = template("chosen by the user; {check}")
BY_USER_TOO_WEAK = template("chosen by the user; {check} — too weak")
BY_USER_NO_FIT = template("chosen by the user; {check} — does not fit")
BY_USER_OVERLOADED = template("chosen by the user; {speed}; {torque} — overloaded")
BY_USER_GEARBOX = template("chosen by the user; {speed}; {torque}")
BY_USER_UNCHECKED = template("chosen by the user; not checked (no motor)")
OVERSIZED = template("oversized: {what} {offered:.4g} {unit} is {ratio:.2f} × the {needed:.4g} {unit} "
                     "needed (more than {factor:g} ×); {why}")
WHY_USER = template("chosen by the user")
WHY_NOTHING_SMALLER = template("nothing smaller in the catalog meets the rules")
WHAT_BREAKING = template("breaking force")
WHAT_POWER = template("rated power")
WHAT_COUPLER = template("top of the rated power range")
WHAT_TORQUE = template("rated output torque")
CHAIN_CHECK = template("breaking force {breaking:.0f} kN / maximum static tension {tension:.0f} kN = "
                       "safety factor {factor:.2f} {compare} required {need:g} ({sharing})")
STRANDS_SHARE = template("{strands} strands share it equally, {each:.0f} kN each against "
                         "{per_strand:.0f} kN per strand")
SINGLE_STRAND = template("single strand")
NO_SPROCKET_FOR_CHAINS = template("no sprocket in the catalog takes the chains that break above "
                                  "{need:.0f} kN ({chains})")
NO_CHAIN = template("no chain in the catalog breaks above {need:.0f} kN; {offer}")
STRONGEST = template("the strongest is {name}, {force:.0f} kN")
HAS_NONE = template("it has none")
LIGHTEST_CHAIN = template("lightest chain ({mass:g} kg/m) that is strong enough: {check}")
NO_GRADE = template("no chain_grades row for grade {grade!r}: the project's fatigue S-N curve is kept; "
                    "add the grade to the catalog to use its curve")
GRADE_CURVE = template("fatigue S-N curve of {grade!r}: Δσ_ref {range:g} MPa at {cycles:g} cycles, "
                       "m = {slope:g}, limit {limit:g} MPa")
MOTOR_CHECK = template("rated {rated:g} kW {compare} {margin:g} × {demand:.0f} kW = {need:.0f} kW, "
                       "{voltage:g} V {frequency:g} Hz")
MOTOR_OFF_SUPPLY = template("{check} (the supply is {voltage:g} V {frequency:g} Hz)")
NO_MOTOR = template("no {frequency:g} Hz motor in the catalog is rated ≥ {need:.0f} kW at the supply's "
                    "{voltage:g} V (largest there: {largest:g} kW); a layout with more drives shares the "
                    "power (afc-studio design --layout)")
SMALLEST_MOTOR = template("smallest at the supply's {voltage:g} V: {check}")
COUPLER_COVERS = template("rated {low:.0f}–{high:.0f} kW at {speed:g} r/min covers the {power:g} kW motor")
COUPLER_MISSES = template("rated {low:.0f}–{high:.0f} kW at {speed:g} r/min does not cover the "
                          "{power:g} kW motor")
NEEDS_MOTOR = template("needs a motor first")
NEEDS_SPROCKET = template("needs a sprocket first")
NEEDS_CHAIN = template("needs a chain first")
NEEDS_GEARBOX = template("needs a gearbox first")
NO_COUPLER = template("no coupler in the catalog is rated for {power:g} kW at {speed:g} r/min")
VALVE = template("valve-regulated")
CONSTANT_FILL = template("constant fill")
SMALLEST_COUPLER = template("{control}, smallest that fits: {check}")
GEARBOX_TORQUE = template("rated output {rated:g} kN·m {compare} motor torque × ratio × η = "
                          "{torque:.0f} kN·m")
GEARBOX_SPEED = template("ratio {ratio:.2f} with pitch radius {radius:g} m gives {speed:.3f} m/s at "
                         "{rpm:g} r/min, {error:+.1f} % from the target {target:g} m/s")
WITHIN_TOLERANCE = template("smallest that gives the target chain speed ± {tolerance:g} %")
MATCHED = template("{rule}, with every drive's no-load chain speed within {spread:g} % of the others'")
FORCED_UNMATCHED = template("{reason}; the drives' no-load chain speeds do not agree within {spread:g} %")
UNMATCHED = template("{rule}; no choice gives every drive the same no-load chain speed (within "
                     "{spread:g} %): choose the gearboxes or sprockets yourself")
CLOSEST = template("closest to the target chain speed (none within ± {tolerance:g} %)")
GEARBOX_RULE = template("{rule}: {speed}; {torque}")
NO_GEARBOX = template("no gearbox in the catalog carries the {power:g} kW motor's torque (largest rated "
                      "output {largest:g} kN·m)")
NO_SPROCKET = template("no sprocket in the catalog takes the {chain}")
SHARED_SPROCKET = template("the {end} shaft's sprocket, shared with the {end}'s first drive; {teeth} teeth")
FORCED_TAKES = template("chosen by the user; takes the {chain}; pitch radius {radius:g} m")
FORCED_MISSES = template("chosen by the user; does not take the {chain}; pitch radius {radius:g} m")
TAKES_CHAIN = template("takes the {chain}, {teeth} teeth; pitch radius {radius:g} m gives the chain "
                       "speed closest to {target:g} m/s")
A_CHAIN = template("chain")
ENDS = {"head": template("head"), "tail": template("tail")}
_KIND_OF = {"motor": "motors", "coupler": "couplers", "gearbox": "gearboxes",
            "sprocket": "sprockets", "chain": "chains"}


class SelectionError(ValueError):
    """An override that names no catalog item or no component, a supply the catalog has no
    motor for, or (:meth:`Selection.require_complete`) a requirement nothing meets."""


@dataclass(frozen=True)
class Need:
    """What a pick had to meet: the catalog record's ``field`` ≥ ``value`` [``unit``], and ``also``."""

    field: str
    value: float
    unit: str
    also: str = ""

    def text(self) -> str:
        return f"{self.field} ≥ {self.value:.4g} {self.unit}" + (f" ({self.also})" if self.also else "")

    def to_json(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


@dataclass(frozen=True)
class Pick:
    """One chosen component, or none, and why."""

    part: str
    """``chain`` or ``head.motor``, ``head2.gearbox``, ``tail.sprocket``, …"""
    record: Any
    """The catalog record, or None when nothing fits."""
    why: Phrase | str
    """Why it was picked (or what it lacks): a phrase the GUI translates, or a plain text."""
    overridden: bool = False
    need: Need | None = None
    """What the pick had to meet (None when it needs another pick first)."""
    flag: Phrase | None = None
    """Why the pick is flagged (it exceeds its need by more than :data:`OVERSIZE_FACTOR`), or None."""

    @property
    def name(self) -> str | None:
        return self.record.name if self.record is not None else None

    @property
    def reason(self) -> str:
        """:attr:`why` in English."""
        return str(self.why)

    @property
    def warning(self) -> str:
        """:attr:`flag` in English, or ""."""
        return "" if self.flag is None else str(self.flag)

    def to_json(self) -> dict[str, Any]:
        return {"item": self.name, "id": getattr(self.record, "id", None), "reason": self.reason,
                "overridden": self.overridden, "need": self.need.to_json() if self.need else None,
                "warning": self.warning,
                "record": record_to_dict(self.record) if self.record is not None else None}


@dataclass(frozen=True)
class DriveSelection:
    """The picks of one drive and the chain speed they give."""

    drive: str
    """The drive's name: ``head``, ``tail``, ``head1``, …"""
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

    @property
    def end(self) -> model.DriveEnd:
        """The sprocket shaft it turns: a drive's name is its end, numbered when it has several."""
        return "tail" if self.drive.startswith("tail") else "head"

    def picks(self) -> list[Pick]:
        return [self.motor, self.coupler, self.gearbox, self.sprocket]


@dataclass(frozen=True)
class Selection:
    """The whole power train drawn from the catalog."""

    chain: Pick
    drives: tuple[DriveSelection, ...]
    """One per drive of the design, in its order (head drives first)."""
    chain_grade: ChainGradeRecord | None = None
    """The catalog's grade row of the chosen chain (its S-N curve), or None when none matches."""

    @property
    def complete(self) -> bool:
        """Whether every component was found."""
        return all(p.record is not None for p in self.picks())

    @property
    def layout(self) -> tuple[int, int]:
        """(drives at the head, drives at the tail)."""
        heads = sum(d.end == "head" for d in self.drives)
        return heads, len(self.drives) - heads

    def picks(self) -> list[Pick]:
        """The chain's pick, then every drive's."""
        return [self.chain, *(p for d in self.drives for p in d.picks())]

    def warnings(self) -> list[str]:
        """``part: warning`` of every flagged pick."""
        return [f"{p.part}: {p.warning}" for p in self.picks() if p.warning]

    def require_complete(self) -> None:
        """Raise :class:`SelectionError` naming the first requirement nothing in the catalog meets."""
        for pick in self.picks():
            if pick.record is None:
                need = f"needs {pick.need.text()}: " if pick.need else ""
                raise SelectionError(f"{pick.part}: {need}{pick.reason}")

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "complete": self.complete, "layout": layout_name(self.layout), "warnings": self.warnings(),
            "chain": self.chain.to_json(),
            "chain_grade": record_to_dict(self.chain_grade) if self.chain_grade is not None else None,
        }
        for drive in self.drives:
            out[drive.drive] = {
                **{part: getattr(drive, part).to_json() for part in DRIVE_PARTS},
                "end": drive.end,
                "demand_kW": drive.demand_W / 1e3,
                "chain_speed_m_s": drive.chain_speed_m_s,
                "speed_error_percent": None if drive.speed_error is None else 100 * drive.speed_error,
            }
        return out


def override_keys(design: DesignResult) -> tuple[str, ...]:
    """What ``overrides`` may name for ``design``: ``chain``, a part for every drive (``motor``),
    for every drive at an end (``head.motor``) or for one drive (``head2.motor``)."""
    groups = dict.fromkeys((*design.drive_ends, *design.drive_names))
    return ("chain", *DRIVE_PARTS, *(f"{g}.{p}" for g in groups for p in DRIVE_PARTS))


def _override(overrides: Mapping[str, str | int], name: str, end: str, part: str) -> str | int | None:
    for key in (f"{name}.{part}", f"{end}.{part}", part):
        if key in overrides:
            return overrides[key]
    return None


def _sprocket_override(overrides: Mapping[str, str | int], design: DesignResult,
                       end: str) -> str | int | None:
    """The sprocket forced for ``end``'s shaft: named for any of its drives, the end or all."""
    names = [n for n, e in zip(design.drive_names, design.drive_ends, strict=True) if e == end]
    for key in (*(f"{n}.sprocket" for n in names), f"{end}.sprocket", "sprocket"):
        if key in overrides:
            return overrides[key]
    return None


def _forced(catalog: CatalogRepository, key: str, value: str | int) -> Any:
    kind = _KIND_OF[key.rsplit(".", 1)[-1]]
    record = catalog.find(kind, value)
    if record is None:
        names = ", ".join(r.name for r in catalog.list(kind)) or "none"
        raise SelectionError(f"{key} = {value!r}: not in the catalog's {kind} (it has {names})")
    return record


def _check_overrides(overrides: Mapping[str, str | int], design: DesignResult) -> None:
    allowed = override_keys(design)
    for key in overrides:
        if key not in allowed:
            raise SelectionError(f"override {key!r}: not a component (allowed: {', '.join(allowed)})")


def _flag(pick: Pick, offered: float, needed: float, unit: str, what: str) -> Pick:
    """``pick`` with a warning when ``offered`` exceeds ``needed`` by more than OVERSIZE_FACTOR;
    ``what`` is the template naming the figure (:data:`WHAT_POWER`, …)."""
    if pick.record is None or needed <= 0.0 or offered / needed <= OVERSIZE_FACTOR:
        return pick
    why = phrase(WHY_USER if pick.overridden else WHY_NOTHING_SMALLER)
    warning = phrase(OVERSIZED, what=phrase(what), offered=offered, unit=unit, ratio=offered / needed,
                     needed=needed, factor=OVERSIZE_FACTOR, why=why)
    return dataclasses.replace(pick, why=phrase(FLAGGED, reason=pick.why, warning=warning), flag=warning)


# -- the chain ------------------------------------------------------------------------------

def _chain_need(design: DesignResult) -> Need:
    tension = design.max_static_tension_N / 1e3
    factor = design.required_chain_safety_factor
    return Need("breaking_force_kN", factor * tension, "kN",
                f"safety factor {factor:g} on the maximum static tension {tension:.0f} kN")


def _chain_check(chain: ChainRecord, design: DesignResult) -> tuple[bool, Phrase]:
    tension = design.max_static_tension_N
    factor = chain.breaking_force_kN * 1e3 / tension
    need = design.required_chain_safety_factor
    sharing = (phrase(STRANDS_SHARE, strands=chain.strands, each=tension / chain.strands / 1e3,
                      per_strand=chain.breaking_force_kN / chain.strands)
               if chain.strands > 1 else phrase(SINGLE_STRAND))
    text = phrase(CHAIN_CHECK, breaking=chain.breaking_force_kN, tension=tension / 1e3, factor=factor,
                  compare="≥" if factor >= need else "<", need=need, sharing=sharing)
    return factor >= need, text


def _flag_chain(pick: Pick) -> Pick:
    assert pick.need is not None
    offered = pick.record.breaking_force_kN if pick.record is not None else 0.0
    return _flag(pick, offered, pick.need.value, "kN", WHAT_BREAKING)


def _pick_chain(catalog: CatalogRepository, design: DesignResult, forced: str | int | None,
                sprockets: Sequence[SprocketRecord]) -> Pick:
    need = _chain_need(design)
    if forced is not None:
        chain = _forced(catalog, "chain", forced)
        ok, text = _chain_check(chain, design)
        return _flag_chain(Pick("chain", chain, phrase(BY_USER if ok else BY_USER_TOO_WEAK, check=text),
                                True, need))
    chains: list[ChainRecord] = catalog.list("chains")  # type: ignore[assignment]
    strong = [c for c in chains if _chain_check(c, design)[0]]
    # A chain no sprocket of the catalog takes could not be driven: passed over.
    fit = [c for c in strong if any(s.fits(c) for s in sprockets)]
    if strong and not fit:
        return Pick("chain", None, phrase(NO_SPROCKET_FOR_CHAINS, need=need.value,
                                          chains=", ".join(c.name for c in strong)), need=need)
    if not fit:
        strongest = max(chains, key=lambda c: c.breaking_force_kN, default=None)
        offer = (phrase(STRONGEST, name=strongest.name, force=strongest.breaking_force_kN)
                 if strongest else phrase(HAS_NONE))
        return Pick("chain", None, phrase(NO_CHAIN, need=need.value, offer=offer), need=need)
    # The lightest adequate chain: mass per metre costs power on every metre of the loop.
    chain = min(fit, key=lambda c: (c.mass_per_m_kg, c.breaking_force_kN))
    reason = phrase(LIGHTEST_CHAIN, mass=chain.mass_per_m_kg, check=_chain_check(chain, design)[1])
    return _flag_chain(Pick("chain", chain, reason, need=need))


def _with_grade(catalog: CatalogRepository, pick: Pick) -> tuple[Pick, ChainGradeRecord | None]:
    """The chain pick with its grade's S-N curve named in the reason, and that grade row."""
    chain: ChainRecord | None = pick.record
    if chain is None:
        return pick, None
    grade = catalog.grade_for(chain)
    if grade is None:
        note = phrase(NO_GRADE, grade=chain.grade)
    else:
        note = phrase(GRADE_CURVE, grade=grade.name, range=grade.fatigue_reference_range_MPa,
                      cycles=grade.fatigue_reference_cycles, slope=grade.fatigue_slope,
                      limit=grade.fatigue_limit_MPa)
    return dataclasses.replace(pick, why=phrase(THEN, first=pick.why, then=note)), grade


# -- motor and coupler ----------------------------------------------------------------------

def _motor_need(design: DesignResult, demand_W: float) -> Need:
    return Need("rated_power_kW", design.power_margin * demand_W / 1e3, "kW",
                f"{design.power_margin:g} × the {demand_W / 1e3:.0f} kW demand; line_voltage_V = "
                f"{design.supply_voltage_V:g} V, frequency_Hz = {design.supply_frequency_Hz:g} Hz")


def _motor_check(motor: MotorRecord, design: DesignResult, demand_W: float) -> tuple[bool, Phrase]:
    need = design.power_margin * demand_W / 1e3
    ok_power = motor.rated_power_kW >= need
    ok_supply = (motor.frequency_Hz, motor.line_voltage_V) == (design.supply_frequency_Hz,
                                                                design.supply_voltage_V)
    text = phrase(MOTOR_CHECK, rated=motor.rated_power_kW, compare="≥" if ok_power else "<",
                  margin=design.power_margin, demand=demand_W / 1e3, need=need,
                  voltage=motor.line_voltage_V, frequency=motor.frequency_Hz)
    if not ok_supply:
        text = phrase(MOTOR_OFF_SUPPLY, check=text, voltage=design.supply_voltage_V,
                      frequency=design.supply_frequency_Hz)
    return ok_power and ok_supply, text


def supply_motors(catalog: CatalogRepository, design: DesignResult) -> list[MotorRecord]:
    """The catalog's motors for the design's supply: its line voltage and frequency."""
    motors: list[MotorRecord] = catalog.list("motors")  # type: ignore[assignment]
    return [m for m in motors if (m.line_voltage_V, m.frequency_Hz) == (design.supply_voltage_V,
                                                                          design.supply_frequency_Hz)]


def largest_motor_kW(catalog: CatalogRepository, design: DesignResult) -> float | None:
    """The largest rated power the catalog offers at the design's supply [kW]; None: no motor."""
    return max((m.rated_power_kW for m in supply_motors(catalog, design)), default=None)


def _check_supply(catalog: CatalogRepository, design: DesignResult) -> None:
    if supply_motors(catalog, design):
        return
    motors: list[MotorRecord] = catalog.list("motors")  # type: ignore[assignment]
    classes = sorted({m.line_voltage_V for m in motors if m.frequency_Hz == design.supply_frequency_Hz})
    raise SelectionError(
        f"supply_voltage_V = {design.supply_voltage_V:g} V: the catalog has no "
        f"{design.supply_frequency_Hz:g} Hz motor at that line voltage (it has "
        f"{', '.join(f'{v:g}' for v in classes) or 'none'} V)")


def _pick_motor(catalog: CatalogRepository, design: DesignResult, part: str, demand_W: float,
                forced: str | int | None) -> Pick:
    need = _motor_need(design, demand_W)
    if forced is not None:
        motor = _forced(catalog, part, forced)
        ok, text = _motor_check(motor, design, demand_W)
        pick = Pick(part, motor, phrase(BY_USER if ok else BY_USER_NO_FIT, check=text), True, need)
        return _flag(pick, motor.rated_power_kW, need.value, "kW", WHAT_POWER)
    fit = [m for m in supply_motors(catalog, design) if _motor_check(m, design, demand_W)[0]]
    if not fit:
        largest = largest_motor_kW(catalog, design) or 0.0
        return Pick(part, None, phrase(NO_MOTOR, frequency=design.supply_frequency_Hz, need=need.value,
                                       voltage=design.supply_voltage_V, largest=largest), need=need)
    motor = min(fit, key=lambda m: (m.rated_power_kW, m.name))
    pick = Pick(part, motor, phrase(SMALLEST_MOTOR, voltage=design.supply_voltage_V,
                                    check=_motor_check(motor, design, demand_W)[1]), need=need)
    return _flag(pick, motor.rated_power_kW, need.value, "kW", WHAT_POWER)


def _coupler_check(coupler: CouplerRecord, motor: MotorRecord) -> tuple[bool, Phrase]:
    low, high = coupler.power_range_kW(motor.rated_speed_rpm)
    ok = low <= motor.rated_power_kW <= high
    return ok, phrase(COUPLER_COVERS if ok else COUPLER_MISSES, low=low, high=high,
                      speed=motor.rated_speed_rpm, power=motor.rated_power_kW)


def _flag_coupler(pick: Pick, motor: MotorRecord) -> Pick:
    # A coupler's size is the top of its power range: what it could transmit at this speed.
    high = pick.record.power_range_kW(motor.rated_speed_rpm)[1] if pick.record is not None else 0.0
    return _flag(pick, high, motor.rated_power_kW, "kW", WHAT_COUPLER)


def _pick_coupler(catalog: CatalogRepository, motor: MotorRecord | None, part: str,
                  forced: str | int | None) -> Pick:
    need = None if motor is None else Need(
        "max_power_kW", motor.rated_power_kW, "kW",
        f"and min_power_kW ≤ {motor.rated_power_kW:g} kW at {motor.rated_speed_rpm:g} r/min (power ∝ speed³)")
    if forced is not None:
        coupler = _forced(catalog, part, forced)
        if motor is None:
            return Pick(part, coupler, phrase(BY_USER_UNCHECKED), True)
        pick = Pick(part, coupler, phrase(BY_USER, check=_coupler_check(coupler, motor)[1]), True, need)
        return _flag_coupler(pick, motor)
    if motor is None:
        return Pick(part, None, phrase(NEEDS_MOTOR))
    couplers: list[CouplerRecord] = catalog.list("couplers")  # type: ignore[assignment]
    fit = [c for c in couplers if _coupler_check(c, motor)[0]]
    if not fit:
        return Pick(part, None, phrase(NO_COUPLER, power=motor.rated_power_kW, speed=motor.rated_speed_rpm),
                    need=need)
    # Prefer valve-regulated couplers (soft start, load sharing), then the smallest that fits.
    coupler = min(fit, key=lambda c: (c.fill_control != "valve", c.diameter_m, c.name))
    control = phrase(VALVE if coupler.fill_control == "valve" else CONSTANT_FILL)
    pick = Pick(part, coupler, phrase(SMALLEST_COUPLER, control=control,
                                      check=_coupler_check(coupler, motor)[1]), need=need)
    return _flag_coupler(pick, motor)


# -- sprocket and gearbox -------------------------------------------------------------------

def _chain_speed(motor: MotorRecord, gearbox: GearboxRecord, sprocket: SprocketRecord) -> float:
    return rated_chain_speed_m_s(motor.rated_speed_rpm, gearbox.total_ratio, sprocket.pitch_radius_m)


def _gearbox_need_kNm(motor: MotorRecord, gearbox: GearboxRecord) -> float:
    """The output torque the motor can drive through ``gearbox``: T_N × ratio × η [kN·m]."""
    return motor.rated_torque_Nm * gearbox.total_ratio * gearbox.efficiency / 1e3


def _gearbox_torque(motor: MotorRecord, gearbox: GearboxRecord) -> tuple[bool, Phrase]:
    torque = _gearbox_need_kNm(motor, gearbox)
    ok = gearbox.rated_output_torque_kNm >= torque
    return ok, phrase(GEARBOX_TORQUE, rated=gearbox.rated_output_torque_kNm, compare="≥" if ok else "<",
                      torque=torque)


def _speed_text(motor: MotorRecord, gearbox: GearboxRecord, sprocket: SprocketRecord,
                target: float) -> Phrase:
    speed = _chain_speed(motor, gearbox, sprocket)
    return phrase(GEARBOX_SPEED, ratio=gearbox.total_ratio, radius=sprocket.pitch_radius_m, speed=speed,
                  rpm=motor.rated_speed_rpm, error=100 * (speed / target - 1), target=target)


def _sprocket_reason(sprocket: SprocketRecord, chain: ChainRecord | None, forced: bool,
                     shaft: bool, end: str, target: float) -> Phrase:
    chain_name = chain.name if chain else phrase(A_CHAIN)
    if shaft:
        return phrase(SHARED_SPROCKET, end=phrase(ENDS[end]), teeth=sprocket.teeth)
    if forced:
        takes = chain is None or sprocket.fits(chain)
        return phrase(FORCED_TAKES if takes else FORCED_MISSES, chain=chain_name,
                      radius=sprocket.pitch_radius_m)
    return phrase(TAKES_CHAIN, chain=chain_name, teeth=sprocket.teeth, radius=sprocket.pitch_radius_m,
                  target=target)


def _no_load_speed(motor: MotorRecord, gearbox: GearboxRecord, sprocket: SprocketRecord) -> float:
    """The chain speed at the motor's synchronous speed 60 f/p [m/s]: where the drives of one
    chain must agree (see :data:`afc_studio.design.checks.SPEED_SPREAD_LIMIT`)."""
    return rated_chain_speed_m_s(60.0 * motor.frequency_Hz / motor.pole_pairs, gearbox.total_ratio,
                                 sprocket.pitch_radius_m)


@dataclass(frozen=True)
class _Train:
    """What one drive's gearbox and sprocket are chosen from: its motor, the gearboxes strong
    enough for it (or the one forced) and its end."""

    drive: str
    end: str
    motor: MotorRecord
    gearboxes: tuple[GearboxRecord, ...]


def _match(trains: Sequence[_Train], shafts: Mapping[str, SprocketRecord], design: DesignResult
           ) -> tuple[tuple[float, ...], tuple[GearboxRecord, ...]] | None:
    """The gearbox of every drive for the ends' sprockets ``shafts`` whose no-load chain speeds
    agree within SPEED_SPREAD_LIMIT, best first by: every drive within the target's tolerance,
    the least rated torque in all, the smallest error from the target; None when no choice
    agrees. The score comes first in the answer."""
    target, tolerance = design.chain_speed_m_s, design.chain_speed_tolerance
    options = [[(_no_load_speed(t.motor, g, shafts[t.end]), g) for g in t.gearboxes] for t in trains]
    best: tuple[tuple[float, ...], tuple[GearboxRecord, ...]] | None = None
    for low in sorted({v for drive in options for v, _g in drive}):
        chosen = []
        for drive in options:
            band = [g for v, g in drive if low <= v <= low * (1.0 + SPEED_SPREAD_LIMIT)]
            if not band:
                break
            chosen.append(min(band, key=lambda g: (g.rated_output_torque_kNm, g.name)))
        else:
            errors = [abs(_chain_speed(t.motor, g, shafts[t.end]) / target - 1.0)
                      for t, g in zip(trains, chosen, strict=True)]
            score = (float(max(errors) > tolerance), sum(g.rated_output_torque_kNm for g in chosen),
                     max(errors), sum(s.teeth for s in shafts.values()))
            if best is None or score < best[0]:
                best = score, tuple(chosen)
    return best


def _closest(trains: Sequence[_Train], shafts: Mapping[str, SprocketRecord], design: DesignResult
             ) -> tuple[tuple[float, ...], tuple[GearboxRecord, ...]]:
    """No matching choice: each drive's gearbox closest to the target speed (stage 1's spread
    check then fails, naming the drives)."""
    target = design.chain_speed_m_s

    def error(t: _Train, g: GearboxRecord) -> float:
        return abs(_chain_speed(t.motor, g, shafts[t.end]) / target - 1.0)

    chosen = tuple(min(t.gearboxes, key=lambda g, t=t: (error(t, g), g.name)) for t in trains)  # type: ignore[misc]
    return (2.0, max(error(t, g) for t, g in zip(trains, chosen, strict=True))), chosen


def _pick_trains(trains: Sequence[_Train], sprockets: Mapping[str, Sequence[SprocketRecord]],
                 design: DesignResult) -> tuple[dict[str, SprocketRecord], tuple[GearboxRecord, ...], bool]:
    """Each end's sprocket and each drive's gearbox: the best choice whose drives agree in
    no-load chain speed (see :func:`_match`), over every pair of the ends' sprockets (one of each
    pitch radius: only the radius sets the speed); without one, the closest per drive. The
    flag says whether the drives agree."""
    ends = sorted(sprockets)
    per_end = [list({s.pitch_radius_m: s for s in sorted(sprockets[e], key=lambda s: s.name,
                                                             reverse=True)}.values()) for e in ends]
    best: tuple[tuple[float, ...], dict[str, SprocketRecord], tuple[GearboxRecord, ...]] | None = None
    for combination in itertools.product(*per_end):
        shafts = dict(zip(ends, combination, strict=True))
        found = _match(trains, shafts, design)
        if found is not None and (best is None or found[0] < best[0]):
            best = found[0], shafts, found[1]
    if best is not None:
        return best[1], best[2], True
    fallback = min((( *_closest(trains, dict(zip(ends, c, strict=True)), design),
                      dict(zip(ends, c, strict=True))) for c in itertools.product(*per_end)),
                   key=lambda found: found[0])
    return fallback[2], fallback[1], False


def _gear_picks(design: DesignResult, train: _Train, chosen: tuple[GearboxRecord, SprocketRecord],
                chain: ChainRecord | None, forced: tuple[bool, bool], matched: bool | None,
                first_at_end: bool) -> tuple[Pick, Pick]:
    """The gearbox and sprocket picks of one drive with their reasons; ``matched`` says
    whether the drives' no-load chain speeds agree (None: a single drive)."""
    forced_gearbox, forced_sprocket = forced
    gearbox, sprocket = chosen
    g_part, s_part = f"{train.drive}.gearbox", f"{train.drive}.sprocket"
    motor, target = train.motor, design.chain_speed_m_s
    within = abs(_chain_speed(motor, gearbox, sprocket) / target - 1.0) <= design.chain_speed_tolerance
    rule = phrase(WITHIN_TOLERANCE if within else CLOSEST, tolerance=100 * design.chain_speed_tolerance)
    if matched is not None:
        rule = phrase(MATCHED if matched else UNMATCHED, rule=rule, spread=100 * SPEED_SPREAD_LIMIT)
    torque_ok, torque = _gearbox_torque(motor, gearbox)
    speed = _speed_text(motor, gearbox, sprocket, target)
    by_user = BY_USER_GEARBOX if torque_ok else BY_USER_OVERLOADED
    g_reason = (phrase(by_user, speed=speed, torque=torque) if forced_gearbox
                else phrase(GEARBOX_RULE, rule=rule, speed=speed, torque=torque))
    if forced_gearbox and matched is False:
        g_reason = phrase(FORCED_UNMATCHED, reason=g_reason, spread=100 * SPEED_SPREAD_LIMIT)
    required = _gearbox_need_kNm(motor, gearbox)
    g_pick = _flag(Pick(g_part, gearbox, g_reason, forced_gearbox,
                        Need("rated_output_torque_kNm", required, "kN·m", "motor torque × ratio × η")),
                   gearbox.rated_output_torque_kNm, required, "kN·m", WHAT_TORQUE)
    s_reason = _sprocket_reason(sprocket, chain, forced_sprocket and first_at_end, not first_at_end,
                                train.end, target)
    return g_pick, Pick(s_part, sprocket, s_reason, forced_sprocket and first_at_end)


def _drive_index(design: DesignResult, group: str) -> int | None:
    """The drive a part's prefix names: a drive name, or an end (its first drive); None when
    the design has no such drive."""
    if group in design.drive_names:
        return design.drive_names.index(group)
    return design.drive_ends.index(group) if group in design.drive_ends else None


def fits(part: str, record: Any, design: DesignResult, chosen: Mapping[str, Any]) -> bool:
    """Whether catalog ``record`` can serve as ``part`` ("chain", "head.motor", "head2.coupler"
    …) of ``design``, by the checks of the automatic selection; ``chosen`` maps parts to the
    records picked so far (a coupler is checked against its drive's motor, a sprocket against
    the chain; without them it fits). Gearboxes always fit: their check needs the sprocket.
    Nothing fits a drive the design does not have (a tail part of a head-only conveyor)."""
    group = part.split(".")[0]
    kind = record.KIND
    if kind == "chains":
        return _chain_check(record, design)[0]
    index = _drive_index(design, group)
    if index is None:
        return False
    if kind == "motors":
        return _motor_check(record, design, design.drive_power_W[index])[0]
    if kind == "couplers":
        motor = chosen.get(f"{group}.motor")
        return motor is None or _coupler_check(record, motor)[0]
    if kind == "sprockets":
        chain = chosen.get("chain")
        return chain is None or bool(record.fits(chain))
    return True


def _gear_failure(catalog: CatalogRepository, design: DesignResult, index: int, motor: MotorRecord | None,
                  chain: ChainRecord | None, gearboxes: Sequence[GearboxRecord],
                  sprockets: Sequence[SprocketRecord]) -> tuple[Pick, Pick] | None:
    """The empty gearbox and sprocket picks of a drive that cannot have them (no motor, no
    sprocket for the chain, no gearbox strong enough), or None when it can."""
    name = design.drive_names[index]
    g_part, s_part = f"{name}.gearbox", f"{name}.sprocket"
    if motor is None:
        return Pick(g_part, None, phrase(NEEDS_MOTOR)), Pick(s_part, None, phrase(NEEDS_MOTOR))
    if not sprockets:
        why = phrase(NEEDS_CHAIN) if chain is None else phrase(NO_SPROCKET, chain=chain.name)
        return Pick(g_part, None, phrase(NEEDS_SPROCKET)), Pick(s_part, None, why)
    if gearboxes:
        return None
    every: list[GearboxRecord] = catalog.list("gearboxes")  # type: ignore[assignment]
    least = min(_gearbox_need_kNm(motor, g) for g in every)
    largest = max(g.rated_output_torque_kNm for g in every)
    need = Need("rated_output_torque_kNm", least, "kN·m", "motor torque × ratio × η, at the least ratio")
    return (Pick(g_part, None, phrase(NO_GEARBOX, power=motor.rated_power_kW, largest=largest), need=need),
            Pick(s_part, None, phrase(NEEDS_GEARBOX)))


def _end_sprockets(catalog: CatalogRepository, design: DesignResult, chain: ChainRecord | None,
                   overrides: Mapping[str, str | int]) -> dict[str, list[SprocketRecord]]:
    """The sprockets each end's shaft may take: the one forced for it, else those that take the chain."""
    every: list[SprocketRecord] = catalog.list("sprockets")  # type: ignore[assignment]
    out: dict[str, list[SprocketRecord]] = {}
    for end in dict.fromkeys(design.drive_ends):
        forced = _sprocket_override(overrides, design, end)
        first = design.drive_names[design.drive_ends.index(end)]
        out[end] = ([_forced(catalog, f"{first}.sprocket", forced)] if forced is not None
                    else [s for s in every if chain is not None and s.fits(chain)])
    return out


def _drive_gearboxes(catalog: CatalogRepository, design: DesignResult, index: int, motor: MotorRecord | None,
                     overrides: Mapping[str, str | int]) -> list[GearboxRecord]:
    """The gearboxes drive ``index`` may take: the one forced, else those strong enough for its motor."""
    name, end = design.drive_names[index], design.drive_ends[index]
    forced = _override(overrides, name, end, "gearbox")
    if forced is not None:
        return [_forced(catalog, f"{name}.gearbox", forced)]
    every: list[GearboxRecord] = catalog.list("gearboxes")  # type: ignore[assignment]
    return [g for g in every if motor is not None and _gearbox_torque(motor, g)[0]]


def _drive_trains(catalog: CatalogRepository, design: DesignResult, chain: ChainRecord | None,
                  motors: Sequence[MotorRecord | None],
                  overrides: Mapping[str, str | int]) -> list[tuple[Pick, Pick]]:
    """Every drive's gearbox and sprocket picks, chosen together so that the drives' no-load
    chain speeds agree (:func:`_pick_trains`) among the drives that can have them."""
    sprockets = _end_sprockets(catalog, design, chain, overrides)
    picks: dict[int, tuple[Pick, Pick]] = {}
    trains: dict[int, _Train] = {}
    for index, motor in enumerate(motors):
        gearboxes = _drive_gearboxes(catalog, design, index, motor, overrides)
        end = design.drive_ends[index]
        failure = _gear_failure(catalog, design, index, motor, chain, gearboxes, sprockets[end])
        if failure is not None:
            picks[index] = failure
        else:
            assert motor is not None
            trains[index] = _Train(design.drive_names[index], end, motor, tuple(gearboxes))
    if trains:
        used = {t.end: sprockets[t.end] for t in trains.values()}
        shafts, chosen, matched = _pick_trains(list(trains.values()), used, design)
        seen: set[str] = set()
        for (index, train), gearbox in zip(trains.items(), chosen, strict=True):
            forced = (_override(overrides, train.drive, train.end, "gearbox") is not None,
                      _sprocket_override(overrides, design, train.end) is not None)
            first = train.end not in seen
            seen.add(train.end)
            picks[index] = _gear_picks(design, train, (gearbox, shafts[train.end]), chain, forced,
                                       matched if len(trains) > 1 else None, first)
    return [picks[index] for index in range(len(motors))]


def select_components(design: DesignResult, catalog: CatalogRepository,
                      overrides: Mapping[str, str | int] | None = None) -> Selection:
    """Pick the power train from ``catalog`` for ``design`` (its layout, supply and chain).

    ``overrides`` maps a component to a catalog name or id: ``chain``, ``head.motor`` (every
    head drive), ``head2.gearbox`` (one drive), …, or ``motor`` (etc.) for every drive. Unknown
    keys or names, and a supply the catalog has no motor for, raise :class:`SelectionError`; a
    forced item is used even when it does not fit, and its reason says so. The gearboxes and
    sprockets of all drives are chosen together: only trains whose drives give the same no-load
    chain speed (within :data:`~afc_studio.design.checks.SPEED_SPREAD_LIMIT`) are proposed while
    the catalog and the user's choices allow one.
    """
    overrides = dict(overrides or {})
    _check_overrides(overrides, design)
    _check_supply(catalog, design)
    sprockets: list[SprocketRecord] = catalog.list("sprockets")  # type: ignore[assignment]
    chain, grade = _with_grade(catalog, _pick_chain(catalog, design, overrides.get("chain"), sprockets))
    firsts = []
    for index, (name, end) in enumerate(zip(design.drive_names, design.drive_ends, strict=True)):
        demand = design.drive_power_W[index]
        motor = _pick_motor(catalog, design, f"{name}.motor", demand,
                            _override(overrides, name, end, "motor"))
        coupler = _pick_coupler(catalog, motor.record, f"{name}.coupler",
                                _override(overrides, name, end, "coupler"))
        firsts.append((name, demand, motor, coupler))
    trains = _drive_trains(catalog, design, chain.record, [m.record for _n, _d, m, _c in firsts], overrides)
    drives = []
    for (name, demand, motor, coupler), (gearbox, sprocket) in zip(firsts, trains, strict=True):
        speed = (_chain_speed(motor.record, gearbox.record, sprocket.record)
                 if None not in (motor.record, gearbox.record, sprocket.record) else None)
        drives.append(DriveSelection(name, demand, motor, coupler, gearbox, sprocket, speed,
                                     None if speed is None else speed / design.chain_speed_m_s - 1.0))
    return Selection(chain, tuple(drives), grade)


def _drive_updates(chosen: DriveSelection, sprocket: SprocketRecord | None) -> dict[str, Any]:
    """The project-model components of one drive's picks (the parts left empty are omitted)."""
    motor, coupler, gearbox = chosen.motor.record, chosen.coupler.record, chosen.gearbox.record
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
        updates["sprocket"] = _sprocket(sprocket)
    return updates


def _sprocket(record: SprocketRecord) -> model.Sprocket:
    return model.Sprocket(name=record.name, teeth=record.teeth, pitch_radius_m=record.pitch_radius_m,
                          inertia_kgm2=record.inertia_kgm2)


def _chain(project: model.Project, selection: Selection) -> model.Chain:
    chain = selection.chain.record
    curve_from = project.chain if selection.chain_grade is None else selection.chain_grade
    return project.chain if chain is None else model.Chain(
        name=chain.name, link_diameter_mm=chain.link_diameter_mm, link_pitch_mm=chain.link_pitch_mm,
        strands=chain.strands, mass_per_m_kg=chain.mass_per_m_kg,
        axial_stiffness_MN=chain.axial_stiffness_MN, damping_ratio=project.chain.damping_ratio,
        breaking_force_kN=chain.breaking_force_kN, grade=chain.grade,
        **{f: getattr(curve_from, f) for f in ChainGradeRecord.SN_FIELDS})


def apply_selection(project: model.Project, selection: Selection) -> model.Project:
    """A copy of ``project`` with the selection's layout and the selected components.

    The drives are rebuilt for the selection's layout when the project has another one
    (:func:`afc_studio.design.layout.project_for_layout`: ends, start delays per drive in every
    scenario, a return sprocket for 1+0). Parts the selection left empty keep the project's
    component. The drives at one end take one sprocket (the first picked at that end); a
    head-only conveyor's return sprocket becomes the head's, which takes the chain. Couplers take
    their full-fill λ(i) curve; the chain keeps the project's damping ratio and takes its grade
    and the S-N curve of the selection's ``chain_grade`` (the project's S-N curve stays when the
    catalog has no row for the grade). The centre distance and loop follow the new sprockets.
    """
    project = project_for_layout(project, selection.layout)
    shafts: dict[str, SprocketRecord] = {}
    for chosen in selection.drives:
        if chosen.sprocket.record is not None:
            shafts.setdefault(chosen.end, chosen.sprocket.record)
    data = project.model_dump()
    data["drives"] = [drive.model_copy(update=_drive_updates(chosen, shafts.get(chosen.end))).model_dump()
                      for drive, chosen in zip(project.drives, selection.drives, strict=True)]
    if selection.layout[1] == 0 and "head" in shafts:
        data["return_sprocket"] = _sprocket(shafts["head"]).model_dump()
    data["chain"] = _chain(project, selection).model_dump()
    return model.Project.model_validate(follow_geometry(data))  # the loop follows the sprockets


__all__ = ["OVERSIZE_FACTOR", "DriveSelection", "Need", "Pick", "Selection", "SelectionError",
           "apply_selection", "largest_motor_kW", "override_keys", "select_components"]
