"""Stage 3 comparison kept in the project, design schemes and the catalog window."""

from __future__ import annotations

import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QDialog, QInputDialog, QLineEdit, QMessageBox

from afc_studio.project import load_project, save_project
from afc_studio.qt.catalog_window import CatalogWindow, RecordDialog
from afc_studio.qt.main_window import NOT_STARTED


def run(qtbot, window, scenario: str):
    window.stage2.scenarios.select(scenario)
    window.stage2.playback.setValue(0.0)
    with qtbot.waitSignal(window.controller.finished, timeout=60_000) as finished:
        window.stage2.run()
    return finished.args[0]


def test_compare_runs_and_keep_them_in_the_project(qtbot, make_window, short_project, tmp_path):
    window = make_window(short_project)
    run(qtbot, window, "start-pretension-0")
    last = run(qtbot, window, "start-pretension-200")
    stage3 = window.stage3
    names = {
        stage3.compare_list.item(i).data(Qt.ItemDataRole.UserRole) for i in range(stage3.compare_list.count())
    }
    assert names == {"start-pretension-0", "start-pretension-200"}
    for i in range(stage3.compare_list.count()):
        stage3.compare_list.item(i).setCheckState(Qt.CheckState.Checked)
    assert len(stage3._overlay_curves) == 2
    assert stage3.compare_table.columnCount() == 3  # the figure names, then one column per run
    stage3.keep_comparison()
    kept = window.document.project.compared_runs
    assert set(kept) == names
    # The run's own summary (a 12 s run is still running up: its speed is no steady design figure).
    speed = kept["start-pretension-200"]["steady"]["chain_speed_m_s"]
    assert speed > 0 and speed == pytest.approx(last.summary.steady.chain_speed_m_s)
    path = tmp_path / "compared.afc"
    save_project(window.document.project, path)
    reopened = make_window(load_project(path), path)
    assert set(reopened.document.project.compared_runs) == names
    # Without this session's results the kept summaries still fill the comparison table.
    assert reopened.stage3.compare_table.columnCount() == 3
    assert reopened.stage3.compare_table.item(2, 1).text() != "—"
    window.undo_action.trigger()
    assert window.document.project.compared_runs == {}


def test_save_design_as_scheme(qtbot, make_window, short_project, monkeypatch):
    window = make_window(short_project)
    window.stage1.update_selection()
    run(qtbot, window, "start-pretension-190")
    monkeypatch.setattr(QInputDialog, "getText", lambda *a, **k: ("SGZ test scheme", True))
    window.tools.save_scheme()
    scheme = window.tools.catalog().get("schemes", "SGZ test scheme")
    assert scheme.key_figures["power_demand_kW"] > 0
    assert any(k.startswith("run_steady_chain_speed") for k in scheme.key_figures)
    assert window.tools.catalog().load_scheme("SGZ test scheme") == window.document.project
    monkeypatch.setattr(QMessageBox, "question", lambda *a: QMessageBox.StandardButton.Yes)
    window.tools.save_scheme()  # same name: replaced after asking
    assert [s.name for s in window.tools.catalog().list("schemes")] == ["SGZ test scheme"]


def test_catalog_window_adds_edits_and_rejects_bad_records(qtbot, make_window, example, monkeypatch):
    window = make_window(example)
    catalog_window = CatalogWindow(window.tools.catalog, window)
    qtbot.addWidget(catalog_window)
    catalog_window.tabs.setCurrentIndex(list(catalog_window.tables).index("motors"))
    motors = catalog_window.tables["motors"].rowCount()
    dialog = RecordDialog(window.tools.catalog(), "motors", None, catalog_window)
    values = {
        "name": "TEST-800",
        "rated_power_kW": "800",
        "line_voltage_V": "3300",
        "frequency_Hz": "50",
        "pole_pairs": "2",
        "rated_speed_rpm": "1485",
        "rated_torque_Nm": "5144",
        "breakdown_torque_ratio": "2.6",
        "starting_torque_ratio": "1.8",
        "efficiency": "0.95",
        "power_factor": "0.88",
        "rotor_inertia_kgm2": "20",
        "rotor_resistance_ohm": "0.07",
        "provenance": "test",
    }
    for name, text in values.items():
        dialog.findChild(QLineEdit, name).setText(text)
    dialog.findChild(QLineEdit, "rated_torque_Nm").setText("9000")
    dialog.save()
    assert dialog.result() != QDialog.DialogCode.Accepted
    assert "rated_torque_Nm = 9000" in dialog.message.text()
    dialog.findChild(QLineEdit, "rated_torque_Nm").setText("5144")
    dialog.save()
    assert dialog.result() == QDialog.DialogCode.Accepted
    catalog_window._changed()
    assert catalog_window.tables["motors"].rowCount() == motors + 1
    edit = RecordDialog(
        window.tools.catalog(), "motors", window.tools.catalog().get("motors", "TEST-800"), catalog_window
    )
    edit.findChild(QLineEdit, "rotor_inertia_kgm2").setText("22")
    edit.save()
    assert window.tools.catalog().get("motors", "TEST-800").rotor_inertia_kgm2 == 22.0
    # A single-speed motor shows empty low-speed fields; filled it becomes two-speed, cleared single again.
    low = {"low_speed_pole_pairs": "4", "low_speed_rpm": "740", "low_speed_power_kW": "400"}
    for texts, two_speed in ((low, True), (dict.fromkeys(low, ""), False)):
        edit = RecordDialog(
            window.tools.catalog(), "motors", window.tools.catalog().get("motors", "TEST-800"), catalog_window
        )
        for name, text in texts.items():
            assert edit.findChild(QLineEdit, name).text() == ("" if two_speed else low[name])
            edit.findChild(QLineEdit, name).setText(text)
        edit.save()
        assert window.tools.catalog().get("motors", "TEST-800").two_speed is two_speed
    catalog_window.filter_edit.setText("TEST-")
    assert catalog_window.tables["motors"].rowCount() == 1


def test_new_project_starts_stage_one_not_started(qtbot, make_window, example):
    window = make_window(example)
    window.files.new_project()
    assert window.document.project.name == "Untitled"
    assert window.document.path is None
    assert window.stage_states() == [NOT_STARTED, NOT_STARTED, NOT_STARTED]
    assert "Untitled (not saved yet)" in window.windowTitle()
    window.stage1.update_selection()
    window.stage1.apply_selection()
    assert window.stage_states()[0] == "done"


def test_gui_command_is_registered():
    from afc_studio.cli import build_parser

    args = build_parser().parse_args(["gui", "x.afc"])
    assert str(args.project) == "x.afc" and args.handler.__module__ == "afc_studio.cli.gui"


def test_every_catalog_kind_has_a_translated_title(qtbot, make_window):
    from afc_studio.catalog.records import KINDS
    from afc_studio.qt import preferences
    from afc_studio.qt.catalog_window import TITLES

    assert set(TITLES) == set(KINDS)
    window = make_window()
    try:
        preferences.install_language(preferences.CHINESE)
        catalog_window = CatalogWindow(window.tools.catalog, window)
        qtbot.addWidget(catalog_window)
        titles = [catalog_window.tabs.tabText(i) for i in range(catalog_window.tabs.count())]
        assert len(titles) == len(KINDS)
        assert titles[list(catalog_window.tables).index("tensioners")] == "张紧装置"
        assert not any(title.isascii() for title in titles), titles
        editor = RecordDialog(window.tools.catalog(), "tensioners", None, catalog_window)
        assert editor.windowTitle() == "添加：张紧装置"
        editor.deleteLater()
    finally:
        preferences.install_language(preferences.ENGLISH)


def test_catalog_csv_export_and_import_failures_show_a_message(qtbot, make_window, tmp_path, monkeypatch):
    import errno

    from PySide6.QtWidgets import QFileDialog

    from afc_studio.catalog import repository

    window = make_window()
    catalog_window = CatalogWindow(window.tools.catalog, window)
    qtbot.addWidget(catalog_window)
    warnings = []
    monkeypatch.setattr(QMessageBox, "warning", lambda _parent, title, text: warnings.append((title, text)))
    target = tmp_path / "motors.csv"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *_a, **_k: (str(target), ""))
    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *_a, **_k: (str(target), ""))

    def full(*_args, **_kwargs):
        raise OSError(errno.ENOSPC, "No space left on device", str(target))

    monkeypatch.setattr(repository.files, "write_csv", full)
    catalog_window.export_csv()
    assert warnings[-1][0] == "Export failed" and "No space left on device" in warnings[-1][1]
    assert not target.exists()

    def busy(*_args, **_kwargs):
        raise repository.CatalogBusyError("the catalog is busy: another program writes to it")

    monkeypatch.setattr(repository.files, "read_csv", busy)
    catalog_window.import_csv()
    assert warnings[-1][0] == "Import failed: nothing was changed" and "busy" in warnings[-1][1]
    monkeypatch.setattr(repository.files, "read_csv", lambda *_a, **_k: full())
    catalog_window.import_csv()
    assert "No space left on device" in warnings[-1][1] and len(warnings) == 3


def test_the_tension_envelope_is_the_history_s(qtbot, make_window, short_project):
    """Stage 3 draws each volume's extremes from the run's summary (computed online, not read
    back on the GUI thread): the same as the history's."""
    import numpy as np

    from afc_studio.evaluate.objectives import tension_envelope

    window = make_window(short_project)
    evaluated = run(qtbot, window, "start-pretension-200")
    top, bottom = tension_envelope(evaluated.result)
    np.testing.assert_allclose(window.stage3.env_max.getData()[1], top, rtol=1e-12)
    np.testing.assert_allclose(window.stage3.env_min.getData()[1], bottom, rtol=1e-12)


def test_a_long_run_name_in_the_compare_header_is_cut_at_its_end(qtbot, make_window, short_project):
    window = make_window(short_project)
    run(qtbot, window, "start-pretension-200")
    stage3 = window.stage3
    stage3.compare_list.item(0).setCheckState(Qt.CheckState.Checked)
    table = stage3.compare_table
    header = table.horizontalHeader()
    name = table.horizontalHeaderItem(1).text()
    assert name == "start-pretension-200" and table.horizontalHeaderItem(1).toolTip() == name
    # A column too narrow for the name cuts it at the end ("start-pre…"), never clips a centred
    # name at both ends ("art-pretension").
    assert header.textElideMode() == Qt.TextElideMode.ElideRight
