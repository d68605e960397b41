"""``afc-studio study``: run one of a project's design studies on a local pool or a Dask cluster."""

from __future__ import annotations

import argparse
import contextlib
import signal
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from afc_studio.cli.common import (
    EXIT_FAILURE,
    EXIT_OK,
    ProgressBar,
    UsageError,
    check_paths,
    load,
    write_output,
)


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "study",
        help="run a design study (parameter sweep, sample, optimisation) of a project",
        description="Run the cases of one of the project's studies, on a local process pool "
        "(default, one worker per core) or on a running Dask cluster, and write the table of "
        "cases × figures, the summary and a plot. Finished cases are cached (beside the "
        "results, else in the user data folder), so a rerun resumes. Exit 0 when every case "
        "computed, 2 on bad input, 1 when a case failed or the study was interrupted (what "
        "was computed is still written).",
    )
    parser.add_argument("project", type=Path, help="project file (.afc)")
    parser.add_argument("study", help="name of the study in the project")
    parser.add_argument("--elements", type=int, help="number of control volumes n (even, 8–2000)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, metavar="N", help="local worker processes (default: cores)")
    where.add_argument("--scheduler", metavar="ADDR",
                       help="Dask scheduler address (tcp://HOST:8786) or scheduler file (.json)")
    parser.add_argument("-o", "--output", type=Path, metavar="RESULTS.parquet|.csv|.xlsx",
                        help="write the table of cases × figures")
    parser.add_argument("--summary", type=Path, metavar="FILE.json",
                        help="write the summary: best case, constraint violations, sensitivity")
    parser.add_argument("--plot", type=Path, metavar="FILE.png", help="write the plot of the figures")
    parser.add_argument("--cache", type=Path, metavar="DIR",
                        help="cache folder (default: RESULTS.cache beside -o, else the user data folder)")
    parser.add_argument("--no-cache", action="store_true", help="compute every case again")
    parser.add_argument("--quiet", action="store_true", help="no progress bar")
    parser.set_defaults(handler=run)


class CasesBar(ProgressBar):
    """The progress bar with cases done, failures and the time left."""

    def cases(self, progress: Any, force: bool = False) -> None:
        now = time.monotonic()
        if not self.enabled or (not force and now - self._last < 0.1):
            return
        self._last = now
        fraction = progress.done / progress.total if progress.total else 1.0
        filled = int(30 * fraction)
        left = "" if progress.remaining_s is None else f", {progress.remaining_s:.0f} s left"
        sys.stderr.write(
            f"\r{self.label} [{'#' * filled}{'.' * (30 - filled)}] {progress.done}/{progress.total} "
            f"cases, {progress.failed} failed{left}   "
        )
        sys.stderr.flush()


PLOT_SUFFIXES = (".png", ".pdf", ".svg", ".jpg", ".jpeg")


def _check_args(args: argparse.Namespace) -> None:
    from afc_studio.study.executor import ExecutorInputError, max_workers, resolve_scheduler

    most = max_workers()
    if args.workers is not None and not 1 <= args.workers <= most:
        raise UsageError(f"--workers = {args.workers}: must be from 1 to {most} (the cores of this "
                         "machine: one case fills a core); for more, use a Dask cluster (--scheduler)")
    if args.scheduler is not None:
        try:
            resolve_scheduler(args.scheduler)
        except ExecutorInputError as exc:
            raise UsageError(str(exc)) from None
    if args.output is not None and args.output.suffix.lower() not in (".parquet", ".csv", ".xlsx"):
        raise UsageError(f"--output {args.output}: the results table is .parquet, .csv or .xlsx")
    if args.plot is not None and args.plot.suffix.lower() not in PLOT_SUFFIXES:
        raise UsageError(f"--plot {args.plot}: the plot is an image: {', '.join(PLOT_SUFFIXES)}")
    check_paths({"--output": args.output, "--summary": args.summary, "--plot": args.plot}, (args.project,))
    cache = _cache_dir(args)
    if cache is not None and cache.exists() and not cache.is_dir():
        raise UsageError(f"--cache {cache}: is a file, not a folder; give a folder (made when "
                         "needed) or --no-cache")


def _cache_dir(args: argparse.Namespace) -> Path | None:
    from afc_studio.study import default_cache_dir

    if args.no_cache:
        return None
    if args.cache is not None:
        return Path(args.cache)
    return args.output.with_name(args.output.name + ".cache") if args.output else default_cache_dir()


# s a named Dask scheduler has to answer before the study is refused
SCHEDULER_TIMEOUT_S = 10.0


def _executor(args: argparse.Namespace) -> Any:
    from afc_studio.study import make_executor
    from afc_studio.study.executor import ExecutorInputError

    try:
        return make_executor(args.workers, args.scheduler, timeout_s=SCHEDULER_TIMEOUT_S)
    except ExecutorInputError as exc:
        raise UsageError(str(exc)) from None
    except (OSError, TimeoutError, ValueError) as exc:  # dask's own refusals of an address too
        raise UsageError(f"--scheduler {args.scheduler}: cannot reach the Dask scheduler "
                         f"({type(exc).__name__}: {exc})") from None


def run(args: argparse.Namespace) -> int:
    from afc_studio.study import StudyInputError, StudyRun
    from afc_studio.study.budget import CONFIRM_COMPUTE_S
    from afc_studio.study.results import write_table  # noqa: F401 - loaded now, not after a Ctrl-C

    _check_args(args)
    project = load(args.project)
    try:
        study = StudyRun(project, args.study, elements=args.elements, cache_dir=_cache_dir(args))
    except StudyInputError as exc:
        named = exc.field and exc.field not in str(exc)
        raise UsageError(f"{exc.field}: {exc}" if named else str(exc)) from None
    if not args.quiet and study.estimate.compute_s > CONFIRM_COMPUTE_S:
        print(f"afc-studio: study: a long study: {study.estimate.describe()}", file=sys.stderr)
    bar = CasesBar(study.study.name, not args.quiet)
    interrupted = False
    with _executor(args) as executor, _terminate_as_interrupt():
        study.executor = executor
        try:
            for _ in study.run():
                bar.cases(study.progress)
        except KeyboardInterrupt:
            study.cancel()
            interrupted = True
    bar.cases(study.progress, force=True)
    bar.close()
    for warning in study.warnings:
        print(f"afc-studio: study: {warning}", file=sys.stderr)
    written = _write_outputs(args, study)
    return max(_report(study, study.ordered_results(), interrupted, args.quiet), written)


def _write_outputs(args: argparse.Namespace, study: Any) -> int:
    """Each output on its own (a full disk or a failing plot keeps the others): the worst
    exit code of the writes, 0 when all were written."""
    from afc_studio.study.results import save_plot, table, table_heads, write_summary, write_table

    codes = [EXIT_OK]
    if args.output:
        codes.append(write_output("--output", args.output, lambda: write_table(
            table(study.study, study.ordered_results()), args.output, table_heads(study.study))))
    if args.summary:
        codes.append(write_output("--summary", args.summary, lambda: write_summary(study, args.summary)))
    if args.plot:
        codes.append(write_output("--plot", args.plot, lambda: save_plot(study, args.plot)))
    return max(codes)


@contextlib.contextmanager
def _terminate_as_interrupt() -> Iterator[None]:
    """SIGTERM (a killed job, a stopped container) stops the study as Ctrl-C does: the
    workers end and what was computed is written."""
    def interrupt(_signum: int, _frame: Any) -> None:
        raise KeyboardInterrupt

    try:
        previous = signal.signal(signal.SIGTERM, interrupt)
    except ValueError:  # not the main thread (an in-process caller): leave it as it is
        yield
        return
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def _report(study: Any, results: list[Any], interrupted: bool, quiet: bool) -> int:
    bad = [r for r in results if r.status != "ok"]
    for r in bad[:10]:
        print(f"afc-studio: study: case {r.index}: {r.status}: {r.message or 'not run'}", file=sys.stderr)
    if len(bad) > 10:
        print(f"afc-studio: study: … and {len(bad) - 10} more cases not computed", file=sys.stderr)
    if interrupted:
        print("afc-studio: study: interrupted; rerun to resume from the cache", file=sys.stderr)
    p = study.progress
    if not quiet:
        print(f"{study.study.name}: {p.done} of {p.total} cases ({p.cached} cached, {p.failed} failed) "
              f"in {p.elapsed_s:.1f} s", file=sys.stderr)
    report = study.optimisation
    if report is not None:
        best = report.get("best") or {}
        shown = ", ".join(f"{k} = {v:.6g}" for k, v in best.items())
        print(f"optimisation ({report.get('method')}): {report.get('message', '')}; best: {shown or 'none'}")
    return EXIT_OK if not bad and not interrupted else EXIT_FAILURE
