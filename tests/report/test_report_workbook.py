"""Excel workbooks, read back with a different library (python-calamine): the same numbers,
units in the heads, one sheet per group of signals, formula-like text shown as text."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from python_calamine import CalamineWorkbook

from afc_studio import workbook
from afc_studio.cli import main
from afc_studio.design.checks import design_checks
from afc_studio.design.figures import design_figures
from afc_studio.design.preliminary import preliminary_design
from afc_studio.engine.result import SimulationResult
from afc_studio.evaluate.objectives import evaluate
from afc_studio.project import Project, save_project
from afc_studio.report.exports import ExportError, export_result
from afc_studio.report.workbook import write_design_workbook
from afc_studio.workbook import MAX_ROWS, Sheet, sheet_name, write_workbook

JAM = "jam-with-couplers"


def _sheets(path: Path) -> dict[str, list[list[object]]]:
    book = CalamineWorkbook.from_path(str(path))
    return {name: book.get_sheet_by_name(name).to_python() for name in book.sheet_names}


def test_a_run_workbook_holds_the_same_numbers(finished: dict[str, SimulationResult], project: Project,
                                               tmp_path: Path) -> None:
    result = finished[JAM]
    path = tmp_path / "run.xlsx"
    export_result(result, path, project)
    sheets = _sheets(path)
    assert list(sheets) == ["summary", "checks", "chain", "head", "tail", "bulk", "tension", "velocity"]
    tension = sheets["tension"]
    assert tension[0][:3] == ["time [s]", "tension 1 [kN]", "tension 2 [kN]"]
    assert len(tension[0]) == 1 + result.elements and len(tension) == 1 + len(result)
    # XlsxWriter writes 16 significant digits (Excel keeps 15): equal to the last bit or two.
    same = {"rtol": 1e-15, "atol": 0.0}
    np.testing.assert_allclose([row[0] for row in tension[1:]], result.time, **same)
    np.testing.assert_allclose(np.array([row[1:] for row in tension[1:]]), result["tension"], **same)
    head = sheets["head"]
    assert "head_motor_torque [N·m]" in head[0] and all(h.startswith(("time", "head_")) for h in head[0])
    column = head[0].index("head_motor_speed [r/min]")
    np.testing.assert_allclose([row[column] for row in head[1:]], result["head_motor_speed"], **same)
    checks = evaluate(result, project)
    assert [row[0] for row in sheets["checks"][1:]] == [c.name for c in checks]
    assert [row[5] for row in sheets["checks"][1:]] == [c.passed for c in checks]  # booleans, not text
    summary = dict((row[0], row[1]) for row in sheets["summary"][1:])
    assert summary["scenario"] == JAM and isinstance(summary["steady.chain_speed_m_s"], float)


def test_text_that_looks_like_a_formula_is_shown_not_evaluated(tmp_path: Path) -> None:
    path = tmp_path / "t.xlsx"
    rows = [["=HYPERLINK(\"http://x\")", 1.5, math.nan], ["+1", math.inf, None], ["-2 kN", 3, True]]
    write_workbook(path, [Sheet("a/b:c", ["=head", "value [kN]", "x"], rows)])
    (name, cells), = _sheets(path).items()
    assert name == "a_b_c"
    assert cells[0] == ["'=head", "value [kN]", "x"]
    assert cells[1] == ["'=HYPERLINK(\"http://x\")", 1.5, ""]  # NaN: an empty cell, not an error
    assert cells[2] == ["'+1", "", ""] and cells[3] == ["'-2 kN", 3.0, True]


def test_sheet_names_are_valid_and_unique() -> None:
    taken: set[str] = set()
    names = [sheet_name(n, taken) for n in ("head", "Head", "x" * 40, "x" * 40, "[a]?")]
    assert names == ["head", "Head (2)", "x" * 31, "x" * 27 + " (2)", "_a__"]


def test_a_sheet_too_long_for_excel_is_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    assert MAX_ROWS == 1_048_576  # Excel's rows per sheet, the title row included
    # The refusal at a sheet 50 rows long: the same code as at Excel's limit, without writing a
    # million rows first (10 s).
    monkeypatch.setattr(workbook, "MAX_ROWS", 50)
    rows = ([float(k)] for k in range(51))
    with pytest.raises(ValueError, match=r"sheet 'long': more than 49 rows"):
        write_workbook(tmp_path / "long.xlsx", [Sheet("long", ["k"], rows)])
    assert not (tmp_path / "long.xlsx").exists()  # atomic: nothing half-written


def test_the_design_workbook_holds_stage_1(project: Project, tmp_path: Path) -> None:
    path = tmp_path / "design.xlsx"
    write_design_workbook(project, path)
    sheets = _sheets(path)
    design = preliminary_design(project)
    figures = design_figures(design)
    assert [row[0] for row in sheets["design"][1:]] == [f.label for f in figures]
    capacity = next(f for f in figures if f.key == "capacity_t_h")
    row = next(r for r in sheets["design"] if r[0] == capacity.label)
    assert row[1] == pytest.approx(capacity.value * capacity.display_scale) and row[2] == "t/h"
    assert [r[0] for r in sheets["checks"][1:]] == [c.name for c in design_checks(project, design)]


def test_the_command_line_writes_workbooks(project: Project, tmp_path: Path) -> None:
    path = tmp_path / "p.afc"
    short = project.model_copy(deep=True)
    short.scenarios[0].duration_s = 2.0
    save_project(short, path)
    out = tmp_path / "run.xlsx"
    assert main(["export", str(path), "-o", str(out), "--quiet"]) == 0
    assert "tension" in _sheets(out)
    design = tmp_path / "design.xlsx"
    assert main(["design", str(path), "--xlsx", str(design)]) == 0
    sheets = _sheets(design)
    assert list(sheets) == ["design", "checks", "selection"]
    assert sheets["selection"][0] == ["part", "component", "forced", "reason"]
    assert len(sheets["selection"]) > 4
    assert main(["design", str(path), "--xlsx", str(tmp_path / "design.xls")]) == 2


def test_an_empty_run_is_no_workbook(cancelled: SimulationResult, tmp_path: Path) -> None:
    empty = cancelled.between(-2.0, -1.0)
    with pytest.raises(ExportError, match="no samples"):
        export_result(empty, tmp_path / "e.xlsx")
