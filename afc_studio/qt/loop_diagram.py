"""A small drawing of the chain loop: head and tail sprockets with a motor symbol per drive
at each end, the control volumes of the n in use, the jam's place and the volumes plotted in
stage 2, in the plots' colours."""

from __future__ import annotations

from collections.abc import Sequence

from PySide6.QtCore import QT_TRANSLATE_NOOP, QPointF, QRectF, QSize, Qt
from PySide6.QtGui import QBrush, QColor, QFont, QPainter, QPaintEvent, QPen
from PySide6.QtWidgets import QSizePolicy, QWidget

from afc_studio.project.positions import RunName, position_of
from afc_studio.qt.plots import PALETTE

# The loop's runs as the jam's label names them.
RUN_WORDS = (QT_TRANSLATE_NOOP("LoopDiagram", "upper"), QT_TRANSLATE_NOOP("LoopDiagram", "return"))
MAX_TICKS = 200  # above this many volumes the ticks would merge into a line
JAM_COLOUR = QColor("#c62828")


class LoopDiagram(QWidget):
    """The loop seen from the side: the upper (loaded) run on top, moving toward the head on
    the left; the return run below. ``set_loop``, ``set_jam`` and ``set_volumes`` update it."""

    def __init__(self, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("loopDiagram")
        self.setMinimumSize(360, 140)
        self.setSizePolicy(QSizePolicy.Policy.Expanding, QSizePolicy.Policy.Fixed)
        self.elements = 20
        self.centre_m = 280.0
        self.jam: tuple[RunName, float] | None = None
        self.volumes: list[int] = []  # 1-based, in the plots' colour order
        self.drives = (1, 1)  # drives at the head, at the tail

    def sizeHint(self) -> QSize:
        return QSize(520, 140)

    def set_loop(self, elements: int, centre_distance_m: float) -> None:
        self.elements, self.centre_m = elements, centre_distance_m
        self.update()

    def set_drives(self, heads: int, tails: int) -> None:
        """The layout: drives at the head and at the tail (0: a return sprocket)."""
        self.drives = (heads, tails)
        self.update()

    def set_jam(self, jam: tuple[RunName, float] | None) -> None:
        """The jam's run and metres from the head, or None."""
        self.jam = jam
        self.update()

    def set_volumes(self, volumes: Sequence[int]) -> None:
        """The plotted volumes, 1-based."""
        self.volumes = list(volumes)
        self.update()

    # -- drawing -------------------------------------------------------------------------
    def _frame(self) -> tuple[float, float, float, float]:
        """x of the head and tail sprocket centres, y of the upper and return runs (px)."""
        radius = 16.0
        left, right = 28.0 + radius, self.width() - 28.0 - radius
        top = 42.0
        return left, right, top, top + 2 * radius

    def point(self, run: RunName, from_head_m: float) -> QPointF:
        """Where a place on the loop is drawn."""
        left, right, upper, lower = self._frame()
        x = left + (right - left) * min(max(from_head_m / self.centre_m, 0.0), 1.0)
        return QPointF(x, upper if run == "upper" else lower)

    def volume_point(self, volume: int) -> QPointF:
        """Where the 1-based ``volume`` is drawn (sprocket volumes on their sprocket's axis)."""
        run, x = position_of(volume - 1, self.elements, self.centre_m)
        if volume - 1 in (0, self.elements // 2):
            left, right, upper, lower = self._frame()
            return QPointF(left if volume == 1 else right, (upper + lower) / 2)
        return self.point(run, x)

    def paintEvent(self, _event: QPaintEvent) -> None:
        painter = QPainter(self)
        painter.setRenderHint(QPainter.RenderHint.Antialiasing)
        painter.fillRect(self.rect(), self.palette().base())
        self._draw_loop(painter)
        self._draw_motors(painter)
        self._draw_ticks(painter)
        self._draw_marks(painter)
        painter.end()

    def _draw_loop(self, painter: QPainter) -> None:
        left, right, upper, lower = self._frame()
        radius = (lower - upper) / 2
        text = self.palette().text().color()
        painter.setPen(QPen(text, 2))
        painter.drawLine(QPointF(left, upper), QPointF(right, upper))
        painter.drawLine(QPointF(left, lower), QPointF(right, lower))
        middle = (upper + lower) / 2
        for x, start in ((left, 90), (right, -90)):
            painter.drawArc(QRectF(x - radius, upper, 2 * radius, 2 * radius), start * 16, 180 * 16)
        painter.setBrush(QBrush(QColor("#dddddd")))
        painter.setPen(QPen(text, 1))
        for x in (left, right):
            painter.drawEllipse(QPointF(x, middle), radius * 0.55, radius * 0.55)
        small = QFont(self.font())
        small.setPointSizeF(max(7.0, small.pointSizeF() - 1))
        painter.setFont(small)
        painter.drawText(QRectF(0, lower + 6, 2 * left, 16), Qt.AlignmentFlag.AlignCenter, self.tr("head"))
        tail = self.tr("tail") if self.drives[1] else self.tr("tail (idler)")
        painter.drawText(QRectF(right - left, lower + 6, 2 * left, 16), Qt.AlignmentFlag.AlignCenter, tail)
        span = QRectF(left, 4, right - left, 16)
        painter.drawText(
            span, Qt.AlignmentFlag.AlignCenter,
            self.tr("← upper (loaded) run · {length} m between sprockets · n = {n}").format(
                length=f"{self.centre_m:g}", n=self.elements),
        )
        painter.drawText(QRectF(left, lower + 6, right - left, 16), Qt.AlignmentFlag.AlignCenter,
                         self.tr("return run →"))

    def motor_boxes(self) -> list[QRectF]:
        """Where each drive's motor symbol is drawn: side by side above its sprocket, the head
        drives from the head inward, the tail drives from the tail inward."""
        left, right, upper, _lower = self._frame()
        size, gap = 14.0, 3.0
        heads, tails = self.drives
        boxes = [QRectF(left - 16 + k * (size + gap), upper - size - 6, size, size) for k in range(heads)]
        boxes += [QRectF(right + 16 - size - k * (size + gap), upper - size - 6, size, size)
                  for k in reversed(range(tails))]
        return boxes

    def _draw_motors(self, painter: QPainter) -> None:
        """An "M" box per drive: how many drives turn each sprocket shaft."""
        small = QFont(self.font())
        small.setPointSizeF(max(6.5, small.pointSizeF() - 2))
        small.setBold(True)
        painter.setFont(small)
        painter.setPen(QPen(self.palette().text().color(), 1))
        painter.setBrush(QBrush(QColor("#f2f2f2")))
        for box in self.motor_boxes():
            painter.drawRect(box)
            painter.drawText(box, Qt.AlignmentFlag.AlignCenter, "M")
        painter.setFont(self.font())

    def _draw_ticks(self, painter: QPainter) -> None:
        if self.elements > MAX_TICKS:
            return
        painter.setPen(QPen(self.palette().mid().color(), 1))
        for volume in range(1, self.elements + 1):
            p = self.volume_point(volume)
            if volume - 1 in (0, self.elements // 2):
                continue
            painter.drawLine(QPointF(p.x(), p.y() - 3), QPointF(p.x(), p.y() + 3))

    def _draw_marks(self, painter: QPainter) -> None:
        for index, volume in enumerate(self.volumes):
            if not 1 <= volume <= self.elements:
                continue
            colour = QColor(PALETTE[index % len(PALETTE)])
            painter.setPen(QPen(colour.darker(130), 1))
            painter.setBrush(QBrush(colour))
            painter.drawEllipse(self.volume_point(volume), 4.5, 4.5)
        if self.jam is not None:
            # A cross just outside the loop, with a stem to its place: a plotted volume at the
            # same place stays visible on the run.
            p = self.point(*self.jam)
            side = -1.0 if self.jam[0] == "upper" else 1.0
            centre = QPointF(p.x(), p.y() + side * 12)
            painter.setPen(QPen(JAM_COLOUR, 1.5))
            painter.drawLine(QPointF(p.x(), p.y() + side * 5), QPointF(p.x(), p.y() + side * 6))
            painter.setPen(QPen(JAM_COLOUR, 2.5))
            d = 5.0
            painter.drawLine(centre + QPointF(-d, -d), centre + QPointF(d, d))
            painter.drawLine(centre + QPointF(-d, d), centre + QPointF(d, -d))
            label = self.tr("✕ jam: {run} run at {x} m from the head").format(
                run=self.tr(self.jam[0]), x=f"{self.jam[1]:g}")
            painter.drawText(QRectF(0, self.height() - 22, self.width(), 16),
                             Qt.AlignmentFlag.AlignCenter, label)
