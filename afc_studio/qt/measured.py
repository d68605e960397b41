"""Measured time series of the session: a CSV or .xlsx file read once, its columns mapped to model signals,
overlaid as dashed curves on the plots of stage 2 and stage 3 and used by calibrations.

A file has a header row of names (a unit may follow in brackets, ``power (kW)`` or
``power [kW]``, or as the name's last word, ``power kW`` or ``power_kW``), a time column in s
and numeric rows; :mod:`afc_studio.calibrate.measured` reads it. Each column used is
mapped to a model signal (``head_motor_power``, ``tension`` of a volume, …) in a unit of
:data:`afc_studio.calibrate.targets.UNITS`; an overlay converts it to the plot's unit.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QObject, Signal

from afc_studio.calibrate.measured import column_unit, read_table
from afc_studio.calibrate.targets import UNITS
from afc_studio.qt.plots import add_curve, drive_text

# Model signals a measured column can stand for: each drive's (label for its label ``{drive}``,
# signal suffix, unit of the model), then the chain's (signal, label, unit, per volume).
DRIVE_SIGNALS: tuple[tuple[str, str, str], ...] = (
    (QT_TRANSLATE_NOOP("measured", "{drive} motor power"), "motor_power", "kW"),
    (QT_TRANSLATE_NOOP("measured", "{drive} motor speed"), "motor_speed", "r/min"),
    (QT_TRANSLATE_NOOP("measured", "{drive} motor torque"), "motor_torque", "N·m"),
    (QT_TRANSLATE_NOOP("measured", "{drive} stator current"), "stator_current", "A"),
)
CHAIN_SIGNALS: tuple[tuple[str, str, str, bool], ...] = (
    ("chain_speed", QT_TRANSLATE_NOOP("measured", "Mean chain speed"), "m/s", False),
    ("capacity", QT_TRANSLATE_NOOP("measured", "Capacity at the head"), "t/h", False),
    ("tension", QT_TRANSLATE_NOOP("measured", "Chain tension of a volume"), "kN", True),
    ("velocity", QT_TRANSLATE_NOOP("measured", "Chain velocity of a volume"), "m/s", True),
)


def model_signals(drives: Sequence[str]) -> list[tuple[str, str, str, bool]]:
    """(signal, label shown, unit of the model, per volume) of every signal a measured column
    can stand for in a project with the drives ``drives`` (their names)."""
    each = [(f"{name}_{suffix}", QCoreApplication.translate("measured", label).format(drive=drive_text(name)),
             unit, False) for label, suffix, unit in DRIVE_SIGNALS for name in drives]
    return each + [(signal, QCoreApplication.translate("measured", label), unit, per)
                   for signal, label, unit, per in CHAIN_SIGNALS]


@dataclass
class MeasuredFile:
    """The numbers of a CSV file: ``columns[name]`` against ``time`` (s)."""

    path: Path
    time_column: str
    time: np.ndarray
    columns: dict[str, np.ndarray]
    units: dict[str, str]  # from the header, "" when it names none


def read_measured(path: str | Path, time_column: str | None = None) -> MeasuredFile:
    """Read a measured CSV or .xlsx file (:func:`afc_studio.calibrate.measured.read_table`:
    delimiter and decimal comma detected, units from the header); the time column is
    ``time_column`` or the first. Raises ValueError saying what is wrong with the file."""
    table = read_table(path, time_column)
    time_column = time_column or table.header[0]
    columns = {h: table.column(h) for h in table.header if h != time_column}
    units = {h: table.units[h] for h in columns}  # a store says its units, a CSV its header
    return MeasuredFile(table.path, time_column, table.column(time_column), columns, units)


@dataclass(frozen=True)
class Mapping:
    """A measured column standing for a model signal (of a volume, for a per-volume signal)."""

    column: str
    signal: str
    unit: str
    element: int | None = None

    def legend(self) -> str:
        """``measured head power``, with the volume where the name does not give it."""
        name = column_unit(self.column)[0]
        if self.element is not None and f"F{self.element}" not in name:
            name += f" (F{self.element})"
        return QCoreApplication.translate("measured", "measured {column}").format(column=name)


def conversion(unit: str, to: str) -> float:
    """Factor from ``unit`` to ``to``; raises ValueError when they measure different things."""
    if unit not in UNITS or to not in UNITS or UNITS[unit][0] != UNITS[to][0]:
        raise ValueError(f"a value in {unit or '(no unit)'} cannot be shown in {to}")
    return UNITS[unit][1] / UNITS[to][1]


@dataclass
class MeasuredSet:
    """A loaded file and its mapped columns."""

    file: MeasuredFile
    mappings: list[Mapping] = field(default_factory=list)

    def series(self, signal: str, element: int | None, unit: str) -> list[tuple[str, np.ndarray, np.ndarray]]:
        """(legend, time s, values in ``unit``) of every column mapped to the signal."""
        out = []
        for m in self.mappings:
            if m.signal == signal and (element is None or m.element == element):
                values = self.file.columns[m.column] * conversion(m.unit, unit)
                out.append((m.legend(), self.file.time, values))
        return out


class MeasuredSeries(QObject):
    """The session's measured series (None until a file is loaded); ``changed`` follows
    every load or mapping change."""

    changed = Signal()

    def __init__(self, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self.current: MeasuredSet | None = None

    def set(self, measured: MeasuredSet | None) -> None:
        self.current = measured
        self.changed.emit()

    def series(self, signal: str, element: int | None, unit: str) -> list[tuple[str, np.ndarray, np.ndarray]]:
        return [] if self.current is None else self.current.series(signal, element, unit)


class PlotOverlay(QObject):
    """Dashed measured curves on one plot: ``wanted()`` gives the (signal, volume or None,
    the plot's unit) shown there now; redrawn when the measured series change and on
    :meth:`refresh`."""

    def __init__(
        self,
        measured: MeasuredSeries,
        widget: pg.PlotWidget,
        wanted: Callable[[], list[tuple[str, int | None, str]]],
    ) -> None:
        super().__init__(widget)
        self._measured, self._widget, self._wanted = measured, widget, wanted
        self.curves: list[pg.PlotDataItem] = []
        measured.changed.connect(self.refresh)
        self.refresh()

    def refresh(self) -> None:
        item = self._widget.getPlotItem()
        for curve in self.curves:
            item.removeItem(curve)
        self.curves = []
        index = 6  # black in the palette: a measurement stands apart from the model's colours
        for signal, element, unit in self._wanted():
            for legend, time, values in self._measured.series(signal, element, unit):
                curve = add_curve(self._widget, legend, index, dashed=True)
                curve.setData(time, values)
                self.curves.append(curve)
                index += 1


# Stage 2's live plots (attribute of RunPlots): their unit, each drive's signal suffix shown
# there (one per drive of the plots) and the chain's signals.
_STAGE2 = {
    "speed": ("r/min", "motor_speed", ()),
    "torque": ("kN·m", "motor_torque", ()),
    "power": ("kW", "motor_power", ()),
    "current": ("A", "stator_current", ()),
    "velocity": ("m/s", "", ("velocity", "chain_speed")),
    "tension": ("kN", "", ("tension",)),
    "capacity": ("t/h", "", ("capacity",)),
}


def overlay_run_plots(measured: MeasuredSeries, plots: Any) -> list[PlotOverlay]:
    """Measured curves on stage 2's live plots (a ``RunPlots``), each on the plot of its
    signal (a drive's on its plot while the plots show that drive)."""
    overlays = []
    for name, (unit, suffix, signals) in _STAGE2.items():
        def wanted(unit: str = unit, suffix: str = suffix, signals: tuple[str, ...] = signals) -> Any:
            drives = [f"{d}_{suffix}" for d in plots.drives] if suffix else []
            return [(s, None, unit) for s in (*drives, *signals)]

        overlays.append(PlotOverlay(measured, getattr(plots, name), wanted))
    return overlays


def overlay_choice_plot(
    measured: MeasuredSeries, widget: pg.PlotWidget, choice: Callable[[], tuple[str, str, int]]
) -> PlotOverlay:
    """Measured curves on stage 3's overlay plot: ``choice()`` gives its signal key (as in
    stage 3's OVERLAYS: ``head_motor_power``, ``tension:1``, ``tension:half``…), unit and n."""

    def wanted() -> list[tuple[str, int | None, str]]:
        key, unit, n = choice()
        signal, _, where = key.partition(":")
        if not where:
            return [(signal, None, unit)]
        element = {"half": n // 2, "half+1": n // 2 + 1, "n": n}.get(where) or int(where)
        return [(signal, element, unit)]

    return PlotOverlay(measured, widget, wanted)
