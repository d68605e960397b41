"""``afc-studio catalog``: list, add, import and export catalog components."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from afc_studio.cli.common import EXIT_FAILURE, EXIT_OK, UsageError, check_paths

# The kinds of afc_studio.catalog.records.KINDS, spelled out so `--help` needs no imports.
KINDS = ("motors", "couplers", "gearboxes", "chains", "chain_grades", "sprockets", "conveyors",
         "schemes", "converters", "cst_gearboxes")
# Columns of the readable table per kind: (field, header with unit, format).
_TABLE: dict[str, list[tuple[str, str, str]]] = {
    "motors": [("rated_power_kW", "P kW", "g"), ("line_voltage_V", "U V", "g"), ("frequency_Hz", "f Hz", "g"),
               ("rated_speed_rpm", "n r/min", "g"), ("rated_torque_Nm", "T_N N·m", "g"),
               ("breakdown_torque_ratio", "λm", "g"), ("starting_torque_ratio", "λst", "g"),
               ("rotor_inertia_kgm2", "J kg·m²", "g")],
    "couplers": [("diameter_m", "D m", "g"), ("min_power_kW", "P min kW", "g"),
                 ("max_power_kW", "P max kW", "g"), ("reference_speed_rpm", "at r/min", "g"),
                 ("fill_control", "fill", "s"), ("impeller_inertia_kgm2", "J_in kg·m²", "g"),
                 ("turbine_inertia_kgm2", "J_out kg·m²", "g")],
    "gearboxes": [("total_ratio", "ratio", ".2f"), ("stage_ratios", "stages", "s"),
                  ("rated_output_torque_kNm", "T_out kN·m", "g"), ("efficiency", "η", "g")],
    "chains": [("size", "d×p mm", "s"), ("strands", "strands", "d"), ("arrangement", "arrangement", "s"),
               ("grade", "grade", "s"),
               ("breaking_force_kN", "F_B kN", "g"), ("mass_per_m_kg", "m kg/m", "g"),
               ("axial_stiffness_MN", "EA MN", "g")],
    "chain_grades": [("grade", "grade", "s"), ("min_tensile_stress_MPa", "σ_min MPa", "g"),
                     ("fatigue_reference_range_MPa", "Δσ_ref MPa", "g"),
                     ("fatigue_reference_cycles", "N_ref", "g"), ("fatigue_slope", "m", "g"),
                     ("fatigue_limit_MPa", "Δσ_limit MPa", "g")],
    "sprockets": [("link_diameter_mm", "d mm", "g"), ("link_pitch_mm", "p mm", "g"),
                  ("strands", "strands", "d"), ("arrangement", "arrangement", "s"), ("teeth", "teeth", "d"),
                  ("pitch_radius_m", "r m", "g"),
                  ("inertia_kgm2", "J kg·m²", "g")],
    "conveyors": [("length_m", "L m", "g"), ("capacity_t_h", "Q t/h", "g"),
                  ("chain_speed_m_s", "V m/s", "g"), ("installed_power_kW", "P kW", "g"),
                  ("layout", "drives", "s"), ("chain", "chain", "s"), ("motor", "motor", "s")],
    "schemes": [("created_at", "saved (UTC)", "s"), ("key_figures", "key figures", "s")],
    "converters": [("rated_power_kW", "P kW", "g"), ("line_voltage_V", "U V", "g"),
                   ("rated_current_A", "I A", "g"), ("torque_limit_pct", "T_lim %", "g"),
                   ("efficiency", "η", "g")],
    "cst_gearboxes": [("total_ratio", "ratio", ".2f"), ("rated_output_torque_kNm", "T_out kN·m", "g"),
                      ("clutch_capacity_kNm", "clutch kN·m", ".0f"), ("efficiency", "η", "g")],
}


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "catalog",
        help="list, add, import and export catalog components",
        description="The component catalog in the user data folder. KIND is one of "
        f"{', '.join(KINDS)}. Exit 0 on success, 2 on bad input, 1 if the catalog file is unusable.",
    )
    actions = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    listing = actions.add_parser("list", help="print the components of a kind")
    listing.add_argument("kind", choices=KINDS, metavar="KIND")
    listing.add_argument("--json", action="store_true", help="a JSON list of objects with every column")
    add = actions.add_parser("add", help="add user components from a JSON object or list")
    add.add_argument("kind", choices=KINDS, metavar="KIND")
    add.add_argument("file", type=Path, metavar="FILE.json")
    imp = actions.add_parser("import", help="import user components from CSV (all rows or none)")
    imp.add_argument("kind", choices=KINDS, metavar="KIND")
    imp.add_argument("file", type=Path, metavar="FILE.csv")
    exp = actions.add_parser("export", help="write the components of a kind to CSV")
    exp.add_argument("kind", choices=KINDS, metavar="KIND")
    exp.add_argument("file", type=Path, metavar="FILE.csv")
    parser.set_defaults(handler=run)


def _cell(record: Any, field: str, fmt: str) -> str:
    value = getattr(record, field)
    if value is None:
        return ""  # an empty field, e.g. the arrangement of a three-strand chain
    if isinstance(value, dict):
        return ", ".join(f"{k} {v:.4g}" for k, v in value.items())
    if isinstance(value, list):
        return "×".join(f"{v:g}" for v in value)
    return format(value, fmt)


def print_table(kind: str, records: list[Any]) -> None:
    """A readable, aligned table of records with units in the headers."""
    columns = [("name", "name", "s"), *_TABLE[kind], ("source", "source", "s")]
    rows = [[_cell(r, field, fmt) for field, _, fmt in columns] for r in records]
    headers = [header for _, header, _ in columns]
    widths = [max([len(h)] + [len(row[i]) for row in rows]) for i, h in enumerate(headers)]
    print("  ".join(h.ljust(w) for h, w in zip(headers, widths, strict=True)))
    for row in rows:
        print("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)))
    print(f"({len(records)} {kind})")


def run(args: argparse.Namespace) -> int:
    from afc_studio.catalog import files
    from afc_studio.catalog.records import RecordError, record_to_dict
    from afc_studio.catalog.repository import (
        CatalogError,
        CatalogInputError,
        default_catalog_path,
        open_catalog,
    )
    from afc_studio.outputs import write_error

    if args.action == "export":
        check_paths({"export": args.file}, (default_catalog_path(),))
    try:
        with open_catalog() as catalog:
            if args.action == "list":
                records = catalog.list(args.kind)
                if args.json:
                    print(json.dumps([record_to_dict(r) for r in records], indent=2, ensure_ascii=False))
                else:
                    print_table(args.kind, records)
            elif args.action == "add":
                try:
                    items = files.read_json(args.kind, args.file)
                except RecordError as exc:
                    raise UsageError(str(exc)) from None
                added = catalog.add_many(args.kind, items)
                print(f"added {len(added)} {args.kind}: {', '.join(r.name for r in added)}")
            elif args.action == "import":
                done = catalog.import_csv(args.kind, args.file)
                print(f"imported {args.file}: {done.added} added, {done.updated} replaced, "
                      f"{done.unchanged} unchanged")
            else:
                count = catalog.export_csv(args.kind, args.file)
                print(f"exported {count} {args.kind} to {args.file}")
    except CatalogInputError as exc:
        raise UsageError(str(exc)) from None
    except CatalogError as exc:
        print(f"afc-studio: {exc}", file=sys.stderr)
        return EXIT_FAILURE
    except OSError as exc:
        if args.action != "export":
            raise UsageError(f"{exc.filename}: {exc.strerror}") from None
        error = write_error("export", args.file, exc)  # a full disk is exit 1, a bad path 2
        print(f"afc-studio: {error}", file=sys.stderr)
        return error.code
    return EXIT_OK
