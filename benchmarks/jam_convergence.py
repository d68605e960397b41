"""The jam's peak chain tension against the number of control volumes n.

Runs the example's ``jam-with-couplers`` scenario at n = 20 … 1000 (the jam is a place on the
loop, so every n jams the same place) and writes a table into its own section of
docs/validation.md, between the markers below; the rest of the file is left as it is.
The n = 1000 run takes from seconds to a minute.

    python benchmarks/jam_convergence.py [--write docs/validation.md]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np

from afc_studio.engine.assembly import face_position
from afc_studio.engine.simulation import Simulation
from afc_studio.paths import example_project
from afc_studio.project import load_project

SCENARIO = "jam-with-couplers"
COUNTS = (20, 50, 100, 200, 500, 1000)
TOLERANCE = 0.05  # the peak changes by less than this share from one n to the next
BEGIN, END = "<!-- jam-convergence:begin -->", "<!-- jam-convergence:end -->"


def peak_tensions(counts: tuple[int, ...] = COUNTS) -> list[dict[str, float]]:
    """Per n: the jammed volume's place (m from the head), the peak tension after the jam (kN)
    over the whole loop, the chain safety factor at that peak and the wall time (s)."""
    project = load_project(example_project())
    scenario = project.scenario(SCENARIO)
    assert scenario.jam is not None
    rows = []
    for n in counts:
        start = time.perf_counter()
        sim = Simulation(project, SCENARIO, elements=n)
        result = sim.run_to_end()
        after = result.time >= scenario.jam.time_s - 1e-9
        peak = float(np.max(result["tension"][after]))
        place = face_position(n, project.conveyor.sprocket_centre_distance_m)[sim.model.jam_element]
        rows.append({"n": n, "place_m": float(place), "peak_kN": peak,
                     "safety": project.chain.breaking_force_kN / peak,
                     "wall_s": time.perf_counter() - start})
    return rows


def converged_from(rows: list[dict[str, float]], tolerance: float = TOLERANCE) -> int | None:
    """The smallest n from which every further refinement changes the peak by < tolerance."""
    for i, row in enumerate(rows[:-1]):
        steps = zip(rows[i:-1], rows[i + 1:], strict=True)
        if all(abs(b["peak_kN"] - a["peak_kN"]) < tolerance * abs(a["peak_kN"]) for a, b in steps):
            return int(row["n"])
    return None


def table(rows: list[dict[str, float]]) -> str:
    """The section's Markdown: the table and the n above which the peak has converged."""
    lines = [BEGIN, "| n | jammed volume, m from the head | peak tension after the jam | change from "
             "the n before | chain safety factor | wall time |", "|---|---|---|---|---|---|"]
    for before, row in zip([None, *rows[:-1]], rows, strict=True):
        change = "—" if before is None else f"{100 * (row['peak_kN'] / before['peak_kN'] - 1):+.1f} %"
        lines.append(f"| {row['n']:.0f} | {row['place_m']:.1f} m | {row['peak_kN']:.0f} kN | {change} "
                     f"| {row['safety']:.2f} | {row['wall_s']:.1f} s |")
    n = converged_from(rows)
    lines.append("")
    lines.append(
        f"From n = {n} on, each refinement changes the peak by less than {100 * TOLERANCE:.0f} %."
        if n is not None else
        f"The peak still changes by {100 * TOLERANCE:.0f} % or more at the finest n; refine further."
    )
    lines.append("Wall times are of one run each on a shared machine; the first row's includes compiling the "
                 "kernel when its cache is cold.")
    lines.append(END)
    return "\n".join(lines)


SECTION_HEAD = """## Convergence of the jam with the number of control volumes

The example's `jam-with-couplers` scenario at six n. The jam is a place on the loop (the upper
run 140 m from the head), mapped to the nearest volume for each n, so every row jams the same
place. Written by `python benchmarks/jam_convergence.py --write docs/validation.md`.

"""


def write(path: Path, section: str) -> None:
    """Replace the section between the markers in ``path`` (append it when absent)."""
    text = path.read_text(encoding="utf-8") if path.exists() else ""
    if BEGIN in text and END in text:
        head, rest = text.split(BEGIN, 1)
        text = head + section + rest.split(END, 1)[1]
    else:
        text = text.rstrip("\n") + ("\n\n" if text else "") + SECTION_HEAD + section + "\n"
    path.write_text(text, encoding="utf-8")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", type=Path, help="Markdown file whose section to rewrite")
    args = parser.parse_args()
    section = table(peak_tensions())
    print(section)
    if args.write:
        write(args.write, section)


if __name__ == "__main__":
    main()
