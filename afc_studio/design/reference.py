"""A complete project from a reference conveyor of the catalog: its face, targets and power train.

:func:`project_from_reference` takes a base project (the one open, or the example) and puts in
the reference's conveying length (the centre distance and the loop follow), its capacity and
chain speed as the objectives, the bulk that capacity carries at that speed, its chain, and
its drive layout: ``head_drives`` drives at the head and ``tail_drives`` at the tail (the power
ratio K of equal drives, head drives / tail drives), each with the reference's motor, coupler,
gearbox and sprocket converted exactly as the catalog selection converts them
(:func:`afc_studio.design.selection.apply_selection`). A head-only conveyor gets the drives'
sprocket as its tail idler (``return_sprocket``).

The scenarios follow the new face: each drive switches on :data:`START_STEP_S` after the one
before (head drives first, the first at 0 s), trips name a drive the layout has, places along
the face (jam, shearer) scale with the centre distance, feed with the capacity, and the
pretension and the jam's stopping force with the chain's breaking force.
"""

from __future__ import annotations

import re
from typing import Any

from afc_studio.catalog.records import ChainRecord, ConveyorRecord
from afc_studio.catalog.repository import CatalogRepository
from afc_studio.design.physics import bulk_mass_for_capacity_kg_m
from afc_studio.design.selection import DriveSelection, Pick, Selection, apply_selection
from afc_studio.project import model
from afc_studio.project.consistency import centre_distance_m, follow_geometry

# Switch-on time of each further drive after the one before it [s].
START_STEP_S = 0.5


class ReferenceConveyorError(ValueError):
    """A reference conveyor naming a component the catalog does not have."""


def _drive_records(catalog: CatalogRepository, reference: ConveyorRecord) -> dict[str, Any]:
    """The reference's motor, coupler, gearbox and sprocket records; an empty name gives None
    (a row from before conveyors named them), a name the catalog lacks is an error."""
    records: dict[str, Any] = {}
    missing = []
    for part, kind in ConveyorRecord.COMPONENTS.items():
        name = getattr(reference, part)
        records[part] = catalog.find(kind, name) if name else None
        if name and records[part] is None:
            missing.append(f"{part} = {name!r}: not in the catalog's {kind}")
    if missing:
        raise ReferenceConveyorError(f"reference conveyor {reference.name!r}: " + "; ".join(missing))
    return records


def _drive_name(old: str, names: tuple[str, ...]) -> str:
    """The drive of the new layout a trip of drive ``old`` goes to: the same place at the same
    end (``head2`` → ``head2``, or the end's last drive), else the last drive of the conveyor."""
    found = re.fullmatch(r"(head|tail)(\d*)", old)
    at_end = [n for n in names if found and n.startswith(found[1])]
    if found is None or not at_end:
        return names[-1]
    return at_end[min(int(found[2] or 1), len(at_end)) - 1]


def _scenario(data: dict[str, Any], names: tuple[str, ...], place: float, feed: float,
              force: float) -> dict[str, Any]:
    """A scenario's raw data on the new face (see the module text); ``place``, ``feed`` and
    ``force`` are the ratios new / base of the centre distance, capacity and breaking force."""
    data["start_delay_s"] = [START_STEP_S * k for k in range(len(names))]
    for trip in data["trips"]:
        trip["drive"] = _drive_name(trip["drive"], names)
    data["pretension_kN"] *= force
    if data.get("jam"):
        data["jam"]["position_m"] *= place
        data["jam"]["stopping_force_kN"] *= force
    loading = data["loading"]
    loading["feed_t_h"] *= feed
    loading["shearer_position_m"] *= place
    return data


def _layout(base: model.Project, reference: ConveyorRecord) -> list[dict[str, Any]]:
    """The reference's drives as raw data: each a copy of the base's first drive at that end
    (its first drive when the base has none there), its end share left to equal shares."""
    ends = ["head"] * reference.head_drives + ["tail"] * reference.tail_drives
    template = {end: next((d for d in base.drives if d.end == end), base.head) for end in ends}
    return [template[end].model_copy(update={"end": end, "end_share": None}).model_dump() for end in ends]


def project_from_reference(catalog: CatalogRepository, reference: ConveyorRecord,
                           base: model.Project) -> model.Project:
    """A copy of ``base`` made into the reference conveyor (see the module text).

    Raises :class:`ReferenceConveyorError` when the reference names a motor, coupler, gearbox
    or sprocket the catalog lacks; an empty name keeps the base's part, and a chain the catalog
    does not know by the reference's name keeps the base's chain.
    """
    parts = _drive_records(catalog, reference)
    chain: ChainRecord | None = catalog.find("chains", reference.chain)  # type: ignore[assignment]
    data = base.model_dump()
    data["conveyor"].update(type_name=reference.name, conveying_length_m=reference.length_m)
    objectives = data["objectives"]
    speed_scale = reference.chain_speed_m_s / base.objectives.target_chain_speed_m_s
    # The acceptable speed band keeps its place around the target.
    objectives.update(min_capacity_t_h=reference.capacity_t_h,
                      target_chain_speed_m_s=reference.chain_speed_m_s,
                      min_chain_speed_m_s=base.objectives.min_chain_speed_m_s * speed_scale,
                      max_chain_speed_m_s=base.objectives.max_chain_speed_m_s * speed_scale)
    data["material"]["bulk_mass_per_m_kg"] = bulk_mass_for_capacity_kg_m(
        reference.capacity_t_h, reference.chain_speed_m_s)
    data["drives"] = _layout(base, reference)
    if reference.tail_drives:
        # Equal drives: the head end has head_drives shares of the power, the tail tail_drives.
        data["design"]["power_ratio_K"] = reference.head_drives / reference.tail_drives
    data["return_sprocket"] = None if reference.tail_drives else base.tail_sprocket.model_dump()
    conveyor = base.conveyor
    place = centre_distance_m(reference.length_m, conveyor.head_overhang_m,
                              conveyor.tail_overhang_m) / conveyor.sprocket_centre_distance_m
    capacity = base.objectives.min_capacity_t_h
    feed = reference.capacity_t_h / capacity if capacity else 1.0
    force = chain.breaking_force_kN / base.chain.breaking_force_kN if chain is not None else 1.0
    names = model.drive_names([d["end"] for d in data["drives"]])
    data["scenarios"] = [_scenario(s, names, place, feed, force) for s in data["scenarios"]]
    laid_out = model.Project.model_validate(follow_geometry(data))
    project = apply_selection(laid_out, _selection(reference, names, parts, chain, catalog))
    if reference.tail_drives or parts["sprocket"] is None:
        return project
    # The tail idler of a head-only conveyor is the drives' sprocket, as converted.
    data = project.model_dump()
    data["return_sprocket"] = project.head.sprocket.model_dump()
    return model.Project.model_validate(follow_geometry(data))


def _selection(reference: ConveyorRecord, names: tuple[str, ...], parts: dict[str, Any],
               chain: ChainRecord | None, catalog: CatalogRepository) -> Selection:
    """The reference's parts as a catalog selection, for :func:`apply_selection` to convert."""
    reason = f"from the reference conveyor {reference.name}"

    def pick(part: str, record: Any) -> Pick:
        return Pick(part, record, reason if record is not None else f"{reason}, which names none")

    drives = tuple(
        DriveSelection(drive=name, demand_W=0.0, chain_speed_m_s=None, speed_error=None,
                       **{part: pick(f"{name}.{part}", parts[part]) for part in ConveyorRecord.COMPONENTS})
        for name in names)
    grade = catalog.grade_for(chain) if chain is not None else None
    return Selection(pick("chain", chain), drives, grade)


__all__ = ["START_STEP_S", "ReferenceConveyorError", "project_from_reference"]
