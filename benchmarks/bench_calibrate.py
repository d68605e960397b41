"""Cost of the example's calibration ``paper-5.1``: engine runs and wall time.

    python benchmarks/bench_calibrate.py             # from the middle of every bound range
    python benchmarks/bench_calibrate.py --workers 1 # without threads, for comparison

The fit starts from the middle of each parameter's bounds, not from the fitted example, so
that it has the whole way to go. Target (issue 11): under 2 minutes on the 2-core machine.
"""

from __future__ import annotations

import argparse
import sys
import time

from afc_studio import paths
from afc_studio.calibrate import calibrate, progress_line
from afc_studio.engine.simulation import simulate
from afc_studio.project import load_project

TARGET_S = 120.0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=None, help="threads (default: CPU count)")
    args = parser.parse_args()
    project = load_project(paths.example_project())
    simulate(project, project.scenarios[0].name)  # load the compiled kernel outside the timing
    cal = project.calibrations[0]
    cal = cal.model_copy(update={"parameters": [
        p.model_copy(update={"initial": 0.5 * (p.lower + p.upper)}) for p in cal.parameters
    ]})
    started = time.perf_counter()
    fit = calibrate(project, cal, workers=args.workers,
                    progress=lambda it: print(progress_line(it), file=sys.stderr))
    wall = time.perf_counter() - started
    r = fit.result
    print(f"calibration {cal.name}: {len(cal.parameters)} parameters, {len(cal.targets)} targets, "
          f"{r.iterations} iterations, {r.status}")
    for p in r.parameters:
        print(f"  {p.path:38} {p.initial:.4g} → {p.value:.4g} ± {p.std_error or float('nan'):.2g}")
    print(f"engine runs: {r.runs}; wall time {wall:.1f} s ({wall / r.runs * 1e3:.0f} ms per run); "
          f"target < {TARGET_S:.0f} s: {'met' if wall < TARGET_S else 'MISSED'}")
    return 0 if wall < TARGET_S else 1


if __name__ == "__main__":
    sys.exit(main())
