"""Stage 1 keeps one design across the stages: the loop that reaches the simulation follows the
conveying length, the copied components are the settled ones, and shortfalls are warnings."""

from __future__ import annotations

import math

import pytest
from PySide6.QtGui import QColor

from afc_studio.design.preliminary import preliminary_design
from afc_studio.design.reference import size_class
from afc_studio.engine.assembly import assemble
from afc_studio.project import load_project, save_project
from afc_studio.qt.main_window import DONE, OUT_OF_DATE
from afc_studio.report.content import Paragraph, Table, build_report


def simulated_loop_m(project) -> float:
    model = assemble(project, project.scenarios[0])
    return model.volume_length * model.elements


def check_row(table, name: str) -> int:
    for row in range(table.rowCount()):
        item = table.item(row, 0)
        if item is not None and item.text().endswith(name):
            return row
    raise AssertionError(f"{name} not in the design table")


def test_a_longer_face_moves_the_loop_the_simulation_uses(make_window, type_text, example):
    window = make_window(example)
    type_text(window, "conveyor.conveying_length_m", "350")
    conveyor = window.document.project.conveyor
    assert conveyor.sprocket_centre_distance_m == pytest.approx(331.0)
    radius = window.document.project.head.sprocket.pitch_radius_m
    assert conveyor.chain_loop_length_m == pytest.approx(2 * 331 + 2 * math.pi * radius
                                                         + conveyor.chain_extra_length_m)
    assert simulated_loop_m(window.document.project) == pytest.approx(704.0)


def test_a_reference_conveyor_fills_the_geometry(make_window, example):
    window = make_window(example)
    reference = next(c for c in window.tools.catalog().list("conveyors") if c.name == "SGZ1250/3200")
    window.stage1.apply_reference(reference)
    project = window.document.project
    assert project.conveyor.conveying_length_m == reference.length_m == 330.0
    # The overhangs and extra chain of its size class (3500 t/h: extra heavy), not the example's.
    size = size_class(reference.capacity_t_h)
    centres = 330.0 - 2 * size.overhang_m
    assert size.name == "extra heavy" and size.overhang_m != example.conveyor.head_overhang_m
    assert project.conveyor.sprocket_centre_distance_m == pytest.approx(centres)
    # The loop wraps the reference's sprockets.
    radius = project.head.sprocket.pitch_radius_m
    assert project.head.sprocket.name == reference.sprocket
    assert simulated_loop_m(project) == pytest.approx(2 * centres + 2 * math.pi * radius + size.extra_chain_m)
    assert project.objectives.min_capacity_t_h == reference.capacity_t_h


def test_a_reference_conveyor_brings_its_layout_in_one_undo_step(make_window, example):
    from afc_studio.qt.stage1 import ReferenceDialog

    window = make_window(example)
    conveyors = window.tools.catalog().list("conveyors")
    dialog = ReferenceDialog(conveyors, window)
    row = next(k for k, c in enumerate(conveyors) if c.name == "SGZ1400/4800")
    assert [dialog.table.item(row, col).text() for col in (5, 6, 7)] == [
        "2+1", "60x181 twin D", "YBSD-1600/800-4/8"]
    window.stage1.apply_reference(conveyors[row])
    project = window.document.project
    assert project.drive_names == ("head1", "head2", "tail")
    assert {d.gearbox.name for d in project.drives} == {conveyors[row].gearbox}
    window.undo_action.trigger()
    assert window.document.project == example


def test_the_selection_at_350_m_is_copied_as_shown_and_saved(make_window, type_text, example, tmp_path):
    window = make_window(example)
    stage1 = window.stage1
    type_text(window, "conveyor.conveying_length_m", "350")
    stage1.update_selection()
    shown = {part: record.name for part, record in stage1.picked().items()}
    stage1.apply_selection()
    project = window.document.project
    assert project.head.motor.name == shown["head.motor"] and project.chain.name == shown["chain"]
    design = preliminary_design(project)
    for index, drive in enumerate(project.drives):
        assert drive.motor.rated_power_kW >= 1.15 * design.drive_power_W[index] / 1e3
    assert stage1.failed_checks == []
    path = tmp_path / "350.afc"
    save_project(project, path)
    assert load_project(path).head.motor.name == shown["head.motor"]
    # Stage 1 picked again with the saved chain: nothing changes.
    stage1.update_selection()
    assert {part: record.name for part, record in stage1.picked().items()} == shown


def test_a_3000_t_h_target_is_a_warning_in_stage_1_the_navigator_and_the_report(
        make_window, type_text, example):
    window = make_window(example)
    type_text(window, "objectives.min_capacity_t_h", "3000")
    stage1 = window.stage1
    # The example's own drives also miss the target chain speed (their couplers' running slip on
    # the catalogued wheel, tests/design/test_checks.py); capacity is the check the target adds.
    assert [c.name for c in stage1.failed_checks] == ["Capacity", "Head drive chain speed",
                                                      "Tail drive chain speed"]
    capacity = stage1.failed_checks[0]
    row = check_row(stage1.table, "Capacity")
    assert stage1.table.item(row, 0).text().startswith("✘")
    assert stage1.table.item(row, 0).foreground().color() == QColor("#c62828")
    assert stage1.table.item(row, 3).text().endswith(f"margin {capacity.value - 3000.0:.0f}")
    stage1.update_selection()
    stage1.apply_selection()
    assert window.stage_states()[0] == DONE
    item = window.navigator.item(0)
    assert item.text().endswith("✔ done with 1 warning") and "Capacity" in item.toolTip()
    report = build_report(window.document.project, {})
    design = next(s for s in report.sections if s.anchor == "design")
    warnings = [b.text for b in design.blocks if isinstance(b, Paragraph) and b.kind == "warning"]
    assert warnings == ["1 check of the design fails: capacity."]
    checks = next(b for b in design.blocks if isinstance(b, Table) and "Checks of the design" in b.caption)
    capacity = next(i for i, r in enumerate(checks.rows) if r[0] == "Capacity")
    assert checks.rows[capacity][5] == "FAIL" and checks.verdicts[capacity] is False


def test_an_objective_stage_1_checks_puts_it_out_of_date(make_window, type_text, example):
    window = make_window(example)
    type_text(window, "objectives.target_chain_speed_m_s", "1.45")
    assert window.stage_states()[0] == OUT_OF_DATE
    window.undo_action.trigger()
    type_text(window, "objectives.min_fatigue_life_h", "2000")  # stage 3's alone
    assert window.stage_states()[0] == DONE


def test_the_selection_names_each_drives_demand_when_the_drives_differ(make_window, example) -> None:
    from afc_studio.design.layout import project_for_layout

    project = project_for_layout(example, (2, 1))
    # K = 1: the tail end draws as much as both head drives together.
    project = project.model_copy(update={"design": project.design.model_copy(update={"power_ratio_K": 1.0})})
    window = make_window(project)
    stage1 = window.stage1
    stage1.update_selection()
    design = stage1.settled.design
    head, _head2, tail = (round(p / 1e3) for p in design.drive_power_W)
    assert tail > 1.5 * head  # the tail drive alone carries the tail end's share
    text = stage1.selection_status.text()
    assert f"{tail} kW per drive" not in text
    assert f"Head 1 {head} kW, Head 2 {head} kW, Tail {tail} kW." in text
    # Equal drives keep the short form.
    window.document.set_value(("design", "power_ratio_K"), 2.0, "K")
    stage1.update_selection()
    equal = round(stage1.settled.design.drive_power_W[0] / 1e3)
    assert f"{equal} kW per drive." in stage1.selection_status.text()
