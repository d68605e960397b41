"""Browsing a server's nodes (the mapping editor's "Browse server…") and the mappings suggested
from what was found: against the replay server and the scripted face on 127.0.0.1, open and
secured."""

from __future__ import annotations

import pytest

from afc_studio.monitor.mapping import MonitorMapping, SourceSettings, load_mapping, write_mapping
from afc_studio.monitor.opcua import Browsed, NodeInfo, OpcUaError, browse, suggest, suggested_signal
from afc_studio.monitor.server import ReplayServer, make_certificate, write_client_mapping
from tests.monitor.conftest import SIGNALS, UNITS

DRIVES = ("head", "tail")


def test_browse_finds_every_published_node_with_its_unit_and_suggest_maps_them(
        recording, endpoint, tmp_path, run):
    path = recording(seconds=0.5)

    async def scenario() -> tuple[list[NodeInfo], dict[str, str], dict[str, tuple[float, float]]]:
        async with ReplayServer(path, endpoint) as server:
            browsed = await browse(SourceSettings(endpoint=endpoint), base_dir=tmp_path)
            assert browsed.stopped == ""  # the whole address space was looked at
            return browsed.nodes, dict(server.node_ids), server._ranges()

    nodes, node_ids, ranges = run(scenario())
    by_id = {n.node: n for n in nodes}
    assert set(by_id) == set(node_ids.values())  # every published node, nothing of namespace 0
    for signal, node in node_ids.items():
        drive, quantity = signal.split("_", 1)
        info = by_id[node]
        assert info.path == f"Drives/{drive}/{quantity}"
        assert info.data_type == "Double"
        assert info.unit == UNITS[quantity]
        assert info.eu_range == ranges[signal]

    mappings = suggest(nodes, DRIVES)
    assert {m.signal: m.node for m in mappings} == node_ids
    assert all(m.unit == UNITS[m.signal.split("_", 1)[1]] for m in mappings)
    # The recorded range is the allowed one (row k of signal j is k·(j+1): 0 … 49·(j+1)).
    power = next(m for m in mappings if m.signal == "tail_motor_power")
    assert (power.min, power.max) == (0.0, 49.0 * (SIGNALS.index("tail_motor_power") + 1))
    # What was suggested is a mapping: written and read back, checked against the drives.
    written = tmp_path / "suggested.toml"
    write_mapping(MonitorMapping(source=SourceSettings(endpoint=endpoint), signal=mappings), written)
    assert load_mapping(written, DRIVES).signals == mappings


def test_a_string_node_is_not_offered(face, run):
    async def scenario() -> list[NodeInfo]:
        server = await face(["power", "head_motor_speed"]).start()
        try:
            return (await browse(SourceSettings(endpoint=server.url))).nodes
        finally:
            await server.stop()

    nodes = run(scenario())
    assert [(n.node, n.path, n.data_type, n.unit, n.eu_range) for n in nodes] == [
        ("ns=2;s=power", "power", "Double", "", None),
        ("ns=2;s=head_motor_speed", "head_motor_speed", "Double", "", None)]
    # A leaf that is a model signal's name maps (in the model's unit: the node has none);
    # "power" names none.
    assert [(m.node, m.signal, m.unit) for m in suggest(nodes, DRIVES)] == [
        ("ns=2;s=head_motor_speed", "head_motor_speed", "r/min")]


def test_the_limit_and_the_depth_bound_the_walk_and_say_so(recording, endpoint, tmp_path, run):
    path = recording(seconds=0.2)

    async def scenario() -> tuple[Browsed, Browsed]:
        async with ReplayServer(path, endpoint):
            # Breadth first: Drives, head, tail, head's five variables: eight nodes looked at.
            limited = await browse(SourceSettings(endpoint=endpoint), limit=8)
            # Two levels: Drives and its head and tail, whose variables are not looked at.
            shallow = await browse(SourceSettings(endpoint=endpoint), depth=2)
            return limited, shallow

    limited, shallow = run(scenario())
    assert [n.path for n in limited.nodes] == [f"Drives/head/{q}" for q in UNITS]
    assert limited.stopped == "limit"
    assert shallow.nodes == [] and shallow.stopped == "depth"


@pytest.mark.parametrize(("path", "signal"), [
    ("Drives/head/motor_power", "head_motor_power"),
    ("Tensioner/cylinder_pressure", "tail_cylinder_pressure"),
    ("Face7/Drives/Tail/MotorSpeed", "tail_motor_speed"),
    ("PLC/head_stator_current", "head_stator_current"),
    ("Drives/middle/motor_power", None),  # not one of the project's drives
    ("Drives/head/oil_temperature", None),
])
def test_a_browse_path_names_a_model_signal(path, signal):
    assert suggested_signal(path, DRIVES) == signal


def test_an_eu_unit_of_another_dimension_gives_the_model_unit():
    nodes = [NodeInfo("ns=2;s=a", "Drives/head/motor_power", "Float", "W", (0.0, 1e6)),
             NodeInfo("ns=2;s=b", "Drives/tail/motor_power", "Float", "degC", (0.0, 90.0)),
             NodeInfo("ns=2;s=c", "Drives/head/MotorPower", "Double", "kW", None)]
    assert [(m.node, m.signal, m.unit, m.min, m.max) for m in suggest(nodes, DRIVES)] == [
        ("ns=2;s=a", "head_motor_power", "W", 0.0, 1e6),
        ("ns=2;s=b", "tail_motor_power", "kW", None, None)]  # the second head_motor_power: left


def test_browse_of_a_secured_server_with_certificates(recording, endpoint, tmp_path, run):
    pki = {name: make_certificate(tmp_path / "pki", name) for name in ("face", "monitor", "stranger")}
    path = recording(seconds=0.2)

    async def scenario() -> tuple[list[NodeInfo], str, str]:
        server = ReplayServer(path, endpoint, certificate=pki["face"][0], private_key=pki["face"][1],
                              trusted=[pki["monitor"][0]])
        async with server:
            write_client_mapping(server, tmp_path / "face.toml", client_certificate=pki["monitor"][0],
                                 client_key=pki["monitor"][1])
            mapping = load_mapping(tmp_path / "face.toml")
            assert mapping.source.security == "Basic256Sha256_SignAndEncrypt"
            nodes = (await browse(mapping)).nodes
            # The [source] settings alone, their files relative to base_dir, alike.
            again = (await browse(mapping.source, base_dir=tmp_path)).nodes
            assert again == nodes
            stranger = mapping.source.model_copy(update={"certificate": "pki/stranger-cert.pem",
                                                         "private_key": "pki/stranger-key.pem"})
            with pytest.raises(OpcUaError) as refused:
                await browse(stranger, base_dir=tmp_path)
            with pytest.raises(OpcUaError) as outside:
                await browse(mapping.source, base_dir=tmp_path / "elsewhere")
            return nodes, str(refused.value), str(outside.value)

    nodes, refused, outside = run(scenario(), 40.0)
    assert len(nodes) == len(SIGNALS) and all(n.unit for n in nodes)
    assert "refused this client's certificate" in refused and "stranger-cert.pem" in refused
    assert "elsewhere/pki/monitor-cert.pem" in outside and "cannot read the file" in outside


def test_no_server_is_said(endpoint, run):
    with pytest.raises(OpcUaError) as error:
        run(browse(SourceSettings(endpoint=endpoint, timeout_s=2.0)))
    assert "no server listens there" in str(error.value)
