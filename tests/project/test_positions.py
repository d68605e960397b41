"""Places on the loop in metres and the volume nearest to them for any n."""

from __future__ import annotations

import pytest

from afc_studio.project.positions import pitch, position_of, volume_at

CENTRE = 280.0  # m, the example's sprocket centre distance


@pytest.mark.parametrize("n", [8, 20, 50, 1000])
def test_every_volume_maps_back_to_itself(n: int) -> None:
    for volume in range(n):
        run, x = position_of(volume, n, CENTRE)
        assert volume_at(run, x, n, CENTRE) == volume


def test_the_sprockets_and_the_runs_sit_where_the_assembly_puts_them() -> None:
    assert volume_at("upper", 0.0, 20, CENTRE) == 0  # head sprocket
    assert volume_at("return", 0.0, 20, CENTRE) == 0
    assert volume_at("upper", CENTRE, 20, CENTRE) == 10  # tail sprocket, n/2
    assert volume_at("return", CENTRE, 20, CENTRE) == 10
    assert volume_at("upper", 28.0, 20, CENTRE) == 1  # the upper run counts up from the head
    assert volume_at("return", 28.0, 20, CENTRE) == 19  # the return run counts down to it
    assert position_of(15, 20, CENTRE) == ("return", pytest.approx(140.0))


@pytest.mark.parametrize("x", [0.0, 13.9, 140.0, 200.3, 279.0])
@pytest.mark.parametrize("run", ["upper", "return"])
def test_the_nearest_volume_is_within_half_a_pitch(run: str, x: float) -> None:
    for n in (20, 200, 1000):
        got_run, got_x = position_of(volume_at(run, x, n, CENTRE), n, CENTRE)  # type: ignore[arg-type]
        assert abs(got_x - x) <= pitch(n, CENTRE) / 2 + 1e-9
        assert got_run == run or got_x in (0.0, pytest.approx(CENTRE))


@pytest.mark.parametrize("x", [-1.0, 280.5])
def test_a_place_off_the_face_is_refused(x: float) -> None:
    with pytest.raises(ValueError, match=r"position = .* from 0 to 280 m"):
        volume_at("upper", x, 20, CENTRE)
