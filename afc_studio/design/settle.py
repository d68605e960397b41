"""The catalog selection repeated until it is a fixed point of the design.

The design's demand and tensions depend on the chain's mass per metre, and the selection picks
the chain: a heavier chain than the project's raises the demand, which may call for larger
motors, whose couplers and gearboxes differ in turn. :func:`settle_selection` redoes the design
with the chain just picked and selects again until the picks stop changing, so the components
shown are the ones the project receives and the design they are checked against is theirs.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from afc_studio.catalog.repository import CatalogRepository
from afc_studio.design.preliminary import DesignResult, preliminary_design
from afc_studio.design.selection import Selection, apply_selection, select_components
from afc_studio.project.model import Project

MAX_ROUNDS = 8


@dataclass(frozen=True)
class Settled:
    """The selection at its fixed point, the design it was made for and the project with it."""

    design: DesignResult
    """The design with the selected chain (the one the picks were checked against)."""
    selection: Selection
    project: Project
    """The input project with the selected components in place."""
    rounds: int
    """Selections made until the picks repeated."""
    converged: bool
    """False when the picks still changed after :data:`MAX_ROUNDS` rounds (the last are kept)."""


def _names(selection: Selection) -> tuple[str | None, ...]:
    return (selection.chain.name, *(p.name for d in selection.drives for p in d.picks()))


def settle_selection(project: Project, catalog: CatalogRepository,
                     overrides: Mapping[str, str | int] | None = None) -> Settled:
    """Select for ``project``'s design, redo the design with the chosen chain and select
    again until the picks repeat. Raises what :func:`preliminary_design` and
    :func:`select_components` raise."""
    design = preliminary_design(project)
    previous: tuple[str | None, ...] | None = None
    for rounds in range(1, MAX_ROUNDS + 1):
        selection = select_components(design, catalog, overrides)
        names = _names(selection)
        applied = apply_selection(project, selection)
        if names == previous:
            return Settled(design, selection, applied, rounds, True)
        previous = names
        # Only the chain feeds back into the design; the supply stays the project's.
        design = preliminary_design(project.model_copy(update={"chain": applied.chain}))
    return Settled(design, selection, applied, MAX_ROUNDS, False)
