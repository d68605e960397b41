"""What every source does to its raw samples before they become frames: convert each value to
its model unit and check it (:class:`Conditioner`), and watch the clock (:class:`Clock`).

A value is dropped into ``Frame.flags`` (with the reason) when it is not a finite number, or
when it lies outside the range its mapping allows. The clock turns the source's time stamps
into ``Frame.time_s``, rising: a stamp that goes backwards (a controller's clock set back, a
server restarted on another clock) is a :class:`~afc_studio.monitor.frames.Gap` after which the
time goes on from where it was; a step forwards by more than :data:`JUMP_INTERVALS` sample
intervals is a Gap over the missing time.
"""

from __future__ import annotations

import math
from collections.abc import Hashable, Mapping
from dataclasses import dataclass
from typing import Generic, TypeVar

from afc_studio.monitor.frames import Frame, Gap

K = TypeVar("K", bound=Hashable)  # what a source keys its raw values by (a name, a handle)
JUMP_INTERVALS = 5.0  # a step of more sample intervals than this is a gap, not jitter


@dataclass(frozen=True)
class Channel:
    """How one raw value becomes a model signal: ``(raw × scale + offset)`` in the mapping's
    unit, flagged outside [``low``, ``high``] (that unit), then × ``factor`` to the model's."""

    signal: str
    factor: float = 1.0
    scale: float = 1.0
    offset: float = 0.0
    low: float | None = None
    high: float | None = None
    unit: str = ""  # the mapping's unit, for the flags' text


class Conditioner(Generic[K]):
    """Applies :class:`Channel` s to raw samples (``key → value``)."""

    def __init__(self, channels: Mapping[K, Channel]) -> None:
        self.channels = dict(channels)

    def value(self, key: K, raw: object) -> tuple[float | None, str]:
        """(model value, "") or (None, why it was dropped) for the raw value of ``key``."""
        channel = self.channels[key]
        if isinstance(raw, bool) or not isinstance(raw, int | float):
            return None, f"not a number ({type(raw).__name__})"
        value = float(raw) * channel.scale + channel.offset
        if not math.isfinite(value):
            return None, "not a finite number (NaN or ±∞)"
        unit = f" {channel.unit}" if channel.unit else ""
        if channel.low is not None and value < channel.low:
            return None, f"{value:.6g}{unit} below the allowed min {channel.low:g}{unit}"
        if channel.high is not None and value > channel.high:
            return None, f"{value:.6g}{unit} above the allowed max {channel.high:g}{unit}"
        return value * channel.factor, ""

    def frame(self, time_s: float, raw: Mapping[K, object],
              flags: Mapping[str, str] | None = None) -> Frame:
        """The frame of one sample: ``raw`` by key, ``flags`` already known (a bad status)."""
        values: dict[str, float] = {}
        dropped = dict(flags or {})
        for key, item in raw.items():
            value, why = self.value(key, item)
            signal = self.channels[key].signal
            if value is None:
                dropped[signal] = why
            else:
                values[signal] = value
        return Frame(time_s, values, dropped)


class Clock:
    """The source's time stamps (s) as rising frame times: ``stamp − origin`` (``origin``
    None: the first stamp, so the first frame is at 0 s).

    ``interval_s`` is the nominal sample interval (the gaps' threshold is
    :data:`JUMP_INTERVALS` of it); ``None`` learns it from the first step."""

    def __init__(self, interval_s: float | None = None, origin: float | None = None) -> None:
        self.interval_s = interval_s
        self._origin: float | None = origin
        self._last_stamp: float | None = None
        self.last_s: float | None = None  # the last frame time handed out

    @property
    def last_stamp(self) -> float | None:
        """The last raw stamp seen (s)."""
        return self._last_stamp

    def step(self, stamp: float, outage: str = "") -> tuple[float, Gap | None]:
        """(frame time, the gap before it or None) for a sample stamped ``stamp`` (s). With
        ``outage`` (why no samples came: a lost connection) a gap is reported whatever the step."""
        if self._last_stamp is None or self.last_s is None or self._origin is None:
            if self._origin is None:
                self._origin = stamp
            self._last_stamp, self.last_s = stamp, stamp - self._origin
            return self.last_s, None
        step = stamp - self._last_stamp
        last = self.last_s
        gap: Gap | None = None
        if step <= 0.0:
            # Backwards (or standing): the time goes on one interval after the last sample,
            # so frame times keep rising; the stamps count from here.
            ahead = self.interval_s or 1e-3
            self._origin = stamp - (last + ahead)
            reason = (f"clock jump: the time stamps went back by {-step:.6g} s"
                      if step < 0 else "clock jump: a time stamp repeated")
            gap = Gap(last, last + ahead, f"{outage}; {reason}" if outage else reason)
        else:
            if self.interval_s is None:
                self.interval_s = step
            if outage:
                gap = Gap(last, stamp - self._origin, outage)
            elif step > JUMP_INTERVALS * self.interval_s:
                gap = Gap(last, stamp - self._origin,
                          f"clock jump: no samples for {step:.6g} s (the sample interval is "
                          f"{self.interval_s:.6g} s)")
        self._last_stamp = stamp
        self.last_s = stamp - self._origin
        return self.last_s, gap
