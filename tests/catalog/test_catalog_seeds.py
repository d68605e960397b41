"""Issue 17: the seeded catalog spans every face from a 40 kW single drive to 3 × 1600 kW, and
every seed record is physically consistent (nameplates, chain strength, sprocket geometry)."""

from __future__ import annotations

import csv
import dataclasses
import itertools
import math
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from afc_studio.catalog import files
from afc_studio.catalog.records import ARRANGEMENT_STRANDS, RecordError, record_to_dict
from afc_studio.catalog.repository import CatalogInputError, CatalogRepository, open_catalog
from afc_studio.design.preliminary import preliminary_design
from afc_studio.design.reference import project_from_reference
from afc_studio.design.settle import settle_selection
from afc_studio.project import load_project

SIGMA_MPA = {"B": 630, "C": 800, "D": 1000}


@pytest.fixture
def catalog() -> Iterator[CatalogRepository]:
    with open_catalog() as repository:
        yield repository


@pytest.fixture
def rows(catalog: CatalogRepository) -> dict[str, list[Any]]:
    return {kind: catalog.list(kind) for kind in ("motors", "couplers", "gearboxes", "chains", "sprockets",
                                                  "conveyors")}


def rated_speed_rad_s(rpm: float) -> float:
    return rpm * math.pi / 30


def strong_enough(gearbox: Any, motor: Any) -> bool:
    output_Nm = motor.rated_torque_Nm * gearbox.total_ratio * gearbox.efficiency
    return gearbox.rated_output_torque_kNm * 1e3 >= output_Nm


def covers(coupler: Any, motor: Any) -> bool:
    low, high = coupler.power_range_kW(motor.rated_speed_rpm)
    return low <= motor.rated_power_kW <= high


def test_the_seeds_span_30_to_1600_kW_at_every_voltage(rows: dict[str, list[Any]]) -> None:
    motors = rows["motors"]
    assert min(m.rated_power_kW for m in motors) == 30 and max(m.rated_power_kW for m in motors) == 1600
    for voltage in (660, 1140, 3300):
        at = [m for m in motors if m.line_voltage_V == voltage]
        assert len(at) >= 5, voltage
        assert any(m.two_speed for m in at) and any(not m.two_speed for m in at), voltage
    two_speed = [m.rated_power_kW for m in motors if m.two_speed]
    assert min(two_speed) <= 40 and max(two_speed) == 1600
    couplers = rows["couplers"]
    assert {c.fill_control for c in couplers} == {"constant", "valve"}
    assert min(c.max_power_kW for c in couplers if c.fill_control == "constant") < 40
    torques = [g.rated_output_torque_kNm for g in rows["gearboxes"]]
    assert min(torques) <= 20 and max(torques) >= 350
    layouts = {c.layout for c in rows["conveyors"]}
    assert len(rows["conveyors"]) >= 12 and {"1+0", "1+1", "2+1"} <= layouts
    powers = [c.installed_power_kW for c in rows["conveyors"]]
    assert min(powers) == 40 and max(powers) == 4800


def test_chains_from_14x50_to_60x181_in_every_arrangement_and_grade(rows: dict[str, list[Any]]) -> None:
    chains, sprockets = rows["chains"], rows["sprockets"]
    for arrangement in ARRANGEMENT_STRANDS:
        sizes = {c.size for c in chains if c.arrangement == arrangement}
        assert {"14x50", "18x64", "42x152", "60x181"} <= sizes, arrangement
    assert {c.grade for c in chains} == set(SIGMA_MPA)
    for chain in chains:
        assert chain.strands == ARRANGEMENT_STRANDS[chain.arrangement], chain.name
        teeth = sorted(s.teeth for s in sprockets if s.fits(chain))
        assert teeth == [5, 6, 7, 8], chain.name
    # A twin and a double-centre wheel are not interchangeable, though both take two strands.
    twin = next(c for c in chains if c.name == "26x92 twin C")
    assert not any(s.fits(twin) for s in sprockets if s.arrangement == "double-centre")


def test_every_motor_nameplate_adds_up(rows: dict[str, list[Any]]) -> None:
    motors = rows["motors"]
    for m in motors:
        torque = m.rated_power_kW * 1e3 / rated_speed_rad_s(m.rated_speed_rpm)
        assert m.rated_torque_Nm == pytest.approx(torque, rel=0.01), m.name
        slip = 1 - m.rated_speed_rpm / m.synchronous_speed_rpm
        assert 0.004 <= slip <= 0.025, m.name
        assert 0.9 <= m.efficiency <= 0.97 and 0.82 <= m.power_factor <= 0.92, m.name
        assert 1.5 <= m.starting_torque_ratio < m.breakdown_torque_ratio <= 3.0, m.name
        if m.two_speed:
            # A pole-changing winding: more poles, below its synchronous speed, about the same torque.
            assert m.low_speed_pole_pairs == 2 * m.pole_pairs
            assert m.low_speed_rpm < 60 * m.frequency_Hz / m.low_speed_pole_pairs
            low_torque = m.low_speed_power_kW * 1e3 / rated_speed_rad_s(m.low_speed_rpm)
            assert low_torque == pytest.approx(m.rated_torque_Nm, rel=0.1), m.name
    # A bigger motor has the bigger rotor.
    for a, b in itertools.combinations(motors, 2):
        if a.rated_power_kW < b.rated_power_kW:
            assert a.rotor_inertia_kgm2 < b.rotor_inertia_kgm2, (a.name, b.name)


def test_every_motor_has_a_coupler_and_a_gearbox(rows: dict[str, list[Any]]) -> None:
    for motor in rows["motors"]:
        assert any(covers(c, motor) for c in rows["couplers"]), motor.name
        assert any(strong_enough(g, motor) for g in rows["gearboxes"]), motor.name


def test_couplers_and_gearboxes_follow_their_scaling_rules(rows: dict[str, list[Any]]) -> None:
    # The power ranges come from the λ(i) curve the case study's coupler had before its
    # calibration, the curve every scaled coupler carries.
    uncalibrated = next(c for c in rows["couplers"] if c.name == "YOX-400").full_fill_curve()
    lam = float(np.interp(0.95, uncalibrated.speed_ratio, uncalibrated.torque_coefficient))
    for c in rows["couplers"]:
        omega = rated_speed_rad_s(c.reference_speed_rpm)
        expected_kW = lam * c.fluid_density_kg_m3 * c.diameter_m**5 * omega**3 / 1e3
        assert c.max_power_kW == pytest.approx(expected_kW, rel=0.02), c.name
        assert c.min_power_kW == pytest.approx(0.6 * c.max_power_kW, rel=0.02), c.name
        assert c.impeller_inertia_kgm2 == pytest.approx(6.92 * (c.diameter_m / 0.517) ** 5, rel=0.02), c.name
        assert (c.fill_control == "valve") == (len(c.torque_curves) == 3), c.name
    gearboxes = sorted(rows["gearboxes"], key=lambda g: g.rated_output_torque_kNm)
    for g in gearboxes:
        assert len(g.stage_ratios) == 3 and 15 <= g.total_ratio <= 40, g.name
    for a, b in itertools.pairwise(gearboxes):
        assert a.shaft_inertias_kgm2[-1] <= b.shaft_inertias_kgm2[-1], (a.name, b.name)


def test_chains_grow_stronger_with_the_wire_and_sprockets_follow_the_pocket_geometry(
        rows: dict[str, list[Any]]) -> None:
    chains = rows["chains"]
    for chain in chains:
        d = chain.link_diameter_mm
        force_kN = chain.strands * 2 * math.pi * d**2 / 4 * SIGMA_MPA[chain.grade] / 1e3
        assert chain.breaking_force_kN == pytest.approx(force_kN, abs=0.1), chain.name
    for _, group in itertools.groupby(
            sorted(chains, key=lambda c: (c.arrangement, c.grade, c.link_diameter_mm)),
            key=lambda c: (c.arrangement, c.grade)):
        for a, b in itertools.pairwise(group):
            if a.link_diameter_mm < b.link_diameter_mm:
                assert a.breaking_force_kN < b.breaking_force_kN and a.mass_per_m_kg < b.mass_per_m_kg, (
                    a.name, b.name)
    for s in rows["sprockets"]:
        half = math.pi / (2 * s.teeth)
        radius = math.hypot(s.link_pitch_mm / math.sin(half), s.link_diameter_mm / math.cos(half)) / 2e3
        assert s.pitch_radius_m == pytest.approx(radius, abs=1e-4), s.name


def test_every_reference_conveyor_names_a_power_train_that_fits_it(catalog: CatalogRepository,
                                                                   rows: dict[str, list[Any]]) -> None:
    for ref in rows["conveyors"]:
        motor, coupler = catalog.get("motors", ref.motor), catalog.get("couplers", ref.coupler)
        gearbox, sprocket = catalog.get("gearboxes", ref.gearbox), catalog.get("sprockets", ref.sprocket)
        chain = catalog.get("chains", ref.chain)
        assert ref.installed_power_kW == ref.drive_count * motor.rated_power_kW, ref.name
        assert covers(coupler, motor) and strong_enough(gearbox, motor) and sprocket.fits(chain), ref.name
        speed = rated_speed_rad_s(motor.rated_speed_rpm) / gearbox.total_ratio * sprocket.pitch_radius_m
        assert speed == pytest.approx(ref.chain_speed_m_s, rel=0.06), ref.name


def test_the_example_selection_is_kept(example_path: Path, catalog: CatalogRepository) -> None:
    selection = settle_selection(load_project(example_path), catalog, {}).selection
    for drive in selection.drives:
        assert (drive.motor.name, drive.coupler.name, drive.gearbox.name) == (
            "YBSS2-1000G", "562DTPKWL2-800", "PKPL-65Z")


@pytest.mark.parametrize("heads, tails, demand_kW", [(1, 1, 17.3), (1, 0, 34.5)])
def test_a_100_m_face_of_150_t_h_finds_its_parts(example_path: Path, catalog: CatalogRepository,
                                                 heads: int, tails: int, demand_kW: float) -> None:
    """The small face: 100 m, 150 t/h at 0.86 m/s, a 14×50 twin chain (19 kg/m), 48 kg/m of coal."""
    reference = dataclasses.replace(catalog.get("conveyors", "SGB420/40"), head_drives=heads,
                                    tail_drives=tails)
    project = project_from_reference(catalog, reference, load_project(example_path))
    assert project.chain.name == "14x50 twin C" and project.chain.mass_per_m_kg == pytest.approx(19.2)
    assert project.material.bulk_mass_per_m_kg == pytest.approx(48.4, abs=0.1)
    design = preliminary_design(project, drives=2 if tails else 1)
    demand = design.drive_power_W[0] / 1e3
    assert demand == pytest.approx(demand_kW, rel=0.05)
    chain = catalog.get("chains", "14x50 twin C")
    assert chain.breaking_force_kN * 1e3 >= design.required_chain_safety_factor * design.max_static_tension_N
    motors = [m for m in catalog.list("motors") if m.rated_power_kW >= design.power_margin * demand
              and m.rated_power_kW <= 2 * design.power_margin * demand]
    assert motors
    for motor in motors:
        assert any(covers(c, motor) for c in catalog.list("couplers")), motor.name
        pairs = [(g, s) for g in catalog.list("gearboxes") for s in catalog.list("sprockets")
                 if strong_enough(g, motor) and s.fits(chain)]
        omega = rated_speed_rad_s(motor.rated_speed_rpm)
        speeds = [omega / g.total_ratio * s.pitch_radius_m for g, s in pairs]
        assert any(abs(v / 0.86 - 1) <= 0.03 for v in speeds), motor.name


def _write(path: Path, header: list[str], rows: list[list[Any]]) -> Path:
    with path.open("w", newline="", encoding="utf-8") as handle:
        csv.writer(handle).writerows([header, *rows])
    return path


def test_an_old_conveyors_csv_with_a_drive_count_imports(tmp_path: Path, catalog: CatalogRepository) -> None:
    header = ["name", "provenance", "length_m", "capacity_t_h", "chain_speed_m_s", "installed_power_kW",
              "drive_count", "chain"]
    old = _write(tmp_path / "old.csv", header, [["MY/1", "mine", 150, 300, 1.0, 110, 1, "18x64 twin C"],
                                                ["MY/3", "mine", 300, 3000, 1.6, 3000, 3, "48x152 twin C"]])
    assert catalog.import_csv("conveyors", old).added == 2
    one, three = catalog.get("conveyors", "MY/1"), catalog.get("conveyors", "MY/3")
    assert (one.layout, three.layout, three.motor, three.sprocket) == ("1+0", "2+1", "", "")
    # Export → import gives the rows back, in today's columns.
    out = tmp_path / "new.csv"
    catalog.export_csv("conveyors", out)
    assert "head_drives" in out.read_text(encoding="utf-8").splitlines()[0]
    again = {r.name: r for r in files.read_csv("conveyors", out)}
    assert record_to_dict(again["MY/3"]) | {"id": None, "source": None} == record_to_dict(three) | {
        "id": None, "source": None}
    bad = _write(tmp_path / "bad.csv", header, [["MY/9", "", 150, 300, 1.0, 110, 9, "x"]])
    with pytest.raises(CatalogInputError, match=r'bad.csv line 2: drive_count = "9": must be a whole number'):
        catalog.import_csv("conveyors", bad)


def test_a_two_speed_motor_and_its_low_speed_round_trip(tmp_path: Path, catalog: CatalogRepository) -> None:
    seed = catalog.get("motors", "YBSD-315/160-4/8")
    mine = catalog.add("motors", {**record_to_dict(seed), "name": "MY-2SPEED", "low_speed_rpm": 735.0})
    out = tmp_path / "motors.csv"
    catalog.export_csv("motors", out)
    again = {r.name: r for r in files.read_csv("motors", out)}
    assert again["MY-2SPEED"].low_speed_rpm == 735.0 and again["YBS-30/660"].low_speed_rpm is None
    assert record_to_dict(again["MY-2SPEED"]) | {"id": None, "source": None} == record_to_dict(mine) | {
        "id": None, "source": None}
    partial = {**record_to_dict(seed), "name": "HALF", "low_speed_rpm": None}
    with pytest.raises(CatalogInputError, match="a two-speed motor gives all of low_speed_pole_pairs"):
        catalog.add("motors", partial)
    with pytest.raises(CatalogInputError, match="low_speed_pole_pairs = 2: must exceed pole_pairs = 2"):
        catalog.add("motors", {**partial, "low_speed_rpm": 735.0, "low_speed_pole_pairs": 2})


def test_a_chain_arrangement_must_match_its_strands(catalog: CatalogRepository) -> None:
    twin = record_to_dict(catalog.get("chains", "26x92 twin C"))
    with pytest.raises(CatalogInputError, match="arrangement = 'single-centre': has 1 strand"):
        catalog.add("chains", {**twin, "name": "X", "arrangement": "single-centre"})
    # Without an arrangement, one strand runs in the centre and two are twin (rows from before).
    given = {k: v for k, v in twin.items() if k not in ("arrangement", "id", "source")}
    assert catalog.add("chains", {**given, "name": "OLD"}).arrangement == "twin"
    with pytest.raises(RecordError, match="arrangement"):
        files.validate_record("chains", {**given, "name": "Y", "arrangement": "triple"})

