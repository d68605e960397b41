"""Result stores opened as runs in stage 3: a recorded hour and a stored run evaluated like a
run (figures, fatigue, comparison), refused with a message naming what differs, saved with the
project and back when it is reopened."""

from __future__ import annotations

import json

import h5py
import numpy as np
import pytest
from PySide6.QtWidgets import QFileDialog, QMessageBox

from afc_studio.engine.store import put_text
from afc_studio.project import load_project
from afc_studio.qt.run_store import sidecar_path

HOUR = "recorded: shift-2026-12-23"


def open_store(qtbot, window, path, monkeypatch) -> None:
    """File ▸ Open Recording or Stored Run… with ``path`` chosen in the dialog."""
    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *a, **k: (str(path), ""))
    window.open_stored()
    qtbot.waitUntil(lambda: not window.session.opening.running, timeout=60_000)


def test_a_recorded_hour_is_evaluated_in_stage_3_and_saved_with_the_project(
        qtbot, make_window, example, recorded_hour, tmp_path, monkeypatch):
    window = make_window(example)
    open_store(qtbot, window, recorded_hour, monkeypatch)
    assert window.pages.currentWidget() is window.stage3
    stage3, run = window.stage3, window.session.runs[HOUR]
    assert stage3.current_run is run and stage3.run_choice.currentText() == HOUR
    assert run.error is None and run.result.duration == pytest.approx(3600.0)
    # Its figures: the checks, the envelope of its (estimated) tension, the fatigue of its duty.
    headline = stage3.headline.text()
    assert headline.startswith(f"{HOUR}: ") and "checks pass" in headline
    assert "monitor recording (opc.tcp://face-7.example:4840 from 2026-12-23T06:00:00+08:00)" in headline
    assert stage3.table.rowCount() == len(run.checks) > 0
    fatigue = next(c for c in run.checks if c.name == "Chain fatigue life")
    assert fatigue.applicable and fatigue.value == run.summary.fatigue.life_hours_min
    damage = np.asarray(run.summary.fatigue.damage_per_hour_by_element)
    assert damage.max() > 0 and run.spectrum is not None
    shown = stage3.fatigue.damage_curve.getData()[1]  # on a log axis: log10 of the damage
    np.testing.assert_allclose(10.0 ** shown, np.where(damage > 0, damage, np.nan))
    top = stage3.env_max.getData()[1]
    np.testing.assert_allclose(top, np.max(run.result["tension"], axis=0))
    items = [stage3.compare_list.item(i).text() for i in range(stage3.compare_list.count())]
    assert items == [f"{HOUR}  (monitor recording; this session)"]
    assert stage3.compare_table.horizontalHeaderItem(1).text() == HOUR
    assert not window.session.is_stale(HOUR)
    assert window.session.stage_states()[1] == "not started"  # no run of stage 2

    target = tmp_path / "face 7.afc"
    assert window.files._write(target)  # the recording's series go into the sidecar
    assert sidecar_path(target).is_file()
    saved = load_project(target)
    assert [(r.scenario, r.started, r.series) for r in saved.kept_runs] == [
        (HOUR, "2026-12-23T06:00:00+08:00", True)]
    summary, tension = run.summary, run.result["tension"]
    window.close()
    assert recorded_hour.is_file()  # the user's file is read, never removed

    again = make_window(saved, target)
    back = again.session.runs[HOUR]
    assert again.stage3.current_run is back and back.result.path == sidecar_path(target)
    np.testing.assert_array_equal(back.result["tension"], tension)
    assert back.summary.fatigue.life_hours_min == pytest.approx(summary.fatigue.life_hours_min)
    assert "monitor recording" in again.stage3.headline.text()


def test_a_stored_run_and_a_rewritten_recording_sit_side_by_side(
        qtbot, make_window, example, stored_start, recorded_start, monkeypatch):
    window = make_window(example)
    open_store(qtbot, window, stored_start, monkeypatch)
    open_store(qtbot, window, recorded_start, monkeypatch)
    runs = window.session.runs
    assert list(runs) == ["stored: start-190", "recorded: start-2026-12-23"]
    assert window.session.current_name == "recorded: start-2026-12-23"
    window.stage3.run_choice.setCurrentText("stored: start-190")
    assert "A stored run of scenario start-pretension-190" in window.stage3.headline.text()
    # The same run twice: the same figures, compared in two columns.
    table = window.stage3.compare_table
    assert table.columnCount() == 3
    assert all(table.item(row, 1).text() == table.item(row, 2).text() for row in range(table.rowCount()))


@pytest.mark.parametrize("change, expected", [
    ("drives", "drives head, tail in the project, head in the recording"),
    ("volumes", "20 control volumes in the project, 40 in the recording"),
    ("incomplete", "incomplete result store"),
    ("not a store", "not a result store of AFC Studio"),
])
def test_a_store_that_does_not_fit_is_refused_naming_the_file(
        qtbot, make_window, example, recorded_start, tmp_path, monkeypatch, change, expected):
    path = tmp_path / "other.h5"
    path.write_bytes(recorded_start.read_bytes())
    with h5py.File(path, "r+") as handle:
        meta = json.loads(handle.attrs["meta"].decode("utf-8"))
        if change == "drives":
            meta["drives"] = ["head"]
        elif change == "volumes":
            data = handle["signals/tension"][:]
            del handle["signals/tension"]
            handle["signals"].create_dataset("tension", data=np.repeat(data, 2, axis=1),
                                             chunks=(64, 40), fletcher32=True)
            put_text(handle["signals/tension"].attrs, "unit", "kN")
            put_text(handle["signals/tension"].attrs, "description", "")
        elif change == "incomplete":
            handle.attrs["complete"] = False
        else:
            put_text(handle.attrs, "format", "something else")
        put_text(handle.attrs, "meta", json.dumps(meta))
    shown = []
    monkeypatch.setattr(QMessageBox, "warning", lambda _parent, _title, text: shown.append(text))
    window = make_window(example)
    open_store(qtbot, window, path, monkeypatch)
    qtbot.waitUntil(lambda: bool(shown))
    assert str(path) in shown[0] and expected in shown[0]
    assert not window.session.runs


def test_the_report_names_the_recording(qtbot, make_window, example, recorded_start, tmp_path, monkeypatch):
    window = make_window(example)
    open_store(qtbot, window, recorded_start, monkeypatch)
    target = tmp_path / "report.html"
    with qtbot.waitSignal(window.report_finished, timeout=120_000):
        window.exports.write_report_in_background(str(target))
    text = target.read_text(encoding="utf-8")
    assert "Monitor recording “recorded: start-2026-12-23”" in text
    assert "opc.tcp://face-7.example:4840" in text


def test_a_recorded_hour_is_a_calibration_target_and_a_fit_runs(make_window, example, recorded_hour,
                                                                 qtbot, monkeypatch):
    """Calibrate ▸ Import measured…: the recording's signals are the columns, the recorded head
    power becomes a series target of the shift and one parameter is fitted to it (n = 20)."""
    from afc_studio.project.model import Project
    from afc_studio.qt.measured_dialog import MeasuredDialog

    data = example.model_dump()
    data["scenarios"] = [dict(s, duration_s=60.0, output_interval_s=1.0)
                         for s in data["scenarios"] if s["name"] == "shift"]
    data["friction"]["loaded"]["sliding"] *= 0.9  # off by 10 %: what the recording puts right
    data["friction"]["loaded"]["static"] = 1.25 * data["friction"]["loaded"]["sliding"]
    window = make_window(Project.model_validate(data))
    page = window.show_calibrate()
    page.parent().stage1.update_selection()  # stage 1's first selection done before the fit
    page.new_calibration()
    page.add_parameter("friction.loaded.sliding")
    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *a, **k: (str(recorded_hour), ""))
    offered = {}

    def accept(dialog: MeasuredDialog) -> bool:
        table = dialog.table
        offered["columns"] = {table.item(r, 1).text(): table.cellWidget(r, 0).isChecked()
                              for r in range(table.rowCount())}
        offered["units"] = {table.item(r, 1).text(): table.cellWidget(r, 4).currentText()
                            for r in range(table.rowCount())}
        for row in range(table.rowCount()):  # the head motor's power alone, within 2 kW
            table.cellWidget(row, 0).setChecked(table.item(row, 1).text() == "head_motor_power")
            table.cellWidget(row, 5).setValue(2.0)
        dialog.start.setValue(20.0)
        dialog.end.setValue(60.0)
        dialog.samples.setValue(5)
        return True

    monkeypatch.setattr(MeasuredDialog, "exec", accept)
    page.import_measured()
    columns = offered["columns"]
    assert columns["head_motor_power"] and columns["tail_motor_speed"]  # the model's signals
    assert not columns["estimated_head_motor_power"]  # the estimate is offered, not ticked
    assert "tension" not in columns and offered["units"]["head_motor_power"] == "kW"
    target = page.targets.targets[-1]
    assert target.kind == "series" and target.file.endswith("shift-2026-12-23.h5")
    assert target.time_column == "time_s" and target.scenario == "shift"
    assert [(c.column, c.signal, c.unit) for c in target.columns] == [
        ("head_motor_power", "head_motor_power", "kW")]
    before = window.document.project.friction.loaded.sliding
    page.max_iterations.setValue(4)
    with qtbot.waitSignal(page.fit_ended, timeout=120_000) as ended:
        page.run_button.click()
    fit = ended.args[0]
    assert fit is not None and page.result.residuals.rowCount() == 1
    fitted = fit.result.parameters[0].value
    # The recording was made with the example's friction: the fit moves toward it.
    assert abs(fitted - example.friction.loaded.sliding) < 0.5 * abs(before - example.friction.loaded.sliding)
