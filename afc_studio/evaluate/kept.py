"""Parts of a run kept while it streams without history: a few signals over a time window,
or the samples that may fall into its steady window.

A design study's case or a calibration's run reads a handful of signals, most of them over
a short window; fed the chunks of a run with ``Simulation(..., history=False)``, these keep
just that, so memory no longer grows with the run's length times its volumes. What they give
back are the very samples the whole history holds there (copies of the chunks' rows), so
figures computed from them equal those of the whole history bit for bit.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping
from typing import Any

import numpy as np

from afc_studio.engine.result import SimulationResult

MARGIN_S = 1e-6  # kept beyond a window's edge: SimulationResult.between allows 1e-9
STEADY_WINDOW_S = 10.0  # as afc_studio.evaluate.summary (not imported: it imports this module)


def _rows(chunk: SimulationResult, names: Collection[str], rows: np.ndarray | slice) -> SimulationResult:
    """Copies of ``rows`` of the chunk's ``names`` signals (units and descriptions of all)."""
    return SimulationResult(np.array(chunk.time[rows]), {n: np.array(chunk[n][rows]) for n in names},
                            chunk.units, chunk.descriptions)


class WindowKeeper:
    """The ``names`` signals over ``start`` ≤ t ≤ ``end`` (s; infinite for the whole run),
    with the last sample before the window and the first after it (an interpolation at the
    window's edges has both neighbours) and the run's first and last sample (its time span)."""

    def __init__(self, names: Collection[str], start: float = -math.inf, end: float = math.inf) -> None:
        self.names = tuple(dict.fromkeys(names))
        self.start, self.end = start - MARGIN_S, end + MARGIN_S
        self._first: SimulationResult | None = None
        self._before: SimulationResult | None = None
        self._inside: list[SimulationResult] = []
        self._after: SimulationResult | None = None
        self._last: SimulationResult | None = None
        self._after_done = False

    @property
    def seen(self) -> bool:
        """Whether a sample has been added."""
        return self._first is not None

    def add(self, chunk: SimulationResult) -> None:
        """The next samples of the run."""
        if len(chunk) == 0:
            return
        time = chunk.time
        if self._first is None:
            self._first = _rows(chunk, self.names, slice(0, 1))
        inside = (time >= self.start) & (time <= self.end)
        if self.start == -math.inf and self.end == math.inf:
            self._inside.append(_rows(chunk, self.names, slice(None)))
        elif inside.any():
            self._inside.append(_rows(chunk, self.names, inside))
        before = np.flatnonzero(time < self.start)
        if before.size:
            self._before = _rows(chunk, self.names, before[-1:])
        after = np.flatnonzero(time > self.end)
        if after.size and not self._after_done:
            self._after, self._after_done = _rows(chunk, self.names, after[:1]), True
        self._last = _rows(chunk, self.names, slice(len(chunk) - 1, len(chunk)))

    def result(self, meta: Mapping[str, Any]) -> SimulationResult:
        """What was kept, in time order, with the run's ``meta``; empty when nothing came."""
        parts = [p for p in (self._first, self._before, *self._inside, self._after, self._last)
                 if p is not None]
        if not parts:
            return SimulationResult(np.zeros(0), {}, {}, meta=dict(meta))
        joined = SimulationResult.concatenate(parts, dict(meta)) if len(parts) > 1 else parts[0]
        # The first and last sample may be in the window too: each sample once, in order.
        times, keep = np.unique(joined.time, return_index=True)
        if len(keep) == len(joined) and np.all(keep == np.arange(len(joined))):
            joined.meta = dict(meta)
            return joined
        return SimulationResult(times, {n: v[keep] for n, v in joined.signals.items()},
                                joined.units, joined.descriptions, dict(meta))


class SteadyKeeper:
    """The ``names`` signals of the samples that may fall into the run's steady window (see
    :func:`afc_studio.evaluate.summary.steady_window`): those after the first event never
    are; before it, only the last 10 s may be. ``meta`` is the run's (its event times)."""

    def __init__(self, meta: Mapping[str, Any], names: Collection[str]) -> None:
        events = [float(t) for t in meta.get("event_times_s", [])]
        self.event = min(events) if events else math.inf
        self.names = tuple(dict.fromkeys(names))
        self.first_time: float | None = None
        self.last_time = math.nan
        self._window: list[SimulationResult] = []
        self._frozen = False

    def add(self, chunk: SimulationResult) -> None:
        """The next samples of the run."""
        if len(chunk) == 0:
            return
        if self.first_time is None:
            self.first_time = float(chunk.time[0])
        self.last_time = float(chunk.time[-1])
        if self._frozen or chunk.time[0] > self.event + 1e-9:
            self._frozen = True
            return
        self._window.append(SimulationResult(chunk.time, {n: chunk[n] for n in self.names}, chunk.units))
        horizon = min(float(chunk.time[-1]), self.event) - STEADY_WINDOW_S - MARGIN_S
        while len(self._window) > 1 and self._window[0].time[-1] < horizon:
            self._window.pop(0)

    def span(self) -> tuple[float, float]:
        """(start, end) of the steady window, s, once the run has ended."""
        assert self.first_time is not None
        end = min(self.event, self.last_time)
        return max(self.first_time, end - STEADY_WINDOW_S), end

    def window(self, meta: Mapping[str, Any]) -> SimulationResult:
        """The steady window's samples (half-open when the event ends it, as
        :func:`afc_studio.evaluate.summary.steady_samples`), with ``meta``."""
        start, end = self.span()
        return SimulationResult.concatenate(self._window, dict(meta)).between(
            start, end, before_end=self.event <= self.last_time)
