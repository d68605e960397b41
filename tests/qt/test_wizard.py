"""Click through the three stages on the example project."""

from __future__ import annotations

import time

import numpy as np
import pytest
from PySide6.QtCore import QTimer

from afc_studio.qt.main_window import DONE, OUT_OF_DATE


def design_value(window, quantity: str) -> str:
    table = window.stage1.table
    for row in range(table.rowCount()):
        if table.item(row, 0).text().startswith(quantity):
            return table.item(row, 1).text()
    raise AssertionError(f"{quantity} not in the design table")


def test_editing_an_input_recomputes_the_design_table_and_undo_restores_it(
    qtbot, make_window, type_text, example
):
    window = make_window(example)
    before = design_value(window, "Total power demand")
    type_text(window, "conveyor.conveying_length_m", "350")
    assert window.document.project.conveyor.conveying_length_m == 350.0
    after = design_value(window, "Total power demand")
    assert float(after) > float(before)
    assert window.isWindowModified()
    assert window.stage_states()[0] == OUT_OF_DATE
    window.undo_action.trigger()  # typing "350" is one merged undo step
    assert window.document.project.conveyor.conveying_length_m == 299.0
    assert design_value(window, "Total power demand") == before
    assert window.stage_states()[0] == DONE


def test_selection_from_the_catalog_and_reference_conveyor(qtbot, make_window, type_text, example):
    window = make_window(example)
    stage1 = window.stage1
    stage1.update_selection()
    assert stage1.selection is not None and stage1.selection.complete
    assert "YBSS2-1000G" in stage1.pickers["head.motor"].itemText(0)
    reference = next(c for c in window.tools.catalog().list("conveyors") if c.name == "SGZ1250/3200")
    stage1.apply_reference(reference)
    assert window.document.project.objectives.min_capacity_t_h == reference.capacity_t_h
    assert window.stage_states()[0] == DONE  # the reference is a complete design
    stage1.update_selection()
    stage1.apply_selection()
    assert window.stage_states()[0] == DONE
    assert window.document.project.head.motor.name == stage1.selection.drives[0].motor.name
    window.undo_action.trigger()
    window.undo_action.trigger()
    assert window.document.project.objectives.min_capacity_t_h == 2500.0


def test_run_shows_live_data_then_evaluation(qtbot, make_window, type_text, short_project):
    window = make_window(short_project)
    window.navigator.setCurrentRow(1)
    stage2 = window.stage2
    stage2.scenarios.select("start-pretension-190")
    stage2.playback.setValue(1.0)
    live: list[int] = []
    stage2.controller.chunk.connect(lambda _c: live.append(stage2.plots.samples_received))
    with qtbot.waitSignal(window.controller.finished, timeout=60_000) as finished:
        qtbot.mouseClick(stage2.run_button, qtbot_button())
    result = finished.args[0].result
    assert result.meta["status"] == "finished"
    assert len(live) >= 5 and live[0] > 0 and live[0] < len(result)  # curves grew while it ran
    curve = stage2.plots._curves["head_motor_speed"]
    assert len(curve.getData()[0]) > 0
    window.navigator.setCurrentRow(2)
    table = window.stage3.table
    # One row per objective of the project, in the order an engineer reads them.
    assert [table.item(r, 0).text() for r in range(table.rowCount())] == [
        "Steady chain speed", "Steady capacity", "Head motor utilisation", "Tail motor utilisation",
        "Head load share", "Maximum tension safety factor", "Minimum tension while running",
        "Time to steady state", "Chain fatigue life",
    ]
    # A check that does not apply to the run (the lowest tension of a 12 s run whose chain is still
    # running up) is n/a, not passed.
    assert [table.item(r, 4).text() for r in range(table.rowCount())] == [
        "n/a" if not check.applicable else "PASS" if check.passed else "FAIL"
        for check in window.stage3.checks]
    assert window.stage_states() == [DONE, DONE, DONE]
    type_text(window, "scenarios[1].pretension_kN", "200")
    assert window.stage_states()[1:] == [OUT_OF_DATE, OUT_OF_DATE]


def qtbot_button():
    from PySide6.QtCore import Qt

    return Qt.MouseButton.LeftButton


@pytest.mark.slow
def test_event_loop_stays_responsive_during_a_long_run(qtbot, make_window, type_text, example):
    """A 2000-volume run: the GUI thread must never wait more than 50 ms."""
    data = example.model_dump()
    data["discretisation"]["elements"] = 2000
    data["scenarios"][1]["duration_s"] = 30.0
    from afc_studio.project.model import Project

    window = make_window(Project.model_validate(data))
    stage2 = window.stage2
    stage2.scenarios.select("start-pretension-190")
    stage2.playback.setValue(0.0)
    gaps: list[float] = []
    stamps: list[float] = []
    chunk_times: list[float] = []

    def tick() -> None:
        now = time.perf_counter()
        if stamps:
            gaps.append(now - stamps[-1])
        stamps.append(now)

    timer = QTimer()
    timer.setInterval(5)
    timer.timeout.connect(tick)

    def on_chunk(_chunk) -> None:
        chunk_times.append(time.perf_counter())
        if not timer.isActive():  # measure from the first samples on: the run proper
            timer.start()

    stage2.controller.chunk.connect(on_chunk)
    with qtbot.waitSignal(window.controller.finished, timeout=120_000):
        stage2.run()
    timer.stop()
    assert len(gaps) > 50
    assert max(gaps) < 0.050, f"event loop blocked {1000 * max(gaps):.0f} ms"
    rate = (len(chunk_times) - 1) / (chunk_times[-1] - chunk_times[0])
    assert rate >= 5.0, f"plots updated {rate:.1f} times a second"


def test_cancel_midway_keeps_the_samples_and_a_new_run_works(qtbot, make_window, type_text, example):
    window = make_window(example)
    stage2 = window.stage2
    stage2.scenarios.select("jam-with-couplers")
    stage2.playback.setValue(30.0)  # 140 s shown over 30 s: plenty of time to cancel
    with qtbot.waitSignal(
        window.controller.progress, timeout=30_000, check_params_cb=lambda f, _t, _e: f > 0.05
    ):
        stage2.run()
    assert stage2.cancel_button.isEnabled()
    with qtbot.waitSignal(window.controller.cancelled, timeout=10_000) as cancelled:
        qtbot.mouseClick(stage2.cancel_button, qtbot_button())
    assert cancelled.args[0] is not None
    kept = cancelled.args[0].result
    assert 0 < kept.time[-1] < 100.0
    assert kept.meta["status"] == "cancelled"
    assert "Cancelled" in stage2.status.text()
    assert window.stage3.current_result is kept
    assert stage2.run_button.isEnabled()
    stage2.playback.setValue(0.5)
    stage2.scenarios.select("start-pretension-0")
    with qtbot.waitSignal(window.controller.finished, timeout=60_000) as finished:
        stage2.run()
    assert finished.args[0].result.meta["scenario"] == "start-pretension-0"
    assert np.isclose(finished.args[0].result.time[-1], 100.0)


def test_invalid_input_shows_its_message_and_blocks_run(qtbot, make_window, type_text, example):
    window = make_window(example)
    window.navigator.setCurrentRow(1)
    stage2 = window.stage2
    editor = type_text(window, "scenarios[0].pretension_kN", "-5")
    message = stage2.scenario_editor.editors["pretension_kN"].message
    assert message.isVisible()
    assert "Chain pretension at standstill = -5" in message.text() and "≥ 0" in message.text()
    assert "pretension_kN" not in message.text()  # the field's label, never its internal name
    assert not stage2.run_button.isEnabled()
    assert "Chain pretension at standstill" in stage2.run_button.toolTip()
    assert window.document.project.scenarios[0].pretension_kN == 0.0  # never reached the document
    type_text(window, "scenarios[0].pretension_kN", "abc")
    assert "not a number" in message.text()
    type_text(window, "scenarios[0].pretension_kN", "150")
    assert not message.isVisible() and editor.styleSheet() == ""
    assert stage2.run_button.isEnabled()
    assert window.document.project.scenarios[0].pretension_kN == 150.0


def test_scenarios_add_duplicate_rename_delete(qtbot, make_window, type_text, example, monkeypatch):
    from PySide6.QtWidgets import QInputDialog

    window = make_window(example)
    scenarios = window.stage2.scenarios
    count = len(example.scenarios)
    scenarios.select("jam-with-couplers")
    scenarios.duplicate()
    names = [s.name for s in window.document.project.scenarios]
    assert "jam-with-couplers copy" in names and len(names) == count + 1
    assert window.document.project.scenario("jam-with-couplers copy").jam is not None
    monkeypatch.setattr(QInputDialog, "getText", lambda *a, **k: ("my jam", True))
    scenarios.rename()
    assert window.document.project.scenarios[scenarios.current].name == "my jam"
    monkeypatch.setattr(QInputDialog, "getText", lambda *a, **k: ("start-pretension-0", True))
    from PySide6.QtWidgets import QMessageBox

    warned: list[str] = []
    monkeypatch.setattr(QMessageBox, "warning", lambda _p, _t, text: warned.append(text))
    scenarios.rename()
    assert warned and "must be unique" in warned[0]
    scenarios.add()
    assert len(window.document.project.scenarios) == count + 2
    scenarios.delete()
    assert len(window.document.project.scenarios) == count + 1
    window.undo_action.trigger()
    assert len(window.document.project.scenarios) == count + 2
