"""The monitor against a hidden truth (issue 28's first Must show, without the network: the
same run through the replay server is in test_monitor_over_opcua.py).

The face is the example on its operating scenario with friction +20 %, feed surges and a jam at
a time and place of its own; the monitor sees its drive signals with 1 % noise on power and
0.2 % on speed. Tolerances: the tension at the head, the tail and the middle of each run within
10 % RMS of the truth over the run; the jam held within 0.5 s of its onset and at its place; the
open-loop model (the estimator off) worse at every one of those places.
"""

from __future__ import annotations

import pytest

from afc_studio.monitor import experiment as ex
from afc_studio.monitor.estimator import EstimatorSettings

# Its module fixture (the face and both estimates) is made once, on one worker.
pytestmark = pytest.mark.xdist_group("hidden-truth")

N = 50
OPERATING = "start-empty-then-load"


@pytest.fixture(scope="module")
def jam_case(example):
    hidden = ex.HiddenTruth()
    operating = example.scenario(OPERATING)
    truth = ex.run_truth(example, operating, hidden, N)
    signals = ex.measured_signals(truth, ("head", "tail"))
    runs = {correct: ex.estimate_run(example, operating, ex.noisy_frames(truth, signals), N,
                                     EstimatorSettings(correct=correct))
            for correct in (True, False)}
    return hidden, truth, runs


def test_tension_within_ten_percent_rms_and_the_jam_found_in_time(jam_case):
    hidden, truth, runs = jam_case
    result = ex.compare(truth, runs[True], hidden)
    assert max(result.rms.values()) < 0.10, result.rms
    assert result.jam_detected_s is not None
    assert 0 <= result.jam_detected_s - hidden.jam_time_s <= 0.5
    assert result.jam_place_m == pytest.approx(truth.meta["jam_place_m"], abs=truth.meta["loop_length_m"] / N)
    assert not result.false_jam


def test_the_open_loop_model_is_worse_everywhere(jam_case):
    hidden, truth, runs = jam_case
    closed, open_loop = ex.compare(truth, runs[True], hidden), ex.compare(truth, runs[False], hidden)
    for place in closed.rms:
        assert closed.rms[place] < open_loop.rms[place], place
    # Also while the chain runs (before the jam), where only the friction and bulk differ.
    assert closed.rms_running["head"] < open_loop.rms_running["head"]
    assert closed.rms_running["tail"] < open_loop.rms_running["tail"]
    assert open_loop.jam_detected_s is None  # the model alone knows of no jam


def test_the_uncertainty_band_covers_the_truth_mostly_while_running(jam_case):
    """The ensemble's ±2 sd band holds the truth at the head most of the time before the jam:
    the spread is an uncertainty, not decoration (a share, not every sample: the band is the
    friction's and bulk's, not the model's own error)."""
    import numpy as np

    hidden, truth, runs = jam_case
    inside = total = 0
    for e in runs[True]:
        if e.times_s[-1] >= hidden.jam_time_s or e.times_s[0] < 30:
            continue
        k = np.searchsorted(truth.time, e.times_s - 1e-9)
        true = truth.signals["tension"][k, 0]
        inside += int(np.sum(np.abs(e.tension_kN[:, 0] - true) <= 2 * e.tension_sd_kN[:, 0] + 0.02 * true))
        total += len(k)
    assert inside / total > 0.6
