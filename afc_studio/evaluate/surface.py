"""The tension surface: a per-volume signal over time and place along the loop, thinned in time.

Stage 3's heat map, its CSV export and the report's figure all read :func:`surface`. A long
run holds far more samples than a picture has pixels, so the time axis is cut into at most
``rows`` bins of whole samples, read one bin at a time (a result kept on disk is never read
whole); each bin keeps, per place, the value of the largest magnitude (tension peaks survive)
or the mean (speed).
"""

from __future__ import annotations

import csv
import itertools
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from afc_studio.atomic import atomic_output
from afc_studio.engine.result import SimulationResult

SURFACE_ROWS = 600  # time bins: finer than a page or a plot resolves
SIGNALS = {"tension": "peak", "velocity": "mean"}  # the surfaces offered, and how a bin is thinned


@dataclass(frozen=True)
class Surface:
    """``values[r, c]`` at time ``time[r]`` (s, a bin's middle) and loop place ``position[c]`` (m
    from the head sprocket along the loaded run, the tail sprocket at half the loop)."""

    signal: str
    unit: str
    time: np.ndarray
    position: np.ndarray
    values: np.ndarray
    loop_length_m: float
    jam: tuple[float, float] | None  # (time s, loop place m) of the jam
    tail_extension_m: np.ndarray | None  # the tensioner's extension in each bin (its mean)

    @property
    def tail_position_m(self) -> float:
        """Loop place of the tail sprocket, m."""
        return self.loop_length_m / 2.0


def loop_places(signal: str, elements: int, loop_length: float) -> np.ndarray:
    """Loop place (m) of each column: a volume's centre (velocity) or the middle of the spring
    that joins volume j to j + 1 (tension), from the head sprocket at 0."""
    ell = loop_length / elements
    offset = 0.5 if signal == "tension" else 0.0
    return (np.arange(elements) + offset) * ell


def _bins(samples: int, rows: int) -> np.ndarray:
    """Edges of at most ``rows`` bins of whole samples."""
    count = max(1, min(rows, samples))
    return np.unique(np.linspace(0, samples, count + 1).round().astype(int))


def _thin(data: np.ndarray, edges: np.ndarray, how: str) -> np.ndarray:
    """Each bin of ``data``'s rows as one row: the value of largest magnitude, or the mean."""
    out = np.empty((edges.size - 1, *data.shape[1:]))
    for r, (a, b) in enumerate(itertools.pairwise(edges)):
        block = np.asarray(data[a:b], dtype=float)
        if how == "mean":
            out[r] = block.mean(axis=0)
        else:
            pick = np.abs(block).argmax(axis=0)
            out[r] = np.take_along_axis(block, pick[None, ...], axis=0)[0]
    return out


def surface(result: SimulationResult, signal: str = "tension", rows: int = SURFACE_ROWS) -> Surface:
    """The surface of ``signal`` (one of :data:`SIGNALS`) of a run with at least one sample."""
    if signal not in SIGNALS:
        raise ValueError(f"signal = {signal!r}: one of {', '.join(SIGNALS)}")
    if len(result) == 0:
        raise ValueError("the run has no samples")
    data = result[signal]
    edges = _bins(len(result), rows)
    time = np.asarray(result.time, dtype=float)
    middle = 0.5 * (time[edges[:-1]] + time[edges[1:] - 1])
    loop_m = result.meta.get("loop_length_m")  # a result from before it was kept: 1 m a volume
    loop = float(loop_m) if loop_m is not None else float(data.shape[1])
    jam = None
    place, when = result.meta.get("jam_place_m"), result.meta.get("jam_time_s")
    if place is not None and when is not None:
        jam = (float(when), float(place))
    extension = None
    if "tail_frame_extension" in result.signals:
        extension = _thin(result["tail_frame_extension"], edges, "mean")
    return Surface(signal=signal, unit=result.units[signal], time=middle,
                   position=loop_places(signal, data.shape[1], loop),
                   values=_thin(data, edges, SIGNALS[signal]), loop_length_m=loop, jam=jam,
                   tail_extension_m=extension)


def write_surface_csv(found: Surface, path: str | Path) -> None:
    """One header row (time, then each loop place in m), then one row per time bin."""
    with atomic_output(Path(path)) as tmp, open(tmp, "w", newline="", encoding="utf-8") as handle:
        writer = csv.writer(handle)
        writer.writerow([f"time_s \\ {found.signal}_{found.unit} at loop place_m",
                         *(f"{p:.6g}" for p in found.position)])
        for t, row in zip(found.time, found.values, strict=True):
            writer.writerow([f"{t:.9g}", *(f"{v:.9g}" for v in row)])
