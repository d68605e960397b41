"""Places on the chain loop in metres and the control volume nearest to each, for any n.

A place is a run and a distance from the head sprocket along the face: the upper (loaded) run
at x m or the return run at x m, 0 ≤ x ≤ the sprocket centre distance. The volumes are those
of :mod:`afc_studio.engine.assembly`, 0-based: 0 is the head sprocket, 1 … n/2−1 the upper run
from head to tail, n/2 the tail sprocket, n/2+1 … n−1 the return run from tail to head (the
chain moves toward decreasing index). Volume i of the upper run sits i·p from the head and
volume n−i of the return run too, with the pitch p = centre distance / (n/2).
"""

from __future__ import annotations

from typing import Literal

RunName = Literal["upper", "return"]


def pitch(elements: int, centre_distance_m: float) -> float:
    """Distance along the face between the centres of neighbouring volumes, m."""
    return centre_distance_m / (elements // 2)


def volume_at(run: RunName, from_head_m: float, elements: int, centre_distance_m: float) -> int:
    """The 0-based volume nearest to ``from_head_m`` metres from the head on ``run``.

    Raises ValueError when the place is off the face (below 0 or past the centre distance)."""
    if not 0.0 <= from_head_m <= centre_distance_m * (1 + 1e-9):
        raise ValueError(
            f"position = {from_head_m:g} m: must be from 0 to {centre_distance_m:g} m "
            "(the sprocket centre distance)"
        )
    half = elements // 2
    k = min(half, round(from_head_m / pitch(elements, centre_distance_m)))
    return k if run == "upper" else (elements - k) % elements


def position_of(volume: int, elements: int, centre_distance_m: float) -> tuple[RunName, float]:
    """Run and distance from the head (m) of the 0-based ``volume``; the sprockets count as
    the upper run (head 0 m, tail the centre distance)."""
    if not 0 <= volume < elements:
        raise ValueError(f"volume = {volume}: must be from 0 to {elements - 1}")
    half = elements // 2
    p = pitch(elements, centre_distance_m)
    if volume <= half:
        return "upper", volume * p
    return "return", (elements - volume) * p


def describe(run: RunName, from_head_m: float) -> str:
    """``upper run at 140 m`` (English; the views translate their own wording)."""
    return f"{run} run at {from_head_m:.4g} m"
