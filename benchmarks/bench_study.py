"""Design studies: the pretension sweep on 1 and 2 local workers and on Dask; 1000 LHS cases.

    python benchmarks/bench_study.py            # everything
    python benchmarks/bench_study.py --skip-lhs # only the 31-case sweep

1. The example's ``pretension-sweep`` (31 cases, 100 s start-ups at n = 20, its four figures
   with the fatigue count; without its optimisation) on a local pool of 1 and of 2 workers
   and on a 2-worker ``dask.distributed.LocalCluster``. Workers are started and warmed (the
   compiled kernel loaded) before the timing; the cold time with start-up is shown too.
   Target: ≥ 1.8× speed-up on 2 local workers.
2. A 1000-case Latin hypercube over four parameters (pretension, loaded-run sliding
   friction, tail start delay, chain damping) on 2 local workers, four figures without the
   fatigue count (tail, maximum and minimum running tension, motor power). Target ≤ 20 s.

Overhead per case = wall time × workers / cases − the kernel's own time per case (measured
here on the same cases): assembly, the figures (summary), transport and scheduling.
Measure on a quiet machine: the load average is printed.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from typing import Any

from afc_studio import paths
from afc_studio.engine.simulation import Simulation
from afc_studio.project import Project, load_project
from afc_studio.project.study import Study
from afc_studio.study import DaskExecutor, Executor, PoolExecutor, StudyRun
from afc_studio.study.cases import apply_case, scenario_index

SPEED_UP_TARGET = 1.8
LHS_TARGET_S = 20.0
LHS = {
    "name": "lhs-1000", "scenario": "start-pretension-190", "sampling": "lhs", "samples": 1000,
    "parameters": [
        {"path": "scenario.pretension_kN", "lower": 150.0, "upper": 300.0},
        {"path": "friction.loaded.sliding", "lower": 0.2, "upper": 0.28},
        {"path": "scenario.start_delay_s[1]", "lower": 0.0, "upper": 2.0},
        {"path": "chain.damping_ratio", "lower": 0.05, "upper": 0.2},
    ],
    # Without the fatigue count (the sweep above has it): see its cost there.
    "figures": [{"name": "tail_tension_kN"}, {"name": "max_tension_kN"},
                {"name": "motor_power_pct_rated"}, {"name": "min_running_tension_kN"}],
}


def timed(project: Project, study: Study, executor: Executor) -> tuple[float, StudyRun]:
    run = StudyRun(project, study, executor=executor, cache_dir=None)
    started = time.perf_counter()
    for _ in run.run():
        pass
    wall = time.perf_counter() - started
    bad = [r for r in run.ordered_results() if r.status != "ok"]
    if bad:
        raise SystemExit(f"{study.name}: case {bad[0].index} {bad[0].status}: {bad[0].message}")
    return wall, run


def warm(project: Project, study: Study, executor: Executor) -> float:
    """Start the workers and load the kernel in each (one short case per worker)."""
    first = study.parameters[0]
    values = [first.bounds()[0]] * (2 * executor.workers)
    warmup = study.model_copy(update={"name": "warm-up", "sampling": "grid", "parameters": [
        first.model_copy(update={"values": values, "start": None, "stop": None, "step": None})]})
    run = StudyRun(project, warmup, executor=executor, batch_size=1, cache_dir=None)
    started = time.perf_counter()
    for _ in run.run():
        pass
    return time.perf_counter() - started


def kernel_time(project: Project, study: Study, count: int = 10) -> float:
    """The kernel's own wall time per case (mean over the first ``count`` cases), in s."""
    from afc_studio.study import study_cases

    data = project.model_dump(mode="json")
    index = scenario_index(project, study.scenario)
    times = []
    for case in study_cases(study)[:count]:
        case_project = apply_case(data, index, [p.path for p in study.parameters], case.values)
        sim = Simulation(case_project, study.scenario)
        sim.run_to_end()
        times.append(sim.solve_wall_time_s)
    return statistics.mean(times)


def cpu_per_case(project: Project, study: Study, count: int = 40) -> tuple[float, float]:
    """CPU seconds per case (independent of what else runs on the machine): the engine run
    alone (assembly, kernel, its result) and the whole case as a worker does it (values set,
    project validated, run, figures)."""
    from afc_studio.study import study_cases
    from afc_studio.study.worker import CaseJob, run_case

    data = project.model_dump(mode="json")
    index = scenario_index(project, study.scenario)
    paths = [p.path for p in study.parameters]
    cases = study_cases(study)[:count]
    projects = [apply_case(data, index, paths, c.values) for c in cases]
    started = time.process_time()
    for case_project in projects:
        Simulation(case_project, study.scenario).run_to_end()
    engine = (time.process_time() - started) / count
    job = CaseJob("bench", study.scenario, index, None, tuple(paths), tuple(study.figures))
    started = time.process_time()
    for case in cases:
        run_case(data, job, case)
    return engine, (time.process_time() - started) / count


def overhead(wall: float, workers: int, cases: int, kernel: float) -> float:
    return wall * workers / cases - kernel


def sweep(project: Project) -> bool:
    from dask.distributed import Client, LocalCluster

    study = project.studies[0].model_copy(update={"optimisation": None})
    kernel = kernel_time(project, study)
    engine_cpu, case_cpu = cpu_per_case(project, study, 31)
    print(f"sweep CPU time per case: engine run {engine_cpu * 1e3:.1f} ms, "
          f"whole case {case_cpu * 1e3:.1f} ms "
          f"(with the fatigue count: figures {1e3 * (case_cpu - engine_cpu):.1f} ms)")
    n = 31
    walls: dict[str, float] = {}
    for workers in (1, 2):
        with PoolExecutor(workers) as pool:
            cold = warm(project, study, pool)
            walls[f"pool {workers}"], _ = timed(project, study, pool)
        print(f"local pool, {workers} worker(s): {walls[f'pool {workers}']:.2f} s "
              f"(start-up and warm-up {cold:.1f} s); overhead "
              f"{overhead(walls[f'pool {workers}'], workers, n, kernel) * 1e3:.1f} ms/case")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as cluster, Client(cluster) as client:
        dask = DaskExecutor(client=client)
        cold = warm(project, study, dask)
        walls["dask 2"], _ = timed(project, study, dask)
    print(f"Dask LocalCluster, 2 workers: {walls['dask 2']:.2f} s (warm-up {cold:.1f} s); overhead "
          f"{overhead(walls['dask 2'], 2, n, kernel) * 1e3:.1f} ms/case, "
          f"{(walls['dask 2'] - walls['pool 2']) / n * 1e3:+.1f} ms/case against the local pool")
    speed_up = walls["pool 1"] / walls["pool 2"]
    print(f"kernel {kernel * 1e3:.1f} ms/case; speed-up on 2 local workers {speed_up:.2f}× "
          f"(target ≥ {SPEED_UP_TARGET}×: {'met' if speed_up >= SPEED_UP_TARGET else 'MISSED'})")
    return speed_up >= SPEED_UP_TARGET


def lhs(project: Project) -> bool:
    study = Study.model_validate(LHS)
    kernel = kernel_time(project, study)
    engine_cpu, case_cpu = cpu_per_case(project, study)
    print(f"LHS CPU time per case: engine run {engine_cpu * 1e3:.1f} ms, whole case {case_cpu * 1e3:.1f} ms "
          f"(values, validation, figures {1e3 * (case_cpu - engine_cpu):.1f} ms); on 2 idle cores "
          f"1000 cases would take about {1000 * case_cpu / 2:.1f} s plus transport")
    with PoolExecutor(2) as pool:
        cold = warm(project, study, pool)
        wall, run = timed(project, study, pool)
    busy = sum(r.wall_time_s for r in run.ordered_results()) / 1000
    print(f"LHS, 1000 cases × 4 parameters on 2 local workers: {wall:.1f} s (+ start-up {cold:.1f} s); "
          f"per case on its worker {busy * 1e3:.1f} ms of which kernel {kernel * 1e3:.1f} ms; "
          f"overhead {overhead(wall, 2, 1000, kernel) * 1e3:.1f} ms/case "
          f"(target ≤ {LHS_TARGET_S:.0f} s: {'met' if wall <= LHS_TARGET_S else 'MISSED'})")
    return wall <= LHS_TARGET_S


def main() -> int:
    parser = argparse.ArgumentParser(description=(__doc__ or "").splitlines()[0])
    parser.add_argument("--skip-lhs", action="store_true", help="only the pretension sweep")
    args: Any = parser.parse_args()
    print(f"load average before: {' '.join(f'{v:.2f}' for v in os.getloadavg())}; {os.cpu_count()} cores")
    project = load_project(paths.example_project())
    ok = sweep(project)
    if not args.skip_lhs:
        ok = lhs(project) and ok
    print(f"load average after: {' '.join(f'{v:.2f}' for v in os.getloadavg())}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
