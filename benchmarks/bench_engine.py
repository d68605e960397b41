"""Engine speed on the SGZ1000/2000 example: times, ratios, and how cost grows with n.

    python benchmarks/bench_engine.py            # everything (the SciPy baseline takes ~1 min)
    python benchmarks/bench_engine.py --no-scipy # skip the SciPy LSODA baseline
    python benchmarks/bench_engine.py --tension  # only twin strands and the tail tensioner
    python benchmarks/bench_engine.py --against /tmp/old   # CPU time against another tree
        (e.g. `git worktree add /tmp/old cd48174`, the kernel before its refactor)

Times are CPU seconds of this process (time.process_time: the figures hold on a loaded
machine), best of several repeats, compilation excluded; the command line's are wall times
of a fresh process. Targets from the engine issue are printed beside each figure.
"""

from __future__ import annotations

import argparse
import itertools
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

from afc_studio import paths
from afc_studio.engine.simulation import Simulation
from afc_studio.project import Project, load_project


def best_solve_time(project: Project, scenario: str, elements: int | None = None, repeat: int = 5) -> float:
    """Best CPU time of a whole run, s (the kernel is loaded or compiled before)."""
    times = []
    for _ in range(repeat):
        sim = Simulation(project, scenario, elements)
        sim._advance(0, 0, record_end=False)
        started = time.process_time()
        sim.run_to_end()
        times.append(time.process_time() - started)
    return min(times)


def scenarios(project: Project, repeat: int) -> dict[str, float]:
    print(f"== Scenarios of the example project, n = 20 (best of {repeat})")
    print(f"{'scenario':28} {'simulated s':>11} {'CPU s':>9} {'× real time':>12}")
    walls = {}
    for s in project.scenarios:
        wall = best_solve_time(project, s.name, repeat=repeat)
        walls[s.name] = wall
        print(f"{s.name:28} {s.duration_s:11.0f} {wall:9.4f} {s.duration_s / wall:12.0f}")
    jam = walls["jam-with-couplers"]
    print(f"jam-with-couplers: {jam:.4f} s (target ≤ 0.1 s: {'met' if jam <= 0.1 else 'MISSED'})")
    dq = project.model_copy(deep=True)
    for drive in dq.drives:
        drive.motor.model = "dq"
    sim = Simulation(dq, "jam-with-couplers")
    wall = best_solve_time(dq, "jam-with-couplers", repeat=max(1, repeat // 2))
    print(f"jam-with-couplers, both motors dq (step {sim.model.dt * 1e3:g} ms, {sim.model.substeps} "
          f"electrical sub-steps): {wall:.3f} s (target ≤ 2 s: {'met' if wall <= 2.0 else 'MISSED'})")
    drive_types(project, jam, repeat)
    return walls


def drive_types(project: Project, coupler_jam: float, repeat: int) -> None:
    """The jam with converter and with CST drives (the tail following the head), against
    today's coupler jam (issue 15: within 3×)."""
    from drive_types import variant  # the comparison's variants, beside this file

    for kind in ("vfd", "cst"):
        p = variant(project, kind)
        p.scenarios = [project.scenario("jam-with-couplers")]
        wall = best_solve_time(p, "jam-with-couplers", repeat=repeat)
        ratio = wall / coupler_jam
        print(f"jam-with-couplers, {kind} drives (step {Simulation(p).model.dt * 1e3:.3g} ms): "
              f"{wall:.4f} s, {ratio:.2f}× the coupler jam (target ≤ 3×: "
              f"{'met' if ratio <= 3.0 else 'MISSED'})")
    print()


def scaling(project: Project, repeat: int) -> None:
    print("== Cost against n: 10 s of start-up (start-pretension-190)")
    short = project.model_copy(deep=True)
    short.scenario("start-pretension-190").duration_s = 10.0
    print(f"{'n':>6} {'dt ms':>8} {'steps':>8} {'CPU s':>9} {'s per sim s':>12} {'ns/(vol·step)':>14}")
    rows = []
    for n in (20, 50, 100, 200, 500, 1000, 2000):
        sim = Simulation(short, "start-pretension-190", n)
        wall = best_solve_time(short, "start-pretension-190", n, repeat=repeat if n < 1000 else 2)
        per_volume_step = wall / (sim.model.steps * n) * 1e9
        rows.append((n, wall))
        print(f"{n:6d} {sim.model.dt * 1e3:8.3f} {sim.model.steps:8d} {wall:9.4f} {wall / 10:12.5f} "
              f"{per_volume_step:14.1f}")
    big = rows[-1][1]
    print(f"n = 2000, 10 s: {big:.3f} s (target ≤ 1 s: {'met' if big <= 1.0 else 'MISSED'})")
    ns, walls = np.log([r[0] for r in rows[2:]]), np.log([r[1] for r in rows[2:]])
    slope = np.polyfit(ns, walls, 1)[0]
    print(f"cost per simulated second grows as n^{slope:.2f} for n ≥ 100 (the stable step falls as 1/n,"
          f" the work per step rises as n: n² expected)\n")


def tension_management(project: Project, repeat: int) -> None:
    """Twin strands and a moving tail frame against the equivalent strand and fixed tail."""
    from afc_studio.project.model import Strand, Tensioner

    print(f"== Tension management, n = 20, jam-with-couplers (best of {repeat})")
    twin = project.model_copy(deep=True)
    twin.chain.strand_model = "twin"
    mismatched = twin.model_copy(deep=True)
    mismatched.chain.twin_strands = (Strand(), Strand(length_offset_pct=0.3))
    cases = {"equivalent strand, fixed tail": project, "twin strands, equal": twin,
             "twin strands, b 0.3 % longer": mismatched}
    for mode in ("pressure", "automatic"):
        cases[f"tensioner {mode}"] = project.model_copy(update={"tensioner": Tensioner(mode=mode)})
    base = None
    print(f"{'case':32} {'dt ms':>6} {'CPU s':>8} {'ratio':>6}")
    for name, p in cases.items():
        wall = best_solve_time(p, "jam-with-couplers", repeat=repeat)
        base = base or wall
        dt = Simulation(p, "jam-with-couplers").model.dt
        print(f"{name:32} {dt * 1e3:6.2f} {wall:8.4f} {wall / base:6.2f}")
    print("target: twin strands within 3× of the equivalent strand\n")


def scipy_baseline(project: Project, fast_wall: float) -> None:
    from scipy.integrate import solve_ivp

    from afc_studio.engine.reference import reference_rhs

    print("== SciPy LSODA on the NumPy form of the model (start-pretension-190, 100 s, constant fill)")
    project = project.model_copy(deep=True)
    for drive in project.drives:  # the reference's coupler law: constant fill, static curve
        drive.coupler.control = None
        drive.coupler.flow_time_constant_s = 0.0
    sim = Simulation(project, "start-pretension-190")
    rhs = reference_rhs(project, sim.model, friction_band=0.01)
    n = sim.model.elements
    y = np.zeros(2 * n + 2)
    started, cpu_started = time.perf_counter(), time.process_time()
    budget = 180.0
    t_reached = 0.0
    cuts = [0.0, *sorted(set(sim.scenario.start_delay_s) - {0.0}), sim.scenario.duration_s]
    for a, b in itertools.pairwise(cuts):
        sol = solve_ivp(rhs, (a, b), y, method="LSODA", rtol=1e-6, atol=1e-8,
                        events=lambda t, _y: budget - (time.perf_counter() - started))
        y = sol.y[:, -1]
        t_reached = sol.t[-1]
        if sol.status != 0 or time.perf_counter() - started > budget:
            break
    wall = time.process_time() - cpu_started
    scaled = wall * sim.scenario.duration_s / max(t_reached, 1e-9)
    note = "" if math.isclose(t_reached, 100.0) else f" (stopped at {t_reached:.1f} s; scaled to 100 s)"
    print(f"LSODA: {wall:.1f} s CPU{note}; fast engine {fast_wall * 1e3:.1f} ms: "
          f"{scaled / fast_wall:.0f} times faster\n")


def command_line() -> None:
    print("== afc-studio simulate, end to end in a fresh process (jam-with-couplers)")
    cmd = [sys.executable, "-m", "afc_studio", "simulate", str(paths.example_project()),
           "--scenario", "jam-with-couplers", "--quiet"]

    def timed(env: dict[str, str]) -> float:
        started = time.perf_counter()
        subprocess.run(cmd, check=True, env=env)
        return time.perf_counter() - started

    with tempfile.TemporaryDirectory() as cache:
        env = dict(os.environ, NUMBA_CACHE_DIR=cache)
        cold = timed(env)
        warm = statistics.median(timed(env) for _ in range(5))
    print(f"warm compilation cache: {warm:.2f} s (target ≤ 1.5 s: {'met' if warm <= 1.5 else 'MISSED'})")
    print(f"cold compilation cache: {cold:.2f} s\n")


# Cases for --against: (scenario, elements, motor model, steps); the same work in both trees.
AGAINST_CASES = {
    "n = 20, couplers": ("start-pretension-190", None, "simplified", 20000),
    "n = 20, rigid": ("jam-without-couplers", None, "simplified", 20000),
    "n = 20, shearer": ("shearer-cutting", None, "simplified", 20000),
    "n = 200, couplers": ("start-pretension-190", 200, "simplified", 20000),
    "n = 20, dq motors": ("jam-with-couplers", None, "dq", 2000),
    # The whole 140 s jam (0 steps: the scenario's own): a fill-controlled coupler's in a tree
    # whose example has one, against a constant-fill one's.
    "n = 20, coupler jam": ("jam-with-couplers", None, "simplified", 0),
}


def against_worker() -> None:
    """Read case names from stdin; print the CPU seconds of each (kernel compiled first)."""
    project = load_project(paths.example_project())

    def simulation(case: str) -> Simulation:
        scenario, elements, model, _ = AGAINST_CASES[case]
        p = project.model_copy(deep=True)
        for drive in p.drives:
            drive.motor.model = model
        return Simulation(p, scenario, elements)

    for case in AGAINST_CASES:
        simulation(case)._advance(0, 0, False)
    print("ready", flush=True)
    for line in sys.stdin:
        sim = simulation(line.strip())
        steps = AGAINST_CASES[line.strip()][3] or sim.model.steps
        started = time.process_time()
        sim._advance(0, steps, True)
        print(time.process_time() - started, flush=True)


def against(other: str, repeat: int) -> None:
    """CPU time (best of ``repeat``, alternating case by case, each tree in its own process)
    of this tree's kernel against the one in the source tree ``other``."""
    print(f"== CPU time against {other} (best of {repeat}, alternating)")
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    workers = [subprocess.Popen([sys.executable, __file__, "--worker"], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, text=True, env=dict(os.environ, PYTHONPATH=tree))
               for tree in (here, other)]
    for w in workers:
        assert w.stdin and w.stdout and w.stdout.readline().strip() == "ready"
    best = {case: [math.inf, math.inf] for case in AGAINST_CASES}
    for _ in range(repeat):
        for case in AGAINST_CASES:
            for i, w in enumerate(workers):
                assert w.stdin and w.stdout
                w.stdin.write(case + "\n")
                w.stdin.flush()
                best[case][i] = min(best[case][i], float(w.stdout.readline()))
    print(f"{'case':20} {'steps':>6} {'this ms':>9} {'other ms':>9} {'ratio':>7}")
    for case, (this, that) in best.items():
        steps = str(AGAINST_CASES[case][3] or "run")
        print(f"{case:20} {steps:>6} {this * 1e3:9.2f} {that * 1e3:9.2f} {this / that:7.3f}")
    for w in workers:
        assert w.stdin
        w.stdin.close()
        w.wait()
    print()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    parser.add_argument("--no-scipy", action="store_true", help="skip the SciPy LSODA baseline")
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--against", metavar="TREE", help="only compare CPU time with the source tree TREE")
    parser.add_argument("--tension", action="store_true", help="only the tension-management cases")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        against_worker()
        return
    if args.against:
        against(args.against, max(args.repeat, 15))
        return
    project = load_project(paths.example_project())
    if args.tension:
        Simulation(project).run_to_end()
        tension_management(project, args.repeat)
        return
    Simulation(project).run_to_end()  # load or compile the kernel once
    walls = scenarios(project, args.repeat)
    scaling(project, args.repeat)
    tension_management(project, args.repeat)
    command_line()
    if not args.no_scipy:
        scipy_baseline(project, walls["start-pretension-190"])


if __name__ == "__main__":
    main()
