"""The report of other drive layouts: a column per drive in the components table, the start
delays and trips by drive name, a key-figure row and a comparison column per drive, in
English and Chinese; a single-drive face shows its return sprocket and no load split."""

from __future__ import annotations

import datetime as dt
from functools import cache
from pathlib import Path

import pytest

from afc_studio import paths
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project, load_project
from afc_studio.report import write_report
from afc_studio.report.content import Report, Table, build_report
from afc_studio.report.figures import drive_colours, motor_figure

SMALL, LARGE = paths.examples()[1:3]
DATE = dt.date(2026, 12, 15)


@cache
def _runs(path: Path) -> tuple[Project, dict[str, SimulationResult]]:
    """The example with every scenario cut to 20 s (events at 15 s), and its runs."""
    data = load_project(path).model_dump(mode="json")
    for s in data["scenarios"]:
        s["duration_s"] = 20.0
        for event in [s["jam"], *s["trips"]] if s["jam"] else s["trips"]:
            event["time_s"] = 15.0
    project = Project.model_validate(data)
    return project, {s.name: simulate(project, s.name) for s in project.scenarios}


def _tables(report: Report) -> dict[str, Table]:
    return {b.caption.split(" — ", 1)[1]: b
            for s in report.sections for b in s.blocks if isinstance(b, Table)}


def _rows(table: Table) -> dict[str, list[str]]:
    return {row[0]: row[1:] for row in table.rows}


def test_two_plus_one_components_have_a_column_per_drive() -> None:
    project, runs = _runs(LARGE)
    tables = _tables(build_report(project, runs, DATE))
    components = tables["Components of the project (the power train simulated below)"]
    assert components.columns == ["Component", "Head 1 drive", "Head 2 drive", "Tail drive", "Unit"]
    assert components.align == "lcccl"
    rows = _rows(components)
    assert rows["Rated power"] == ["1000", "1000", "1000", "kW"]
    assert components.rows[1] == ["Designation", *["YBSS2-1000G"] * 3, ""]  # the motors, first
    chain = next(r for k, r in enumerate(components.rows) if k in components.merged_rows)
    assert chain[1] == project.chain.name and chain[2:4] == ["", ""]


def test_two_plus_one_scenarios_name_their_drives() -> None:
    project, runs = _runs(LARGE)
    report = build_report(project, runs, DATE)
    definitions = [_rows(b) for s in report.sections for b in s.blocks
                   if isinstance(b, Table) and "Definition of the scenario" in b.caption]
    assert all(d["Motor switch-on, head1 / head2 / tail"] == ["0 s / 0 s / 0.5 s"] for d in definitions)
    assert any(d["Motor trips"] == ["head1 motor at 15 s"] for d in definitions)
    key = next(_rows(b) for s in report.sections for b in s.blocks
               if isinstance(b, Table) and "Key figures" in b.caption)
    steady = summarize(runs["start"]).steady
    powers = [key[f"{label} motor steady power"][0] for label in ("Head 1", "Head 2", "Tail")]
    assert powers == [f"{p:.0f}" for p in steady.motor_power_kW]
    assert key["Head load share"][2] == "head drives / all drives"
    assert float(key["Head load share"][0]) == pytest.approx(200.0 / 3.0, abs=1.0)
    compared = _tables(report)["Steady figures (before any event) and extremes side by side"]
    assert compared.columns[3:7] == ["Head 1 [% rated]", "Head 2 [% rated]", "Tail [% rated]",
                                     "Head share [%]"]


def test_two_plus_one_report_in_chinese_translates_the_numbered_drives() -> None:
    project, runs = _runs(LARGE)
    tables = _tables(build_report(project, runs, DATE, language="zh_CN"))
    components = next(t for caption, t in tables.items() if caption.startswith("项目部件"))
    assert components.columns[1:4] == ["机头 1 驱动", "机头 2 驱动", "机尾驱动"]
    key = next(t for caption, t in tables.items() if caption.startswith("运行关键指标"))
    labels = [row[0] for row in key.rows]
    assert "机头 2 电机稳态功率" in labels and "电机合闸时刻，head1 / head2 / tail" not in labels


def test_the_motor_figure_draws_every_drive_in_its_end_colour() -> None:
    project, runs = _runs(LARGE)
    colours = drive_colours(project.drive_names)
    assert colours == {"head1": "#1f4e9c", "head2": "#4f8fd6", "tail": "#d2691e"}
    assert drive_colours(("head", "tail")) == {"head": "#1f4e9c", "tail": "#d2691e"}
    figure = motor_figure(runs["start"], project)
    labels = {line.get_label() for line in figure.axes[0].lines}
    assert {"head1 motor", "head2 motor", "tail motor"} <= labels


def test_a_single_drive_report_shows_the_return_sprocket_and_no_split(tmp_path: Path) -> None:
    project, runs = _runs(SMALL)
    report = build_report(project, runs, DATE)
    tables = _tables(report)
    components = tables["Components of the project (the power train simulated below)"]
    assert components.columns == ["Component", "Head drive", "Unit"]
    rows = _rows(components)
    radius = project.tail_sprocket.pitch_radius_m
    assert rows["Return sprocket: teeth / pitch radius"] == [f"7 / {radius:g}", "– / m"]
    key = next(_rows(b) for s in report.sections for b in s.blocks
               if isinstance(b, Table) and "Key figures" in b.caption)
    assert "Head load share" not in key and "Head motor steady power" in key
    assert "Motor switch-on, head" in next(_rows(b) for s in report.sections for b in s.blocks
                                           if isinstance(b, Table) and "Definition" in b.caption)
    compared = tables["Steady figures (before any event) and extremes side by side"]
    assert "Head share [%]" not in compared.columns and "Head [% rated]" in compared.columns
    html = tmp_path / "r.html"
    write_report(project, runs, html)
    assert "Motor speed, torque and power of the drive;" in html.read_text(encoding="utf-8")
