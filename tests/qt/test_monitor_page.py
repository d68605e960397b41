"""The Monitor page on a stream of its own: a short run (14 s) of the example's jam with couplers at
n = 20, with the transducers' noise, handed over frame by frame as a source would (no OPC UA
client or replay module needed). The page starts a session, its plots fill, the jam appears in
the alarm list, Stop ends the session and the recording opens as a store."""

from __future__ import annotations

import asyncio
from collections.abc import AsyncIterator

import numpy as np
import pytest

from afc_studio import paths
from afc_studio.engine.simulation import Simulation
from afc_studio.engine.store import open_store
from afc_studio.monitor.experiment import measured_signals, noisy_frames
from afc_studio.monitor.frames import Frame, Gap
from afc_studio.project import load_project
from afc_studio.project.model import Project
from afc_studio.qt.monitor_sources import OPCUA, REPLAY, SourceChoice

JAM_S = 10.0


class FrameSource:
    """Frames handed over as a source yields them, ``pause_s`` apart (s of wall time), at real
    time (10 ms apart) from stream time ``slow_from_s`` on: the session is still running when
    the test looks at what came before."""

    def __init__(self, frames: list[Frame | Gap], pause_s: float = 0.0,
                 slow_from_s: float = float("inf")) -> None:
        self.items, self.pause_s, self.slow_from_s = frames, pause_s, slow_from_s
        self.closed = False

    async def frames(self) -> AsyncIterator[Frame | Gap]:
        for k, item in enumerate(self.items):
            if self.closed:
                return
            if isinstance(item, Frame) and item.time_s >= self.slow_from_s:
                await asyncio.sleep(0.01)
            elif self.pause_s:
                await asyncio.sleep(self.pause_s)
            elif k % 50 == 0:
                await asyncio.sleep(0)
            yield item

    async def close(self) -> None:
        self.closed = True


@pytest.fixture(scope="module")
def jam_project() -> Project:
    """The example with its jam with couplers cut to 14 s, the jam at 10 s."""
    data = load_project(paths.example_project()).model_dump()
    for scenario in data["scenarios"]:
        if scenario["name"] == "jam-with-couplers":
            scenario["duration_s"] = 14.0
            scenario["jam"]["time_s"] = JAM_S
    return Project.model_validate(data)


@pytest.fixture(scope="module")
def jam_frames(jam_project) -> list[Frame | Gap]:
    result = Simulation(jam_project, "jam-with-couplers", 20).run_to_end()
    frames: list[Frame | Gap] = list(noisy_frames(result, measured_signals(result, jam_project.drive_names)))
    return frames


def monitor_page(make_window, project, tmp_path):
    window = make_window(project)
    window.navigator.setCurrentRow(4)
    page = window.monitor_page
    assert window.pages.currentWidget() is page
    dummy = tmp_path / "stream.csv"  # the replay field must name a file; the test's source is used
    dummy.write_text("time_s\n0\n")
    page.kind.setCurrentIndex(page.kind.findData(REPLAY))
    page.replay_file.setText(str(dummy))
    page.elements.setText("20")
    page.members.setText("4")
    return window, page


def test_the_page_monitors_a_jam_and_records_it(make_window, jam_project, jam_frames, tmp_path,
                                                qtbot) -> None:
    window, page = monitor_page(make_window, jam_project, tmp_path)
    chosen: list[SourceChoice] = []

    def factory(choice: SourceChoice, project: Project) -> FrameSource:
        chosen.append(choice)
        return FrameSource(jam_frames, pause_s=0.002, slow_from_s=JAM_S)  # 5× real time, then 1×

    page.source_factory = factory
    record = tmp_path / "watch.h5"
    page.record.setChecked(True)
    page.record_path.setText(str(record))
    assert page.start()
    assert page.running and not page.start_button.isEnabled() and page.stop_button.isEnabled()
    assert window.navigator.item(4).text().splitlines()[0] == "5  Monitor"
    qtbot.waitUntil(lambda: page.history is not None and page.history.windows > 20, timeout=60_000)
    assert chosen[0].kind == REPLAY and chosen[0].speed == 1.0
    # The plots fill: measured and model power of both drives, the tension with its band.
    x, y = page.plots._curves["measured:head_motor_power"].getData()
    assert x is not None and len(x) > 50 and np.nanmax(y) > 10.0
    _x, model = page.plots._curves["model:tail_motor_power"].getData()
    assert model is not None and np.isfinite(model).any()
    low, high = page.plots._bands["tension:head"]
    assert np.all(high.getData()[1] >= low.getData()[1])
    assert "Friction factor" in page.readouts.text()
    assert "frames" in page.status.text() and "latency" in page.status.text()
    # The jam comes through the alarm list, highlighted while active.
    qtbot.waitUntil(lambda: "jam" in page.active_alarms, timeout=60_000)
    assert page.running, "the stream goes on after the jam: Stop ends it"
    row = next(r for r in range(page.alarms.rowCount()) if page.alarms.item(r, 1).text() == "Jam")
    assert page.alarms.item(row, 2).text() == "raised"
    assert page.alarms.item(row, 3).text().startswith("Jam")
    assert page.alarms.item(row, 0).background().color().name() == "#fdecea"
    time_s = float(page.alarms.item(row, 0).text())
    assert JAM_S < time_s < JAM_S + 2.0
    # The place follows (the search runs beside the stream): in the readouts and on the profile.
    qtbot.waitUntil(lambda: "m along the loop from the head, since" in page.readouts.text(),
                    timeout=30_000)
    assert page.plots.jam_line.isVisible()

    page.stop_button.click()
    qtbot.waitUntil(lambda: not page.running, timeout=20_000)
    assert page.status.text().startswith("Stopped")
    assert str(record) in page.status.text()
    assert page.start_button.isEnabled() and not page.stop_button.isEnabled()
    assert window.navigator.item(4).data(256) == "done"
    stored = open_store(record)
    try:
        assert stored.meta["status"] == "stopped" and stored.meta["source"] == "monitor recording"
        assert stored.elements == 20 and len(stored) > 1000
        assert stored.time[-1] > JAM_S
    finally:
        stored.close()
    # The recording is offered to stage 3, which evaluates it as a run.
    assert page.open_button.isVisible() and page.recording == record
    page.open_button.click()
    assert window.pages.currentWidget() is window.stage3
    qtbot.waitUntil(lambda: any(name.startswith("recorded:") for name in window.session.runs),
                    timeout=60_000)
    run = window.session.current_run
    assert run is not None and run.result.meta["source"] == "monitor recording"


def test_closing_the_window_stops_the_session_and_keeps_the_recording(
        make_window, jam_project, jam_frames, tmp_path, qtbot) -> None:
    window, page = monitor_page(make_window, jam_project, tmp_path)
    page.source_factory = lambda choice, project: FrameSource(jam_frames, pause_s=0.01)
    record = tmp_path / "closed.h5"
    page.record.setChecked(True)
    page.record_path.setText(str(record))
    assert page.start()
    qtbot.waitUntil(lambda: page.history is not None and page.history.windows > 5, timeout=60_000)
    window.document.undo_stack.setClean()  # no question about unsaved changes
    window.close()
    assert not page.running
    stored = open_store(record)
    try:
        assert stored.meta["status"] == "stopped" and len(stored) > 0
    finally:
        stored.close()


def test_opening_another_project_stops_the_session(make_window, jam_project, jam_frames, example,
                                                   tmp_path, qtbot) -> None:
    window, page = monitor_page(make_window, jam_project, tmp_path)
    page.source_factory = lambda choice, project: FrameSource(jam_frames, pause_s=0.01)
    assert page.start()
    qtbot.waitUntil(lambda: page.history is not None and page.history.windows > 2, timeout=60_000)
    window.session.load(example, None)
    qtbot.waitUntil(lambda: not page.running, timeout=20_000)
    assert page.status.text().startswith("Stopped")


@pytest.mark.parametrize(("field", "text", "named"), [
    ("members", "200", "Ensemble members = 200: out of range; allowed: a whole number from 2 to 64"),
    ("members", "many", "Ensemble members = 'many': not a whole number"),
    ("elements", "21", "Control volumes n = 21: out of range; allowed: an even whole number from 8 to 2000"),
])
def test_a_bad_input_is_refused_naming_the_field(make_window, jam_project, tmp_path, field, text,
                                                 named) -> None:
    _window, page = monitor_page(make_window, jam_project, tmp_path)
    page.source_factory = lambda choice, project: pytest.fail("no session may start")
    getattr(page, field).setText(text)
    assert not page.start()
    assert not page.running
    assert page.message.isVisible() and page.message.text().startswith(named)
    assert "#c62828" in getattr(page, field).styleSheet()


def test_a_missing_file_and_a_bad_endpoint_are_named(make_window, jam_project, tmp_path) -> None:
    _window, page = monitor_page(make_window, jam_project, tmp_path)
    page.replay_file.setText(str(tmp_path / "nowhere.csv"))
    assert not page.start()
    assert page.message.text().startswith("Recording = ") and "no such file" in page.message.text()
    page.kind.setCurrentIndex(page.kind.findData(OPCUA))
    assert page.endpoint.isVisible() and not page.replay_file.isVisible()
    page.endpoint.setText("http://face:4840")
    assert not page.start()
    assert page.message.text().startswith("Endpoint URL = 'http://face:4840'")
    page.kind.setCurrentIndex(page.kind.findData(REPLAY))
    page.replay_file.setText(str(tmp_path / "stream.csv"))
    page.record.setChecked(True)
    page.record_path.setText(str(tmp_path / "watch.csv"))
    assert not page.start()
    assert page.message.text().startswith("Recording file = ") and ".h5" in page.message.text()


def test_a_source_that_cannot_be_made_is_reported(make_window, jam_project, tmp_path, qtbot) -> None:
    _window, page = monitor_page(make_window, jam_project, tmp_path)

    def refuse(choice: SourceChoice, project: Project) -> FrameSource:
        raise ValueError(f"{choice.file}: no column names a signal the face measures")

    page.source_factory = refuse
    assert page.start()
    qtbot.waitUntil(lambda: not page.running, timeout=20_000)
    assert page.status.text().startswith("The monitor stopped: ")
    assert "no column names a signal" in page.status.text()
    assert page.start_button.isEnabled()


def test_a_session_goes_on_across_a_language_switch(make_window, jam_project, jam_frames, tmp_path,
                                                    qtbot) -> None:
    from afc_studio.qt import preferences

    window, page = monitor_page(make_window, jam_project, tmp_path)
    page.source_factory = lambda choice, project: FrameSource(jam_frames, pause_s=0.002, slow_from_s=JAM_S)
    assert page.start()
    qtbot.waitUntil(lambda: "jam" in page.active_alarms, timeout=60_000)
    shown = page.history.windows
    try:
        window.guide.change_language(preferences.CHINESE)
        rebuilt = window.monitor_page
        assert rebuilt is not page and rebuilt.running
        assert rebuilt.stop_button.text() == "停止" and rebuilt.elements.text() == "20"
        assert window.navigator.item(4).text().splitlines()[0] == "5  在线监测"
        # The alarms so far, in Chinese, the jam still highlighted; the plots go on filling.
        assert rebuilt.active_alarms == page.active_alarms
        assert any(rebuilt.alarms.item(r, 1).text() == "卡链" for r in range(rebuilt.alarms.rowCount()))
        qtbot.waitUntil(lambda: rebuilt.history.windows > shown + 5, timeout=30_000)
        rebuilt.stop()
        qtbot.waitUntil(lambda: not rebuilt.running, timeout=20_000)
        assert rebuilt.status.text().startswith("已停止")
    finally:
        preferences.install_language(preferences.ENGLISH)


def test_a_bug_in_the_session_shows_its_last_line_not_its_traceback(make_window, jam_project, tmp_path,
                                                                    qtbot) -> None:
    _window, page = monitor_page(make_window, jam_project, tmp_path)

    def broken(choice: SourceChoice, project: Project) -> FrameSource:
        raise RuntimeError("the source broke")  # not an expected error: tasks.py sends its traceback

    page.source_factory = broken
    assert page.start()
    qtbot.waitUntil(lambda: not page.running, timeout=20_000)
    assert page.status.text() == "The monitor stopped: RuntimeError: the source broke"
    assert page.status.toolTip().startswith("Traceback")
