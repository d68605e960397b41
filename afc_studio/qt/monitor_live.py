"""The Monitor page's machinery off the widgets: the session's thread and what it hands over.

:func:`monitor_task` runs on the page's :class:`~afc_studio.qt.tasks.TaskRunner` thread: it
makes the source and the :class:`~afc_studio.monitor.session.MonitorSession` there (a large
recording is read, the model's members are built: not on the GUI thread), then runs the
session's coroutine in an asyncio loop of that thread. The session's callbacks only append to
:class:`LiveMonitor`'s queues (``deque.append`` is atomic), which the page drains on a timer
(:data:`REFRESH_MS`): the GUI redraws at 10 Hz however fast the stream comes. A stop asks the
session to end after the item in hand; a source that sends nothing for
:data:`STOP_GRACE_S` after that (a server gone quiet) is cancelled, so Stop and closing the
window never hang. Either way the session's own ``finally`` closes the recording.

:class:`MonitorHistory` keeps the last :data:`WINDOW_S` of the estimates for the plots.
"""

from __future__ import annotations

import asyncio
import contextlib
import threading
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from afc_studio.monitor.alarms import AlarmEvent
from afc_studio.monitor.frames import Gap
from afc_studio.monitor.session import MonitorSession, SessionStats, Update
from afc_studio.qt.tasks import TaskState

REFRESH_MS = 100  # the page's redraws: 10 a second, whatever the stream's rate
WINDOW_S = 60.0  # the time plots show the last minute of the stream
STOP_GRACE_S = 3.0  # after a stop, a source silent this long is cancelled
WATCH_S = 0.05  # how often the session's thread looks for a stop


@dataclass
class LiveMonitor:
    """One monitoring session as the page and its thread share it: the session (once made on
    the thread), the queues its callbacks fill, and the stop request."""

    updates: deque[Update] = field(default_factory=deque)
    events: deque[AlarmEvent] = field(default_factory=deque)  # alarm events, gaps' included
    session: MonitorSession | None = None
    stop_requested: threading.Event = field(default_factory=threading.Event)
    started_wall: float = field(default_factory=time.monotonic)
    cancelled_source: bool = False  # the source did not answer a stop and was cancelled

    def stop(self) -> None:
        """Ask the session to end (safe from any thread; it may not be made yet)."""
        self.stop_requested.set()
        if self.session is not None:
            self.session.stop()

    def on_update(self, update: Update) -> None:
        self.updates.append(update)
        self.events.extend(update.events)

    def on_gap(self, _gap: Gap, events: list[AlarmEvent]) -> None:
        self.events.extend(events)

    async def run(self) -> SessionStats:
        """The session's coroutine, watched for a stop (see the module)."""
        session = self.session
        assert session is not None
        task = asyncio.ensure_future(session.run(self.on_update, self.on_gap))
        stopped_at: float | None = None
        while not task.done():
            await asyncio.wait({task}, timeout=WATCH_S)
            if self.stop_requested.is_set():
                session.stop()
                stopped_at = time.monotonic() if stopped_at is None else stopped_at
                if time.monotonic() - stopped_at > STOP_GRACE_S and not task.done():
                    self.cancelled_source = True
                    task.cancel()
                    with contextlib.suppress(asyncio.CancelledError):
                        await task
                    return session.stats
        return task.result()


def monitor_task(state: TaskState, live: LiveMonitor,
                 make: Callable[[], MonitorSession]) -> SessionStats:
    """Make the session (``make``: its source and estimator) and run it to its end."""
    live.session = make()
    if live.stop_requested.is_set() or state.cancelled:  # stopped while it was being made
        live.session.stop()
    live.started_wall = time.monotonic()
    return asyncio.run(live.run())


class MonitorHistory:
    """The last :data:`WINDOW_S` of the stream as the plots draw it: each column keyed by what
    it is (``measured:<signal>``, ``model:<signal>``, ``tension:<place>``, ``sd:<place>``) on
    the stream's times; the last sample's tension along the loop; the latest factors."""

    def __init__(self, places: dict[str, int], window_s: float = WINDOW_S) -> None:
        self.places = places
        self.window_s = window_s
        self.time = np.zeros(0)
        self.columns: dict[str, np.ndarray] = {}
        self.profile: tuple[np.ndarray, np.ndarray] | None = None  # tension, sd along the loop (kN)
        self.factors: dict[str, float] = {}
        self.factor_sd: dict[str, float] = {}
        self.jam = False  # the estimator holds a jam (its place may not be found yet)
        self.jam_place_m: float | None = None
        self.jam_since_s: float | None = None
        self.windows = 0

    def add(self, updates: list[Update]) -> None:
        """The windows that arrived since the last redraw."""
        if not updates:
            return
        estimates = [u.estimate for u in updates]
        time_ = np.concatenate([e.times_s for e in estimates])
        new: dict[str, np.ndarray] = {}
        names = sorted({n for e in estimates for n in e.measured})
        for which, attribute in (("measured", "measured"), ("model", "predicted")):
            for name in names:
                new[f"{which}:{name}"] = np.concatenate(
                    [getattr(e, attribute).get(name, np.full(e.times_s.shape, np.nan)) for e in estimates])
        tension = np.concatenate([e.tension_kN for e in estimates])
        sd = np.concatenate([e.tension_sd_kN for e in estimates])
        for place, j in self.places.items():
            new[f"tension:{place}"], new[f"sd:{place}"] = tension[:, j], sd[:, j]
        rows = len(self.time)
        for key in set(self.columns) | set(new):
            old = self.columns.get(key, np.full(rows, np.nan))
            self.columns[key] = np.concatenate([old, new.get(key, np.full(len(time_), np.nan))])
        self.time = np.concatenate([self.time, time_])
        # The stream's clock may start again (a replay from its start): keep the latest run.
        restart = np.flatnonzero(np.diff(self.time) < 0)
        first = int(restart[-1]) + 1 if restart.size else 0
        keep = self.time[first:] >= self.time[-1] - self.window_s
        cut = first + int(np.argmax(keep))
        self.time = self.time[cut:]
        self.columns = {k: v[cut:] for k, v in self.columns.items()}
        last = estimates[-1]
        self.profile = (last.tension_kN[-1].copy(), last.tension_sd_kN[-1].copy())
        self.factors, self.factor_sd = dict(last.factors), dict(last.factor_sd)
        self.jam, self.jam_place_m, self.jam_since_s = last.jam, last.jam_place_m, last.jam_since_s
        self.windows += len(updates)

    def series(self, key: str) -> tuple[np.ndarray, np.ndarray]:
        """(time s, values) of a column; empty when the stream has no such signal."""
        values = self.columns.get(key)
        return (self.time, values) if values is not None else (np.zeros(0), np.zeros(0))
