"""The catalog selection repeated until it is a fixed point of the design.

The design's demand and tensions depend on the chain's mass per metre, and the selection picks
the chain: a heavier (or lighter) chain than the project's changes the demand, which may call
for other motors, whose couplers and gearboxes differ in turn. :func:`settle_selection` redoes
the design with the chain just picked and selects again until the picks stop changing, so the
components shown are the ones the project receives and the design they are checked against is
theirs (its chain mass, tensions and demand).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass

from afc_studio.catalog.repository import CatalogRepository
from afc_studio.design.layout import LayoutProposal, parse_layout, project_for_layout, propose_layout
from afc_studio.design.preliminary import DesignResult, preliminary_design
from afc_studio.design.selection import Selection, apply_selection, largest_motor_kW, select_components
from afc_studio.project.model import Project

MAX_ROUNDS = 8


@dataclass(frozen=True)
class Settled:
    """The selection at its fixed point, the design it was made for and the project with it."""

    design: DesignResult
    """The design with the selected chain (the one the picks were checked against)."""
    selection: Selection
    project: Project
    """The input project with the layout and the selected components in place."""
    rounds: int
    """Selections made until the picks repeated."""
    converged: bool
    """False when the picks still changed after :data:`MAX_ROUNDS` rounds (the last are kept)."""
    proposal: LayoutProposal | None = None
    """The layout the power calls for at the supply (the project's chain), when asked for."""


def _names(selection: Selection) -> tuple[str | None, ...]:
    return tuple(p.name for p in selection.picks())


def supplied(design: DesignResult, voltage_V: float | None) -> DesignResult:
    """``design`` with the motors' line voltage class ``voltage_V`` [V] (None: the project's
    head motor's, as the design has it)."""
    return design if voltage_V is None else dataclasses.replace(design, supply_voltage_V=voltage_V)


def propose(project: Project, catalog: CatalogRepository, voltage_V: float | None = None) -> LayoutProposal:
    """The layout the project's power calls for, given the largest motor the catalog has at the
    supply (``voltage_V``, default the project's head motor's)."""
    design = supplied(preliminary_design(project), voltage_V)
    return propose_layout(project, largest_motor_kW(catalog, design), design.supply_voltage_V)


def settle_selection(project: Project, catalog: CatalogRepository,
                     overrides: Mapping[str, str | int] | None = None, *,
                     layout: str | None = None, voltage_V: float | None = None) -> Settled:
    """Select for ``project``'s design, redo the design with the chosen chain and select
    again until the picks repeat.

    ``layout``: None keeps the project's drives; ``"1+0"``, ``"1+1"``, ``"2+1"``, ``"2+2"``
    rebuilds them (:func:`~afc_studio.design.layout.project_for_layout`); ``"auto"`` takes the
    proposed one (:func:`propose`, then kept in :attr:`Settled.proposal`). ``voltage_V`` is the
    motors' line voltage class [V] (None: the project's head motor's). Raises what
    :func:`preliminary_design`, :func:`~afc_studio.design.layout.parse_layout` and
    :func:`select_components` raise.
    """
    proposal = propose(project, catalog, voltage_V) if layout == "auto" else None
    if proposal is not None:
        layout = proposal.layout
    start = project if layout is None else project_for_layout(project, parse_layout(layout))
    design = supplied(preliminary_design(start), voltage_V)
    previous: tuple[str | None, ...] | None = None
    for rounds in range(1, MAX_ROUNDS + 1):
        selection = select_components(design, catalog, overrides)
        names = _names(selection)
        applied = apply_selection(start, selection)
        if names == previous:
            return Settled(design, selection, applied, rounds, True, proposal)
        previous = names
        # Only the chain feeds back into the design; the supply stays the chosen one.
        design = supplied(preliminary_design(start.model_copy(update={"chain": applied.chain})), voltage_V)
    return Settled(design, selection, applied, MAX_ROUNDS, False, proposal)


__all__ = ["MAX_ROUNDS", "Settled", "propose", "settle_selection", "supplied"]
