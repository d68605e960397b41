"""The one result object of a simulation: a time vector and named signals with units.

Plots, evaluation, reports and exports all read this; none of them recompute physics.
A signal is either a time series (shape ``(samples,)``) or one series per control
volume (shape ``(samples, elements)``, volume 1 in column 0).
"""

from __future__ import annotations

import csv
from collections.abc import Iterable, Iterator
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

CSV_BLOCK_CELLS = 1 << 20  # values formatted at a time: the CSV writer's memory, not the run's
# How a unit is spelled in a column name (CSV, MAT): "head_motor_speed_rpm", "tension_1_kN".
UNIT_SUFFIX = {"r/min": "rpm", "N·m": "Nm", "kW": "kW", "m/s": "m_s", "t/h": "t_h",
               "kN": "kN", "%": "pct", "1": "", "s": "s", "mm/s": "mm_s", "l/min": "l_min"}


@dataclass
class SimulationResult:
    """Time in s; ``signals[name]`` in ``units[name]``; ``meta`` describes the run.

    ``meta`` keys: scenario, elements, dt_s, status ("finished", "cancelled", "failed"),
    message, solve_wall_time_s, drives (the drives' names, e.g. [head, tail], which prefix
    their signals: ``head_motor_speed``), rated_power_kW, breakdown_speed_rpm and
    synchronous_speed_rpm (one per drive, in that order), event_times_s, bulk_per_m_kg.
    """

    time: np.ndarray
    signals: dict[str, np.ndarray]
    units: dict[str, str]
    descriptions: dict[str, str] = field(default_factory=dict)
    meta: dict[str, Any] = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        try:
            return self.signals[name]
        except KeyError:
            raise KeyError(f"no signal {name!r}; the result has {', '.join(self.signals)}") from None

    def __len__(self) -> int:
        return int(self.time.shape[0])

    @property
    def elements(self) -> int:
        return int(self.signals["tension"].shape[1])

    @property
    def duration(self) -> float:
        return float(self.time[-1] - self.time[0]) if len(self) else 0.0

    def between(self, start: float, end: float, *, before_end: bool = False) -> SimulationResult:
        """The samples with start ≤ t ≤ end (times in s); start ≤ t < end with ``before_end``."""
        last = self.time < end - 1e-9 if before_end else self.time <= end + 1e-9
        mask = (self.time >= start - 1e-9) & last
        return replace(self, time=self.time[mask],
                       signals={k: v[mask] for k, v in self.signals.items()})

    def element(self, name: str, number: int) -> np.ndarray:
        """The series of volume ``number`` (1-based, as in the spec) of a per-volume signal."""
        data = self[name]
        if data.ndim != 2 or not 1 <= number <= data.shape[1]:
            raise IndexError(f"{name}: element {number} is not from 1 to {self.elements}")
        return data[:, number - 1]

    def columns(self) -> Iterator[tuple[str, np.ndarray]]:
        """Flat named columns ``name_unit`` (per-volume signals as ``name_k_unit``)."""
        yield "time_s", self.time
        for name, data in self.signals.items():
            suffix = UNIT_SUFFIX.get(self.units[name], self.units[name])
            tail = f"_{suffix}" if suffix else ""
            if data.ndim == 1:
                yield f"{name}{tail}", data
            else:
                for j in range(data.shape[1]):
                    yield f"{name}_{j + 1}{tail}", data[:, j]

    def to_csv(self, path: str | Path) -> None:
        """One header row of names with units, then one row per sample (9 significant digits).

        Written in blocks of rows, so memory does not grow with the run's length."""
        write_csv(path, self, [self])

    def blocks(self, names: Iterable[str] | None = None) -> Iterator[SimulationResult]:
        """The samples in pieces (here: itself, or its ``names`` signals), as a stored
        result gives them: code that reduces over a run works on either."""
        if names is None:
            yield self
        else:
            yield replace(self, signals={n: self.signals[n] for n in names})

    @classmethod
    def concatenate(cls, parts: Iterable[SimulationResult], meta: dict[str, Any]) -> SimulationResult:
        """Join consecutive chunks of one run."""
        parts = list(parts)
        if not parts:
            raise ValueError("nothing was computed")
        first = parts[0]
        if len(parts) == 1:  # shares the arrays: a long run is not held twice
            return replace(first, meta=meta)
        return cls(
            time=np.concatenate([p.time for p in parts]),
            signals={k: np.concatenate([p.signals[k] for p in parts]) for k in first.signals},
            units=dict(first.units),
            descriptions=dict(first.descriptions),
            meta=meta,
        )


def write_csv(path: str | Path, header: SimulationResult, parts: Iterable[SimulationResult]) -> None:
    """The CSV of consecutive ``parts`` of one run under the column names of ``header`` (a
    result with the same signals): rows formatted a block at a time (9 significant digits)."""
    names = [name for name, _ in header.columns()]
    line = ",".join(["%.9g"] * len(names)) + "\r\n"  # csv's dialect: CRLF, no quoting needed
    block = max(1, CSV_BLOCK_CELLS // len(names))
    with open(path, "w", newline="", encoding="utf-8") as handle:
        csv.writer(handle).writerow(names)
        for part in parts:
            cols = [column for _, column in part.columns()]
            for start in range(0, len(part), block):
                rows = np.column_stack([c[start:start + block] for c in cols]).tolist()
                handle.write("".join(line % tuple(row) for row in rows))
