"""The estimator's handling of the stream, the alarms' hysteresis, the recording and the session."""

from __future__ import annotations

import asyncio
import math
import threading

import numpy as np
import pytest

from afc_studio.engine.store import open_store
from afc_studio.monitor import experiment as ex
from afc_studio.monitor.alarms import Alarms, AlarmSettings
from afc_studio.monitor.estimator import Estimate, Estimator, EstimatorSettings, operating_scenario
from afc_studio.monitor.frames import Frame, Gap
from afc_studio.monitor.session import MonitorSession

OPERATING = "start-pretension-190"
SETTINGS = EstimatorSettings(members=6, window_s=0.1, analysis_s=0.5)


@pytest.fixture(scope="module")
def face(example):
    """40 s of the example started with 190 kN, friction +20 %, at n = 20: its noisy frames."""
    operating = example.scenario(OPERATING)
    truth = ex.run_truth(example, operating, ex.HiddenTruth(jam_time_s=None, duration_s=40.0, surges=()), 20)
    return truth, list(ex.noisy_frames(truth, ex.measured_signals(truth, ("head", "tail"))))


class ListSource:
    """A source over a list of items (the replay's behaviour without files or pacing)."""

    def __init__(self, items: list[Frame | Gap], pause_every: int = 0) -> None:
        self.items, self.closed, self.pause_every = items, False, pause_every

    async def frames(self):
        for k, item in enumerate(self.items):
            if self.pause_every and k % self.pause_every == 0:
                await asyncio.sleep(0.001)
            yield item

    async def close(self) -> None:
        self.closed = True


def _run(example, items) -> list[Estimate]:
    estimator = Estimator(example, OPERATING, 20, SETTINGS)
    out = []
    for item in items:
        out.extend(estimator.push(item))
    return out + estimator.flush()


def test_the_estimate_explains_the_measured_power(example, face):
    """After 20 s the filter's prediction of the motors' power is within 3 % of the measured
    means (the open-loop model, knowing nothing of the +20 % friction, misses by more)."""
    _, frames = face
    for settings, bound in ((SETTINGS, 0.03), (EstimatorSettings(correct=False), None)):
        estimator = Estimator(example, OPERATING, 20, settings)
        estimates = [e for f in frames for e in estimator.push(f)]
        late = [e for e in estimates if e.times_s[0] > 20]
        predicted = np.mean([e.predicted["head_motor_power"].mean() for e in late])
        measured = np.mean([np.nanmean(e.measured["head_motor_power"]) for e in late])
        miss = abs(predicted / measured - 1)
        if bound is not None:
            assert miss < bound
            assert sum(e.corrected for e in late) == pytest.approx(len(late) / 5, abs=1)  # each 0.5 s
        else:
            assert miss > 0.05 and not any(e.corrected for e in late)


def test_a_gap_keeps_the_model_s_time_and_a_clock_jumping_back_re_anchors(example, face):
    _, frames = face
    cut = frames[:1000]  # 10 s
    later = [Frame(f.time_s + 5.0, f.values) for f in frames[1500:2000]]  # after a 5 s outage
    back = [Frame(f.time_s - 100.0, f.values) for f in frames[2000:2500]]  # the clock set back
    estimates = _run(example, [*cut, Gap(10.0, 20.0, "connection lost"), *later,
                               Gap(25.0, -80.0, "clock jump"), *back])
    model_times = np.concatenate([e.model_times_s for e in estimates])
    assert np.all(np.diff(model_times) > 0)  # the model never goes back
    stream = np.concatenate([e.times_s for e in estimates])
    assert stream.min() < 0 < stream.max()  # the stream's own clock, re-anchored after the jump
    # The model ran through the 10 s gap open loop: its time went on by the gap's length.
    assert model_times[-1] == pytest.approx(10.0 + 10.0 + 5.0 + 5.0, abs=0.2)


def test_dropped_values_are_held_not_used(example, face):
    """A signal whose values are flagged (NaN, out of range) is left out of the analysis; with
    every signal flagged, the factors stay where they were."""
    _, frames = face
    flagged = [Frame(f.time_s, {n: math.nan for n in f.values}, {n: "NaN" for n in f.values})
               for f in frames[1000:1500]]
    estimator = Estimator(example, OPERATING, 20, SETTINGS)
    for f in frames[:1000]:
        estimator.push(f)
    before = estimator._factors()["friction"]
    estimates = [e for f in flagged for e in estimator.push(f)]
    assert not any(e.corrected for e in estimates)
    assert all(np.all(np.isnan(e.measured["head_motor_power"])) for e in estimates)
    assert estimator._factors()["friction"] == pytest.approx(before, rel=0.05)  # only the random walk


def _estimate(t: float, tension: np.ndarray, power=(400.0, 400.0), jam: float | None = None) -> Estimate:
    rows = np.array([tension])
    return Estimate(
        times_s=np.array([t]), model_times_s=np.array([t]), tension_kN=rows,
        tension_sd_kN=np.zeros_like(rows), velocity_m_s=np.full((1, len(tension)), 1.3),
        predicted={}, measured={"head_motor_power": np.array([power[0]]),
                                "tail_motor_power": np.array([power[1]])},
        factors={}, factor_sd={}, jam=jam is not None, jam_place_m=jam,
        jam_since_s=None if jam is None else t,
        corrected=True)


def test_alarms_raise_after_their_time_and_clear_with_a_margin(example):
    alarms = Alarms(example, AlarmSettings(raise_s=0.5, clear_s=2.0, hysteresis=0.05))
    limit = example.chain.breaking_force_kN / example.objectives.min_safety_factor
    calm, high = np.full(20, 200.0), np.full(20, 200.0)
    high[3] = limit * 1.02
    at_threshold = calm.copy()
    at_threshold[3] = limit * 0.98  # below the limit, within the clearing margin
    events = []
    for k in range(40):
        t = 0.1 * k
        events += alarms.check(_estimate(t, high if k < 15 else at_threshold if k < 30 else calm))
    overload = [(round(e.time_s, 1), e.state) for e in events if e.alarm == "overload"]
    assert overload[0] == (0.5, "raised")  # held 0.5 s
    assert overload == [(0.5, "raised")]  # 0.98 of the limit does not clear it; calm for 1 s neither
    for k in range(40, 70):
        events += alarms.check(_estimate(0.1 * k, calm))
    assert [e.state for e in events if e.alarm == "overload"] == ["raised", "cleared"]
    # Load share: 70 % at the head with K = 1 (50 %) beyond a 10 % tolerance; a jam at once.
    shares = [e for k in range(10) for e in alarms.check(_estimate(10 + 0.1 * k, calm, (700.0, 300.0)))]
    assert [e.alarm for e in shares] == ["load_share"]
    jam = alarms.check(_estimate(12.0, calm, jam=150.0))
    assert [(e.alarm, e.state) for e in jam] == [("jam", "raised")]
    assert "150 m" in jam[0].message and '"alarm": "jam"' in jam[0].json()
    lost = alarms.gap(Gap(13.0, 15.0, "server restarted"))
    assert lost[0].alarm == "signal_loss" and "server restarted" in lost[0].message


def test_a_session_records_a_store_that_opens_as_a_run(example, face, tmp_path):
    truth, frames = face
    source = ListSource(frames[:2000])
    path = tmp_path / "shift.h5"
    updates = []
    session = MonitorSession(example, source, scenario=OPERATING, elements=20, settings=SETTINGS,
                             record=path, origin="test stream")
    stats = asyncio.run(session.run(updates.append))
    assert source.closed and session.status == "finished"
    assert stats.frames == 2000 and stats.windows == len(updates) == 200
    stored = open_store(path)
    assert stored.meta["source"] == "monitor recording" and stored.meta["status"] == "finished"
    assert stored.meta["recording"]["origin"] == "test stream"
    assert len(stored.time) == 2000
    np.testing.assert_allclose(stored.time, truth.time[:2000], atol=1e-9)
    tension = stored.signals["tension"][:]
    assert tension.shape == (2000, 20) and np.all(tension >= 0)  # no compression in a chain
    for name in ("head_motor_power", "estimated_head_motor_power", "tension_sd", "chain_speed"):
        assert name in stored.signals
    assert stored.units["head_motor_power"] == "kW"
    stored.close()


def test_a_stopped_session_keeps_what_it_recorded(example, face, tmp_path):
    _, frames = face
    path = tmp_path / "stopped.h5"
    session = MonitorSession(example, ListSource(frames * 50, pause_every=50), scenario=OPERATING,
                             elements=20, settings=SETTINGS, record=path)
    seen = threading.Event()

    def update(_):
        seen.set()

    thread = threading.Thread(target=lambda: asyncio.run(session.run(update)))
    thread.start()
    assert seen.wait(30)
    session.stop()
    thread.join(30)
    assert not thread.is_alive() and session.status == "stopped"
    stored = open_store(path)
    assert stored.meta["status"] == "stopped" and 0 < len(stored.time) < len(frames) * 50
    stored.close()


def test_a_recording_opens_as_a_run_of_the_project(example, face, tmp_path):
    """What stage 3 needs and the face did not measure (capacity, the torques) is the estimate's,
    so the recording is a run of the project with its fatigue from the estimated tension."""
    from afc_studio.evaluate.run import evaluate_run
    from afc_studio.evaluate.stored import open_stored_run, stored_run_name

    _, frames = face
    path = tmp_path / "hour.h5"
    session = MonitorSession(example, ListSource(frames), scenario=OPERATING, elements=20,
                             settings=SETTINGS, record=path)
    asyncio.run(session.run())
    stored = open_stored_run(path, example)
    assert stored_run_name(path, stored.meta).startswith("recorded:")
    assert "not measured" in stored.descriptions["head_motor_torque"]
    assert stored.descriptions["head_motor_power"].endswith(", measured")
    evaluated = evaluate_run(stored, example, label=stored_run_name(path, stored.meta))
    assert evaluated.error is None, evaluated.error
    assert evaluated.spectrum is not None and evaluated.summary is not None
    stored.close()


def test_motors_switch_on_when_the_face_says_so(example, face):
    """A monitor started while the face stands waits for each motor's switch-on in the stream:
    4 s of standstill before the start give the same start 4 s later (the motors' speed rises
    at the same time after it, to a sample) and the same tension (within 2 %: the factors'
    random walk went on through the 4 s)."""
    _, frames = face
    still = [Frame(0.01 * k, {n: 0.0 for n in frames[0].values}) for k in range(400)]
    later = [Frame(f.time_s + 4.0, f.values) for f in frames[:1500]]
    direct, waited = _run(example, frames[:1500]), _run(example, [*still, *later])

    def started(estimates: list[Estimate], drive: str) -> float:
        times = np.concatenate([e.model_times_s for e in estimates])
        speed = np.concatenate([e.predicted[f"{drive}_motor_speed"] for e in estimates])
        return float(times[np.argmax(speed > 100.0)])

    for drive in ("head", "tail"):
        assert started(waited, drive) - started(direct, drive) == pytest.approx(4.0, abs=0.011)
    first = np.concatenate([e.tension_kN for e in direct])
    second = np.concatenate([e.tension_kN for e in waited])[400:]
    assert np.sqrt(np.mean((second - first) ** 2)) < 0.02 * np.abs(first).mean()


def test_joining_a_running_face_starts_from_the_run_s_steady_state(example, face):
    """Frames from 30 s on (the face long running): the model joins after its own start-up and
    its tension at the head is within 5 % of the truth's within 5 s."""
    truth, frames = face
    estimates = _run(example, frames[3000:])
    late = [e for e in estimates if e.times_s[0] >= 35.0]
    assert late
    times = np.concatenate([e.times_s for e in late])
    estimate = np.concatenate([e.tension_kN[:, 0] for e in late])[times <= truth.time[-1]]
    true = truth.signals["tension"][np.searchsorted(truth.time, times[times <= truth.time[-1]] - 1e-9), 0]
    assert np.sqrt(np.mean((estimate - true) ** 2)) < 0.05 * true.mean()


def test_a_recording_with_dropped_values_reads_as_a_measured_table(example, face, tmp_path):
    """Samples not measured are NaN in the recording and left out of it read as a calibration's
    measured table (the resampling bridges them); the stream's end is the recording's."""
    from afc_studio.calibrate.measured import read_table

    _, frames = face
    dropped = [Frame(f.time_s, {**f.values, "head_motor_power": math.nan}, {"head_motor_power": "NaN"})
               if 500 <= k < 600 else f for k, f in enumerate(frames[:1000])]
    path = tmp_path / "gappy.h5"
    asyncio.run(MonitorSession(example, ListSource(dropped), scenario=OPERATING, elements=20,
                               settings=SETTINGS, record=path).run())
    stored = open_store(path)
    power = stored.signals["head_motor_power"][:]
    assert len(power) == 1000 and np.isnan(power[500:600]).all() and np.isfinite(power[:500]).all()
    stored.close()
    table = read_table(path)
    assert len(table.data) == 900 and np.isfinite(table.data).all()


def test_without_a_named_scenario_a_taut_face_is_watched_taut(example, face):
    """The default operating scenario is the first pretensioned one without a jam or trips:
    the example's start-pretension-190, not its slack start-pretension-0, which mistakes the
    take-up of a taut face's start for a jam (docs/monitor.md)."""
    assert operating_scenario(example).name == OPERATING
    _, frames = face
    estimator = Estimator(example, None, 20, SETTINGS)
    estimates = [e for item in frames for e in estimator.push(item)] + estimator.flush()
    assert estimates and not any(e.jam for e in estimates)
    slack = Estimator(example, "start-pretension-0", 20, SETTINGS)
    assert any(e.jam for item in frames for e in slack.push(item))  # what the old default did
