"""``afc-studio simulate``: run one scenario of a project headless."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from afc_studio.cli.common import (
    EXIT_FAILURE,
    EXIT_OK,
    check_paths,
    load,
    run_with_progress,
    write_output,
)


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
    parser.add_argument("--store", type=Path, metavar="FILE.h5",
                        help="stream the results to this result store (HDF5) as they are computed, "
                        "so a long run's memory stays bounded; the summary is computed online")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from afc_studio.atomic import atomic_write_text
    from afc_studio.report.exports import summary_document, write_csv

    outputs = {"--summary": args.summary, "--timeseries": args.timeseries, "--store": args.store}
    check_paths(outputs, (args.project,))
    project = load(args.project)
    online: list[Any] = []  # the summary, computed while the run streams (store or no history)
    last: list[Any] = []  # the last chunk: what the summary stands on if the store fails
    # Nobody asked for the time series: the run keeps none, its summary is computed online.
    history = args.timeseries is not None

    def feed(running: Any, chunk: Any) -> None:
        if not online:
            from afc_studio.evaluate.online import OnlineSummary

            online.append(OnlineSummary(running.meta))
        online[0].add(chunk)
        last[:] = [chunk]

    sim, ok = run_with_progress(project, args.scenario, args.elements, args.quiet,
                                store=args.store, on_chunk=feed if args.store or not history else None,
                                history=history)
    code = EXIT_OK if ok else EXIT_FAILURE
    result = sim.result()
    if sim.store_error is not None:  # a full disk: the other outputs from what was computed
        print(f"afc-studio: {sim.scenario.name}: --store {args.store}: {sim.message}; an earlier "
              "store of that name is left as it was", file=sys.stderr)
        code = EXIT_FAILURE
    if len(result) == 0 and not last:
        if args.summary or args.timeseries:
            print(f"afc-studio: {sim.scenario.name}: no sample was computed "
                  f"({sim.message or sim.status}); nothing written", file=sys.stderr)
        return EXIT_FAILURE
    computed = None
    if online:  # the load spectrum is not in the summary: no history needed for it
        stored = args.store and len(result)
        history_kN = (lambda j: result.element_blocks("tension", j + 1)) if stored else None
        computed = online[0].summary(sim.meta if len(result) == 0 else result.meta, history_kN)[0]
    if len(result) == 0:  # the store failed: the summary's own figures, from the last chunk's meta
        last[0].meta = sim.meta
        result = last[0]
    summary = summary_document(result, summary=computed)
    if code != EXIT_OK:
        summary["failure"] = sim.message
    # Each output on its own: the summary is kept when the time series fails, and the reverse.
    written = [EXIT_OK]
    if args.summary:
        text = json.dumps(summary, indent=2, allow_nan=False) + "\n"
        written.append(write_output("--summary", args.summary,
                                    lambda: atomic_write_text(args.summary, text)))
    if args.timeseries and sim.store_error is not None:
        print(f"afc-studio: --timeseries {args.timeseries}: not written: the series were in the "
              "store that could not be written", file=sys.stderr)
    elif args.timeseries:
        written.append(write_output("--timeseries", args.timeseries,
                                    lambda: write_csv(result, args.timeseries)))
    if not args.quiet and code == EXIT_OK:
        print(f"{sim.scenario.name}: {sim.simulated_time:g} s simulated in "
              f"{sim.solve_wall_time_s:.3f} s; {_steady_line(summary['steady'])}", file=sys.stderr)
    return max(code, *written)


def _steady_line(steady: dict[str, Any]) -> str:
    """The steady state in one line, or why there is none (a jam or trip at the start)."""
    speed, capacity, power, window = (steady.get(k) for k in (
        "chain_speed_m_s", "capacity_t_h", "motor_power_pct_rated", "window_s"))
    if not window or window[1] <= window[0] or None in (speed, capacity, *(power or [None])):
        return (f"no steady state: the steady window is {window} s (a jam or trip at the start "
                "leaves none before it)")
    motors = " / ".join(f"{p:.1f} %" for p in power)
    return (f"steady chain speed {speed:.3f} m/s, capacity {capacity:.0f} t/h, "
            f"{'motor' if len(power) == 1 else 'motors'} {motors} of rated")
