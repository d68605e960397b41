"""Runs kept with their design: save and reopen, a rename, stale runs, File ▸ New, examples."""

from __future__ import annotations

import numpy as np
from PySide6.QtCore import Qt
from PySide6.QtTest import QTest
from PySide6.QtWidgets import QFileDialog, QInputDialog, QLineEdit, QMessageBox

from afc_studio import paths
from afc_studio.project import load_project
from afc_studio.qt.main_window import NOT_STARTED
from afc_studio.qt.run_store import sidecar_path

SCENARIO = "start-pretension-190"


def run(qtbot, window, scenario: str):
    window.stage2.scenarios.select(scenario)
    window.stage2.playback.setValue(0.0)
    with qtbot.waitSignal(window.controller.finished, timeout=60_000) as finished:
        window.stage2.run()
    return finished.args[0]


def _compared_names(window) -> list[str]:
    items = window.stage3.compare_list
    return [items.item(i).data(Qt.ItemDataRole.UserRole) for i in range(items.count())]


def test_runs_survive_save_and_reopen_with_their_time_series(qtbot, make_window, short_project, tmp_path,
                                                             monkeypatch):
    window = make_window(short_project)
    first = run(qtbot, window, SCENARIO)
    window.session.keep_series = True
    target = tmp_path / "kept runs.afc"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(target), ""))
    assert window.files.save()
    assert sidecar_path(target).is_file()
    saved = load_project(target)
    assert [r.scenario for r in saved.kept_runs] == [SCENARIO]
    # A real summary: the chain runs (its couplers fill over 10 s, so 12 s end short of full speed).
    assert saved.kept_runs[0].summary["steady"]["chain_speed_m_s"] > 0.5
    assert saved.stage_states is not None and saved.stage_states[1] == "done"
    time, tension, store = first.result.time.copy(), first.result["tension"], first.result.path
    window.close()
    assert not store.exists()  # the session's own store is freed with the window

    again = make_window(saved, target)
    assert again.session.stage_states()[1] == "done" and again.session.stage_states()[2] == "done"
    restored = again.session.runs[SCENARIO]
    np.testing.assert_array_equal(restored.result.time, time)
    np.testing.assert_array_equal(restored.result["tension"], tension)
    assert SCENARIO in _compared_names(again)
    assert again.stage2.plots.run_label.startswith(SCENARIO)  # stage 2 shows the last run
    assert again.stage3.current_run is restored


def test_without_time_series_the_summaries_are_kept(qtbot, make_window, short_project, tmp_path):
    window = make_window(short_project)
    run(qtbot, window, SCENARIO)
    target = tmp_path / "summaries.afc"
    assert window.files._write(target)
    assert not sidecar_path(target).exists()
    window.close()
    again = make_window(load_project(target), target)
    assert SCENARIO not in again.session.runs
    assert again.session.saved_summaries()[SCENARIO]["steady"]["chain_speed_m_s"] > 0.5
    assert SCENARIO in _compared_names(again)
    again.stage3.compare_list.item(0).setCheckState(Qt.CheckState.Checked)
    assert again.stage3.compare_table.columnCount() == 2


def test_a_renamed_scenarios_run_follows_and_an_edit_marks_it_stale(qtbot, make_window, short_project,
                                                                   monkeypatch):
    window = make_window(short_project)
    run(qtbot, window, SCENARIO)
    window.stage2.scenarios.select(SCENARIO)
    monkeypatch.setattr(QInputDialog, "getText", lambda *a, **k: ("renamed start", True))
    window.stage2.scenarios.rename()
    assert set(window.session.runs) == {"renamed start"}
    assert window.session.current_name == "renamed start"
    assert "renamed start" in _compared_names(window)
    assert not window.session.is_stale("renamed start")
    window.document.undo_stack.undo()
    assert set(window.session.runs) == {SCENARIO}
    index = [s.name for s in window.document.project.scenarios].index(SCENARIO)
    window.document.set_value(("scenarios", index, "pretension_kN"), 150.0, "pretension")
    assert window.session.is_stale(SCENARIO)
    assert "out of date" in window.stage3.compare_list.item(0).text()


def test_new_clears_stage_2(qtbot, make_window, short_project):
    window = make_window(short_project)
    run(qtbot, window, SCENARIO)
    assert "Finished" in window.stage2.status.text()
    # A run of milliseconds (this one, about 5 ms) says so, not "0.00 s of computing".
    assert "(0.00 s of computing)" not in window.stage2.status.text()
    window.stage2.volumes_edit.setText("r28")
    window.stage2._apply_volumes()
    window.files.new_project()
    stage2 = window.stage2
    assert stage2.status.text() == "Choose a scenario and press Run."
    assert stage2.plots.run_label == "" and stage2.plots.samples_received == 0
    assert stage2.volumes_edit.text() == ""
    assert all(len(c.getData()[0] or []) == 0 for c in stage2.plots._curves.values())
    assert window.session.stage_states() == [NOT_STARTED] * 3


def test_the_installed_example_is_saved_as_a_new_file(qtbot, make_window, tmp_path, monkeypatch):
    example = paths.example_project()
    window = make_window(load_project(example), example)
    before = example.read_bytes()
    target = tmp_path / "my copy.afc"
    asked = []
    monkeypatch.setattr(QFileDialog, "getSaveFileName",
                        lambda _parent, _caption, start, *a, **k: (asked.append(start), (str(target), ""))[1])
    assert window.files.save()
    assert asked and not asked[0].startswith(str(paths.resources_dir()))
    assert target.is_file() and example.read_bytes() == before
    monkeypatch.setattr(QMessageBox, "warning", lambda *a, **k: QMessageBox.StandardButton.Ok)
    assert not window.files._write(example)
    assert example.read_bytes() == before


def test_project_properties_edit_the_report_metadata(qtbot, make_window, example, type_text):
    from afc_studio.qt.project_properties import ProjectPropertiesDialog

    window = make_window(example)
    dialog = ProjectPropertiesDialog(window.document, window)
    qtbot.addWidget(dialog)
    editor = dialog.info_form.editors["customer"]
    assert editor.label.text() == "Customer"  # the description, never the field name
    assert dialog.info_form.editors["checked_by"].label.text() == "Checked by"
    type_text(dialog, "info.customer", "Shendong Coal")
    QTest.keyClick(dialog.findChild(QLineEdit, "info.customer"), Qt.Key.Key_Return)
    assert window.document.project.info.customer == "Shendong Coal"
    window.document.undo_stack.undo()
    assert window.document.project.info.customer == ""
