"""The plots' crosshair cursor and the log axis's ticks."""

from __future__ import annotations

import numpy as np

from afc_studio.qt.plots import add_curve, make_plot, power_of_ten


def test_the_crosshair_shows_the_values_under_the_mouse(qtbot) -> None:
    widget = make_plot("Motor speed", "Speed", "r/min")
    qtbot.addWidget(widget)
    widget.resize(500, 300)
    widget.show()
    curve = add_curve(widget, "head", 0)
    curve.setData(np.array([0.0, 10.0]), np.array([0.0, 1000.0]))
    box = widget.getPlotItem().getViewBox()
    box.setRange(xRange=(0, 10), yRange=(0, 1000), padding=0)
    qtbot.wait(50)
    crosshair = widget.crosshair
    scene_pos = box.mapViewToScene(pg_point(5.0, 200.0))
    crosshair.move_to(scene_pos)
    assert crosshair.vline.isVisible() and abs(crosshair.vline.value() - 5.0) < 0.05
    text = crosshair.label.textItem.toPlainText()
    assert "x = 5" in text and "head: 50" in text  # the curve's value at x, 500 ± a pixel
    crosshair.move_to(box.sceneBoundingRect().topLeft() - pg_point(20.0, 20.0))
    assert not crosshair.vline.isVisible() and not crosshair.label.isVisible()


def test_log_ticks_read_as_powers_of_ten(qtbot) -> None:
    assert power_of_ten(-3.0) == "10⁻³" and power_of_ten(2.0) == "10²"
    widget = make_plot("Damage", "Damage per hour", "1/h", log_y=True)
    qtbot.addWidget(widget)
    axis = widget.getPlotItem().getAxis("left")
    assert axis.logTickStrings([-5.0, -4.0, -3.0], 1.0, 1.0) == ["10⁻⁵", "10⁻⁴", "10⁻³"]


def pg_point(x: float, y: float):
    from PySide6.QtCore import QPointF

    return QPointF(x, y)


def shown_crosshair(qtbot):
    widget = make_plot("Motor speed", "Speed", "r/min")
    qtbot.addWidget(widget)
    widget.resize(500, 300)
    widget.show()
    curve = add_curve(widget, "head", 0)
    curve.setData(np.array([0.0, 10.0]), np.array([0.0, 1000.0]))
    box = widget.getPlotItem().getViewBox()
    box.setRange(xRange=(0, 10), yRange=(0, 1000), padding=0)
    qtbot.wait(50)
    widget.crosshair.move_to(box.mapViewToScene(pg_point(5.0, 200.0)))
    assert widget.crosshair.label.isVisible()
    return widget


def test_the_crosshair_hides_when_the_mouse_leaves_the_plot(qtbot) -> None:
    from PySide6.QtCore import QEvent
    from PySide6.QtWidgets import QApplication

    widget = shown_crosshair(qtbot)
    QApplication.sendEvent(widget, QEvent(QEvent.Type.Leave))
    crosshair = widget.crosshair
    assert not crosshair.vline.isVisible() and not crosshair.hline.isVisible()
    assert not crosshair.label.isVisible()


def test_a_new_run_clears_the_crosshair_read_out(qtbot) -> None:
    from afc_studio.qt.plots import RunPlots

    plots = RunPlots()
    widget = plots.speed
    qtbot.addWidget(widget)
    widget.resize(500, 300)
    widget.show()
    box = widget.getPlotItem().getViewBox()
    box.setRange(xRange=(0, 10), yRange=(0, 1000), padding=0)
    qtbot.wait(50)
    widget.crosshair.move_to(box.mapViewToScene(pg_point(5.0, 200.0)))
    assert widget.crosshair.label.isVisible()
    plots.clear()
    assert not widget.crosshair.label.isVisible() and not widget.crosshair.vline.isVisible()
