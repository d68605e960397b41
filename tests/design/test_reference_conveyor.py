"""Issue 17: a complete project from each reference conveyor, its layout and power train
included, that validates, assembles, and (2+1) runs."""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Iterator

import numpy as np
import pytest

from afc_studio import paths
from afc_studio.catalog.records import ConveyorRecord
from afc_studio.catalog.repository import CatalogRepository, open_catalog
from afc_studio.design.reference import (
    JAM_FORCE_SHARE,
    PRETENSION_SHARE,
    START_STEP_S,
    TEMPLATES,
    ReferenceConveyorError,
    project_from_reference,
    size_class,
)
from afc_studio.engine.assembly import assemble
from afc_studio.engine.simulation import simulate
from afc_studio.project import Project, load_project, project_from_dict
from afc_studio.project.io import project_to_json
from afc_studio.project.model import Trip


@pytest.fixture
def catalog() -> Iterator[CatalogRepository]:
    with open_catalog() as repository:
        yield repository


def with_trips(example: Project, *drives: str) -> Project:
    """The example with a trip of each named drive, 60 s into every scenario that runs that long."""
    data = example.model_dump()
    for scenario in data["scenarios"]:
        if scenario["duration_s"] >= 60:
            scenario["trips"] = [Trip(drive=d, time_s=60.0).model_dump() for d in drives]
    return Project.model_validate(data)


def test_every_reference_gives_a_valid_project_with_its_layout_and_parts(
        example: Project, catalog: CatalogRepository) -> None:
    base = with_trips(example, "head", "tail")
    for ref in catalog.list("conveyors"):
        project = project_from_reference(catalog, ref, base)
        assert project.layout == (ref.head_drives, ref.tail_drives), ref.name
        assert project.conveyor.type_name == ref.name and project.conveyor.conveying_length_m == ref.length_m
        assert project.objectives.min_capacity_t_h == ref.capacity_t_h
        assert project.objectives.target_chain_speed_m_s == ref.chain_speed_m_s
        objectives = project.objectives
        assert objectives.min_chain_speed_m_s < ref.chain_speed_m_s < objectives.max_chain_speed_m_s
        capacity_t_h = project.material.bulk_mass_per_m_kg * 3.6 * ref.chain_speed_m_s
        assert capacity_t_h == pytest.approx(ref.capacity_t_h)
        chain = catalog.get("chains", ref.chain)
        assert (project.chain.name, project.chain.breaking_force_kN) == (chain.name, chain.breaking_force_kN)
        grade = catalog.grade_for(chain)
        assert project.chain.fatigue_reference_range_MPa == grade.fatigue_reference_range_MPa
        motor = catalog.get("motors", ref.motor)
        for drive in project.drives:
            parts = (drive.motor.name, drive.coupler.name, drive.gearbox.name, drive.sprocket.name)
            assert parts == (ref.motor, ref.coupler, ref.gearbox, ref.sprocket), ref.name
            assert drive.motor.rated_torque_Nm == motor.rated_torque_Nm and drive.end_share is None
        if ref.tail_drives:
            assert project.return_sprocket is None
            assert project.design.power_ratio_K == ref.head_drives / ref.tail_drives
        else:
            assert project.return_sprocket == project.head.sprocket
        radius = project.head.sprocket.pitch_radius_m
        conveyor = project.conveyor
        assert conveyor.sprocket_centre_distance_m == pytest.approx(
            ref.length_m - conveyor.head_overhang_m - conveyor.tail_overhang_m)
        assert conveyor.chain_loop_length_m == pytest.approx(
            2 * conveyor.sprocket_centre_distance_m + 2 * math.pi * radius + conveyor.chain_extra_length_m)
        for scenario in project.scenarios:
            assert scenario.start_delay_s == tuple(START_STEP_S * k for k in range(ref.drive_count))
            assert all(t.drive in project.drive_names for t in scenario.trips)
            if scenario.jam is not None:
                assert scenario.jam.position_m <= conveyor.sprocket_centre_distance_m
        # What is built is a project file like any other.
        assert project_from_dict(json.loads(project_to_json(project))) == project


def test_a_reference_replaces_the_whole_project(example: Project, catalog: CatalogRepository) -> None:
    """Issue 25: nothing of the project open before leaks into a reference's project (the 2+1
    example with trips and a choice of the user gives the same project as the example)."""
    other = with_trips(load_project(next(p for p in paths.examples() if "2+1" in p.name)), "head1")
    other = other.model_copy(update={"selection_choices": {"chain": "60x181 twin D"}})
    for ref in catalog.list("conveyors"):
        project = project_from_reference(catalog, ref, example)
        assert project == project_from_reference(catalog, ref, other), ref.name
        size = size_class(ref.capacity_t_h)
        conveyor = project.conveyor
        assert (conveyor.head_overhang_m, conveyor.tail_overhang_m, conveyor.chain_extra_length_m) == (
            size.overhang_m, size.overhang_m, size.extra_chain_m), ref.name
        assert project.material.bulk_thickness_m == size.bulk_height_m
        # The chute carries the reference's capacity at its speed, no more.
        material = project.material
        chute_t_h = (3600 * project.design.chute_area_m2 * ref.chain_speed_m_s * material.bulk_density_t_m3
                     * 1000 * material.loading_coefficient / 1000)
        assert chute_t_h == pytest.approx(ref.capacity_t_h)
        assert project.selection_choices == {} and project.studies == [] and project.kept_runs == []
        assert project.name == ref.name and project.stage_states is None


def test_the_scenarios_are_written_in_the_references_terms(example: Project,
                                                          catalog: CatalogRepository) -> None:
    ref = catalog.get("conveyors", "SGB420/40")  # 1+0, 100 m, 150 t/h, a 14x50 twin chain
    project = project_from_reference(catalog, ref, example)
    breaking = catalog.get("chains", ref.chain).breaking_force_kN
    pretension = 5 * round(PRETENSION_SHARE * breaking / 5)
    centres = project.conveyor.sprocket_centre_distance_m
    assert [s.name for s in project.scenarios] == [
        TEMPLATES[0].format(P=f"{pretension:g}"), *TEMPLATES[1:]]
    for scenario in project.scenarios:
        assert scenario.pretension_kN == pretension and scenario.loading.feed_t_h == ref.capacity_t_h
        assert f"{pretension:g} kN pretension" in scenario.description or \
            f"pretension {pretension:g} kN" in scenario.description
        assert "both motors" not in scenario.description and "190" not in scenario.description
        if scenario.jam is not None:
            assert scenario.jam.position_m == round(centres / 2)
            assert scenario.jam.stopping_force_kN == 10 * round(JAM_FORCE_SHARE * breaking / 10)
            assert f"{round(centres / 2):g} m from the head" in scenario.description
    assert project.scenarios[0].description == (
        f"Direct start of the motor at full load, pretension {pretension:g} kN.")


def test_an_old_reference_without_parts_keeps_the_projects_own(example: Project,
                                                               catalog: CatalogRepository) -> None:
    old = ConveyorRecord(name="MY/3", length_m=250, capacity_t_h=1800, chain_speed_m_s=1.4,
                         installed_power_kW=3000, head_drives=2, tail_drives=1, chain="2 × 34 mm")
    project = project_from_reference(catalog, old, example)
    assert project.drive_names == ("head1", "head2", "tail")
    assert [d.motor for d in project.drives] == [example.head.motor, example.head.motor, example.tail.motor]
    assert project.chain == example.chain and project.tail.sprocket == example.tail.sprocket
    one = dataclasses.replace(old, head_drives=1, tail_drives=0)
    head_only = project_from_reference(catalog, one, example)
    assert head_only.return_sprocket == example.tail_sprocket


def test_a_part_the_catalog_lacks_is_named(example: Project, catalog: CatalogRepository) -> None:
    ref = dataclasses.replace(catalog.get("conveyors", "SGZ764/630"), motor="NO-SUCH", gearbox="NONE")
    message = (r"'SGZ764/630': motor = 'NO-SUCH': not in the catalog's motors; "
               r"gearbox = 'NONE': not in the catalog's gearboxes")
    with pytest.raises(ReferenceConveyorError, match=message):
        project_from_reference(catalog, ref, example)


def test_every_reference_project_assembles(example: Project, catalog: CatalogRepository) -> None:
    for ref in catalog.list("conveyors"):
        project = project_from_reference(catalog, ref, example)
        model = assemble(project, project.scenarios[0])
        assert len(model.drives) == ref.drive_count, ref.name
        assert np.all(np.isfinite(model.mass)) and model.dt > 0, ref.name


@pytest.mark.parametrize("name", ["SGZ1400/4800", "SGB420/40"])
def test_a_reference_project_runs_its_start(example: Project, catalog: CatalogRepository, name: str) -> None:
    ref = catalog.get("conveyors", name)
    data = project_from_reference(catalog, ref, example).model_dump()
    start = data["scenarios"][0]
    start["duration_s"] = 2.0
    data["scenarios"] = [start]
    project = Project.model_validate(data)
    result = simulate(project, start["name"])
    drives = result.meta["drives"]
    assert list(drives) == list(project.drive_names)
    # Every motor was switched on by 2 s and turns; the chain has started to move.
    end = result.between(1.9, 2.0)
    for drive in drives:
        assert np.all(np.isfinite(result[f"{drive}_motor_speed"]))
        assert np.mean(end[f"{drive}_motor_speed"]) > 0, drive
