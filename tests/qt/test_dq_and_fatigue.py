"""dq motor per drive in stage 2 (estimate, override, live current) and stage 3's fatigue panel."""

from __future__ import annotations

import math

import numpy as np
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QComboBox


def choose_dq(qtbot, window, drive: int = 0) -> None:
    """Pick the dq model in the drive's motor form, as a user would."""
    combo = window.findChild(QComboBox, f"drives[{drive}].motor.model")
    assert combo is not None
    assert [combo.itemData(i) for i in range(combo.count())] == ["simplified", "dq"]
    assert [combo.itemText(i) for i in range(combo.count())] == [
        "simplified (catalog curve)", "dq (two-axis electrical)"]  # labels, not the stored values
    combo.setCurrentIndex(combo.findData("dq"))
    assert window.document.project.drives[drive].motor.model == "dq"


def run(qtbot, window, scenario: str) -> object:
    stage2 = window.stage2
    stage2.scenarios.select(scenario)
    stage2.playback.setValue(0.5)
    with qtbot.waitSignal(stage2.run_ended, timeout=90_000) as ended:
        stage2.run()
    assert ended.args[0] is not None
    return ended.args[0]


def test_dq_run_feeds_the_stator_current_plot(qtbot, make_window, short_project):
    window = make_window(short_project)
    plots = window.stage2.plots
    assert plots.current.isHidden() and plots.electric_power.isHidden()  # no dq drive yet
    assert plots.capacity.isHidden()  # the first scenario loads constantly
    choose_dq(qtbot, window, 0)
    assert not plots.current.isHidden() and not plots.electric_power.isHidden()

    received: list[int] = []
    window.stage2.controller.chunk.connect(
        lambda _c: received.append(len(plots._series.get("head_stator_current")[1]))
    )
    result = run(qtbot, window, "start-pretension-190").result
    assert received and received[0] > 0  # the current plot got samples while running
    x, y = plots._curves["head_stator_current"].getData()
    assert x is not None and len(x) == len(result)
    # A direct start draws several times the rated current, then settles near it.
    rated = 1000e3 / (math.sqrt(3) * 3300 * 0.89 * 0.95)
    assert np.nanmax(y) > 3 * rated
    assert "tail_stator_current" not in result.signals  # the tail stays simplified
    _x, tail = plots._curves["tail_stator_current"].getData()
    assert tail is None or len(tail) == 0
    for plot in (plots.current, plots.electric_power):  # no entry for the tail's empty curve
        assert legend_texts(plot) == ["Head"]


def legend_texts(plot) -> list[str]:
    return [label.text for _sample, label in plot.getPlotItem().legend.items]


def test_a_head_only_dq_drive_has_no_tail_entries_in_the_dq_plots(qtbot, make_window, short_project):
    window = make_window(short_project)
    plots = window.stage2.plots
    choose_dq(qtbot, window, 0)
    for plot in (plots.current, plots.electric_power):
        assert legend_texts(plot) == ["Head"]
    assert legend_texts(plots.speed) == ["Head", "Tail"], "every drive has a motor"
    choose_dq(qtbot, window, 1)
    assert legend_texts(plots.current) == ["Head", "Tail"]


def test_capacity_plot_only_for_varying_loading(qtbot, make_window, short_project):
    window = make_window(short_project)
    stage2 = window.stage2
    stage2.scenarios.select("start-empty-then-load")
    assert not stage2.plots.capacity.isHidden()
    stage2.scenarios.select("start-pretension-0")
    assert stage2.plots.capacity.isHidden()


def test_fatigue_panel_filled_after_a_run(qtbot, make_window, short_project):
    """A start is a duty that repeats: its damage, spectrum and the life it gives."""
    window = make_window(short_project)
    panel = window.stage3.fatigue
    assert "No run" in panel.life_label.text()
    evaluated = run(qtbot, window, "start-pretension-190")
    result = evaluated.result
    assert evaluated.spectrum is not None  # counted on the worker thread
    fatigue = evaluated.summary.fatigue
    critical = fatigue.life_critical_element
    assert f"control volume {critical} of {result.elements}" in panel.life_label.text()
    x, y = panel.damage_curve.getData()
    assert len(x) == result.elements
    damage = np.asarray(fatigue.damage_per_hour_by_element)
    assert damage.max() > 0  # a start loads the chain: some volume is damaged
    # So the life is finite: one over the worst volume's damage per hour plus the circulation's.
    life = fatigue.life_hours_min
    assert math.isfinite(life)
    assert life == pytest.approx(1.0 / (damage.max() + fatigue.circulation_damage_per_hour), rel=1e-12)
    assert f"{life:,.0f} h of this duty" in panel.life_label.text()
    assert "unlimited" not in panel.life_label.text()
    assert np.isfinite(y).sum() == (damage > 0).sum()  # undamaged volumes are gaps on the log axis
    assert panel.damage_plot.getPlotItem().ctrl.logYCheck.isChecked()
    assert panel.critical_line.value() == critical
    image = panel.histogram.image
    assert image is not None and image.sum() > 0
    spectrum = evaluated.spectrum
    assert image.shape == spectrum.counts.T.shape
    rect = panel.histogram.boundingRect()
    assert rect.width() > 0
    assert panel.colour_bar.levels()[1] == max(float(spectrum.counts.max()), 1.0)


def test_a_jams_fatigue_life_does_not_apply_and_its_damage_is_shown(qtbot, make_window, short_project):
    """A jam is a transient that no duty repeats: the panel judges no life, it shows the damage."""
    window = make_window(short_project)
    panel = window.stage3.fatigue
    evaluated = run(qtbot, window, "jam-with-couplers")
    check = next(c for c in evaluated.checks if c.name == "Chain fatigue life")
    assert not check.applicable
    text = panel.life_label.text()
    assert "does not apply to this run" in text and check.detail in text
    assert "of this duty" not in text and "objective" not in text
    critical = evaluated.summary.fatigue.life_critical_element
    assert f"control volume {critical} of {evaluated.result.elements}" in text
    assert panel.critical_line.value() == critical
    assert panel.histogram.image is not None and panel.histogram.image.sum() > 0


def test_dq_choice_shows_the_estimate_and_the_override_is_undoable(qtbot, make_window, short_project):
    from PySide6.QtWidgets import QLineEdit

    from afc_studio.engine.dq_motor import estimate_dq_parameters
    from afc_studio.qt.dq_panel import DqCircuitPanel

    window = make_window(short_project)
    window.navigator.setCurrentRow(1)
    panel = window.findChild(DqCircuitPanel, "dqPanel0")
    assert panel is not None and panel.isHidden()  # simplified: nothing to estimate
    choose_dq(qtbot, window, 0)
    assert not panel.isHidden() and not panel.estimate_table.isHidden()
    assert panel.circuit_form.isHidden()

    motor = window.document.project.drives[0].motor
    expected = estimate_dq_parameters(motor)
    shown = [float(panel.estimate_table.item(r, 1).text()) for r in range(panel.estimate_table.rowCount())]
    assert shown == pytest.approx(list(expected.model_dump().values()), rel=1e-5)
    figures = {
        panel.figures_table.item(r, 0).text(): (
            float(panel.figures_table.item(r, 1).text()),
            float(panel.figures_table.item(r, 2).text()),
        )
        for r in range(panel.figures_table.rowCount())
    }
    assert figures["Rated torque (kN·m)"][1] == pytest.approx(motor.rated_torque_Nm / 1e3, rel=1e-3)
    assert figures["Rated torque (kN·m)"][0] == pytest.approx(figures["Rated torque (kN·m)"][1], rel=0.05)
    assert figures["Power factor at rated speed"][1] == pytest.approx(motor.power_factor)
    speed, dq_torque = panel.dq_curve.getData()
    _speed, simplified = panel.simplified_curve.getData()
    assert len(speed) > 100 and speed[-1] == pytest.approx(1500.0)
    assert dq_torque.max() == pytest.approx(figures["Breakdown torque (kN·m)"][0], rel=1e-3)  # 4 digits shown
    breakdown = motor.breakdown_torque_ratio * motor.rated_torque_Nm / 1e3
    assert simplified.max() == pytest.approx(breakdown, rel=1e-3)

    assert panel.use_button.isEnabled() and not panel.back_button.isEnabled()
    qtbot.mouseClick(panel.use_button, Qt.MouseButton.LeftButton)
    assert window.document.project.drives[0].motor.dq == expected
    assert panel.estimate_table.isHidden() and not panel.circuit_form.isHidden()
    editor = window.findChild(QLineEdit, "drives[0].motor.dq.stator_resistance_ohm")
    assert editor is not None and editor.isEnabled() and float(editor.text()) == pytest.approx(
        expected.stator_resistance_ohm, rel=1e-5
    )
    window.document.undo_stack.undo()
    assert window.document.project.drives[0].motor.dq is None
    assert not panel.estimate_table.isHidden() and panel.use_button.isEnabled()

    window.document.undo_stack.redo()
    qtbot.mouseClick(panel.back_button, Qt.MouseButton.LeftButton)
    assert window.document.project.drives[0].motor.dq is None
    assert window.document.project.drives[0].motor.model == "dq"
