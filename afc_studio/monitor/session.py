"""One monitoring session: a source, the estimator, the alarms and (optionally) a recording.

The command line and the GUI both run :meth:`MonitorSession.run` (a coroutine: the OPC UA client
is asynchronous); the GUI runs it in a worker thread and asks it to stop with :meth:`stop` from
its own. Every item of the stream goes through the estimator; each completed window's estimate
is checked by the alarms, written to the recording and handed to ``on_update``. Latency is the
wall time from a window's last sample arriving to its estimate being handed out. A session
that fails or is stopped closes its recording with what it has: nothing computed is lost.
"""

from __future__ import annotations

import asyncio
import threading
import time
from collections.abc import AsyncIterator, Callable
from dataclasses import dataclass, field
from pathlib import Path

from afc_studio.monitor.alarms import AlarmEvent, Alarms, AlarmSettings
from afc_studio.monitor.estimator import Estimate, Estimator, EstimatorSettings
from afc_studio.monitor.frames import Frame, Gap, Source
from afc_studio.monitor.recording import Recorder
from afc_studio.project.model import Project


@dataclass
class Update:
    """What one window brought: its estimate, the alarm events, the latency (s)."""

    estimate: Estimate
    events: list[AlarmEvent]
    latency_s: float


@dataclass
class SessionStats:
    """Counts and timings of a session (for the status line and the benchmark)."""

    frames: int = 0
    gaps: int = 0
    windows: int = 0
    latencies_s: list[float] = field(default_factory=list)
    cpu_s: float = 0.0  # the estimator's and the alarms' own thread time


class MonitorSession:
    """Monitor ``project`` from ``source``; ``record``: a store path for the recording."""

    def __init__(self, project: Project, source: Source, *, scenario: str | None = None,
                 elements: int = 50, settings: EstimatorSettings | None = None,
                 alarm_settings: AlarmSettings | None = None, record: Path | None = None,
                 origin: str = "", duration_s: float | None = None) -> None:
        self.project = project
        self.source = source
        self.estimator = Estimator(project, scenario, elements, settings)
        self.alarms = Alarms(project, alarm_settings or AlarmSettings())
        self.recorder = None if record is None else Recorder(record, self.estimator, origin)
        self.duration_s = duration_s
        self.stats = SessionStats()
        self._stop = threading.Event()
        self._loop: asyncio.AbstractEventLoop | None = None  # the loop run() runs in
        self._wake: asyncio.Event | None = None  # set by stop() in that loop
        self.status = "not started"
        self.message = ""

    def stop(self) -> None:
        """Ask the session to end (safe from any thread): after the item in hand, or at once
        when the source is waiting for one (a silent server, a replay's pause)."""
        self._stop.set()
        loop, wake = self._loop, self._wake
        if loop is not None and wake is not None and not loop.is_closed():
            loop.call_soon_threadsafe(wake.set)

    async def _items(self) -> AsyncIterator[Frame | Gap]:
        """The source's items until it ends or :meth:`stop` wakes the wait for the next one."""
        self._loop, self._wake = asyncio.get_running_loop(), asyncio.Event()
        if self._stop.is_set():
            return
        items = aiter(self.source.frames())
        stopping = asyncio.ensure_future(self._wake.wait())
        try:
            while True:
                following = asyncio.ensure_future(anext(items))
                await asyncio.wait({following, stopping}, return_when=asyncio.FIRST_COMPLETED)
                if not following.done():
                    following.cancel()
                    return
                try:
                    yield following.result()
                except StopAsyncIteration:
                    return
        finally:
            stopping.cancel()

    async def run(self, on_update: Callable[[Update], object] | None = None,
                  on_gap: Callable[[Gap, list[AlarmEvent]], object] | None = None) -> SessionStats:
        """Consume the source until it ends, ``duration_s`` of stream time has passed, or
        :meth:`stop`; the recording (if any) is then complete."""
        self.status = "running"
        first: float | None = None
        ended = "the source ended"
        try:
            async for item in self._items():
                if isinstance(item, Frame):
                    first = item.time_s if first is None else first
                    self.stats.frames += 1
                    if self.duration_s is not None and item.time_s - first >= self.duration_s:
                        ended = f"{self.duration_s:g} s monitored"
                        break
                else:
                    self.stats.gaps += 1
                    events = self.alarms.gap(item)
                    if on_gap is not None:
                        on_gap(item, events)
                self._take(item, on_update)
                if self._stop.is_set():
                    break
                await asyncio.sleep(0)  # let the client's own tasks run
            self.status, self.message = (("stopped", "stopped by the user") if self._stop.is_set()
                                         else ("finished", ended))
            for estimate in self.estimator.flush():
                self._hand_out(estimate, time.perf_counter(), on_update)
        except (asyncio.CancelledError, KeyboardInterrupt):
            self.status, self.message = "stopped", "interrupted"
            raise
        except BaseException as exc:
            self.status, self.message = "failed", str(exc) or type(exc).__name__
            raise
        finally:
            self.estimator.close()
            await self.source.close()
            if self.recorder is not None:
                self.recorder.close(self.status if self.status != "running" else "failed", self.message)
        return self.stats

    def _take(self, item: Frame | Gap, on_update: Callable[[Update], object] | None) -> None:
        arrived = time.perf_counter()
        started = time.thread_time()
        estimates = self.estimator.push(item)
        self.stats.cpu_s += time.thread_time() - started
        for estimate in estimates:
            self._hand_out(estimate, arrived, on_update)

    def _hand_out(self, estimate: Estimate, arrived: float,
                  on_update: Callable[[Update], object] | None) -> None:
        started = time.thread_time()
        events = self.alarms.check(estimate)
        if self.recorder is not None:
            self.recorder.add(estimate)
        self.stats.cpu_s += time.thread_time() - started
        latency = time.perf_counter() - arrived
        self.stats.windows += 1
        self.stats.latencies_s.append(latency)
        if on_update is not None:
            on_update(Update(estimate, events, latency))
