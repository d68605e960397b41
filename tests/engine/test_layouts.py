"""Drive layouts: one drive at the head (1+0), two at the head and one at the tail (2+1), …

The laws: a single head drive meets the preliminary design's one-drive closed form (its
drive force and the four sprocket tensions, the slack point leaving the head); the drives of
a 2+1 layout share the load as the design split says and together balance the resistance;
a file of the old two-drive format runs exactly as before layouts existed.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from afc_studio.design.preliminary import preliminary_design
from afc_studio.engine.simulation import Simulation
from afc_studio.evaluate.objectives import evaluate
from afc_studio.evaluate.summary import finite_or_none, steady_window, summarize
from afc_studio.project import Project, load_project
from afc_studio.project.consistency import follow_geometry

DATA = Path(__file__).parent / "data"
SCENARIO = "start-pretension-190"


def layout(example: Project, heads: int, tails: int, K: float = 1.0, **changes: Any) -> Project:
    """The example on a straight face (no slope, no lay waves, no bend friction, no viscous
    drag, no overhangs, so the closed forms hold exactly), with ``heads`` copies of its head
    drive and ``tails`` of its tail drive, power ratio K, and its start-up scenario only."""
    data = example.model_dump(mode="json")
    head, tail = data["drives"]
    data["drives"] = [dict(head, end="head")] * heads + [dict(tail, end="tail")] * tails
    data["return_sprocket"] = None if tails else tail["sprocket"]
    data["conveyor"].update(installation_angle_deg=0.0, lay_angle_amplitude_deg=0.0,
                            head_overhang_m=0.0, tail_overhang_m=0.0)
    data["friction"].update(viscous_Ns_m_per_t=0.0, basis="own")
    data["design"].update(mu_loaded=data["friction"]["loaded"]["sliding"],
                          mu_unloaded=data["friction"]["unloaded"]["sliding"], mu_bend=0.0,
                          power_ratio_K=K)
    scenario = next(s for s in data["scenarios"] if s["name"] == SCENARIO)
    scenario.update({"start_delay_s": [0.5 * k for k in range(heads + tails)], "trips": [], **changes})
    data.update(scenarios=[scenario], calibrations=[], studies=[], kept_runs=[], compared_runs={})
    return Project.model_validate(follow_geometry(data))


def steady(project: Project) -> tuple[Simulation, Any, np.ndarray]:
    """The run, its steady window and each drive's mean force on its sprocket there, N."""
    sim = Simulation(project, SCENARIO)
    result = sim.run_to_end()
    window = result.between(*steady_window(result))
    forces = []
    for d in sim.model.drives:
        turbine = window[f"{d.name}_turbine_speed"] * math.pi / 30
        torque = window[f"{d.name}_coupler_torque"]
        forces.append(float(np.mean(d.chain_to_input * d.gearbox.output(torque, turbine))))
    return sim, window, np.array(forces)


def test_one_head_drive_meets_the_one_drive_closed_form(example: Project) -> None:
    project = layout(example, 1, 0)
    assert project.drive_names == ("head",) and project.layout == (1, 0)
    split = preliminary_design(project, drives=1).split
    assert split.slack_point == "head"
    sim, window, forces = steady(project)
    drive = float(forces.sum())
    assert drive == pytest.approx(split.head_drive_force_N, rel=0.02)
    # The four sprocket tensions, offset by the pretension's share: spring n−1 leaves the head
    # onto the return run (the slack point), n/2 enters the tail, n/2−1 leaves it, 0 enters the head.
    n = sim.model.elements
    f = window["tension"].mean(axis=0) * 1e3
    assert int(np.argmin(f)) == n - 1, "the chain is slackest leaving the head"
    low = f[n - 1]
    for spring, closed in ((n // 2, split.entering_tail_N), (n // 2 - 1, split.leaving_tail_N),
                           (0, split.entering_head_N)):
        assert f[spring] - low == pytest.approx(closed - split.leaving_head_N, rel=0.02)


def test_two_head_drives_and_one_tail_drive_share_as_the_split_says(example: Project) -> None:
    project = layout(example, 2, 1, K=2.0)
    assert project.drive_names == ("head1", "head2", "tail")
    shares = np.array(project.drive_shares())
    assert shares == pytest.approx([1 / 3, 1 / 3, 1 / 3])
    sim, window, forces = steady(project)
    power = np.array([window[f"{d}_motor_power"].mean() for d in project.drive_names])
    assert power / power.sum() == pytest.approx(shares, abs=0.02)
    # Force balance: the drives together carry the runs' sliding friction.
    m = sim.model
    assert forces.sum() == pytest.approx(float(np.sum(m.f_sliding)), rel=0.005)
    checks = {c.name: c for c in evaluate(sim.result(), project)}
    assert all(checks[f"{label} load share"].passed for label in ("Head 1", "Head 2", "Tail"))
    assert "Head load share" not in checks


def test_drives_on_one_shaft_count_its_sprocket_once(example: Project) -> None:
    one, two = (Simulation(layout(example, h, 1), SCENARIO).model for h in (1, 2))
    head = example.head
    # The second head drive adds its motor, coupler and gearbox, not a second sprocket.
    added = two.mass[0] - one.mass[0]
    d = two.drives[1]
    expected = d.reflected_mass(coupled=True)
    assert d.sprocket_inertia == 0.0 and added == pytest.approx(expected, rel=1e-12)
    assert two.drives[0].sprocket_inertia == head.sprocket.inertia_kgm2


def test_the_return_sprocket_of_a_head_only_conveyor_turns_with_the_chain(example: Project) -> None:
    project = layout(example, 1, 0)
    model = Simulation(project, SCENARIO).model
    idler = project.tail_sprocket
    half = model.elements // 2
    assert model.mass[half] - model.chain_mass[half] == pytest.approx(
        idler.inertia_kgm2 / idler.pitch_radius_m**2, rel=1e-12)


def test_a_tripped_head_drive_leaves_the_others_carrying_the_load(example: Project) -> None:
    project = layout(example, 2, 2, K=1.0, duration_s=80.0,
                     trips=[{"drive": "head2", "time_s": 60.0}])
    result = Simulation(project, SCENARIO).run_to_end()
    late = result.between(70.0, 80.0)
    assert abs(late["head2_motor_power"].mean()) < 1.0, "kW: the tripped motor draws nothing"
    others = [late[f"{d}_motor_power"].mean() for d in ("head1", "tail1", "tail2")]
    before = result.between(50.0, 60.0)
    assert all(p > before[f"{d}_motor_power"].mean() * 1.1
               for p, d in zip(others, ("head1", "tail1", "tail2"), strict=True))
    assert late["chain_speed"].mean() > 0.8 * before["chain_speed"].mean()


def test_a_file_of_the_old_two_drive_format_runs_as_before_layouts(tmp_path: Path) -> None:
    # summaries-before-layouts.json: `summarize(simulate(p, name)).to_json()` of these
    # scenarios of sgz1000-2000-schema2.afc, computed by commit b871cea (before layouts),
    # without its wall time.
    # Since then (issue 24) a snaked face has bend friction in the dynamic model too: the file's
    # face is made straight, which runs as the model did. And a steady window that a jam ends
    # leaves the jam's own sample out: the steady and fatigue figures of the jams (their
    # circulation cycle is the steady tension's) move by that one sample of a thousand.
    before = json.loads((DATA / "summaries-before-layouts.json").read_text())
    project = load_project(DATA / "sgz1000-2000-schema2.afc")
    project.design.max_pan_angle_deg = 0.0
    assert project.drive_names == ("head", "tail")
    for name, document in before.items():
        now = finite_or_none(summarize(Simulation(project, name).run_to_end()).to_json())
        now.pop("solve_wall_time_s")
        # The figures the summary had then, unchanged to rounding (it has gained the drive figures
        # since; the coupler's table lookup now computes its torque in another order, 1e-13).
        windowed = {"steady", "fatigue"} if name.startswith("jam") else set()
        for key in document:
            if key in windowed:
                continue
            assert _numbers(now[key]) == pytest.approx(_numbers(document[key]), rel=1e-9, abs=1e-6), name
            assert _shape(now[key]) == _shape(document[key]), name
        for key in windowed:
            assert _numbers(now[key]) == pytest.approx(_numbers(document[key]), rel=2e-3, abs=1e-9), name
        assert set(now) - set(document) == {"drive"}


def _shape(document: object) -> object:
    """A JSON document with each number replaced by its type: what must match exactly."""
    if isinstance(document, dict):
        return {key: _shape(value) for key, value in document.items()}
    if isinstance(document, list | tuple):
        return [_shape(value) for value in document]
    return type(document).__name__ if isinstance(document, int | float) else document


def _numbers(document: object) -> list[float]:
    """Every number of a JSON document, in order (None as NaN)."""
    if isinstance(document, dict):
        return [x for value in document.values() for x in _numbers(value)]
    if isinstance(document, list | tuple):
        return [x for value in document for x in _numbers(value)]
    if isinstance(document, bool) or document is None or isinstance(document, str):
        return []
    return [float(document)]


def test_layout_mistakes_name_their_field(example: Project) -> None:
    data = layout(example, 1, 1).model_dump(mode="json")
    one_time = r"start_delay_s = \[0.0\]: needs one time per drive \(2: head, tail\)"
    with pytest.raises(ValueError, match=one_time):
        Project.model_validate({**data, "scenarios": [dict(data["scenarios"][0], start_delay_s=[0.0])]})
    with pytest.raises(ValueError, match="return_sprocket: required when no drive is at the tail"):
        Project.model_validate({**data, "drives": data["drives"][:1], "scenarios": []})
    with pytest.raises(ValueError, match=r"trips\[0\].drive = 'head2': must be one of head, tail"):
        Project.model_validate({**data, "scenarios": [dict(data["scenarios"][0], trips=[
            {"drive": "head2", "time_s": 50.0}])]})
    with pytest.raises(ValueError, match="the head drives come first"):
        Project.model_validate({**data, "drives": data["drives"][::-1]})
