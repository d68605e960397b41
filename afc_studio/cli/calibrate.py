"""``afc-studio calibrate``: fit a project's unknown parameters to its calibration's targets."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any

from afc_studio.cli.common import EXIT_FAILURE, EXIT_OK, UsageError, check_paths


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "calibrate",
        help="fit a project's unknown parameters to published or measured figures",
        description="Fit the parameters of one of the project's calibrations (default: its first) "
        "to its targets, by bounded least squares over engine runs. Progress per iteration on "
        "stderr. Exit 0 when the fit converged, 2 on bad input, 1 when it did not converge "
        "(the best point found is still written).",
    )
    parser.add_argument("project", type=Path, help="project file (.afc)")
    parser.add_argument("--calibration", metavar="NAME", help="calibration to run (default: the first)")
    parser.add_argument("-o", "--output", type=Path, metavar="CALIBRATED.afc",
                        help="write the project with the fitted values, the result and a note")
    parser.add_argument("--json", type=Path, metavar="REPORT.json",
                        help="write the report: each parameter and target with value and residual")
    parser.add_argument("--max-iterations", type=int, default=40, metavar="N",
                        help="stop after N iterations (default 40; the fit then counts as not converged)")
    parser.add_argument("--quiet", action="store_true", help="no progress lines")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from afc_studio.calibrate import CalibrationInputError, Iteration, calibrate_file, progress_line
    from afc_studio.calibrate.command import freedom_text
    from afc_studio.engine.simulation import SolverError
    from afc_studio.project import ProjectError

    if args.max_iterations < 1:
        raise UsageError(f"--max-iterations = {args.max_iterations}: must be at least 1")
    check_paths({"--output": args.output, "--json": args.json}, (args.project,))

    def progress(it: Iteration) -> None:
        if not args.quiet:
            print(progress_line(it), file=sys.stderr)

    try:
        fit = calibrate_file(args.project, args.calibration, args.output, args.json, progress,
                             max_iterations=args.max_iterations)
    except CalibrationInputError as exc:
        named = exc.field and exc.field not in str(exc)
        raise UsageError(f"{exc.field}: {exc}" if named else str(exc)) from None
    except ProjectError as exc:
        raise UsageError(str(exc)) from None
    except SolverError as exc:
        print(f"afc-studio: calibrate: {exc}", file=sys.stderr)
        return EXIT_FAILURE
    except OSError as exc:  # the output policy's message and code: 1 disk full, 2 bad path
        from afc_studio.outputs import write_error

        error = write_error("output", Path(exc.filename or args.output or args.json), exc)
        print(f"afc-studio: {error}", file=sys.stderr)
        return error.code
    r = fit.result
    if not args.quiet:
        print(f"{fit.name}: {r.status} after {r.iterations} iterations, {r.runs} runs, "
              f"{r.wall_time_s:.1f} s; cost {r.cost:.4g}", file=sys.stderr)
        for w in r.warnings:
            print(f"warning: {w}", file=sys.stderr)
    for p in r.parameters:
        if p.on_bound:
            wants = f"; the targets want {p.wanted:.4g}" if p.wanted is not None else ""
            print(f"{p.path} = {p.value:.6g} on its bound: a model mismatch, not a fitted value{wants}")
            continue
        error = f" ± {p.std_error:.3g}" if p.std_error is not None else ""
        print(f"{p.path} = {p.value:.6g}{error}")
    roles = {d.target: d for d in r.dependences}
    for t in r.targets:
        shown = f"{t.model:.6g} (target {t.target:g} ± {t.tolerance:g})" if t.model is not None else "series"
        role = f"; {roles[t.name].action}: {roles[t.name].reason}" if t.name in roles else ""
        print(f"{t.name} [{t.scenario}]: {shown}, residual {t.residual:+.4g}{role}")
    if r.degrees_of_freedom is not None:
        print(freedom_text(r))
    return EXIT_OK if fit.ok else EXIT_FAILURE
