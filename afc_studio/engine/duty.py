"""A duty cycle unrolled into the shearer's cuts the kernel feeds from (kernel.D_* columns).

The pattern (``Scenario.duty_cycle``) repeats from ``loading.start_s``: each cut runs from the
shearer's position at its start, toward its end of the face at its haulage speed, turning at a
face end when its duration carries it beyond; an idle segment feeds nothing and leaves the
shearer where it is. Times fall on the step grid, and the shearer's position follows the
times on the grid, so the bulk fed per cut is the rate times its steps exactly.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from afc_studio.engine import kernel
from afc_studio.project.model import MAX_DUTY_REPEATS, DutyCycle, Loading

MAX_CUTS = 100_000  # rows of the unrolled pattern (4.8 MB)


def moved(position: float, direction: float, distance: float, face: float) -> float:
    """The shearer's position (m from the head) after ``distance`` m from ``position``, going
    toward the tail (``direction`` > 0) or the head, turning at the face ends (0 and ``face``)."""
    unfolded = position if direction > 0 else 2.0 * face - position
    w = (unfolded + distance) % (2.0 * face)
    return w if w <= face else 2.0 * face - w


def cuts(spec: Loading, cycle: DutyCycle, face: float, until: float,
         on_grid: Callable[[float], float]) -> np.ndarray:
    """(cuts, kernel.DUTY_COLUMNS): every cut of the pattern in time order, SI, up to the run's
    end ``until`` (s); ``face`` is the face length (m), ``on_grid`` places a time (s) on the step
    grid. ValueError (naming ``duty_cycle``) for a pattern that takes no time or unrolls into
    more than MAX_CUTS cuts or MAX_DUTY_REPEATS cycles."""
    rate = spec.feed_t_h / 3.6  # t/h → kg/s
    position = min(spec.shearer_position_m, face)
    t = on_grid(spec.start_s)
    end = on_grid(until)
    if cycle.hours:
        end = min(end, on_grid(spec.start_s + cycle.hours * 3600.0))
    rows: list[tuple[float, ...]] = []
    for _ in range(cycle.repeats or MAX_DUTY_REPEATS):
        began = t
        for segment in cycle.segments:
            speed = segment.haulage_m_min / 60.0
            direction = -1.0 if segment.kind == "cut_to_head" else 1.0
            length = segment.duration_s
            if segment.kind != "idle" and length == 0:  # until the face end
                distance = position if direction < 0 else face - position
                length = distance / speed if speed > 0 else math.inf  # a denormal speed
            stop = on_grid(min(t + length, end))
            if segment.kind != "idle" and stop > t:
                rows.append((t, stop, rate, position, direction, speed))
                position = moved(position, direction, speed * (stop - t), face)
            t = stop
            if t >= end:  # the pattern's hours or the run are over
                return _table(rows)
        if t == began:
            raise ValueError(f"duty_cycle: the pattern takes no time from the shearer's position "
                             f"{position:g} m (cuts to the face end it stands at, no idle time)")
        if len(rows) > MAX_CUTS:
            raise ValueError(f"duty_cycle: unrolls into more than {MAX_CUTS} cuts; make the "
                             "segments longer or the repeats or hours fewer")
    if not cycle.repeats:
        raise ValueError(f"duty_cycle.hours = {cycle.hours:g}: holds more than {MAX_DUTY_REPEATS} "
                         f"cycles of {t - began:g} s; make the segments longer or the hours fewer")
    return _table(rows)


def _table(rows: list[tuple[float, ...]]) -> np.ndarray:
    return np.array(rows, dtype=float).reshape(-1, kernel.DUTY_COLUMNS)
