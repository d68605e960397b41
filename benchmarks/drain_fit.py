"""The alternative the chain speed's mismatch points to, tried: a fuller coupling that drains fast.

docs/validation.md finds the example's chain speed 8 % below the paper's: the working fill that
gives the jam's 8.2 kN·m transient slips 5–6 % at the start-up's third of rated load. A fuller
coupling slips less, and its jam torque must then be cut by the fill control draining fast. The
fill control's drain rate and delay are not published, so this refits the example's calibration
with them as two more unknowns, the working fill free up to a full coupling, and compares the
fitted figures with the example's (the figures as ``make validate`` reads them). A third
column takes the other catalogued wheel for the chain, the 6-pocket 42x152-T6, at the working
fill whose slip gives the paper's 1.40 m/s. It writes its table into its own section of
docs/validation.md between the markers below; the rest of the file is left as it is.

    python benchmarks/drain_fit.py [--write docs/validation.md]
"""

from __future__ import annotations

import argparse
from pathlib import Path

from scipy.optimize import brentq

from afc_studio.atomic import atomic_write_text
from afc_studio.calibrate import calibrate
from afc_studio.calibrate.validation import evaluate, replace_between
from afc_studio.catalog.repository import open_catalog
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.paths import example_project
from afc_studio.project import Project, load_project
from afc_studio.project.consistency import follow_geometry

BEGIN, END = "<!-- drain-fit:begin -->", "<!-- drain-fit:end -->"
FULL_FILL_START = 0.63  # of full: where the search starts, the speed's −4 % (a scan of the fill)
DRAIN = {"path": "drives[*].coupler.control.drain_rate_per_s", "lower": 0.1, "upper": 5.0,
         "reason": "Drain rate of the fill control, share of the working fill per second: not published; "
                   "from a slow drain (10 s to empty) to a quick-emptying valve (0.2 s)"}
WHEEL = "42x152-T6"
SPEED_M_S = 1.40  # the paper's steady chain speed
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
        # The example's curve is its working fill × the catalog's full one.
        coupler["torque_coefficient"] = [x * FULL_FILL_START for x in _full_curve(coupler["name"])]
        coupler["control"].update(drain_rate_per_s=2.0, drain_delay_s=0.1)
    fill.update(lower=0.19 / FULL_FILL_START, upper=1.0 / FULL_FILL_START)
    fill["plausible"] = [fill["lower"], fill["upper"]]
    for extra in (DRAIN, DELAY):
        calibration["parameters"].append({**extra, "plausible": [extra["lower"], extra["upper"]]})
    calibration["last_result"] = None
    return Project.model_validate(data)


def _scaled(project: Project, factor: float, wheel: dict[str, object]) -> Project:
    """``project`` on ``wheel`` (a sprocket's fields), its couplers' curve × ``factor``."""
    data = project.model_dump(mode="json")
    for drive in data["drives"]:
        drive["sprocket"].update(wheel)
        coupler = drive["coupler"]
        coupler["torque_coefficient"] = [x * factor for x in coupler["torque_coefficient"]]
    return Project.model_validate(follow_geometry(data, "chain_loop_length_m"))


def other_wheel(project: Project) -> Project:
    """The example on the catalog's 6-pocket 42x152 twin wheel, its couplers' working fill (a
    factor on its curve, from a fifth to three times the example's) the one whose running slip
    gives :data:`SPEED_M_S` in the start-up at 190 kN."""
    with open_catalog() as catalog:
        record = catalog.get("sprockets", WHEEL)
    wheel = {"name": WHEEL, "teeth": record.teeth, "pitch_radius_m": record.pitch_radius_m,
             "inertia_kgm2": record.inertia_kgm2}

    def miss(factor: float) -> float:
        run = simulate(_scaled(project, factor, wheel), "start-pretension-190")
        return float(summarize(run).steady.chain_speed_m_s) - SPEED_M_S

    return _scaled(project, brentq(miss, 0.2, 3.0, xtol=1e-4), wheel)


def _full_curve(coupler: str) -> list[float]:
    """The catalog's λ(i) of ``coupler`` at full fill."""
    with open_catalog() as catalog:
        return list(catalog.get("couplers", coupler).full_fill_curve().torque_coefficient)


def _working_fill(project: Project) -> float:
    """The couplers' working fill, share of full: their λ(0) over the catalog's full curve's."""
    coupler = project.drives[0].coupler
    return coupler.torque_coefficient[0] / _full_curve(coupler.name)[0]


def table(project: Project) -> str:
    """The section's Markdown: the example's fitted figures against the drain-fitted variant's
    and the other wheel's."""
    fit = calibrate(variant(project))
    fitted = {p.path.split(".")[-1]: p for p in fit.result.parameters}
    fitted["sliding"] = next(p for p in fit.result.parameters if p.path == "friction.loaded.sliding")
    wheel = other_wheel(project)
    columns = [("the example", project), ("working fill, drain rate and delay fitted", fit.project),
               (f"the {WHEEL} wheel, working fill for {SPEED_M_S:.2f} m/s", wheel)]
    evaluated = [(name, evaluate(p)[0]) for name, p in columns]
    lines = ["| figure | accepted | " + " | ".join(name for name, _ in evaluated) + " |",
             "|---|---|" + "---|" * len(evaluated)]
    for k, row in enumerate(evaluated[0][1]):
        f = row.figure
        cells = []
        for _, rows in evaluated:
            r = rows[k]
            cells.append(f"{r.value:.4g} {f.unit} ({'pass' if r.ok else 'FAIL'})")
        limit = f"±{100 * f.tolerance:g} %" if f.relative else f"±{f.tolerance:g} {f.unit}"
        lines.append(f"| {f.name} | {limit} | " + " | ".join(cells) + " |")
    def value(p: object) -> str:
        bound = " (on its bound)" if getattr(p, "on_bound", False) else ""
        return f"{p.value:.4g}{bound}"  # type: ignore[attr-defined]

    lines += ["", f"The fit ({fit.result.iterations} iterations, {fit.result.runs} runs): working fill "
              f"{_working_fill(fit.project):.3f} of full, drain "
              f"{value(fitted['drain_rate_per_s'])} per second (empty in "
              f"{1 / fitted['drain_rate_per_s'].value:.2f} s), delay {value(fitted['drain_delay_s'])} s, "
              f"threshold {value(fitted['limit_pct'])} %, loaded friction {value(fitted['sliding'])}; "
              f"{fit.result.independent_targets} independent targets for {len(fit.result.parameters)} "
              f"parameters. The {WHEEL} wheel ({wheel.drives[0].sprocket.pitch_radius_m:g} m) reaches "
              f"{SPEED_M_S:.2f} m/s at a working fill of {_working_fill(wheel):.3f} of full (the example "
              f"{_working_fill(project):.3f}), the rest of the example unchanged."]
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
