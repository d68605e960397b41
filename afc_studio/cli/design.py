"""``afc-studio design``: the preliminary design of a project and its catalog selection."""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from pathlib import Path
from typing import Any

from afc_studio.cli.common import EXIT_FAILURE, EXIT_OK, UsageError


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "design",
        help="preliminary design (capacity, resistances, drive split, power) and component selection",
        description="Steady-state design of a project (section 1 of the model) and the power train "
        "drawn from the catalog. Exit 0 on success, 2 on bad input, 1 if the catalog is unusable.",
    )
    parser.add_argument("project", type=Path, help="project file (.afc)")
    parser.add_argument("--json", type=Path, metavar="FILE", help="write the figures and selection as JSON")
    parser.add_argument(
        "--choose", action="append", default=[], metavar="PART=NAME",
        help="force a catalog item: chain, motor, coupler, gearbox, sprocket (both drives) or "
        "head.motor, tail.gearbox, … (repeatable)",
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


def print_report(design: Any, selection: Any, checks: list[Any]) -> None:
    """The design figures, its checks and the picks as a readable table with units."""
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
        ("per drive head / tail", " / ".join(f"{p:.0f}" for p in f["drive_power_kW"]), "kW"),
        ("max static tension (pretension "
         f"{f['pretension_kN']:g} kN)", f"{f['max_static_tension_kN']:.1f}", "kN"),
        ("project chain safety factor", f"{f['chain_safety_factor']:.2f}", "1"),
    ]
    width = max(len(r[0]) for r in rows)
    for label, value, unit in rows:
        print(f"{label.ljust(width)}  {value:>18}  {unit}")
    print()
    for check in checks:
        verdict = "PASS" if check.passed else "FAIL"
        value = f"{check.value:.4g} {check.unit}".rstrip()
        print(f"{verdict}  {check.name}: {value} ({check.limit}, margin {check.margin:+.3g})")
    print()
    picks = [selection.chain] + [p for d in selection.drives for p in d.picks()]
    for pick in picks:
        flag = " (override)" if pick.overridden else ""
        print(f"{pick.part:<14} {pick.name or '— none —'}{flag}\n{'':<14} {pick.reason}")
    for drive in selection.drives:
        if drive.chain_speed_m_s is not None:
            print(f"{drive.drive} drive chain speed {drive.chain_speed_m_s:.3f} m/s "
                  f"({100 * drive.speed_error:+.1f} % from the target)")
    if not selection.complete:
        print("the catalog does not hold a complete power train for this design", file=sys.stderr)


def run(args: argparse.Namespace) -> int:
    from afc_studio.catalog.repository import CatalogError, open_catalog
    from afc_studio.design.checks import design_checks
    from afc_studio.design.physics import DesignError
    from afc_studio.design.preliminary import preliminary_design
    from afc_studio.design.selection import SelectionError
    from afc_studio.design.settle import settle_selection
    from afc_studio.project import ProjectError, load_project

    overrides = _overrides(args.choose)
    try:
        project = load_project(args.project)
        design = preliminary_design(project)
    except (ProjectError, DesignError) as exc:
        raise UsageError(str(exc)) from None
    checks = design_checks(project, design)
    try:
        with open_catalog() as catalog:
            # Redone with the chain it picks until the picks repeat (the GUI's selection).
            selection = settle_selection(project, catalog, overrides).selection
    except SelectionError as exc:
        raise UsageError(str(exc)) from None
    except CatalogError as exc:
        print(f"afc-studio: {exc}", file=sys.stderr)
        return EXIT_FAILURE
    if args.json:
        data = {**design.to_json(), "selection": selection.to_json(),
                "checks": [dataclasses.asdict(check) for check in checks]}
        try:
            args.json.write_text(json.dumps(data, indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
        except OSError as exc:
            raise UsageError(f"--json {args.json}: cannot write ({exc.strerror})") from None
    else:
        print_report(design, selection, checks)
    return EXIT_OK
