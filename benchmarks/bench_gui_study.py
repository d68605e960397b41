"""The example's 33-case pretension sweep (31 grid cases and the optimisation's 2) on 2 local
workers: the command line against the GUI's Studies page, cold (a new cache, a new pool) and
cached (the rerun, every case from the cache).

    QT_QPA_PLATFORM=offscreen python benchmarks/bench_gui_study.py [--rounds 3]

Each measurement runs in a fresh process, alternating CLI and GUI, so both meet the same load:

- CLI: ``afc_studio.cli.main(["study", …, "--workers", "2", …])`` timed inside its process,
  once its modules are imported (the interpreter's start-up is printed apart); the cached
  rerun is a second process on the same cache, as a rerun at the prompt is.
- GUI: the Studies page offscreen, from Run study to ``study_ended``; the cached rerun is a
  second press of Run study on the same page.

Target: the GUI within 1 s of the CLI (medians). The rows in the table and the progress bar's
count at the end are printed too. Measure on a quiet machine: the load average is printed.
The process pool's workers import this file as their main module, so it imports nothing
heavy (Qt) at its top.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGET_S = 1.0
STUDY = "pretension-sweep"
WORKERS = 2
MARK = "BENCH "


def cli(cache: Path) -> dict[str, float]:
    """One run of the command line (a child process's part)."""
    # What the command imports first: its start-up, not timed.
    import afc_studio.study
    import afc_studio.study.results  # noqa: F401
    from afc_studio import cli as command
    from afc_studio import paths

    output = cache.parent / f"cli-{time.monotonic_ns()}.parquet"
    started = time.perf_counter()
    code = command.main(["study", str(paths.example_project()), STUDY, "--workers", str(WORKERS),
                         "-o", str(output), "--cache", str(cache), "--quiet"])
    wall = time.perf_counter() - started
    if code != 0:
        raise SystemExit(f"afc-studio study exited {code}")
    return {"wall_s": wall}


def gui(cache: Path) -> dict[str, float]:
    """The Studies page's run and rerun (a child process's part)."""
    from PySide6.QtCore import QEventLoop

    from afc_studio import paths
    from afc_studio.project import load_project
    from afc_studio.qt.app import create_application
    from afc_studio.qt.session import Session
    from afc_studio.qt.study_page import StudyPage

    create_application()
    session = Session(load_project(paths.example_project()))
    page = StudyPage(session)
    page.resize(1400, 900)
    page.show()
    page.cache_dir = cache
    page.workers.setValue(WORKERS)
    found: dict[str, float] = {}
    try:
        for label in ("cold", "cached"):
            loop = QEventLoop()
            ended: list[str] = []
            page.study_ended.connect(lambda text, ended=ended, loop=loop: (ended.append(text), loop.quit()))
            started = time.perf_counter()
            if not page.start():
                raise SystemExit(f"the study did not start: {page.status.text()}")
            loop.exec()
            found[f"{label}_s"] = time.perf_counter() - started
            page.study_ended.disconnect()
            if not ended[0].startswith("Finished"):
                raise SystemExit(ended[0])
            found[f"{label}_rows"] = page.table.rowCount()
            found[f"{label}_progress"] = page.progress.value()
    finally:
        page.shutdown()
        session.shutdown()
    return found


def child(mode: str, cache: Path) -> dict[str, float]:
    """Run this file in a new process as ``mode`` (cli or gui); what it measured, and the
    process's whole wall time."""
    env = {**os.environ, "QT_QPA_PLATFORM": os.environ.get("QT_QPA_PLATFORM", "offscreen")}
    started = time.perf_counter()
    done = subprocess.run([sys.executable, __file__, f"--{mode}", str(cache)], env=env,
                          capture_output=True, text=True, check=False)
    process = time.perf_counter() - started
    lines = [line for line in done.stdout.splitlines() if line.startswith(MARK)]
    if done.returncode != 0 or not lines:
        raise SystemExit(f"{mode} failed ({done.returncode}):\n{done.stdout[-2000:]}\n{done.stderr[-2000:]}")
    return {**json.loads(lines[-1][len(MARK):]), "process_s": process}


def main() -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--rounds", type=int, default=3, help="measurements of each (median shown)")
    parser.add_argument("--cli", type=Path, metavar="CACHE", help=argparse.SUPPRESS)
    parser.add_argument("--gui", type=Path, metavar="CACHE", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.cli or args.gui:
        found = cli(args.cli) if args.cli else gui(args.gui)
        print(MARK + json.dumps(found), flush=True)
        return 0
    print(f"load average before: {' '.join(f'{v:.2f}' for v in os.getloadavg())}; {os.cpu_count()} cores")
    times: dict[str, list[float]] = {"cli cold": [], "cli cached": [], "gui cold": [], "gui cached": []}
    folder = Path(tempfile.mkdtemp(prefix="bench-gui-study-"))
    try:
        for k in range(args.rounds):
            cache = folder / f"cli-{k}"
            cold, cached = child("cli", cache), child("cli", cache)
            times["cli cold"].append(cold["wall_s"])
            times["cli cached"].append(cached["wall_s"])
            page = child("gui", folder / f"gui-{k}")
            times["gui cold"].append(page["cold_s"])
            times["gui cached"].append(page["cached_s"])
            print(f"round {k + 1}: CLI {cold['wall_s']:.2f} s, cached {cached['wall_s']:.2f} s "
                  f"(processes {cold['process_s']:.2f} and {cached['process_s']:.2f} s with start-up); "
                  f"GUI {page['cold_s']:.2f} s, cached {page['cached_s']:.2f} s; at the end the GUI "
                  f"shows {page['cold_rows']:.0f} rows and counts {page['cold_progress']:.0f} "
                  f"(cached: {page['cached_rows']:.0f} and {page['cached_progress']:.0f})", flush=True)
    finally:
        shutil.rmtree(folder, ignore_errors=True)
    median = {name: statistics.median(values) for name, values in times.items()}
    met = True
    for run in ("cold", "cached"):
        gap = median[f"gui {run}"] - median[f"cli {run}"]
        met = met and gap <= TARGET_S
        verdict = "met" if gap <= TARGET_S else "MISSED"
        print(f"{run}: CLI {median[f'cli {run}']:.2f} s, GUI {median[f'gui {run}']:.2f} s, "
              f"difference {gap:+.2f} s (target ≤ {TARGET_S:.0f} s: {verdict})")
    print(f"load average after: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main())
