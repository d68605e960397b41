"""The Monitor page's live plots: the drives measured against the model, the estimated tension
of chosen places with its band, and the tension along the loop now.

Every plot is :func:`~afc_studio.qt.plots.make_plot`'s (unit-labelled axes, legend below the
axis, crosshair, export); a drive's measured and model curves share its colour, the model's
dashed and drawn over the noisier measurement. The band is the estimate's ±2 standard
deviations (the ensemble's spread), a :class:`pyqtgraph.FillBetweenItem` between two
unlabelled curves.
"""

from __future__ import annotations

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt
from PySide6.QtWidgets import QWidget

from afc_studio.qt.monitor_live import WINDOW_S, MonitorHistory
from afc_studio.qt.plots import PALETTE, add_curve, drive_text, make_plot

BAND_SD = 2.0  # the band's half-width, in standard deviations
BAND_ALPHA = 60  # of 255: the curve stays readable through its band
JAM_COLOUR = "#c62828"
# The places whose tension is plotted over time (keys of experiment.places), as labelled.
PLACE_NAMES = {
    "head": QT_TRANSLATE_NOOP("MonitorPlots", "head sprocket"),
    "upper run middle": QT_TRANSLATE_NOOP("MonitorPlots", "upper run, middle"),
    "tail": QT_TRANSLATE_NOOP("MonitorPlots", "tail sprocket"),
    "return run middle": QT_TRANSLATE_NOOP("MonitorPlots", "return run, middle"),
}
# The drive plots: (attribute, signal suffix, title, axis, unit).
DRIVE_PLOTS = (
    ("power", "motor_power", QT_TRANSLATE_NOOP("MonitorPlots", "Motor power: measured and model"),
     QT_TRANSLATE_NOOP("MonitorPlots", "Power"), "kW"),
    ("speed", "sprocket_speed", QT_TRANSLATE_NOOP("MonitorPlots", "Sprocket speed: measured and model"),
     QT_TRANSLATE_NOOP("MonitorPlots", "Speed"), "r/min"),
)


def _tr(text: str) -> str:
    return QCoreApplication.translate("MonitorPlots", text)


def band(widget: pg.PlotWidget, index: int) -> tuple[pg.PlotDataItem, pg.PlotDataItem]:
    """Two unlabelled edge curves with the fill between them, in palette colour ``index``."""
    colour = pg.mkColor(PALETTE[index % len(PALETTE)])
    edge = pg.mkPen(colour.red(), colour.green(), colour.blue(), BAND_ALPHA)
    low, high = pg.PlotDataItem(pen=edge), pg.PlotDataItem(pen=edge)
    brush = pg.mkBrush(colour.red(), colour.green(), colour.blue(), BAND_ALPHA)
    fill = pg.FillBetweenItem(low, high, brush=brush)
    item = widget.getPlotItem()
    for part in (low, high, fill):
        item.addItem(part)
    return low, high


class MonitorPlots:
    """The four live plots of the Monitor page, fed from a :class:`MonitorHistory`."""

    def __init__(self, parent: QWidget | None = None) -> None:
        translate = QCoreApplication.translate
        self.power, self.speed = (
            make_plot(_tr(str(title)), _tr(str(axis)), unit, parent=parent, legend_columns=2)
            for _name, _signal, title, axis, unit in DRIVE_PLOTS)
        self.tension = make_plot(
            translate("MonitorPlots", "Estimated chain tension (band: ±2 sd)"),
            translate("MonitorPlots", "Tension"), "kN", parent=parent, legend_columns=2)
        self.profile = make_plot(
            translate("MonitorPlots", "Tension along the loop now (band: ±2 sd)"),
            translate("MonitorPlots", "Tension"), "kN",
            translate("MonitorPlots", "Place along the loop from the head"), "m", parent=parent,
            legend_columns=2)
        self.widgets: list[pg.PlotWidget] = [self.power, self.speed, self.tension, self.profile]
        for widget in (self.speed, self.tension):
            widget.setXLink(self.power)
        self._curves: dict[str, pg.PlotDataItem] = {}
        self._bands: dict[str, tuple[pg.PlotDataItem, pg.PlotDataItem]] = {}
        self.drives: tuple[str, ...] = ()
        for index, (place, label) in enumerate(PLACE_NAMES.items()):
            self._bands[f"tension:{place}"] = band(self.tension, index)
            self._curves[f"tension:{place}"] = add_curve(self.tension, _tr(str(label)), index, width=2.0)
        self._bands["profile"] = band(self.profile, 0)
        self._curves["profile"] = add_curve(
            self.profile, translate("MonitorPlots", "estimated tension"), 0, width=2.0)
        self.tail_line = pg.InfiniteLine(
            angle=90, pen=pg.mkPen("#555555", width=1.0, style=Qt.PenStyle.DashLine),
            label=translate("MonitorPlots", "tail sprocket"),
            labelOpts={"position": 0.92, "color": "#555555"})
        self.jam_line = pg.InfiniteLine(
            angle=90, pen=pg.mkPen(JAM_COLOUR, width=1.6, style=Qt.PenStyle.DotLine),
            label=translate("MonitorPlots", "jam"), labelOpts={"position": 0.8, "color": JAM_COLOUR})
        for line in (self.tail_line, self.jam_line):
            self.profile.addItem(line, ignoreBounds=True)
            line.hide()

    def set_drives(self, names: tuple[str, ...]) -> None:
        """A measured and a model curve per drive in the drive plots, a colour per drive."""
        if names == self.drives:
            return
        for drive in self.drives:
            for plot, signal, *_rest in DRIVE_PLOTS:
                for which in ("measured", "model"):
                    curve = self._curves.pop(f"{which}:{drive}_{signal}")
                    getattr(self, plot).getPlotItem().removeItem(curve)
        self.drives = names
        for d, drive in enumerate(names):
            label = drive_text(drive)
            for plot, signal, *_rest in DRIVE_PLOTS:
                widget = getattr(self, plot)
                measured = QCoreApplication.translate("MonitorPlots", "{drive} measured")
                model = QCoreApplication.translate("MonitorPlots", "{drive} model")
                self._curves[f"measured:{drive}_{signal}"] = add_curve(
                    widget, measured.format(drive=label), d, width=1.0)
                self._curves[f"model:{drive}_{signal}"] = add_curve(
                    widget, model.format(drive=label), d, dashed=True, width=2.2)

    def clear(self) -> None:
        """Empty every curve (a session starts)."""
        for curve in self._curves.values():
            curve.setData([], [])
        for low, high in self._bands.values():
            low.setData([], [])
            high.setData([], [])
        self.tail_line.hide()
        self.jam_line.hide()
        for widget in self.widgets:
            widget.crosshair.hide()

    def show(self, history: MonitorHistory, loop_length_m: float) -> None:
        """Draw what ``history`` holds; the time plots show its last :data:`WINDOW_S`."""
        for key, curve in self._curves.items():
            if key == "profile":
                continue
            x, y = history.series(key)
            curve.setData(x, y, connect="finite")  # a gap in the stream is a gap in the curve
        for key, (low, high) in self._bands.items():
            if key == "profile":
                continue
            x, mean = history.series(key)
            _x, sd = history.series(key.replace("tension:", "sd:"))
            low.setData(x, mean - BAND_SD * sd)
            high.setData(x, mean + BAND_SD * sd)
        if len(history.time):
            first, last = float(history.time[0]), float(history.time[-1])
            # A fixed width from the first sample: the curves fill it, then it slides.
            self.power.getPlotItem().setXRange(max(first, last - WINDOW_S), max(last, first + WINDOW_S),
                                               padding=0.0)
        if history.profile is not None:
            tension, sd = history.profile
            place = np.arange(tension.size) * loop_length_m / tension.size
            self._curves["profile"].setData(place, tension)
            low, high = self._bands["profile"]
            low.setData(place, tension - BAND_SD * sd)
            high.setData(place, tension + BAND_SD * sd)
            self.tail_line.setPos(loop_length_m / 2)
            self.tail_line.show()
            self.jam_line.setVisible(history.jam_place_m is not None)
            if history.jam_place_m is not None:
                self.jam_line.setPos(history.jam_place_m)
