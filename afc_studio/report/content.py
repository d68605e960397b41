"""What the report says, independent of its format: sections of paragraphs, tables and figures.

:func:`build_report` reads the project, the preliminary design and the result objects; the
PDF and HTML writers only lay this out, so both formats always say the same thing. Figures
are kept as recipes (a function returning a matplotlib figure) and drawn by the writer, so
a report of five scenarios never holds thirty figures in memory at once.
"""

from __future__ import annotations

import datetime as dt
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal, get_origin

from matplotlib.figure import Figure
from pydantic import BaseModel

from afc_studio import __version__
from afc_studio.checks import Check
from afc_studio.design.figures import FRICTION_NOTE
from afc_studio.engine.components import rated_chain_speed_m_s, stall_torque_Nm
from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.objectives import evaluate, time_to_steady
from afc_studio.evaluate.stored import RECORDED_PREFIX, STORED_PREFIX, is_recording, recording_text
from afc_studio.evaluate.summary import RunSummary, summarize
from afc_studio.evaluate.tensioning import tension_figures
from afc_studio.project.choices import CHOICE_LABELS
from afc_studio.project.model import Chain, Drive, Project, Scenario, Sprocket, drive_label
from afc_studio.report import figures
from afc_studio.report.i18n import (
    ASSUMPTIONS_EN,
    DQ_MOTOR_EN,
    SIMPLIFIED_MOTOR_EN,
    translate_report,
    translator,
)

# -- the document model ---------------------------------------------------------------------


@dataclass
class Paragraph:
    text: str
    kind: Literal["body", "note", "warning", "subheading", "small", "bullet"] = "body"
    verbatim: bool = False
    """The user's own text (notes, a scenario's description) or a citation: never translated,
    and marked as such (HTML ``translate="no"``)."""


@dataclass
class Table:
    """Cells are finished strings; ``align`` has one letter per column (l, r, c)."""

    columns: list[str]
    rows: list[list[str]]
    align: str
    widths: list[float]
    """Relative column widths (they are scaled to the text width)."""
    caption: str = ""
    verdicts: list[bool | None] | None = None
    """Per row: True pass, False fail, None neither; colours the column ``verdict_column``."""
    verdict_column: int = -1
    group_rows: frozenset[int] = frozenset()
    """Rows that are sub-headings spanning the table (their first cell is the heading)."""
    merged_rows: frozenset[int] = frozenset()
    """Rows whose cells from the second to the one before the last merge into one (a value
    shared by all drives)."""


@dataclass
class FigureBlock:
    make: Callable[[], Figure]
    caption: str


Block = Paragraph | Table | FigureBlock
Evaluation = tuple[RunSummary, list[Check]]  # of a complete run


@dataclass
class Section:
    number: str
    title: str
    anchor: str
    level: int
    blocks: list[Block] = field(default_factory=list)
    new_page: bool = False

    @property
    def heading(self) -> str:
        return f"{self.number}  {self.title}"


@dataclass
class Report:
    title: str
    subtitle: str
    title_block: list[tuple[str, str]]
    sections: list[Section]
    with_contents: bool
    header_left: str
    header_right: str
    footer_left: str
    language: str = "en"
    """The language of the text (see :mod:`afc_studio.report.i18n`)."""
    sign_off: tuple[str, str, str] = ("", "", "")
    """Names of who prepared, checked and approved the design (the title page's sign-off)."""

    @property
    def figure_count(self) -> int:
        return sum(isinstance(b, FigureBlock) for s in self.sections for b in s.blocks)


# -- number formats: one place, so tables, tests and the eye agree ---------------------------

DIGITS_BY_UNIT = {"m/s": 3, "t/h": 0, "%": 1, "1": 2, "kN": 1, "s": 1, "kW": 0, "r/min": 0, "N·m": 0,
                  "kN·m": 2, "h": 0, "MPa": 1, "A": 0, "m": 1, "kg/m": 1, "kg": 0, "MN": 0, "V": 0}
SIGNIFICANT = 4  # digits of a quantity whose unit has no fixed decimals


def fmt(value: float | None, digits: int) -> str:
    """``value`` with ``digits`` decimals; a dash for a missing or non-finite value."""
    if value is None or not math.isfinite(value):
        return "—"
    return f"{value:.{digits}f}"


def fmt_unit(value: float | None, unit: str) -> str:
    """``value`` in ``unit`` with that unit's decimals, the same in every table (a unit
    without them: four significant digits)."""
    if unit in DIGITS_BY_UNIT:
        return fmt(value, DIGITS_BY_UNIT[unit])
    if value is None or not math.isfinite(value) or value == 0:
        return fmt(value, 0)
    return fmt(value, max(0, SIGNIFICANT - 1 - math.floor(math.log10(abs(value)))))


def _signed(value: float, unit: str) -> str:
    """A margin with its sign; one that rounds to zero has none (a "+0.0" beside FAIL misleads)."""
    text = fmt_unit(value, unit)
    if text == "—":
        return text
    if float(text) == 0.0:
        return text.lstrip("-")
    return text if value < 0 else f"+{text}"


def _unit(unit: str) -> str:
    """A unit for a table: a dimensionless quantity ("1") shows a dash."""
    return "–" if unit == "1" else unit


def _plain(value: Any) -> str:
    """A project field's value as written in an input table."""
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        return f"{value:.6g}"
    if isinstance(value, list | tuple):
        return ", ".join(_plain(v) for v in value)
    return str(value)


def _field_rows(document: BaseModel, skip: tuple[str, ...] = ()) -> list[list[str]]:
    """One row per scalar field: description, value, unit (from the model's metadata)."""
    rows = []
    for name, info in type(document).model_fields.items():
        value = getattr(document, name)
        if name in skip or isinstance(value, BaseModel):
            continue
        extra = info.json_schema_extra if isinstance(info.json_schema_extra, dict) else {}
        # A choice reads as its key with words ("own (these values)"), which translate.
        shown = CHOICE_LABELS.get(str(value), str(value)) if get_origin(info.annotation) is Literal else value
        rows.append([info.description or name, _plain(shown), _unit(str(extra.get("unit", "")))])
    return rows


def _input_table(groups: list[tuple[str, list[list[str]]]], caption: str) -> Table:
    rows: list[list[str]] = []
    heads: set[int] = set()
    for title, group in groups:
        heads.add(len(rows))
        rows.append([title, "", ""])
        rows.extend(group)
    return Table(["Quantity", "Value", "Unit"], rows, "lrl", [6.2, 2.4, 1.4], caption,
                 group_rows=frozenset(heads))


# -- sections -------------------------------------------------------------------------------

def _inputs_section(project: Project, number: str) -> Section:
    section = Section(number, "Design inputs", "inputs", 1)
    friction = project.friction
    groups = [
        ("Conveyor", _field_rows(project.conveyor)),
        ("Bulk material", _field_rows(project.material)),
        ("Preliminary design (stage 1)", _field_rows(project.design)),
        ("Chain friction in the dynamic model", [
            ["Loaded run: static / sliding coefficient",
             f"{friction.loaded.static:g} / {friction.loaded.sliding:g}", "–"],
            ["Return run: static / sliding coefficient",
             f"{friction.unloaded.static:g} / {friction.unloaded.sliding:g}", "–"],
            *_field_rows(friction),
        ]),
        ("Model resolution", _field_rows(project.discretisation)),
    ]
    section.blocks.append(_input_table(groups, f"Table {number}.1 — Inputs of the project"))
    section.blocks.append(_input_table(
        [("Objectives of the evaluation (stage 3)", _field_rows(project.objectives))],
        f"Table {number}.2 — Objectives every scenario is checked against"))
    if project.notes.strip():
        # The notes document where each input comes from: keep their lines and lists.
        section.blocks.append(Paragraph("Project notes: sources and choices of the inputs", "subheading"))
        for line in (line.strip() for line in project.notes.splitlines()):
            if line.startswith(("- ", "* ", "• ")):
                section.blocks.append(Paragraph(line[2:].strip(), "bullet", verbatim=True))
            elif line:
                section.blocks.append(Paragraph(line, "small", verbatim=True))
    return section


def _design_rows(project: Project) -> tuple[list[list[str]], list[float], list[Check]] | str:
    """The preliminary design's table rows, the demand per drive (kW) and the design's checks,
    or the reason it cannot be computed."""
    from afc_studio.design.checks import design_checks
    from afc_studio.design.figures import design_figures
    from afc_studio.design.physics import DesignError
    from afc_studio.design.preliminary import preliminary_design

    try:
        design = preliminary_design(project)
    except DesignError as exc:
        return str(exc)
    rows = []
    for f in design_figures(design):
        where = f.source if f.source.startswith("(") else f"({f.source})" if f.source else ""
        rows.append([f"{f.label} {where}".strip(), f.text(), _unit(f.shown_unit or "1")])
    # Each drive's share of the demand by the layout's split (K between the ends, the end
    # shares within one), as the design computed it.
    return rows, [p / 1e3 for p in design.drive_power_W], design_checks(project, design)


def _chain_rows(chain: Chain) -> list[tuple[str, Any, str]]:
    """(label, value, unit) of the chain, one value for the whole loop."""
    return [
        ("Designation", chain.name, ""),
        ("Link d × p, strands",
         f"{chain.link_diameter_mm:g} × {chain.link_pitch_mm:g}, {chain.strands}", "mm"),
        ("Mass with scrapers", chain.mass_per_m_kg, "kg/m"),
        ("Axial stiffness EA, all strands", chain.axial_stiffness_MN, "MN"),
        ("Minimum breaking force, all strands", chain.breaking_force_kN, "kN"),
    ]


def _sprocket_rows(sprocket: Sprocket) -> list[tuple[str, Any, str]]:
    """(label, value, unit) of the return sprocket of a conveyor without tail drive."""
    return [
        ("Return sprocket (tail, no drive): designation", sprocket.name or "—", ""),
        ("Return sprocket: teeth / pitch radius", f"{sprocket.teeth} / {sprocket.pitch_radius_m:g}", "– / m"),
        ("Return sprocket: inertia", sprocket.inertia_kgm2, "kg·m²"),
    ]


def _vfd_control(drive: Drive) -> str:
    """A converter's control: the speed-controlled master or how it follows its master."""
    vfd = drive.vfd_settings
    if not vfd.follow:
        return f"speed master, droop {vfd.droop_pct:g} %" if vfd.droop_pct else "speed master"
    if vfd.follower_mode == "droop":
        return f"droop follower of {vfd.follow}, droop {vfd.droop_pct:g} %"
    return f"torque follower of {vfd.follow}, share {vfd.torque_share:g}"


def _cst_control(drive: Drive) -> str:
    """A CST's clutch control: its own ramp or speed loop, or load sharing with its master."""
    cst = drive.cst_settings
    if cst.follow:
        return f"load-share follower of {cst.follow}, share {cst.torque_share:g}"
    return "pressure ramp" if cst.control == "ramp" else "chain speed loop"


def _coupling_rows(types: set[str], group: Callable[[str], None],
                   row: Callable[[str, str, Callable[[Any], Any]], None]) -> None:
    """The rows of what sits between motor and gearbox: the fluid coupler of the
    direct-on-line drives, the converter of the VFD drives, the clutch of the CST drives;
    a drive of another type shows a dash in a part's rows."""

    def only(kind: str, get: Callable[[Any], Any]) -> Callable[[Any], Any]:
        """``get`` for the drives of ``kind``; the others have no such part (a dash)."""
        return lambda d: get(d) if d.drive_type == kind else "—"

    if "dol" in types:
        group("Fluid coupler")
        row("Designation", "", only("dol", lambda d: d.coupler.name))
        row("Active diameter D", "m", only("dol", lambda d: d.coupler.diameter_m))
        row("Impeller / turbine inertia", "kg·m²", only("dol", lambda d: (
            f"{d.coupler.impeller_inertia_kgm2:g} / {d.coupler.turbine_inertia_kgm2:g}")))
        row("Stall torque at full fill, λ(0)·ρ·D⁵·ω_N²", "N·m",
            only("dol", lambda d: fmt(stall_torque_Nm(d.coupler, d.motor.rated_speed_rpm), 0)))
    if "vfd" in types:
        group("Frequency converter (no fluid coupler)")
        row("Designation", "", only("vfd", lambda d: d.vfd_settings.name or "—"))
        row("Control mode", "", only("vfd", _vfd_control))
        row("Torque limit", "% rated", only("vfd", lambda d: d.vfd_settings.torque_limit_pct))
        row("Speed ramp time", "s", only("vfd", lambda d: d.vfd_settings.ramp_time_s))
    if "cst" in types:
        group("CST clutch (no fluid coupler)")
        row("Designation", "", only("cst", lambda d: d.cst_settings.name or "—"))
        row("Control mode", "", only("cst", _cst_control))
        row("Clutch capacity at full pressure", "N·m",
            only("cst", lambda d: fmt(d.cst_settings.capacity_Nm, 0)))
        row("Friction faces / mean radius", "– / m", only("cst", lambda d: (
            f"{d.cst_settings.friction_faces} / {d.cst_settings.mean_radius_m:g}")))
        row("Pressure ramp time", "s", only("cst", lambda d: d.cst_settings.ramp_time_s))


def _drive_rows(project: Project, demand_kW: list[float] | None) -> tuple[list[list[str]], set[int]]:
    """The components table's rows of the drives' parts, one column per drive, and the rows
    that are group headings."""
    drives = project.drives
    rows: list[list[str]] = []
    groups: set[int] = set()

    def group(title: str) -> None:
        groups.add(len(rows))
        rows.append([title, *[""] * len(drives), ""])

    def row(label: str, unit: str, get: Callable[[Any], Any]) -> None:
        rows.append([label, *(_plain(get(d)) for d in drives), unit])

    group("Motor")
    row("Designation", "", lambda d: d.motor.name)
    row("Model simulated", "", lambda d: "simplified (catalog curve)" if d.motor.model == "simplified"
        else "dq (two-axis electrical)")
    row("Rated power", "kW", lambda d: d.motor.rated_power_kW)
    if demand_kW is not None:
        rows.append(["Installed / demanded power (required "
                     f"≥ {project.design.power_margin:g})",
                     *(fmt(d.motor.rated_power_kW / p, 2) if p > 0 else "—"
                       for d, p in zip(drives, demand_kW, strict=True)), "–"])
    row("Rated speed / synchronous speed", "r/min",
        lambda d: f"{d.motor.rated_speed_rpm:g} / "
        f"{d.motor.synchronous_speed_rpm:g}")
    row("Rated torque", "N·m", lambda d: d.motor.rated_torque_Nm)
    row("Breakdown / starting torque ratio λm / λst", "–",
        lambda d: f"{d.motor.breakdown_torque_ratio:g} / {d.motor.starting_torque_ratio:g}")
    row("Line voltage, frequency", "V, Hz", lambda d: f"{d.motor.line_voltage_V:g}, {d.motor.frequency_Hz:g}")
    row("Rotor inertia", "kg·m²", lambda d: d.motor.rotor_inertia_kgm2)
    _coupling_rows({d.drive_type for d in drives}, group, row)
    group("Gearbox")
    row("Designation", "", lambda d: d.gearbox.name)
    row("Stage ratios", "–", lambda d: " × ".join(f"{r:g}" for r in d.gearbox.stage_ratios))
    row("Total ratio N_eq", "–", lambda d: fmt(d.gearbox.total_ratio, 2))
    row("Efficiency", "–", lambda d: d.gearbox.efficiency)
    group("Sprocket")
    row("Designation", "", lambda d: d.sprocket.name or "—")
    row("Teeth / pitch radius", "– / m", lambda d: f"{d.sprocket.teeth} / {d.sprocket.pitch_radius_m:g}")
    row("Chain speed at rated motor speed (no coupler slip)", "m/s", lambda d: fmt(rated_chain_speed_m_s(
        d.motor.rated_speed_rpm, d.gearbox.total_ratio, d.sprocket.pitch_radius_m), 3))
    return rows, groups


def _components_table(project: Project, number: str, demand_kW: list[float] | None) -> Table:
    rows, groups = _drive_rows(project, demand_kW)
    count = len(project.drives)
    merged: set[int] = set()

    def whole(label: str, value: Any, unit: str) -> None:
        merged.add(len(rows))
        rows.append([label, _plain(value), *[""] * (count - 1), unit])

    if project.layout[1] == 0 and project.return_sprocket is not None:
        for label, value, unit in _sprocket_rows(project.return_sprocket):
            whole(label, value, unit)
    groups.add(len(rows))
    rows.append(["Chain (whole loop)", *[""] * count, ""])
    for label, value, unit in _chain_rows(project.chain):
        whole(label, value, unit)
    columns = [f"{drive_label(name)} drive" for name in project.drive_names]
    return Table(["Component", *columns, "Unit"], rows, "l" + "c" * count + "l",
                 [4.6, *[4.4 / count] * count, 1.0],
                 f"Table {number}.2 — Components of the project (the power train simulated below)",
                 group_rows=frozenset(groups), merged_rows=frozenset(merged))


def _design_section(project: Project, number: str, language: str = "en") -> Section:
    section = Section(number, "Preliminary design and selected components", "design", 1)
    design = _design_rows(project)
    demand = None
    if isinstance(design, str):
        section.blocks.append(Paragraph(f"The preliminary design cannot be computed: {design}", "warning"))
    else:
        rows, demand, checks = design
        section.blocks.append(Paragraph(
            "Steady-state design by the closed forms (1)–(13) of the method, at the target chain "
            f"speed {project.objectives.target_chain_speed_m_s:g} m/s; equation numbers refer to "
            "Nie et al. (2015)."))
        section.blocks.append(Table(["Quantity", "Value", "Unit"], rows, "lrl", [6.2, 2.4, 1.4],
                                    f"Table {number}.1 — Preliminary design"))
        section.blocks.append(Paragraph(FRICTION_NOTE, "note"))
        if failed := [c.name.lower() for c in checks if not c.passed]:
            section.blocks.append(Paragraph(
                f"{len(failed)} check{'s' if len(failed) > 1 else ''} of the design fail"
                f"{'s' if len(failed) == 1 else ''}: {', '.join(failed)}.", "warning"))
    section.blocks.append(_components_table(project, number, demand))
    if not isinstance(design, str):
        section.blocks.append(_evaluation_table(
            checks, f"Table {number}.3 — Checks of the design and the project's components against "
            "the objectives", translator(language)))
    return section


def _per_drive(what: str, names: tuple[str, ...]) -> str:
    """A row label naming the drives its values are for: "Motor switch-on, head / tail"."""
    return f"{what}, {' / '.join(names)}"


# What sits between a drive's motor and its gearbox, by drive type (a dol drive's coupler
# only when the scenario fits couplers): (all drives alike, one drive of a mixed conveyor).
COUPLINGS = {
    "coupler": ("fluid couplers", "fluid coupler"),
    "rigid": ("rigid (no fluid couplers)", "rigid"),
    "vfd": ("frequency converters (no fluid couplers)", "frequency converter"),
    "cst": ("CST clutches (no fluid couplers)", "CST clutch"),
}


def coupling_text(types: Sequence[str], names: Sequence[str], couplers: bool) -> str:
    """The drives' coupling: one text when all drives are alike, else one per drive
    ("Head: frequency converter; Tail: fluid coupler")."""
    kinds = [("coupler" if couplers else "rigid") if t == "dol" else t for t in types]
    if len(set(kinds)) == 1:
        return COUPLINGS[kinds[0]][0]
    return "; ".join(f"{drive_label(name)}: {COUPLINGS[kind][1]}"
                     for name, kind in zip(names, kinds, strict=True))


def _scenario_rows(scenario: Scenario, result: SimulationResult, names: tuple[str, ...]) -> list[list[str]]:
    types = result.meta.get("drive_types", ["dol"] * len(names))
    delays = scenario.start_delay_s
    jam, dip = scenario.jam, scenario.voltage_dip
    trips = ", ".join(f"{t.drive} motor at {t.time_s:g} s" for t in scenario.trips) or "none"
    filling = (", ".join(f"{p.fill:g} at {p.time_s:g} s" for p in scenario.filling)
               or "full working fill throughout")
    return [
        ["Duration / output interval", f"{scenario.duration_s:g} s / {scenario.output_interval_s:g} s"],
        ["Bulk loading", _loading_text(scenario)],
        ["Chain pretension at standstill", f"{scenario.pretension_kN:g} kN"],
        [_per_drive("Motor switch-on", names), " / ".join(f"{d:g} s" for d in delays)],
        ["Drive coupling", coupling_text(types, names, scenario.couplers)],
        ["Coupler filling schedule", filling if scenario.couplers and "dol" in types else "—"],
        ["Chain jam", f"{jam.run} run at {jam.position_m:g} m from the head, at {jam.time_s:g} s, "
         f"stopping force {jam.stopping_force_kN:g} kN"
         if jam else "none"],
        ["Motor trips", trips],
        ["Supply voltage dip", "none" if dip is None else
         f"to {100 * dip.remaining:g} % of rated at {dip.time_s:g} s for {dip.duration_s:g} s"],
        ["Control volumes n / integration step",
         f"{result.meta.get('elements', '—')} / {result.meta.get('dt_s', float('nan')) * 1e3:.3g} ms"],
    ]


def _loading_text(scenario: Scenario) -> str:
    loading = scenario.loading
    if loading.mode == "constant":
        return "full load on the upper run throughout" if scenario.load == "full" else "empty conveyor"
    if loading.mode == "uniform":
        text = f"uniform feed {loading.feed_t_h:g} t/h along the face from {loading.start_s:g} s"
    else:
        direction = "toward the head" if loading.shearer_direction == "to_head" else "toward the tail"
        text = (f"shearer cutting {loading.feed_t_h:g} t/h from {loading.start_s:g} s, starting "
                f"{loading.shearer_position_m:g} m from the head, hauling {loading.shearer_haulage_m_min:g} "
                f"m/min {direction}")
    surges = "; ".join(f"×{s.factor:g} at {s.time_s:g} s for {s.duration_s:g} s" for s in loading.surges)
    return f"{text}; surges {surges}" if surges else text


def _status_text(result: SimulationResult, scenario: Scenario) -> str | None:
    """Why a run shows no figures (None for a finished run with samples)."""
    status = result.meta.get("status", "unknown")
    reached = float(result.time[-1]) if len(result) else 0.0
    if status == "finished" and len(result):
        return None
    what = {"cancelled": "RUN CANCELLED", "failed": "RUN FAILED"}.get(status, f"RUN {str(status).upper()}")
    message = result.meta.get("message") or "no message"
    return (f"{what}: {message}. The run reached {reached:.2f} s of {scenario.duration_s:g} s. "
            "No figures, key figures or evaluation are shown for an incomplete run; "
            "run the scenario to its end for a report of it.")


def _key_figures_table(summary: RunSummary, settle: float | None, elements: int, caption: str,
                       names: tuple[str, ...]) -> Table:
    steady, ext = summary.steady, summary.extremes
    window = "mean over {:.0f}–{:.0f} s".format(*steady.window_s)
    rows = [
        ["Steady chain speed", fmt(steady.chain_speed_m_s, 3), "m/s", window],
        ["Steady capacity at the head", fmt(steady.capacity_t_h, 0), "t/h", window],
    ]
    for k, drive in enumerate(names):
        rows.append([f"{drive_label(drive)} motor steady power", fmt(steady.motor_power_kW[k], 0), "kW",
                     f"{fmt(steady.motor_power_pct_rated[k], 1)} % of rated"])
    if any(name.startswith("tail") for name in names):  # a head-only conveyor has no split
        how = "head / (head + tail)" if names == ("head", "tail") else "head drives / all drives"
        rows.append(["Head load share", fmt(steady.head_load_share_pct, 1), "%", how])
    for j, where in figures.typical_volumes(elements):
        rows.append([f"Steady tension F{j} ({where})", fmt(steady.tension_kN[j - 1], 1), "kN", window])
    rows += [
        ["Maximum tension", fmt(ext.max_tension_kN, 1), "kN",
         f"F{ext.max_tension_element} at t = {ext.max_tension_time_s:.2f} s"],
        ["Minimum tension", fmt(ext.min_tension_kN, 1), "kN",
         f"F{ext.min_tension_element} at t = {ext.min_tension_time_s:.2f} s"],
        ["Time to steady state", fmt(settle, 1), "s", "chain speed within ±2 % of steady"],
    ]
    rows += [
        [_per_drive("Lowest motor speed after run-up", names),
         " / ".join(fmt(v, 0) for v in ext.motor_min_speed_rpm), "r/min",
         "after first reaching 95 % of synchronous"],
        [_per_drive("Peak motor torque", names), " / ".join(fmt(v, 0) for v in ext.motor_max_torque_Nm),
         "N·m", "whole run"],
    ]
    return Table(["Figure", "Value", "Unit", "Where / how"], rows, "lrll", [4.3, 1.6, 1.3, 3.2], caption)


def _tension_rows(result: SimulationResult) -> list[list[str]]:
    """The tensioner's and the strands' figures of a run (none for a fixed tail, one strand)."""
    found = tension_figures(result)
    rows = [["Tail slack tension, steady mean", fmt(found.tail_slack_kN, 1), "kN",
             "lower of F(n/2), F(n/2+1)"]]
    if found.extension_range_m is not None and found.stroke_used_m is not None:
        low, high = found.extension_range_m
        rows += [["Tensioner stroke used", fmt(found.stroke_used_m * 1e3, 0), "mm",
                  f"extension {low * 1e3:.0f}–{high * 1e3:.0f} mm"],
                 ["Peak cylinder pressure", fmt(found.peak_pressure_bar, 0), "bar", "whole run"]]
    if found.strand_share_pct is not None:
        rows += [["Strand load share a / b", " / ".join(fmt(v, 1) for v in found.strand_share_pct), "%",
                  "steady window"],
                 ["Maximum strand tension", fmt(found.max_strand_tension_kN, 0), "kN",
                  f"safety factor {fmt(found.strand_safety_factor, 2)} on one strand's breaking force"]]
    return rows if len(rows) > 1 else []


def _drive_figures_table(summary: RunSummary, names: tuple[str, ...], caption: str) -> Table:
    """The figures that set drive types side by side: start, peak tensions, energy, load share."""
    drive, ext = summary.drive, summary.extremes
    end = summary.steady.window_s[1]
    before = "whole run" if end >= summary.simulated_time_s else f"up to the first event at t = {end:.2f} s"
    each = " / ".join
    rows = [
        ["Start time to 95 % of steady chain speed", fmt(drive.start_time_s, 1), "s",
         "first sample at 95 % of the steady mean"],
        ["Peak tension before the first event", fmt(drive.peak_start_tension_kN, 1), "kN", before],
        ["Peak tension", fmt(ext.max_tension_kN, 1), "kN", f"at t = {ext.max_tension_time_s:.2f} s"],
        [_per_drive("Energy drawn", names), each(fmt(e, 1) for e in drive.energy_kWh), "kWh",
         f"from the supply over the run; total {fmt(drive.total_energy_kWh, 1)} kWh"],
    ]
    if len(names) > 1:
        rows += [
            [_per_drive("Load share", names), each(fmt(v, 1) for v in drive.load_share_pct), "%",
             "share of the motor power, steady window"],
            ["Load share error", fmt(drive.load_share_error_pct, 2), "%",
             "steady mean of the largest deviation from the rated share"],
        ]
    return Table(["Figure", "Value", "Unit", "Where / how"], rows, "lrll", [4.3, 1.6, 1.3, 3.2], caption)


def _evaluation_table(checks: Sequence[Check], caption: str,
                      translate: Callable[[str], str] = str) -> Table:
    """The checks' table; a detail worded as a phrase (the design's) is worded in the report's
    language by ``translate`` here, since its values are not in the finished English text."""
    from afc_studio.design.wording import wording

    rows = [[c.name, fmt_unit(c.value, c.unit) if c.applicable else "—", _unit(c.unit), c.limit,
             _signed(c.margin, c.unit) if c.applicable else "—",
             "N/A" if not c.applicable else "PASS" if c.passed else "FAIL",
             wording(getattr(c, "wording", None) or c.detail, translate)] for c in checks]
    return Table(["Check", "Value", "Unit", "Required", "Margin", "Result", "Detail"], rows, "lrllrcl",
                 [2.9, 1.0, 0.6, 1.9, 1.0, 0.9, 3.3], caption,
                 verdicts=[c.passed for c in checks], verdict_column=5)


def _scenario_section(project: Project, scenario: Scenario, result: SimulationResult, number: str,
                      evaluation: Evaluation | None) -> Section:
    section = Section(number, f"Scenario “{scenario.name}”", f"scenario-{number}", 1, new_page=True)
    blocks = section.blocks
    if scenario.description:
        blocks.append(Paragraph(scenario.description, verbatim=True))
    names = project.drive_names
    blocks.append(Table(["Definition", "Value"], _scenario_rows(scenario, result, names), "ll", [3.5, 6.5],
                        f"Table {number}.1 — Definition of the scenario"))
    status = _status_text(result, scenario)
    if status is not None:
        blocks.append(Paragraph(status, "warning"))
        return section
    assert evaluation is not None
    _run_blocks(project, result, number, evaluation, section)
    return section


def _stored_section(project: Project, name: str, result: SimulationResult, number: str,
                    evaluation: Evaluation) -> Section:
    """A result store opened as a run (:mod:`afc_studio.evaluate.stored`): where it came from
    in place of a scenario's definition, then the figures of any run."""
    recording = is_recording(result.meta)
    title = f"Monitor recording “{name}”" if recording else f"Stored run “{name}”"
    section = Section(number, title, f"stored-{number}", 1, new_page=True)
    rows = [["Recorded", recording_text(result.meta) or "—"]] if recording else []
    rows += [["Scenario of the model", str(result.meta.get("scenario", "—"))],
             ["Duration / samples", f"{result.duration:g} s / {len(result)}"],
             ["Control volumes", str(result.elements)]]
    section.blocks.append(Table(["Definition", "Value"], rows, "ll", [3.5, 6.5],
                                f"Table {number}.1 — Origin of the run"))
    if recording:
        section.blocks.append(Paragraph(
            "The tension of this run is the monitor's estimate from the drive signals measured at the "
            "face, not a simulation of a scenario; its fatigue figures are those of the recorded duty.",
            "note"))
    _run_blocks(project, result, number, evaluation, section)
    return section


def _run_blocks(project: Project, result: SimulationResult, number: str, evaluation: Evaluation,
                section: Section) -> None:
    """The evaluation, key figures, drive figures and figures of a finished run."""
    blocks = section.blocks
    names = project.drive_names
    summary, checks = evaluation
    applicable = [c for c in checks if c.applicable]
    passed = sum(c.passed for c in applicable)
    failed = [c.name.lower() for c in checks if not c.passed]
    verdict = (f"All {len(applicable)} checks pass." if not failed else
               f"{passed} of {len(applicable)} checks pass; fails: {', '.join(failed)}.")
    blocks.append(Paragraph(f"Evaluation: {verdict}", "note" if not failed else "warning"))
    if skipped := [c.name.lower() for c in checks if not c.applicable]:
        blocks.append(Paragraph(f"Not applicable to this run: {', '.join(skipped)}.", "note"))
    blocks.append(_evaluation_table(checks, f"Table {number}.2 — Evaluation against the objectives "
                                    "(a positive margin passes)"))
    blocks.append(_key_figures_table(summary, time_to_steady(result), result.elements,
                                     f"Table {number}.3 — Key figures of the run", names))
    if tension := _tension_rows(result):
        blocks.append(Table(["Figure", "Value", "Unit", "Where / how"], tension, "lrll",
                            [4.3, 1.6, 1.3, 3.2], f"Table {number}.4 — Tail tensioner and strands"))
    blocks.append(_drive_figures_table(summary, names, f"Table {number}.{5 if tension else 4} — Drive "
                                       "figures of the run (start, energy, peak tension, load share)"))
    n = result.elements
    which = {1: "the drive", 2: "both drives"}.get(len(names), f"all {len(names)} drives")
    captions = {
        "motors": f"Motor speed, torque and power of {which}; dashed: rated values and breakdown speed.",
        "couplers": ("Impeller (solid) and turbine (dashed) speed of the fluid couplers."
                     if f"{names[0]}_turbine_speed" in result.signals else
                     "Motor speeds of the rigid drives (no fluid couplers fitted)."
                     if set(result.meta.get("drive_types", ["dol"])) == {"dol"} else
                     "Motor speeds of the drives (no fluid couplers fitted)."),
        "tensions": f"Tensions of the typical springs F1, F{n // 2 + 1}, F{n}, F{n // 2} (n = {n}).",
        "envelope": "Highest, lowest and steady tension of every spring along the loop.",
        "fatigue": "Fatigue damage of every volume along the loop and the critical volume's load spectrum.",
        "surface": ("Tension over time and place along the loop (peak per time bin); the tail "
                    "tensioner's extension below it when one is fitted."),
    }
    for k, kind in enumerate(figures.RESULT_FIGURES, start=1):
        maker = figures.RESULT_FIGURES[kind][1]
        blocks.append(FigureBlock(lambda maker=maker: maker(result, project),
                                  f"Figure {number}.{k} — {captions[kind]}"))


def _overview_section(runs: list[tuple[str, SimulationResult, Evaluation | None]],
                      number: str) -> Section:
    section = Section(number, "Results at a glance", "overview", 1)
    rows, verdicts = [], []
    for name, result, evaluation in runs:
        if evaluation is None:
            status = str(result.meta.get("status", "not run"))
            rows.append([name, "—", "—", "—", "—", f"run {status}: not evaluated"])
            verdicts.append(False)
            continue
        s, checks = evaluation
        failed = [c.name.lower() for c in checks if not c.passed]
        applicable = [c for c in checks if c.applicable]
        rows.append([name, fmt(s.steady.chain_speed_m_s, 3),
                     fmt(s.steady.capacity_t_h, 0), fmt(s.extremes.max_tension_kN, 1),
                     fmt(s.extremes.min_tension_kN, 1),
                     f"{len(applicable) - len(failed)} of {len(applicable)} pass"
                     + (f"; fails: {', '.join(failed)}" if failed else "")])
        verdicts.append(not failed)
    section.blocks.append(Table(
        ["Scenario", "Chain speed [m/s]", "Capacity [t/h]", "Max tension [kN]", "Min tension [kN]",
         "Evaluation"], rows, "lrrrrl", [2.9, 1.0, 1.0, 1.0, 1.0, 3.4],
        f"Table {number}.1 — Steady figures, tension extremes and evaluation of each scenario",
        verdicts=verdicts, verdict_column=5))
    return section


def _comparison_section(finished: dict[str, tuple[SimulationResult, RunSummary]], number: str,
                        names: tuple[str, ...]) -> Section:
    section = Section(number, "Comparison of the scenarios", "comparison", 1, new_page=True)
    Column = tuple[str, Callable[[RunSummary], float], int]
    columns: list[Column] = [
        ("Chain speed [m/s]", lambda s: s.steady.chain_speed_m_s, 3),
        ("Capacity [t/h]", lambda s: s.steady.capacity_t_h, 0),
        *((f"{drive_label(name)} [% rated]", lambda s, k=k: s.steady.motor_power_pct_rated[k], 1)
          for k, name in enumerate(names)),
    ]
    if any(name.startswith("tail") for name in names):
        columns.append(("Head share [%]", lambda s: s.steady.head_load_share_pct, 1))
    columns += [
        ("Max tension [kN]", lambda s: s.extremes.max_tension_kN, 1),
        ("Min tension [kN]", lambda s: s.extremes.min_tension_kN, 1),
    ]
    rows = []
    for name, (result, summary) in finished.items():
        rows.append([name, *(fmt(get(summary), digits) for _, get, digits in columns),
                     fmt(time_to_steady(result), 1)])
    section.blocks.append(Table(["Scenario", *(title for title, _, _ in columns), "To steady [s]"], rows,
                                "l" + "r" * (len(columns) + 1), [2.6] + [1.0] * (len(columns) + 1),
                                f"Table {number}.1 — Steady figures (before any event) and extremes "
                                "side by side"))
    results = {name: result for name, (result, _) in finished.items()}
    section.blocks.append(FigureBlock(lambda: figures.comparison_figure(results),
                                      f"Figure {number}.1 — Chain speed and head-entry tension during "
                                      "the start-up all scenarios share, and the maximum tension along "
                                      "the loop over each whole run."))
    return section


# The assumptions are worded once, beside their translations; the method's paper is cited as
# it is published (a title, not words to translate).
CITATION = ("Nie, He, Yuan, Zhang & Li, Novel approach to and implementation of design and analysis of "
            "armored face conveyor power train, Sci China Tech Sci 58(12):2153–2168, 2015, "
            "doi 10.1007/s11431-015-5895-z.")
ASSUMPTIONS, SIMPLIFIED_MOTOR, DQ_MOTOR = list(ASSUMPTIONS_EN), SIMPLIFIED_MOTOR_EN, DQ_MOTOR_EN


def _assumptions_section(project: Project, number: str) -> Section:
    section = Section(number, "Model assumptions", "assumptions", 1)
    models = {d.motor.model for d in project.drives}
    motors = " ".join(text for model, text in (("simplified", SIMPLIFIED_MOTOR), ("dq", DQ_MOTOR))
                      if model in models)
    # The motor statement follows the preliminary design's, in the order of the power train.
    texts = [ASSUMPTIONS[0], motors, *ASSUMPTIONS[1:]]
    section.blocks.extend(Paragraph(text) for text in texts)
    section.blocks.append(Paragraph(
        "Method: " + CITATION, "note"))
    return section


def _evaluation(result: SimulationResult, project: Project) -> Evaluation:
    """The run's summary and checks; the summary (its fatigue count) is computed once."""
    summary = summarize(result)
    return summary, evaluate(result, project, summary)


def _title_block(project: Project, date: dt.date, scenarios: str) -> list[tuple[str, str]]:
    """The title page's fields: the project, who it is for and by, and what it reports."""
    info = project.info
    block = [("Project", project.name), ("Customer", info.customer), ("Site", info.site),
             ("Conveyor type", project.conveyor.type_name), ("Revision", info.revision),
             ("Date", info.date or date.isoformat()), ("Engineer", info.engineer),
             ("Checked by", info.checked_by), ("Approved by", info.approved_by),
             ("Software", f"AFC Studio {__version__}"), ("Scenarios", scenarios)]
    return [(label, value) for label, value in block if value]


def build_report(project: Project, results: Mapping[str, SimulationResult],
                 date: dt.date | None = None, language: str = "en") -> Report:
    """The content of the report of ``project`` with one result per scenario name, in
    ``language`` (see :mod:`afc_studio.report.i18n`).

    Scenarios appear in the project's order; a result whose run was cancelled or failed is
    reported as such, without figures or evaluation. Raises ``KeyError`` naming a result
    whose scenario is not in the project, unless it is a result store opened as a run (named
    ``recorded: …`` or ``stored: …``, :mod:`afc_studio.evaluate.stored`): those are reported
    after the scenarios, each with its origin."""
    known = {s.name for s in project.scenarios}
    for name in results:
        if name not in known and not name.startswith((RECORDED_PREFIX, STORED_PREFIX)):
            raise KeyError(f"results: scenario {name!r} is not in the project "
                           f"(has {', '.join(sorted(known)) or 'none'})")
    date = date or dt.date.today()
    runs = []
    for scenario in project.scenarios:
        if scenario.name in results:
            result = results[scenario.name]
            complete = _status_text(result, scenario) is None
            runs.append((scenario, result, _evaluation(result, project) if complete else None))
    # Stores opened as runs (recordings, stored runs) after the scenarios, as they were opened.
    stored = [(name, result, _evaluation(result, project)) for name, result in results.items()
              if name not in known]
    labelled = [(s.name, r, e) for s, r, e in runs] + [(n, r, e) for n, r, e in stored]
    sections = [_overview_section(labelled, "1")] if labelled else []
    sections.append(_inputs_section(project, str(len(sections) + 1)))
    sections.append(_design_section(project, str(len(sections) + 1), language))
    for scenario, result, evaluation in runs:
        sections.append(_scenario_section(project, scenario, result, str(len(sections) + 1), evaluation))
    for name, result, evaluation in stored:
        sections.append(_stored_section(project, name, result, str(len(sections) + 1), evaluation))
    finished = {n: (r, evaluation[0]) for n, r, evaluation in labelled if evaluation is not None}
    if len(finished) >= 2:
        sections.append(_comparison_section(finished, str(len(sections) + 1), project.drive_names))
    sections.append(_assumptions_section(project, str(len(sections) + 1)))
    scenario_names = ", ".join(n for n, _, _ in labelled) or "none (no scenario was run)"
    title_block = _title_block(project, date, scenario_names)
    return translate_report(Report(
        title=project.name,
        subtitle=f"Power-train design and dynamic analysis of the {project.conveyor.type_name} "
                 "armored face conveyor",
        title_block=title_block,
        sections=sections,
        with_contents=len(labelled) > 1,
        header_left=f"{project.name} — {project.conveyor.type_name}",
        header_right="Power-train report",
        footer_left=f"AFC Studio {__version__} · {date.isoformat()}",
        sign_off=(project.info.engineer, project.info.checked_by, project.info.approved_by),
    ), language)
