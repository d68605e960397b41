"""The three drive types side by side on the SGZ1000/2000 example: docs/drive-types.md.

    python benchmarks/drive_types.py                   # runs the comparison, writes the page
    python benchmarks/drive_types.py --write-examples  # also the -vfd and -cst example files

Each type drives both sprockets; the converter's and the CST's tail follows the head (torque
follower; CST load-share loop). Scenarios: a loaded start, a jam (the dol drives behind their
couplers: the coupler's stall; the converter's torque limit; the CST's slipping clutch), a head
trip with the tail carrying on, and the shearer's moving load.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from afc_studio import paths
from afc_studio.catalog.records import ConverterRecord, CstRecord
from afc_studio.catalog.repository import read_seed
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project, load_project
from afc_studio.project.io import save_project
from afc_studio.project.model import Gearbox, Scenario, Trip

ROOT = Path(__file__).resolve().parents[1]
KINDS = ("dol", "vfd", "cst")
CONVERTER, CST = "MV-VFD-1250/3300", "CST-65K"  # the catalog's records for the 1000 kW drives
TITLES = {"dol": "DOL + fluid coupler", "vfd": "Frequency converter", "cst": "CST"}


def scenarios(example: Project) -> list[Scenario]:
    """The comparison's scenarios, from the example's own."""
    start = example.scenario("start-pretension-190")
    return [
        start.model_copy(update={"name": "start-loaded", "duration_s": 60.0,
                                 "description": "Loaded start, both drives"}),
        example.scenario("jam-with-couplers").model_copy(update={
            "name": "jam", "description": "Jam on the loaded run at 100 s"}),
        start.model_copy(update={"name": "head-trip", "duration_s": 90.0,
                                 "trips": [Trip(drive="head", time_s=60.0)],
                                 "description": "The head drive trips at 60 s; the tail carries on"}),
        example.scenario("shearer-cutting").model_copy(update={
            "name": "shearer-sharing", "description": "Load sharing under the shearer's moving load"}),
    ]


def variant(example: Project, kind: str) -> Project:
    """The example with both drives of ``kind`` (the catalog's converter MV-VFD-1250/3300 or
    CST gearbox CST-65K) and the comparison's scenarios."""
    seed = read_seed()
    converter = next(r for r in seed["converters"] if r.name == CONVERTER)
    cst = next(r for r in seed["cst_gearboxes"] if r.name == CST)
    assert isinstance(converter, ConverterRecord) and isinstance(cst, CstRecord)
    project = example.model_copy(deep=True)
    master = project.drive_names[0]
    for k, drive in enumerate(project.drives):
        drive.drive_type = kind
        follow = master if k else ""
        if kind == "vfd":
            drive.vfd = converter.settings(follow=follow)
        elif kind == "cst":
            drive.cst = cst.settings(follow=follow)
            drive.gearbox = Gearbox(name=cst.name, stage_ratios=cst.stage_ratios,
                                    shaft_inertias_kgm2=cst.shaft_inertias_kgm2, efficiency=cst.efficiency)
    if kind != "dol":
        project.name = f"{example.name} ({TITLES[kind]})"
    project.scenarios = scenarios(example)
    project.compared_runs, project.kept_runs, project.studies = {}, [], []
    return Project.model_validate(project.model_dump())


def row(project: Project) -> dict[str, float]:
    """The table's figures of one drive type."""
    start = summarize(simulate(project, "start-loaded")).drive
    jam = summarize(simulate(project, "jam"))
    trip = simulate(project, "head-trip")
    shearer = summarize(simulate(project, "shearer-sharing")).drive
    return {
        "start_s": start.start_time_s,
        "start_peak_kN": start.peak_start_tension_kN,
        "jam_peak_kN": jam.extremes.max_tension_kN,
        "trip_speed_m_s": float(trip.between(80.0, 90.0)["chain_speed"].mean()),
        "share_error_pct": shearer.load_share_error_pct,
        "energy_kWh": start.total_energy_kWh,
    }


def settings_note(example: Project) -> str:
    """What the converter and the CST variants are set to (from the catalog records)."""
    vfd, cst = variant(example, "vfd").head.vfd_settings, variant(example, "cst").head.cst_settings
    shape = "S-curve" if vfd.s_curve else "linear"
    return (f"Converter {vfd.name}: speed ramp {vfd.ramp_time_s:g} s ({shape}), "
            f"torque limit {vfd.torque_limit_pct:g} % of rated, the tail a torque follower. CST {cst.name}: "
            f"motors run up unloaded, the clutch closes {cst.engage_delay_s:g} s after switch-on with a "
            f"{cst.ramp_time_s:g} s pressure ramp, capacity {cst.capacity_Nm / 1e3:.0f} kN·m at the output, "
            "the tail on a load-share loop. The converter's limit caps the motor torque, not the rotor's "
            "kinetic energy: its motors turn rigidly with the chain and stop with it in a jam, where the "
            "couplers let the motors run on and the CST's clutch slips above its capacity.")


def page(rows: dict[str, dict[str, float]], note: str) -> str:
    """docs/drive-types.md from the figures of each type and the settings' ``note``."""
    lines = [
        "# Drive types side by side",
        "",
        "*Generated by `python benchmarks/drive_types.py` from the SGZ1000/2000 example "
        "(n = 20); do not edit by hand.*",
        "",
        "Both sprockets driven alike; the converter's and the CST's tail follows the head. Start: "
        "a loaded start (time to 95 % of the steady chain speed, the peak tension before any event, "
        "the energy drawn over its 60 s); jam: the peak tension of a jam on the loaded run at "
        "100 s; trip: the mean chain speed 20–30 s after the head drive trips at 60 s; load share "
        "error: the mean over the steady window of the largest deviation of a drive's share from "
        "its rated share, under the shearer's moving load.",
        "",
        note,
        "",
        "| Drive type | Start time s | Peak start tension kN | Jam peak tension kN "
        "| Chain speed after head trip m/s | Load share error % | Start energy kWh |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for kind, r in rows.items():
        lines.append(f"| {TITLES[kind]} | {r['start_s']:.1f} | {r['start_peak_kN']:.0f} | "
                     f"{r['jam_peak_kN']:.0f} | {r['trip_speed_m_s']:.2f} | "
                     f"{r['share_error_pct']:.2f} | {r['energy_kWh']:.1f} |")
    lines += [
        "",
        "Every run's summary carries these figures (`simulate --summary`: its `drive` group; the peak "
        "tension and its time are `extremes.max_tension_kN` and `max_tension_time_s`), and stage 3 sets "
        "them side by side for the runs ticked, with each drive's load share over time as an overlay. "
        "Below: the jams of the three drive types compared in one session (the drives set to each type "
        "before its run; `python benchmarks/drive_types_screenshot.py`).",
        "",
        "![Stage 3 comparing the jams of a DOL, a converter and a CST drive]"
        "(screenshots/stage3-drive-types.png)",
    ]
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("--write-examples", action="store_true",
                        help="write resources/examples/sgz1000-2000-vfd.afc and -cst.afc")
    args = parser.parse_args()
    example = load_project(paths.example_project())
    rows = {}
    for kind in KINDS:
        project = variant(example, kind)
        if args.write_examples and kind != "dol":
            save_project(project, paths.example_project().with_name(f"sgz1000-2000-{kind}.afc"))
        rows[kind] = row(project)
        print(kind, {k: round(v, 3) if math.isfinite(v) else v for k, v in rows[kind].items()},
              file=sys.stderr)
    (ROOT / "docs" / "drive-types.md").write_text(page(rows, settings_note(example)), encoding="utf-8")


if __name__ == "__main__":
    main()
