"""Every CSV the project writes quotes formula-like cells as the catalog export does: a study's
column heads and text cells, and a run's column heads (one function for all of them)."""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.csv as pcsv

from afc_studio.catalog import files as catalog_files
from afc_studio.engine.result import SimulationResult
from afc_studio.files_policy import neutralise, unneutralise
from afc_studio.study.results import write_table

FORMULA = '=HYPERLINK("http://example.com","x")'


def test_one_function_quotes_for_the_catalog_and_the_rest() -> None:
    assert catalog_files.neutralise is neutralise
    for text in (FORMULA, "+1", "-x", "@SUM(A1)", "\tx", "'=a", "plain"):
        assert unneutralise(neutralise(text)) == text
    assert neutralise(FORMULA) == "'" + FORMULA and neutralise("plain") == "plain"


def test_a_study_csv_quotes_formula_heads_and_cells(tmp_path: Path) -> None:
    data = pa.table({"case": [0, 1], FORMULA: [1.5, -2.0], "message": ["=cmd|' /C calc'!A0", "ok"]})
    path = tmp_path / "r.csv"
    write_table(data, path)
    with open(path, newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    assert rows[0] == ["case", "'" + FORMULA, "message"]
    assert [row[2] for row in rows[1:]] == ["'=cmd|' /C calc'!A0", "ok"]
    assert [row[1] for row in rows[1:]] == ["1.5", "-2"]  # numbers are never quoted
    assert pcsv.read_csv(path).column("case").to_pylist() == [0, 1]


def test_a_parquet_table_keeps_the_names_as_they_are(tmp_path: Path) -> None:
    import pyarrow.parquet as pq

    data = pa.table({FORMULA: [1.0]})
    write_table(data, tmp_path / "r.parquet")
    assert pq.read_table(tmp_path / "r.parquet").column_names == [FORMULA]


def test_a_run_csv_quotes_a_formula_drive_name(tmp_path: Path) -> None:
    result = SimulationResult(np.array([0.0, 0.5]), {f"{FORMULA}_motor_power": np.array([-1.0, 2.0])},
                              {f"{FORMULA}_motor_power": "kW"})
    result.to_csv(tmp_path / "run.csv")
    with open(tmp_path / "run.csv", newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    assert rows[0] == ["time_s", f"'{FORMULA}_motor_power_kW"]
    assert rows[1] == ["0", "-1"]
