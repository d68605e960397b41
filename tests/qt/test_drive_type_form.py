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


def _placed_plots(stage2) -> list:
    grid = stage2.plot_grid
    return [grid.itemAt(i).widget() for i in range(grid.count())]


def test_converter_and_cst_drives_show_no_coupler_plot_or_couplers_box(qtbot, make_window):
    """Neither a VFD nor a CST drive has a fluid coupler: stage 2 lays out no coupler-speed
    plot for them and its scenario form no 'couplers fitted' box; the coupled example has both."""
    from afc_studio import paths
    from afc_studio.project import load_project

    examples = paths.example_project().parent
    for name, couplers in (("sgz1000-2000-vfd.afc", False), ("sgz1000-2000-cst.afc", False),
                           ("sgz1000-2000.afc", True)):
        window = make_window(load_project(examples / name))
        stage2 = window.stage2
        assert (stage2.plots.coupler in _placed_plots(stage2)) is couplers, name
        assert stage2.plots.speed in _placed_plots(stage2)
        box = stage2.scenario_editor.editors["couplers"]
        assert (not box.editor.isHidden()) is couplers and (not box.label.isHidden()) is couplers, name
    # A drive made direct on line again brings both back.
    combo = window.findChild(QComboBox, "drives[0].drive_type")
    combo.setCurrentIndex(combo.findData("vfd"))
    other = window.findChild(QComboBox, "drives[1].drive_type")
    other.setCurrentIndex(other.findData("cst"))
    assert stage2.plots.coupler not in _placed_plots(stage2) and box.editor.isHidden()
    combo.setCurrentIndex(combo.findData("dol"))
    assert stage2.plots.coupler in _placed_plots(stage2) and not box.editor.isHidden()
