"""The GUI for any drive layout: stage 1's layout editor, stage 2's plots, scenario editor and
loop diagram per drive, stage 3's per-drive checks and comparisons, calibrate and study
choices of any drive; a 1+1 project looks as it did before layouts."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt

from afc_studio.design.checks import SPEED_SPREAD_LIMIT, no_load_chain_speed_m_s
from afc_studio.project import model
from afc_studio.qt.calibrate_inputs import ParameterPicker, TargetDialog
from afc_studio.qt.drive_layout import LAYOUTS, with_end_share, with_layout
from afc_studio.qt.measured_dialog import MeasuredDialog
from afc_studio.qt.study_editor import FieldPicker

SCENARIO = "start-pretension-190"


def choose_layout(window, heads: int, tails: int) -> None:
    """Pick the layout in stage 1's combo box as a user does."""
    editor = window.stage1.layout_editor
    index = editor.choice.findData(f"{heads}+{tails}")
    editor.choice.setCurrentIndex(index)
    editor.choice.activated.emit(index)


def drive_tabs(window) -> list[str]:
    tabs = window.stage2.tabs
    return [tabs.tabText(i) for i in range(1, tabs.count() - 1)]  # between scenario and chain


def legend(widget) -> list[str]:
    return [label.text for _sample, label in widget.getPlotItem().legend.items]


def run(qtbot, window, scenario: str):
    window.stage2.scenarios.select(scenario)
    window.stage2.playback.setValue(0.0)
    with qtbot.waitSignal(window.controller.finished, timeout=120_000) as finished:
        window.stage2.run()
    return finished.args[0]


def with_trips(project: model.Project, drives: list[str]) -> model.Project:
    data = project.model_dump()
    data["scenarios"][1]["trips"] = [{"drive": d, "time_s": 50.0 + k} for k, d in enumerate(drives)]
    return model.Project.model_validate(data)


def test_changing_the_layout_is_one_undo_step_and_keeps_a_valid_project(qtbot, make_window, example):
    window = make_window(example)
    before = window.document.project
    choose_layout(window, 2, 1)
    project = window.document.project
    assert project.layout == (2, 1) and project.drive_names == ("head1", "head2", "tail")
    for old, new in zip(before.scenarios, project.scenarios, strict=True):
        head, tail = old.start_delay_s
        assert new.start_delay_s == (head, head, tail)  # the new head drive starts with the head
    # Every drive selected again for its new share: the motors cover share × margin and the
    # drives' no-load chain speeds agree (the copied parts were chosen for a 1+1).
    design = window.stage1.design
    for index, drive in enumerate(project.drives):
        assert drive.motor.rated_power_kW >= design.drive_need_W(index) / 1e3
    speeds = [no_load_chain_speed_m_s(d) for d in project.drives]
    assert max(speeds) / min(speeds) - 1 <= SPEED_SPREAD_LIMIT
    table = window.stage1.layout_editor.table
    assert [table.item(r, 0).text() for r in range(table.rowCount())] == ["Head 1", "Head 2", "Tail"]
    demand = window.stage1.design.power_demand_W / 1e3
    for row, share in enumerate(project.drive_shares()):
        assert table.item(row, 1).text() == f"{100 * share:.1f}"
        assert table.item(row, 2).text() == f"{share * demand:.0f}"
    assert drive_tabs(window) == ["Head 1 drive", "Head 2 drive", "Tail drive"]
    assert window.findChild(object, "drives[2].motor.rated_power_kW") is not None

    window.undo_action.trigger()
    assert window.document.project.model_dump() == before.model_dump()
    assert drive_tabs(window) == ["Head drive", "Tail drive"]
    assert window.stage1.layout_editor.choice.currentData() == "1+1"
    window.redo_action.trigger()
    assert window.document.project.layout == (2, 1)
    choose_layout(window, 1, 1)  # and back: a 1+1 selected afresh, one more step
    assert window.document.project.layout == (1, 1)
    assert window.document.undo_stack.count() == 2


def test_trips_follow_their_drives_and_a_head_only_layout_keeps_the_loop(example):
    two = with_layout(with_trips(example, ["head", "tail"]), 2, 1)
    assert [t.drive for t in two.scenarios[1].trips] == ["head1", "tail"]
    back = with_layout(with_trips(two, ["head2", "tail"]), 1, 1)
    assert [t.drive for t in back.scenarios[1].trips] == ["head", "tail"]  # head2 is gone
    single = with_layout(with_trips(example, ["tail"]), 1, 0)
    assert [t.drive for t in single.scenarios[1].trips] == ["head"]
    assert single.return_sprocket == example.tail_sprocket
    assert single.conveyor.chain_loop_length_m == example.conveyor.chain_loop_length_m
    assert all(len(s.start_delay_s) == 1 for s in single.scenarios)
    again = with_layout(single, 1, 1)
    assert again.drives[1].sprocket == example.tail_sprocket and again.drives[1].end == "tail"
    assert all(len(with_layout(example, h, t).drives) == h + t for h, t in LAYOUTS)


def test_end_shares_are_typed_for_one_drive_and_the_rest_shared(qtbot, make_window, example):
    window = make_window(with_layout(example, 2, 1))
    table = window.stage1.layout_editor.table
    table.item(0, 3).setText("0.6")
    project = window.document.project
    assert [d.end_share for d in project.drives] == [0.6, pytest.approx(0.4), None]
    assert table.item(1, 3).text() == "0.4"
    assert float(table.item(0, 1).text()) == pytest.approx(100 * project.drive_shares()[0], abs=0.05)
    table.item(1, 3).setText("1.5")  # leaves the other drive nothing
    assert window.document.project == project
    assert not window.stage1.layout_editor.message.isHidden()
    with pytest.raises(ValueError):
        with_end_share(project, 2, 0.5)  # the tail drive alone takes all of its end


def test_stage2_runs_a_2_plus_1_scenario_with_a_curve_per_drive(qtbot, make_window, short_project):
    window = make_window(with_layout(short_project, 2, 1))
    window.navigator.setCurrentRow(1)
    stage2 = window.stage2
    assert legend(stage2.plots.power) == ["Head 1", "Head 2", "Tail"]  # before any run too
    evaluated = run(qtbot, window, SCENARIO)
    assert evaluated.result.meta["drives"] == ["head1", "head2", "tail"]
    for plot in (stage2.plots.speed, stage2.plots.torque, stage2.plots.power):
        assert legend(plot) == ["Head 1", "Head 2", "Tail"]
    curves = [stage2.plots._curves[f"{d}_motor_power"] for d in ("head1", "head2", "tail")]
    assert all(len(c.getData()[0]) == len(evaluated.result) for c in curves)
    colours = {c.opts["pen"].color().name() for c in curves}
    assert len(colours) == 3  # a pen per drive
    assert legend(stage2.plots.coupler)[:2] == ["Head 1 impeller", "Head 1 turbine"]
    left, right, _upper, _lower = stage2.loop._frame()
    boxes = stage2.loop.motor_boxes()
    assert [b.center().x() < (left + right) / 2 for b in boxes] == [True, True, False]


def test_scenario_editor_has_a_start_delay_per_drive_and_trips_by_drive_name(
    qtbot, make_window, example
):
    window = make_window(with_layout(example, 2, 1))
    editor = window.stage2.scenario_editor
    delays = editor.parts["start_delay_s"]
    assert [delays.table.item(r, 0).text() for r in range(3)] == ["Head 1", "Head 2", "Tail"]
    assert delays.table.horizontalHeaderItem(1).text() == "Switch-on time (s)"
    delays.table.item(1, 1).setText("0.25")
    assert window.document.project.scenarios[0].start_delay_s == (0.0, 0.25, 0.5)
    delays.table.item(1, 1).setText("soon")
    assert not delays.message.isHidden() and window.document.invalid_inputs
    assert not window.stage2.run_button.isEnabled()
    delays.table.item(1, 1).setText("0.3")
    assert not window.document.invalid_inputs
    trips = editor.parts["trips"]
    trips.add_row()
    assert window.document.project.scenarios[0].trips[0].drive == "tail"
    delegate = trips.table.itemDelegateForColumn(trips.columns.index("drive"))
    assert list(delegate.choices()) == ["head1", "head2", "tail"]
    assert delegate.displayText("head2", None) == "Head 2"  # the cell shows the drive's label
    window.undo_action.trigger()
    assert window.document.project.scenarios[0].trips == []
    window.stage2.scenarios.add()  # a new scenario starts each drive
    assert window.document.project.scenarios[-1].start_delay_s == (0.0, 0.0, 0.5)


def test_stage3_checks_each_drive_and_compares_runs_of_two_layouts(qtbot, make_window, short_project):
    window = make_window(short_project)
    run(qtbot, window, "start-pretension-200")
    choose_layout(window, 2, 1)
    run(qtbot, window, SCENARIO)
    stage3 = window.stage3
    stage3.session.choose(SCENARIO)
    names = [stage3.table.item(r, 0).text() for r in range(stage3.table.rowCount())]
    for label in ("Head 1", "Head 2", "Tail"):
        assert f"{label} motor utilisation" in names and f"{label} load share" in names
    assert "Head load share" not in names
    for i in range(stage3.compare_list.count()):
        stage3.compare_list.item(i).setCheckState(Qt.CheckState.Checked)
    table = stage3.compare_table
    rows = {table.item(r, 0).text(): r for r in range(table.rowCount())}
    runs = [table.horizontalHeaderItem(c).text() for c in range(1, table.columnCount())]
    cell = {(label, run): table.item(rows[label], 1 + runs.index(run)).text()
            for label in rows for run in runs}
    one, two = "start-pretension-200", SCENARIO
    assert cell[("Head motor, % of rated (%)", two)] == "—" != cell[("Head motor, % of rated (%)", one)]
    assert cell[("Head 2 motor, % of rated (%)", one)] == "—" != cell[("Head 2 motor, % of rated (%)", two)]
    assert "—" not in (cell[("Tail motor, % of rated (%)", one)], cell[("Tail motor, % of rated (%)", two)])
    shares = [float(cell[(f"{d} load share (%)", two)]) for d in ("Head 1", "Head 2", "Tail")]
    assert sum(shares) == pytest.approx(100.0, abs=0.01)
    overlays = [stage3.overlay_choice.itemText(i) for i in range(stage3.overlay_choice.count())]
    assert {"Head motor power", "Head 2 motor power", "Tail motor power"} <= set(overlays)
    stage3.keep_comparison()
    assert window.document.project.compared_runs[two]["drives"] == ["head1", "head2", "tail"]


def test_a_two_drive_project_looks_as_before(qtbot, make_window, short_project):
    window = make_window(short_project)
    assert window.stage1.layout_editor.choice.currentText().startswith("1+1")
    assert drive_tabs(window) == ["Head drive", "Tail drive"]
    assert legend(window.stage2.plots.power) == ["Head", "Tail"]
    assert window.stage1.layout_editor.return_sprocket.isHidden()
    run(qtbot, window, SCENARIO)
    table = window.stage3.compare_table
    assert [table.item(r, 0).text() for r in range(table.rowCount())] == [
        "Status", "Drive types", "Simulated time (s)", "Steady chain speed (m/s)", "Steady capacity (t/h)",
        "Head motor, % of rated (%)", "Tail motor, % of rated (%)", "Head load share (%)",
        "Start time to 95 % of steady chain speed (s)", "Peak tension before the first event (kN)",
        "Maximum tension (kN)", "  at element", "  at time (s)", "Minimum tension (kN)",
        "Lowest motor speed after run-up, head (r/min)", "Lowest motor speed after run-up, tail (r/min)",
        "Energy drawn, head (kWh)", "Energy drawn, tail (kWh)", "Energy drawn, all drives (kWh)",
        "Load share error (steady, largest drive) (%)",
    ]
    overlays = [window.stage3.overlay_choice.itemText(i) for i in range(4)]
    assert overlays == ["Mean chain speed", "Capacity at the head", "Head motor power", "Tail motor power"]


def test_calibrate_and_study_choose_any_drive(qtbot, make_window, example):
    project = with_layout(example, 2, 1)
    window = make_window(project)
    dialog = TargetDialog(project, window)
    assert [dialog.drive.itemText(i) for i in range(dialog.drive.count())] == ["Head 1", "Head 2", "Tail"]
    signals = [dialog.figure.item(i).data(Qt.ItemDataRole.UserRole) for i in range(dialog.figure.count())]
    dialog.figure.setCurrentRow(next(i for i, s in enumerate(signals) if s[1] == "{name}_motor_power"))
    dialog.drive.setCurrentIndex(1)
    target = dialog.target(set())
    assert target.signal == "head2_motor_power" and "Head 2" in target.name
    picker = ParameterPicker(project, set(), window)
    assert picker.leaf("drives[1].motor.rotor_resistance_ohm") is not None
    top = [picker.tree.topLevelItem(i).text(0) for i in range(picker.tree.topLevelItemCount())]
    assert {"All drives", "Head 1 drive", "Head 2 drive", "Tail drive"} <= set(top)
    fields = FieldPicker(window, project.drive_names)
    assert fields.select("drives[2].sprocket.pitch_radius_m")
    assert fields.select("scenario.start_delay_s[1]")
    assert fields.tree.currentItem().text(0) == "head 2"
    measured = MeasuredDialog(project, None, window)
    signals = [signal for signal, *_rest in measured.signals]
    assert signals[:3] == ["head1_motor_power", "head2_motor_power", "tail_motor_power"]
    assert measured.signals[1][1] == "Head 2 motor power"
    for dialog_ in (dialog, picker, fields, measured):
        dialog_.deleteLater()


def test_equal_power_per_drive_sets_k_from_the_layout(qtbot, make_window, example):
    window = make_window(with_layout(example, 2, 1))
    editor = window.stage1.layout_editor
    assert editor.equal_button.isEnabled()  # K = 1: the tail drive takes twice a head drive's power
    editor.equal_button.click()
    project = window.document.project
    assert project.design.power_ratio_K == 2.0
    assert project.drive_shares() == pytest.approx((1 / 3, 1 / 3, 1 / 3))
    assert not editor.equal_button.isEnabled()
    window.undo_action.trigger()
    assert window.document.project.design.power_ratio_K == example.design.power_ratio_K


def test_a_part_picked_for_one_drive_goes_into_that_drive_only(qtbot, make_window, example):
    window = make_window(with_layout(example, 2, 1))
    editor = window.stage1.layout_editor
    motors = window.tools.catalog().list("motors")
    other = next(m for m in motors if m.name != example.head.motor.name)
    combo = editor.table.cellWidget(1, 4)  # Head 2's motor
    index = combo.findData(other.name)
    combo.setCurrentIndex(index)
    combo.activated.emit(index)
    drives = window.document.project.drives
    assert drives[1].motor.name == other.name
    assert drives[0].motor == example.head.motor and drives[2].motor == example.tail.motor
    assert window.document.project.layout == (2, 1)
    window.undo_action.trigger()
    assert window.document.project.drives[1].motor == example.head.motor


def test_the_proposed_layout_is_applied_as_one_step(qtbot, make_window):
    from afc_studio import paths
    from afc_studio.project import load_project

    small = load_project(next(p for p in paths.examples() if "single" in p.name))
    window = make_window(with_layout(small, 1, 1))  # a small face given two drives
    editor = window.stage1.layout_editor
    editor.update_proposal()
    assert editor.proposal is not None and editor.proposal.layout == "1+0"
    assert "1+0" in editor.proposal_text.text() and editor.apply_proposal_button.isEnabled()
    editor.apply_proposal_button.click()
    project = window.document.project
    assert project.layout == (1, 0) and project.return_sprocket is not None
    assert editor.choice.currentData() == "1+0" and drive_tabs(window) == ["Head drive"]
    editor.update_proposal()
    assert not editor.apply_proposal_button.isEnabled()  # the project has the proposed layout
    window.undo_action.trigger()
    assert window.document.project.layout == (1, 1)


def test_a_head_only_layout_shows_no_tail_pickers(qtbot, make_window, example):
    """A 1+0 conveyor picks nothing at its tail: stage 1 shows no tail rows (they read
    "none fits"); going to 1+1 brings them back."""
    from afc_studio import paths
    from afc_studio.project import load_project

    window = make_window(load_project(paths.example_project().parent / "sgb620-40t-single-drive.afc"))
    stage1 = window.stage1
    stage1.update_selection()
    for part, combo in stage1.pickers.items():
        tail = part.startswith("tail.")
        assert combo.isHidden() is tail and stage1.picker_labels[part].isHidden() is tail, part
        if not tail:
            assert "none fits" not in combo.itemText(0), part
    choose_layout(window, 1, 1)
    stage1.update_selection()
    assert not any(combo.isHidden() for combo in stage1.pickers.values())
