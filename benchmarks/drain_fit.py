"""The alternative the chain speed's mismatch points to, tried: a fuller coupling that drains fast.

docs/validation.md finds the example's chain speed 8 % below the paper's: the working fill that
gives the jam's 8.2 kN·m transient slips 5–6 % at the start-up's third of rated load. A fuller
coupling slips less, and its jam torque must then be cut by the fill control draining fast. The
fill control's drain rate and delay are not published, so this refits the example's calibration
with them as two more unknowns, the working fill free up to a full coupling, and compares the
fitted figures with the example's (the figures as ``make validate`` reads them, and the jam's
maximum from the jam's onset too). It writes its table into its own section of
docs/validation.md between the markers below; the rest of the file is left as it is.

    python benchmarks/drain_fit.py [--write docs/validation.md]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from afc_studio.atomic import atomic_write_text
from afc_studio.calibrate import calibrate
from afc_studio.calibrate.validation import JAM_TIME_S, evaluate, replace_between
from afc_studio.catalog.repository import open_catalog
from afc_studio.engine.simulation import simulate
from afc_studio.paths import example_project
from afc_studio.project import Project, load_project

BEGIN, END = "<!-- drain-fit:begin -->", "<!-- drain-fit:end -->"
FULL_FILL_START = 0.63  # of full: where the search starts, the speed's −4 % (a scan of the fill)
DRAIN = {"path": "drives[*].coupler.control.drain_rate_per_s", "lower": 0.1, "upper": 5.0,
         "reason": "Drain rate of the fill control, share of the working fill per second: not published; "
                   "from a slow drain (10 s to empty) to a quick-emptying valve (0.2 s)"}
DELAY = {"path": "drives[*].coupler.control.drain_delay_s", "lower": 0.05, "upper": 1.0,
         "reason": "Delay before the fill control drains above its threshold, s: not published"}


def variant(project: Project) -> Project:
    """The example with its couplers' curve at :data:`FULL_FILL_START` of the catalog's full
    fill, the working fill free from 0.19 of full to full, and the drain's rate and delay as
    parameters of its first calibration (starting at 2 per second and 0.1 s)."""
    data = project.model_dump(mode="json")
    calibration = data["calibrations"][0]
    (fill,) = [p for p in calibration["parameters"] if p["path"].endswith("lambda_scale")]
    for drive in data["drives"]:
        coupler = drive["coupler"]
        with open_catalog() as catalog:  # the example's curve is its working fill × the catalog's full one
            record = catalog.get("couplers", coupler["name"])
        full = next(c for c in record.torque_curves if c.fill == 1.0).torque_coefficient
        coupler["torque_coefficient"] = [x * FULL_FILL_START for x in full]
        coupler["control"].update(drain_rate_per_s=2.0, drain_delay_s=0.1)
    fill.update(lower=0.19 / FULL_FILL_START, upper=1.0 / FULL_FILL_START)
    fill["plausible"] = [fill["lower"], fill["upper"]]
    for extra in (DRAIN, DELAY):
        calibration["parameters"].append({**extra, "plausible": [extra["lower"], extra["upper"]]})
    calibration["last_result"] = None
    return Project.model_validate(data)


def _jam_peaks_kN_m(project: Project) -> tuple[float, float]:
    """The head and the tail motor's maximum torque from the jam's onset on [kN·m]."""
    result = simulate(project, "jam-with-couplers").between(JAM_TIME_S, float("inf"))
    return (float(result["head_motor_torque"].max()) / 1e3, float(result["tail_motor_torque"].max()) / 1e3)


def table(project: Project) -> str:
    """The section's Markdown: the example's fitted figures against the drain-fitted variant's."""
    fit = calibrate(variant(project))
    fitted = {p.path.split(".")[-1]: p for p in fit.result.parameters}
    fitted["sliding"] = next(p for p in fit.result.parameters if p.path == "friction.loaded.sliding")
    columns = [("the example", project), ("working fill, drain rate and delay fitted", fit.project)]
    evaluated = [(name, evaluate(p)[0], _jam_peaks_kN_m(p)) for name, p in columns]
    lines = ["| figure | accepted | " + " | ".join(name for name, _, _ in evaluated) + " |",
             "|---|---|" + "---|" * len(evaluated)]
    for k, row in enumerate(evaluated[0][1]):
        f = row.figure
        cells = []
        for _, rows, _ in evaluated:
            r = rows[k]
            cells.append(f"{r.value:.4g} {f.unit} ({'pass' if r.ok else 'FAIL'})")
        limit = f"±{100 * f.tolerance:g} %" if f.relative else f"±{f.tolerance:g} {f.unit}"
        lines.append(f"| {f.name} | {limit} | " + " | ".join(cells) + " |")
    lines.append("| head / tail motor torque from the jam's onset | | "
                 + " | ".join(f"{h:.2f} / {t:.2f} kN·m" for _, _, (h, t) in evaluated) + " |")
    def value(p: object) -> str:
        bound = " (on its bound)" if getattr(p, "on_bound", False) else ""
        return f"{p.value:.4g}{bound}"  # type: ignore[attr-defined]

    lines += ["", f"The fit ({fit.result.iterations} iterations, {fit.result.runs} runs): working fill "
              f"{FULL_FILL_START * fitted['lambda_scale'].value:.3f} of full, drain "
              f"{value(fitted['drain_rate_per_s'])} per second (empty in "
              f"{1 / fitted['drain_rate_per_s'].value:.2f} s), delay {value(fitted['drain_delay_s'])} s, "
              f"threshold {value(fitted['limit_pct'])} %, loaded friction {value(fitted['sliding'])}; "
              f"{fit.result.independent_targets} independent targets for {len(fit.result.parameters)} "
              f"parameters."]
    return "\n".join(lines)


def write(path: Path, section: str) -> None:
    """Replace the section between the markers in ``path`` (which must hold them)."""
    atomic_write_text(path, replace_between(path.read_text(encoding="utf-8"), BEGIN, END, section))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--project", type=Path, default=example_project())
    parser.add_argument("--write", type=Path, metavar="DOC", help="write the section into this Markdown file")
    args = parser.parse_args()
    section = table(load_project(args.project))
    if args.write:
        write(args.write, section)
    print(section)


if __name__ == "__main__":
    main()
