"""The Calibrate page on real widgets: definition, a small fit on the task runner, cancel,
apply and undo, saving in the project, measured series overlaid on the plots."""

from __future__ import annotations

import pytest
from PySide6.QtCore import QTimer
from PySide6.QtGui import QKeySequence

from afc_studio.project.model import Project
from afc_studio.qt.calibrate_inputs import FIGURES, ParameterPicker, TargetDialog
from afc_studio.qt.measured_dialog import MeasuredDialog

SCENARIO = "start-pretension-190"
PATH = "friction.loaded.sliding"


def _one_scenario(example: Project, duration_s: float) -> Project:
    """The example (n = 20) with only the 190 kN start, cut to ``duration_s``."""
    data = example.model_dump()
    data["scenarios"] = [s for s in data["scenarios"] if s["name"] == SCENARIO]
    data["scenarios"][0]["duration_s"] = duration_s
    return Project.model_validate(data)


@pytest.fixture(autouse=True, scope="module")
def _engine_loaded() -> None:
    """The engine's compiled code and the catalog's modules loaded before a window opens:
    stage 1 opens the catalog just after the window shows, and importing its modules on
    the GUI thread while the fit computes would take longer than a small fit does (a
    one-time cost of the first seconds after start, not of the fit)."""
    import alembic.context  # noqa: F401

    import afc_studio.catalog.repository  # noqa: F401
    from afc_studio import paths
    from afc_studio.engine.simulation import simulate
    from afc_studio.project import load_project

    simulate(_one_scenario(load_project(paths.example_project()), 1.0))


def _legend(widget) -> list[str]:
    return [label.text for _sample, label in widget.getPlotItem().legend.items]


def _define(page, qtbot, value: float, tolerance: float) -> None:
    """Stage 1's first catalog selection done (it runs on the GUI thread just after the
    window shows, importing and opening the catalog: longer than a small fit takes); a new
    calibration: the loaded run's sliding friction picked from the tree, the head
    motor's steady power (share of rated) as target, entered through the dialogs."""
    page.parent().stage1.update_selection()  # stage 1's first selection done (imports, catalog)
    page.new_calibration()
    assert page.parameters.rowCount() == 0
    picker = ParameterPicker(page.document.project, set(), page)
    leaf = picker.leaf(PATH)
    assert leaf is not None and leaf.text(0) != "sliding"  # a description, not the name
    picker.tree.itemDoubleClicked.emit(leaf, 0)
    assert picker.path == PATH
    page.add_parameter(picker.path)
    dialog = TargetDialog(page.document.project, page)
    labels = [label for label, *_rest in FIGURES]
    dialog.figure.setCurrentRow(labels.index("Steady motor power, share of rated"))
    dialog.drive.setCurrentIndex(0)
    dialog.value.setValue(value)
    dialog.tolerance.setValue(tolerance)
    page.targets.add(dialog.target(set()))


def test_the_page_opens_the_projects_calibration(make_window) -> None:
    window = make_window()
    page = window.show_calibrate()
    assert page.name.text() == "paper-5.1"
    assert page.parameters.rowCount() == 4 and page.targets.rowCount() >= 8
    # Labels and units come from the model's metadata; the plausible range from the calibration.
    row = [page.parameters.item(0, c).text() for c in range(page.parameters.columnCount())]
    assert row[-1] == PATH and row[0] != PATH and "0.15 – 0.45" in row
    # The stored result shows at once: a fitted value and its standard error per parameter.
    assert page.result.fitted.rowCount() == 4
    assert page.result.fitted.item(0, 2).text() != "—"


def test_a_small_fit_fills_the_iterations_and_apply_is_one_undo_step(make_window, example, qtbot) -> None:
    window = make_window(_one_scenario(example, 15.0))
    page = window.show_calibrate()
    _define(page, qtbot, value=30.0, tolerance=1.0)
    before = window.document.project.friction.loaded.sliding
    page.max_iterations.setValue(3)
    iterations, rows = [], []
    page.runner.yielded.connect(iterations.append)
    # Each iteration reaches the table as it comes (the page's own slot ran first).
    page.runner.yielded.connect(lambda _it: rows.append(page.iterations.rowCount()))
    with qtbot.waitSignal(page.fit_ended, timeout=60000) as ended:
        page.run_button.click()
        # Back at once with nothing computed yet: the fit runs on the task thread.
        assert page.runner.running and page.iterations.rowCount() == 0
        assert not page.run_button.isEnabled() and page.cancel_button.isEnabled()
    assert page.run_button.isEnabled()
    assert rows == list(range(1, len(iterations) + 1))
    fit = ended.args[0]
    assert fit is not None and iterations
    assert page.iterations.rowCount() == len(iterations)
    assert float(page.iterations.item(0, 1).text()) == pytest.approx(iterations[0].cost, rel=1e-4)
    assert page.result.residuals.rowCount() == 1
    fitted = fit.result.parameters[0].value
    assert fitted != pytest.approx(before)
    assert fit.result.cost < iterations[0].cost * 1.0001
    page.apply_button.click()
    project = window.document.project
    assert project.friction.loaded.sliding == pytest.approx(fitted)
    assert project.friction.loaded.static == pytest.approx(1.25 * fitted)  # the tie of paper-5.1
    assert project.calibrations[-1].last_result is not None
    assert window.undo_action.shortcut() == QKeySequence(QKeySequence.StandardKey.Undo)  # Ctrl+Z
    window.undo_action.trigger()
    assert window.document.project.friction.loaded.sliding == before
    assert [c.name for c in window.document.project.calibrations] == ["paper-5.1"]


def test_cancel_keeps_the_best_point_found(make_window, example, qtbot) -> None:
    window = make_window(_one_scenario(example, 60.0))
    page = window.show_calibrate()
    # Strict, and two unknowns for one figure: the fit would go on for many iterations.
    _define(page, qtbot, value=31.0, tolerance=1e-4)
    page.add_parameter("friction.unloaded.sliding")
    costs = []
    page.runner.yielded.connect(lambda it: (costs.append(it.cost), page.cancel_button.click()))
    with qtbot.waitSignal(page.fit_ended, timeout=60000) as ended:
        QTimer.singleShot(0, page.run_button.click)  # clicked from the event loop, as a user does
    fit = ended.args[0]
    assert fit is not None and fit.result.status == "cancelled"
    assert fit.result.cost <= min(costs) * 1.0001
    assert page.apply_button.isEnabled() and "Cancelled" in page.status.text()


def test_saving_keeps_the_calibration_and_it_opens_again(make_window, example, qtbot) -> None:
    window = make_window(_one_scenario(example, 15.0))
    page = window.show_calibrate()
    _define(page, qtbot, value=30.0, tolerance=1.0)
    page.name.setText("power")
    page.save_button.click()
    names = [c.name for c in window.document.project.calibrations]
    assert names == ["paper-5.1", "power"]
    page.open_calibration("paper-5.1")
    assert page.parameters.rowCount() == 4
    page.open_calibration("power")
    assert page.parameters.rowCount() == 1 and page.targets.targets[0].value == 30.0
    window.undo_action.trigger()
    assert [c.name for c in window.document.project.calibrations] == ["paper-5.1"]


def test_a_bound_outside_the_plausible_range_is_refused(make_window) -> None:
    page = make_window().show_calibrate()
    item = page.parameters.item(0, 4)  # upper bound of the loaded run's sliding friction
    item.setText("0.9")
    assert page.parameters.parameters[0].upper == 0.4
    assert "plausible" in item.toolTip()


def test_a_measured_csv_is_a_target_and_overlays_the_plots(make_window, tmp_path, monkeypatch) -> None:
    csv = tmp_path / "measured.csv"
    csv.write_text("time_s,head power (kW),F10_kN\n0,0,190\n5,300,20\n10,310,5\n")
    window = make_window()
    page = window.show_calibrate()
    from PySide6.QtWidgets import QFileDialog

    monkeypatch.setattr(QFileDialog, "getOpenFileName", lambda *a, **k: (str(csv), ""))
    chosen = {}

    def accept(dialog: MeasuredDialog) -> bool:
        # Map F10 to the tension of volume 10 (the name alone does not tell the volume).
        dialog.table.cellWidget(1, 3).setValue(10)
        chosen["mappings"] = dialog.mappings()
        return True

    monkeypatch.setattr(MeasuredDialog, "exec", accept)
    page.import_measured()
    target = page.targets.targets[-1]
    assert target.kind == "series" and [c.signal for c in target.columns] == ["head_motor_power", "tension"]
    assert target.columns[0].unit == "kW" and target.columns[1].element == 10
    # The overlay: dashed curves with their own legend entries on stage 2 and stage 3.
    assert "measured head power" in _legend(window.stage2.plots.power)
    assert "measured F10" in _legend(window.stage2.plots.tension)
    curve = window.stage2.measured_overlays[2].curves[0]
    assert list(curve.yData) == [0.0, 300.0, 310.0]
    stage3 = window.stage3
    stage3.overlay_choice.setCurrentIndex(2)  # head motor power
    assert "measured head power" in _legend(stage3.overlay)
    stage3.overlay_choice.setCurrentIndex(0)  # chain speed: no measured series of it
    assert not any(t.startswith("measured") for t in _legend(stage3.overlay))
    window.session.measured.set(None)  # Tools ▸ Clear measured overlay
    assert not any(t.startswith("measured") for t in _legend(window.stage2.plots.power))


def test_the_page_is_built_again_in_another_language_and_follows_the_document(make_window) -> None:
    window = make_window()
    window.show_calibrate()
    assert window.retranslate_ui()
    page = window.calibrate_page
    assert page is not None and page.isVisible()
    assert window.show_calibrate() is page
    window.document.replace(window.document.project.model_copy(update={"notes": "edited"}), "notes")
    assert page.choice.count() == 1  # the new page follows the document


def test_the_stored_result_shows_its_date_in_local_time(make_window) -> None:
    from datetime import datetime

    from afc_studio.qt.files import local_time_text

    window = make_window()
    page = window.show_calibrate()
    stored = window.document.project.calibrations[0].last_result
    assert stored is not None and stored.date.endswith("+00:00")  # the file keeps ISO UTC
    text = page.result.summary.text()
    local = datetime.fromisoformat(stored.date).astimezone()
    assert f" at {local_time_text(stored.date)}: cost" in text and stored.date not in text
    assert f"{local:%H:%M:%S}" in text


def test_the_stored_results_status_is_worded_in_the_interfaces_language(make_window) -> None:
    from afc_studio.qt import preferences

    window = make_window()
    page = window.show_calibrate()
    assert window.document.project.calibrations[0].last_result.status == "converged"
    assert page.result.summary.text().startswith("Converged at ")
    try:
        window.guide.change_language(preferences.CHINESE)
        page = window.show_calibrate()
        text = page.result.summary.text()
        assert text.startswith("已收敛") and "converged" not in text, text
    finally:
        preferences.install_language(preferences.ENGLISH)
