"""The worker on its own: paced chunks, the same numbers as a headless run, supersession."""

from __future__ import annotations

import time

import numpy as np
import pytest

from afc_studio.engine.simulation import simulate
from afc_studio.engine.store import StoredResult
from afc_studio.qt.run_store import runs_folder
from afc_studio.qt.worker import RunController


@pytest.mark.slow
def test_paced_chunks_join_to_the_headless_result(qtbot, short_project):
    controller = RunController()
    arrivals: list[float] = []
    pieces = []
    controller.chunk.connect(lambda c: (arrivals.append(time.perf_counter()), pieces.append(c)))
    with qtbot.waitSignal(controller.finished, timeout=60_000) as finished:
        controller.start(short_project, "start-pretension-190", playback_s=1.0)
    result = finished.args[0].result
    expected = simulate(short_project, "start-pretension-190")
    np.testing.assert_array_equal(result.time, expected.time)
    np.testing.assert_array_equal(result["tension"], expected["tension"])
    joined = np.concatenate([p.time for p in pieces])
    np.testing.assert_array_equal(joined, expected.time)  # every sample once, in order
    wall = arrivals[-1] - arrivals[0]
    assert 0.7 < wall < 3.0  # shown over about the playback time, not in one burst
    assert len(pieces) >= 8  # ~10 updates a second
    controller.shutdown()


def test_starting_a_run_cancels_the_one_before(qtbot, short_project):
    controller = RunController()
    cancelled, finished = [], []
    controller.cancelled.connect(cancelled.append)
    controller.finished.connect(finished.append)
    controller.start(short_project, "start-pretension-0", playback_s=20.0)
    qtbot.waitSignal(controller.chunk, timeout=30_000).wait()
    with qtbot.waitSignal(controller.finished, timeout=60_000):
        controller.start(short_project, "start-pretension-200", playback_s=0.0)
    assert [r.result.meta["scenario"] for r in finished] == ["start-pretension-200"]
    assert cancelled == []  # the superseded run's end is not news
    qtbot.waitUntil(lambda: len(list(runs_folder().iterdir())) == 1, timeout=10_000)
    assert list(runs_folder().iterdir()) == [finished[0].result.path]  # the superseded run's store went
    controller.shutdown()


def test_failure_names_the_problem(qtbot, short_project):
    controller = RunController()
    with qtbot.waitSignal(controller.failed, timeout=30_000) as failed:
        controller.start(short_project, "no such scenario")
    message, result = failed.args
    assert "no such scenario" in message and result is None
    controller.shutdown()


def test_a_gui_run_streams_to_a_store_of_its_own(qtbot, short_project):
    controller = RunController()
    with qtbot.waitSignal(controller.finished, timeout=60_000) as finished:
        controller.start(short_project, "start-pretension-190", playback_s=0.0)
    result = finished.args[0].result
    assert isinstance(result, StoredResult) and result.path.parent == runs_folder()
    scenario = short_project.scenario("start-pretension-190")
    assert result.meta["status"] == "finished"
    assert len(result) == round(scenario.duration_s / scenario.output_interval_s) + 1
    assert finished.args[0].summary is not None  # computed online while it streamed
    controller.shutdown()


def test_cancel_during_playback_keeps_the_samples_shown(qtbot, short_project):
    controller = RunController()
    shown: list[float] = []
    controller.chunk.connect(lambda c: shown.append(float(c.time[-1])))
    controller.start(short_project, "start-pretension-190", playback_s=20.0)
    qtbot.waitUntil(lambda: len(shown) >= 3, timeout=30_000)
    with qtbot.waitSignal(controller.cancelled, timeout=30_000) as cancelled:
        controller.cancel()
    kept = cancelled.args[0].result
    assert kept.meta["status"] == "cancelled" and "cancelled at" in kept.meta["message"]
    assert kept.time[-1] == shown[-1] < 12.0  # what was shown, not what was computed
    assert cancelled.args[0].summary is not None  # evaluated off the GUI thread
    assert not controller.running
    controller.shutdown()
