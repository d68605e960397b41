"""``afc-studio catalog …`` in-process: exit codes and output."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from afc_studio.catalog.records import KINDS, record_fields, record_type
from afc_studio.catalog.repository import read_seed
from afc_studio.cli import main

MOTOR = {
    "name": "CLI-600", "rated_power_kW": 600, "line_voltage_V": 3300, "frequency_Hz": 50, "pole_pairs": 2,
    "rated_speed_rpm": 1485, "rated_torque_Nm": 3858, "breakdown_torque_ratio": 2.4,
    "starting_torque_ratio": 1.8, "efficiency": 0.95, "power_factor": 0.88, "rotor_inertia_kgm2": 15,
    "rotor_resistance_ohm": 0.1,
}


@pytest.mark.parametrize("kind", KINDS)
def test_list_json_has_every_column(kind: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["catalog", "list", kind, "--json"]) == 0
    rows = json.loads(capsys.readouterr().out)
    assert isinstance(rows, list)
    for row in rows:
        assert set(row) == set(record_fields(record_type(kind)))


def test_command_line_kinds_are_the_catalog_kinds() -> None:
    from afc_studio.cli import catalog

    assert catalog.KINDS == KINDS


def test_list_prints_a_table_with_units(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["catalog", "list", "motors"]) == 0
    out = capsys.readouterr().out
    assert "YBSS2-1000G" in out and "P kW" in out and "n r/min" in out
    assert f"({len(read_seed()['motors'])} motors)" in out


def test_list_chain_grades_shows_the_s_n_curves(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["catalog", "list", "chain_grades"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert lines[0].split() == ["name", "grade", "σ_min", "MPa", "Δσ_ref", "MPa", "N_ref", "m",
                                "Δσ_limit", "MPa", "source"]
    assert lines[2].split() == ["grade", "C", "C", "800", "100", "120000", "3", "20", "seed"]
    assert lines[-1] == "(3 chain_grades)"


def test_add_then_duplicate_then_bad(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    good = tmp_path / "m.json"
    good.write_text(json.dumps([MOTOR]), encoding="utf-8")
    assert main(["catalog", "add", "motors", str(good)]) == 0
    assert "added 1 motors: CLI-600" in capsys.readouterr().out
    assert main(["catalog", "add", "motors", str(good)]) == 2
    assert "'CLI-600': already in the catalog" in capsys.readouterr().err
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({**MOTOR, "name": "X", "efficiency": 1.5}), encoding="utf-8")
    assert main(["catalog", "add", "motors", str(bad)]) == 2
    assert "efficiency = 1.5" in capsys.readouterr().err
    (tmp_path / "broken.json").write_text("{", encoding="utf-8")
    assert main(["catalog", "add", "motors", str(tmp_path / "broken.json")]) == 2
    assert "not valid JSON" in capsys.readouterr().err
    assert main(["catalog", "list", "motors", "--json"]) == 0
    names = [r["name"] for r in json.loads(capsys.readouterr().out)]
    assert "CLI-600" in names and "X" not in names


def test_export_import_and_broken_import(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "chains.csv"
    assert main(["catalog", "export", "chains", str(out)]) == 0
    count = len(read_seed()["chains"])
    assert f"exported {count} chains" in capsys.readouterr().out
    assert main(["catalog", "import", "chains", str(out)]) == 0
    assert f"0 added, 0 replaced, {count} unchanged" in capsys.readouterr().out
    with out.open(newline="", encoding="utf-8") as handle:
        rows = list(csv.reader(handle))
    rows[2][rows[0].index("grade")] = ""  # grade missing
    with out.open("w", newline="", encoding="utf-8") as handle:
        csv.writer(handle).writerows(rows)
    assert main(["catalog", "import", "chains", str(out)]) == 2
    assert f"{out} line 3: grade: is required" in capsys.readouterr().err
    assert main(["catalog", "import", "chains", str(tmp_path / "none.csv")]) == 2


def test_bad_kind_and_corrupt_catalog(isolated_user_data: Path, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as caught:
        main(["catalog", "list", "pumps"])
    assert caught.value.code == 2
    isolated_user_data.mkdir(parents=True, exist_ok=True)
    (isolated_user_data / "catalog.sqlite").write_text("garbage" * 100, encoding="utf-8")
    capsys.readouterr()
    assert main(["catalog", "list", "motors"]) == 1
    err = capsys.readouterr().err
    assert str(isolated_user_data / "catalog.sqlite") in err and "not an SQLite database" in err
