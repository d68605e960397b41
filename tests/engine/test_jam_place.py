"""The jam is a place on the loop: every n jams the volume nearest to it."""

from __future__ import annotations

import pytest

from afc_studio.engine.assembly import assemble, face_position, upper_fraction
from afc_studio.project.model import Jam, Project

JAM = "jam-with-couplers"


def _jammed_place(project: Project, n: int) -> tuple[float, float, float]:
    """Face position (m from the head) and upper-run share of the jammed volume, and the
    volume pitch along the face (m), at n volumes."""
    model = assemble(project, project.scenario(JAM), elements=n)
    centre = project.conveyor.sprocket_centre_distance_m
    k = model.jam_element
    return float(face_position(n, centre)[k]), float(upper_fraction(n)[k]), centre / (n // 2)


def test_the_jam_at_n_20_and_n_1000_sits_within_one_volume_of_the_same_place(example: Project) -> None:
    coarse, coarse_run, coarse_pitch = _jammed_place(example, 20)
    fine, fine_run, fine_pitch = _jammed_place(example, 1000)
    assert coarse_run == fine_run == 1.0, "both on the upper run"
    assert abs(coarse - fine) <= coarse_pitch
    assert abs(fine - 140.0) <= fine_pitch / 2  # the scenario's place, to the nearest volume


@pytest.mark.parametrize("n", [20, 64, 1000])
def test_a_return_run_jam_is_on_the_return_run(example: Project, n: int) -> None:
    scenario = example.scenario(JAM)
    moved = scenario.model_copy(update={"jam": Jam(run="return", position_m=70.0)})
    project = example.model_copy(update={"scenarios": [moved]})
    place, upper, pitch = _jammed_place(project, n)
    assert upper == 0.0 and abs(place - 70.0) <= pitch / 2


def test_a_jam_off_the_face_is_named(example: Project) -> None:
    scenario = example.scenario(JAM)
    moved = scenario.model_copy(update={"jam": Jam(position_m=900.0)})
    project = example.model_copy(update={"scenarios": [moved]})
    with pytest.raises(ValueError, match=r"jam\.position = 900 m: must be from 0 to 280 m"):
        assemble(project, moved)


def test_a_jam_at_a_polygonal_head_sprocket_stops_and_holds_it(example: Project) -> None:
    """The jammed volume is the head sprocket's, which has the polygon effect: its extra mass
    and force enter the obstacle's braking as they enter the free sprocket's step, and the
    sprocket is held still from the moment it stops, with the tensions finite."""
    import numpy as np

    from afc_studio.engine.simulation import Simulation

    scenario = example.scenario(JAM)
    moved = scenario.model_copy(update={"jam": scenario.jam.model_copy(update={"position_m": 0.0}),
                                        "duration_s": scenario.jam.time_s + 2.0})
    project = example.model_copy(deep=True, update={"scenarios": [moved]})
    for drive in project.drives:
        drive.sprocket.polygon_effect = True
    project = Project.model_validate(project.model_dump())
    sim = Simulation(project, JAM)
    assert sim.model.jam_element == 0
    result = sim.run_to_end()
    after = result.between(moved.jam.time_s + 0.5, moved.duration_s)
    assert np.all(after.element("velocity", 1) == 0.0)
    assert np.all(np.isfinite(result["tension"])) and result["tension"].min() >= 0.0
