"""Converter and CST drives and the polygon effect in whole runs: the laws they must keep."""

from __future__ import annotations

import importlib.util
import math
from pathlib import Path

import numpy as np
import pytest

from afc_studio import paths
from afc_studio.engine import modern_drives as md
from afc_studio.engine.simulation import Simulation
from afc_studio.evaluate.summary import steady_window
from afc_studio.project import Project, load_project
from afc_studio.project.drive_types import CstSettings, VfdSettings
from afc_studio.project.io import project_to_json
from afc_studio.project.model import Friction, FrictionRun


def typed(example: Project, kind: str, scenario: str = "start-pretension-190", **changes) -> Project:
    """The example with both drives of ``kind`` (the tail following the head) and one
    scenario, changed by ``changes``."""
    project = example.model_copy(deep=True)
    for k, drive in enumerate(project.drives):
        drive.drive_type = kind
        if kind == "vfd":
            drive.vfd = VfdSettings(follow="head" if k else "")
        elif kind == "cst":
            drive.cst = CstSettings(follow="head" if k else "")
    project.scenarios = [project.scenario(scenario).model_copy(update=changes)]
    return Project.model_validate(project.model_dump())


def test_converter_holds_its_ramp_within_its_torque_limit(example: Project) -> None:
    project = typed(example, "vfd", duration_s=30.0)
    sim = Simulation(project)
    result = sim.run_to_end()
    limit = 1.5 * project.head.motor.rated_torque_Nm
    rated = project.head.motor.rated_speed_rpm
    for name in ("head", "tail"):
        assert np.abs(result[f"{name}_motor_torque"]).max() <= limit * (1 + 1e-12)
    ramp = (result.time > 1.0) & (result.time < 15.0)
    error = result["head_motor_speed"][ramp] - result["head_speed_reference"][ramp]
    assert np.abs(error).max() < 0.05 * rated, "the master follows its ramp"
    assert result["head_speed_reference"][result.time > 11.0] == pytest.approx(rated)


def test_converter_drives_balance_friction_and_gravity_at_steady_state(example: Project) -> None:
    sim = Simulation(typed(example, "vfd", duration_s=40.0))
    result = sim.run_to_end()
    m = sim.model
    window = result.between(*steady_window(result))
    drive = 0.0
    for d in m.drives:
        speed = window[f"{d.name}_motor_speed"] * math.pi / 30
        drive += float(np.mean(d.chain_to_input * d.gearbox.output(window[f"{d.name}_motor_torque"], speed)))
    v = window["velocity"].mean(axis=0)
    # The bend friction μ·α·ℓ·T from the mean tension through each volume (N; kN recorded).
    tension = 1e3 * window["tension"].mean(axis=0)
    bend = m.bend * 0.5 * (np.roll(tension, 1) + tension)
    resistance = float(np.sum(m.f_sliding + bend + m.f_viscous * v) - np.sum(m.f_gravity))
    assert drive == pytest.approx(resistance, rel=0.005)


@pytest.mark.parametrize("mode", ["torque", "droop"])
def test_master_and_follower_share_within_two_percent_with_unequal_friction(
        example: Project, mode: str) -> None:
    project = typed(example, "vfd", duration_s=40.0)
    # A droop follower and its master share alike with the same droop.
    project.drives[1].vfd = VfdSettings(follow="head", follower_mode=mode, droop_pct=5.0)
    project.drives[0].vfd = VfdSettings(droop_pct=5.0 if mode == "droop" else 0.0)
    # The loaded run (toward the head) drags far more than the return run (toward the tail).
    project.friction = Friction(basis="own", loaded=FrictionRun(static=0.4, sliding=0.35),
                                unloaded=FrictionRun(static=0.12, sliding=0.1))
    result = Simulation(project).run_to_end()
    window = result.between(*steady_window(result))
    head, tail = (float(window[f"{d}_motor_power"].mean()) for d in ("head", "tail"))
    assert head / (head + tail) == pytest.approx(0.5, abs=0.01)


def test_torque_limit_caps_the_jam_torque(example: Project) -> None:
    project = typed(example, "vfd", "jam-with-couplers", duration_s=103.0)
    result = Simulation(project).run_to_end()
    limit = 1.5 * project.head.motor.rated_torque_Nm
    jam = result.time >= 100.0
    for name in ("head", "tail"):
        torque = result[f"{name}_motor_torque"][jam]
        assert torque.max() <= limit * (1 + 1e-12)
        assert torque.max() >= 0.99 * limit, "the speed controller drives into the limit"


@pytest.mark.parametrize("control", ["ramp", "speed"])
def test_cst_passes_nothing_open_and_the_full_motor_torque_locked(example: Project, control: str) -> None:
    project = typed(example, "cst", duration_s=40.0)
    project.drives[0].cst = CstSettings(control=control)
    sim = Simulation(project)
    result = sim.run_to_end()
    settings = project.head.cst_settings
    engage = settings.engage_delay_s
    if control == "speed":  # the chain follows the S-curve reference: half way at half time
        rated = sim.model.drives[0].control[md.K_RATED_CHAIN_SPEED]
        half = np.searchsorted(result.time, engage + 0.5 * settings.ramp_time_s)
        assert result["chain_speed"][half] == pytest.approx(0.5 * rated, abs=0.05 * rated)
    open_ = result.time < engage
    assert np.all(result["head_clutch_torque"][open_] == 0.0)
    assert np.all(result["velocity"][open_] == 0.0), "the chain stays at rest"
    run_up = open_ & (result.time > 2.0)
    n0 = sim.model.drives[0].motor.synchronous_speed * 30 / math.pi
    assert result["head_motor_speed"][run_up].min() > 0.99 * n0, "the motor runs up unloaded"
    window = result.between(*steady_window(result))
    for name in ("head", "tail"):
        assert np.abs(window[f"{name}_clutch_slip"]).max() < 0.1, "locked: slip below 0.1 %"
        clutch, motor = window[f"{name}_clutch_torque"].mean(), window[f"{name}_motor_torque"].mean()
        assert clutch == pytest.approx(motor, rel=1e-3)


def test_cst_motor_energy_goes_into_the_clutch(example: Project) -> None:
    # Motor energy = clutch input energy + the rotor's kinetic energy gained.
    project = typed(example, "cst", duration_s=30.0, output_interval_s=0.002)
    sim = Simulation(project)
    result = sim.run_to_end()
    w = result["head_motor_speed"] * math.pi / 30
    t = result.time
    motor = np.trapezoid(result["head_motor_torque"] * w, t)
    clutch = np.trapezoid(result["head_clutch_torque"] * w, t)
    kinetic = 0.5 * sim.model.drives[0].motor.inertia * (w[-1] ** 2 - w[0] ** 2)
    assert motor == pytest.approx(clutch + kinetic, rel=0.01)
    assert clutch > 10 * kinetic, "the clutch carried the run"


def _ripple_frequency_Hz(t: np.ndarray, v: np.ndarray) -> float:
    """Cycles per second of a periodic speed, from its first and last upward mean crossing."""
    above = v > v.mean()
    rises = np.flatnonzero(~above[:-1] & above[1:])
    return (len(rises) - 1) / float(t[rises[-1]] - t[rises[0]])


@pytest.mark.parametrize("teeth", [5, 6, 7])
def test_polygon_ripple_matches_the_closed_form(example: Project, teeth: int) -> None:
    """A wheel of z pockets carries 2z links per turn: the chain speed pulses 2z times a turn
    by 1 − cos(π/2z) of its peak (the 2z-gon), within 2 %."""
    project = typed(example, "vfd", duration_s=25.0, output_interval_s=5e-4, load="empty")
    for drive in project.drives:
        drive.sprocket.polygon_effect = True
        drive.sprocket.teeth = teeth
        drive.sprocket.inertia_kgm2 = 1e5  # the sprocket turns at a steady speed
    result = Simulation(project).run_to_end()
    window = result.between(20.0, 25.0)
    v = window.element("velocity", 1)
    omega = window["head_sprocket_speed"]
    ripple = (v.max() - v.min()) / v.max()
    assert ripple == pytest.approx(1.0 - math.cos(math.pi / (2 * teeth)), rel=0.02)
    turns_per_s = float(omega.mean()) / 60.0
    assert _ripple_frequency_Hz(window.time, v) == pytest.approx(2 * teeth * turns_per_s, rel=0.02)
    assert (omega.max() - omega.min()) / omega.max() < 0.1 * ripple, "at constant sprocket speed"


@pytest.mark.parametrize("polygon", [True, False])
def test_a_polygonal_idler_gives_the_closed_form_ripple(polygon: bool) -> None:
    """The tail idler of a head-only face (no drive there) with the polygon effect: heavy,
    it turns at a steady speed, and the chain leaving it pulses by 1 − cos(π/2z); round, not."""
    project = load_project(paths.examples()[1])
    assert project.layout == (1, 0)
    project.return_sprocket.polygon_effect = polygon
    project.return_sprocket.inertia_kgm2 = 3e4  # ~1.4 Mt at its pitch radius: a steady speed
    # A straight face: the bend friction's pull on the tension ripple would add to the pulse.
    project.design.max_pan_angle_deg = 0.0
    project.scenarios = [project.scenario("start").model_copy(
        update={"duration_s": 40.0, "output_interval_s": 5e-4, "load": "empty"})]
    project = Project.model_validate(project.model_dump())
    result = Simulation(project).run_to_end()
    window = result.between(35.0, 40.0)
    v = window.element("velocity", result.elements // 2 + 1)  # the idler's volume
    ripple = (v.max() - v.min()) / v.max()
    closed = 1.0 - math.cos(math.pi / (2 * project.return_sprocket.teeth))
    if polygon:
        assert ripple == pytest.approx(closed, rel=0.02)
    else:
        assert ripple < 1e-3 * closed


@pytest.mark.parametrize("kind", ["vfd", "cst"])
def test_example_variants_are_the_scripts_and_run_their_scenarios(example: Project, kind: str) -> None:
    script = Path(__file__).resolve().parents[2] / "benchmarks" / "drive_types.py"
    spec = importlib.util.spec_from_file_location("drive_types_script", script)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    path = paths.example_project().with_name(f"sgz1000-2000-{kind}.afc")
    stored = load_project(path)
    assert project_to_json(stored) == project_to_json(module.variant(example, kind))
    assert [d.drive_type for d in stored.drives] == [kind, kind]
    assert [d.follows for d in stored.drives] == [None, "head"]
    assert [s.name for s in stored.scenarios] == ["start-loaded", "jam", "head-trip", "shearer-sharing"]
    trip = Simulation(stored, "head-trip").run_to_end()
    carried = trip.between(80.0, 90.0)
    assert carried["chain_speed"].mean() > 0.9 * trip.between(50.0, 60.0)["chain_speed"].mean(), \
        "the tail carries on"


def test_cst_clutch_slips_at_its_capacity_in_a_jam(example: Project) -> None:
    project = typed(example, "cst", "jam-with-couplers", duration_s=106.0)
    sim = Simulation(project)
    result = sim.run_to_end()
    capacity = project.head.cst_settings.capacity_Nm / project.head.gearbox.total_ratio
    held = result.time >= 103.0
    for name in ("head", "tail"):
        clutch = result[f"{name}_clutch_torque"]
        assert clutch.max() <= capacity * (1 + 1e-12)
        assert clutch[held].min() > 0.99 * capacity, "held by the jam, the clutch slips at capacity"
        assert result[f"{name}_clutch_slip"][held].min() > 90.0
        assert result[f"{name}_motor_speed"][held].min() > 0.9 * project.head.motor.rated_speed_rpm, \
            "the motors run on"
