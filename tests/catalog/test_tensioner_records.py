"""Catalog records of tail tensioners (issue 16): seeded with provenance, listed by the CLI,
through CSV and back, and a project's tensioner from a record."""

from __future__ import annotations

import dataclasses
import math

import pytest

from afc_studio.catalog import files
from afc_studio.catalog.records import (
    REPRESENTATIVE,
    RecordError,
    TensionerRecord,
    same_content,
    validate_record,
)
from afc_studio.catalog.repository import open_catalog
from afc_studio.cli import main
from afc_studio.project.model import Tensioner


def _seeded() -> list[TensionerRecord]:
    with open_catalog() as catalog:
        return [r for r in catalog.list("tensioners") if isinstance(r, TensionerRecord)]


def test_the_seeded_tensioners_are_representative_hydraulic_tail_tensioners() -> None:
    found = _seeded()
    assert 3 <= len(found) <= 4
    for record in found:
        assert REPRESENTATIVE in record.provenance and record.source == "seed"
        assert 0.5 <= record.stroke_m <= 1.0
        assert record.friction_sliding_kN <= record.friction_static_kN
        assert record.max_force_kN == pytest.approx(
            record.relief_pressure_bar * record.cylinder_area_cm2 / 100)
    # Two cylinders of the bore in the name: A = 2·π·d²/4.
    bore_mm = {r.name: float(r.name.split("x")[1].split("-")[0]) for r in found}
    for record in found:
        assert record.cylinder_area_cm2 == pytest.approx(
            2 * math.pi * (bore_mm[record.name] / 20) ** 2, abs=0.05)


def test_a_record_gives_a_project_its_tensioner() -> None:
    record = next(r for r in _seeded() if r.name == "HTT-2x160-800")
    tensioner = record.settings(mode="pressure", start_extension_m=0.3)
    assert isinstance(tensioner, Tensioner)
    assert (tensioner.name, tensioner.mode, tensioner.start_extension_m) == (record.name, "pressure", 0.3)
    hardware = {k.name for k in dataclasses.fields(TensionerRecord)} & set(Tensioner.model_fields)
    assert len(hardware) == 13  # name and the twelve hardware fields
    assert all(getattr(tensioner, k) == getattr(record, k) for k in hardware)
    # The record's field descriptions are the project's.
    for name in hardware - {"name"}:
        assert Tensioner.model_fields[name].description


def test_a_tensioner_whose_sliding_friction_exceeds_its_static_is_refused() -> None:
    data = {k: v for k, v in vars(_seeded()[0]).items() if k not in ("id", "source")}
    with pytest.raises(RecordError, match="friction_sliding_kN = 99: must be ≤ friction_static_kN"):
        validate_record("tensioners", {**data, "name": "odd", "friction_sliding_kN": 99.0,
                                       "friction_static_kN": 10.0})
    with pytest.raises(RecordError, match="stroke_m"):
        validate_record("tensioners", {**data, "name": "odd", "stroke_m": 0.0})


def test_tensioners_go_through_csv_and_back(tmp_path) -> None:
    out = tmp_path / "tensioners.csv"
    with open_catalog() as catalog:
        data = {k: v for k, v in vars(catalog.get("tensioners", "HTT-2x160-800")).items()
                if k not in ("id", "source")}
        catalog.add("tensioners", {**data, "name": "site HTT", "provenance": "site survey",
                                   "stroke_m": 0.65})
        before = catalog.list("tensioners")
        catalog.export_csv("tensioners", out)
    again = files.read_csv("tensioners", out)
    assert [r.name for r in again] == [r.name for r in before]
    assert all(same_content(a, b) for a, b in zip(before, again, strict=True))
    with open_catalog(tmp_path / "other.sqlite") as other:
        assert other.import_csv("tensioners", out).added == 1
        assert same_content(other.get("tensioners", "site HTT"),
                            next(r for r in before if r.name == "site HTT"))


def test_the_cli_lists_the_tensioners(capsys) -> None:
    assert main(["catalog", "list", "tensioners"]) == 0
    out = capsys.readouterr().out
    assert all(r.name in out for r in _seeded())
    assert "stroke m" in out and "F_max kN" in out
