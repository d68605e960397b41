"""The design-figure table and the pickers' fit check: one declaration, every reader agrees."""

from __future__ import annotations

import math
from collections.abc import Iterator
from pathlib import Path

import pytest

from afc_studio.catalog.repository import CatalogRepository, open_catalog
from afc_studio.design.figures import KEY_FIGURES, DesignFigure, design_figures
from afc_studio.design.preliminary import preliminary_design
from afc_studio.design.selection import fits
from afc_studio.engine.components import rated_chain_speed_m_s, stall_torque_Nm
from afc_studio.project import Project, load_project
from afc_studio.project.fields import synchronous_speed_rpm


@pytest.fixture
def project(example_path: Path) -> Project:
    project = load_project(example_path)
    project.design.power_ratio_K = 2.0  # unequal shares, so head and tail differ
    return project


@pytest.fixture
def catalog() -> Iterator[CatalogRepository]:
    with open_catalog() as repository:
        yield repository


def test_figures_are_the_design_in_engineering_units(project: Project) -> None:
    design = preliminary_design(project)
    figures = {f.key: f for f in design_figures(design)}
    assert len(figures) == len(design_figures(design)), "keys are unique"
    assert figures["power_demand_kW"].value == pytest.approx(design.power_demand_W / 1e3)
    assert figures["head_drive_power_kW"].value == pytest.approx(design.power_demand_W / 1e3 * 2 / 3)
    assert figures["tail_drive_power_kW"].value == pytest.approx(design.power_demand_W / 1e3 / 3)
    total_bend = design.bend_angle_rad_per_m * design.length_m
    assert figures["total_bend_angle_rad"].value == pytest.approx(total_bend)
    assert figures["entering_head_kN"].value == pytest.approx(design.split.entering_head_N / 1e3)
    assert figures["slack_point"].value == str(design.slack_point)
    assert figures["chain_safety_factor"].source == f"≥ {design.required_chain_safety_factor:g}"
    assert all(f.label and isinstance(f.unit, str) for f in figures.values())


def test_key_figures_and_json_read_the_table(project: Project) -> None:
    design = preliminary_design(project)
    figures = {f.key: f.value for f in design_figures(design)}
    assert design.key_figures() == {key: figures[key] for key in KEY_FIGURES}
    document = design.to_json()
    for key in ("capacity_t_h", "F0_kN", "Fu_kN", "power_demand_kW", "max_static_tension_kN",
                "chain_safety_factor", "bend_angle_rad_per_m", "total_bend_angle_rad", "slack_point"):
        assert document[key] == figures[key], key
    assert document["drive_power_kW"] == [figures["head_drive_power_kW"], figures["tail_drive_power_kW"]]
    assert document["tensions_kN"] == {point: figures[f"{point}_kN"] for point in
                                       ("leaving_head", "entering_tail", "leaving_tail", "entering_head")}


@pytest.mark.parametrize(("value", "digits", "text"), [
    (1234.5678, 4, "1235"), (123456.7, 4, "123457"), (0.000123456, 3, "0.000123"), (2.0, 4, "2"),
    (math.nan, 4, "—"), (math.inf, 4, "—"), ("head", 4, "head"),
])
def test_figure_text(value: float | str, digits: int, text: str) -> None:
    assert DesignFigure("k", "label", "", value, digits).text() == text


def test_fits_applies_the_selections_checks(project: Project, catalog: CatalogRepository) -> None:
    design = preliminary_design(project)
    need_kW = [design.power_margin * p / 1e3 for p in design.drive_power_W]
    motors = catalog.list("motors")
    for index, drive in enumerate(("head", "tail")):
        for motor in motors:
            expected = (motor.rated_power_kW >= need_kW[index]
                        and motor.frequency_Hz == design.supply_frequency_Hz
                        and motor.line_voltage_V == design.supply_voltage_V)
            assert fits(f"{drive}.motor", motor, design, {}) is expected
    assert {fits("head.motor", m, design, {}) for m in motors} == {True, False}, "the catalog has both"
    need_chain_kN = design.required_chain_safety_factor * design.max_static_tension_N / 1e3
    for chain in catalog.list("chains"):
        assert fits("chain", chain, design, {}) is (chain.breaking_force_kN >= need_chain_kN)
    motor = max(motors, key=lambda m: m.rated_power_kW)
    for coupler in catalog.list("couplers"):
        assert fits("head.coupler", coupler, design, {}), "without a motor every coupler fits"
        low, high = coupler.power_range_kW(motor.rated_speed_rpm)
        assert fits("head.coupler", coupler, design, {"head.motor": motor}) is (
            low <= motor.rated_power_kW <= high)
    chain = catalog.list("chains")[0]
    for sprocket in catalog.list("sprockets"):
        assert fits("tail.sprocket", sprocket, design, {"chain": chain}) is sprocket.fits(chain)
    assert all(fits("head.gearbox", g, design, {}) for g in catalog.list("gearboxes"))
    # Nothing fits a drive the design does not have.
    assert not any(fits("head2.motor", m, design, {}) for m in motors)


def test_nameplate_figures_by_hand(project: Project) -> None:
    assert synchronous_speed_rpm(50.0, 2) == 1500.0
    assert synchronous_speed_rpm(60.0, 3) == 1200.0
    coupler = project.head.coupler
    omega = 1480.0 * math.pi / 30.0
    assert stall_torque_Nm(coupler, 1480.0) == pytest.approx(
        coupler.torque_coefficient[0] * coupler.fluid_density_kg_m3 * coupler.diameter_m**5 * omega**2)
    # 1500 r/min through 40:1 on a 0.2 m pitch radius: 157.08 rad/s / 40 · 0.2 m.
    assert rated_chain_speed_m_s(1500.0, 40.0, 0.2) == pytest.approx(1500 * math.pi / 30 / 40 * 0.2)
    assert rated_chain_speed_m_s(1500.0, 40.0, 0.2) == pytest.approx(0.7853981634)
