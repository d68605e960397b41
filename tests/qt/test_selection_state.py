"""Issue 25 through the GUI: a 2+1 selection whose drives agree in chain speed and share the
load as designed, the user's choices in the selection kept by the document (saved, undone,
replaced on Open and New, not made by a reference conveyor, kept through a language switch), and
stage states that follow their own inputs only."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt

from afc_studio.design.checks import SPEED_SPREAD_LIMIT, no_load_chain_speed_m_s
from afc_studio.project import load_project
from afc_studio.project.model import Project
from afc_studio.qt.main_window import DONE, NOT_STARTED, OUT_OF_DATE

SCENARIO = "start-pretension-190"


def choose_layout(window, heads: int, tails: int) -> None:
    editor = window.stage1.layout_editor
    index = editor.choice.findData(f"{heads}+{tails}")
    editor.choice.setCurrentIndex(index)
    editor.choice.activated.emit(index)


def use_components(window) -> None:
    """What *Use these components in the project* does once the selection has been drawn."""
    window.stage1.update_selection()  # the debounce timer's work, at once
    assert window.stage1.apply_button.isEnabled()
    window.stage1.apply_button.click()


def pick(window, part: str, name: str) -> None:
    """Choose catalog item ``name`` for ``part`` in its picker, as a user does."""
    combo = window.stage1.pickers[part]
    window.stage1.update_selection()  # the pickers list the catalog once a selection is drawn
    window.stage1.fitting_only.setChecked(False)
    index = combo.findData(name)
    assert index > 0, name
    combo.setCurrentIndex(index)
    combo.activated.emit(index)


def spread_check(window):
    return next(c for c in window.stage1.checks if c.name == "Spread of the drives' no-load chain speeds")


def test_the_2_plus_1_selection_matches_its_drives_and_runs_as_designed(
        qtbot, make_window, type_text, example):
    window = make_window(example)
    type_text(window, "conveyor.conveying_length_m", "350")
    type_text(window, "objectives.min_capacity_t_h", "3000")
    use_components(window)
    choose_layout(window, 2, 1)  # the layout editor selects every drive again
    use_components(window)
    project = window.document.project
    assert project.layout == (2, 1)
    speeds = [no_load_chain_speed_m_s(d) for d in project.drives]
    assert max(speeds) / min(speeds) - 1 <= SPEED_SPREAD_LIMIT
    assert len({d.gearbox.total_ratio for d in project.drives}) == 1  # one ratio, one sprocket radius
    check = spread_check(window)
    assert check.passed and "Head 1" in check.detail and "Tail" in check.detail
    # Its run: every motor within 0–100 % of rated, each drive's share within 5 points of the split.
    data = project.model_dump()
    start = next(s for s in data["scenarios"] if s["name"] == SCENARIO)
    start["duration_s"] = 40.0
    window.document.replace(Project.model_validate(data), "shorter")
    window.stage2.scenarios.select(SCENARIO)
    window.stage2.playback.setValue(0.0)
    with qtbot.waitSignal(window.controller.finished, timeout=180_000) as finished:
        window.stage2.run()
    steady = finished.args[0].summary.steady
    assert all(0 <= pct <= 100 for pct in steady.motor_power_pct_rated), steady.motor_power_pct_rated
    total = sum(steady.motor_power_kW)
    for kw, share in zip(steady.motor_power_kW, project.drive_shares(), strict=True):
        assert abs(100 * kw / total - 100 * share) <= 5.0
    checks = {c.name: c for c in finished.args[0].checks}
    for name in ("Head 1", "Head 2", "Tail"):
        assert checks[f"{name} motor utilisation"].passed and checks[f"{name} load share"].passed


def test_drives_of_different_speeds_fail_stage_1_naming_them(make_window, example):
    window = make_window(example)
    # Ratio 28.39 at the head, 23.13 at the tail, one sprocket size: 23 % apart.
    for part, name in (("head.gearbox", "PKPL-65Z"), ("tail.gearbox", "PKPL-65ZB"),
                       ("head.sprocket", "42x146-T6"), ("tail.sprocket", "42x146-T6")):
        pick(window, part, name)
    use_components(window)
    check = spread_check(window)
    assert not check.passed
    head, tail = (no_load_chain_speed_m_s(d) for d in window.document.project.drives)
    assert check.value == pytest.approx(100 * (tail / head - 1))
    assert f"Head {head:.3f} m/s" in check.detail and f"Tail {tail:.3f} m/s" in check.detail
    assert "Spread of the drives' no-load chain speeds" in window.navigator.item(0).toolTip()
    # The gearbox's reason says no choice lets the drives agree.
    assert "the drives' no-load chain speeds do not agree within 1 %" in \
        window.stage1.selection.drives[0].gearbox.reason


def test_a_choice_lives_in_the_project_saved_undone_and_replaced(make_window, example, tmp_path):
    window = make_window(example)
    pick(window, "chain", "48x152 twin C")
    assert window.document.project.selection_choices == {"chain": "48x152 twin C"}
    window.stage1.update_selection()
    assert window.stage1.selection.chain.name == "48x152 twin C"
    assert window.stage1.pickers["chain"].currentData() == "48x152 twin C"
    window.undo_action.trigger()  # undo: no choice, the picker automatic again
    assert window.document.project.selection_choices == {}
    window.stage1.update_selection()
    assert window.stage1.pickers["chain"].currentData() is None
    assert window.stage1.selection.chain.name != "48x152 twin C"
    window.redo_action.trigger()
    path = tmp_path / "chosen.afc"
    assert window.files._write(path)
    assert load_project(path).selection_choices == {"chain": "48x152 twin C"}
    # Open another project: its own choices (none), not the last one's.
    assert window.files.open_path(_saved(example, tmp_path / "other.afc"), confirm=False)
    assert window.document.project.selection_choices == {}
    window.stage1.update_selection()
    assert window.stage1.pickers["chain"].currentData() is None
    window.files.open_path(path, confirm=False)  # and back: the choice comes with its file
    window.stage1.update_selection()
    assert window.stage1.pickers["chain"].currentData() == "48x152 twin C"
    window.document.undo_stack.setClean()
    window.files.new_project()
    assert window.document.project.selection_choices == {}
    window.stage1.update_selection()
    assert window.stage1.pickers["chain"].currentData() is None


def _saved(project: Project, path):
    from afc_studio.project import save_project

    save_project(project, path)
    return path


def test_a_reference_conveyor_is_no_choice_of_the_user(make_window, example):
    window = make_window(example)
    catalog = window.tools.catalog()
    reference = catalog.get("conveyors", "SGZ1400/4800")
    window.stage1.apply_reference(reference)
    project = window.document.project
    assert project.selection_choices == {} and project.chain.name == reference.chain
    window.stage1.update_selection()
    assert window.stage1.pickers["chain"].currentData() is None  # automatic, not "chosen by the user"
    assert not window.stage1.selection.chain.overridden
    assert window.stage_states()[0] == DONE  # the reference is a complete design
    window.undo_action.trigger()  # back to the example: nothing of the reference proposed
    window.stage1.update_selection()
    picks = [p.name for p in window.stage1.selection.picks()]
    assert reference.chain not in picks and reference.motor not in picks
    assert not any(p.overridden for p in window.stage1.selection.picks())


def test_a_language_switch_keeps_the_choices_and_the_study_states(make_window, example):
    window = make_window(example)
    pick(window, "head.motor", "YBSS-1200")
    window.study_page._basis = _study_basis(window)  # as a finished study leaves it
    window.update_states()
    assert window.navigator.item(3).data(Qt.ItemDataRole.UserRole) == DONE
    assert window.retranslate_ui()
    assert window.document.project.selection_choices == {"head.motor": "YBSS-1200"}
    window.stage1.update_selection()
    assert window.stage1.pickers["head.motor"].currentData() == "YBSS-1200"
    assert window.study_page.state() == DONE
    assert window.navigator.item(3).data(Qt.ItemDataRole.UserRole) == DONE


def _study_basis(window):
    from afc_studio.qt.study_page import study_basis

    project = window.document.project
    return study_basis(project, project.studies[0].name if project.studies else "")


def test_a_study_is_no_input_of_a_run_and_a_run_state_follows_its_inputs(make_window, example):
    window = make_window(example)
    session = window.session
    from afc_studio.qt.session import run_basis

    session.run_basis = run_basis(window.document.project)
    assert session.stage_states()[1] == DONE
    data = window.document.project.model_dump()
    data["studies"] = []  # any edit of the studies
    data["selection_choices"] = {"chain": "48x152 twin C"}
    window.document.replace(Project.model_validate(data), "studies and a choice")
    assert session.stage_states()[1] == DONE  # neither is simulated
    assert session.stage_states()[0] == OUT_OF_DATE  # a choice is an input of the selection
    window.document.set_value(("scenarios", 1, "pretension_kN"), 180.0, "pretension")
    assert session.stage_states()[1] == OUT_OF_DATE
    assert NOT_STARTED not in session.stage_states()[:2]


def run(qtbot, window, scenario: str):
    window.navigator.setCurrentRow(1)
    window.stage2.scenarios.select(scenario)
    window.stage2.playback.setValue(0.0)
    with qtbot.waitSignal(window.controller.finished, timeout=180_000) as finished:
        window.stage2.run()
    return finished.args[0]


def test_stage_2_shows_the_selected_scenarios_run_and_stage_3_its_failures(qtbot, make_window, short_project):
    window = make_window(short_project)
    first = run(qtbot, window, "start-pretension-190")
    run(qtbot, window, "start-pretension-200")
    stage2 = window.stage2
    stage2.scenarios.select("start-pretension-190")
    assert stage2.plots.run_label.startswith("start-pretension-190")
    assert stage2.last_result is first.result
    stage2.scenarios.select("jam-with-couplers")  # no run yet: nothing of another run shown
    assert stage2.plots.run_label == "" and stage2.last_result is None
    window.session.choose("start-pretension-190")
    window.update_states()
    failed = [c for c in window.session.current_run.checks if not c.passed]
    assert failed  # the example's drives give 2291 t/h of the 2500 t/h required, among others
    item = window.navigator.item(2)
    assert f"done with {len(failed)} failure" in item.text()
    assert window.stage3.check_text(failed[0].name) in item.toolTip()


def test_after_a_reference_conveyor_a_run_leaves_stage_2_done(qtbot, make_window, example):
    window = make_window(example)
    window.stage1.apply_reference(window.tools.catalog().get("conveyors", "SGB420/40"))
    data = window.document.project.model_dump()
    data["scenarios"][0]["duration_s"] = 12.0
    window.document.replace(Project.model_validate(data), "shorter")
    run(qtbot, window, data["scenarios"][0]["name"])
    assert window.stage_states()[:2] == [DONE, DONE]


def test_a_runs_hash_leaves_out_studies_and_choices_and_keeps_the_old_files_hashes(example):
    import hashlib
    import json

    from afc_studio.qt.run_store import inputs_hash

    plain = example.model_copy(update={"studies": []})
    # The hash as versions before issue 25 computed it, for a project without studies.
    old = plain.model_dump(mode="json", exclude={"objectives", "compared_runs", "name", "notes",
                                                 "stage_states", "info", "kept_runs", "scenarios",
                                                 "selection_choices"})
    old["scenario"] = plain.scenarios[1].model_dump(mode="json", exclude={"name", "description"})
    expected = hashlib.sha256(json.dumps(old, sort_keys=True).encode("utf-8")).hexdigest()
    assert inputs_hash(plain, SCENARIO) == expected
    changed = plain.model_copy(update={"studies": example.studies, "selection_choices": {"chain": "x"}})
    assert inputs_hash(changed, SCENARIO) == expected  # neither is simulated: the run stays current
