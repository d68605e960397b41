"""Catalog records of the drive types: a converter and a CST gearbox, seeded with provenance."""

from __future__ import annotations

import pytest

from afc_studio.catalog.records import REPRESENTATIVE, RecordError, validate_record
from afc_studio.catalog.repository import open_catalog
from afc_studio.project import load_project
from afc_studio.project.model import Gearbox


def test_seeded_converter_and_cst_give_a_project_their_settings(example_path) -> None:
    with open_catalog() as catalog:
        converter = catalog.get("converters", "MV-VFD-1250/3300")
        cst = catalog.get("cst_gearboxes", "CST-65K")
    assert REPRESENTATIVE in converter.provenance and REPRESENTATIVE in cst.provenance
    project = load_project(example_path)
    drive = project.drives[0]
    assert converter.rated_power_kW >= drive.motor.rated_power_kW
    assert converter.line_voltage_V == drive.motor.line_voltage_V
    vfd = converter.settings(ramp_time_s=12.0)
    assert (vfd.torque_limit_pct, vfd.ramp_time_s, vfd.name) == (150.0, 12.0, "MV-VFD-1250/3300")
    settings = cst.settings(control="speed")
    assert settings.capacity_Nm == pytest.approx(cst.clutch_capacity_kNm * 1e3)
    # The clutch passes 1.5 times the motor's rated torque at the output, and slips beyond.
    rated_out = drive.motor.rated_torque_Nm * cst.total_ratio
    assert 1.4 * rated_out < settings.capacity_Nm < 1.7 * rated_out
    gearbox = Gearbox(name=cst.name, stage_ratios=cst.stage_ratios,
                      shaft_inertias_kgm2=cst.shaft_inertias_kgm2, efficiency=cst.efficiency)
    assert gearbox.total_ratio == pytest.approx(drive.gearbox.total_ratio)


def test_a_cst_whose_clutch_cannot_carry_its_rated_torque_is_refused() -> None:
    with open_catalog() as catalog:
        data = {k: v for k, v in vars(catalog.get("cst_gearboxes", "CST-65K")).items()
                if k not in ("id", "source")}
    with pytest.raises(RecordError, match="max_pressure_bar = 5: the clutch's capacity"):
        validate_record("cst_gearboxes", {**data, "name": "weak", "max_pressure_bar": 5})
