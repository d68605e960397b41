"""Level of detail for plots of long runs: min/max per bucket (about a pixel column).

A curve of millions of samples is drawn from its envelope: each bucket of samples gives its
lowest and its highest sample, at their own times and in time order, so every peak and dip
stays visible and the curve has at most two points per bucket whatever the run's length.
Stored runs are read one curve at a time, only over the visible window
(:func:`window_curves`); zooming in reads the window again at full detail.
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from afc_studio.engine.store import AnyResult

BUCKETS = 2000  # a wide plot's pixel columns, with some to spare
DIRECT_POINTS = 50_000  # up to this many samples (500 s at 10 ms) a window is drawn as it is


def envelope(x: np.ndarray, y: np.ndarray, buckets: int = BUCKETS) -> tuple[np.ndarray, np.ndarray]:
    """(x, y) reduced to the lowest and highest sample of each of ``buckets`` equal runs of
    samples, in time order; unchanged when it has no more than 2 × ``buckets`` samples."""
    n = y.shape[0]
    if n <= 2 * buckets:
        return x, y
    per = -(-n // buckets)
    rows = -(-n // per)
    padded = np.empty(rows * per)
    padded[:n] = y
    padded[n:] = y[-1]  # the last bucket's padding repeats its last sample
    table = padded.reshape(rows, per)
    low, high = table.argmin(axis=1), table.argmax(axis=1)
    first, second = np.minimum(low, high), np.maximum(low, high)
    base = np.arange(rows) * per
    index = np.minimum(np.column_stack((base + first, base + second)).ravel(), n - 1)
    return x[index], y[index]


def window_curves(result: AnyResult, keys: Iterable[str], start: float, end: float,
                  buckets: int = BUCKETS) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The curves ``keys`` of ``result`` between ``start`` and ``end`` (s), each as its
    envelope when the window holds more than :data:`DIRECT_POINTS` samples: a signal name,
    or ``velocity_k`` / ``tension_k`` for volume k; torques in kN·m. A stored run reads the
    window's time and one column per curve, nothing else."""
    window = result.between(start, end)
    time = window.time
    reduce = len(window) > DIRECT_POINTS
    curves: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    for key in keys:
        values = _curve(window, key)
        if values is not None:
            curves[key] = envelope(time, values, buckets) if reduce else (time, values)
    return curves


def _curve(window: AnyResult, key: str) -> np.ndarray | None:
    kind, _, number = key.partition("_")
    if kind in ("velocity", "tension") and number.isdigit():
        k = int(number)
        return window.element(kind, k) if kind in window.signals and k <= window.elements else None
    if key not in window.signals:
        return None
    scale = 1e-3 if key.endswith("_torque") else 1.0  # N·m → kN·m
    return window[key] * scale
