"""``afc-studio export``: run a scenario and write its data or one of its figures, headless."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from afc_studio.cli.common import (
    EXIT_FAILURE,
    EXIT_OK,
    UsageError,
    check_paths,
    load,
    open_runs,
    run_with_progress,
    write_output,
)

IMAGE_HELP = "one of the report's figures as an image (.png at 200 dpi, .svg vector)"


def register(subparsers: Any) -> None:
    export = subparsers.add_parser(
        "export",
        help="run a scenario (or open a stored run) and export its time series (CSV, MAT), summary "
        "(JSON), both (XLSX) or a figure",
        description="Run one scenario, or with --run evaluate a result store (a monitor recording "
        "or a stored run) as stage 3 does, and write FILE in the format of its extension: .csv time "
        "series (names and units in the header), .mat MATLAB variables with a units struct, "
        f".json summary and evaluation, .xlsx Excel workbook (summary, checks and the time series, "
        f"a sheet per group, units in the heads), or {IMAGE_HELP}. Exit 0 on success, 2 on bad input, "
        "1 on a solver failure (what was computed is still written).",
    )
    export.add_argument("project", type=Path, help="project file (.afc)")
    export.add_argument("--scenario", help="scenario name (default: the project's first)")
    export.add_argument("--run", type=Path, metavar="FILE.h5",
                        help="export this result store (a monitor recording, or a run 'afc-studio "
                        "simulate --store' wrote) evaluated with the project instead of running a "
                        "scenario; its drives and volumes must be the project's")
    export.add_argument("--elements", type=int, help="number of control volumes n (even, 8–2000)")
    export.add_argument("-o", "--output", type=Path, required=True,
                        metavar="FILE.csv|FILE.mat|FILE.json|FILE.xlsx|FILE.png|FILE.svg", help="output file")
    export.add_argument("--figure", default="motors",
                        help="for .png/.svg: motors, couplers, tensions or envelope (default: motors)")
    export.add_argument("--quiet", action="store_true", help="no progress line")
    export.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from afc_studio.report.exports import DATA_FORMATS, ExportError, export_result
    from afc_studio.report.figures import IMAGE_FORMATS, RESULT_FIGURES, result_figure, save_figure

    suffix = args.output.suffix.lower()
    if suffix not in DATA_FORMATS and suffix not in IMAGE_FORMATS:
        raise UsageError(
            f"--output {args.output}: unknown extension {suffix or '(none)'!r}; use "
            + ", ".join(f"{k} ({v})" for k, v in DATA_FORMATS.items())
            + f", or .png/.svg ({IMAGE_HELP})")
    if suffix in IMAGE_FORMATS and args.figure not in RESULT_FIGURES:
        raise UsageError(f"--figure = {args.figure!r}: use one of {', '.join(RESULT_FIGURES)}")
    if args.run is not None and (args.scenario or args.elements):
        raise UsageError("--run: a stored run is exported as it was stored; --scenario and "
                         "--elements are for a run of a scenario")
    check_paths({"--output": args.output}, (args.project, *([args.run] if args.run else [])))
    project = load(args.project)
    if args.run is not None:
        result, ok = next(iter(open_runs([args.run], project).values())), True
    else:
        sim, ok = run_with_progress(project, args.scenario, args.elements, args.quiet)
        result = sim.result()

    def write() -> None:
        if suffix in IMAGE_FORMATS:
            save_figure(result_figure(result, args.figure, project), args.output)
        else:
            export_result(result, args.output, project)

    try:
        written = write_output("--output", args.output, write)
    except (ExportError, ValueError) as exc:
        print(f"afc-studio: {exc}", file=sys.stderr)
        return EXIT_FAILURE
    return max(written, EXIT_OK if ok else EXIT_FAILURE)
