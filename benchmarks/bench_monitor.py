"""Does the monitor keep up? 100 Hz drive signals over OPC UA at n = 50, 16 members.

    python benchmarks/bench_monitor.py               # 60 s of stream
    python benchmarks/bench_monitor.py --seconds 120 --members 16 --elements 50

A face the monitor is not told about (the example started with 190 kN, friction +20 %, a jam
half way through; its six drive signals with 1 % noise on power and 0.2 % on speed:
afc_studio/monitor/experiment.py)
is written to a CSV and served at real time by ``afc-studio monitor serve`` in a process of its
own (so that only the monitor's work is counted), publishing every 20 ms. This process runs the
whole monitor on it: the OPC UA client, the estimator, the alarms. Printed:

- CPU: this process's CPU time (user + system) over the stream's wall time, as a share of one
  core (target: under half), the estimator's own thread time apart from the OPC UA client's
  and the rest;
- latency: wall time from a window's last sample reaching the monitor to its estimate, median,
  99th percentile and largest (target: under 100 ms); the server's publishing interval (20 ms)
  comes on top of it between the controller and the monitor;
- frames received against the stream's 100 per second.
"""

from __future__ import annotations

import argparse
import asyncio
import logging
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from afc_studio import paths  # noqa: E402
from afc_studio.monitor import experiment as ex  # noqa: E402
from afc_studio.monitor.estimator import EstimatorSettings  # noqa: E402
from afc_studio.monitor.mapping import load_mapping, mapping_to_toml  # noqa: E402
from afc_studio.monitor.opcua import OpcUaSource  # noqa: E402
from afc_studio.monitor.session import MonitorSession  # noqa: E402
from afc_studio.project import load_project  # noqa: E402

OPERATING = "start-pretension-190"
WARM_UP_S = 5.0  # of stream: connected, the first windows done, before anything is counted


def main() -> None:
    logging.getLogger("asyncua").setLevel(logging.ERROR)  # its notes on revised settings
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--elements", type=int, default=50)
    parser.add_argument("--members", type=int, default=16)
    args = parser.parse_args()
    project = load_project(paths.example_project())
    operating = project.scenario(OPERATING)
    # A jam half way: the search for its place runs beside the stream then (the worst case).
    hidden = ex.HiddenTruth(jam_time_s=WARM_UP_S + args.seconds / 2,
                            duration_s=args.seconds + WARM_UP_S + 5.0, surges=())
    truth = ex.run_truth(project, operating, hidden, args.elements)
    signals = ex.measured_signals(truth, project.drive_names)
    with tempfile.TemporaryDirectory() as folder:
        recording = ex.write_frames_csv(Path(folder) / "face.csv", ex.noisy_frames(truth, signals), signals,
                                        project.drive_names)
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            port = probe.getsockname()[1]
        endpoint = f"opc.tcp://127.0.0.1:{port}/afc-studio/"
        mapping = Path(folder) / "face.toml"
        server = subprocess.Popen([sys.executable, "-m", "afc_studio", "monitor", "serve", str(recording),
                                   "--endpoint", endpoint, "--write-mapping", str(mapping), "--quiet"],
                                  cwd=ROOT)
        try:
            while not mapping.exists():
                time.sleep(0.05)
            faster = load_mapping(mapping).settings
            faster = faster.model_copy(update={"source": faster.source.model_copy(
                update={"publishing_interval_ms": 20})})
            mapping.write_text(mapping_to_toml(faster), encoding="utf-8")
            result = asyncio.run(_monitor(project, load_mapping(mapping, project.drive_names), args))
        finally:
            server.terminate()
            server.wait()
    frames, cpu, estimator_cpu, wall, latencies, jam_held = result
    latencies.sort()
    p99 = latencies[min(len(latencies) - 1, int(0.99 * len(latencies)))]
    print(f"n = {args.elements}, {args.members} members, {len(signals)} signals at 100 Hz")
    print(f"{frames} frames in {wall:.1f} s of stream ({frames / wall:.1f} per s); the jam held at "
          f"{jam_held:.2f} s of the monitor's stream (from the first sample it got)")
    print(f"CPU {cpu:.2f} s over {wall:.1f} s: {100 * cpu / wall:.1f} % of one core (target < 50 %): "
          f"the estimator and alarms {100 * estimator_cpu / wall:.1f} %, the OPC UA client and the "
          f"rest {100 * (cpu - estimator_cpu) / wall:.1f} %")
    print(f"latency median {1e3 * statistics.median(latencies):.1f} ms, 99th percentile "
          f"{1e3 * p99:.1f} ms, largest {1e3 * latencies[-1]:.1f} ms (target < 100 ms)")


async def _monitor(project, mapping, args):  # type: ignore[no-untyped-def]
    source = OpcUaSource(mapping, drives=project.drive_names)
    session = MonitorSession(project, source, scenario=OPERATING, elements=args.elements,
                             settings=EstimatorSettings(members=args.members))
    marks: dict[str, float] = {}
    latencies: list[float] = []

    def update(u):  # type: ignore[no-untyped-def]
        t = float(u.estimate.times_s[-1])
        if "cpu" not in marks and t >= WARM_UP_S:
            marks.update(cpu=time.process_time(), wall=time.monotonic(), est=session.stats.cpu_s,
                         frames=session.stats.frames)
        if u.estimate.jam and "jam" not in marks:
            marks["jam"] = t
        if "cpu" in marks:
            latencies.append(u.latency_s)
            if time.monotonic() - marks["wall"] >= args.seconds:
                session.stop()

    await session.run(update)
    wall = time.monotonic() - marks["wall"]
    return (session.stats.frames - int(marks["frames"]), time.process_time() - marks["cpu"],
            session.stats.cpu_s - marks["est"], wall, latencies, marks.get("jam", float("nan")))


if __name__ == "__main__":
    main()
