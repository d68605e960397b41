"""Drive layouts: the one a design's power calls for, and a project rebuilt for another one.

A layout is written n_head+n_tail (1+0: one head drive and a return sprocket at the tail;
1+1: head and tail; 2+1: two head drives on one shaft and a tail drive; 2+2). The project's
drives ARE its layout; :func:`project_for_layout` builds the drives of another one from the
project's own components, and :func:`propose_layout` says which layout the power needs.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Literal

from afc_studio.design.physics import DesignError
from afc_studio.design.preliminary import preliminary_design
from afc_studio.project import model
from afc_studio.project.consistency import follow_geometry, follow_masters

LayoutName = Literal["1+0", "1+1", "2+1", "2+2"]
LAYOUTS: dict[str, tuple[int, int]] = {"1+0": (1, 0), "1+1": (1, 1), "2+1": (2, 1), "2+2": (2, 2)}
"""The layouts the design proposes, fewest drives first (the order :func:`propose_layout` tries)."""
LAYOUT_CHOICES = ("auto", *LAYOUTS)
"""What a user may ask for: a layout, or ``auto`` for the proposed one."""

ONE_DRIVE_MAX_KW = 200.0
"""Largest need (demand × power margin) proposed on a single head drive [kW].

A judgement, not a law of the method: with one drive the head sprocket pulls the whole loop,
so the chain enters the head with F0 + Fu (the highest maximum tension of any layout) and one
motor must start the loaded chain alone. Up to about 200 kW (short, light faces) that costs less
than a tail drive's motor, coupler, gearbox and its supply in the tailgate; above it head and tail
drives are proposed. The largest motor the catalog offers at the supply voltage bounds it too.
"""

NEW_END_START_DELAY_S = 0.5
"""Start delay given to a new end's drives after the head's [s]: the example's staggered start,
which keeps the two starting currents apart."""


def layout_name(layout: tuple[int, int]) -> str:
    """``(2, 1)`` → ``"2+1"``."""
    return "{}+{}".format(*layout)


def parse_layout(text: str) -> tuple[int, int]:
    """``"2+1"`` → ``(2, 1)``; anything but a name of :data:`LAYOUTS` raises DesignError."""
    if text not in LAYOUTS:
        raise DesignError(f"layout = {text!r}: must be one of {', '.join(LAYOUT_CHOICES)}")
    return LAYOUTS[text]


def equal_drives_K(layout: tuple[int, int]) -> float:
    """K = P_head/P_tail when every drive of ``layout`` carries the same power (one motor type on
    the face): n_head/n_tail [1]. Without tail drives K is not used; 1 is returned."""
    heads, tails = layout
    return heads / tails if tails else 1.0


def _start_delays(old_ends: Sequence[str], delays: Sequence[float], ends: Sequence[str]) -> list[float]:
    """One start delay per new drive [s]: that of the first old drive at its end; a new end's
    drives start :data:`NEW_END_START_DELAY_S` after the latest old one."""
    first = {end: delays[old_ends.index(end)] for end in ("head", "tail") if end in old_ends}
    late = max(delays) + NEW_END_START_DELAY_S
    return [first.get(end, late) for end in ends]


def _scenario_for(scenario: dict[str, Any], old_ends: Sequence[str], ends: list[str]) -> dict[str, Any]:
    old_names, names = model.drive_names(list(old_ends)), model.drive_names(ends)
    first_at = {end: names[ends.index(end)] for end in set(ends)}
    trips = []
    for trip in scenario["trips"]:
        end = old_ends[old_names.index(trip["drive"])]
        # A trip of a drive at an end the layout no longer drives is dropped: nothing can trip there.
        if end in first_at:
            trips.append({**trip, "drive": first_at[end]})
    return {**scenario, "trips": trips,
            "start_delay_s": _start_delays(old_ends, scenario["start_delay_s"], ends)}


def project_for_layout(project: model.Project, layout: tuple[int, int]) -> model.Project:
    """``project`` with the drives of ``layout``; the project itself when it has that layout.

    The new drives copy the project's first drive at their end (the head's for a new tail end)
    with equal end shares; drives at one end keep one sprocket. K becomes
    :func:`equal_drives_K`. A head-only layout takes the project's tail sprocket as its return
    sprocket, so the loop is unchanged. Start delays and trips follow by end
    (:func:`_scenario_for`).
    """
    if project.layout == layout:
        return project
    heads, tails = layout
    if heads < 1 or tails < 0 or heads + tails > model.MAX_DRIVES:
        raise DesignError(f"layout = {layout_name(layout)}: needs 1 to {model.MAX_DRIVES} drives, "
                          "at least one at the head")
    data = project.model_dump()
    old_ends = [d.end for d in project.drives]
    head = project.head.model_dump()
    tail = next((d.model_dump() for d in project.drives if d.end == "tail"),
                {**head, "sprocket": project.tail_sprocket.model_dump()})
    ends = ["head"] * heads + ["tail"] * tails
    data["drives"] = [{**(head if end == "head" else tail), "end": end, "end_share": None} for end in ends]
    if not tails:
        data["return_sprocket"] = project.tail_sprocket.model_dump()
    data["design"]["power_ratio_K"] = equal_drives_K(layout)
    data["scenarios"] = [_scenario_for(s, old_ends, ends) for s in data["scenarios"]]
    return model.Project.model_validate(follow_geometry(follow_masters(data)))


@dataclass(frozen=True)
class LayoutOption:
    """One layout tried by :func:`propose_layout`."""

    layout: str
    power_ratio_K: float | None
    """K the layout was designed with (None without tail drives) [1]."""
    need_kW: tuple[float, ...]
    """Each drive's need, demand share × power margin [kW]."""
    limit_kW: float | None
    """Largest need one drive of this layout may have [kW]; None: no motor at the supply."""
    fits: bool

    def to_json(self) -> dict[str, Any]:
        return {"layout": self.layout, "power_ratio_K": self.power_ratio_K,
                "need_kW": list(self.need_kW), "limit_kW": self.limit_kW, "fits": self.fits}


@dataclass(frozen=True)
class LayoutProposal:
    """The layout the power calls for: the first of :data:`LAYOUTS` whose every drive's need
    is within its limit, or the last one (nothing fits) when none is."""

    layout: str
    reason: str
    options: tuple[LayoutOption, ...]
    largest_motor_kW: float | None
    """Largest motor the catalog offers at the supply voltage and frequency [kW]."""
    supply_voltage_V: float

    def to_json(self) -> dict[str, Any]:
        return {"layout": self.layout, "reason": self.reason,
                "largest_motor_kW": self.largest_motor_kW, "supply_voltage_V": self.supply_voltage_V,
                "one_drive_max_kW": ONE_DRIVE_MAX_KW, "options": [o.to_json() for o in self.options]}


def _option(project: model.Project, layout: str, largest_kW: float | None) -> LayoutOption:
    design = preliminary_design(project_for_layout(project, LAYOUTS[layout]))
    need = tuple(design.drive_need_W(k) / 1e3 for k in range(design.drives))
    limit = largest_kW
    if largest_kW is not None and layout == "1+0":
        limit = min(largest_kW, ONE_DRIVE_MAX_KW)
    return LayoutOption(layout, design.power_ratio_K, need, limit,
                        limit is not None and max(need) <= limit)


def _limit_text(option: LayoutOption, largest_kW: float, voltage_V: float) -> str:
    if option.limit_kW == largest_kW:
        return f"{largest_kW:g} kW (the largest {voltage_V:g} V motor in the catalog)"
    return f"{option.limit_kW:g} kW (the most proposed on one drive)"


def propose_layout(project: model.Project, largest_motor_kW: float | None,
                   supply_voltage_V: float) -> LayoutProposal:
    """The fewest drives whose needs the catalog's motors cover: 1+0 up to
    :data:`ONE_DRIVE_MAX_KW`, then 1+1, 2+1, 2+2 while a drive's need exceeds
    ``largest_motor_kW`` (the largest motor at ``supply_voltage_V``; None: there is none).

    Each layout other than the project's is designed with equal drives (:func:`equal_drives_K`);
    the project's own with its K and end shares. The design uses the project's chain.
    """
    options = tuple(_option(project, name, largest_motor_kW) for name in LAYOUTS)
    if largest_motor_kW is None:
        own = layout_name(project.layout)
        return LayoutProposal(own, f"the catalog has no motor at {supply_voltage_V:g} V; the project's "
                              f"{own} is kept", options, None, supply_voltage_V)
    chosen = next((o for o in options if o.fits), None)
    if chosen is None:
        last = options[-1]
        reason = (f"even {last.layout} needs {max(last.need_kW):.0f} kW per drive, more than the "
                  f"largest {largest_motor_kW:g} kW motor at {supply_voltage_V:g} V")
        return LayoutProposal(last.layout, reason, options, largest_motor_kW, supply_voltage_V)
    why = "; ".join(f"{o.layout} would need {max(o.need_kW):.0f} kW per drive > "
                    f"{_limit_text(o, largest_motor_kW, supply_voltage_V)}"
                    for o in options[: options.index(chosen)])
    reason = (f"at most {max(chosen.need_kW):.0f} kW per drive (demand × margin), within "
              f"{_limit_text(chosen, largest_motor_kW, supply_voltage_V)}" + (f"; {why}" if why else ""))
    return LayoutProposal(chosen.layout, reason, options, largest_motor_kW, supply_voltage_V)
