"""Stage 3's tension surface: a time × loop-place heat map of the chain tension (or speed).

The map reads :func:`afc_studio.evaluate.surface.surface` (thinned in time, so a long run
draws as fast as a short one); the jam's place and time and the tail sprocket are marked, and
below it a strip shows the tail tensioner's extension on the same time axis. Both export.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QRectF, Qt
from PySide6.QtGui import QShowEvent
from PySide6.QtWidgets import (
    QComboBox,
    QFileDialog,
    QGroupBox,
    QHBoxLayout,
    QLabel,
    QMessageBox,
    QPushButton,
    QVBoxLayout,
    QWidget,
)

from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.surface import Surface, surface, write_surface_csv
from afc_studio.evaluate.tensioning import tension_figures
from afc_studio.qt.plots import add_curve, adopted_menus, export_plot, make_plot

# The surfaces offered: (label, signal, what the colour bar says).
CHOICES = (
    (QT_TRANSLATE_NOOP("TensionSurface", "Tension"), "tension",
     QT_TRANSLATE_NOOP("TensionSurface", "Tension (kN), bin peak")),
    (QT_TRANSLATE_NOOP("TensionSurface", "Speed"), "velocity",
     QT_TRANSLATE_NOOP("TensionSurface", "Speed (m/s), bin mean")),
)
COLOURS = {"tension": pg.colormap.get("viridis"), "velocity": pg.colormap.get("CET-D1")}
MARK = "#c62828"


def _choice_tr(text: str) -> str:
    """A text of :data:`CHOICES` (context ``TensionSurface``, not the panel's) translated."""
    return QCoreApplication.translate("TensionSurface", text)


class TensionSurfacePanel(QGroupBox):
    """The heat map of one run, its markers, the tensioner strip and the export buttons."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(self.tr("Tension surface (time × place along the loop)"), parent)
        self.setObjectName("tensionSurface")
        self.result: SimulationResult | None = None
        self.shown: Surface | None = None
        self._stale = False  # a result arrived while the panel was hidden
        self.choice = QComboBox()
        self.choice.setObjectName("surfaceSignal")
        for label, _signal, _bar in CHOICES:
            self.choice.addItem(_choice_tr(label))
        self.choice.currentIndexChanged.connect(lambda _i: self._draw())
        self.png_button = QPushButton(self.tr("Export PNG…"))
        self.csv_button = QPushButton(self.tr("Export CSV…"))
        self.png_button.clicked.connect(lambda: self._ask_export("png"))
        self.csv_button.clicked.connect(lambda: self._ask_export("csv"))
        self.note = QLabel(self.tr("No run evaluated yet."))
        self.note.setObjectName("surfaceNote")
        self.note.setWordWrap(True)

        self.map_plot = make_plot(
            self.tr("Chain tension over time and place"), self.tr("Place along the loop from the head"),
            "m", self.tr("Time"), "s", legend_columns=3,
        )
        self.map_plot.setMinimumHeight(180)  # stage 3 whole in a 1600×1000 window
        self.image = pg.ImageItem(axisOrder="col-major")  # image[x = time bin, y = place]
        self.map_plot.addItem(self.image)
        with adopted_menus(self.map_plot):  # a colour bar is a plot item, with its menus
            self.colour_bar = pg.ColorBarItem(values=(0.0, 1.0), width=14, colorMap=COLOURS["tension"],
                                              interactive=False, colorMapMenu=False)
        self.colour_bar.setImageItem(self.image, insert_in=self.map_plot.getPlotItem())
        # As wide as its tick values and title need (pyqtgraph fixes 45 px: the title then
        # overlaps four-digit ticks).
        self.colour_bar.axis.setWidth(None)
        self.tail_line = pg.InfiniteLine(
            angle=0, pen=pg.mkPen("#ffffff", width=1.0, style=Qt.PenStyle.DashLine),
            label=self.tr("tail sprocket"),  # right-aligned at the view's right edge: never cut
            labelOpts={"position": 0.99, "color": "#ffffff", "anchors": [(1, 1), (1, 1)]},
        )
        self.jam_line = pg.InfiniteLine(
            angle=0, pen=pg.mkPen(MARK, width=1.2, style=Qt.PenStyle.DotLine), label=self.tr("jam"),
            labelOpts={"position": 0.05, "color": MARK, "anchors": [(0, 1), (0, 1)]},
        )
        self.jam_mark = pg.ScatterPlotItem(symbol="x", size=14, pen=pg.mkPen(MARK, width=2.5),
                                           brush=None)  # in the legend only with a jam
        for item in (self.tail_line, self.jam_line, self.jam_mark):
            self.map_plot.addItem(item)

        self.strip = make_plot(self.tr("Tail tensioner"), self.tr("Extension"), "mm", self.tr("Time"), "s")
        self.strip.setMinimumHeight(110)
        self.strip.setXLink(self.map_plot)
        self.strip_curve = add_curve(self.strip, self.tr("cylinder extension"), 1)

        controls = QHBoxLayout()
        controls.addWidget(QLabel(self.tr("Show")))
        controls.addWidget(self.choice, 1)
        controls.addWidget(self.png_button)
        controls.addWidget(self.csv_button)
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addLayout(controls)
        layout.addWidget(self.note)
        layout.addWidget(self.map_plot, 3)
        layout.addWidget(self.strip, 1)
        self._draw()

    @property
    def signal(self) -> str:
        return CHOICES[self.choice.currentIndex()][1]

    def show_result(self, result: SimulationResult | None) -> None:
        """Draw the surface of ``result`` (None, or a run without samples: clear); while the
        panel is hidden, when it is next shown (a long run's map takes some tens of ms, which
        the GUI thread must not spend on a page nobody looks at)."""
        self.result = result if result is not None and len(result) else None
        self._stale = True
        if self.isVisible():
            self._draw()

    def showEvent(self, event: QShowEvent) -> None:
        super().showEvent(event)
        if self._stale:
            self._draw()

    def _draw(self) -> None:
        self._stale = False
        for widget in (self.png_button, self.csv_button):
            widget.setEnabled(self.result is not None)
        if self.result is None:
            self.shown = None
            self.image.clear()
            self.strip_curve.setData([], [])
            self.jam_mark.setData([], [])
            self.map_plot.getPlotItem().legend.removeItem(self.jam_mark)
            self.jam_line.hide()
            self.tail_line.hide()
            self.map_plot.getPlotItem().setTitle(None)  # not the run drawn before
            self.note.setText(self.tr("No run evaluated yet."))
            return
        label, signal, bar = CHOICES[self.choice.currentIndex()]
        found = self.shown = surface(self.result, signal)
        self._draw_map(found, _choice_tr(bar))
        self.map_plot.getPlotItem().setTitle(
            self.tr("Chain {signal} over time and place: {scenario}").format(
                signal=_choice_tr(label).lower(), scenario=self.result.meta.get("scenario", "")),
            size="10pt",
        )
        self.strip.setVisible(found.tail_extension_m is not None)
        if found.tail_extension_m is not None:
            self.strip_curve.setData(found.time, found.tail_extension_m * 1e3)
        samples = len(self.result)
        self.note.setText(self.tr(
            "{samples} samples drawn in {rows} time bins of {bin:.3g} s; {places} places along "
            "the {loop:g} m loop (the tail sprocket at {tail:g} m)."
        ).format(samples=samples, rows=found.time.size, bin=self.result.duration / found.time.size,
                 places=found.position.size, loop=found.loop_length_m, tail=found.tail_position_m)
            + self._figures_text())

    def _figures_text(self) -> str:
        """The run's tension figures: tail slack, the tensioner's travel, the strands' shares."""
        assert self.result is not None
        found = tension_figures(self.result)
        text = self.tr(" Steady tail slack tension {0:.1f} kN.").format(found.tail_slack_kN)
        if found.stroke_used_m is not None and found.peak_pressure_bar is not None:
            text += self.tr(" Tensioner stroke used {0:.0f} mm, peak pressure {1:.0f} bar.").format(
                found.stroke_used_m * 1e3, found.peak_pressure_bar)
        if found.strand_share_pct is not None and found.max_strand_tension_kN is not None:
            text += self.tr(
                " Strands a / b carry {0:.0f} / {1:.0f} %; the highest strand tension is {2:.0f} kN, "
                "a safety factor of {3:.2f} on one strand's breaking force."
            ).format(*found.strand_share_pct, found.max_strand_tension_kN, found.strand_safety_factor)
        return text

    def _draw_map(self, found: Surface, bar: str) -> None:
        """The image, its colour bar and the markers."""
        values = found.values
        self.image.setImage(values, autoLevels=False)
        t0, t1 = found.time[0], found.time[-1]
        step_t = (t1 - t0) / max(found.time.size - 1, 1) or self.result_interval()
        step_p = found.position[1] - found.position[0]
        self.image.setRect(QRectF(t0 - step_t / 2, found.position[0] - step_p / 2,
                                  step_t * found.time.size, step_p * found.position.size))
        low, high = float(np.nanmin(values)), float(np.nanmax(values))
        if found.signal == "velocity":  # diverging round zero: a chain running back shows
            high = max(abs(low), abs(high), 1e-6)
            low = -high
        self.colour_bar.setColorMap(COLOURS[found.signal])
        self.colour_bar.setLevels((low, high if high > low else low + 1.0))
        self.colour_bar.axis.setLabel(bar)
        self.colour_bar.axis.enableAutoSIPrefix(False)
        self.tail_line.setPos(found.tail_position_m)
        self.tail_line.show()  # first: a hidden label does not take its new text
        self.tail_line.label.setFormat(self.tr("tail sprocket (tensioner)") if found.tail_extension_m
                                       is not None else self.tr("tail sprocket"))
        legend = self.map_plot.getPlotItem().legend
        legend.removeItem(self.jam_mark)
        if found.jam is None:
            self.jam_mark.setData([], [])
            self.jam_line.hide()
        else:
            self.jam_mark.setData([found.jam[0]], [found.jam[1]])
            legend.addItem(self.jam_mark, self.tr("jam caught"))
            self.jam_line.setPos(found.jam[1])
            self.jam_line.show()

    def result_interval(self) -> float:
        """The run's sample interval, s (the width of a one-bin image)."""
        result = self.result
        return float(result.time[1] - result.time[0]) if result is not None and len(result) > 1 else 1.0

    def export(self, path: str | Path) -> None:
        """The heat map as PNG or SVG, or the surface's numbers as CSV, by the extension."""
        if self._stale:
            self._draw()
        if self.shown is None:
            raise ValueError("no surface to export: evaluate a run first")
        if Path(path).suffix.lower() == ".csv":
            write_surface_csv(self.shown, path)
        else:
            export_plot(self.map_plot, path)

    def _ask_export(self, kind: str) -> None:
        caption = self.tr("Export tension surface")
        name = f"{self.shown.signal if self.shown else 'tension'}-surface.{kind}"
        filters = self.tr("PNG image (*.png)") if kind == "png" else self.tr("CSV table (*.csv)")
        path, _ = QFileDialog.getSaveFileName(self, caption, name, filters)
        if not path:
            return
        try:
            self.export(path)
        except (OSError, ValueError) as exc:
            QMessageBox.critical(self, caption, str(exc))
