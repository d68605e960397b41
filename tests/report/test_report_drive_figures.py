"""The report says what the drives are per drive type and gives each run's drive figures
(start time, peak tensions, energy per drive, load share), in English and Chinese."""

from __future__ import annotations

import pytest

from afc_studio import paths
from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project, load_project
from afc_studio.report.content import Table, build_report, coupling_text, fmt
from afc_studio.report.i18n import translator

JAM = "jam-with-couplers"


def _tables(project: Project, results: dict[str, SimulationResult], language: str = "en") -> list[Table]:
    report = build_report(project, results, language=language)
    return [b for s in report.sections for b in s.blocks if isinstance(b, Table)]


def _scenario_row(tables: list[Table], label: str) -> str:
    return next(row[1] for t in tables if "Definition of the scenario" in t.caption
                for row in t.rows if row[0] == label)


def _drive_table(tables: list[Table]) -> Table:
    return next(t for t in tables if "Drive figures of the run" in t.caption)


@pytest.mark.parametrize(("types", "couplers", "text"), [
    (["dol", "dol"], True, "fluid couplers"),
    (["dol", "dol"], False, "rigid (no fluid couplers)"),
    (["vfd", "vfd"], True, "frequency converters (no fluid couplers)"),
    (["cst", "cst"], False, "CST clutches (no fluid couplers)"),
    (["vfd", "dol"], True, "Head: frequency converter; Tail: fluid coupler"),
    (["cst", "dol"], False, "Head: CST clutch; Tail: rigid"),
])
def test_the_drive_coupling_follows_the_drive_types(types, couplers, text) -> None:
    assert coupling_text(types, ("head", "tail"), couplers) == text
    assert translator("zh_CN")(text) != text


def test_a_mixed_coupling_in_chinese() -> None:
    text = coupling_text(["vfd", "cst", "dol"], ("head", "head2", "tail"), True)
    assert text == "Head: frequency converter; Head 2: CST clutch; Tail: fluid coupler"
    assert translator("zh_CN")(text) == "机头：变频器；机头 2：CST 离合器；机尾：液力偶合器"


def test_the_report_gives_the_drive_figures_of_each_run(project: Project,
                                                        finished: dict[str, SimulationResult]) -> None:
    tables = _tables(project, finished)
    assert _scenario_row(tables, "Drive coupling") == "fluid couplers"
    jam = next(t for t in tables if "Drive figures" in t.caption and t.caption.startswith("Table 5."))
    rows = {row[0]: row[1:] for row in jam.rows}
    summary = summarize(finished[JAM])
    d = summary.drive
    assert rows["Start time to 95 % of steady chain speed"][0] == fmt(d.start_time_s, 1)
    assert rows["Peak tension before the first event"] == [
        fmt(d.peak_start_tension_kN, 1), "kN", "up to the first event at t = 20.00 s"]
    assert rows["Peak tension"] == [fmt(summary.extremes.max_tension_kN, 1), "kN",
                                    f"at t = {summary.extremes.max_tension_time_s:.2f} s"]
    assert rows["Energy drawn, head / tail"][0] == f"{fmt(d.energy_kWh[0], 1)} / {fmt(d.energy_kWh[1], 1)}"
    assert rows["Energy drawn, head / tail"][2].endswith(f"total {fmt(d.total_energy_kWh, 1)} kWh")
    assert rows["Load share error"][0] == fmt(d.load_share_error_pct, 2)
    assert all(value != "—" for value, *_ in rows.values())


def test_every_drive_figure_has_a_chinese_text(project: Project,
                                               finished: dict[str, SimulationResult]) -> None:
    tables = _tables(project, finished)
    english = _drive_table(tables)
    chinese = _tables(project, finished, "zh_CN")[tables.index(english)]
    for row_en, row_zh in zip(english.rows, chinese.rows, strict=True):
        assert row_zh[0] != row_en[0] and row_zh[3] != row_en[3], row_en
    assert chinese.caption.startswith("表 ") and "驱动指标" in chinese.caption


def test_a_converter_run_says_frequency_converters() -> None:
    vfd = load_project(paths.examples()[paths.EXAMPLES.index("sgz1000-2000-vfd.afc")])
    start = vfd.scenario("start-loaded").model_copy(update={"duration_s": 15.0})
    project = vfd.model_copy(update={"scenarios": [start]})
    tables = _tables(project, {start.name: simulate(project, start.name)})
    assert _scenario_row(tables, "Drive coupling") == "frequency converters (no fluid couplers)"
    assert _scenario_row(tables, "Coupler filling schedule") == "—"
    assert "Peak tension before the first event" in {row[0] for row in _drive_table(tables).rows}
