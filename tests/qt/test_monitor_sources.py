"""The Monitor page's sources as :func:`make_source` makes them from the user's choice: a
recording replayed (a measured CSV at real time, a result store), the OPC UA client on a
mapping file with the page's endpoint, and what is refused, named."""

from __future__ import annotations

import asyncio
import time

import numpy as np
import pytest

from afc_studio.engine.simulation import Simulation
from afc_studio.monitor.frames import Frame
from afc_studio.monitor.opcua import OpcUaSource
from afc_studio.monitor.replay import ReplaySource
from afc_studio.qt.monitor_sources import OPCUA, REPLAY, SourceChoice, make_source

MAPPING = """[source]
endpoint = "opc.tcp://face-controller:4840"

[[signal]]
node = "ns=2;s=Drives.head.motor_power"
signal = "head_motor_power"
unit = "kW"
"""


def collect(source) -> list:
    async def run() -> list:
        items = [item async for item in source.frames()]
        await source.close()
        return items

    return asyncio.run(run())


def test_a_measured_csv_is_replayed_at_real_time(example, tmp_path) -> None:
    path = tmp_path / "face.csv"
    path.write_text("time [s];head_motor_power [kW];tail_sprocket_speed [r/min];Öltemperatur [°C]\n"
                    "0,00;500,0;28,1;40\n0,10;502,0;28,2;40\n0,20;505,5;28,3;41\n", encoding="utf-8")
    source = make_source(SourceChoice(REPLAY, file=path, speed=1.0), example)
    assert isinstance(source, ReplaySource) and source.skipped == ["Öltemperatur [°C]"]
    started = time.monotonic()
    frames = [f for f in collect(source) if isinstance(f, Frame)]
    assert time.monotonic() - started >= 0.19  # the last sample came when its time came
    assert [f.time_s for f in frames] == [0.0, 0.1, 0.2]
    assert frames[0].values == {"head_motor_power": 500.0, "tail_sprocket_speed": 28.1}


def test_a_result_store_is_replayed_with_its_drive_signals(example, tmp_path) -> None:
    store = tmp_path / "run.h5"
    Simulation(example, "start-pretension-0", 20, store=store).run_to_end()
    frames = [f for f in collect(make_source(SourceChoice(REPLAY, file=store, speed=0.0), example))
              if isinstance(f, Frame)]
    times = np.array([f.time_s for f in frames])
    assert len(times) > 1000 and np.all(np.diff(times) > 0)
    assert {"head_motor_power", "tail_sprocket_speed"} <= set(frames[-1].values)
    assert "tension" not in frames[-1].values  # a run's tension is what the monitor estimates


def test_a_recording_without_signals_is_refused_naming_it(example, tmp_path) -> None:
    csv = tmp_path / "other.csv"
    csv.write_text("time_s,oil_temperature\n0,40\n1,41\n")
    with pytest.raises(ValueError, match=r"other\.csv: no column names a signal the face measures"):
        make_source(SourceChoice(REPLAY, file=csv), example)


def test_the_opcua_choice_is_the_mapping_on_the_page_endpoint(example, tmp_path) -> None:
    mapping = tmp_path / "face.toml"
    mapping.write_text(MAPPING, encoding="utf-8")
    source = make_source(SourceChoice(OPCUA, mapping=mapping), example)
    assert isinstance(source, OpcUaSource)
    assert source.mapping.source.endpoint == "opc.tcp://face-controller:4840"
    assert source.status.state == "connecting"  # nothing is connected before the session runs
    other = make_source(SourceChoice(OPCUA, mapping=mapping, endpoint="opc.tcp://10.0.0.7:4841"), example)
    assert other.mapping.source.endpoint == "opc.tcp://10.0.0.7:4841"
    assert other.mapping.signals[0].signal == "head_motor_power"
    with pytest.raises(ValueError, match=r"Endpoint URL: .*endpoint"):
        make_source(SourceChoice(OPCUA, mapping=mapping, endpoint="opc.tcp://a b"), example)
    mapping.write_text(MAPPING.replace("head_motor_power", "head2_motor_power"), encoding="utf-8")
    with pytest.raises(ValueError, match="not a signal the face measures"):
        make_source(SourceChoice(OPCUA, mapping=mapping), example)
