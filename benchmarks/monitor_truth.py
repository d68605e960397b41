"""The monitor against a hidden truth: the table of docs/monitor.md.

    python benchmarks/monitor_truth.py [--write docs/monitor.md]

Two faces the monitor is not told about (afc_studio/monitor/experiment.py):

- *jam*: the example's empty start with feed from 20 s, friction +20 %, surges ×1.8 at 40 s for
  15 s and ×0.4 at 70 s for 10 s, a jam at 97.3 s at 152 m along the face; 140 s at n = 50,
  100 Hz, 16 members;
- *hour*: 1 h of a shearer's shift with friction +20 % and three surges, no jam; n = 20, 10 Hz,
  8 members (as the test, to stay quick).

Each is estimated with the filter on and off (the open-loop model); the table gives the
tension's RMS error over the truth's RMS at the head, the middle of each run and the tail, over
the whole run and while the chain runs (before a jam), the jam's detection and place, and false
alarms (alarms the face itself did not raise within 10 s). The tests in
tests/monitor/test_hidden_truth.py assert the same figures against their tolerances.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from afc_studio import paths
from afc_studio.atomic import atomic_write_text
from afc_studio.calibrate.validation import replace_between
from afc_studio.monitor import experiment as ex
from afc_studio.monitor.alarms import Alarms
from afc_studio.monitor.estimator import EstimatorSettings
from afc_studio.project import load_project

BEGIN, END = "<!-- monitor-truth:begin -->", "<!-- monitor-truth:end -->"


def _case(project, operating, hidden, n, settings, label):  # type: ignore[no-untyped-def]
    truth = ex.run_truth(project, operating, hidden, n)
    signals = ex.measured_signals(truth, tuple(truth.meta["drives"]))
    face = Alarms(project)
    for e in ex.truth_estimates(truth, 5):
        face.check(e)
    rows = []
    for correct in (True, False):
        started = time.process_time()
        estimates = ex.estimate_run(project, operating, ex.noisy_frames(truth, signals), n,
                                    EstimatorSettings(**{**settings, "correct": correct}))
        cpu = time.process_time() - started
        monitor = Alarms(project)
        for e in estimates:
            monitor.check(e)
        c = ex.compare(truth, estimates, hidden)
        false = ex.false_alarms(monitor.log, face.log, 10.0)
        late = "–" if c.jam_detected_s is None or hidden.jam_time_s is None else \
            f"{c.jam_detected_s - hidden.jam_time_s:.2f} s"
        place = "–" if c.jam_place_m is None else f"{c.jam_place_m:.1f} m"
        rows.append(
            f"| {label} | {'estimator' if correct else 'open loop'} | "
            + " | ".join(f"{100 * c.rms[p]:.1f} / {100 * c.rms_running[p]:.1f}" for p in c.rms)
            + f" | {late} | {place} | {len(false)} | {cpu / hidden.duration_s * 100:.1f} % |")
        print(rows[-1], flush=True)
    truth_place = truth.meta.get("jam_place_m")
    return rows, truth_place


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", type=Path, help="replace the table in this Markdown file")
    args = parser.parse_args(argv)
    project = load_project(paths.example_project())
    header = ("| face | model | head | upper run middle | tail | return run middle | jam found after "
              "| jam place | false alarms | CPU of real time |\n|---|---|---|---|---|---|---|---|---|---|")
    operating = project.scenario("start-empty-then-load")
    jam_rows, place = _case(project, operating, ex.HiddenTruth(), 50, {}, "jam, n = 50")
    shift = project.scenario("shift").model_copy(update={"output_interval_s": 0.1, "duration_s": 3600.0})
    hour = project.model_copy(update={"scenarios": [shift]})
    hidden = ex.HiddenTruth(jam_time_s=None, duration_s=3600.0,
                            surges=((300.0, 60.0, 1.8), (1500.0, 120.0, 0.5), (2500.0, 30.0, 2.0)))
    hour_rows, _ = _case(hour, shift, hidden, 20, {"members": 8, "window_s": 1.0, "analysis_s": 2.0},
                         "1 h, no jam, n = 20")
    table = "\n".join([
        "Tension error: RMS of (estimate − truth) over RMS of the truth, % — whole run / while the "
        "chain runs (before the jam).",
        f"The truth's jam: 97.3 s at {place:.1f} m along the loop from the head (152 m along the face).",
        "", header, *jam_rows, *hour_rows])
    print(table)
    if args.write is not None:
        text = args.write.read_text(encoding="utf-8")
        atomic_write_text(args.write, replace_between(text, BEGIN, END, table))
    return 0


if __name__ == "__main__":
    sys.exit(main())
