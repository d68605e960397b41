"""Peak memory and wall time of long runs, in memory (old) and streamed to a store (new).

    python benchmarks/bench_memory.py                  # old = this tree's in-memory mode
    python benchmarks/bench_memory.py --against 7a7737b  # old = that revision (a git worktree)
    python benchmarks/bench_memory.py --quick          # 10 min instead of 1 h, 1 h instead of 8 h
    python benchmarks/bench_memory.py --study          # a study worker's 3 cases: whole → lean

Each run is a fresh process (``resource.getrusage`` gives its peak resident memory) that runs
the scenario of the SGZ1000/2000 example and summarizes it, as ``afc-studio simulate
--summary`` does: in memory the whole history is kept and summarized, streamed the chunks go
to an HDF5 store and the summary is computed online. Wall time is that of the run and its
summary (the kernel and the online summary's compiled code are loaded before). Durations
beyond the project model's limit are set with ``model_copy`` (no validation). Targets from
issue 14: ≤ 400 MB each, 1 h and 8 h at n = 200 within 10 % of each other, wall time no more
than 10 % above the old one.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HOUR = 3600.0
OLD_8H_NOTE = "not run (≈ 30 GB)"

# One run in a fresh process: argv = scenario, duration s, n, store path or "".
CHILD = r"""
import json, resource, sys, time
from afc_studio.engine.simulation import Simulation
from afc_studio.evaluate.summary import summarize
from afc_studio.paths import example_project
from afc_studio.project import load_project

scenario, duration, n, store = sys.argv[1], float(sys.argv[2]), int(sys.argv[3]), sys.argv[4]
project = load_project(example_project())
chosen = project.scenario(scenario).model_copy(update={"duration_s": duration})
project = project.model_copy(update={"scenarios": [chosen]})
options = {"store": store} if store else {}
if store:  # the online summary's compiled functions loaded (or compiled) outside the timing too
    from afc_studio.evaluate.online import compile_ahead
    compile_ahead()
sim = Simulation(project, scenario, n, **options)
sim._advance(0, 0, record_end=False)  # load (or compile) the kernel outside the timing
started = time.perf_counter()
if store:
    from afc_studio.evaluate.online import OnlineSummary
    online = OnlineSummary(sim.meta)
    for chunk in sim.run():
        online.add(chunk)
    result = sim.result()
    summary = online.summary(result.meta, lambda j: result.element_blocks("tension", j + 1))[0]
else:
    summary = summarize(sim.run_to_end())
wall = time.perf_counter() - started
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024  # KiB on Linux
print(json.dumps({"wall_s": wall, "peak_MB": peak, "life_h": summary.fatigue.life_hours_min,
                  "samples": len(sim.result())}))
"""

# A design study's worker in a fresh process: argv = duration s, n, "whole" or "lean". Three
# cases of the shearer scenario (pretension 170, 190, 210 kN) one after the other, as one
# worker runs them, reading the study vocabulary's figures but the fatigue life: "whole" from
# each run's whole history (as before), "lean" as a case runs now (no history kept).
STUDY_CHILD = r"""
import json, resource, sys, time
from afc_studio.engine.simulation import Simulation
from afc_studio.paths import example_project
from afc_studio.project import load_project
from afc_studio.project.study import StudyFigure
from afc_studio.study.cases import Case, apply_case
from afc_studio.study.figures import VOCABULARY, RunFigures, read_figure
from afc_studio.study.worker import CaseJob, run_case

duration, n, mode = float(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
project = load_project(example_project())
chosen = project.scenario("shearer-cutting").model_copy(update={"duration_s": duration})
project = project.model_copy(update={"scenarios": [chosen]})
data = project.model_dump(mode="json")
figures = tuple(StudyFigure.model_validate({"name": f, "figure": f}) for f in VOCABULARY
                if f != "fatigue_life_h")
job = CaseJob("bench", "shearer-cutting", 0, n, ("scenario.pretension_kN",), figures)
Simulation(project, "shearer-cutting", n)._advance(0, 0, record_end=False)  # the kernel loaded
started, values = time.perf_counter(), []
for k, pretension in enumerate((170.0, 190.0, 210.0)):
    if mode == "lean":
        values.append(run_case(data, job, Case(k, (pretension,))).figures)
    else:
        case = apply_case(data, 0, job.paths, (pretension,))
        run = RunFigures.of_history(Simulation(case, "shearer-cutting", n).run_to_end(), case)
        values.append({f.name: read_figure(f, run) for f in figures})
wall = time.perf_counter() - started
peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
print(json.dumps({"wall_s": wall, "peak_MB": peak, "figures": values}))
"""
STUDY_CASE = ("study of 3 cases, shearer cutting, 1 h, n = 200", HOUR, 200)

CASES = (  # label, scenario, duration, n
    ("shearer cutting, 1 h, n = 20", "shearer-cutting", HOUR, 20),
    ("shearer cutting, 1 h, n = 200", "shearer-cutting", HOUR, 200),
    ("jam with couplers, 140 s, n = 2000", "jam-with-couplers", 140.0, 2000),
    ("shearer cutting, 8 h, n = 200", "shearer-cutting", 8 * HOUR, 200),
)


def measure(tree: Path, scenario: str, duration: float, n: int, store: Path | None) -> dict[str, float]:
    """Peak MB and wall s of one run in a fresh process with ``tree`` first on the path."""
    env = {**os.environ, "PYTHONPATH": str(tree)}
    args = [sys.executable, "-c", CHILD, scenario, repr(duration), str(n), str(store or "")]
    done = subprocess.run(args, env=env, check=True, capture_output=True, text=True)
    if store is not None:
        store.unlink(missing_ok=True)
    return json.loads(done.stdout.strip().splitlines()[-1])


def old_tree(revision: str | None, folder: Path) -> Path:
    """This tree (its in-memory mode), or ``revision`` checked out as a worktree in ``folder``."""
    if revision is None:
        return ROOT
    target = folder / "old"
    subprocess.run(["git", "-C", str(ROOT), "worktree", "add", "--detach", str(target), revision],
                   check=True, capture_output=True)
    return target


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--against", metavar="REV", help="old = this git revision (default: in-memory mode)")
    parser.add_argument("--quick", action="store_true", help="1/6 of the durations (a smoke run)")
    parser.add_argument("--study", action="store_true",
                        help="only the study worker's case: whole histories → lean cases")
    args = parser.parse_args()
    scale = 1 / 6 if args.quick else 1.0
    if args.study:
        study(scale)
        return
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        old = old_tree(args.against, folder)
        try:
            rows = run_cases(old, folder, scale)
        finally:
            if args.against:
                subprocess.run(["git", "-C", str(ROOT), "worktree", "remove", "--force", str(old)],
                               check=False, capture_output=True)
    report(rows, args.against or "in-memory mode", scale)


def run_cases(old: Path, folder: Path, scale: float) -> list[tuple[str, dict | None, dict]]:
    rows = []
    for label, scenario, duration, n in CASES:
        duration *= scale
        before = None if duration > 2 * HOUR * scale else measure(old, scenario, duration, n, None)
        after = measure(ROOT, scenario, duration, n, folder / "run.afcrun.h5")
        rows.append((label, before, after))
        print(f"  {label}: done", file=sys.stderr)
    return rows


def study(scale: float) -> None:
    """A study worker's peak memory over three cases: before (whole histories) → after."""
    label, duration, n = STUDY_CASE
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    out = {}
    for mode in ("whole", "lean"):
        args = [sys.executable, "-c", STUDY_CHILD, repr(duration * scale), str(n), mode]
        done = subprocess.run(args, env=env, check=True, capture_output=True, text=True)
        out[mode] = json.loads(done.stdout.strip().splitlines()[-1])
    same = out["whole"]["figures"] == out["lean"]["figures"]
    print(f"== Study worker: peak memory and wall time, whole histories → lean cases"
          f"{f' (durations × {scale:.3g})' if scale != 1.0 else ''}")
    print(f"{label}: peak {out['whole']['peak_MB']:.0f} → {out['lean']['peak_MB']:.0f} MB, "
          f"wall {out['whole']['wall_s']:.1f} → {out['lean']['wall_s']:.1f} s, "
          f"figures {'identical' if same else 'DIFFER'}")


def report(rows: list[tuple[str, dict | None, dict]], against: str, scale: float) -> None:
    print(f"== Long runs: peak memory and wall time, old ({against}) → new (streamed to a store)")
    if scale != 1.0:
        print(f"   (--quick: durations × {scale:.3g})")
    print(f"{'run':36} {'peak MB old → new':>22} {'wall s old → new':>20} {'wall':>7}")
    for label, before, after in rows:
        if before is None:
            memory = f"{OLD_8H_NOTE} → {after['peak_MB']:.0f}"
            wall = f"– → {after['wall_s']:.1f}"
            ratio = ""
        else:
            memory = f"{before['peak_MB']:.0f} → {after['peak_MB']:.0f}"
            wall = f"{before['wall_s']:.1f} → {after['wall_s']:.1f}"
            ratio = f"{100 * (after['wall_s'] / before['wall_s'] - 1):+.0f} %"
        print(f"{label:36} {memory:>22} {wall:>20} {ratio:>7}")
    peaks = [after["peak_MB"] for _, _, after in rows]
    one, eight = rows[1][2]["peak_MB"], rows[3][2]["peak_MB"]
    print(f"largest peak {max(peaks):.0f} MB (target ≤ 400 MB: {'met' if max(peaks) <= 400 else 'MISSED'}); "
          f"n = 200, 8 h against 1 h: {100 * (eight / one - 1):+.1f} % (target within 10 %: "
          f"{'met' if abs(eight / one - 1) <= 0.10 else 'MISSED'})")
    slower = [after["wall_s"] / before["wall_s"] - 1 for _, before, after in rows if before]
    print(f"wall time at most {100 * max(slower):+.0f} % (target ≤ +10 %: "
          f"{'met' if max(slower) <= 0.10 else 'MISSED'})")


if __name__ == "__main__":
    main()
