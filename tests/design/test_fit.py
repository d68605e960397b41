"""Selection that fits the job: the smallest parts at the supply voltage, oversize warnings, the
requirement named when nothing fits, the design computed with the selected chain."""

from __future__ import annotations

from pathlib import Path

import pytest
from catalog_ladder import fill_catalog

from afc_studio.catalog.repository import CatalogRepository, open_catalog
from afc_studio.design.checks import OVERSIZE_FACTOR, design_checks, failed
from afc_studio.design.preliminary import preliminary_design
from afc_studio.design.selection import SelectionError, select_components
from afc_studio.design.settle import Settled, settle_selection, supplied
from afc_studio.project import Project, load_project


def assert_fits_the_small_face(settled: Settled) -> None:
    """Motors at most 2.5 × the need per drive, a chain at most 3 × the breaking force needed,
    and the design the picks were checked against is the selected chain's."""
    design, selection = settled.design, settled.selection
    assert selection.complete
    for index, drive in enumerate(selection.drives):
        need_kW = design.power_margin * design.drive_power_W[index] / 1e3
        assert need_kW <= drive.motor.record.rated_power_kW <= 2.5 * need_kW
    chain = selection.chain.record
    need_kN = design.required_chain_safety_factor * design.max_static_tension_N / 1e3
    assert need_kN <= chain.breaking_force_kN <= 3 * need_kN
    assert design.chain_mass_per_m_kg == chain.mass_per_m_kg
    assert settled.project.chain.mass_per_m_kg == chain.mass_per_m_kg
    # The project with the picks has exactly the design they were made for.
    again = preliminary_design(settled.project)
    assert again.power_demand_W == pytest.approx(design.power_demand_W, rel=1e-12)
    assert again.max_static_tension_N == pytest.approx(design.max_static_tension_N, rel=1e-12)


def test_the_small_face_gets_small_parts(small: Project, ladder_catalog: CatalogRepository) -> None:
    design = preliminary_design(small)
    assert design.power_demand_W / 1e3 == pytest.approx(34, abs=2)  # what the user's figures give
    settled = settle_selection(small, ladder_catalog, voltage_V=1140)
    assert_fits_the_small_face(settled)
    assert settled.converged
    # The selected chain is lighter than the user's 18 kg/m, and the demand fell with it.
    assert settled.design.chain_mass_per_m_kg < 18.0
    assert settled.design.power_demand_W < design.power_demand_W
    for drive in settled.selection.drives:
        assert drive.motor.record.line_voltage_V == 1140
        assert not drive.motor.warning and abs(drive.speed_error) <= design.chain_speed_tolerance


def test_the_small_face_with_the_shipped_catalog(small: Project) -> None:
    # Small faces run their motors at 1140 V; the shipped catalog must hold parts their size.
    with open_catalog() as catalog:
        assert_fits_the_small_face(settle_selection(small, catalog, voltage_V=1140))


def test_at_a_class_of_only_large_motors_the_picks_are_flagged(small: Project,
                                                              ladder_catalog: CatalogRepository) -> None:
    settled = settle_selection(small, ladder_catalog, voltage_V=3300)  # 525 kW the smallest there
    head = settled.selection.drives[0]
    need_kW = head.motor.need.value
    assert head.motor.name == "M3300-525" and OVERSIZE_FACTOR * need_kW < 525
    assert head.motor.warning.startswith("oversized: rated power 525 kW is")
    assert "nothing smaller in the catalog meets the rules" in head.motor.reason
    assert f"{head.motor.part}: {head.motor.warning}" in settled.selection.warnings()
    assert settled.selection.to_json()["head"]["motor"]["warning"] == head.motor.warning
    assert head.motor.need.to_json() == {"field": "rated_power_kW", "value": pytest.approx(need_kW),
                                         "unit": "kW", "also": head.motor.need.also}
    assert "line_voltage_V = 3300 V" in head.motor.need.also
    # The same shows in the checks once the picks are the project's.
    names = {c.name for c in failed(design_checks(settled.project, settled.design))}
    assert {"Head drive motor rated / needed power", "Tail drive motor rated / needed power"} <= names


def test_each_part_is_the_smallest_that_meets_its_rule(small: Project,
                                                       ladder_catalog: CatalogRepository) -> None:
    design = supplied(preliminary_design(small), 660)
    selection = select_components(design, ladder_catalog)
    motors = [m for m in ladder_catalog.list("motors") if m.line_voltage_V == 660]
    gearboxes = ladder_catalog.list("gearboxes")
    for drive in selection.drives:
        motor, gearbox = drive.motor.record, drive.gearbox.record
        assert motor.line_voltage_V == 660
        assert not [m for m in motors if drive.motor.need.value <= m.rated_power_kW < motor.rated_power_kW]
        couplers = [c for c in ladder_catalog.list("couplers")
                    if c.power_range_kW(motor.rated_speed_rpm)[0] <= motor.rated_power_kW
                    <= c.power_range_kW(motor.rated_speed_rpm)[1]]
        assert drive.coupler.record.diameter_m == min(c.diameter_m for c in couplers)
        assert drive.gearbox.need.value <= gearbox.rated_output_torque_kNm
        assert all(g.rated_output_torque_kNm >= gearbox.rated_output_torque_kNm for g in gearboxes
                   if g.rated_output_torque_kNm >= motor.rated_torque_Nm * g.total_ratio * g.efficiency / 1e3
                   and g.total_ratio == gearbox.total_ratio)
    chain = selection.chain.record
    lighter = [c for c in ladder_catalog.list("chains") if c.mass_per_m_kg < chain.mass_per_m_kg]
    assert all(c.breaking_force_kN < selection.chain.need.value for c in lighter)


def test_a_supply_the_catalog_has_no_motor_for_is_refused(small: Project,
                                                          ladder_catalog: CatalogRepository) -> None:
    with pytest.raises(SelectionError, match=r"supply_voltage_V = 1000 V: the catalog has no 50 Hz motor "
                                             r"at that line voltage \(it has 660, 1140, 3300 V\)"):
        settle_selection(small, ladder_catalog, voltage_V=1000)


def test_nothing_fits_names_the_requirement(small: Project, tmp_path: Path) -> None:
    with open_catalog(tmp_path / "no-big-motors.sqlite") as catalog:
        fill_catalog(catalog, lambda kind, r: kind != "motors" or r["rated_power_kW"] <= 30)
        project = small.model_copy(deep=True)
        project.conveyor.conveying_length_m = 100.0
        project.material.bulk_mass_per_m_kg = 400.0  # 13 times the coal: far beyond a 30 kW motor
        selection = select_components(supplied(preliminary_design(project), 1140), catalog)
        assert not selection.complete
        need = selection.drives[0].motor.need
        assert need.field == "rated_power_kW" and need.unit == "kW" and need.value > 30
        with pytest.raises(SelectionError, match=rf"head.motor: needs rated_power_kW ≥ {need.value:.4g} kW "
                                                 r"\(.*line_voltage_V = 1140 V.*\): no 50 Hz motor"):
            selection.require_complete()
        assert selection.to_json()["head"]["motor"]["need"]["field"] == "rated_power_kW"


def test_the_example_keeps_its_picks(example_path: Path) -> None:
    project = load_project(example_path)
    with open_catalog() as catalog:
        settled = settle_selection(project, catalog)
    assert settled.converged and settled.selection.complete
    for drive in settled.selection.drives:
        assert (drive.motor.name, drive.coupler.name, drive.gearbox.name) == (
            "YBSS2-1000G", "562DTPKWL2-800", "PKPL-65Z")
    assert settled.selection.warnings() == []
    # Applied to its own layout: the drives keep their ends, the scenarios their start delays.
    applied = settled.project
    assert applied.drive_names == ("head", "tail") and applied.return_sprocket is None
    assert applied.scenarios == project.scenarios and applied.design == project.design
    assert applied.drives[0].sprocket == applied.drives[1].sprocket
