"""The example project against the paper's published results (section 5.1 of Nie et al. 2015).

``python -m afc_studio.calibrate.validation`` (``make validate``) runs the example's scenarios
and rewrites the generated table of ``docs/validation.md`` (between its markers); the test
suite checks the same figures against the same tolerances. The tolerances are the issue's
acceptance limits; the model's unknowns were fitted (the example's calibration), not these.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from afc_studio import paths
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import drive_names, summarize
from afc_studio.project.io import load_project
from afc_studio.project.model import Project

BEGIN, END = "<!-- validation:begin -->", "<!-- validation:end -->"
JAM_TIME_S = 100.0
JAM_SETTLE_S = 0.5  # the motor torque is read from this long after the jam on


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
        after = result.between(JAM_TIME_S + JAM_SETTLE_S, result.duration)
        return float(after[f"{drive}_motor_torque"].max()) / 1e3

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
    ]


# The paper's layout: one drive at each end.
FIGURES = figures(("head", "tail"))


@dataclass(frozen=True)
class Row:
    figure: Figure
    value: float

    @property
    def ok(self) -> bool:
        return abs(self.figure.error(self.value)) <= self.figure.limit() + 1e-12


def evaluate(project: Project) -> tuple[list[Row], dict[str, bool]]:
    """Every figure's model value, and the qualitative results (name → holds)."""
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
    rigid = runs["jam-without-couplers"][1]
    jammed = rigid.between(JAM_TIME_S, rigid.duration)
    checks["without couplers the jam pulls the motors below breakdown speed"] = all(
        float(jammed[f"{d}_motor_speed"].min()) < rigid.meta["breakdown_speed_rpm"][k]
        for k, d in enumerate(drive_names(rigid))
    )
    coupled = runs["jam-with-couplers"][1].between(JAM_TIME_S, rigid.duration)
    checks["with couplers the motors stay above breakdown speed under the jam"] = all(
        float(coupled[f"{d}_motor_speed"].min()) > coupled.meta["breakdown_speed_rpm"][k]
        for k, d in enumerate(drive_names(coupled))
    )
    return rows, checks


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
            error, accepted = f"{err:+.2f} {f.unit}", f"±{f.tolerance:g} {f.unit}"
        lines.append(
            f"| {f.name} | `{f.scenario}` | {f.published()} {f.unit} | {r.value:.4g} {f.unit} | "
            f"{error} | {accepted} | {'pass' if r.ok else 'FAIL'} |"
        )
    for name, holds in checks.items():
        lines.append(f"| {name} | | holds | {'holds' if holds else 'does not hold'} | | | "
                     f"{'pass' if holds else 'FAIL'} |")
    return "\n".join(lines)


def write(document: Path, table: str) -> None:
    """Replace the text between the markers of ``document`` with ``table``."""
    text = document.read_text(encoding="utf-8")
    start, end = text.index(BEGIN) + len(BEGIN), text.index(END)
    document.write_text(f"{text[:start]}\n{table}\n{text[end:]}", encoding="utf-8")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--project", default=str(paths.example_project()))
    parser.add_argument("--write", metavar="DOC", help="rewrite the table in this Markdown file")
    args = parser.parse_args(argv)
    rows, checks = evaluate(load_project(args.project))
    table = render(rows, checks)
    if args.write:
        write(Path(args.write), table)
    print(table)
    return 0 if all(r.ok for r in rows) and all(checks.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
