"""pyqtgraph plots of a run: one curve item per signal, fed with ``setData``.

Curves clip to the view and downsample (peak mode keeps the extremes a designer looks for),
so a 60 000-sample run redraws as fast as a short one. Every axis is labelled with its unit
and every plot has a legend.
"""

from __future__ import annotations

import html
import math
import os
import re
from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager
from functools import partial
from pathlib import Path
from typing import Any

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QTimer
from PySide6.QtWidgets import QApplication, QFileDialog, QMenu, QMessageBox, QWidget

from afc_studio.atomic import atomic_output
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.store import AnyResult
from afc_studio.evaluate.summary import drive_names
from afc_studio.project.model import drive_end, drive_label
from afc_studio.qt.lod import envelope, window_curves

PLOT_FILTER = "PNG image (*.png);;SVG drawing (*.svg)"
PNG_EXPORT_WIDTH_PX = 1600  # wide enough for a report page at print resolution
LIVE_POINTS = 200_000  # per live curve at most (then its envelope): bounded memory
LEGEND_COLUMNS = 4  # a plot legend's entries per row, unless the plot asks otherwise
REDRAW_DELAY_MS = 150  # after the last zoom or pan, the visible window is read again

TWO_DRIVES = ("head", "tail")  # the drives of a 1+1 conveyor, and of every file from before layouts
# The ends' words in drive labels ("Head", "Tail 2"), shown translated.
END_WORDS = {"Head": QT_TRANSLATE_NOOP("plots", "Head"), "Tail": QT_TRANSLATE_NOOP("plots", "Tail")}
NUMBERED_DRIVE = QT_TRANSLATE_NOOP("plots", "{end} {number}")  # "Head 2"; Chinese writes 机头2
# The drive curves of each plot: (plot, signal suffix, legend text, dashed).
DRIVE_CURVES = (
    ("speed", "motor_speed", "{0}", False),
    ("torque", "motor_torque", "{0}", False),
    ("power", "motor_power", "{0}", False),
    ("coupler", "impeller_speed", QT_TRANSLATE_NOOP("plots", "{0} impeller"), False),
    ("coupler", "turbine_speed", QT_TRANSLATE_NOOP("plots", "{0} turbine"), True),
    ("current", "stator_current", "{0}", False),
    ("electric_power", "electric_power", "{0}", False),
)
# Colour-blind-safe palette (Okabe–Ito), in the order curves are added.
PALETTE = ("#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000", "#F0E442")


def drive_text(name: str) -> str:
    """A drive's label (:func:`afc_studio.project.model.drive_label`) in the interface
    language: "Head", "Tail", "Head 2"."""
    end, _, number = drive_label(name).partition(" ")
    word = QCoreApplication.translate("plots", END_WORDS.get(end, end))
    if not number:
        return word
    return QCoreApplication.translate("plots", NUMBERED_DRIVE).format(end=word, number=number)


def configure_pyqtgraph() -> None:
    """White plots with dark text: they read like the figures of a report."""
    pg.setConfigOptions(background="w", foreground="#222222", antialias=False)


def pen(index: int, width: float = 1.6, dashed: bool = False) -> pg.QtGui.QPen:
    style = pg.QtCore.Qt.PenStyle.DashLine if dashed else pg.QtCore.Qt.PenStyle.SolidLine
    return pg.mkPen(PALETTE[index % len(PALETTE)], width=width, style=style)


def make_plot(
    title: str,
    y_label: str,
    y_unit: str,
    x_label: str = QT_TRANSLATE_NOOP("plots", "Time"),
    x_unit: str = "s",
    parent: QWidget | None = None,
    legend_columns: int = LEGEND_COLUMNS,
    log_y: bool = False,
) -> pg.PlotWidget:
    """A plot with a title, unit-labelled axes, a grid, a legend below the axis and a crosshair
    cursor; ``log_y`` gives a logarithmic y axis with ticks written as powers of ten."""
    axes = {"left": PowerOfTenAxis("left")} if log_y else None
    with adopted_menus() as menus:
        widget = CursorPlot(parent=parent, axisItems=axes)
    adopt(menus, widget)
    item = widget.getPlotItem()
    if log_y:
        item.setLogMode(y=True)
    item.setTitle(title, size="10pt")
    # Units are spelled in the label: pyqtgraph's SI prefixing would turn kN into "kkN".
    item.setLabel("left", f"{y_label} ({y_unit})" if y_unit else y_label)
    x_label = QCoreApplication.translate("plots", x_label)  # the default is English
    item.setLabel("bottom", f"{x_label} ({x_unit})" if x_unit else x_label)
    for side in ("left", "bottom"):
        # …and its "(x0.001)" scaling would contradict the unit written in the label.
        item.getAxis(side).enableAutoSIPrefix(False)
    item.showGrid(x=True, y=True, alpha=0.25)
    item.setClipToView(True)
    item.setDownsampling(auto=True, mode="peak")
    # The legend sits below the time axis, outside the data area: it never hides a curve.
    # (PlotItem's grid has the title, top axis, view and bottom axis in rows 0–3.)
    legend = pg.LegendItem(labelTextSize="8pt", colCount=legend_columns)
    item.layout.addItem(legend, 4, 1)
    item.legend = legend  # plot(name=…) adds its entry here
    widget.setMinimumHeight(170)
    add_export_action(widget)
    widget.crosshair = Crosshair(widget)  # type: ignore[attr-defined]  # kept with its plot
    return widget


def parentless_menus() -> set[QMenu]:
    """The application's menus that have no parent widget."""
    return {w for w in QApplication.topLevelWidgets() if isinstance(w, QMenu) and w.parent() is None}


@contextmanager
def adopted_menus(owner: QWidget | None = None) -> Iterator[list[QMenu]]:
    """The menus made without a parent within the block, given ``owner`` as their parent (as
    a popup still) when there is one. pyqtgraph makes each plot item's context menus (some 600
    widgets a window, with their submenus and popups) without a parent: they outlived their
    plots, piled up over rebuilt views, and each was repolished on every style change."""
    before = parentless_menus()
    made: list[QMenu] = []
    yield made
    made.extend(parentless_menus() - before)
    if owner is not None:
        adopt(made, owner)


def adopt(menus: Iterable[QMenu], owner: QWidget) -> None:
    """Give ``menus`` the parent ``owner``, keeping their popup window flags."""
    for menu in menus:
        menu.setParent(owner, menu.windowFlags())


SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def power_of_ten(exponent: float) -> str:
    """``10⁻³`` for −3; a tick between whole powers keeps its plain value (``0.002``)."""
    if abs(exponent - round(exponent)) < 1e-6:
        return "10" + str(round(exponent)).translate(SUPERSCRIPT)
    return f"{10 ** exponent:.2g}"


LOG_LABEL_SPACING_PX = 28.0  # least room between two labelled powers of ten on a log axis


def log_ticks(low: float, high: float, size_px: float) -> list[tuple[float | None, list[float]]]:
    """pyqtgraph's tick levels of a log axis over exponents ``low``…``high`` on ``size_px``
    pixels: whole powers of ten, every k-th so that labels stay :data:`LOG_LABEL_SPACING_PX`
    apart; then unlabelled ticks at 2…9 × 10ⁿ while a decade is wide enough for them."""
    low, high = sorted((low, high))
    span = max(high - low, 1e-12)
    stride = max(1, math.ceil(span * LOG_LABEL_SPACING_PX / max(size_px, 1.0)))
    first = math.ceil(low / stride) * stride
    decades = [float(e) for e in range(int(first), math.floor(high) + 1, stride)]
    minor: list[float] = []
    if stride == 1 and size_px / span >= 4 * LOG_LABEL_SPACING_PX:
        minor = [e + math.log10(m) for e in range(math.floor(low), math.ceil(high))
                 for m in range(2, 10) if low < e + math.log10(m) < high]
    return [(float(stride), decades), (None, minor)]


class PowerOfTenAxis(pg.AxisItem):
    """A log axis whose ticks read 10⁻⁴, 10⁻³ … instead of 1e-04, 0.001, and never pile up:
    :func:`log_ticks` thins the powers and leaves the ticks between them unlabelled (but 2 and
    5 × 10ⁿ when the view spans less than a decade and has no power of ten to label)."""

    def logTickValues(self, minVal: float, maxVal: float, size: float,
                      stdTicks: list[Any]) -> list[tuple[float | None, list[float]]]:
        return log_ticks(minVal, maxVal, size)

    def logTickStrings(self, values: list[float], scale: float, spacing: float) -> list[str]:
        whole = [abs(v - round(v)) < 1e-6 for v in values]
        narrow = not any(whole)
        return [power_of_ten(v) if w else (mantissa_label(v) if narrow else "")
                for v, w in zip(values, whole, strict=True)]


def mantissa_label(exponent: float) -> str:
    """``2×10⁻³`` for log10(0.002) at 2 and 5 × 10ⁿ; "" between."""
    power = math.floor(exponent + 1e-9)
    mantissa = round(10 ** (exponent - power))
    return f"{mantissa}×{power_of_ten(power)}" if mantissa in (2, 5) else ""


class CursorPlot(pg.PlotWidget):
    """A plot widget whose crosshair (see :func:`make_plot`) hides when the mouse leaves it:
    the scene reports moves only, not the mouse going away."""

    def leaveEvent(self, event: Any) -> None:
        crosshair = getattr(self, "crosshair", None)
        if crosshair is not None:
            crosshair.hide()
        super().leaveEvent(event)


class Crosshair:
    """A cursor over a plot: a vertical and a horizontal line under the mouse, and the values
    there (x, y and each curve's value at x), while the mouse is over the data area."""

    def __init__(self, widget: pg.PlotWidget) -> None:
        self.widget = widget
        item = widget.getPlotItem()
        line = pg.mkPen("#777777", width=1, style=pg.QtCore.Qt.PenStyle.DotLine)
        self.vline = pg.InfiniteLine(angle=90, movable=False, pen=line)
        self.hline = pg.InfiniteLine(angle=0, movable=False, pen=line)
        self.label = pg.TextItem(color="#222222", fill=pg.mkBrush(255, 255, 255, 215), anchor=(0, 1))
        for part in (self.vline, self.hline, self.label):
            part.setZValue(1000)
            item.addItem(part, ignoreBounds=True)
            part.hide()
        widget.scene().sigMouseMoved.connect(self.move_to)

    def move_to(self, scene_pos: Any) -> None:
        """Follow the mouse at ``scene_pos`` (scene coordinates); hide outside the data area."""
        item = self.widget.getPlotItem()
        box = item.getViewBox()
        inside = box.sceneBoundingRect().contains(scene_pos)
        for part in (self.vline, self.hline, self.label):
            part.setVisible(inside)
        if not inside:
            return
        point = box.mapSceneToView(scene_pos)
        self.vline.setPos(point.x())
        self.hline.setPos(point.y())
        self.label.setText(self.text_at(point.x(), point.y()))
        self.label.setPos(point)

    def hide(self) -> None:
        """Hide the lines and the read-out (the mouse left, or the plot's data changed)."""
        for part in (self.vline, self.hline, self.label):
            part.hide()
        self.label.setText("")

    def text_at(self, x: float, y: float) -> str:
        """``x = 12.3 · y = 450`` and, below, each curve's value at x (log axes: their values)."""
        item = self.widget.getPlotItem()
        log_x, log_y = item.ctrl.logXCheck.isChecked(), item.ctrl.logYCheck.isChecked()
        shown_x, shown_y = (10**x if log_x else x), (10**y if log_y else y)
        lines = [f"x = {shown_x:.4g} · y = {shown_y:.4g}"]
        for curve in item.listDataItems()[:6]:
            xs, ys = curve.getData()
            name = curve.opts.get("name")
            # The curve's data as displayed: in decades on a log axis, like the view's x and y.
            if name and xs is not None and len(xs) > 1 and xs[0] <= x <= xs[-1]:
                value = float(np.interp(x, xs, ys))
                lines.append(f"{name}: {(10**value if log_y else value):.4g}")
        return "\n".join(lines)


def export_plot(widget: pg.PlotWidget, path: str | os.PathLike[str]) -> None:
    """Write the plot as PNG or SVG by ``path``'s extension, atomically.

    Raises ValueError for another extension and OSError when the file cannot be written."""
    from pyqtgraph.exporters import ImageExporter

    target = Path(path)
    suffix = target.suffix.lower()
    item = widget.getPlotItem()
    if suffix == ".png":
        exporter = ImageExporter(item)
        # The exporter keeps the aspect ratio: setting the width sets the height too.
        exporter.parameters()["width"] = PNG_EXPORT_WIDTH_PX
        image = exporter.export(toBytes=True)
        with atomic_output(target) as tmp:
            # The temporary name ends in .tmp, so the format is given, not guessed from it.
            if not image.save(str(tmp), "PNG"):
                raise OSError(f"{target}: the PNG image could not be written")
    elif suffix == ".svg":
        # pyqtgraph's SVGExporter cannot parse the closed paths Qt 6.12 writes ("… Z"), so
        # the scene is painted into Qt's own SVG generator: the same vector drawing.
        from PySide6.QtGui import QPainter
        from PySide6.QtSvg import QSvgGenerator

        source = item.sceneBoundingRect()
        with atomic_output(target) as tmp:
            generator = QSvgGenerator()
            generator.setFileName(str(tmp))
            generator.setSize(source.size().toSize())
            generator.setViewBox(source.translated(-source.topLeft()))
            generator.setTitle(plain_title(widget))
            painter = QPainter(generator)
            try:
                widget.scene().render(painter, generator.viewBoxF(), source)
            finally:
                painter.end()
    else:
        raise ValueError(
            f"plot file {str(target)!r}: unknown extension {suffix or '(none)'!r}; use .png or .svg"
        )


def plain_title(widget: pg.PlotWidget) -> str:
    """The plot's title without its markup (the run's line joined with " — ")."""
    text = widget.getPlotItem().titleLabel.text or ""
    return html.unescape(re.sub(r"<[^>]+>", "", text.replace("<br>", " — "))).strip()


def add_export_action(widget: pg.PlotWidget) -> None:
    """An "Export plot…" entry at the top of the plot's context menu."""
    menu = widget.getPlotItem().getViewBox().menu
    title = QCoreApplication.translate("plots", "Export plot (PNG or SVG)…")
    action = menu.addAction(title)
    action.setObjectName("exportPlotAction")
    action.triggered.connect(lambda _checked=False: ask_export_plot(widget))
    menu.insertAction(menu.actions()[0], action)  # before pyqtgraph's own view entries


def ask_export_plot(widget: pg.PlotWidget) -> None:
    """Ask for a file name and write the plot there; errors go to a message box."""
    caption = QCoreApplication.translate("plots", "Export plot")
    title = plain_title(widget) or "plot"
    suggested = "".join(c if c.isalnum() else "-" for c in title).strip("-").lower() + ".png"
    path, _ = QFileDialog.getSaveFileName(
        widget, caption, suggested, QCoreApplication.translate("plots", PLOT_FILTER)
    )
    if not path:
        return
    try:
        export_plot(widget, path)
    except (OSError, ValueError) as exc:
        QMessageBox.critical(widget, caption, str(exc))


def add_curve(widget: pg.PlotWidget, name: str, index: int, dashed: bool = False,
              width: float = 1.6) -> pg.PlotDataItem:
    curve = widget.getPlotItem().plot(name=name, pen=pen(index, width=width, dashed=dashed))
    curve.setClipToView(True)
    curve.setDownsampling(auto=True, method="peak")
    return curve


def typical_volumes(elements: int) -> list[int]:
    """The four volumes the paper plots: head (1), either side of the tail (n/2, n/2+1), n."""
    return sorted({1, elements // 2, elements // 2 + 1, elements})


class _Series:
    """Growing (x, y) arrays per curve key, appended chunk by chunk; a curve longer than
    ``limit`` points is reduced to its min/max envelope (:mod:`afc_studio.qt.lod`), so a
    long run's live plots hold a bounded number of points."""

    def __init__(self, limit: int = LIVE_POINTS) -> None:
        self.limit = limit
        self.values: dict[str, list[np.ndarray | int]] = {}  # key → [x, y, length]

    def clear(self) -> None:
        self.values.clear()

    def append(self, time: np.ndarray, columns: dict[str, np.ndarray]) -> None:
        for key, data in columns.items():
            entry = self.values.setdefault(key, [np.zeros(1024), np.zeros(1024), 0])
            x, y, length = entry
            assert isinstance(x, np.ndarray) and isinstance(y, np.ndarray) and isinstance(length, int)
            needed = length + time.shape[0]
            if needed > x.shape[0]:
                capacity = max(needed, 2 * x.shape[0])
                x, y = np.resize(x, capacity), np.resize(y, capacity)
            x[length:needed], y[length:needed] = time, data
            if needed > self.limit:  # the envelope, in half the room: halved again later
                small_x, small_y = envelope(x[:needed], y[:needed], self.limit // 4)
                needed = small_x.shape[0]
                x[:needed], y[:needed] = small_x, small_y
            entry[:] = [x, y, needed]

    def get(self, key: str) -> tuple[np.ndarray, np.ndarray]:
        x, y, length = self.values[key]
        assert isinstance(x, np.ndarray) and isinstance(y, np.ndarray) and isinstance(length, int)
        return x[:length], y[:length]


# The live plots of stage 2, in their order: (attribute, title, axis, unit, make_plot options).
# Only a dq drive has a stator circuit, only a direct-on-line drive a fluid coupler, and only a
# varying loading a varying capacity: those plots are shown when they can receive data
# (see ``RunPlots.visible_widgets``).
LIVE_PLOTS: tuple[tuple[str, str, str, str, dict[str, Any]], ...] = (
    (
        "speed",
        QT_TRANSLATE_NOOP("plots", "Motor speed"),
        QT_TRANSLATE_NOOP("plots", "Speed"),
        "r/min",
        {},
    ),
    ("torque", QT_TRANSLATE_NOOP("plots", "Motor torque"), QT_TRANSLATE_NOOP("plots", "Torque"), "kN·m", {}),
    ("power", QT_TRANSLATE_NOOP("plots", "Motor power"), QT_TRANSLATE_NOOP("plots", "Power"), "kW", {}),
    (
        "coupler",
        QT_TRANSLATE_NOOP("plots", "Fluid coupler speeds"),
        QT_TRANSLATE_NOOP("plots", "Speed"),
        "r/min",
        {"legend_columns": 2},
    ),
    (
        "velocity",
        QT_TRANSLATE_NOOP("plots", "Chain velocity of chosen volumes"),
        QT_TRANSLATE_NOOP("plots", "Velocity"),
        "m/s",
        {"legend_columns": 2},
    ),
    (
        "tension",
        QT_TRANSLATE_NOOP("plots", "Chain tension of chosen volumes"),
        QT_TRANSLATE_NOOP("plots", "Tension"),
        "kN",
        {"legend_columns": 2},
    ),
    (
        "current",
        QT_TRANSLATE_NOOP("plots", "Stator current (dq drives)"),
        QT_TRANSLATE_NOOP("plots", "Current, RMS envelope"),
        "A",
        {},
    ),
    (
        "electric_power",
        QT_TRANSLATE_NOOP("plots", "Electrical input power (dq drives)"),
        QT_TRANSLATE_NOOP("plots", "Power"),
        "kW",
        {},
    ),
    (
        "capacity",
        QT_TRANSLATE_NOOP("plots", "Capacity at the head"),
        QT_TRANSLATE_NOOP("plots", "Capacity"),
        "t/h",
        {},
    ),
)


class RunPlots:
    """The live plots of stage 2: drives, couplers, chain velocity and tension of chosen volumes."""

    def __init__(self, parent: QWidget | None = None) -> None:
        tr = partial(QCoreApplication.translate, "plots")
        for name, title, axis, unit, options in LIVE_PLOTS:
            setattr(self, name, make_plot(tr(title), tr(axis), unit, parent=parent, **options))
        self.widgets: list[pg.PlotWidget] = [getattr(self, name) for name, *_rest in LIVE_PLOTS]
        for widget in self.widgets[1:]:
            widget.setXLink(self.speed)
        self._curves: dict[str, pg.PlotDataItem] = {}
        self.drives: tuple[str, ...] = ()
        # The drives named in a drive plot's legend, where not all (see set_legend_drives).
        self._legend_drives: dict[str, frozenset[str]] = {}
        self.set_drives(TWO_DRIVES)
        self._curves["capacity"] = add_curve(
            self.capacity, QCoreApplication.translate("plots", "at the head discharge"), 2
        )
        self._volumes: list[int] = []
        self._series = _Series()
        self.run_label = ""
        self.samples_received = 0
        self._source: AnyResult | None = None  # the run shown whole, read again on zoom
        self._redraw = QTimer(self.speed)
        self._redraw.setSingleShot(True)
        self._redraw.setInterval(REDRAW_DELAY_MS)
        self._redraw.timeout.connect(self._show_window)
        self.speed.getPlotItem().getViewBox().sigXRangeChanged.connect(lambda *_: self._redraw.start())

    def set_drives(self, names: Sequence[str]) -> None:
        """A curve per drive in each drive plot, named by the drive's label, each drive in its
        own colour (in the order of ``names``, the project's drive names). Drives at one end
        often run alike: the earlier ones are drawn wider, so a curve hidden under the next
        one still shows as its border."""
        names = tuple(names)
        if names == self.drives:
            return
        for drive in self.drives:
            for plot, signal, _text, _dashed in DRIVE_CURVES:
                getattr(self, plot).getPlotItem().removeItem(self._curves.pop(f"{drive}_{signal}"))
        self.drives = names
        ends = [drive_end(drive)[0] for drive in names]
        # More drives than a legend row holds: a row per end (heads over tails), not wrapped mid-end.
        columns = LEGEND_COLUMNS if len(names) <= LEGEND_COLUMNS else max(map(ends.count, ends))
        for plot in {plot for plot, signal, _text, _dashed in DRIVE_CURVES if plot != "coupler"}:
            getattr(self, plot).getPlotItem().legend.setColumnCount(columns)
        for d, drive in enumerate(names):
            label = drive_text(drive)
            later = ends[d + 1:].count(ends[d])  # drives after this one at its end
            for plot, signal, text, dashed in DRIVE_CURVES:
                legend = QCoreApplication.translate("plots", text).format(label)
                self._curves[f"{drive}_{signal}"] = add_curve(
                    getattr(self, plot), legend, d, dashed, width=1.6 + 1.4 * later)
        for plot, drives in self._legend_drives.items():
            self.set_legend_drives(plot, drives)

    def set_legend_drives(self, plot: str, drives: Iterable[str]) -> None:
        """Name only ``drives`` in the legend of the drive plot ``plot`` ("current",
        "coupler"…): the others have no such signal (a head-only dq drive has no tail stator
        current), and an entry for a curve that stays empty says nothing."""
        wanted = self._legend_drives[plot] = frozenset(drives)
        legend = getattr(self, plot).getPlotItem().legend
        entries = [(drive, self._curves[f"{drive}_{signal}"]) for drive in self.drives
                   for name, signal, _text, _dashed in DRIVE_CURVES if name == plot]
        for _drive, curve in entries:
            legend.removeItem(curve)
        for drive, curve in entries:  # again in their order, the wanted ones
            if drive in wanted:
                legend.addItem(curve, curve.name())

    def visible_widgets(self, dq_drives: bool, varying_load: bool,
                        couplers: bool = True) -> list[pg.PlotWidget]:
        """The plots worth showing: stator current and electrical power only with a dq drive,
        capacity only when the loading varies (a constant load gives a flat line), the coupler
        speeds only with a coupler in use (a direct-on-line drive with the scenario's couplers)."""
        hidden = set()
        if not couplers:
            hidden.add(id(self.coupler))
        if not dq_drives:
            hidden |= {id(self.current), id(self.electric_power)}
        if not varying_load:
            hidden.add(id(self.capacity))
        return [w for w in self.widgets if id(w) not in hidden]

    @property
    def volumes(self) -> list[int]:
        return list(self._volumes)

    def set_run(self, label: str) -> None:
        """Say which run the plots show (its name and time) in every plot's title; "" for none."""
        tr = partial(QCoreApplication.translate, "plots")
        for widget, (_name, title, *_rest) in zip(self.widgets, LIVE_PLOTS, strict=True):
            text = tr(title)
            if label:  # the run on a second, smaller line: a long scenario name is not cut off
                text += f"<br><span style='font-size:8pt; color:#555555'>{html.escape(label)}</span>"
            widget.getPlotItem().setTitle(text, size="10pt")
        self.run_label = label

    def set_volumes(self, volumes: Sequence[int], places: Sequence[str] = ()) -> None:
        """Which control volumes (1-based) the velocity and tension plots show; ``places``
        names where each is on the loop (legend text), in the same order."""
        for key in [k for k in self._curves if k.startswith(("velocity_", "tension_"))]:
            plot = self.velocity if key.startswith("velocity_") else self.tension
            plot.getPlotItem().removeItem(self._curves.pop(key))
        self._volumes = list(volumes)
        places = list(places) + [""] * (len(self._volumes) - len(places))
        for index, (k, place) in enumerate(zip(self._volumes, places, strict=True)):
            where = f" ({place})" if place else ""
            self._curves[f"velocity_{k}"] = add_curve(
                self.velocity, QCoreApplication.translate("plots", "volume {0}").format(k) + where, index
            )
            self._curves[f"tension_{k}"] = add_curve(self.tension, f"F{k}{where}", index)

    def clear(self) -> None:
        """Empty every curve (a new run starts)."""
        self._source = None
        self._series.clear()
        self.samples_received = 0
        for curve in self._curves.values():
            curve.setData([], [])
        for widget in self.widgets:  # the old run's values under a cursor are gone
            widget.crosshair.hide()

    def expect(self, duration_s: float) -> None:
        """A run of ``duration_s`` starts: fix the time axis, so the curves show how far it got."""
        item = self.speed.getPlotItem()
        item.enableAutoRange(x=False)
        item.setXRange(0.0, duration_s, padding=0.02)

    def append(self, chunk: SimulationResult) -> None:
        """Add a chunk's samples and redraw (its drives' curves: see :meth:`set_drives`)."""
        self._series.append(chunk.time, self._columns(chunk))
        self.samples_received += len(chunk)
        for key, curve in self._curves.items():
            if key in self._series.values:
                curve.setData(*self._series.get(key))

    def show(self, result: AnyResult) -> None:
        """Draw a whole result (after a run, or when the chosen volumes change): a long one
        as its envelope (min/max per pixel bucket), read again at full detail over the
        visible window after a zoom; a stored run is read one curve at a time."""
        self.speed.getPlotItem().enableAutoRange(x=True)
        for widget in self.widgets:  # values read at the cursor belong to the run shown before
            widget.crosshair.hide()
        same_drives = tuple(drive_names(result)) == self.drives
        self.set_drives(drive_names(result))
        for plot in {plot for plot, *_rest in DRIVE_CURVES}:  # the drives with the plot's signals
            self.set_legend_drives(plot, [drive for drive in self.drives if any(
                f"{drive}_{signal}" in result.signals for name, signal, *_r in DRIVE_CURVES if name == plot)])
        self._source = result if len(result) else None
        if same_drives and self._holds_whole(len(result)):
            # The run just streamed: its live curves hold every sample already. Reading the
            # store again would hold the GIL (h5py does) on the GUI thread for nothing.
            return
        self._series.clear()
        self._draw(-math.inf, math.inf)

    def _holds_whole(self, samples: int) -> bool:
        """Whether the live curves hold all ``samples`` of the run, none reduced."""
        values = self._series.values
        return (samples > 0 and self.samples_received == samples and bool(values)
                and all(entry[2] == samples for entry in values.values()))

    def _show_window(self) -> None:
        """The visible window of the run shown, read again (after a zoom or pan)."""
        if self._source is None:
            return
        low, high = self.speed.getPlotItem().getViewBox().viewRange()[0]
        margin = 0.05 * (high - low)
        self._draw(low - margin, high + margin)

    def _draw(self, start: float, end: float) -> None:
        source = self._source
        curves = window_curves(source, self._curves, start, end) if source is not None else {}
        for key, curve in self._curves.items():
            curve.setData(*curves.get(key, ([], [])))

    def _columns(self, chunk: SimulationResult) -> dict[str, np.ndarray]:
        columns: dict[str, np.ndarray] = {}
        for key in self._curves:
            kind, _, number = key.partition("_")
            if kind in ("velocity", "tension"):
                k = int(number)
                if k <= chunk.signals[kind].shape[1]:
                    columns[key] = chunk.signals[kind][:, k - 1]
            elif key in chunk.signals:
                scale = 1e-3 if key.endswith("_torque") else 1.0  # N·m → kN·m
                columns[key] = chunk.signals[key] * scale
        return columns
