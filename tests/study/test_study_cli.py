"""The ``study`` command: outputs, the cache beside the results, exit codes 0, 1 and 2."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pyarrow.csv as pcsv
import pyarrow.parquet as pq
import pytest
from python_calamine import CalamineWorkbook

from afc_studio.cli import main
from afc_studio.project import save_project


def _file(project: Any, tmp_path: Path) -> Path:
    path = tmp_path / "p.afc"
    save_project(project, path)
    return path


def test_study_writes_table_summary_and_plot(make_project: Any, tmp_path: Path, capsys: Any) -> None:
    project = make_project({
        "parameters": [{"path": "scenario.pretension_kN", "values": [150.0, 230.0]},
                       {"path": "scenario.start_delay_s[1]", "values": [0.0, 1.0]}],
        "figures": [{"name": "tail_tension_kN"}, {"name": "fatigue_life_h"}],
    })
    path = _file(project, tmp_path)
    out = tmp_path / "r.parquet"
    args = ["study", str(path), "s", "--workers", "1", "-o", str(out),
            "--summary", str(tmp_path / "s.json"), "--plot", str(tmp_path / "p.png")]
    assert main(args) == 0
    data = pq.read_table(out)
    assert data.column_names == ["case", "origin", "scenario.pretension_kN", "scenario.start_delay_s[1]",
                                 "tail_tension_kN", "fatigue_life_h", "status", "message", "wall_time_s"]
    assert data.column("status").to_pylist() == ["ok"] * 4
    assert json.loads((tmp_path / "s.json").read_text())["ok"] == 4
    assert (tmp_path / "p.png").read_bytes()[:4] == b"\x89PNG"
    assert (tmp_path / "r.parquet.cache").is_dir()
    assert "4 of 4 cases (0 cached" in capsys.readouterr().err
    csv = tmp_path / "r.csv"  # the rerun comes from the cache given
    assert main([*args[:5], "-o", str(csv), "--cache", str(tmp_path / "r.parquet.cache"), "--quiet"]) == 0
    again = pcsv.read_csv(csv)
    assert again.column("tail_tension_kN").to_pylist() == data.column("tail_tension_kN").to_pylist()
    book = tmp_path / "r.xlsx"  # Excel: units in the heads, numbers as numbers
    assert main([*args[:5], "-o", str(book), "--cache", str(tmp_path / "r.parquet.cache"), "--quiet"]) == 0
    rows = CalamineWorkbook.from_path(str(book)).get_sheet_by_name("results").to_python()
    assert rows[0][:5] == ["case", "origin", "scenario.pretension_kN [kN]", "scenario.start_delay_s[1] [s]",
                           "tail tension [kN]"]
    # 16 significant digits in the file (Excel keeps 15): equal to the last bit.
    expected = data.column("tail_tension_kN").to_pylist()
    assert [row[4] for row in rows[1:]] == pytest.approx(expected, rel=1e-15)


def test_a_failed_case_exits_1_and_bad_input_2(make_project: Any, tmp_path: Path, capsys: Any) -> None:
    project = make_project({"parameters": [{"path": "scenario.pretension_kN", "values": [190.0, -1.0]}],
                            "figures": [{"name": "max_tension_kN"}]})
    path = _file(project, tmp_path)
    out = tmp_path / "r.csv"
    assert main(["study", str(path), "s", "--workers", "1", "-o", str(out), "--quiet"]) == 1
    assert "case 1: failed" in capsys.readouterr().err
    assert pcsv.read_csv(out).column("status").to_pylist() == ["ok", "failed"]
    assert main(["study", str(path), "nope", "--quiet"]) == 2
    assert "study = 'nope'" in capsys.readouterr().err
    assert main(["study", str(path), "s", "-o", str(tmp_path / "missing" / "r.csv")]) == 2
    assert main(["study", str(path), "s", "-o", str(tmp_path / "r.xls")]) == 2
    assert main(["study", str(path), "s", "--workers", "0"]) == 2
