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
