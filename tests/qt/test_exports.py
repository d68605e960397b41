"""Exports from the GUI: the report written off the GUI thread, run data from the menu, plots."""

from __future__ import annotations

import csv
import json
import threading
import xml.etree.ElementTree as ElementTree
from pathlib import Path

import numpy as np
import pytest
from PySide6.QtGui import QAction
from PySide6.QtWidgets import QFileDialog, QMessageBox, QProgressDialog

from afc_studio.qt.plots import export_plot


def finished_run(qtbot, window, scenario: str = "start-pretension-190"):
    stage2 = window.stage2
    stage2.scenarios.select(scenario)
    stage2.playback.setValue(0.0)
    with qtbot.waitSignal(stage2.run_ended, timeout=90_000) as ended:
        stage2.run()
    return ended.args[0].result


def answer_save_dialog(monkeypatch, path: Path) -> None:
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(path), ""))


def test_report_is_written_off_the_gui_thread(qtbot, make_window, short_project, tmp_path, monkeypatch):
    window = make_window(short_project)
    finished_run(qtbot, window)
    target = tmp_path / "report.pdf"
    answer_save_dialog(monkeypatch, target)

    import afc_studio.report as report

    threads: list[str] = []
    steps: list[float] = []
    original = report.write_report

    def recording(project, results, path, progress, language="en"):
        threads.append(threading.current_thread().name)

        def forward(fraction: float, text: str) -> None:
            steps.append(fraction)
            progress(fraction, text)

        return original(project, results, path, forward, language)

    monkeypatch.setattr(report, "write_report", recording)
    with qtbot.waitSignal(window.report_finished, timeout=120_000) as done:
        window.export_report()
        # export_report returned while the report is still being written: the window is free.
        dialog = window.findChild(QProgressDialog, "reportProgress")
        assert dialog is not None and dialog.isVisible()
        assert not dialog.isModal()
    assert done.args == [str(target)]
    assert threads and threads[0] != threading.main_thread().name
    assert steps and steps[-1] == pytest.approx(1.0)
    assert target.read_bytes()[:5] == b"%PDF-"
    assert window._report is None  # the thread is retired: another report can start
    assert window.statusBar().currentMessage() == f"Wrote {target}"


def test_report_failure_is_shown_in_a_message_box(qtbot, make_window, short_project, tmp_path, monkeypatch):
    window = make_window(short_project)
    answer_save_dialog(monkeypatch, tmp_path / "report.docx")
    shown: list[str] = []
    monkeypatch.setattr(QMessageBox, "critical", lambda _parent, _title, text: shown.append(text))
    with qtbot.waitSignal(window.report_failed, timeout=30_000):
        window.export_report()
    assert shown and "report.docx" in shown[0] and ".pdf" in shown[0]
    assert window._report is None


@pytest.mark.parametrize("suffix", [".csv", ".mat", ".json"])
def test_run_data_exports_from_the_menu(qtbot, make_window, short_project, tmp_path, monkeypatch, suffix):
    window = make_window(short_project)
    result = finished_run(qtbot, window)
    target = tmp_path / f"run{suffix}"
    answer_save_dialog(monkeypatch, target)
    action = next(a for a in window.findChildren(QAction) if a.shortcut().toString() == "Ctrl+E")
    action.trigger()
    columns = dict(result.columns())  # name_unit → samples, as the exports name them
    if suffix == ".csv":
        with target.open(encoding="utf-8", newline="") as handle:
            header, *rows = list(csv.reader(handle))
        assert header == list(columns)
        table = np.array(rows, dtype=float)
        assert table.shape == (len(result), len(columns))
        for k, name in enumerate(header):  # written with 9 significant digits
            np.testing.assert_allclose(table[:, k], columns[name], rtol=1e-8, atol=1e-300, err_msg=name)
    elif suffix == ".mat":
        from scipy.io import loadmat

        data = loadmat(target, squeeze_me=True)
        np.testing.assert_array_equal(data["time"], result.time)
        np.testing.assert_array_equal(data["tension"], result["tension"])
        assert str(data["units"]["time"]) == "s" and str(data["units"]["tension"]) == result.units["tension"]
    else:
        summary = json.loads(target.read_text(encoding="utf-8"))
        shown = window.stage3.current_run  # what stage 3 evaluated
        assert summary["scenario"] == shown.summary.scenario == "start-pretension-190"
        assert summary["elements"] == result.elements
        assert summary["steady"]["chain_speed_m_s"] == pytest.approx(shown.summary.steady.chain_speed_m_s)
        assert summary["steady"]["capacity_t_h"] == pytest.approx(shown.summary.steady.capacity_t_h)
        assert [(c["name"], c["passed"]) for c in summary["evaluation"]] == [
            (c.name, c.passed) for c in shown.checks]


def test_every_stage_plot_exports_png_and_svg(qtbot, make_window, short_project, tmp_path):
    import pyqtgraph as pg

    window = make_window(short_project)
    finished_run(qtbot, window)
    plots = [*window.stage2.findChildren(pg.PlotWidget), *window.stage3.findChildren(pg.PlotWidget)]
    assert len(plots) >= 12
    for plot in plots:
        titles = [a.text() for a in plot.getPlotItem().getViewBox().menu.actions()]
        assert titles[0].startswith("Export plot"), titles
    for index, plot in enumerate((window.stage2.plots.speed, window.stage3.fatigue.histogram_plot)):
        plot.resize(640, 360)
        png, svg = tmp_path / f"plot{index}.png", tmp_path / f"plot{index}.svg"
        export_plot(plot, png)
        export_plot(plot, svg)
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        root = ElementTree.parse(svg).getroot()
        assert root.tag == "{http://www.w3.org/2000/svg}svg"
        assert len(list(root.iter())) > 20  # axes, labels and curves, not an empty page
    assert not list(tmp_path.glob(".*.tmp"))  # the temporary files were renamed into place
    with pytest.raises(ValueError, match=r"\.png or \.svg"):
        export_plot(window.stage2.plots.speed, tmp_path / "plot.jpg")
