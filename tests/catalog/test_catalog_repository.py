"""The catalog on a real SQLite file: seeding, user rows, CSV, migrations, corruption."""

from __future__ import annotations

import csv
import json
import math
import re
import shutil
import sqlite3
from pathlib import Path

import pytest
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext

from afc_studio import paths
from afc_studio.catalog import files
from afc_studio.catalog.orm import Base
from afc_studio.catalog.records import (
    KINDS,
    REPRESENTATIVE,
    ChainGradeRecord,
    record_to_dict,
    same_content,
)
from afc_studio.catalog.repository import (
    CatalogCorruptError,
    CatalogError,
    CatalogInputError,
    create_catalog_engine,
    default_catalog_path,
    open_catalog,
    read_seed,
    schema_head,
    upgrade_schema,
)
from afc_studio.project import load_project
from afc_studio.project.model import Chain

NEW_MOTOR = {
    "name": "TEST-900", "rated_power_kW": 900, "line_voltage_V": 3300, "frequency_Hz": 50,
    "pole_pairs": 2, "rated_speed_rpm": 1485, "rated_torque_Nm": 5788, "breakdown_torque_ratio": 2.4,
    "starting_torque_ratio": 1.8, "efficiency": 0.95, "power_factor": 0.88, "rotor_inertia_kgm2": 22,
    "rotor_resistance_ohm": 0.07,
}
NEW_GRADE = {
    "name": "grade C (maker's test)", "provenance": "fatigue test report 17", "grade": "C",
    "min_tensile_stress_MPa": 800, "fatigue_reference_range_MPa": 91.25,
    "fatigue_reference_cycles": 2.345678e5, "fatigue_slope": 3.3, "fatigue_limit_MPa": 17.5,
}
S_N_PROVENANCE = ("representative values (Basquin form, slope 3 as in offshore chain S-N curves); "
                  "verify with the manufacturer's fatigue tests")


def test_first_use_creates_and_seeds_in_the_user_data_folder(isolated_user_data: Path) -> None:
    with open_catalog() as catalog:
        assert catalog.path == isolated_user_data / "catalog.sqlite" == default_catalog_path()
        counts = {kind: len(catalog.list(kind)) for kind in KINDS}
        motors = catalog.list("motors")
    assert counts["motors"] >= 10 and counts["couplers"] >= 6 and counts["gearboxes"] >= 6
    assert counts["chains"] >= 16 and counts["sprockets"] >= counts["chains"] and counts["conveyors"] >= 1
    assert counts["schemes"] == 0 and counts["chain_grades"] == 3
    powers = [m.rated_power_kW for m in motors]
    assert min(powers) <= 250 and max(powers) >= 1600 and powers == sorted(powers)


def test_every_seed_row_has_provenance_and_the_case_study_data(example_path: Path) -> None:
    with open_catalog() as catalog:
        rows = {kind: catalog.list(kind) for kind in KINDS}
    for kind in KINDS:
        for record in rows[kind]:
            assert record.source == "seed" and record.provenance.strip(), (kind, record.name)
    motor = next(m for m in rows["motors"] if m.name == "YBSS2-1000G")
    assert (motor.rated_power_kW, motor.rated_speed_rpm, motor.rated_torque_Nm) == (1000, 1489, 6410)
    assert motor.rotor_inertia_kgm2 == pytest.approx(1115 * 0.216**2 / 2, abs=0.1)
    gearbox = next(g for g in rows["gearboxes"] if g.name == "PKPL-65Z")
    assert gearbox.total_ratio == pytest.approx(28.39, abs=0.01)
    # The example runs the seeded coupler at a working fill: its curve is the catalog's full-fill
    # curve times one factor (the torque scales with the fill), of the same family.
    coupler = next(c for c in rows["couplers"] if c.name == "562DTPKWL2-800")
    example = load_project(example_path).head.coupler
    curve = coupler.full_fill_curve()
    assert curve.speed_ratio == example.speed_ratio
    working = example.torque_coefficient[0] / curve.torque_coefficient[0]
    assert 0.1 < working < 1.0
    assert example.torque_coefficient == pytest.approx([working * x for x in curve.torque_coefficient],
                                                       rel=1e-5, abs=1e-9)
    assert coupler.fill_control == "valve"
    conveyor = next(c for c in rows["conveyors"] if c.name == "SGZ1000/2000")
    assert (conveyor.length_m, conveyor.capacity_t_h, conveyor.installed_power_kW) == (299, 2326, 2000)
    # Representative rows say so.
    assert any(REPRESENTATIVE in r.provenance for r in rows["motors"])


def test_seeded_chains_and_sprockets_obey_their_stated_formulas() -> None:
    with open_catalog() as catalog:
        chains, sprockets = catalog.list("chains"), catalog.list("sprockets")
    sizes = {(c.link_diameter_mm, c.link_pitch_mm) for c in chains}
    assert {(26, 92), (30, 108), (34, 126), (38, 137), (42, 146), (42, 152), (48, 152), (52, 170)} <= sizes
    for chain in chains:
        d = chain.link_diameter_mm
        # F_min = 2·(π d²/4)·σ per strand, σ = 630, 800, 1000 N/mm² for grades B, C, D.
        sigma = {"B": 0.63, "C": 0.8, "D": 1.0}[chain.grade]
        force_kN = chain.strands * 2 * math.pi * d**2 / 4 * sigma
        assert chain.breaking_force_kN == pytest.approx(force_kN, abs=0.1)
        stiffness = chain.strands * 0.854e11 * (d / 1e3) ** 2 / 1e6
        assert chain.axial_stiffness_MN == pytest.approx(stiffness, abs=0.1)
        assert any(s.fits(chain) for s in sprockets), chain.name
    for s in sprockets:
        half = math.pi / (2 * s.teeth)
        expected = math.hypot(s.link_pitch_mm / math.sin(half), s.link_diameter_mm / math.cos(half)) / 2e3
        assert s.pitch_radius_m == pytest.approx(expected, abs=1e-4)


def test_seeded_chain_grades_carry_the_stated_s_n_curves() -> None:
    with open_catalog() as catalog:
        grades = {g.grade: g for g in catalog.list("chain_grades")}
        chains = catalog.list("chains")
        grade_of = {c.name: catalog.grade_for(c) for c in chains}
    assert sorted(grades) == ["B", "C", "D"]
    for letter, grade in grades.items():
        assert grade.name == f"grade {letter}" and grade.source == "seed"
        assert S_N_PROVENANCE in grade.provenance
    assert [grades[g].min_tensile_stress_MPa for g in "BCD"] == [630, 800, 1000]
    c = grades["C"]
    assert (c.fatigue_reference_range_MPa, c.fatigue_reference_cycles, c.fatigue_slope,
            c.fatigue_limit_MPa) == (100, 1.2e5, 3, 20)
    for grade in (grades["B"], grades["D"]):
        scale = grade.min_tensile_stress_MPa / c.min_tensile_stress_MPa
        assert grade.fatigue_reference_range_MPa == pytest.approx(100 * scale)
        assert grade.fatigue_limit_MPa == pytest.approx(20 * scale)
        assert (grade.fatigue_reference_cycles, grade.fatigue_slope) == (1.2e5, 3)
    # Every seeded chain has its grade row, and its breaking force is that grade's stress on
    # the two legs of a link: F_min = strands·2·(π d²/4)·σ.
    for chain in chains:
        grade = grade_of[chain.name]
        assert grade is not None and grade.grade == chain.grade, chain.name
        section_mm2 = chain.strands * 2 * math.pi * chain.link_diameter_mm**2 / 4
        force_kN = section_mm2 * grade.min_tensile_stress_MPa / 1e3
        assert chain.breaking_force_kN == pytest.approx(force_kN, abs=0.1), chain.name


def test_grade_for_prefers_the_users_row_of_a_grade() -> None:
    with open_catalog() as catalog:
        chain = catalog.get("chains", "42x152 twin C")
        assert catalog.grade_for(chain) == catalog.get("chain_grades", "grade C")
        mine = catalog.add("chain_grades", NEW_GRADE)
        assert catalog.grade_for(chain) == mine
        # The project's chain names its grade the same way.
        assert catalog.grade_for(Chain(grade="D")) == catalog.get("chain_grades", "grade D")
        assert catalog.grade_for(Chain(grade="E")) is None


@pytest.mark.parametrize("changes, message", [
    ({"fatigue_slope": -1}, r"fatigue_slope = -1: .*\(allowed > 0 and ≤ 20\)$"),
    ({"fatigue_reference_cycles": 0}, r"fatigue_reference_cycles = 0: .*\(allowed > 0 and ≤ 1e\+12\)$"),
    ({"fatigue_limit_MPa": -3}, r"fatigue_limit_MPa = -3: .*\(allowed ≥ 0 and ≤ 2000 MPa\)$"),
    ({"fatigue_limit_MPa": 95}, r"fatigue_limit_MPa = 95: must be below fatigue_reference_range_MPa = 91.25"),
    ({"fatigue_reference_range_MPa": 900, "fatigue_limit_MPa": 20},
     r"fatigue_reference_range_MPa = 900: must not exceed min_tensile_stress_MPa = 800"),
    ({"grade": ""}, r"grade = \"\": String should have at least 1 character"),
])
def test_a_bad_grade_row_is_rejected_naming_field_value_and_range(tmp_path: Path, changes: dict,
                                                                  message: str) -> None:
    with open_catalog() as catalog:
        before = catalog.list("chain_grades")
        with pytest.raises(CatalogInputError, match=message):
            catalog.add("chain_grades", {**NEW_GRADE, **changes})
        # The same row in a CSV import is refused with its line, and nothing is stored.
        out = tmp_path / "grades.csv"
        files.write_csv("chain_grades", [], out)
        with out.open("a", newline="", encoding="utf-8") as handle:
            row = {**NEW_GRADE, **changes}
            csv.writer(handle).writerow([row.get(c, "") for c in files.csv_columns("chain_grades")])
        with pytest.raises(CatalogInputError, match=f"{re.escape(str(out))} line 2: "):
            catalog.import_csv("chain_grades", out)
        assert catalog.list("chain_grades") == before


def test_chain_grades_csv_round_trip(tmp_path: Path) -> None:
    out = tmp_path / "chain_grades.csv"
    with open_catalog() as catalog:
        catalog.add("chain_grades", NEW_GRADE)
        before = catalog.list("chain_grades")
        assert catalog.export_csv("chain_grades", out) == 4
    assert out.read_text(encoding="utf-8").splitlines()[0] == (
        "name,provenance,source,grade,min_tensile_stress_MPa,fatigue_reference_range_MPa,"
        "fatigue_reference_cycles,fatigue_slope,fatigue_limit_MPa")
    again = files.read_csv("chain_grades", out)
    assert all(same_content(a, b) for a, b in zip(before, again, strict=True))
    with open_catalog(tmp_path / "other" / "catalog.sqlite") as other:
        summary = other.import_csv("chain_grades", out)
        assert (summary.added, summary.updated, summary.unchanged) == (1, 0, 3)
        mine = other.get("chain_grades", NEW_GRADE["name"])
    assert isinstance(mine, ChainGradeRecord) and mine.source == "user"
    assert record_to_dict(mine) | {"id": None, "source": None} == {**NEW_GRADE, "id": None, "source": None}


def test_add_edit_delete_and_validation_messages() -> None:
    with open_catalog() as catalog:
        added = catalog.add("motors", NEW_MOTOR)
        assert added.source == "user" and added.id is not None
        with pytest.raises(CatalogInputError, match="already in the catalog"):
            catalog.add("motors", NEW_MOTOR)
        with pytest.raises(CatalogInputError, match=r"rated_power_kW = -5: .*allowed ≥ 1 and ≤ 10000 kW"):
            catalog.add("motors", {**NEW_MOTOR, "name": "BAD", "rated_power_kW": -5})
        with pytest.raises(CatalogInputError, match="rated_speed_rpm = 1600: must be below the synchronous"):
            catalog.add("motors", {**NEW_MOTOR, "name": "BAD", "rated_speed_rpm": 1600})
        with pytest.raises(CatalogInputError, match="colour: unknown field"):
            catalog.add("motors", {**NEW_MOTOR, "name": "BAD", "colour": "red"})
        edited = catalog.update("motors", "YBSS2-1000G", {"efficiency": 0.96})
        assert (edited.efficiency, edited.source) == (0.96, "user")
        catalog.delete("motors", "TEST-900")
        assert catalog.find("motors", "TEST-900") is None
        with pytest.raises(CatalogInputError, match="'TEST-900' is not in the catalog"):
            catalog.get("motors", "TEST-900")
        assert catalog.get("motors", edited.id) == edited


def test_user_rows_survive_reseeding_and_changed_seed_data(tmp_path: Path,
                                                           monkeypatch: pytest.MonkeyPatch) -> None:
    with open_catalog() as catalog:
        catalog.add("motors", NEW_MOTOR)
        catalog.update("motors", "YBSS2-1000G", {"efficiency": 0.96})
        catalog.delete("motors", "YBSS-250")
        summary = catalog.reseed()
        assert summary.added == 1 and summary.kept_user == 1 and summary.updated == 0
    # New seed data: every seed motor changes its power factor.
    seed = tmp_path / "database"
    shutil.copytree(paths.database_dir(), seed)
    text = (seed / "motors.csv").read_text(encoding="utf-8")
    rows = list(csv.DictReader(text.splitlines()))
    for row in rows:
        row["power_factor"] = "0.9"
    with (seed / "motors.csv").open("w", newline="", encoding="utf-8") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    monkeypatch.setattr(paths, "database_dir", lambda: seed)
    with open_catalog() as catalog:
        motors = {m.name: m for m in catalog.list("motors")}
    assert motors["TEST-900"].power_factor == 0.88 and motors["TEST-900"].source == "user"
    assert motors["YBSS2-1000G"].efficiency == 0.96 and motors["YBSS2-1000G"].power_factor == 0.89
    assert all(m.power_factor == 0.9 for m in motors.values() if m.source == "seed")


def test_csv_round_trip(tmp_path: Path) -> None:
    with open_catalog() as catalog:
        catalog.add("motors", NEW_MOTOR)
        for kind in KINDS[:-1]:
            out = tmp_path / f"{kind}.csv"
            count = catalog.export_csv(kind, out)
            before = catalog.list(kind)
            assert count == len(before)
            again = files.read_csv(kind, out)
            assert all(same_content(a, b) for a, b in zip(before, again, strict=True)), kind
            # Importing what was exported changes nothing.
            summary = catalog.import_csv(kind, out)
            assert (summary.added, summary.updated, summary.unchanged) == (0, 0, count)
            assert catalog.list(kind) == before
    # Into a fresh catalog elsewhere: the user row arrives as it was.
    with open_catalog(tmp_path / "other" / "catalog.sqlite") as other:
        summary = other.import_csv("motors", tmp_path / "motors.csv")
        assert summary.added == 1
        assert other.get("motors", "TEST-900").rotor_inertia_kgm2 == 22


def test_csv_import_replaces_user_rows_and_edits_seed_rows(tmp_path: Path) -> None:
    with open_catalog() as catalog:
        catalog.export_csv("gearboxes", tmp_path / "g.csv")
        rows = list(csv.DictReader((tmp_path / "g.csv").open(encoding="utf-8")))
        rows[0]["efficiency"] = "0.93"
        rows.append({**rows[1], "name": "MY-GEARBOX", "stage_ratios": "[3, 3, 3]"})
        with (tmp_path / "g.csv").open("w", newline="", encoding="utf-8") as handle:
            writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
        summary = catalog.import_csv("gearboxes", tmp_path / "g.csv")
        assert (summary.added, summary.updated) == (1, 1)
        changed = catalog.get("gearboxes", rows[0]["name"])
        assert (changed.efficiency, changed.source) == (0.93, "user")
        assert catalog.get("gearboxes", "MY-GEARBOX").total_ratio == pytest.approx(27.0)


def test_broken_csv_is_reported_by_line_and_leaves_the_catalog_unchanged(tmp_path: Path) -> None:
    with open_catalog() as catalog:
        out = tmp_path / "motors.csv"
        catalog.export_csv("motors", out)
        before = [catalog.list(kind) for kind in KINDS]
        with out.open(newline="", encoding="utf-8") as handle:
            header, *rows = list(csv.reader(handle))
        good = [*rows[0]]
        good[header.index("name")] = "NEW-GOOD"
        broken = [*rows[1]]
        broken[header.index("pole_pairs")] = "0"
        lots = [*rows[2]]
        lots[header.index("rated_power_kW")] = "lots"
        with out.open("w", newline="", encoding="utf-8") as handle:
            csv.writer(handle).writerows([header, good, broken, lots, good])
        with pytest.raises(CatalogInputError) as caught:
            catalog.import_csv("motors", out)
        message = str(caught.value)
        assert f"{out} line 3: pole_pairs = \"0\"" in message and "≥ 1" in message
        assert f"{out} line 4: rated_power_kW = \"lots\"" in message
        assert f"{out} line 5: name = 'NEW-GOOD': already used on line 2" in message
        assert [catalog.list(kind) for kind in KINDS] == before
        # A file with an unknown column is refused as a whole.
        (tmp_path / "x.csv").write_text("name,colour\nA,red\n", encoding="utf-8")
        with pytest.raises(CatalogInputError, match=r"line 1: unknown column\(s\) colour"):
            catalog.import_csv("motors", tmp_path / "x.csv")
        with pytest.raises(CatalogInputError, match="cannot read"):
            catalog.import_csv("motors", tmp_path / "missing.csv")


def test_migrations_from_the_first_schema_keep_user_rows(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    engine = create_catalog_engine(path)
    upgrade_schema(engine, "0001")
    with sqlite3.connect(path) as db:
        assert "design_schemes" not in {r[0] for r in db.execute("SELECT name FROM sqlite_master")}
        columns = ", ".join(NEW_MOTOR) + ", provenance, source"
        marks = ", ".join("?" for _ in range(len(NEW_MOTOR) + 2))
        db.execute(f"INSERT INTO motors ({columns}) VALUES ({marks})", [*NEW_MOTOR.values(), "mine", "user"])
    engine.dispose()
    with open_catalog(path) as catalog:
        mine = catalog.get("motors", "TEST-900")
        assert (mine.source, mine.provenance, mine.rated_torque_Nm) == ("user", "mine", 5788)
        assert len(catalog.list("motors")) == len(read_seed()["motors"]) + 1
        assert catalog.list("schemes") == []
        assert {g.grade for g in catalog.list("chain_grades")} == {"B", "C", "D"}
    with sqlite3.connect(path) as db:
        assert db.execute("SELECT version_num FROM alembic_version").fetchall() == [(schema_head(),)]


def _tables(path: Path) -> dict[str, list[tuple]]:
    """Every row of every catalog table, in id (or key) order."""
    with sqlite3.connect(path) as db:
        names = [r[0] for r in db.execute("SELECT name FROM sqlite_master WHERE type = 'table'")]
        return {name: db.execute(f"SELECT * FROM {name} ORDER BY 1").fetchall()
                for name in names if name != "alembic_version"}


def _insert(db: sqlite3.Connection, table: str, values: dict) -> None:
    cells = {k: json.dumps(v) if isinstance(v, dict | list) else v for k, v in values.items()}
    db.execute(f"INSERT INTO {table} ({', '.join(cells)}) VALUES ({', '.join('?' for _ in cells)})",
               list(cells.values()))


def test_migration_from_0002_adds_the_grades_and_keeps_user_rows(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    engine = create_catalog_engine(path)
    upgrade_schema(engine, "0002")
    engine.dispose()
    # User rows as a catalog written before chain grades existed holds them.
    chain = {"name": "42x152 twin D", "link_diameter_mm": 42, "link_pitch_mm": 152, "grade": "D",
             "strands": 2, "breaking_force_kN": 5541.8, "mass_per_m_kg": 172.9, "axial_stiffness_MN": 301.3}
    scheme = {"name": "mine", "created_at": "2024-05-01T10:00:00+00:00", "project_json": "{}",
              "key_figures": {"power_demand_kW": 1720.0}}
    with sqlite3.connect(path) as db:
        for table, values in (("motors", NEW_MOTOR), ("chains", chain), ("design_schemes", scheme)):
            _insert(db, table, {**values, "provenance": "mine", "source": "user"})
        _insert(db, "catalog_meta", {"key": "seed_fingerprint", "value": "of the old seed files"})
    before = _tables(path)
    assert "chain_grades" not in before
    engine = create_catalog_engine(path)
    upgrade_schema(engine, "0003")
    engine.dispose()
    # 0003 adds an empty table and leaves every other one as it was.
    after = _tables(path)
    assert after.pop("chain_grades") == [] and after == before
    with open_catalog(path) as catalog:
        assert catalog.get("motors", "TEST-900").rated_torque_Nm == 5788
        mine = catalog.get("chains", "42x152 twin D")
        assert (mine.source, mine.provenance, mine.breaking_force_kN) == ("user", "mine", 5541.8)
        assert catalog.get("schemes", "mine").key_figures == {"power_demand_kW": 1720.0}
        grades = catalog.list("chain_grades")
        assert [(g.name, g.source) for g in grades] == [(f"grade {x}", "seed") for x in "BCD"]
        assert catalog.grade_for(mine) == grades[2]
    reopened = _tables(path)
    for table in ("motors", "chains", "design_schemes"):
        # Later revisions add columns after the old ones (0004: a motor's low speed, a chain's arrangement).
        width = len(before[table][0])
        assert set(before[table]) <= {row[:width] for row in reopened[table]}, table
    with sqlite3.connect(path) as db:
        assert db.execute("SELECT version_num FROM alembic_version").fetchall() == [(schema_head(),)]



def test_migration_0004_keeps_a_users_reference_conveyor_and_gives_it_a_layout(tmp_path: Path) -> None:
    path = tmp_path / "old.sqlite"
    engine = create_catalog_engine(path)
    upgrade_schema(engine, "0003")
    engine.dispose()
    conveyors = [{"name": f"MY/{n}", "length_m": 250, "capacity_t_h": 1800, "chain_speed_m_s": 1.4,
                  "installed_power_kW": 1400, "drive_count": n, "chain": "2 × 34 mm"} for n in (1, 2, 3, 4)]
    chains = [{"name": f"34x126 x{n}", "link_diameter_mm": 34, "link_pitch_mm": 126, "grade": "C",
               "strands": n, "breaking_force_kN": 1452.7 * n, "mass_per_m_kg": 100.0,
               "axial_stiffness_MN": 98.7 * n} for n in (1, 2, 3)]
    with sqlite3.connect(path) as db:
        for table, rows in (("reference_conveyors", conveyors), ("chains", chains), ("motors", [NEW_MOTOR])):
            for values in rows:
                _insert(db, table, {**values, "provenance": "mine", "source": "user"})
    with open_catalog(path) as catalog:
        mine = {c.name: c for c in catalog.list("conveyors") if c.source == "user"}
        assert [mine[f"MY/{n}"].layout for n in (1, 2, 3, 4)] == ["1+0", "1+1", "2+1", "2+2"]
        three = mine["MY/3"]
        assert (three.provenance, three.chain, three.installed_power_kW) == ("mine", "2 × 34 mm", 1400)
        assert (three.motor, three.coupler, three.gearbox, three.sprocket) == ("", "", "", "")
        arrangements = [catalog.get("chains", f"34x126 x{n}").arrangement for n in (1, 2, 3)]
        assert arrangements == ["single-centre", "twin", None]
        motor = catalog.get("motors", "TEST-900")
        assert not motor.two_speed and motor.rated_torque_Nm == 5788
        assert all(s.arrangement is not None for s in catalog.list("sprockets"))
        # The seed rows arrived with their layouts and power trains beside the user's.
        assert catalog.get("conveyors", "SGZ1400/4800").layout == "2+1"


def test_migrated_schema_matches_the_tables() -> None:
    with open_catalog() as catalog:
        path = catalog.path
    engine = create_catalog_engine(path)
    with engine.connect() as connection:
        diff = compare_metadata(MigrationContext.configure(connection), Base.metadata)
    engine.dispose()
    assert diff == []


@pytest.mark.parametrize("content, problem", [
    (b"this is not a database at all, just text" * 10, "not an SQLite database"),
    (b"SQLite format 3\x00" + b"\x00" * 84 + b"\xff" * 4000, "catalog database"),
])
def test_corrupt_file_is_reported_and_moved_aside_intact(isolated_user_data: Path, content: bytes,
                                                          problem: str) -> None:
    path = isolated_user_data / "catalog.sqlite"
    isolated_user_data.mkdir(parents=True, exist_ok=True)
    path.write_bytes(content)
    with pytest.raises(CatalogCorruptError, match=problem) as caught:
        open_catalog()
    aside = caught.value.moved_to
    assert str(path) in str(caught.value) and f"moved to {aside}" in str(caught.value)
    assert re.fullmatch(r"catalog\.sqlite\.corrupt-\d{8}T\d{6}", aside.name)
    assert aside.read_bytes() == content and not path.exists()
    # The next open starts afresh; the moved file is left as it was.
    with open_catalog() as catalog:
        assert len(catalog.list("motors")) == len(read_seed()["motors"])
    assert aside.read_bytes() == content


def test_truncated_catalog_is_reported(tmp_path: Path) -> None:
    with open_catalog(tmp_path / "c.sqlite") as catalog:
        catalog.add("motors", NEW_MOTOR)
    data = (tmp_path / "c.sqlite").read_bytes()
    (tmp_path / "c.sqlite").write_bytes(data[: len(data) // 2])
    with pytest.raises(CatalogError, match=re.escape(str(tmp_path / "c.sqlite"))) as caught:
        open_catalog(tmp_path / "c.sqlite")
    assert "damaged" in str(caught.value) or "unreadable" in str(caught.value)


def test_foreign_and_newer_files_are_refused(tmp_path: Path) -> None:
    foreign = tmp_path / "foreign.sqlite"
    with sqlite3.connect(foreign) as db:
        db.execute("CREATE TABLE photos (id INTEGER)")
    with pytest.raises(CatalogError, match="not an AFC Studio catalog"):
        open_catalog(foreign)
    with open_catalog(tmp_path / "new.sqlite"):
        pass
    with sqlite3.connect(tmp_path / "new.sqlite") as db:
        db.execute("UPDATE alembic_version SET version_num = '9999'")
    with pytest.raises(CatalogError, match=r"'9999' is unknown .* newer version"):
        open_catalog(tmp_path / "new.sqlite")


def test_a_damaged_row_is_reported_not_half_loaded(tmp_path: Path) -> None:
    path = tmp_path / "c.sqlite"
    with open_catalog(path):
        pass
    with sqlite3.connect(path) as db:
        db.execute("UPDATE gearboxes SET stage_ratios = '[2.0]' WHERE name = 'PKPL-65Z'")
    with open_catalog(path) as catalog:
        with pytest.raises(CatalogError, match=r"(?s)gearboxes row 'PKPL-65Z'.*shaft") as caught:
            catalog.list("gearboxes")
        assert str(path) in str(caught.value)


def test_schemes_save_the_project_and_its_figures(example_path: Path) -> None:
    project = load_project(example_path)
    with open_catalog() as catalog:
        scheme = catalog.save_scheme("first try", project, {"power_demand_kW": 1720.0})
        assert scheme.key_figures == {"power_demand_kW": 1720.0}
        assert catalog.load_scheme("first try") == project
        with pytest.raises(CatalogInputError, match="already in the catalog"):
            catalog.save_scheme("first try", project, {})
        project.name = "changed"
        catalog.save_scheme("first try", project, {"power_demand_kW": 1.0}, replace=True)
        assert catalog.load_scheme("first try").name == "changed"
        assert [s.name for s in catalog.list("schemes")] == ["first try"]
        listed = json.loads(json.dumps(record_to_dict(catalog.list("schemes")[0])))
        assert listed["key_figures"] == {"power_demand_kW": 1.0}
