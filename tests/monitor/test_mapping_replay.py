"""The mapping file and the replay source (no server)."""

from __future__ import annotations

import asyncio
import math
from pathlib import Path

import numpy as np
import pytest

from afc_studio.engine.result import SimulationResult
from afc_studio.engine.store import StoreWriter
from afc_studio.monitor.frames import Frame, Gap
from afc_studio.monitor.mapping import MappingError, load_mapping, write_mapping
from afc_studio.monitor.replay import ReplayError, ReplaySource

GOOD = """[source]
endpoint = "opc.tcp://10.0.0.5:4840/face/"
sampling_interval_ms = 10
security = "Basic256Sha256_SignAndEncrypt"
certificate = "pki/monitor-cert.pem"
private_key = "pki/monitor-key.pem"
user_env = "FACE_USER"
password_env = "FACE_PASSWORD"

[[signal]]
node = "ns=2;s=Drives.head.motor_power"
signal = "head_motor_power"
unit = "W"
scale = 2.0
min = 0
max = 1e6

[[signal]]
node = "ns=2;s=Tensioner.cylinder_pressure"
signal = "tail_cylinder_pressure"
unit = "MPa"
"""


def _file(tmp_path: Path, text: str) -> Path:
    path = tmp_path / "face.toml"
    path.write_text(text, encoding="utf-8")
    return path


def test_a_mapping_loads_converts_and_writes_back(tmp_path):
    mapping = load_mapping(_file(tmp_path, GOOD), drives=("head", "tail"))
    power, pressure = mapping.signals
    assert mapping.factor(power) == pytest.approx(1e-3) and mapping.factor(pressure) == pytest.approx(10.0)
    assert mapping.file("certificate") == (tmp_path / "pki" / "monitor-cert.pem").resolve()
    copy = tmp_path / "copy" / "face.toml"
    copy.parent.mkdir()
    write_mapping(mapping.settings, copy)
    assert load_mapping(copy).settings == mapping.settings


@pytest.mark.parametrize(("change", "names"), [
    (('password_env = "FACE_PASSWORD"', 'password = "hunter2"'), ["source.password", "no password"]),
    (('unit = "MPa"', 'unit = "MPa"\nsecret = "x"'), ["signal[1].secret", "no password"]),
    (('password_env = "FACE_PASSWORD"', 'password_env = "hunter 2"'),
     ["source.password_env = (not shown)", "NAME of an environment variable"]),
    (("sampling_interval_ms = 10", "sampling_interval_ms = 0"),
     ["source.sampling_interval_ms = 0", "allowed ≥ 1 and ≤ 60000 ms"]),
    (('unit = "W"', 'unit = "bar"'), ["signal[0].unit", "a pressure in bar cannot give kW"]),
    (('signal = "head_motor_power"', 'signal = "middle_motor_power"'),
     ["signal[0].signal", "the project's drives are head, tail"]),
    (('node = "ns=2;s=Drives.head.motor_power"', 'node = "Drives.head"'),
     ["signal[0].node", "not an OPC UA node id"]),
    (("max = 1e6", "max = -1"), ["signal[0].min = 0", "must be below max"]),
    (('certificate = "pki/monitor-cert.pem"', 'certificate = "../elsewhere.pem"'),
     ["source.certificate", "leads out of the mapping's folder"]),
    (('signal = "tail_cylinder_pressure"', 'signal = "head_motor_power"'), ["mapped twice"]),
    (("scale = 2.0", "scale = true"), ["signal[0].scale = true"]),
])
def test_bad_mappings_name_the_field(tmp_path, change, names):
    with pytest.raises(MappingError) as error:
        load_mapping(_file(tmp_path, GOOD.replace(*change)), drives=("head", "tail"))
    message = str(error.value)
    assert all(name in message for name in names), message
    assert "hunter" not in message


def test_a_mapping_must_be_a_small_regular_file(tmp_path):
    with pytest.raises(MappingError, match="a folder"):
        load_mapping(tmp_path)
    big = tmp_path / "big.toml"
    big.write_bytes(b"#" * 2_000_000)
    with pytest.raises(MappingError, match="larger than"):
        load_mapping(big)


def _frames(source: ReplaySource) -> list[Frame | Gap]:
    async def collect() -> list[Frame | Gap]:
        return [item async for item in source.frames()]

    return asyncio.run(asyncio.wait_for(collect(), 10))


def test_measured_file_replays_in_model_units(tmp_path):
    path = tmp_path / "logged.csv"
    path.write_text("Zeit [s];head_motor_power [W];head_motor_speed [rad/s];oil_temp [C]\n"
                    "0,0;1000;10;40\n0,01;2000;20;40\n0,02;3000000;30;41\n0,5;4000;40;41\n",
                    encoding="utf-8")
    source = ReplaySource(path, speed=math.inf, limits={"head_motor_power": (0.0, 1000.0)})
    assert source.signals == ["head_motor_power", "head_motor_speed"]
    assert source.skipped == ["oil_temp [C]"]
    items = _frames(source)
    frames = [i for i in items if isinstance(i, Frame)]
    assert [f.time_s for f in frames] == [0.0, 0.01, 0.02, 0.5]
    assert frames[0].values == {"head_motor_power": 1.0, "head_motor_speed": pytest.approx(10 * 30 / math.pi)}
    assert "head_motor_power" not in frames[2].values
    assert "above the allowed max 1000 kW" in frames[2].flags["head_motor_power"]
    gap = next(i for i in items if isinstance(i, Gap))
    assert (gap.start_s, gap.end_s) == (0.02, 0.5) and "no samples for 0.48 s" in gap.reason
    assert items.index(gap) == 3


def test_replay_is_paced_at_the_speed_asked(tmp_path):
    path = tmp_path / "run.csv"
    path.write_text("time [s],head_motor_power [kW]\n"
                    + "".join(f"{k * 0.01:.2f},{k}\n" for k in range(41)), encoding="utf-8")

    async def timed(speed: float) -> float:
        loop = asyncio.get_running_loop()
        start = loop.time()
        async for _item in ReplaySource(path, speed=speed).frames():
            pass
        return loop.time() - start

    assert 0.38 < asyncio.run(timed(1.0)) < 0.8
    assert asyncio.run(timed(4.0)) < 0.3


def _store(path: Path, time: np.ndarray, power: np.ndarray) -> Path:
    writer = StoreWriter(path, {"scenario": "logged"})
    writer.append(SimulationResult(time, {"head_motor_power": power, "tension": np.zeros((len(time), 4))},
                                   {"head_motor_power": "kW", "tension": "kN"},
                                   {"head_motor_power": "", "tension": ""}))
    writer.close({"scenario": "logged"})
    return path


def test_store_replays_its_scalar_signals_with_nan_flagged_and_clock_jumps(tmp_path):
    time = np.array([0.0, 0.01, 0.02, 0.03, 0.015, 0.025])
    power = np.array([1.0, np.nan, 3.0, 4.0, 5.0, 6.0])
    source = ReplaySource(_store(tmp_path / "run.afcrun.h5", time, power), speed=0)
    assert source.signals == ["head_motor_power"] and source.skipped == ["tension"]
    items = _frames(source)
    frames = [i for i in items if isinstance(i, Frame)]
    assert frames[1].values == {} and "not a finite number" in frames[1].flags["head_motor_power"]
    gap = next(i for i in items if isinstance(i, Gap))
    assert "went back by 0.015 s" in gap.reason and gap.start_s == pytest.approx(0.03)
    assert [round(f.time_s, 6) for f in frames] == [0.0, 0.01, 0.02, 0.03, 0.04, 0.05]
    assert [f.values.get("head_motor_power") for f in frames[4:]] == [5.0, 6.0]


def test_replay_refuses_what_it_cannot_play(tmp_path):
    path = tmp_path / "run.csv"
    path.write_text("time [s],belt [kW]\n0,1\n0.01,2\n", encoding="utf-8")
    with pytest.raises(ReplayError, match="no column names a signal the face measures"):
        ReplaySource(path)
    path.write_text("time [s],head_motor_power [kW]\n0,1\n0.01,2\n", encoding="utf-8")
    with pytest.raises(ReplayError, match="no signal 'tail_motor_power'"):
        ReplaySource(path, signals=["tail_motor_power"])
    with pytest.raises(ReplayError, match="speed"):
        ReplaySource(path, speed=-1)
