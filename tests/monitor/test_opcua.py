"""The OPC UA client source against the replay server and a scripted face, all on 127.0.0.1."""

from __future__ import annotations

import asyncio
import datetime
import itertools
import logging
import math
from pathlib import Path

import keyring
import keyring.backends.fail
import keyring.backends.null
import pytest
from keyring.backend import KeyringBackend

from afc_studio.monitor.frames import Frame, Gap
from afc_studio.monitor.mapping import load_mapping
from afc_studio.monitor.opcua import OpcUaError, OpcUaSource
from afc_studio.monitor.server import ReplayServer, make_certificate, write_client_mapping

SIGNALS = ["head_motor_power", "head_motor_speed", "head_motor_torque", "head_sprocket_speed",
           "head_stator_current", "tail_motor_power", "tail_motor_speed", "tail_motor_torque",
           "tail_sprocket_speed", "tail_stator_current"]


async def collect(source: OpcUaSource, into: list[Frame | Gap]) -> None:
    async for item in source.frames():
        into.append(item)


def frames_of(items: list[Frame | Gap]) -> list[Frame]:
    return [item for item in items if isinstance(item, Frame)]


async def receive_all(server: ReplayServer, source: OpcUaSource, until) -> list[Frame | Gap]:
    """Everything ``source`` yields while ``server`` (started) publishes its recording once;
    the source is closed after the last sample has come."""
    items: list[Frame | Gap] = []
    task = asyncio.create_task(collect(source, items))
    await until(lambda: source.status.state == "connected")
    published = await server.run()
    await until(lambda: len(frames_of(items)) >= published, 5.0)
    await source.close()
    await task
    return items


def test_replayed_recording_at_100_hz_arrives_whole(recording, endpoint, tmp_path, run, until):
    """1.5 s of ten signals at 100 Hz, published at a 100 ms publishing interval: every
    sample arrives (ten of each node per publish), one frame per time stamp, in model units."""
    path = recording(seconds=1.5)

    async def scenario() -> list[Frame | Gap]:
        server = ReplayServer(path, endpoint)
        await server.start()
        mapping_path = tmp_path / "face.toml"
        write_client_mapping(server, mapping_path)
        source = OpcUaSource(load_mapping(mapping_path))
        items = await receive_all(server, source, until)
        await server.stop()
        assert source.status.state == "closed"
        return items

    items = run(scenario())
    frames = frames_of(items)
    assert not [item for item in items if isinstance(item, Gap)]
    assert len(frames) == 150
    assert all(set(f.values) == set(SIGNALS) and not f.flags for f in frames)
    assert [round(f.time_s, 6) for f in frames] == [round(k / 100, 6) for k in range(150)]
    assert [f.values["tail_stator_current"] for f in frames] == [10.0 * k for k in range(150)]


def test_restarted_server_gives_a_gap_then_frames(recording, endpoint, tmp_path, run, until):
    path = recording(seconds=3.0)

    async def scenario() -> tuple[list[Frame | Gap], OpcUaSource]:
        first = ReplayServer(path, endpoint, loop=True)
        second = ReplayServer(path, endpoint, loop=True)
        await second.prepare()  # loading the address space takes seconds: not during the test
        await first.start()
        write_client_mapping(first, tmp_path / "face.toml")
        source = OpcUaSource(load_mapping(tmp_path / "face.toml"), backoff_s=(0.1, 0.4))
        items: list[Frame | Gap] = []
        task = asyncio.create_task(collect(source, items))
        await until(lambda: source.status.state == "connected")
        publishing = asyncio.create_task(first.run())
        await until(lambda: len(frames_of(items)) >= 30)
        await first.stop()
        await publishing
        await until(lambda: source.status.state == "reconnecting")
        await asyncio.sleep(0.5)  # down for a while: the client retries
        assert source.status.attempts >= 1 and "no server listens" in source.status.last_error
        await second.start()
        publishing = asyncio.create_task(second.run())
        await until(lambda: any(isinstance(i, Gap) for i in items)
                    and isinstance(items[-1], Frame) and len(items) - next(
                        k for k, i in enumerate(items) if isinstance(i, Gap)) > 30)
        await source.close()
        await task
        await second.stop()
        await publishing
        return items, source

    items, source = run(scenario())
    gaps = [(k, item) for k, item in enumerate(items) if isinstance(item, Gap)]
    assert len(gaps) == 1
    k, gap = gaps[0]
    assert "connection lost" in gap.reason and "reconnected after" in gap.reason
    before, after = frames_of(items[:k]), frames_of(items[k + 1:])
    assert gap.start_s == before[-1].time_s and gap.end_s == after[0].time_s
    assert gap.end_s - gap.start_s > 0.5  # the outage
    assert all(b.time_s > a.time_s for a, b in itertools.pairwise(after))
    assert all(len(f.values) == 10 for f in after)
    assert source.status.gaps == 1


def test_missing_node_is_named(face, write_mapping, run):
    async def scenario() -> str:
        server = await face(["power"]).start()
        try:
            path = write_mapping(server.url, {"power": "head_motor_power", "nowhere": "tail_motor_power"})
            with pytest.raises(OpcUaError) as error:
                async for _item in OpcUaSource(load_mapping(path)).frames():
                    pass
            return str(error.value)
        finally:
            await server.stop()

    message = run(scenario())
    assert "ns=2;s=nowhere" in message and "tail_motor_power" in message
    assert "no such node" in message


def test_node_that_holds_no_number_is_named(face, write_mapping, run):
    async def scenario() -> str:
        server = await face(["power"]).start()
        try:
            path = write_mapping(server.url, {"label": "head_motor_power"})
            with pytest.raises(OpcUaError) as error:
                async for _item in OpcUaSource(load_mapping(path)).frames():
                    pass
            return str(error.value)
        finally:
            await server.stop()

    message = run(scenario())
    assert "ns=2;s=label" in message and "String" in message and "not a number" in message


def _stamps(start: datetime.datetime, seconds: list[float]) -> list[datetime.datetime]:
    return [start + datetime.timedelta(seconds=s) for s in seconds]


def _scripted(face, write_mapping, until, samples, signal_extra: str = ""):
    """Frames and gaps a client makes of ``samples`` [(stamp offset s, {node: value})]."""

    async def scenario() -> list[Frame | Gap]:
        server = await face(["power", "speed"]).start()
        path = write_mapping(server.url, {"power": "head_motor_power", "speed": "head_motor_speed"},
                             signal_extra=signal_extra)
        source = OpcUaSource(load_mapping(path))
        items: list[Frame | Gap] = []
        task = asyncio.create_task(collect(source, items))
        await until(lambda: source.status.state == "connected")
        start = datetime.datetime.now(datetime.UTC)
        for offset, values in samples:
            await server.write(start + datetime.timedelta(seconds=offset), values)
            await asyncio.sleep(0.002)
        await until(lambda: len(frames_of(items)) >= len(samples) - 1, 5.0)
        await asyncio.sleep(0.3)
        await source.close()
        await task
        await server.stop()
        return items

    return scenario()


def test_nan_and_out_of_range_values_are_flagged(face, write_mapping, run, until):
    samples = [(k * 0.01, {"power": v, "speed": 100.0 + k}) for k, v in
               enumerate([10.0, math.nan, 20.0, 5000.0, 30.0, -1.0, 40.0])]
    items = run(_scripted(face, write_mapping, until, samples, "min = 0\nmax = 1000"))
    frames = frames_of(items)
    # The last sample waits for a later one of each node, or for the flush: all are there.
    assert len(frames) == len(samples)
    by_time = {round(f.time_s, 3): f for f in frames}
    for k, value in enumerate([10.0, None, 20.0, None, 30.0, None, 40.0]):
        frame = by_time[round(k * 0.01, 3)]
        assert frame.values["head_motor_speed"] == 100.0 + k
        if value is None:
            assert "head_motor_power" not in frame.values
        else:
            assert frame.values["head_motor_power"] == value and not frame.flags
    assert "not a finite number" in by_time[0.01].flags["head_motor_power"]
    assert "above the allowed max 1000" in by_time[0.03].flags["head_motor_power"]
    assert "below the allowed min 0" in by_time[0.05].flags["head_motor_power"]


def test_clock_jump_is_a_gap(face, write_mapping, run, until):
    offsets = [0.0, 0.01, 0.02, 0.03, -5.0, -4.99, -4.98, 10.0, 10.01]
    samples = [(s, {"power": float(k), "speed": float(k)}) for k, s in enumerate(offsets)]
    items = run(_scripted(face, write_mapping, until, samples))
    gaps = [item for item in items if isinstance(item, Gap)]
    assert len(gaps) == 2
    assert "went back by 5.03" in gaps[0].reason and gaps[0].start_s == pytest.approx(0.03)
    assert "no samples for 14.98" in gaps[1].reason
    times = [f.time_s for f in frames_of(items)]
    assert times == sorted(times) and len(times) == len(offsets)
    assert [f.values["head_motor_power"] for f in frames_of(items)] == [float(k) for k in range(9)]


def test_a_node_value_later_than_its_flushed_sample_is_dropped_not_a_clock_jump(
        face, write_mapping, run, until):
    """The speed of the sample at 0.01 s comes after the flush passed that sample on without
    it (a loaded server): it is counted as late and dropped, and no false clock jump follows."""

    async def scenario() -> tuple[list[Frame | Gap], int]:
        server = await face(["power", "speed"]).start()
        path = write_mapping(server.url, {"power": "head_motor_power", "speed": "head_motor_speed"})
        source = OpcUaSource(load_mapping(path))
        items: list[Frame | Gap] = []
        task = asyncio.create_task(collect(source, items))
        await until(lambda: source.status.state == "connected")
        at = _stamps(datetime.datetime.now(datetime.UTC), [0.0, 0.01, 0.02])
        await server.write(at[0], {"power": 1.0, "speed": 1.0})
        await server.write(at[1], {"power": 2.0})
        await until(lambda: len(frames_of(items)) >= 2, 5.0)  # 0.01 s flushed without its speed
        await server.write(at[1], {"speed": 2.0})
        await server.write(at[2], {"power": 3.0, "speed": 3.0})
        await until(lambda: source.status.late >= 1, 5.0)
        await asyncio.sleep(0.3)
        await source.close()
        await task
        await server.stop()
        return items, source.status.late

    items, late = run(scenario())
    assert late == 1 and not [item for item in items if isinstance(item, Gap)]
    frames = frames_of(items)
    assert [round(f.time_s, 3) for f in frames] == [0.0, 0.01, 0.02]
    assert [dict(f.values) for f in frames] == [
        {"head_motor_power": 1.0, "head_motor_speed": 1.0}, {"head_motor_power": 2.0},
        {"head_motor_power": 3.0, "head_motor_speed": 3.0}]


def _pki(tmp_path: Path) -> dict[str, tuple[Path, Path]]:
    return {name: make_certificate(tmp_path / "pki", name) for name in ("face", "monitor", "stranger")}


def test_sign_and_encrypt_with_trusted_certificates(recording, endpoint, tmp_path, run, until):
    pki = _pki(tmp_path)
    path = recording(seconds=1.0)

    async def scenario() -> tuple[list[Frame | Gap], str]:
        server = ReplayServer(path, endpoint, certificate=pki["face"][0], private_key=pki["face"][1],
                              trusted=[pki["monitor"][0]])
        await server.start()
        write_client_mapping(server, tmp_path / "face.toml", client_certificate=pki["monitor"][0],
                             client_key=pki["monitor"][1])
        mapping = load_mapping(tmp_path / "face.toml")
        assert mapping.source.security == "Basic256Sha256_SignAndEncrypt"
        source = OpcUaSource(mapping)
        items = await receive_all(server, source, until)
        write_client_mapping(server, tmp_path / "stranger.toml", client_certificate=pki["stranger"][0],
                             client_key=pki["stranger"][1])
        with pytest.raises(OpcUaError) as refused:
            async for _item in OpcUaSource(load_mapping(tmp_path / "stranger.toml")).frames():
                pass
        await server.stop()
        return items, str(refused.value)

    items, refused = run(scenario())
    assert len(frames_of(items)) == 100
    assert "refused this client's certificate" in refused and "BadCertificateUntrusted" in refused
    assert "stranger-cert.pem" in refused and "trusted certificates" in refused
    assert (tmp_path / "pki" / "face-key.pem").stat().st_mode & 0o777 == 0o600


def test_user_and_password_from_the_environment_and_never_written(
        recording, endpoint, tmp_path, run, until, monkeypatch, caplog):
    secret = "Kettenzug-7!geheim"
    monkeypatch.setenv("FACE_USER", "steiger")
    monkeypatch.setenv("FACE_PASSWORD", secret)
    caplog.set_level(logging.DEBUG)
    path = recording(seconds=0.5)

    async def scenario() -> tuple[int, str, str]:
        server = ReplayServer(path, endpoint, credentials=("steiger", secret))
        await server.start()
        mapping_path = tmp_path / "face.toml"
        write_client_mapping(server, mapping_path, user_env="FACE_USER", password_env="FACE_PASSWORD")
        source = OpcUaSource(load_mapping(mapping_path))
        items = await receive_all(server, source, until)
        wrong = OpcUaSource(load_mapping(mapping_path), environ={"FACE_USER": "steiger",
                                                                 "FACE_PASSWORD": "wrong"})
        with pytest.raises(OpcUaError) as refused:
            async for _item in wrong.frames():
                pass
        unset = OpcUaSource(load_mapping(mapping_path), environ={"FACE_USER": "steiger"})
        with pytest.raises(OpcUaError) as missing:
            async for _item in unset.frames():
                pass
        await server.stop()
        return len(frames_of(items)), str(refused.value), str(missing.value)

    count, refused, missing = run(scenario())
    assert count == 50
    assert "refused the user" in refused and "FACE_USER" in refused
    assert "FACE_PASSWORD is not set" in missing
    written = [p for p in tmp_path.rglob("*") if p.is_file()]
    assert written and not [p for p in written if secret.encode() in p.read_bytes()]
    assert secret not in caplog.text and secret not in refused + missing
    assert 'password_env = "FACE_PASSWORD"' in (tmp_path / "face.toml").read_text(encoding="utf-8")


class MemoryKeyring(KeyringBackend):
    """A keyring backend holding its passwords in memory (the system's is not the test's)."""

    priority = 1

    def __init__(self) -> None:
        super().__init__()
        self.stored: dict[tuple[str, str], str] = {}

    def get_password(self, service: str, username: str) -> str | None:
        return self.stored.get((service, username))

    def set_password(self, service: str, username: str, password: str) -> None:
        self.stored[(service, username)] = password

    def delete_password(self, service: str, username: str) -> None:
        del self.stored[(service, username)]


def test_the_password_from_the_keyring_and_a_keyring_that_fails_is_named(
        recording, endpoint, tmp_path, run, until):
    secret = "Hobel-3!geheim"
    memory = MemoryKeyring()
    memory.set_password("afc-studio-face-7", "steiger", secret)
    path, mapping_path = recording(seconds=0.5), tmp_path / "face.toml"
    user = {"FACE_USER": "steiger"}

    async def read(backend: KeyringBackend) -> list[Frame | Gap] | str:
        keyring.set_keyring(backend)
        try:
            source = OpcUaSource(load_mapping(mapping_path), environ=user)
            if backend is not memory:
                with pytest.raises(OpcUaError) as refused:
                    async for _item in source.frames():
                        pass
                return str(refused.value)
            return await receive_all(server, source, until)
        finally:
            keyring.set_keyring(previous)

    async def scenario() -> tuple[list[Frame | Gap] | str, ...]:
        await server.start()
        write_client_mapping(server, mapping_path, user_env="FACE_USER", password_env="FACE_PASSWORD")
        text = mapping_path.read_text(encoding="utf-8")
        mapping_path.write_text(text.replace('password_env = "FACE_PASSWORD"',
                                             'keyring_service = "afc-studio-face-7"'), encoding="utf-8")
        try:
            return (await read(memory), await read(keyring.backends.null.Keyring()),
                    await read(keyring.backends.fail.Keyring()))
        finally:
            await server.stop()

    previous = keyring.get_keyring()
    server = ReplayServer(path, endpoint, credentials=("steiger", secret))
    items, empty, failing = run(scenario())
    assert isinstance(items, list) and len(frames_of(items)) == 50
    assert empty == ("source.keyring_service = 'afc-studio-face-7': the keyring holds no password "
                     "for the user 'steiger' of that service")
    assert failing == ("source.keyring_service = 'afc-studio-face-7': the system keyring cannot be "
                       "read (NoKeyringError)")
    assert secret not in mapping_path.read_text(encoding="utf-8")
