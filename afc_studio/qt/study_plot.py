"""The design study's plot, redrawn as cases finish (pyqtgraph).

One parameter: a plot per figure over it, one curve each, x axes linked. Two parameters: a
heat map per figure over the grid of the two, with contour lines and a colour bar; when one
of them is a switch (the couplers fitted or not), a plot per figure over the other, a line per
setting of the switch (no colour between "on" and "off" means anything). More: a
scatter matrix, a row per figure and a column per parameter. Axis labels are the fields'
descriptions with their units, as in the other plots (:mod:`afc_studio.qt.plots`).
"""

from __future__ import annotations

import math
import os
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np
import pyqtgraph as pg
from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, QRectF, Qt
from PySide6.QtWidgets import QMenu, QWidget

from afc_studio.atomic import atomic_output
from afc_studio.project.study import Study
from afc_studio.qt.plots import PALETTE, PNG_EXPORT_WIDTH_PX, TWO_DRIVES, adopted_menus, pen
from afc_studio.qt.study_fields import figure_label, is_switch, parameter_label, shown_unit
from afc_studio.study import CaseResult

CONTOUR_LEVELS = 6
SWITCH_STATES = (QT_TRANSLATE_NOOP("study", "off"), QT_TRANSLATE_NOOP("study", "on"))  # a switch's 0, 1


def _axes(item: pg.PlotItem, x: str, y: str) -> None:
    item.setLabel("bottom", x)
    item.setLabel("left", y)
    for side in ("left", "bottom"):
        item.getAxis(side).enableAutoSIPrefix(False)  # units are written in the labels
    item.showGrid(x=True, y=True, alpha=0.25)


def _steady_range(item: pg.PlotItem, y: np.ndarray) -> None:
    """A figure that hardly varies is shown within ±5 % of its value: autoscaling would
    spread the last digits of its float noise over the axis."""
    if len(y) and np.ptp(y) <= 1e-6 * max(abs(float(np.mean(y))), 1e-12):
        middle = float(np.mean(y))
        half = 0.05 * abs(middle) or 1.0
        item.setYRange(middle - half, middle + half, padding=0)


def grid_of(x: np.ndarray, y: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The distinct x and y values and z on their grid (NaN where no case is)."""
    xs, ys = np.unique(x), np.unique(y)
    grid = np.full((len(xs), len(ys)), np.nan)
    grid[np.searchsorted(xs, x), np.searchsorted(ys, y)] = z
    return xs, ys, grid


class StudyPlot(pg.GraphicsLayoutWidget):
    """The study's figures over its parameters; :meth:`show_results` redraws it."""

    def __init__(self, drive_names: Callable[[], Sequence[str]] = lambda: TWO_DRIVES,
                 parent: QWidget | None = None) -> None:
        """``drive_names()``: the project's drives, naming a varied drive field's drive."""
        super().__init__(parent)
        self.drive_names = drive_names
        self.setObjectName("studyPlot")
        self.setMinimumHeight(260)
        self.plots: list[pg.PlotItem] = []
        self._lines_of: Study | None = None  # the one-parameter study whose plots are shown
        self._switch: int | None = None  # of two parameters, the switch drawn as lines
        self._menus: list[QMenu] = []  # the context menus of the plot items drawn now

    def curves(self) -> list[pg.PlotDataItem]:
        """The line of each figure (one parameter), in the study's order."""
        return [
            item for plot in self.plots for item in plot.listDataItems() if isinstance(item, pg.PlotDataItem)
        ]

    def show_results(self, study: Study, results: Sequence[CaseResult], fresh: bool = True) -> None:
        """Draw from the cases computed so far (failed ones are left out). Not ``fresh``
        (more cases of the study shown): the plots of a one-parameter study only get their
        curves' new points (building a plot takes tens of milliseconds, moving a curve's
        points a fraction of one); the other layouts are built again."""
        ok = sorted((r for r in results if r.status == "ok"), key=lambda r: r.values)
        x = np.array([r.values for r in ok], dtype=float).reshape(len(ok), len(study.parameters))
        figures = {
            f.name: np.array([r.figures.get(f.name, math.nan) for r in ok], dtype=float)
            for f in study.figures
        }
        shown = self._lines_of == study and bool(self.plots) and self.plots[0] in self.ci.items
        if not fresh and len(study.parameters) == 1 and shown:
            self._move_lines(study, x[:, 0], figures)
            return
        self.clear()
        for menu in self._menus:  # the cleared plot items' (pyqtgraph leaves them)
            menu.deleteLater()
        self.plots = []
        self._lines_of = None
        self._switch = None
        switches = [k for k, p in enumerate(study.parameters) if is_switch(p.path)]
        with adopted_menus(self) as self._menus:
            if len(study.parameters) == 1:
                self._lines(study, x[:, 0], figures)
                self._lines_of = study
            elif len(study.parameters) == 2 and switches:
                self._switch = switches[-1]
                self._switch_lines(study, x, figures, self._switch)
            elif len(study.parameters) == 2:
                self._heat_maps(study, x, figures)
            else:
                self._scatter_matrix(study, x, figures)

    def mark_best(self, study: Study, best: CaseResult | None) -> None:
        """The optimisation's best case: a dashed line across the plots of one parameter, a
        cross on each heat map."""
        if best is None or len(study.parameters) > 2:
            return
        text = QCoreApplication.translate("study", "best")
        lines = len(study.parameters) == 1 or self._switch is not None
        at = best.values[0] if self._switch is None else best.values[1 - self._switch]
        for item in self.plots:
            if lines:
                line = pg.InfiniteLine(
                    at,
                    angle=90,
                    pen=pg.mkPen("#c62828", width=1.2, style=Qt.PenStyle.DashLine),
                    label=text,
                    labelOpts={"position": 0.9, "color": "#c62828"},
                )
                item.addItem(line)
            else:
                item.plot(
                    [best.values[0]],
                    [best.values[1]],
                    pen=None,
                    symbol="x",
                    symbolSize=12,
                    symbolBrush="#c62828",
                    symbolPen="#c62828",
                )

    def _lines(self, study: Study, x: np.ndarray, figures: dict[str, np.ndarray]) -> None:
        x_label = parameter_label(study.parameters[0].path, names=self.drive_names())
        for index, figure in enumerate(study.figures):
            item = self.addPlot(row=index, col=0)
            # The figure's name as the title, its unit on the axis: a long label would not fit
            # beside a short plot.
            unit = shown_unit(figure.source)
            _axes(item, x_label if index == len(study.figures) - 1 else "", f"({unit})" if unit else "")
            item.setTitle(figure_label(figure.name, figure.source, unit=False), size="9pt")
            y = figures[figure.name]
            shown = np.isfinite(y)  # an infinite fatigue life has no place on the axis
            item.plot(
                x[shown],
                y[shown],
                pen=pen(index),
                symbol="o",
                symbolSize=5,
                symbolBrush=PALETTE[index % len(PALETTE)],
                name=figure.name,
            )
            _steady_range(item, y[shown])
            if self.plots:
                item.setXLink(self.plots[0])
            self.plots.append(item)

    def _switch_lines(self, study: Study, x: np.ndarray, figures: dict[str, np.ndarray], switch: int) -> None:
        """Two parameters, ``switch`` (its index) a switch: a plot per figure over the other
        parameter, a line per setting of the switch, x axes linked."""
        other = 1 - switch
        names = self.drive_names()
        x_label = parameter_label(study.parameters[other].path, names=names)
        what = parameter_label(study.parameters[switch].path, unit=False, names=names)
        settings = np.unique(x[:, switch])
        for index, figure in enumerate(study.figures):
            item = self.addPlot(row=index, col=0)
            unit = shown_unit(figure.source)
            _axes(item, x_label if index == len(study.figures) - 1 else "", f"({unit})" if unit else "")
            item.setTitle(figure_label(figure.name, figure.source, unit=False), size="9pt")
            item.addLegend(offset=(-8, 8), labelTextSize="8pt")
            y = figures[figure.name]
            for k, setting in enumerate(settings[::-1]):  # "on" first
                rows = (x[:, switch] == setting) & np.isfinite(y)
                state = QCoreApplication.translate("study", SWITCH_STATES[int(bool(setting))])
                item.plot(x[rows, other], y[rows], pen=pen(k), symbol="o", symbolSize=5,
                          symbolBrush=PALETTE[k % len(PALETTE)],
                          name=QCoreApplication.translate("study", "{parameter}: {state}").format(
                              parameter=what, state=state))
            _steady_range(item, y[np.isfinite(y)])
            if self.plots:
                item.setXLink(self.plots[0])
            self.plots.append(item)

    def _move_lines(self, study: Study, x: np.ndarray, figures: dict[str, np.ndarray]) -> None:
        """The shown plots' curves through the new points (the best case's mark removed: a
        later :meth:`mark_best` draws it again)."""
        for item, figure in zip(self.plots, study.figures, strict=True):
            for line in [i for i in item.items if isinstance(i, pg.InfiniteLine)]:
                item.removeItem(line)
            y = figures[figure.name]
            shown = np.isfinite(y)
            curve = item.listDataItems()[0]
            curve.setData(x[shown], y[shown])
            item.enableAutoRange(axis="y")
            _steady_range(item, y[shown])

    def _heat_maps(self, study: Study, x: np.ndarray, figures: dict[str, np.ndarray]) -> None:
        x_label, y_label = (parameter_label(p.path, names=self.drive_names()) for p in study.parameters)
        colours = pg.colormap.get("viridis")
        for index, figure in enumerate(study.figures):
            item = self.addPlot(row=0, col=2 * index)
            _axes(item, x_label, y_label)
            item.setTitle(figure_label(figure.name, figure.source), size="9pt")
            self.plots.append(item)
            z = figures[figure.name]
            if not len(z) or not np.isfinite(z).any():
                continue
            xs, ys, grid = grid_of(x[:, 0], x[:, 1], z)
            image = pg.ImageItem(grid)
            # Each cell centred on its case: the grid's steps (1 where a parameter has one value).
            dx = float(np.ptp(xs)) / max(len(xs) - 1, 1) or 1.0
            dy = float(np.ptp(ys)) / max(len(ys) - 1, 1) or 1.0
            image.setRect(QRectF(xs[0] - dx / 2, ys[0] - dy / 2, dx * len(xs), dy * len(ys)))
            item.addItem(image)
            finite = grid[np.isfinite(grid)]
            bar = pg.ColorBarItem(
                values=(float(finite.min()), float(finite.max())),
                colorMap=colours,
                label=figure_label(figure.name, figure.source),
                interactive=False,
            )
            bar.setImageItem(image, insert_in=None)
            self.addItem(bar, row=0, col=2 * index + 1)
            self._contours(item, xs, ys, grid, finite)

    @staticmethod
    def _contours(
        item: pg.PlotItem, xs: np.ndarray, ys: np.ndarray, grid: np.ndarray, finite: np.ndarray
    ) -> None:
        """Contour lines through the cases (contourpy, matplotlib's own: cheap on a small grid)."""
        import contourpy

        if grid.shape[0] < 2 or grid.shape[1] < 2 or np.ptp(finite) == 0:
            return
        # contourpy takes z[y, x]; the cells without a case are masked out.
        lines = contourpy.contour_generator(xs, ys, np.ma.masked_invalid(grid.T))
        for level in np.linspace(finite.min(), finite.max(), CONTOUR_LEVELS + 2)[1:-1]:
            for line in lines.lines(float(level)):
                item.plot(line[:, 0], line[:, 1], pen=pg.mkPen("#222222", width=1))

    def _scatter_matrix(self, study: Study, x: np.ndarray, figures: dict[str, np.ndarray]) -> None:
        names = self.drive_names()
        for row, figure in enumerate(study.figures):
            for col, parameter in enumerate(study.parameters):
                item = self.addPlot(row=row, col=col)
                _axes(
                    item,
                    parameter_label(parameter.path, names=names) if row == len(study.figures) - 1 else "",
                    figure_label(figure.name, figure.source) if col == 0 else "",
                )
                item.plot(
                    x[:, col],
                    figures[figure.name],
                    pen=None,
                    symbol="o",
                    symbolSize=4,
                    symbolBrush=PALETTE[row % len(PALETTE)],
                )
                self.plots.append(item)

    def export(self, path: str | os.PathLike[str]) -> None:
        """Write the whole plot as PNG or SVG by ``path``'s extension, atomically; raises
        ValueError for another extension, OSError when the file cannot be written."""
        from PySide6.QtGui import QImage, QPainter
        from PySide6.QtSvg import QSvgGenerator

        target = Path(path)
        suffix = target.suffix.lower()
        source = self.scene().itemsBoundingRect()
        if suffix not in (".png", ".svg"):
            raise ValueError(
                QCoreApplication.translate("study", "{file}: use .png or .svg").format(file=target)
            )
        with atomic_output(target) as tmp:
            if suffix == ".png":
                scale = PNG_EXPORT_WIDTH_PX / max(source.width(), 1.0)
                image = QImage(
                    round(source.width() * scale), round(source.height() * scale), QImage.Format.Format_ARGB32
                )
                image.fill(0xFFFFFFFF)
                painter = QPainter(image)
                self.scene().render(painter, QRectF(image.rect()), source)
                painter.end()
                if not image.save(str(tmp), "PNG"):
                    raise OSError(f"{target}: the PNG image could not be written")
            else:
                generator = QSvgGenerator()
                generator.setFileName(str(tmp))
                generator.setSize(source.size().toSize())
                generator.setViewBox(source.translated(-source.topLeft()))
                painter = QPainter(generator)
                self.scene().render(painter, generator.viewBoxF(), source)
                painter.end()
