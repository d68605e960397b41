"""Catalogs the selection tests build, and the small face of a new user.

:func:`fill_catalog` replaces the shipped components by a ladder of sizes from 30 kW motors
and 14 mm chains up to the largest face conveyors, each item derived from one shipped record of
its kind by the catalog's own sizing rules (nameplate torque = P/ω, coupler power ∝ D⁵, sprocket
pitch radius of a round-link pocket, breaking force of grade C, EA = 0.854e11·d² per strand),
(inertias roughly scaled with size), so the selection rules are tested against sizes the
shipped catalog may not hold.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path
from typing import Any

from afc_studio.catalog.records import record_to_dict
from afc_studio.catalog.repository import CatalogRepository
from afc_studio.project import Project, load_project
from afc_studio.project.consistency import follow_geometry

KINDS = ("motors", "couplers", "gearboxes", "chains", "sprockets")
MOTOR_KW = (30, 45, 55, 75, 90, 110, 132, 160, 200, 250, 315, 400)
MOTOR_KW_3300 = (525, 700, 855, 1000, 1200, 1400, 1600)
COUPLER_KW = ((20, 36), (32, 58), (52, 95), (85, 155), (140, 250), (225, 400), (360, 640),
              (580, 1030), (930, 1650))
GEARBOX_KNM = (8, 15, 30, 60, 100, 140, 200, 280, 350)
STAGES = ((2.0, 2.0, 4.5), (2.2, 2.2, 4.5), (2.37, 2.19, 5.0), (2.37, 2.19, 5.47), (2.6, 2.4, 5.2))
CHAIN_SIZES = ((14, 50, 14.0), (18, 64, 22.0), (22, 86, 32.0), (26, 92, 45.0), (30, 108, 62.0),
               (34, 126, 85.0), (38, 137, 112.0), (42, 146, 150.0), (48, 152, 200.0))
"""Chain sizes: wire d [mm], pitch p [mm], a twin chain's mass with scrapers [kg/m] (a single
chain of the size, with its centre scrapers, weighs 60 % of that)."""
STRANDS = (1, 2)


def _motor(template: dict, kW: float, volts: float) -> dict:
    rpm = template["rated_speed_rpm"]
    return {**template, "name": f"M{volts:g}-{kW:g}", "rated_power_kW": kW, "line_voltage_V": volts,
            "rated_torque_Nm": kW * 1e3 / (rpm * math.pi / 30), "rotor_inertia_kgm2": 0.023 * kW}


def _coupler(template: dict, low: float, high: float) -> dict:
    scale = high / template["max_power_kW"]  # power ∝ D⁵ at one speed, inertia ∝ D⁵ too
    return {**template, "name": f"C-{high:g}", "min_power_kW": low, "max_power_kW": high,
            "diameter_m": template["diameter_m"] * scale ** 0.2,
            "impeller_inertia_kgm2": template["impeller_inertia_kgm2"] * scale,
            "turbine_inertia_kgm2": template["turbine_inertia_kgm2"] * scale}


def _gearbox(template: dict, kNm: float, stages: tuple[float, ...]) -> dict:
    scale = kNm / template["rated_output_torque_kNm"]
    return {**template, "name": f"G{kNm:g}-{math.prod(stages):.1f}", "stage_ratios": list(stages),
            "rated_output_torque_kNm": kNm,
            "shaft_inertias_kgm2": [j * scale for j in template["shaft_inertias_kgm2"]]}


def _chain(template: dict, d: float, p: float, mass: float, strands: int) -> dict:
    return {**template, "name": f"{d:g}x{p:g} {'twin' if strands == 2 else 'single'} C",
            "link_diameter_mm": d, "link_pitch_mm": p, "strands": strands,
            "breaking_force_kN": strands * 2 * math.pi * d**2 / 4 * 800 / 1e3,
            "mass_per_m_kg": mass if strands == 2 else 0.6 * mass,
            "axial_stiffness_MN": strands * 0.854e11 * (d / 1e3) ** 2 / 1e6}


def _sprocket(template: dict, d: float, p: float, teeth: int, strands: int) -> dict:
    half = math.pi / 2 / teeth
    radius = 0.5 * math.hypot(p / math.sin(half), d / math.cos(half)) / 1e3
    return {**template, "name": f"{d:g}x{p:g}-{'TS'[strands == 1]}{teeth}", "link_diameter_mm": d,
            "link_pitch_mm": p, "strands": strands, "teeth": teeth, "pitch_radius_m": radius,
            "inertia_kgm2": 200 * strands * radius**4 * d}


def ladder_records(templates: dict[str, dict]) -> dict[str, list[dict]]:
    """The ladder of every kind, each derived from ``templates[kind]`` (a shipped record; chains
    and sprockets from ``templates["chains", strands]``, one per strand count)."""
    motors = [_motor(templates["motors"], kW, volts) for volts in (660, 1140) for kW in MOTOR_KW]
    motors += [_motor(templates["motors"], kW, 3300) for kW in MOTOR_KW_3300]
    return {
        "motors": motors,
        "couplers": [_coupler(templates["couplers"], low, high) for low, high in COUPLER_KW],
        "gearboxes": [_gearbox(templates["gearboxes"], kNm, st) for kNm in GEARBOX_KNM for st in STAGES],
        "chains": [_chain(templates["chains", n], d, p, m, n) for d, p, m in CHAIN_SIZES for n in STRANDS],
        "sprockets": [_sprocket(templates["sprockets", n], d, p, z, n)
                      for d, p, _ in CHAIN_SIZES for z in (6, 7, 8) for n in STRANDS],
    }


def fill_catalog(catalog: CatalogRepository,
                 keep: Callable[[str, dict], bool] = lambda kind, record: True) -> None:
    """Replace ``catalog``'s components by the ladder (the records ``keep`` accepts)."""
    templates: dict[Any, dict] = {kind: record_to_dict(catalog.list(kind)[0]) for kind in KINDS}
    # A single and a twin record of the shipped ones: whatever else a strand count implies
    # (an arrangement, say) comes with it.
    templates |= {(kind, n): record_to_dict(next(r for r in catalog.list(kind) if r.strands == n))
                  for kind in ("chains", "sprockets") for n in STRANDS}
    for template in templates.values():
        template.pop("id", None)
        template["source"] = "user"
    for kind in KINDS:
        for record in catalog.list(kind):
            catalog.delete(kind, record.name)
    for kind, records in ladder_records(templates).items():
        catalog.add_many(kind, [r for r in records if keep(kind, r)])


def small_face(example_path: Path) -> Project:
    """A new user's small face from the example: 100 m, 150 t/h at 0.86 m/s, a light twin
    chain of 18 kg/m and 48 kg/m of coal; the scenarios without a jam (the example's jams lie
    beyond the shorter face)."""
    data = load_project(example_path).model_dump()
    data["conveyor"]["conveying_length_m"] = 100.0
    data["objectives"].update(min_capacity_t_h=150.0, target_chain_speed_m_s=0.86)
    data["chain"].update(name="18x64 twin", link_diameter_mm=18.0, link_pitch_mm=64.0, mass_per_m_kg=18.0,
                         breaking_force_kN=814.0, axial_stiffness_MN=55.3)
    data["material"]["bulk_mass_per_m_kg"] = 48.0
    data["scenarios"] = [s for s in data["scenarios"] if s.get("jam") is None]
    return Project.model_validate(follow_geometry(data))
