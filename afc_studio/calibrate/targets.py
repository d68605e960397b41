"""The model's side of each target: a summary figure, a signal's extreme, a measured series.

Summary figures are addressed by their JSON key path (``steady.motor_power_pct_rated[0]``),
so a plain dict and a typed summary with ``to_json()`` both work. Measured series are read
once (:mod:`afc_studio.calibrate.measured`, from the project's folder or a file the user
chose), converted to the unit of the model's signal and resampled with it onto an
even grid over the window.
"""

from __future__ import annotations

import math
from collections.abc import Collection
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from afc_studio.calibrate.measured import MeasuredFileError, MeasuredTable, read_table
from afc_studio.calibrate.parameters import CalibrationInputError, parse_path
from afc_studio.engine.result import SimulationResult
from afc_studio.files_policy import InputError, inside
from afc_studio.project.calibration import SeriesTarget, SignalTarget, SummaryTarget

# Units a measured column may use: (dimension, factor to the dimension's base unit).
UNITS: dict[str, tuple[str, float]] = {
    "W": ("power", 1.0), "kW": ("power", 1e3), "MW": ("power", 1e6),
    "N": ("force", 1.0), "kN": ("force", 1e3), "MN": ("force", 1e6),
    "N·m": ("torque", 1.0), "Nm": ("torque", 1.0), "kN·m": ("torque", 1e3), "kNm": ("torque", 1e3),
    "rad/s": ("speed", 1.0), "r/min": ("speed", math.pi / 30.0), "rpm": ("speed", math.pi / 30.0),
    "m/s": ("velocity", 1.0), "m/min": ("velocity", 1.0 / 60.0),
    "t/h": ("flow", 1.0 / 3.6), "kg/s": ("flow", 1.0),
    "A": ("current", 1.0), "kA": ("current", 1e3),
    "%": ("ratio", 0.01), "1": ("ratio", 1.0),
    "kg/m": ("linear mass", 1.0),
}


def summary_figure(summary: Any, path: str) -> float:
    """The number at a JSON key path of a run summary (dict, or anything with ``to_json()``)."""
    data = summary.to_json() if hasattr(summary, "to_json") else summary
    node: Any = data
    for token in parse_path(path):
        try:
            node = node[token]
        except (KeyError, IndexError, TypeError):
            raise CalibrationInputError(f"figure = {path!r}: the run summary has no {token!r}") from None
    if isinstance(node, bool) or not isinstance(node, int | float):
        raise CalibrationInputError(f"figure = {path!r}: {node!r} is not a number")
    return float(node)


def _series(result: SimulationResult, signal: str, element: int | None) -> np.ndarray:
    try:
        data = result[signal]
    except KeyError as exc:
        raise CalibrationInputError(str(exc.args[0])) from None
    if data.ndim == 2:
        if element is None:
            raise CalibrationInputError(f"signal = {signal!r}: one series per volume, give the element")
        return result.element(signal, element)
    return data


def signal_statistic(result: SimulationResult, target: SignalTarget) -> float:
    """Max, min or mean of a signal over the target's window, in the signal's unit."""
    end = result.duration if target.end_s is None else target.end_s
    window = result.between(target.start_s, end)
    if len(window) == 0:
        raise CalibrationInputError(
            f"{target.name}: no samples between {target.start_s:g} and {end:g} s"
        )
    data = _series(window, target.signal, target.element)
    if target.statistic == "max":
        return float(np.max(data))
    return float(np.min(data) if target.statistic == "min" else np.mean(data))


@dataclass(frozen=True)
class MeasuredColumn:
    """A measured column in the unit of its model signal, on the file's time base."""

    signal: str
    element: int | None
    values: np.ndarray
    tolerance: float  # in the model signal's unit


@dataclass(frozen=True)
class MeasuredSeries:
    time: np.ndarray  # s
    columns: list[MeasuredColumn]


def _conversion(unit: str, to: str, what: str) -> float:
    """Factor from ``unit`` to ``to`` (both in :data:`UNITS`)."""
    for u in (unit, to):
        if u not in UNITS:
            raise CalibrationInputError(f"{what}: unit {u!r} unknown (known: {', '.join(UNITS)})")
    (dim_a, fa), (dim_b, fb) = UNITS[unit], UNITS[to]
    if dim_a != dim_b:
        raise CalibrationInputError(f"{what}: a {dim_a} in {unit} cannot be compared with {to}")
    return fa / fb


def series_path(target: SeriesTarget, base_dir: Path, chosen: Collection[Path] = ()) -> Path:
    """The measured file of a series target: inside the project's folder ``base_dir`` (an
    absolute path or one leading out of it is refused, :mod:`afc_studio.files_policy`), or one
    of the files the user ``chosen`` explicitly (in a dialog) wherever it is."""
    named = Path(target.file)
    wanted = named if named.is_absolute() else Path(base_dir) / named
    for path in chosen:
        if Path(path).resolve() == wanted.resolve():
            return Path(path)
    try:
        return inside(base_dir, target.file, f"{target.name}: file")
    except InputError as exc:
        raise CalibrationInputError(str(exc), "file") from None


def read_series_file(target: SeriesTarget, base_dir: Path, chosen: Collection[Path] = ()) -> MeasuredTable:
    """The measured file of a series target, read and checked (see :func:`series_path`)."""
    path = series_path(target, base_dir, chosen)
    try:
        table = read_table(path, target.time_column)
    except MeasuredFileError as exc:
        raise CalibrationInputError(f"{target.name}: {exc}", "file") from None
    for c in target.columns:
        if c.column not in table.header:
            raise CalibrationInputError(f"{target.name}: {path} has no column {c.column!r}", "columns")
    return table


def load_series(target: SeriesTarget, base_dir: Path, signal_units: dict[str, str],
                table: MeasuredTable | None = None) -> MeasuredSeries:
    """The target's measured columns converted to model units (``table``: the file already
    read by :func:`read_series_file`, else it is read now)."""
    if table is None:
        table = read_series_file(target, base_dir)
    columns = []
    for c in target.columns:
        if c.signal not in signal_units:
            raise CalibrationInputError(f"{target.name}: no model signal {c.signal!r}", "columns")
        factor = _conversion(c.unit, signal_units[c.signal], f"{target.name}: column {c.column}")
        columns.append(MeasuredColumn(c.signal, c.element, table.column(c.column) * factor,
                                      c.tolerance * factor))
    return MeasuredSeries(table.column(target.time_column), columns)


def series_residuals(result: SimulationResult, target: SeriesTarget, measured: MeasuredSeries) -> np.ndarray:
    """(model − measured)/tolerance on the window's grid, over √samples: the squares of one
    column sum to its (RMS deviation / tolerance)²."""
    start = max(target.start_s, float(measured.time[0]), float(result.time[0]))
    end = min(float(measured.time[-1]), float(result.time[-1]))
    if target.end_s is not None:
        end = min(end, target.end_s)
    if end <= start:
        raise CalibrationInputError(f"{target.name}: the measurement and the run share no time window")
    grid = np.linspace(start, end, target.samples)
    parts = []
    for c in measured.columns:
        model = np.interp(grid, result.time, _series(result, c.signal, c.element))
        meas = np.interp(grid, measured.time, c.values)
        parts.append((model - meas) / c.tolerance / math.sqrt(target.samples))
    return np.concatenate(parts)



def target_value(target: SummaryTarget | SignalTarget, result: SimulationResult, summary: Any) -> float:
    """The model's value of a scalar target."""
    if isinstance(target, SummaryTarget):
        return summary_figure(summary, target.figure)
    return signal_statistic(result, target)
