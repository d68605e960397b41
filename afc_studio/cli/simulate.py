"""``afc-studio simulate``: run one scenario of a project headless."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from afc_studio.cli.common import EXIT_FAILURE, EXIT_OK, load, run_with_progress


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "simulate",
        help="run a scenario of a project and write its summary and time series",
        description="Run one scenario. Exit 0 on success, 2 on bad input, 1 on a solver "
        "failure (what was computed is still written).",
    )
    parser.add_argument("project", type=Path, help="project file (.afc)")
    parser.add_argument("--scenario", help="scenario name (default: the project's first)")
    parser.add_argument("--elements", type=int, help="number of control volumes n (even, 8–2000)")
    parser.add_argument("--summary", type=Path, metavar="FILE.json", help="write the summary JSON")
    parser.add_argument("--timeseries", type=Path, metavar="FILE.csv", help="write the time series")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from afc_studio.atomic import atomic_write_text
    from afc_studio.report.exports import summary_document, write_csv

    project = load(args.project)
    sim, ok = run_with_progress(project, args.scenario, args.elements, args.quiet)
    code = EXIT_OK if ok else EXIT_FAILURE
    result = sim.result()
    if len(result) == 0:
        return code
    summary = summary_document(result)
    if code != EXIT_OK:
        summary["failure"] = sim.message
    if args.summary:
        atomic_write_text(args.summary, json.dumps(summary, indent=2, allow_nan=False) + "\n")
    if args.timeseries:
        write_csv(result, args.timeseries)
    if not args.quiet and code == EXIT_OK:
        steady = summary["steady"]
        print(
            f"{sim.scenario.name}: {result.duration:g} s simulated in "
            f"{sim.solve_wall_time_s:.3f} s; steady chain speed "
            f"{steady['chain_speed_m_s']:.3f} m/s, capacity {steady['capacity_t_h']:.0f} t/h, "
            f"motors {steady['motor_power_pct_rated'][0]:.1f} % / "
            f"{steady['motor_power_pct_rated'][1]:.1f} % of rated",
            file=sys.stderr,
        )
    return code
