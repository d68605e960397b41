"""What a source hands the monitor: samples of the face's drive signals, and the gaps between them.

Every source (the OPC UA client, a replay of a recorded file or store) yields, in time order,
:class:`Frame` items (one sample of every mapped signal it has, in the unit of the model's
signal of that name, e.g. ``head_motor_power`` in kW) and :class:`Gap` items (no data from
``start_s`` to ``end_s``: a lost connection, a clock jump). A value a source could not use (NaN,
out of its mapping's range) is left out of ``values`` and named in ``flags`` with the reason:
the estimator holds that signal, the alarm list says so.
"""

from __future__ import annotations

from collections.abc import AsyncIterator, Mapping
from dataclasses import dataclass, field
from typing import Protocol

# The model signals a face can measure at its drives and tail (per drive: the drive's name,
# head, tail, head1 … then the suffix), in the units of the model's own signals.
DRIVE_SIGNALS: dict[str, str] = {
    "motor_power": "kW",
    "motor_speed": "r/min",
    "motor_torque": "N·m",
    "sprocket_speed": "r/min",
    "stator_current": "A",
    "coupler_fill": "1",
}
TAIL_SIGNALS: dict[str, str] = {
    "tail_cylinder_pressure": "bar",
    "tail_frame_extension": "m",
}


def signal_unit(name: str, drives: tuple[str, ...]) -> str | None:
    """The unit of the measurable model signal ``name`` for a project with ``drives`` (their
    names), or None when the face cannot measure a signal of that name."""
    if name in TAIL_SIGNALS:
        return TAIL_SIGNALS[name]
    for drive in drives:
        suffix = name.removeprefix(f"{drive}_")
        if suffix != name and suffix in DRIVE_SIGNALS:
            return DRIVE_SIGNALS[suffix]
    return None


@dataclass(frozen=True)
class Frame:
    """One sample: ``time_s`` on the source's clock (s, rising), ``values`` in model units."""

    time_s: float
    values: Mapping[str, float]
    flags: Mapping[str, str] = field(default_factory=dict)  # signal → why its value was dropped


@dataclass(frozen=True)
class Gap:
    """No samples from ``start_s`` to ``end_s`` (s), for ``reason`` (said to the user)."""

    start_s: float
    end_s: float
    reason: str


class Source(Protocol):
    """A stream of the face's signals (see the module's docstring)."""

    def frames(self) -> AsyncIterator[Frame | Gap]:
        """The samples as they come, until the source ends or is closed."""
        ...

    async def close(self) -> None:
        """Stop: disconnect, release what the source holds."""
        ...
