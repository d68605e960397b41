"""Fixtures of the monitor's tests: free local endpoints, recordings, a scripted OPC UA face.

Every server binds to 127.0.0.1 on a free port. The tests run their coroutines with
``asyncio.run`` under a timeout (pytest-asyncio is not used), so nothing hangs."""

from __future__ import annotations

import asyncio
import datetime
import socket
from collections.abc import Callable, Coroutine, Sequence
from pathlib import Path
from typing import Any

import pytest

# Ten signals of a two-drive face, the kind a controller logs at 100 Hz.
SIGNALS = [f"{drive}_{quantity}" for drive in ("head", "tail")
           for quantity in ("motor_power", "motor_speed", "motor_torque", "sprocket_speed",
                            "stator_current")]
UNITS = {"motor_power": "kW", "motor_speed": "r/min", "motor_torque": "N·m",
         "sprocket_speed": "r/min", "stator_current": "A"}


def free_port() -> int:
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        return int(probe.getsockname()[1])


@pytest.fixture
def endpoint() -> str:
    return f"opc.tcp://127.0.0.1:{free_port()}/afc-studio/"


@pytest.fixture
def run() -> Callable[..., Any]:
    """run(coroutine, timeout_s=20): its result, or a failed test after timeout_s."""

    def _run(coroutine: Coroutine[Any, Any, Any], timeout_s: float = 20.0) -> Any:
        return asyncio.run(asyncio.wait_for(coroutine, timeout_s))

    return _run


@pytest.fixture
def recording(tmp_path: Path) -> Callable[..., Path]:
    """recording(seconds=2.0, rate_hz=100): a measured CSV of :data:`SIGNALS` (value k·(j+1)
    at row k of signal j, in the units of its header)."""

    def _make(seconds: float = 2.0, rate_hz: float = 100.0, name: str = "run.csv") -> Path:
        rows = round(seconds * rate_hz)
        header = ["time [s]"] + [f"{s} [{UNITS[s.split('_', 1)[1]]}]" for s in SIGNALS]
        lines = [",".join(header)]
        for k in range(rows):
            lines.append(",".join([f"{k / rate_hz:.4f}"] + [f"{k * (j + 1)}" for j in range(len(SIGNALS))]))
        path = tmp_path / name
        path.write_text("\n".join(lines) + "\n", encoding="utf-8")
        return path

    return _make


async def wait_for(condition: Callable[[], bool], timeout_s: float = 10.0) -> None:
    """Until ``condition()`` holds (polled every 20 ms); AssertionError after timeout_s."""
    loop = asyncio.get_running_loop()
    end = loop.time() + timeout_s
    while not condition():
        assert loop.time() < end, "timed out"
        await asyncio.sleep(0.02)


@pytest.fixture
def until() -> Callable[..., Coroutine[Any, Any, None]]:
    return wait_for


class Face:
    """A bare asyncua server with Double variables ``ns=2;s=NAME`` (and a String one,
    ``ns=2;s=label``) whose samples a test writes with the time stamps it likes."""

    def __init__(self, url: str, names: Sequence[str]) -> None:
        self.url, self.names = url, list(names)
        self.nodes: dict[str, Any] = {}
        self.server: Any = None

    async def start(self) -> Face:
        from asyncua import ua
        from asyncua.server.server import Server

        server = Server()
        await server.init()
        # Without the server's clock (the ServerStatus time it writes each second, which
        # nothing here reads), stop() does not wait out the clock's one-second sleep.
        server.disable_clock()
        server.set_endpoint(self.url)
        server.set_security_policy([ua.SecurityPolicyType.NoSecurity])
        index = await server.register_namespace("urn:test:face")
        assert index == 2
        objects = server.nodes.objects
        for name in self.names:
            self.nodes[name] = await objects.add_variable(ua.NodeId(name, 2), name, 0.0,
                                                          ua.VariantType.Double)
        await objects.add_variable(ua.NodeId("label", 2), "label", "AFC 7", ua.VariantType.String)
        for node in self.nodes.values():  # no sample yet, as a controller starting up says
            await server.write_attribute_value(node.nodeid, ua.DataValue(
                ua.Variant(0.0, ua.VariantType.Double),
                StatusCode=ua.StatusCode(ua.StatusCodes.BadWaitingForInitialData)))
        await server.start()
        self.server = server
        return self

    async def write(self, stamp: datetime.datetime, values: dict[str, float]) -> None:
        from asyncua import ua

        for name, value in values.items():
            await self.server.write_attribute_value(self.nodes[name].nodeid, ua.DataValue(
                ua.Variant(value, ua.VariantType.Double), SourceTimestamp=stamp,
                ServerTimestamp=stamp))

    async def stop(self) -> None:
        await self.server.stop()


@pytest.fixture
def face(endpoint: str) -> Callable[[Sequence[str]], Face]:
    return lambda names: Face(endpoint, names)


def mapping_text(url: str, signals: dict[str, str], extra: str = "", signal_extra: str = "") -> str:
    """A mapping file's text: ``signals`` node name → model signal (in its model unit)."""
    from afc_studio.monitor.mapping import model_unit

    lines = ["[source]", f'endpoint = "{url}"', "sampling_interval_ms = 10",
             "publishing_interval_ms = 50", extra]
    for node, signal in signals.items():
        lines += ["[[signal]]", f'node = "ns=2;s={node}"', f'signal = "{signal}"',
                  f'unit = "{model_unit(signal)}"', signal_extra]
    return "\n".join(lines) + "\n"


@pytest.fixture
def write_mapping(tmp_path: Path) -> Callable[..., Path]:
    def _write(url: str, signals: dict[str, str], extra: str = "", signal_extra: str = "") -> Path:
        path = tmp_path / "face.toml"
        path.write_text(mapping_text(url, signals, extra, signal_extra), encoding="utf-8")
        return path

    return _write
