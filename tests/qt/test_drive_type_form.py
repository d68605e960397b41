"""Stage 2's drive tab: the drive type and its converter settings, as a user sets them."""

from __future__ import annotations

from PySide6.QtWidgets import QComboBox


def test_a_converter_drive_is_chosen_and_runs(qtbot, make_window, short_project):
    window = make_window(short_project)
    for drive in (0, 1):  # each with the converter's defaults: speed control of its own
        combo = window.findChild(QComboBox, f"drives[{drive}].drive_type")
        assert combo is not None
        assert [combo.itemData(i) for i in range(combo.count())] == ["dol", "vfd", "cst"]
        combo.setCurrentIndex(combo.findData("vfd"))
    assert [d.drive_type for d in window.document.project.drives] == ["vfd", "vfd"]
    stage2 = window.stage2
    stage2.scenarios.select("start-pretension-190")
    with qtbot.waitSignal(stage2.run_ended, timeout=90_000) as ended:
        stage2.run()
    result = ended.args[0].result
    assert "head_speed_reference" in result.signals and "head_coupler_torque" not in result.signals


def test_stage_2_shows_the_coupler_fill_control_and_edits_it(qtbot, make_window, short_project):
    from PySide6.QtWidgets import QCheckBox, QLineEdit

    window = make_window(short_project)
    # The example's couplers are fill-controlled: the optional part is on, its fields editable.
    check = window.findChild(QCheckBox, "drives[0].coupler.control?")
    assert check is not None and check.isChecked()
    for field in ("control.fill_rate_per_s", "control.drain_rate_per_s", "control.limit_pct",
                  "control.drain_delay_s", "control.refill_delay_s", "flow_time_constant_s"):
        assert window.findChild(QLineEdit, f"drives[0].coupler.{field}") is not None, field
    editor = window.findChild(QLineEdit, "drives[0].coupler.control.limit_pct")
    editor.setText("95")
    editor.textEdited.emit("95")
    assert window.document.project.drives[0].coupler.control.limit_pct == 95.0
