"""Issue 13: CSV export quotes formula cells, round-trips exactly, and is written atomically."""

from __future__ import annotations

import csv
import errno
import os
from pathlib import Path

import pytest

from afc_studio.catalog import files
from afc_studio.catalog.records import same_content
from afc_studio.catalog.repository import open_catalog
from afc_studio.cli import main

GRADE = {
    "name": "grade C", "provenance": "", "grade": "C", "min_tensile_stress_MPa": 800,
    "fatigue_reference_range_MPa": 91.25, "fatigue_reference_cycles": 2.345678e5, "fatigue_slope": 3.3,
    "fatigue_limit_MPa": 17.5,
}
NASTY = ["=cmd|' /C calc'!A0", "+1+1", "-2", "@SUM(A1:A9)", "\tTAB", "\rCR", "'quoted", "''twice", "'abc",
         "plain = text", "ünïcödé ✓"]


def _rows(path: Path) -> list[dict[str, str]]:
    with path.open(newline="", encoding="utf-8") as handle:
        return list(csv.DictReader(handle))


def test_formula_text_is_quoted_numbers_are_not_and_import_gives_the_originals(tmp_path: Path) -> None:
    out = tmp_path / "grades.csv"
    with open_catalog() as catalog:
        for text in NASTY:
            catalog.add("chain_grades", {**GRADE, "name": text, "provenance": text, "grade": "=1"})
        before = [g for g in catalog.list("chain_grades") if g.source == "user"]
        catalog.export_csv("chain_grades", out)
    cells = {row["provenance"]: row for row in _rows(out) if row["source"] == "user"}
    for text in NASTY:
        quoted = text.startswith(("=", "+", "-", "@", "\t", "\r", "'"))
        assert (f"'{text}" if quoted else text) in cells, text
    row = cells["'=cmd|' /C calc'!A0"]
    assert (row["name"], row["grade"]) == ("'=cmd|' /C calc'!A0", "'=1")
    # Numbers stay numbers a spreadsheet can sum.
    assert (row["min_tensile_stress_MPa"], row["fatigue_slope"]) == ("800.0", "3.3")
    again = [r for r in files.read_csv("chain_grades", out) if r.name in {g.name for g in before}]
    assert len(again) == len(before)
    assert all(same_content(a, b) for a, b in zip(before, again, strict=True))
    with open_catalog(tmp_path / "other.sqlite") as other:
        assert other.import_csv("chain_grades", out).added == len(NASTY)
        assert other.get("chain_grades", "=cmd|' /C calc'!A0").provenance == "=cmd|' /C calc'!A0"


def test_negative_numbers_in_json_cells_round_trip_as_numbers(tmp_path: Path) -> None:
    out = tmp_path / "schemes.csv"
    with open_catalog() as catalog:
        catalog.add("schemes", {"name": "-minus", "created_at": "2026-12-15T14:00:00+00:00",
                                "project_json": "{}", "key_figures": {"margin_kW": -5.0, "n": 2.0}})
        catalog.export_csv("schemes", out)
    row = _rows(out)[0]
    assert row["name"] == "'-minus" and row["key_figures"] == '{"margin_kW": -5.0, "n": 2.0}'
    [scheme] = files.read_csv("schemes", out)
    assert scheme.name == "-minus" and scheme.key_figures == {"margin_kW": -5.0, "n": 2.0}


def test_a_hand_typed_leading_quote_is_kept() -> None:
    assert files.unneutralise("'abc") == "'abc" and files.unneutralise("'=abc") == "=abc"
    for text in NASTY:
        assert files.unneutralise(files.neutralise(text)) == text


def _leftovers(folder: Path) -> list[str]:
    return sorted(p.name for p in folder.iterdir() if p.name.endswith(".tmp"))


def test_a_full_disk_keeps_the_old_export_and_names_the_file(tmp_path: Path,
                                                             monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "motors.csv"
    out.write_text("the previous export\n", encoding="utf-8")

    def full(_fd: int) -> None:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))  # as the kernel reports it: no file name

    with open_catalog() as catalog:
        monkeypatch.setattr(os, "fsync", full)
        with pytest.raises(OSError) as caught:
            catalog.export_csv("motors", out)
    assert caught.value.errno == errno.ENOSPC and caught.value.filename == str(out)
    assert caught.value.strerror == (
        "cannot write the CSV file: No space left on device (the old file is unchanged)")
    assert out.read_text(encoding="utf-8") == "the previous export\n"
    assert _leftovers(tmp_path) == []


@pytest.mark.parametrize("target, problem", [
    ("missing/motors.csv", "the folder {folder} does not exist (nothing was written)"),
    ("a-folder", "it is a folder; give a file name (the old file is unchanged)"),
])
def test_a_bad_export_path_is_named_and_leaves_nothing(tmp_path: Path, target: str, problem: str) -> None:
    (tmp_path / "a-folder").mkdir()
    out = tmp_path / target
    with open_catalog() as catalog, pytest.raises(OSError) as caught:
        catalog.export_csv("motors", out)
    assert caught.value.filename == str(out)
    assert caught.value.strerror == "cannot write the CSV file: " + problem.format(folder=out.parent)
    assert _leftovers(tmp_path) == [] and _leftovers(tmp_path / "a-folder") == []


def test_the_command_names_the_export_file_not_none(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "motors.csv"

    def full(_fd: int) -> None:
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))

    assert main(["catalog", "list", "motors"]) == 0
    monkeypatch.setattr(os, "fsync", full)
    assert main(["catalog", "export", "motors", str(out)]) != 0
    err = capsys.readouterr().err
    assert f"{out}: cannot write the CSV file: No space left on device (nothing was written)" in err
    assert "None" not in err and not out.exists() and _leftovers(tmp_path) == []


@pytest.mark.parametrize("kind, text, problem", [
    ("motors", '{"name": "X", "rated_power_kW": NaN}',
     ": not valid JSON (NaN is not a number a catalog may hold)"),
    ("schemes", '[{"name": "X", "key_figures": {"a": 1e400}}]',
     " [0]: key_figures: holds a number too large to store (use finite values)"),
    ("motors", "[" * 100_000 + "]" * 100_000, ": not valid JSON (nested too deeply)"),
    ("motors", '{"name": "X", "pole_pairs": true}',
     ": pole_pairs: holds true/false where a number or text belongs"),
])
def test_json_files_with_non_finite_nested_or_true_false_values_are_refused(
        tmp_path: Path, kind: str, text: str, problem: str) -> None:
    path = tmp_path / "rows.json"
    path.write_text(text, encoding="utf-8")
    with pytest.raises(files.RecordError) as caught:
        files.read_json(kind, path)
    assert str(caught.value) == f"{path}{problem}"


def test_a_missing_or_binary_file_is_named(tmp_path: Path) -> None:
    with pytest.raises(files.RecordError) as caught:
        files.read_json("motors", tmp_path / "missing.json")
    assert str(caught.value) == f"{tmp_path / 'missing.json'}: cannot read the file (it is missing)"
    binary = tmp_path / "binary.csv"
    binary.write_bytes(b"name,provenance\nA,ok\n\xff\xfe\x00\n")
    with pytest.raises(files.RecordError) as caught:
        files.read_csv("motors", binary)
    assert str(caught.value) == f"{binary} line 3: not UTF-8 text (byte 21); save the file as UTF-8"
