"""One design across the stages: geometry that follows its inputs, one set of objectives, and
the simulation's friction from the design coefficients; older layouts load unchanged."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from afc_studio.project import ProjectError, load_project, project_from_dict
from afc_studio.project.consistency import TOLERANCE_M, follow_friction, follow_geometry
from afc_studio.project.model import Project


@pytest.fixture
def example(example_path: Path) -> Project:
    return load_project(example_path)


def test_the_example_reads_as_overhangs_and_extra_chain(example: Project) -> None:
    c = example.conveyor
    assert (c.conveying_length_m, c.sprocket_centre_distance_m, c.chain_loop_length_m) == (299, 280, 602)
    assert c.head_overhang_m == c.tail_overhang_m == pytest.approx(9.5)
    # 602 m of chain: 2 × 280 m of runs, half of each sprocket's pitch circle, and the rest.
    r = example.head.sprocket.pitch_radius_m
    assert c.chain_extra_length_m == pytest.approx(602 - 560 - 2 * math.pi * r)
    assert 40.3 < c.chain_extra_length_m < 40.5


def test_a_longer_face_moves_the_centres_and_the_loop(example: Project) -> None:
    data = example.model_dump()
    data["conveyor"]["conveying_length_m"] = 350.0
    project = Project.model_validate(follow_geometry(data))
    extra = project.conveyor.chain_extra_length_m
    assert project.conveyor.sprocket_centre_distance_m == pytest.approx(331.0)
    r = example.head.sprocket.pitch_radius_m
    assert project.conveyor.chain_loop_length_m == pytest.approx(2 * 331 + 2 * math.pi * r + extra)
    assert project.conveyor.chain_loop_length_m == pytest.approx(704.0)  # 602 m + 2 × 51 m


def test_the_loop_follows_the_sprockets_and_edits_of_derived_values_move_an_input(example: Project) -> None:
    data = example.model_dump()
    data["drives"][0]["sprocket"]["pitch_radius_m"] = 0.3
    loop = Project.model_validate(follow_geometry(data)).conveyor.chain_loop_length_m
    assert loop == pytest.approx(602 + math.pi * (0.3 - example.head.sprocket.pitch_radius_m))
    data = example.model_dump()
    data["conveyor"]["sprocket_centre_distance_m"] = 285.0
    moved = Project.model_validate(follow_geometry(data, "sprocket_centre_distance_m")).conveyor
    assert (moved.head_overhang_m, moved.tail_overhang_m) == (pytest.approx(9.5), pytest.approx(4.5))
    data = example.model_dump()
    data["conveyor"]["chain_loop_length_m"] = 610.0
    moved = Project.model_validate(follow_geometry(data, "chain_loop_length_m")).conveyor
    assert moved.chain_extra_length_m == pytest.approx(example.conveyor.chain_extra_length_m + 8)


@pytest.mark.parametrize(("field", "other"), [
    ("sprocket_centre_distance_m", "conveying_length_m"),
    ("chain_loop_length_m", "sprocket_centre_distance_m"),
])
def test_a_mismatch_in_a_file_names_both_fields(example: Project, field: str, other: str) -> None:
    data = example.model_dump(mode="json")
    data["conveyor"][field] += 10 * TOLERANCE_M + 1.0
    with pytest.raises(ProjectError) as error:
        project_from_dict(data)
    assert f"conveyor.{field} = " in str(error.value) and f"conveyor.{other} = " in str(error.value)
    data["conveyor"][field] -= 10 * TOLERANCE_M + 1.0 - TOLERANCE_M / 2  # within the tolerance
    assert project_from_dict(data).conveyor.conveying_length_m == 299.0


def test_an_older_file_keeps_its_centres_and_loop(example: Project) -> None:
    data = example.model_dump(mode="json")
    for key in ("head_overhang_m", "tail_overhang_m", "chain_extra_length_m"):
        del data["conveyor"][key]
    data["conveyor"].update(conveying_length_m=310.0, sprocket_centre_distance_m=300.0,
                            chain_loop_length_m=650.0)
    c = project_from_dict(data).conveyor
    assert (c.conveying_length_m, c.sprocket_centre_distance_m, c.chain_loop_length_m) == (310, 300, 650)
    assert c.head_overhang_m == c.tail_overhang_m == 5.0
    radius = example.head.sprocket.pitch_radius_m
    assert c.chain_extra_length_m == pytest.approx(650 - 600 - 2 * math.pi * radius)


def test_the_two_sets_of_objectives_become_one(example: Project) -> None:
    data = example.model_dump(mode="json")
    data["objectives"]["min_capacity_t_h"] = 2200.0
    del data["objectives"]["target_chain_speed_m_s"], data["objectives"]["min_static_safety_factor"]
    data["design"].update(target_capacity_t_h=2400.0, target_chain_speed_m_s=1.45,
                          required_chain_safety_factor=4.0)
    objectives = project_from_dict(data).objectives
    # The higher capacity of the two; the static safety factor beside the dynamic one.
    assert objectives.min_capacity_t_h == 2400.0
    assert objectives.target_chain_speed_m_s == 1.45
    assert (objectives.min_static_safety_factor, objectives.min_safety_factor) == (4.0, 1.5)
    data["design"]["target_capacity_t_h"] = 2000.0
    assert project_from_dict(data).objectives.min_capacity_t_h == 2200.0


def test_the_simulation_friction_can_follow_the_design_coefficients(example: Project) -> None:
    data = example.model_dump()
    data["friction"]["basis"] = "design"
    data["friction"]["loaded"] = {"static": 0.25, "sliding": 0.2}
    friction = Project.model_validate(data).friction
    assert friction.loaded.sliding == example.design.mu_loaded
    assert friction.loaded.static == pytest.approx(1.25 * example.design.mu_loaded)
    assert friction.unloaded.sliding == example.design.mu_unloaded
    assert example.friction.basis == "own" and example.friction.loaded.sliding < example.design.mu_loaded


def test_a_calibration_basis_takes_the_fitted_friction_else_the_design_coefficients(example: Project) -> None:
    data = example.model_dump()
    data["friction"].update(basis="calibration", loaded={"static": 0.21, "sliding": 0.17})
    data["calibrations"] = [
        {"last_result": {"status": "failed", "parameters": [
            {"path": "friction.loaded.sliding", "value": 0.9}]}},
        {"last_result": {"status": "converged", "parameters": [
            {"path": "friction.loaded.sliding", "value": 0.15},
            {"path": "chain.damping_ratio", "value": 0.2}]}},
    ]
    follow_friction(data)
    friction = data["friction"]
    assert friction["loaded"]["sliding"] == 0.15  # the converged fit
    assert friction["loaded"]["static"] == pytest.approx(0.15 * 0.21 / 0.17)
    assert friction["unloaded"]["sliding"] == example.design.mu_unloaded  # not fitted
    data["calibrations"] = []
    data["friction"]["basis"] = "calibration"
    assert Project.model_validate(data).friction.loaded.sliding == example.design.mu_loaded


def test_reading_an_older_layout_leaves_the_callers_data_alone(example: Project) -> None:
    data = example.model_dump(mode="json")
    data["design"]["target_capacity_t_h"] = 2600.0
    del data["conveyor"]["head_overhang_m"], data["conveyor"]["tail_overhang_m"]
    before = json.dumps(data, sort_keys=True)
    assert project_from_dict(data).objectives.min_capacity_t_h == 2600.0
    assert json.dumps(data, sort_keys=True) == before


def test_assignments_and_models_as_arguments_are_checked_not_rewritten(example: Project) -> None:
    example.scenarios = example.scenarios[:1]  # an assignment validates the project again
    assert example.conveyor.chain_loop_length_m == 602.0
    wrong = example.conveyor.model_copy(update={"sprocket_centre_distance_m": 250.0})
    with pytest.raises(ValueError, match="sprocket_centre_distance_m = 250"):
        Project(conveyor=wrong, drives=example.drives)
