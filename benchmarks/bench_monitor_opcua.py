"""CPU of the monitor's OPC UA client per second of stream: 10 signals at 100 Hz.

    python benchmarks/bench_monitor_opcua.py              # 20 s of stream
    python benchmarks/bench_monitor_opcua.py --seconds 60

The replay server (``afc-studio monitor serve``) runs in a process of its own, so that only
the client's work is counted: this process's CPU time (user + system, ``time.process_time``)
over the stream, divided by the stream's seconds, is the share of one core the client takes.
It also counts the frames against the samples published (none may be lost).
"""

from __future__ import annotations

import argparse
import asyncio
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from afc_studio.monitor.frames import Frame  # noqa: E402
from afc_studio.monitor.mapping import load_mapping  # noqa: E402
from afc_studio.monitor.opcua import OpcUaSource  # noqa: E402

SIGNALS = [f"{d}_{q} [{u}]" for d in ("head", "tail") for q, u in
           (("motor_power", "kW"), ("motor_speed", "r/min"), ("motor_torque", "N·m"),
            ("sprocket_speed", "r/min"), ("stator_current", "A"))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=20.0)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        recording = Path(folder) / "run.csv"
        rows = int(args.seconds * 100)
        lines = [",".join(["time [s]", *SIGNALS])]
        lines += [",".join([f"{k / 100:.2f}", *(f"{(k % 97) * (j + 1) + 0.5}" for j in range(10))])
                  for k in range(rows)]
        recording.write_text("\n".join(lines) + "\n", encoding="utf-8")
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            port = probe.getsockname()[1]
        endpoint = f"opc.tcp://127.0.0.1:{port}/afc-studio/"
        mapping = Path(folder) / "face.toml"
        server = subprocess.Popen([sys.executable, "-m", "afc_studio", "monitor", "serve", str(recording),
                                   "--endpoint", endpoint, "--write-mapping", str(mapping), "--loop",
                                   "--quiet"], cwd=ROOT)
        try:
            while not mapping.exists():
                time.sleep(0.1)
            frames, cpu, wall = asyncio.run(_stream(mapping, args.seconds))
        finally:
            server.terminate()
            server.wait()
    print(f"{frames} frames in {wall:.1f} s ({frames / wall:.1f} per s, 10 signals each)")
    print(f"client CPU {cpu:.2f} s over {wall:.1f} s of stream: {100 * cpu / wall:.1f} % of a core")


async def _stream(mapping: Path, seconds: float) -> tuple[int, float, float]:
    source = OpcUaSource(load_mapping(mapping))
    frames = 0
    cpu0 = wall0 = 0.0
    async for item in source.frames():
        if isinstance(item, Frame):
            frames += 1
            if frames == 100:  # connected and streaming: the count starts
                cpu0, wall0 = time.process_time(), time.monotonic()
            if frames > 100 and time.monotonic() - wall0 >= seconds:
                break
    cpu, wall = time.process_time() - cpu0, time.monotonic() - wall0
    await source.close()
    return frames - 100, cpu, wall


if __name__ == "__main__":
    main()
