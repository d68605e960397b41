"""Stage 1's checks, the selection settled to a fixed point, display units and friction figures."""

from __future__ import annotations

import json
import math
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from afc_studio.catalog.repository import CatalogRepository, open_catalog
from afc_studio.cli import main
from afc_studio.design.checks import CHECK_NAMES, design_checks, failed, loaded_chain_speed_m_s, loaded_speeds
from afc_studio.design.figures import design_figures
from afc_studio.design.preliminary import preliminary_design
from afc_studio.design.selection import apply_selection, select_components
from afc_studio.design.settle import settle_selection
from afc_studio.engine.components import pchip
from afc_studio.engine.simulation import simulate
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project, load_project, save_project
from afc_studio.project.consistency import follow_geometry


@pytest.fixture
def example(example_path: Path) -> Project:
    return load_project(example_path)


@pytest.fixture
def catalog() -> Iterator[CatalogRepository]:
    with open_catalog() as repository:
        yield repository


def at_length(project: Project, length_m: float) -> Project:
    data = project.model_dump()
    data["conveyor"]["conveying_length_m"] = length_m
    return Project.model_validate(follow_geometry(data))


def test_the_example_fails_only_what_its_drives_really_give(example: Project) -> None:
    checks = design_checks(example, preliminary_design(example))
    assert [c.name for c in checks] == list(CHECK_NAMES)
    # The paper's drives on the catalogued 5-pocket wheel, their couplers at the fitted working
    # fill, run the chain at about 1.28 m/s, not the 1.537 m/s aimed at (± 10 %): 461.5 kg/m of
    # bulk is about 2120 t/h there, short of 2500 t/h. Stage 1 tells it from the motors' and
    # couplers' slip; a run of the example settles at the same speed.
    assert [c.name for c in failed(checks)] == [
        "Capacity", "Head drive chain speed", "Tail drive chain speed"]
    steady = summarize(simulate(example, "start-pretension-190")).steady
    capacity, *speeds = failed(checks)
    assert capacity.value == pytest.approx(steady.capacity_t_h, rel=0.01)
    assert "the target 1.537 m/s only sizes the design" in capacity.detail
    for speed in speeds:
        assert speed.value == pytest.approx(steady.chain_speed_m_s, rel=0.01)
        assert speed.value < 1.537 * 0.9 and "coupler slip" in speed.detail
    for check in checks:
        assert check.limit and check.detail
        assert (check.margin >= 0) == check.passed


def test_a_drives_loaded_speed_is_where_its_coupler_carries_the_torque(example: Project) -> None:
    drive = example.drives[0]
    torque = 0.5 * drive.motor.rated_torque_Nm
    rpm, ratio = loaded_speeds(drive, torque)
    synchronous = 60 * drive.motor.frequency_Hz / drive.motor.pole_pairs
    # Half the rated torque: half the rated slip.
    assert synchronous - rpm == pytest.approx(0.5 * (synchronous - drive.motor.rated_speed_rpm))
    coupler = drive.coupler
    lam = float(pchip(coupler.speed_ratio, coupler.torque_coefficient, np.array([ratio]))[0])
    carried = lam * coupler.fluid_density_kg_m3 * coupler.diameter_m**5 * (rpm * math.pi / 30) ** 2
    assert carried == pytest.approx(torque, rel=2e-3)
    assert loaded_chain_speed_m_s(drive, torque) == pytest.approx(
        rpm * ratio * math.pi / 30 / drive.gearbox.total_ratio * drive.sprocket.pitch_radius_m)
    # Beyond the stall torque the coupler cannot carry it; a converter sets its speed itself.
    assert loaded_speeds(drive, 10 * drive.motor.rated_torque_Nm)[1] == 0.0
    vfd = drive.model_copy(update={"drive_type": "vfd"})
    assert loaded_speeds(vfd, torque) == (drive.motor.rated_speed_rpm, 1.0)


def test_a_3000_t_h_target_fails_the_capacity_check(example: Project) -> None:
    example.objectives.min_capacity_t_h = 3000.0
    design = preliminary_design(example)
    capacity = next(c for c in design_checks(example, design) if c.name == "Capacity")
    assert not capacity.passed
    assert capacity.margin == pytest.approx(capacity.value - 3000.0)
    assert capacity.value < design.capacity_t_h  # the drives' 1.392 m/s, not the target's 1.537
    assert capacity.limit == "≥ 3000 t/h"


def test_each_shortfall_is_a_failed_check(example: Project) -> None:
    longer = at_length(example, 350.0)  # the project's 1000 kW motors and 42 mm chain fall short
    names = {c.name for c in failed(design_checks(longer, preliminary_design(longer)))}
    assert {"Chain static safety factor", "Head drive installed / demanded power",
            "Tail drive installed / demanded power"} <= names
    example.objectives.target_chain_speed_m_s = 1.7
    names = {c.name for c in failed(design_checks(example, preliminary_design(example)))}
    assert "Head drive chain speed" in names


def test_at_350_m_the_settled_selection_meets_the_power_margin(
        example: Project, ladder_catalog: CatalogRepository, tmp_path: Path) -> None:
    # The ladder's chains are all of grade C: the stronger chain 350 m need is a heavier one.
    catalog = ladder_catalog
    project = at_length(example, 350.0)
    # Without grade D chains the 42 mm ones fall short at 350 m, and the next size is heavier.
    for chain in catalog.list("chains"):
        if chain.grade == "D":
            catalog.delete("chains", chain.name)
    once = apply_selection(project, select_components(preliminary_design(project), catalog))
    # One round picks for the project's chain; the chain it picks is heavier, so its own design
    # demands more than the one the picks were made for.
    assert once.chain.mass_per_m_kg > project.chain.mass_per_m_kg
    assert preliminary_design(once).power_demand_W > preliminary_design(project).power_demand_W
    settled = settle_selection(project, catalog)
    assert settled.converged and settled.rounds >= 2
    path = tmp_path / "350.afc"
    save_project(settled.project, path)
    saved = load_project(path)
    design = preliminary_design(saved)
    for index, drive in enumerate(saved.drives):
        assert drive.motor.name == settled.selection.drives[index].motor.name
        assert drive.motor.rated_power_kW >= 1.15 * design.drive_power_W[index] / 1e3
    assert saved.chain.name == settled.selection.chain.name
    assert failed(design_checks(saved, design)) == []
    # The design the picks were made for is the saved project's.
    assert design.power_demand_W == pytest.approx(settled.design.power_demand_W)


def test_the_bend_shows_in_mrad_per_m_and_degrees_and_the_json_keeps_radians(example: Project) -> None:
    design = preliminary_design(example)
    figures = {f.key: f for f in design_figures(design)}
    per_m, total = figures["bend_angle_rad_per_m"], figures["total_bend_angle_rad"]
    assert (per_m.unit, per_m.shown_unit, total.unit, total.shown_unit) == ("rad/m", "mrad/m", "rad", "°")
    assert float(per_m.text()) == pytest.approx(1e3 * design.bend_angle_rad_per_m, rel=1e-3)
    assert float(total.text()) == pytest.approx(math.degrees(design.bend_angle_rad_per_m * 299), rel=1e-3)
    data = design.to_json()
    assert data["bend_angle_rad_per_m"] == design.bend_angle_rad_per_m
    assert data["total_bend_angle_rad"] == pytest.approx(design.bend_angle_rad_per_m * 299)


def test_the_simulation_friction_beside_the_design_coefficients(example: Project) -> None:
    design = preliminary_design(example)
    figures = design.figures()
    loaded, unloaded = example.friction.loaded.sliding, example.friction.unloaded.sliding
    assert (figures["simulation_mu_loaded"], figures["simulation_mu_unloaded"]) == (loaded, unloaded)
    m_L, m_b, g = example.chain.mass_per_m_kg, 461.5, 9.81
    assert figures["resistance_ratio_loaded"] == pytest.approx(
        design.resistance_loaded_N_per_m / (loaded * (m_L + m_b) * g))
    assert figures["resistance_ratio_unloaded"] == pytest.approx(0.3 / unloaded)
    assert figures["resistance_ratio_loaded"] > 1 and figures["resistance_ratio_unloaded"] > 1
    assert design.to_json()["simulation_friction_mu"] == [loaded, unloaded]


def test_design_json_has_the_checks_and_the_settled_selection(example: Project, tmp_path: Path) -> None:
    project = at_length(example, 350.0)
    source, out = tmp_path / "350.afc", tmp_path / "design.json"
    save_project(project, source)
    assert main(["design", str(source), "--json", str(out)]) == 0
    data = json.loads(out.read_text(encoding="utf-8"))
    checks = {c["name"]: c for c in data["checks"]}
    assert list(checks) == list(CHECK_NAMES)
    assert checks["Head drive installed / demanded power"]["passed"] is False  # the project's 1000 kW
    with open_catalog() as catalog:
        settled = settle_selection(project, catalog)
    assert data["selection"]["head"]["motor"]["item"] == settled.selection.drives[0].motor.name
