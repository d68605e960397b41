"""Issue 17: a complete project from each reference conveyor, its layout and power train
included, that validates, assembles, and (2+1) runs."""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Iterator

import numpy as np
import pytest

from afc_studio.catalog.records import ConveyorRecord
from afc_studio.catalog.repository import CatalogRepository, open_catalog
from afc_studio.design.reference import START_STEP_S, ReferenceConveyorError, project_from_reference
from afc_studio.engine.assembly import assemble
from afc_studio.engine.simulation import simulate
from afc_studio.project import Project, project_from_dict
from afc_studio.project.io import project_to_json
from afc_studio.project.model import Trip

START = "start-pretension-190"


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


def test_trips_go_to_a_drive_of_the_new_layout(example: Project, catalog: CatalogRepository) -> None:
    base = with_trips(example, "head", "tail")
    trips = {}
    for name in ("SGB420/40", "SGZ1000/2000", "SGZ1400/4800"):
        project = project_from_reference(catalog, catalog.get("conveyors", name), base)
        tripped = next(s for s in project.scenarios if s.trips)
        trips[project.layout] = [t.drive for t in tripped.trips]
    assert trips == {(1, 0): ["head", "head"], (1, 1): ["head", "tail"], (2, 1): ["head1", "tail"]}


def test_the_scenarios_follow_the_face(example: Project, catalog: CatalogRepository) -> None:
    ref = catalog.get("conveyors", "SGB420/40")
    project = project_from_reference(catalog, ref, example)
    place = project.conveyor.sprocket_centre_distance_m / example.conveyor.sprocket_centre_distance_m
    force = project.chain.breaking_force_kN / example.chain.breaking_force_kN
    for new, old in zip(project.scenarios, example.scenarios, strict=True):
        assert new.pretension_kN == pytest.approx(old.pretension_kN * force)
        assert new.loading.feed_t_h == pytest.approx(old.loading.feed_t_h * 150 / 2500)
        if old.jam is not None:
            assert new.jam.position_m == pytest.approx(old.jam.position_m * place)
            assert new.jam.stopping_force_kN == pytest.approx(old.jam.stopping_force_kN * force)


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
        model = assemble(project, project.scenario(START))
        assert len(model.drives) == ref.drive_count, ref.name
        assert np.all(np.isfinite(model.mass)) and model.dt > 0, ref.name


@pytest.mark.parametrize("name", ["SGZ1400/4800", "SGB420/40"])
def test_a_reference_project_runs_its_start(example: Project, catalog: CatalogRepository, name: str) -> None:
    ref = catalog.get("conveyors", name)
    data = project_from_reference(catalog, ref, example).model_dump()
    start = next(s for s in data["scenarios"] if s["name"] == START)
    start["duration_s"] = 2.0
    data["scenarios"] = [start]
    project = Project.model_validate(data)
    result = simulate(project, START)
    drives = result.meta["drives"]
    assert list(drives) == list(project.drive_names)
    # Every motor was switched on by 2 s and turns; the chain has started to move.
    end = result.between(1.9, 2.0)
    for drive in drives:
        assert np.all(np.isfinite(result[f"{drive}_motor_speed"]))
        assert np.mean(end[f"{drive}_motor_speed"]) > 0, drive
