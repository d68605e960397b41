"""The monitor over the network: a hidden truth served by the replay server on 127.0.0.1, and a
server restarted mid-stream.

The face: the example's empty start with feed from 20 s, friction +20 %, a surge, a jam at
25.3 s at 152 m along the face (shorter than test_hidden_truth.py's, to keep the suite quick),
its drive signals with 1 % noise on power and 0.2 % on speed written to a CSV and published by
:class:`~afc_studio.monitor.server.ReplayServer` at three times real time. The monitor reads it
through :class:`~afc_studio.monitor.opcua.OpcUaSource` with the mapping the server writes.
"""

from __future__ import annotations

import asyncio

import numpy as np
import pytest

from afc_studio.monitor import experiment as ex
from afc_studio.monitor.estimator import EstimatorSettings
from afc_studio.monitor.mapping import load_mapping
from afc_studio.monitor.opcua import OpcUaSource
from afc_studio.monitor.replay import ReplaySource
from afc_studio.monitor.server import ReplayServer, write_client_mapping
from afc_studio.monitor.session import MonitorSession

OPERATING = "start-empty-then-load"


def _face(example, tmp_path, hidden, operating, n):
    truth = ex.run_truth(example, example.scenario(operating), hidden, n)
    signals = ex.measured_signals(truth, example.drive_names)
    path = ex.write_frames_csv(tmp_path / "face.csv", ex.noisy_frames(truth, signals), signals,
                               example.drive_names)
    return truth, path


def test_the_hidden_truth_through_the_replay_server(example, endpoint, tmp_path, run, until):
    """Every sample arrives and the network changes nothing: the estimate over OPC UA is the
    estimate of the same file read directly (so test_hidden_truth.py's tolerances hold for it);
    the jam alarm comes within 0.5 s of the jam's onset, with its place."""
    hidden = ex.HiddenTruth(surges=((21.0, 3.0, 1.8),), jam_time_s=25.3, duration_s=28.0)
    truth, path = _face(example, tmp_path, hidden, OPERATING, 50)
    updates = []

    async def scenario() -> MonitorSession:
        # Three times real time: the server shares this process (and its one interpreter) with
        # the monitor and its recording; the client's queues hold 5 s of samples for a stall.
        server = ReplayServer(path, endpoint, speed=3.0, drives=example.drive_names)
        await server.start()
        write_client_mapping(server, tmp_path / "face.toml")
        source = OpcUaSource(load_mapping(tmp_path / "face.toml", example.drive_names),
                             drives=example.drive_names)
        session = MonitorSession(example, source, scenario=OPERATING, elements=50,
                                 record=tmp_path / "monitored.h5", origin=endpoint)
        monitoring = asyncio.create_task(session.run(updates.append))
        await until(lambda: source.status.state == "connected")
        published = await server.run()
        await until(lambda: session.stats.frames >= published, 10.0)
        session.stop()
        await until(lambda: monitoring.done(), 10.0)
        await server.stop()
        assert published == len(truth.time)
        return session

    session = run(scenario(), timeout_s=90.0)
    assert session.stats.gaps == 0 and session.stats.frames == len(truth.time)
    direct = MonitorSession(example, ReplaySource(path, 0.0, drives=example.drive_names),
                            scenario=OPERATING, elements=50)
    alone = []
    asyncio.run(direct.run(alone.append))
    over = np.concatenate([u.estimate.tension_kN for u in updates])
    read = np.concatenate([u.estimate.tension_kN for u in alone])
    assert over.shape == read.shape
    np.testing.assert_allclose(over, read, rtol=1e-9, atol=1e-9)
    result = ex.compare(truth, [u.estimate for u in updates], hidden)
    assert result.jam_detected_s is not None
    assert 0 <= result.jam_detected_s - hidden.jam_time_s <= 0.5
    volume = truth.meta["loop_length_m"] / 50
    assert result.jam_place_m == pytest.approx(truth.meta["jam_place_m"], abs=volume)
    jams = [e for u in updates for e in u.events if e.alarm == "jam" and e.state == "raised"]
    assert len(jams) == 1 and jams[0].time_s - hidden.jam_time_s <= 0.5
    assert max(result.rms_running.values()) < 0.02  # before the jam, through the network


def test_a_server_restarted_mid_stream(example, endpoint, tmp_path, run, until):
    """The server goes down for a while mid-stream: the client reconnects, the gap is marked
    (a signal-loss alarm), the model runs on through it, and after it the estimate is back:
    the head's tension within 5 % of the face's steady value."""
    hidden = ex.HiddenTruth(surges=(), jam_time_s=None, duration_s=32.0)
    truth, path = _face(example, tmp_path, hidden, "start-pretension-190", 20)
    updates, gaps = [], []

    async def scenario() -> None:
        first = ReplayServer(path, endpoint, speed=4.0, drives=example.drive_names)
        second = ReplayServer(path, endpoint, speed=4.0, start_s=19.0, drives=example.drive_names)
        await second.prepare()
        await first.start()
        write_client_mapping(first, tmp_path / "face.toml")
        source = OpcUaSource(load_mapping(tmp_path / "face.toml"), drives=example.drive_names,
                             backoff_s=(0.1, 0.4))
        session = MonitorSession(example, source, scenario="start-pretension-190", elements=20,
                                 settings=EstimatorSettings(members=8))
        monitoring = asyncio.create_task(session.run(updates.append, lambda g, ev: gaps.append((g, ev))))
        await until(lambda: source.status.state == "connected")
        publishing = asyncio.create_task(first.run())
        await until(lambda: session.stats.frames >= 1500, 20.0)  # 15 s
        await first.stop()
        await publishing
        before = session.stats.frames
        await until(lambda: source.status.state == "reconnecting")
        await asyncio.sleep(0.5)
        await second.start()
        published = await second.run()
        # What the second server published before the client was back is not seen (4 s of
        # the recording allowed: the back-off's 0.4 s at four times real time and more).
        await until(lambda: session.stats.frames >= before + published - 400, 10.0)
        session.stop()
        await until(lambda: monitoring.done(), 10.0)
        await second.stop()

    run(scenario(), timeout_s=60.0)
    # The outage is the first gap (at four times real time in one process, a later publish may
    # come late enough to leave a short gap of its own: it is marked too).
    gap, events = gaps[0]
    assert "reconnected" in gap.reason and events[0].alarm == "signal_loss"
    after = [u.estimate for u in updates if u.estimate.times_s[0] > gap.end_s + 5.0]
    assert len(after) > 50
    head = np.concatenate([e.tension_kN[:, 0] for e in after])
    steady = truth.signals["tension"][truth.time > 20.0, 0].mean()
    assert abs(head.mean() / steady - 1) < 0.05
