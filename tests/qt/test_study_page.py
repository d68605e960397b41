"""The design studies page: editing studies (undoable), running one with the table and the plot
filling as cases finish, cancel, failures, exports, and a case opened as a run in stage 3.

The studies run on a SerialExecutor in the test's process (quick and deterministic) on the
example cut to 12 s scenarios, at the project's n = 20."""

from __future__ import annotations

import math

import pyarrow.csv as pcsv
import pyarrow.parquet as pq
import pyqtgraph as pg
import pytest
from PySide6.QtCore import Qt
from PySide6.QtWidgets import QInputDialog

from afc_studio.project.study import Study, StudyFigure, StudyParameter
from afc_studio.qt import preferences
from afc_studio.qt.app import create_application
from afc_studio.qt.session import Session
from afc_studio.qt.study_editor import FieldPicker
from afc_studio.qt.study_page import StudyPage
from afc_studio.study import CaseResult, SerialExecutor
from afc_studio.study.worker import run_batch

STUDY_STAGE = 3


def serial(page: StudyPage) -> StudyPage:
    page.executor_factory = lambda _workers, _scheduler: SerialExecutor()
    page.cache_dir = None  # every run computes its cases
    return page


@pytest.fixture
def window(make_window, short_project):
    window = make_window(short_project)
    serial(window.study_page)
    window.navigator.setCurrentRow(STUDY_STAGE)
    return window


@pytest.fixture
def page(qtbot, short_project):
    """The page alone on a session (a main window takes seconds to build)."""
    create_application()
    session = Session(short_project)
    page = serial(StudyPage(session))
    qtbot.addWidget(page)
    page.show()
    yield page
    page.shutdown()
    session.shutdown()


def set_values(page: StudyPage, text: str) -> None:
    """Type the pretension values into the parameter table, without the optimisation (it
    would add cases)."""
    page.editor.parameter_table.item(0, 1).setText(text)
    page.editor.optimisation_box.setChecked(False)
    assert page.study.optimisation is None


def run_study(qtbot, page: StudyPage) -> str:
    with qtbot.waitSignal(page.study_ended, timeout=120_000) as ended:
        assert page.start()
    return ended.args[0]


def column(page: StudyPage, title: str) -> int:
    titles = [page.table.horizontalHeaderItem(c).toolTip() for c in range(page.table.columnCount())]
    return titles.index(title)


def test_a_sweep_fills_the_table_and_the_plot(qtbot, window):
    window.navigator.setCurrentRow(0)
    stage_menu = next(a for a in window.menuBar().actions() if a.text() == "Sta&ge").menu()
    stage_menu.actions()[STUDY_STAGE].trigger()  # Stage ▸ 4 Design studies
    page = window.study_page
    assert window.pages.currentWidget() is page
    assert window.navigator.item(STUDY_STAGE).data(Qt.ItemDataRole.UserRole) == "not started"
    assert page.study.name == "pretension-sweep"
    set_values(page, "100; 150; 200")
    finished: list[CaseResult] = []
    page.case_finished.connect(finished.append)
    text = run_study(qtbot, page)
    assert "3 of 3" in text
    assert [r.index for r in finished] == [0, 1, 2]  # one signal per case as it finished
    assert page.table.rowCount() == 3
    pretension = column(page, "Chain pretension at standstill (kN)")
    tail = column(page, "Tail tension (steady, leaving the tail) (kN)")
    values = sorted(float(page.table.item(r, pretension).text()) for r in range(3))
    assert values == [100, 150, 200]
    tensions = [float(page.table.item(r, tail).text()) for r in range(3)]
    assert all(t > 0 for t in tensions)
    curves = page.plot.curves()
    assert len(curves) == len(page.study.figures) == 4
    assert all(len(c.xData) == 3 for c in curves[:3])
    bottom = page.plot.plots[-1].getAxis("bottom").labelText
    assert bottom == "Chain pretension at standstill (kN)"
    assert page.plot.plots[0].getAxis("left").labelText == "(kN)"
    assert "✔" in window.navigator.item(STUDY_STAGE).text()


def test_a_failing_case_shows_its_message_and_the_others_run(qtbot, page):
    set_values(page, "100; -10")
    assert "1 failed" in run_study(qtbot, page)
    status, message = column(page, "Status"), column(page, "Message")
    rows = {page.table.item(r, 0).text(): r for r in range(2)}
    assert page.table.item(rows["1"], status).text() == "failed"
    assert "pretension_kN" in page.table.item(rows["1"], message).text()
    assert page.table.item(rows["0"], status).text() == "ok"


class OneAtATime(SerialExecutor):
    """Runs a case, then waits for the cancel (at most 30 s): the test knows where it stops."""

    def run(self, document, job, batches, cancel):
        for case in (case for batch in batches for case in batch):
            if cancel.is_set():
                return
            yield run_batch(document, job, [case])
            cancel.wait(30)


def test_cancel_stops_and_keeps_the_finished_cases(qtbot, page):
    page.executor_factory = lambda _workers, _scheduler: OneAtATime()
    set_values(page, "100; 125; 150; 175; 200")
    page.case_finished.connect(lambda _r: page.cancel())
    text = run_study(qtbot, page)
    assert text.startswith("Cancelled")
    kept = page.table.rowCount()
    assert kept == 1 and page.run.progress.total == 5
    statuses = {page.table.item(r, column(page, "Status")).text() for r in range(kept)}
    assert statuses == {"ok"}
    assert page.run_button.isEnabled() and not page.cancel_button.isEnabled()


def test_double_click_opens_the_case_as_a_run_in_stage_3(qtbot, window):
    page = window.study_page
    set_values(page, "120; 180")
    run_study(qtbot, page)
    row = next(r for r in range(2) if page.table.item(r, 0).text() == "1")
    with qtbot.waitSignal(window.session.runs_changed, timeout=120_000):
        page.table.cellDoubleClicked.emit(row, 0)
        assert window.navigator.currentRow() == 1  # stage 2 shows it while it runs
    run = window.session.current_run
    assert run is not None and run.scenario == "pretension-sweep · case 1"
    assert window.navigator.currentRow() == 2
    # The run is the case's: its scenario has the case's pretension, the document is untouched.
    assert run.result.meta["scenario"] == "pretension-sweep · case 1"
    assert window.document.project.scenarios[1].pretension_kN != 180


def test_another_language_keeps_the_study_results(qtbot, window):
    page = window.study_page
    set_values(page, "120; 180")
    run_study(qtbot, page)
    try:
        window.guide.change_language(preferences.CHINESE)
        page = window.study_page  # rebuilt in Chinese, with the results
        assert page.table.rowCount() == 2 and page.run_button.text() == "运行研究"
        assert window.navigator.item(STUDY_STAGE).text().startswith("4  设计研究")
        assert len(page.plot.curves()) == 4
    finally:
        preferences.install_language(preferences.ENGLISH)


def test_study_edits_are_undoable(page, monkeypatch):
    stack = page.document.undo_stack
    names = lambda: [s.name for s in page.document.project.studies]  # noqa: E731
    page.studies.add()
    assert names() == ["pretension-sweep", "jam-position", "study"]
    assert page.studies.current == 2 and page.study.name == "study"
    monkeypatch.setattr(QInputDialog, "getText", lambda *a, **k: ("tail delay", True))
    page.studies.rename()
    assert names()[2] == "tail delay"
    assert page.editor.add_parameter("scenario.start_delay_s[1]")
    labels = [page.editor.parameter_table.item(r, 0).text() for r in range(2)]
    assert labels[1] == "Motor switch-on time of each drive (in the order of the drives), tail (s)"
    page.studies.duplicate()
    page.studies.delete()
    assert names() == ["pretension-sweep", "jam-position", "tail delay"]
    for _ in range(5):  # add, rename, vary, duplicate, delete
        stack.undo()
    assert names() == ["pretension-sweep", "jam-position"]
    stack.redo()
    assert names()[2] == "study"


def test_a_value_the_project_refuses_is_not_applied(page):
    before = page.document.project
    page.editor.parameter_table.item(0, 4).setText("-5")  # a negative step
    assert page.document.project == before
    assert "step" in page.editor.message.text()


def test_the_field_tree_names_fields_by_their_descriptions(page):
    picker = FieldPicker(page)
    assert picker.select("scenario.pretension_kN")
    item = picker.tree.currentItem()
    assert item.text(0) == "Chain pretension at standstill" and item.text(1) == "kN"
    assert picker.select("drives[1].sprocket.pitch_radius_m")
    assert "pitch_radius" not in picker.tree.currentItem().text(0)
    picker.deleteLater()


def _fake(study: Study, values: list[tuple[float, ...]]) -> list[CaseResult]:
    return [CaseResult(k, v, "ok", figures={f.name: sum(v) + j for j, f in enumerate(study.figures)})
            for k, v in enumerate(values)]


def test_two_parameters_draw_heat_maps_and_more_a_scatter_matrix(page):
    plot = page.plot
    figures = [StudyFigure(name="max_tension_kN"), StudyFigure(name="tail_tension_kN")]
    two = Study(name="two", scenario="jam-with-couplers", figures=figures, parameters=[
        StudyParameter(path="scenario.jam.position_m", values=[28, 84, 140]),
        StudyParameter(path="scenario.pretension_kN", values=[100, 200])])
    plot.show_results(two, _fake(two, [(a, b) for a in (28, 84, 140) for b in (100, 200)]))
    images = [i for p in plot.plots for i in p.items if isinstance(i, pg.ImageItem)]
    assert len(images) == 2 and images[0].image.shape == (3, 2)
    assert not math.isnan(images[0].image[2, 1])
    results = _fake(two, [(a, b) for a in (28, 84, 140) for b in (100, 200)])
    plot.mark_best(two, results[3])
    marks = [i for i in plot.plots[0].listDataItems() if i.opts.get("symbol") == "x"]
    assert len(marks) == 1 and list(marks[0].xData) == [84.0] and list(marks[0].yData) == [200.0]
    three = Study(name="three", scenario="jam-with-couplers", figures=figures, sampling="lhs", parameters=[
        StudyParameter(path=p, lower=1, upper=2) for p in
        ("scenario.pretension_kN", "friction.loaded.sliding", "scenario.start_delay_s[1]")])
    plot.show_results(three, _fake(three, [(1.0, 1.5, 1.2), (2.0, 1.1, 1.9)]))
    assert len(plot.plots) == 6  # figures × parameters


def test_a_switch_parameter_draws_a_line_per_setting_not_a_heat_map(page, short_project):
    """The jam-position study varies the place and whether couplers are fitted (0/1): a line
    per setting over the place, no colours or contours between "on" and "off"."""
    plot = page.plot
    study = next(s for s in short_project.studies if s.name == "jam-position")
    assert [p.path for p in study.parameters] == ["scenario.jam.position_m", "scenario.couplers"]
    places = (28.0, 56.0, 84.0)
    results = _fake(study, [(a, b) for a in places for b in (1.0, 0.0)])
    plot.show_results(study, results)
    assert not [i for p in plot.plots for i in p.items if isinstance(i, pg.ImageItem)]
    assert len(plot.plots) == len(study.figures) == 1
    curves = plot.plots[0].listDataItems()
    assert [c.name() for c in curves] == [
        "Fluid couplers fitted (else rigid motor–gearbox): on",
        "Fluid couplers fitted (else rigid motor–gearbox): off"]
    assert list(curves[0].xData) == list(places) and list(curves[0].yData) == [a + 1.0 for a in places]
    assert list(curves[1].yData) == list(places)
    assert plot.plots[0].getAxis("bottom").labelText.startswith("Place of the jam")
    plot.mark_best(study, results[2])
    lines = [i for i in plot.plots[0].items if isinstance(i, pg.InfiniteLine)]
    assert len(lines) == 1 and lines[0].value() == 56.0


def test_exports_write_the_table_and_the_plot(qtbot, page, tmp_path):
    set_values(page, "100; 200")
    run_study(qtbot, page)
    page.export_table(tmp_path / "sweep.csv")
    page.export_table(tmp_path / "sweep.parquet")
    csv = pcsv.read_csv(tmp_path / "sweep.csv")
    assert csv.num_rows == 2 and "scenario.pretension_kN" in csv.column_names
    assert pq.read_table(tmp_path / "sweep.parquet").column("status").to_pylist() == ["ok", "ok"]
    page.plot.export(tmp_path / "sweep.png")
    page.plot.export(tmp_path / "sweep.svg")
    assert (tmp_path / "sweep.png").read_bytes()[:4] == b"\x89PNG"
    assert "<svg" in (tmp_path / "sweep.svg").read_text()
    with pytest.raises(ValueError):
        page.plot.export(tmp_path / "sweep.gif")


class Instant(SerialExecutor):
    """Every case at once, made up (no engine): the cases arrive faster than a GUI draws them."""

    def run(self, document, job, batches, cancel):
        for batch in batches:
            yield [CaseResult(c.index, c.values, "ok", figures={f.name: c.values[0] + k for k, f in
                                                                 enumerate(job.figures)}) for c in batch]


def test_the_progress_counts_the_rows_shown_and_the_plot_is_not_rebuilt_per_case(qtbot, page):
    page.executor_factory = lambda _workers, _scheduler: Instant()
    set_values(page, "; ".join(str(v) for v in range(0, 310, 10)))  # the example's 31 cases
    seen: list[tuple[int, int]] = []
    page.case_finished.connect(lambda _r: seen.append((page.progress.value(), page.table.rowCount())))
    with qtbot.waitSignal(page.study_ended, timeout=60_000) as ended:
        assert page.start()
        plots = list(page.plot.plots)  # built once for the run
    assert ended.args[0].startswith("Finished: 31 of 31 cases")
    assert len(seen) == 31 and all(count == rows for count, rows in seen)
    assert page.progress.value() == page.progress.maximum() == page.table.rowCount() == 31
    assert page.plot.plots == plots  # the curves moved, the plots kept
    assert all(len(c.xData) == 31 for c in page.plot.curves()[:3])


def test_an_unreachable_scheduler_leaves_the_page_responsive_and_is_named(qtbot, page):
    from PySide6.QtCore import QTimer

    page.executor_factory = page.make_executor  # a real Dask client
    page.connect_timeout_s = 2.0
    page.scheduler.setText("tcp://127.0.0.1:9")
    set_values(page, "100; 200")
    ticks: list[int] = []
    timer = QTimer(page)
    timer.timeout.connect(lambda: ticks.append(1))
    timer.start(50)
    with qtbot.waitSignal(page.study_ended, timeout=60_000) as ended:
        assert page.start()
        # start() returned while the client waits for the scheduler: the page says so.
        assert page.running and "Connecting to the Dask scheduler tcp://127.0.0.1:9" in page.status.text()
        assert not page.run_button.isEnabled() and page.cancel_button.isEnabled()
    timer.stop()
    assert len(ticks) >= 5  # the event loop ran while the client waited (2 s)
    text = ended.args[0]
    assert text.startswith("Cannot reach the Dask scheduler tcp://127.0.0.1:9") and "Timed out" in text
    assert page.status.text() == text and page.run_button.isEnabled() and not page.running
