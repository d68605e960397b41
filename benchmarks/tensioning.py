"""The tension-management comparison of docs/tensioning.md, from the two tensioning examples.

    python benchmarks/tensioning.py                   # runs both examples, writes docs/tensioning.md
    python benchmarks/tensioning.py --write-examples  # first (re)writes the example files

resources/examples/sgz1000-2000-tensioning.afc is the case study with a hydraulic tail tensioner
and its start and jam run with the tail locked, at constant pressure and automatic;
resources/examples/sgz1000-2000-twin.afc has a twin chain whose strand b is 0.3 % longer than
strand a, started and jammed with a locked tail. The case study itself stays as it is.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from afc_studio import paths
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.tensioning import TensionFigures, tension_figures
from afc_studio.project import Project, load_project, save_project
from afc_studio.project.model import Scenario, Strand, Tensioner

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "resources" / "examples"
TENSIONING = EXAMPLES / "sgz1000-2000-tensioning.afc"
TWIN = EXAMPLES / "sgz1000-2000-twin.afc"
DOC = ROOT / "docs" / "tensioning.md"
BASES = {"start": "start-pretension-190", "jam": "jam-with-couplers"}
MODES = ("locked", "pressure", "automatic")
OFFSET_PCT = 0.3


def _scenarios(case: Project, names: dict[str, str]) -> list[Scenario]:
    """The case study's start and jam as new scenarios: name → (base, changes)."""
    made = []
    for name, (kind, changes) in names.items():
        base = case.scenario(BASES[kind])
        made.append(base.model_copy(update={"name": name, **changes}))
    return made


def tensioning_example(case: Project) -> Project:
    """The case study with a tail tensioner, and six runs: start and jam in each mode."""
    runs = {f"{kind}-{mode}": (kind, {"tensioner_mode": mode,
                                      "description": f"{BASES[kind]} with the tail tensioner {mode}"})
            for kind in BASES for mode in MODES}
    return case.model_copy(update={
        "name": "SGZ1000/2000 with a hydraulic tail tensioner",
        "tensioner": Tensioner(name="tail cylinder 2×160 mm", mode="pressure", set_point_kN=80.0),
        "scenarios": _scenarios(case, runs), "compared_runs": {}, "studies": [], "calibrations": [],
        "kept_runs": [], "stage_states": None,
    }, deep=True)


def twin_example(case: Project) -> Project:
    """The case study with a twin chain, strand b 0.3 % longer than strand a; locked tail."""
    chain = case.chain.model_copy(update={
        "strand_model": "twin", "twin_strands": (Strand(), Strand(length_offset_pct=OFFSET_PCT))})
    runs = {f"{kind}-strand-{OFFSET_PCT:g}pct": (kind, {
        "description": f"{BASES[kind]} with strand b {OFFSET_PCT:g} % longer than strand a"})
        for kind in BASES}
    return case.model_copy(update={
        "name": "SGZ1000/2000 with a mismatched twin chain", "chain": chain,
        "scenarios": _scenarios(case, runs), "compared_runs": {}, "studies": [], "calibrations": [],
        "kept_runs": [], "stage_states": None,
    }, deep=True)


def _mm(value: float | None) -> str:
    return "—" if value is None else f"{value * 1e3:.0f}"


def _row(name: str, figures: TensionFigures) -> str:
    low_high = figures.extension_range_m
    travel = "—" if low_high is None else f"{low_high[0] * 1e3:.0f} … {low_high[1] * 1e3:.0f}"
    pressure = "—" if figures.peak_pressure_bar is None else f"{figures.peak_pressure_bar:.0f}"
    share = ("—" if figures.strand_share_pct is None
             else f"{figures.strand_share_pct[0]:.0f} / {figures.strand_share_pct[1]:.0f}")
    strand = ("—" if figures.max_strand_tension_kN is None
              else f"{figures.max_strand_tension_kN:.0f} (SF {figures.strand_safety_factor:.2f})")
    return (f"| {name} | {figures.tail_slack_kN:.1f} | {figures.min_tail_slack_kN:.1f} | "
            f"{figures.peak_tension_kN:.0f} | {_mm(figures.stroke_used_m)} | {travel} | {pressure} | "
            f"{share} | {strand} |")


HEADER = """# Chain tension management: the tail tensioner and twin strands

Written by `python benchmarks/tensioning.py` from the two tensioning examples; the model is in
docs/model.md ("Tail tensioner", "Twin strands"). Both start from the SGZ1000/2000 case study
(190 kN pretension, n = 20): `sgz1000-2000-tensioning.afc` fits a hydraulic tail tensioner
(two 160 mm cylinders, 0.8 m stroke set at 0.4 m, an 8 t frame, a 20 l accumulator) and runs the
start (100 s) and the jam (at 100 s, 140 m from the head) with it locked, at constant pressure
and automatic (slack tension 80 ± 10 kN, at most 20 mm/s, holding 0.5 s after the jam is
caught); `sgz1000-2000-twin.afc` has a twin chain whose strand b is {offset:g} % longer than
strand a, with the tail locked.

Tail slack: the lower of the two tensions at the tail sprocket, its mean and its lowest in the
steady window (the 10 s before the jam, or the run's last 10 s). Peak: the highest tension of the
loop. Stroke: the travel of the tensioner over the run (highest less lowest extension), and the
extensions it spans; the peak cylinder pressure (a locked cylinder's is what it would have to
hold: the locked model is the fixed loop, its relief valve does not act). Strands: the steady
share of strand a / b in the pair's tension, and the highest tension of either strand against
one strand's breaking force ({single:g} kN).

![Stage 3's tension surface of the jam at constant pressure (the first 115 s): the slack chain
between the jam and the tail, the return run pulled by the tail drive, and the frame pushed in
(tests/qt/test_tension_surface.py takes it)](screenshots/tension-surface.png)

"""
COLUMNS = ("run", "tail slack, steady (kN)", "tail slack, lowest (kN)", "peak tension (kN)",
           "stroke used (mm)", "extension (mm)", "peak pressure (bar)", "strand share a / b (%)",
           "max strand tension (kN)")


def write_doc(rows: list[str], notes: list[str], single: float) -> None:
    table = ["| " + " | ".join(COLUMNS) + " |", "|---" + "|---:" * (len(COLUMNS) - 1) + "|", *rows]
    text = HEADER.format(offset=OFFSET_PCT, single=single) + "\n".join(table) + "\n\n"
    DOC.write_text(text + "\n".join(notes) + "\n", encoding="utf-8")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write-examples", action="store_true",
                        help="(re)write the two example files first")
    args = parser.parse_args()
    if args.write_examples:
        case = load_project(paths.example_project())
        save_project(tensioning_example(case), TENSIONING)
        save_project(twin_example(case), TWIN)
    rows, figures = [], {}
    for path in (TENSIONING, TWIN):
        project = load_project(path)
        for scenario in project.scenarios:
            figures[scenario.name] = found = tension_figures(simulate(project, scenario.name))
            rows.append(_row(scenario.name, found))
            print(rows[-1], flush=True)
    twin = load_project(TWIN).chain
    single = twin.breaking_force_kN / twin.strands
    write_doc(rows, notes(figures), single)
    print(f"wrote {DOC}")


def notes(found: dict[str, TensionFigures]) -> list[str]:
    """What the table says, from its numbers."""
    locked, pressure, auto = (found[f"start-{m}"] for m in MODES)
    jam_locked, jam_pressure, jam_auto = (found[f"jam-{m}"] for m in MODES)
    strand = found[f"start-strand-{OFFSET_PCT:g}pct"]
    jam_strand = found[f"jam-strand-{OFFSET_PCT:g}pct"]
    assert strand.strand_share_pct is not None and jam_strand.strand_safety_factor is not None
    return [
        f"- **Start.** With the tail locked, the chain's stretch under load leaves the tail with "
        f"{locked.tail_slack_kN:.1f} kN: nearly slack. At constant pressure the accumulator pushes "
        f"the frame out by {_mm(pressure.stroke_used_m)} mm of travel and keeps "
        f"{pressure.tail_slack_kN:.0f} kN at the tail; the automatic tensioner extends until the slack "
        f"tension is inside its band ({auto.tail_slack_kN:.0f} kN) and then holds.",
        f"- **Jam.** The peak tension is {jam_locked.peak_tension_kN:.0f} kN locked, "
        f"{jam_pressure.peak_tension_kN:.0f} kN at constant pressure and {jam_auto.peak_tension_kN:.0f} kN "
        f"automatic: the peak is set by the drives pulling against the obstacle, not by the tail. "
        f"The chain between the jam and the tail goes slack, but the tail drive keeps pulling the "
        f"return run: the tension entering the tail rises and pushes the frame in. At constant "
        f"pressure it compresses the accumulator to {jam_pressure.peak_pressure_bar:.0f} bar and "
        f"travels {_mm(jam_pressure.stroke_used_m)} mm in all, so a pressure tensioner needs its "
        f"stroke for a jam more than for the start; the automatic tensioner's closed cylinder "
        f"(holding once the jam is signalled) moves {_mm(jam_auto.stroke_used_m)} mm over the whole "
        f"run, nearly all of it while regulating after the start.",
        f"- **Strands.** Strand b, {OFFSET_PCT:g} % longer, is slack at rest (0.3 % of the strand's "
        f"EA is {0.5 * 301e3 * OFFSET_PCT / 100:.0f} kN, more than the 190 kN pretension), so strand "
        f"a carries {strand.strand_share_pct[0]:.0f} % of the running tension; in the jam its peak is "
        f"{jam_strand.max_strand_tension_kN:.0f} kN, a safety factor of "
        f"{jam_strand.strand_safety_factor:.2f} on one strand's breaking force, against "
        f"{jam_locked.peak_tension_kN / 2:.0f} kN per strand for a matched pair.",
    ]


if __name__ == "__main__":
    main()
