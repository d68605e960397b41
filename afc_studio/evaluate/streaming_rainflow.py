"""Rainflow counting of many series at once, a piece at a time (ASTM E1049-85, 5.4.4).

The same cycles, in the same order, as ``rainflow.extract_cycles`` of each whole series
(which :mod:`afc_studio.evaluate.fatigue` counts): the reversals are found across pieces
(a plateau is one point; the first and the last sample count as reversals) and fed to the
three-point stack, whose residue stays bounded by the number of distinct levels of the
series, not by its length. So a run's fatigue is counted while it streams, without keeping
its history. Compiled with Numba: one call counts every volume of a chunk.
"""

from __future__ import annotations

import numba
import numpy as np

PHASE_EMPTY, PHASE_FIRST, PHASE_RUNNING = 0, 1, 2


@numba.njit(cache=True, nogil=True, inline="always")
def _push(j: int, value: float, stack: np.ndarray, size: np.ndarray, out: np.ndarray, k: int) -> int:
    """One reversal of series ``j`` onto its stack; cycles that close go to ``out`` rows
    (range, mean, count, series) from ``k``; returns the next free row."""
    s = size[j]
    stack[j, s] = value
    s += 1
    while s >= 3:
        x1, x2, x3 = stack[j, s - 3], stack[j, s - 2], stack[j, s - 1]
        if abs(x3 - x2) < abs(x2 - x1):
            break
        if s == 3:  # Y holds the starting point: half a cycle, the first point goes
            out[k, 0], out[k, 1], out[k, 2], out[k, 3] = abs(x1 - x2), 0.5 * (x1 + x2), 0.5, j
            stack[j, 0], stack[j, 1] = x2, x3
            s = 2
        else:  # a whole cycle: its peak and valley go
            out[k, 0], out[k, 1], out[k, 2], out[k, 3] = abs(x1 - x2), 0.5 * (x1 + x2), 1.0, j
            stack[j, s - 3] = x3
            s -= 2
        k += 1
    size[j] = s
    return k


@numba.njit(cache=True, nogil=True)
def _count(values: np.ndarray, step: float, phase: np.ndarray, x: np.ndarray, d_last: np.ndarray,
           stack: np.ndarray, size: np.ndarray, out: np.ndarray) -> int:
    rows, n = values.shape
    k = 0
    for j in range(n):
        for i in range(rows):
            # Rounded as np.round(values / step) * step would (rint: half to even).
            v = np.rint(values[i, j] / step) * step if step > 0.0 else values[i, j]
            if phase[j] == PHASE_RUNNING:
                if v == x[j]:
                    continue
                d = v - x[j]
                if d_last[j] * d < 0.0:
                    k = _push(j, x[j], stack, size, out, k)
                x[j], d_last[j] = v, d
            elif phase[j] == PHASE_FIRST:
                d_last[j] = v - x[j]
                k = _push(j, x[j], stack, size, out, k)
                x[j] = v
                phase[j] = PHASE_RUNNING
            else:
                x[j] = v
                phase[j] = PHASE_FIRST
    return k


@numba.njit(cache=True, nogil=True)
def _finish(phase: np.ndarray, x: np.ndarray, stack: np.ndarray, size: np.ndarray, out: np.ndarray) -> int:
    k = 0
    for j in range(phase.shape[0]):
        if phase[j] != PHASE_RUNNING:
            continue  # one sample or none: no cycle
        k = _push(j, x[j], stack, size, out, k)  # the last sample is a reversal
        for i in range(size[j] - 1):  # the residue: half cycles
            x1, x2 = stack[j, i], stack[j, i + 1]
            out[k, 0], out[k, 1], out[k, 2], out[k, 3] = abs(x1 - x2), 0.5 * (x1 + x2), 0.5, j
            k += 1
        size[j] = 0
    return k


class StreamingRainflow:
    """Rainflow counts of ``series`` parallel series fed in pieces of rows.

    :meth:`add` and :meth:`finish` return the cycles they closed as an array of rows
    (range, mean, count 1 or ½, series index)."""

    def __init__(self, series: int) -> None:
        self.phase = np.zeros(series, dtype=np.int8)
        self.x = np.zeros(series)
        self.d_last = np.zeros(series)
        self.size = np.zeros(series, dtype=np.int64)
        self.stack = np.zeros((series, 64))

    def _room(self, rows: int) -> None:
        """Stacks long enough for ``rows`` more reversals each."""
        needed = int(self.size.max(initial=0)) + rows + 2
        if needed > self.stack.shape[1]:
            bigger = np.zeros((self.stack.shape[0], max(needed, 2 * self.stack.shape[1])))
            bigger[:, :self.stack.shape[1]] = self.stack
            self.stack = bigger

    def add(self, values: np.ndarray, step: float = 0.0) -> np.ndarray:
        """Count the next rows (samples, series) of every series, each value rounded to a
        multiple of ``step`` first (0: as they are); the cycles they closed."""
        rows = values.shape[0]
        self._room(rows)
        # Each cycle takes a point off a stack: no more than the points pushed and held.
        out = np.empty(((rows + 1) * values.shape[1] + int(self.size.sum()), 4))
        k = _count(np.ascontiguousarray(values, dtype=np.float64), step, self.phase, self.x, self.d_last,
                   self.stack, self.size, out)
        return out[:k]

    def finish(self) -> np.ndarray:
        """The series end: the cycles of the residues (half cycles)."""
        self._room(1)
        out = np.empty((2 * int(self.size.sum()) + 2 * self.size.shape[0], 4))
        k = _finish(self.phase, self.x, self.stack, self.size, out)
        self.phase[:] = PHASE_EMPTY
        return out[:k]
