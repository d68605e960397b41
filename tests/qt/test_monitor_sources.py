"""The Monitor page's sources: a recording replayed (CSV and result store) through
:func:`make_source`, and the OPC UA choice refused clearly while this installation has no
client."""

from __future__ import annotations

import asyncio
import math
import time

import numpy as np
import pytest

from afc_studio.engine.simulation import Simulation
from afc_studio.monitor.frames import Frame
from afc_studio.qt import monitor_sources
from afc_studio.qt.monitor_sources import OPCUA, REPLAY, SourceChoice, SourceUnavailableError, make_source


def collect(source) -> list:
    async def run() -> list:
        items = [item async for item in source.frames()]
        await source.close()
        return items

    return asyncio.run(run())


def test_a_measured_csv_is_replayed_at_real_time_with_its_signals(example, tmp_path) -> None:
    path = tmp_path / "face.csv"
    path.write_text("time [s];head_motor_power [kW];tail_sprocket_speed [r/min];Öltemperatur [°C]\n"
                    "0,00;500,0;28,1;40\n0,10;502,0;28,2;40\n0,20;505,5;28,3;41\n", encoding="utf-8")
    source = make_source(SourceChoice(REPLAY, file=path, speed=1.0), example)
    started = time.monotonic()
    frames = collect(source)
    assert time.monotonic() - started >= 0.2  # the last sample came when its time came
    assert all(isinstance(f, Frame) for f in frames)
    assert [f.time_s for f in frames] == [0.0, 0.1, 0.2]
    assert frames[0].values == {"head_motor_power": 500.0, "tail_sprocket_speed": 28.1}
    if isinstance(source, monitor_sources.FileReplay):
        assert source.skipped == ["Öltemperatur [°C]"]


def test_a_result_store_is_replayed_with_its_drive_signals(example, tmp_path) -> None:
    store = tmp_path / "run.h5"
    Simulation(example, "start-pretension-0", 20, store=store).run_to_end()
    source = make_source(SourceChoice(REPLAY, file=store, speed=0.0), example)
    frames = collect(source)
    times = np.array([f.time_s for f in frames])
    assert len(times) > 1000 and np.all(np.diff(times) > 0)
    assert {"head_motor_power", "tail_sprocket_speed"} <= set(frames[-1].values)
    assert "tension" not in frames[-1].values  # a run's tension is what the monitor estimates


def test_a_recording_of_the_wrong_kind_is_refused_naming_it(example, tmp_path) -> None:
    text = tmp_path / "notes.docx"
    text.write_text("x")
    with pytest.raises(ValueError, match=r"Recording = .*notes\.docx: unknown kind of file '\.docx'"):
        monitor_sources.FileReplay(text, 1.0, tuple(example.drive_names))
    csv = tmp_path / "other.csv"
    csv.write_text("time_s,oil_temperature\n0,40\n1,41\n")
    with pytest.raises(ValueError, match="no column names a signal the face measures"):
        monitor_sources.FileReplay(csv, 1.0, tuple(example.drive_names))
    with pytest.raises(ValueError, match="Replay speed = inf"):
        monitor_sources.FileReplay(csv, math.inf, tuple(example.drive_names))


def test_the_opcua_choice_says_when_it_is_not_available(example, tmp_path, monkeypatch) -> None:
    absent = {"afc_studio.monitor.opcua", "afc_studio.monitor.mapping"}
    real = monitor_sources._module
    monkeypatch.setattr(monitor_sources, "_module", lambda name: None if name in absent else real(name))
    assert not monitor_sources.opcua_available()
    mapping = tmp_path / "face.toml"
    mapping.write_text('[source]\nendpoint = "opc.tcp://face:4840"\n')
    with pytest.raises(SourceUnavailableError, match="no OPC UA client yet; choose Replay"):
        make_source(SourceChoice(OPCUA, mapping=mapping), example)
