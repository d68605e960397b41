"""The example project against the paper's published results (section 5.1 of Nie et al. 2015).

``python -m afc_studio.calibrate.validation`` (``make validate``) runs the example's scenarios
and rewrites the two generated tables of ``docs/validation.md`` (between their markers): the
*fitted* figures (those the example's calibration was fitted to, against the paper's values and
the issue's acceptance limits) and the *predicted* jam tensions (figures the fit never saw, the
model's value and how it moves with the parameters the paper does not publish). The test suite
checks the same figures against the same tolerances and that both tables are current.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from afc_studio import paths
from afc_studio.atomic import atomic_write_text
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import drive_names, summarize
from afc_studio.project.io import load_project
from afc_studio.project.model import Project

BEGIN, END = "<!-- validation:begin -->", "<!-- validation:end -->"
PREDICTED_BEGIN, PREDICTED_END = "<!-- prediction:begin -->", "<!-- prediction:end -->"
JAM_TIME_S = 100.0
JAMMED_FROM_S = 120.0  # the jammed state: the fill control has settled (the run ends at 140 s)
SETTLED_S = 10.0  # the settled jam tensions: means over the run's last 10 s


@dataclass(frozen=True)
class Figure:
    """One published figure: (low, high) is a value (low = high) or a band."""

    name: str
    scenario: str
    low: float
    high: float
    unit: str
    tolerance: float  # absolute when ``relative`` is False, else a share of the value
    relative: bool
    model: Callable[[dict[str, Any], SimulationResult], float]

    def error(self, value: float) -> float:
        """Distance from the published value or band (0 inside it), in the figure's unit."""
        return value - self.high if value > self.high else min(value - self.low, 0.0)

    def limit(self) -> float:
        """Largest accepted |error|, in the figure's unit."""
        edge = max(abs(self.low), abs(self.high))
        return self.tolerance * edge if self.relative else self.tolerance

    def published(self) -> str:
        return f"{self.low:g}" if self.low == self.high else f"{self.low:g}–{self.high:g}"


def _steady(key: str, index: int | None = None) -> Callable[[dict[str, Any], SimulationResult], float]:
    def get(summary: dict[str, Any], _: SimulationResult) -> float:
        value = summary["steady"][key]
        return float(value if index is None else value[index])

    return get


def _jam_torque(drive: str) -> Callable[[dict[str, Any], SimulationResult], float]:
    def get(_: dict[str, Any], result: SimulationResult) -> float:
        # From the jam's onset, as the calibration's target reads it: the transient is the figure.
        after = result.between(JAM_TIME_S, result.duration)
        return float(after[f"{drive}_motor_torque"].max()) / 1e3

    return get


def _jammed_power(drive: str) -> Callable[[dict[str, Any], SimulationResult], float]:
    def get(_: dict[str, Any], result: SimulationResult) -> float:
        jammed = result.between(JAMMED_FROM_S, float(result.time[-1]))
        rated = float(result.meta["rated_power_kW"][drive_names(result).index(drive)])
        return 100.0 * float(jammed[f"{drive}_motor_power"].mean()) / rated

    return get


def figures(drives: tuple[str, ...]) -> list[Figure]:
    """The published figures, the per-motor ones for each of the ``drives`` (by name): the
    paper's figures hold for every motor of its equal drives."""
    return [
        *(Figure(f"F_10, pretension {p} kN", f"start-pretension-{p}", v, v, "kN", 3.0, False,
                 _steady("tension_kN", 9)) for p, v in ((0, 0.0), (190, 1.0), (200, 10.0))),
        Figure("steady chain speed", "start-pretension-190", 1.40, 1.40, "m/s", 0.05, True,
               _steady("chain_speed_m_s")),
        Figure("capacity", "start-pretension-190", 2326.0, 2326.0, "t/h", 0.05, True,
               _steady("capacity_t_h")),
        *(Figure(f"{d} motor power, share of rated", "start-pretension-190", 30.0, 35.0, "%", 0.03, True,
                 _steady("motor_power_pct_rated", k)) for k, d in enumerate(drives)),
        *(Figure(f"{d} motor torque under the jam, couplers", "jam-with-couplers", 8.2, 8.2, "kN·m", 0.05,
                 True, _jam_torque(d)) for d in drives),
        *(Figure(f"{d} motor power while jammed, couplers", "jam-with-couplers", 80.0, 85.0, "% of rated",
                 3.0, False, _jammed_power(d)) for d in drives),
    ]


# The paper's layout: one drive at each end.
FIGURES = figures(("head", "tail"))

# Fitted figures the model cannot reach with parameters on their own evidence, and why; each
# must really miss (tests/calibrate/test_validation.py) and docs/validation.md explains it.
MISMATCHES = {
    "steady chain speed": "the catalogued 5-pocket wheel runs the chain at 1.36 m/s without coupler "
                          "slip; the working fill that gives the jam's 8.2 kN·m slips 5–6 % at a third "
                          "of rated load",
    "capacity": "3.6 × bulk per metre × chain speed: the chain speed's mismatch",
}


@dataclass(frozen=True)
class Row:
    figure: Figure
    value: float

    @property
    def ok(self) -> bool:
        return abs(self.figure.error(self.value)) <= self.figure.limit() + 1e-12


def evaluate(project: Project) -> tuple[list[Row], dict[str, bool]]:
    """Every fitted figure's model value, and the qualitative results (name → holds)."""
    runs: dict[str, tuple[dict[str, Any], SimulationResult]] = {}
    published = figures(project.drive_names)
    for name in dict.fromkeys([f.scenario for f in published] + ["jam-without-couplers"]):
        result = simulate(project, name)
        runs[name] = (summarize(result).to_json(), result)
    rows = [Row(f, f.model(*runs[f.scenario])) for f in published]
    checks = {}
    for p in (190, 200):
        t = runs[f"start-pretension-{p}"][0]["steady"]["tension_kN"]
        checks[f"F_1 > F_11 > F_20 > F_10 at {p} kN"] = t[0] > t[10] > t[19] > t[9]
    return rows, checks | _jam_checks(runs["jam-with-couplers"][1], runs["jam-without-couplers"][1])


def _breakdown_times(result: SimulationResult) -> list[float]:
    """When each motor first runs below its breakdown speed after the jam, s (inf: never)."""
    jammed = result.between(JAM_TIME_S, float(result.time[-1]))
    times = []
    for k, d in enumerate(drive_names(result)):
        below = jammed[f"{d}_motor_speed"] < result.meta["breakdown_speed_rpm"][k]
        times.append(float(jammed.time[below.argmax()]) if below.any() else float("inf"))
    return times


def _jam_checks(coupled: SimulationResult, rigid: SimulationResult) -> dict[str, bool]:
    """The paper's qualitative jam results: stable with couplers; without, every motor is
    driven past breakdown, the head motor first."""
    rigid_times, coupled_times = _breakdown_times(rigid), _breakdown_times(coupled)
    names = drive_names(rigid)
    head = [t for t, d in zip(rigid_times, names, strict=True) if d.startswith("head")]
    tail = [t for t, d in zip(rigid_times, names, strict=True) if d.startswith("tail")]
    return {
        "without couplers the jam pulls the motors below breakdown speed":
            all(t < float("inf") for t in rigid_times),
        "without couplers the head motor passes breakdown first":
            bool(head) and (not tail or min(head) < min(tail)),
        "with couplers the motors stay above breakdown speed under the jam":
            all(t == float("inf") for t in coupled_times),
    }


def render(rows: list[Row], checks: dict[str, bool]) -> str:
    """The generated Markdown table: errors in the figure's unit, or relative for ±x % limits."""
    lines = [
        "| figure | scenario | paper | model | error | accepted | |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        f = r.figure
        err = f.error(r.value)
        if f.relative:
            edge = max(abs(f.low), abs(f.high))
            error, accepted = f"{100 * err / edge:+.1f} %", f"±{100 * f.tolerance:g} %"
        else:
            unit = "points" if f.unit.startswith("%") else f.unit  # a share's absolute limit
            error, accepted = f"{err:+.2f} {unit}", f"±{f.tolerance:g} {unit}"
        verdict = "pass" if r.ok else ("FAIL: mismatch, see below" if f.name in MISMATCHES else "FAIL")
        lines.append(
            f"| {f.name} | `{f.scenario}` | {f.published()} {f.unit} | {r.value:.4g} {f.unit} | "
            f"{error} | {accepted} | {verdict} |"
        )
    for name, holds in checks.items():
        lines.append(f"| {name} | | holds | {'holds' if holds else 'does not hold'} | | | "
                     f"{'pass' if holds else 'FAIL'} |")
    return "\n".join(lines)


@dataclass(frozen=True)
class JamTensions:
    """The chain's tensions after a jam, kN: each run's maximum over the jam, its settled
    maximum (the run's last SETTLED_S), and the jam's peak over the steady maximum before it."""

    upper_max: float
    return_max: float
    ratio: float
    upper_settled: float
    return_settled: float


def jam_tensions(result: SimulationResult) -> JamTensions:
    """The tensions of a jam run (springs 0 … n/2 − 1 on the upper run, the rest the return)."""
    half = result.elements // 2
    end = float(result.time[-1])
    steady = result.between(JAM_TIME_S - 10.0, JAM_TIME_S)["tension"].mean(axis=0).max()
    jam = result.between(JAM_TIME_S, end)["tension"]
    settled = result.between(end - SETTLED_S, end)["tension"].mean(axis=0)
    upper, lower = float(jam[:, :half].max()), float(jam[:, half:].max())
    return JamTensions(upper, lower, max(upper, lower) / float(steady),
                       float(settled[:half].max()), float(settled[half:].max()))


# The unpublished parameters the predicted tensions are checked against: (label, change).
Variant = tuple[str, Callable[[Project], None]]


def _scale_chain(field: str, factor: float) -> Callable[[Project], None]:
    def change(project: Project) -> None:
        setattr(project.chain, field, getattr(project.chain, field) * factor)

    return change


def _shift_limit(points: float) -> Callable[[Project], None]:
    def change(project: Project) -> None:
        for drive in project.drives:
            if drive.coupler.control is not None:
                control = drive.coupler.control
                control.limit_pct = control.limit_pct + points

    return change


def _elements(n: int) -> Callable[[Project], None]:
    def change(project: Project) -> None:
        project.discretisation.elements = n

    return change


VARIANTS: list[Variant] = [
    ("the example", lambda project: None),
    ("stiffness ×0.5", _scale_chain("axial_stiffness_MN", 0.5)),
    ("stiffness ×2", _scale_chain("axial_stiffness_MN", 2.0)),
    ("damping ×0.5", _scale_chain("damping_ratio", 0.5)),
    ("damping ×2", _scale_chain("damping_ratio", 2.0)),
    ("n = 40", _elements(40)),
    ("threshold −10 points", _shift_limit(-10.0)),
    ("threshold +10 points", _shift_limit(10.0)),
]


def predict(project: Project) -> dict[str, dict[str, JamTensions | None]]:
    """Each variant's jam tensions with and without couplers (None: the variant does not
    change that run, as a fill-control threshold for the rigid drive)."""
    out: dict[str, dict[str, JamTensions | None]] = {}
    for label, change in VARIANTS:
        varied = project.model_copy(deep=True)
        change(varied)
        rigid_same = label.startswith("threshold")  # the rigid drive has no fill control
        rigid = None if rigid_same else jam_tensions(simulate(varied, "jam-without-couplers"))
        out[label] = {"jam-with-couplers": jam_tensions(simulate(varied, "jam-with-couplers")),
                      "jam-without-couplers": rigid}
    return out


PREDICTED_ROWS = [
    ("upper run, maximum after the jam", "upper_max", "kN"),
    ("return run, maximum after the jam", "return_max", "kN"),
    ("jam peak / steady maximum", "ratio", ""),
    ("upper run, settled maximum", "upper_settled", "kN"),
    ("return run, settled maximum", "return_settled", "kN"),
]


def render_predicted(predicted: dict[str, dict[str, JamTensions | None]]) -> str:
    """The predicted table: a row per figure and scenario, the example's value, then each
    variant's."""
    labels = list(predicted)
    lines = ["| figure | scenario | " + " | ".join(labels) + " |",
             "|---|---|" + "---|" * len(labels)]
    for scenario in ("jam-with-couplers", "jam-without-couplers"):
        for name, key, unit in PREDICTED_ROWS:
            cells = []
            for label in labels:
                value = predicted[label][scenario]
                number = 0.0 if value is None else float(getattr(value, key))
                shown = f"{number:.2f}" if not unit else f"{number:.0f} {unit}"
                cells.append("—" if value is None else shown)
            lines.append(f"| {name} | `{scenario}` | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def replace_between(text: str, begin: str, end: str, table: str) -> str:
    """``text`` with what stands between its markers ``begin`` and ``end`` replaced by ``table``."""
    start, stop = text.index(begin) + len(begin), text.index(end)
    return f"{text[:start]}\n{table}\n{text[stop:]}"


def write(document: Path, table: str, predicted: str | None = None) -> None:
    """Replace the text between the markers of ``document`` with ``table`` (and the predicted
    table between its own markers, when given)."""
    text = replace_between(document.read_text(encoding="utf-8"), BEGIN, END, table)
    if predicted is not None:
        text = replace_between(text, PREDICTED_BEGIN, PREDICTED_END, predicted)
    atomic_write_text(document, text)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--project", default=str(paths.example_project()))
    parser.add_argument("--write", metavar="DOC", help="rewrite the tables in this Markdown file")
    args = parser.parse_args(argv)
    project = load_project(args.project)
    rows, checks = evaluate(project)
    table, predicted = render(rows, checks), render_predicted(predict(project))
    if args.write:
        write(Path(args.write), table, predicted)
    print(table, predicted, sep="\n\n")
    # A stated mismatch is reported, not hidden: it does not fail the command, any other miss does.
    return 0 if all(r.ok or r.figure.name in MISMATCHES for r in rows) and all(checks.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
