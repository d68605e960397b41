"""``afc-studio report``: run scenarios of a project and write the design report, headless."""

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


def register(subparsers: Any) -> None:
    report = subparsers.add_parser(
        "report",
        help="run scenarios of a project and write the design report (PDF or HTML)",
        description="Run the named scenarios (all of the project's when none is named and no "
        "--run is given) and write the report; each --run FILE.h5 (a monitor recording or a stored "
        "run) is evaluated as a run of the project and reported after them. Exit 0 on success, 2 on "
        "bad input, 1 when a run failed (the report is still written and says so).",
    )
    report.add_argument("project", type=Path, help="project file (.afc)")
    report.add_argument("--scenario", action="append", metavar="NAME",
                        help="scenario to run and report; repeat for several (default: all)")
    report.add_argument("--run", action="append", type=Path, metavar="FILE.h5",
                        help="a result store to report as a run (a monitor recording, or a run "
                        "'afc-studio simulate --store' wrote); its drives and volumes must be the "
                        "project's; repeat for several")
    report.add_argument("--elements", type=int, help="number of control volumes n (even, 8–2000)")
    report.add_argument("-o", "--output", type=Path, required=True, metavar="FILE.pdf|FILE.html",
                        help="report file; the format follows the extension")
    report.add_argument("--language", choices=("en", "zh_CN"), default="en",
                        help="language of the report's text: en (English, the default) or zh_CN "
                        "(Simplified Chinese, with the CJK font that ships embedded)")
    report.add_argument("--quiet", action="store_true", help="no progress line")
    report.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from afc_studio.report import report_format, write_report

    try:
        report_format(args.output)
    except ValueError as exc:
        raise UsageError(f"--output: {exc}") from None
    check_paths({"--output": args.output}, (args.project, *(args.run or ())))
    project = load(args.project)
    stored = open_runs(args.run or [], project)
    names = args.scenario or ([] if stored else [s.name for s in project.scenarios])
    for name in names:
        try:
            project.scenario(name)
        except KeyError as exc:
            raise UsageError(f"--scenario: {exc.args[0]}") from None
    results, ok = {}, True
    for k, name in enumerate(names, start=1):
        sim, finished = run_with_progress(project, name, args.elements, args.quiet,
                                          f"[{k}/{len(names)}] {{name}}")
        results[name] = sim.result()
        ok = ok and finished
        if sim.status == "cancelled":  # Ctrl-C: report what was computed, run no more
            break
    results.update(stored)

    def progress(fraction: float, text: str) -> None:
        if not args.quiet:
            sys.stderr.write(f"\rwriting {args.output.name}: {100 * fraction:5.1f} %  {text:<40.40}")
            sys.stderr.flush()

    written = write_output("--output", args.output,
                           lambda: write_report(project, results, args.output, progress,
                                                        language=args.language))
    if not args.quiet and written == EXIT_OK:
        sys.stderr.write(f"\nreport written to {args.output}\n")
    return max(written, EXIT_OK if ok else EXIT_FAILURE)
