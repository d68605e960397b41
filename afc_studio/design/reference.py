"""A complete project from a reference conveyor of the catalog: it replaces the whole project.

:func:`project_from_reference` builds the project of the reference: its name and conveying
length (the centre distance and the loop follow), its capacity and chain speed as the
objectives, the bulk that capacity carries at that speed and the chute that carries it, its
chain, and its drive layout: ``head_drives`` drives at the head and ``tail_drives`` at the tail
(the power ratio K of equal drives, head drives / tail drives), each with the reference's
motor, coupler, gearbox and sprocket converted exactly as the catalog selection converts them
(:func:`afc_studio.design.selection.apply_selection`). A head-only conveyor gets the drives'
sprocket as its tail idler (``return_sprocket``).

Nothing of the project open before survives but what the reference does not name at all (an
old reference row without its parts keeps the open project's parts): every other input the
reference does not define takes the model's default, and the geometry the default of the
reference's size class (:data:`SIZE_CLASSES`, by rated capacity: overhangs, extra chain in the
loop, bulk height). The scenarios are rebuilt from :data:`TEMPLATES` in the reference's terms:
the pretension from its chain (:data:`PRETENSION_SHARE` of the breaking force), the feed its
capacity, a jam in the middle of its face held by :data:`JAM_FORCE_SHARE` × the breaking
force, each drive switched on :data:`START_STEP_S` after the one before; their descriptions are
written from those values. Studies, calibrations, kept runs and the user's choices in the
selection belong to the old project and are not taken over.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from afc_studio.catalog.records import ChainRecord, ConveyorRecord
from afc_studio.catalog.repository import CatalogRepository
from afc_studio.design.physics import bulk_mass_for_capacity_kg_m, chute_area_for_capacity_m2
from afc_studio.design.selection import DriveSelection, Pick, Selection, apply_selection
from afc_studio.project import model
from afc_studio.project.consistency import centre_distance_m, follow_geometry

# Switch-on time of each further drive after the one before it [s].
START_STEP_S = 0.5
PRETENSION_SHARE = 0.043
"""Pretension of the templates' scenarios over the chain's breaking force [1], rounded to 5 kN:
the paper's 190 kN on its 4440 kN chain."""
JAM_FORCE_SHARE = 1.13
"""Force the jam's obstacle holds over the chain's breaking force [1], rounded to 10 kN: more
than the chain can pull, as the paper's 5000 kN on its 4440 kN chain."""


@dataclass(frozen=True)
class SizeClass:
    """The geometry a reference conveyor does not give, by its rated capacity."""

    name: str
    up_to_t_h: float
    """Largest rated capacity of the class [t/h]."""
    overhang_m: float
    """Head and tail overhang: conveying length beyond each sprocket centre [m]."""
    extra_chain_m: float
    """Chain in the loop beyond twice the centre distance and the sprocket wraps [m]."""
    bulk_height_m: float
    """Height of the bulk on the pans [m]."""


SIZE_CLASSES = (
    SizeClass("light", 500.0, 2.5, 8.0, 0.20),
    SizeClass("medium", 1500.0, 5.0, 20.0, 0.30),
    SizeClass("heavy", 3000.0, 9.5, 40.4, 0.441),  # the paper's SGZ1000/2000
    SizeClass("extra heavy", float("inf"), 11.0, 50.0, 0.50),
)
"""Size classes by rated capacity; the heavy class is the paper's conveyor."""


def size_class(capacity_t_h: float) -> SizeClass:
    """The size class of a conveyor of ``capacity_t_h`` [t/h]."""
    return next(c for c in SIZE_CLASSES if capacity_t_h <= c.up_to_t_h)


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


def _drives_text(count: int) -> str:
    return {1: "the motor", 2: "both motors"}.get(count, f"all {count} motors")


def _follow_text(names: tuple[str, ...]) -> str:
    if len(names) == 1:
        return ""
    return f"; each further motor follows the one before after {START_STEP_S:g} s"


def _templates(names: tuple[str, ...], centres_m: float, capacity_t_h: float,
               breaking_kN: float) -> list[dict[str, Any]]:
    """The scenarios of a reference conveyor (see the module text), as raw data."""
    pretension = 5.0 * round(PRETENSION_SHARE * breaking_kN / 5.0)
    jam_at = round(centres_m / 2.0)
    holding = 10.0 * round(JAM_FORCE_SHARE * breaking_kN / 10.0)
    delays = [START_STEP_S * k for k in range(len(names))]
    loading = {"mode": "constant", "feed_t_h": capacity_t_h, "shearer_position_m": jam_at}
    jam = {"time_s": 100.0, "stopping_force_kN": holding, "run": "upper", "position_m": jam_at}
    motors, follow = _drives_text(len(names)), _follow_text(names)
    jam_text = (f"Start at full load with {pretension:g} kN pretension; the upper run jams {jam_at:g} m "
                f"from the head (middle of the face) at 100 s, held by {holding:g} kN")
    return [
        {"name": f"start-pretension-{pretension:g}", "duration_s": 100.0, "load": "full",
         "pretension_kN": pretension, "start_delay_s": delays, "loading": loading,
         "description": f"Direct start of {motors} at full load, pretension {pretension:g} kN{follow}."},
        {"name": "jam-with-couplers", "duration_s": 140.0, "load": "full", "pretension_kN": pretension,
         "start_delay_s": delays, "loading": loading, "jam": jam, "description": f"{jam_text}."},
        {"name": "jam-without-couplers", "duration_s": 140.0, "load": "full", "pretension_kN": pretension,
         "start_delay_s": delays, "loading": loading, "jam": jam, "couplers": False,
         "description": f"{jam_text}; drives without fluid couplers (rigid motor-gearbox)."},
        {"name": "start-empty-then-load", "duration_s": 300.0, "load": "empty", "pretension_kN": pretension,
         "start_delay_s": delays, "loading": {**loading, "mode": "uniform", "start_s": 20.0},
         "description": f"Empty start with {pretension:g} kN pretension; from 20 s coal is fed uniformly "
                        f"along the face at {capacity_t_h:g} t/h and carried to the head."},
    ]


TEMPLATES = ("start-pretension-{P}", "jam-with-couplers", "jam-without-couplers", "start-empty-then-load")
"""The names of the scenarios a reference conveyor gets ({P}: its pretension in kN)."""


def _drives(base: model.Project, reference: ConveyorRecord) -> list[dict[str, Any]]:
    """The reference's drives as raw data, defaults but for their parts: the reference's (put in
    by the selection), or, a row that names none, the base's first drive's at that end."""
    ends = ["head"] * reference.head_drives + ["tail"] * reference.tail_drives
    source = {end: next((d for d in base.drives if d.end == end), base.head) for end in ends}
    return [model.Drive(end=end, motor=source[end].motor, coupler=source[end].coupler,  # type: ignore[arg-type]
                        gearbox=source[end].gearbox, sprocket=source[end].sprocket).model_dump()
            for end in ends]


def _inputs(reference: ConveyorRecord) -> dict[str, Any]:
    """The conveyor, material, design inputs and objectives of the reference: its figures, the
    defaults of its size class, the model's defaults for the rest (raw data)."""
    size = size_class(reference.capacity_t_h)
    material = model.Material().model_dump()
    material.update(bulk_mass_per_m_kg=bulk_mass_for_capacity_kg_m(reference.capacity_t_h,
                                                                   reference.chain_speed_m_s),
                    bulk_thickness_m=size.bulk_height_m)
    design = model.DesignInputs().model_dump()
    design["chute_area_m2"] = chute_area_for_capacity_m2(
        reference.capacity_t_h, reference.chain_speed_m_s, material["bulk_density_t_m3"] * 1000.0,
        material["loading_coefficient"])
    if reference.tail_drives:
        # Equal drives: the head end has head_drives shares of the power, the tail tail_drives.
        design["power_ratio_K"] = reference.head_drives / reference.tail_drives
    defaults = model.Objectives()
    scale = reference.chain_speed_m_s / defaults.target_chain_speed_m_s
    # The default band of acceptable speeds keeps its place around the target.
    objectives = defaults.model_dump()
    objectives.update(min_capacity_t_h=reference.capacity_t_h,
                      target_chain_speed_m_s=reference.chain_speed_m_s,
                      min_chain_speed_m_s=defaults.min_chain_speed_m_s * scale,
                      max_chain_speed_m_s=defaults.max_chain_speed_m_s * scale)
    conveyor = model.Conveyor().model_dump()
    conveyor.update(type_name=reference.name, conveying_length_m=reference.length_m,
                    head_overhang_m=size.overhang_m, tail_overhang_m=size.overhang_m,
                    chain_extra_length_m=size.extra_chain_m)
    return {"conveyor": conveyor, "material": material, "design": design, "objectives": objectives}


def project_from_reference(catalog: CatalogRepository, reference: ConveyorRecord,
                           base: model.Project) -> model.Project:
    """The project of ``reference`` (see the module text); ``base`` (the project open) gives
    only the parts a reference row does not name.

    Raises :class:`ReferenceConveyorError` when the reference names a motor, coupler, gearbox
    or sprocket the catalog lacks; an empty name keeps the base's part, and a chain the catalog
    does not know by the reference's name keeps the base's chain.
    """
    parts = _drive_records(catalog, reference)
    chain: ChainRecord | None = catalog.find("chains", reference.chain)  # type: ignore[assignment]
    size = size_class(reference.capacity_t_h)
    data: dict[str, Any] = {
        "name": reference.name, "schema_version": base.schema_version,
        "notes": f"Started from the reference conveyor {reference.name} of the catalog "
                 f"({reference.provenance or 'no source given'}); inputs it does not give are the "
                 f"defaults of the {size.name} size class and of the model.",
        **_inputs(reference), "drives": _drives(base, reference),
        "chain": model.Chain().model_dump() if chain is not None else base.chain.model_dump(),
        "return_sprocket": None if reference.tail_drives else base.tail_sprocket.model_dump(),
    }
    names = model.drive_names([d["end"] for d in data["drives"]])
    centres = centre_distance_m(reference.length_m, size.overhang_m, size.overhang_m)
    breaking = chain.breaking_force_kN if chain is not None else base.chain.breaking_force_kN
    data["scenarios"] = _templates(names, centres, reference.capacity_t_h, breaking)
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


__all__ = ["JAM_FORCE_SHARE", "PRETENSION_SHARE", "SIZE_CLASSES", "START_STEP_S", "TEMPLATES",
           "ReferenceConveyorError", "SizeClass", "project_from_reference", "size_class"]
