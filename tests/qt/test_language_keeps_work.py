"""Nothing is lost on a language switch, and nothing of the previous project stays after
File ▸ New or Open: the Calibrate window's unsaved calibration and result, a study under way,
the Calibrate page and stage 3 on another project, Ctrl+Z in the Calibrate window."""

from __future__ import annotations

import threading
from collections.abc import Iterator

import pytest
from PySide6.QtCore import Qt

from afc_studio.calibrate import Iteration
from afc_studio.calibrate.fit import Fit
from afc_studio.project.io import save_project
from afc_studio.qt import preferences
from afc_studio.study import SerialExecutor
from afc_studio.study.worker import run_batch

STUDY_STAGE = 3


@pytest.fixture(autouse=True)
def english_afterwards() -> Iterator[None]:
    """The translators are per process: leave the next test in English."""
    yield
    preferences.install_language(preferences.ENGLISH)


class Gated(SerialExecutor):
    """The cases in this process, one at a time; after the first, the others wait for
    ``gate`` (the test's switches happen while the study is surely under way)."""

    def __init__(self) -> None:
        self.gate = threading.Event()

    def run(self, document, job, batches, cancel):
        for number, case in enumerate(case for batch in batches for case in batch):
            if number == 1:
                self.gate.wait(60)
            if cancel.is_set():
                return
            yield run_batch(document, job, [case])


def _edited_with_result(page) -> tuple[float, Fit]:
    """paper-5.1 on the page with its first parameter's start edited and a fit result shown
    (the calibration's stored result as the fit's: the page shows a fit as it ends)."""
    assert page.name.text() == "paper-5.1"
    page.parameters.item(0, 2).setText("0.33")  # the start, typed in the table
    edited = page.parameters.parameters[0].initial
    assert edited == pytest.approx(0.33)
    page.description.setText("edited, not saved")
    stored = page.document.project.calibrations[0]
    page._ran = page.calibration()
    page.runner.yielded.emit(Iteration(1, 12.5, {p.path: p.lower for p in stored.parameters}, 9, 1.0))
    fit = Fit(stored.name, stored.last_result, page.document.project)
    page.runner.finished.emit(fit)
    assert page.apply_button.isEnabled() and page.iterations.rowCount() == 1
    return edited, fit


def test_a_switch_keeps_the_calibration_and_the_running_study(make_window, short_project, qtbot) -> None:
    window = make_window(short_project)
    page = window.show_calibrate()
    edited, fit = _edited_with_result(page)
    study_page = window.study_page
    executor = Gated()
    study_page.executor_factory = lambda _workers, _scheduler: executor
    study_page.cache_dir = None
    study_page.editor.parameter_table.item(0, 1).setText("100; 120; 140; 160; 180; 200")
    study_page.editor.optimisation_box.setChecked(False)
    window.navigator.setCurrentRow(STUDY_STAGE)
    assert study_page.start()
    dirty, undo_steps = window.document.dirty, window.document.undo_stack.count()
    qtbot.waitUntil(lambda: len(study_page.results) >= 1, timeout=120_000)
    assert study_page.running

    window.guide.change_language(preferences.CHINESE)
    page, study_page = window.calibrate_page, window.study_page
    assert page is not None and page.isVisible()
    assert page.run_button.text() == "运行" and study_page.run_button.text() == "运行研究"
    assert study_page.running  # the study goes on in the new page
    window.guide.change_language(preferences.ENGLISH)
    page, study_page = window.calibrate_page, window.study_page
    assert page.run_button.text() == "Run" and study_page.run_button.text() == "Run study"

    # The calibration as it was edited, with its fit; nothing saved, nothing asked.
    assert page.name.text() == "paper-5.1" and page.description.text() == "edited, not saved"
    assert page.parameters.parameters[0].initial == pytest.approx(edited)
    assert page.parameters.item(0, 2).text() == "0.33"
    assert page.fit is fit and page.apply_button.isEnabled()
    assert page.iterations.rowCount() == 1
    assert page.result.fitted.rowCount() == len(fit.result.parameters)
    assert page.status.text().startswith("Converged") or page.status.text().startswith("Not converged") \
        or page.status.text().startswith("Stopped")
    assert window.document.dirty == dirty and window.document.undo_stack.count() == undo_steps
    # The study finishes in the page shown, with all its cases.
    assert study_page.running and study_page.table.rowCount() == 1
    with qtbot.waitSignal(study_page.study_ended, timeout=120_000) as ended:
        executor.gate.set()
    assert ended.args[0].startswith("Finished: 6 of 6 cases")
    assert study_page.table.rowCount() == 6 and len(study_page.results) == 6
    assert study_page.run_button.isEnabled()


def test_new_shows_the_new_projects_calibration_and_ctrl_z_works_in_the_window(make_window, qtbot) -> None:
    window = make_window()
    page = window.show_calibrate()
    _edited_with_result(page)
    page.apply()
    assert page.status.text().startswith("The fitted values are in the project")
    applied = window.document.project
    # Ctrl+Z in the Calibrate window undoes the apply (the project's last edit).
    assert page.undo_action.shortcut().toString() == "Ctrl+Z" and page.undo_action.isEnabled()
    page.activateWindow()
    qtbot.waitUntil(page.isActiveWindow)
    qtbot.keyClick(page, Qt.Key.Key_Z, Qt.KeyboardModifier.ControlModifier)
    assert window.document.project != applied
    assert not page.status.text().startswith("The fitted values are in the project")
    page.redo_action.trigger()
    assert window.document.project == applied

    window.document.undo_stack.setClean()  # nothing to ask about on New
    window.files.new_project()
    project = window.document.project
    assert project.name == "Untitled"
    # The new project's first calibration as stored, none of the previous page's fit.
    assert [page.choice.itemText(i) for i in range(page.choice.count())] == \
        [c.name for c in project.calibrations]
    assert page.fit is None and not page.apply_button.isEnabled() and page.iterations.rowCount() == 0
    assert page.result.cost_curve.getData()[0] is None or len(page.result.cost_curve.getData()[0]) == 0
    assert page.status.text() == "Add parameters and targets, then Run."
    assert page.description.text() != "edited, not saved"
    # File ▸ New clears the history: nothing to undo back to the old project.
    assert not window.document.undo_stack.canUndo()


def test_open_clears_stage_3s_stale_line_and_surface_title(make_window, short_project, tmp_path,
                                                           qtbot) -> None:
    window = make_window(short_project)
    with qtbot.waitSignal(window.session.runs_changed, timeout=120_000):
        window.session.start_run(short_project.scenarios[0].name, 0.0)
    stage3 = window.stage3
    window.navigator.setCurrentRow(2)
    assert stage3.allowed_line.isVisible()
    title = stage3.surface.map_plot.getPlotItem().titleLabel
    assert short_project.scenarios[0].name in title.text
    other = short_project.model_copy(update={"name": "other"})
    path = tmp_path / "other.afc"
    save_project(other, path)
    window.document.undo_stack.setClean()
    assert window.files.open_path(path, confirm=False)
    assert not stage3.allowed_line.isVisible()
    assert not title.isVisible() or short_project.scenarios[0].name not in title.text

