"""``afc-studio design``: the preliminary design of a project and its catalog selection."""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from pathlib import Path
from typing import Any

from afc_studio.cli.common import EXIT_FAILURE, EXIT_OK, UsageError, check_paths, write_output

# The layouts --layout takes (afc_studio.design.layout.LAYOUT_CHOICES, written out so that
# ``--help`` does not import the design package).
LAYOUT_CHOICES = ("auto", "1+0", "1+1", "2+1", "2+2")


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "design",
        help="preliminary design (capacity, resistances, drive split, power) and component selection",
        description="Steady-state design of a project (section 1 of the model) and the power train "
        "drawn from the catalog. Exit 0 on success, 2 on bad input, 1 if the catalog is unusable.",
    )
    parser.add_argument("project", type=Path, help="project file (.afc)")
    parser.add_argument("--json", type=Path, metavar="FILE", help="write the figures and selection as JSON")
    parser.add_argument("--xlsx", type=Path, metavar="FILE.xlsx",
                        help="write the design table, its checks and the selection as an Excel workbook")
    parser.add_argument(
        "--choose", action="append", default=[], metavar="PART=NAME",
        help="force a catalog item: chain, motor, coupler, gearbox, sprocket (every drive), "
        "head.motor, tail.gearbox (every drive at that end) or head2.motor, … (one drive; repeatable)",
    )
    parser.add_argument(
        "--layout", choices=LAYOUT_CHOICES, metavar="LAYOUT",
        help="select for this drive layout instead of the project's: " + ", ".join(LAYOUT_CHOICES)
        + " (auto: the one the power calls for, as proposed)",
    )
    parser.add_argument(
        "--voltage", type=float, metavar="V",
        help="the motors' line voltage class, e.g. 660, 1140, 3300 (default: the project's head motor's)",
    )
    parser.set_defaults(handler=run)


def _overrides(items: list[str]) -> dict[str, str]:
    chosen = {}
    for item in items:
        part, sep, name = item.partition("=")
        if not sep or not part.strip() or not name.strip():
            raise UsageError(f"--choose {item!r}: write PART=NAME, e.g. head.motor=YBSS2-1000G")
        chosen[part.strip()] = name.strip()
    return chosen


def _fmt(value: float | None, spec: str) -> str:
    return "—" if value is None else format(value, spec)


def _print_checks(checks: list[Any]) -> None:
    for check in checks:
        verdict = "PASS" if check.passed else "FAIL"
        value = f"{check.value:.4g} {check.unit}".rstrip()
        print(f"{verdict}  {check.name}: {value} ({check.limit}, margin {check.margin:+.3g})")


def print_report(design: Any, settled: Any, checks: list[Any]) -> None:
    """The design figures, its checks, the picks with their warnings, the design of the
    selected power train and the layout proposed, as a readable table with units."""
    f = design.to_json()
    rows = [
        ("conveying length L", f"{f['length_m']:.1f}", "m"),
        ("chain speed V", f"{f['chain_speed_m_s']:.3f}", "m/s"),
        (f"bulk mass m_b (from {f['bulk_mass_from']})", f"{f['bulk_mass_per_m_kg']:.1f}", "kg/m"),
        ("capacity Q = 3.6·m_b·V", f"{f['capacity_t_h']:.0f}", "t/h"),
        ("capacity from chute A·V·ρ·ψ", f"{f['capacity_from_geometry_t_h']:.0f}", "t/h"),
        (f"m_b / chute area for {f['target_capacity_t_h']:g} t/h",
         f"{f['bulk_mass_for_target_kg_per_m']:.1f} / {f['chute_area_for_target_m2']:.3f}", "kg/m / m²"),
        ("loaded run resistance C0", f"{f['resistance_loaded_N_per_m']:.1f}", "N/m"),
        ("return run resistance Cu", f"{f['resistance_unloaded_N_per_m']:.1f}", "N/m"),
        ("bend angle α (total αL)",
         f"{1e3 * f['bend_angle_rad_per_m']:.4g} ({math.degrees(f['total_bend_angle_rad']):.3g})",
         "mrad/m (°)"),
        ("power ratio K (critical C0/Cu)",
         f"{_fmt(f['power_ratio_K'], 'g')} ({f['critical_power_ratio']:.3f})", "1"),
        ("slack point", f["slack_point"], ""),
        ("F0 / Fu", f"{f['F0_kN']:.1f} / {f['Fu_kN']:.1f}", "kN"),
        ("power demand P", f"{f['power_demand_kW']:.0f}", "kW"),
        (f"per drive {' / '.join(f['drive_names'])} ({f['layout']})",
         " / ".join(f"{p:.0f}" for p in f["drive_power_kW"]), "kW"),
        ("max static tension (pretension "
         f"{f['pretension_kN']:g} kN)", f"{f['max_static_tension_kN']:.1f}", "kN"),
        ("project chain safety factor", f"{f['chain_safety_factor']:.2f}", "1"),
    ]
    width = max(len(r[0]) for r in rows)
    for label, value, unit in rows:
        print(f"{label.ljust(width)}  {value:>18}  {unit}")
    print()
    _print_checks(checks)
    print()
    print_selection(settled)


def print_selection(settled: Any) -> None:
    """The picks, each drive's chain speed, the selected train's design and its oversize
    warnings, and the proposed layout."""
    selection, chosen = settled.selection, settled.design
    for pick in selection.picks():
        flag = " (override)" if pick.overridden else ""
        print(f"{pick.part:<14} {pick.name or '— none —'}{flag}\n{'':<14} {pick.reason}")
    for drive in selection.drives:
        if drive.chain_speed_m_s is not None:
            print(f"{drive.drive} drive chain speed {drive.chain_speed_m_s:.3f} m/s "
                  f"({100 * drive.speed_error:+.1f} % from the target)")
    shares = " / ".join(f"{p / 1e3:.0f}" for p in chosen.drive_power_W)
    print(f"\nselected power train ({chosen.layout_name}, {chosen.supply_voltage_V:g} V), designed with "
          f"its chain of {chosen.chain_mass_per_m_kg:g} kg/m: demand {chosen.power_demand_W / 1e3:.0f} kW, "
          f"per drive {shares} kW, maximum static tension {chosen.max_static_tension_N / 1e3:.1f} kN")
    for warning in selection.warnings():
        print(f"WARNING {warning}")
    if settled.proposal is not None:
        print(f"proposed layout {settled.proposal.layout}: {settled.proposal.reason}")


def _settled(args: argparse.Namespace, project: Any, overrides: dict[str, str]) -> Any:
    """The selection at its fixed point for the chosen layout and supply, with the proposal."""
    from afc_studio.catalog.repository import open_catalog
    from afc_studio.design.settle import propose, settle_selection

    with open_catalog() as catalog:
        # Redone with the chain it picks until the picks repeat (the GUI's selection).
        settled = settle_selection(project, catalog, overrides, layout=args.layout,
                                   voltage_V=args.voltage)
        if settled.proposal is None:
            settled = dataclasses.replace(settled, proposal=propose(project, catalog, args.voltage))
    return settled


def _document(design: Any, checks: list[Any], settled: Any) -> dict[str, Any]:
    """What --json writes: the project's design and checks, the selection, the layout proposed,
    and the design and checks of the selected power train."""
    from afc_studio.design.checks import design_checks

    selected = design_checks(settled.project, settled.design)
    return {**design.to_json(), "selection": settled.selection.to_json(),
            "checks": [_check_json(check) for check in checks],
            "proposed_layout": settled.proposal.to_json(),
            "selected_design": settled.design.to_json(),
            "selected_checks": [_check_json(check) for check in selected]}


def _check_json(check: Any) -> dict[str, Any]:
    """A check's fields as JSON: those of every check (a design check's phrase is its detail)."""
    from afc_studio.checks import Check

    return {f.name: getattr(check, f.name) for f in dataclasses.fields(Check)}


def run(args: argparse.Namespace) -> int:
    from afc_studio.catalog.repository import CatalogError
    from afc_studio.design.checks import design_checks
    from afc_studio.design.physics import DesignError
    from afc_studio.design.preliminary import preliminary_design
    from afc_studio.design.selection import SelectionError
    from afc_studio.project import ProjectError, load_project

    overrides = _overrides(args.choose)
    if args.xlsx is not None and args.xlsx.suffix.lower() != ".xlsx":
        raise UsageError(f"--xlsx {args.xlsx}: the workbook's extension is .xlsx")
    check_paths({"--json": args.json, "--xlsx": args.xlsx}, (args.project,))
    try:
        project = load_project(args.project)
        design = preliminary_design(project)
    except (ProjectError, DesignError) as exc:
        raise UsageError(str(exc)) from None
    checks = design_checks(project, design)
    try:
        settled = _settled(args, project, overrides)
    except (SelectionError, DesignError) as exc:
        raise UsageError(str(exc)) from None
    except CatalogError as exc:
        print(f"afc-studio: {exc}", file=sys.stderr)
        return EXIT_FAILURE
    if args.xlsx:
        from afc_studio.report.workbook import selection_sheet, write_design_workbook

        written = write_output("--xlsx", args.xlsx, lambda: write_design_workbook(
            project, args.xlsx, [selection_sheet(settled.selection)]))
        if written != EXIT_OK or not args.json:
            return written
    if args.json:
        from afc_studio.atomic import atomic_write_text

        text = json.dumps(_document(design, checks, settled), indent=2, ensure_ascii=False) + "\n"
        return write_output("--json", args.json, lambda: atomic_write_text(args.json, text))
    print_report(design, settled, checks)
    _incomplete(settled.selection)
    return EXIT_OK


def _incomplete(selection: Any) -> None:
    """Say on stderr which requirement the catalog cannot meet, if any."""
    from afc_studio.design.selection import SelectionError

    try:
        selection.require_complete()
    except SelectionError as exc:
        print(f"the catalog does not hold a complete power train for this design: {exc}", file=sys.stderr)
