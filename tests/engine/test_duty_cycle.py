"""Issue 14: a shift as one scenario (a duty cycle of the shearer) and durations up to a day."""

from __future__ import annotations

import copy
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from afc_studio.engine import duty, guard, kernel
from afc_studio.engine.assembly import assemble
from afc_studio.engine.simulation import Simulation
from afc_studio.project import ProjectError, project_from_dict
from afc_studio.project.model import MAX_TIME_S, DutyCycle, DutySegment, Project

FACE_M = 280.0  # the example's sprocket centre distance
FAST_M_MIN = 60.0  # 1 m/s: a pass of the face in 280 s keeps the runs short


@pytest.fixture
def data(example_path: Path) -> dict[str, Any]:
    return json.loads(example_path.read_text(encoding="utf-8"))


def _shift(example: Project, segments: list[DutySegment], repeats: int = 0, hours: float = 0.0,
           duration_s: float = 1400.0) -> Project:
    """The example's shearer scenario (from the tail end, at 20 s) with a duty cycle."""
    scenario = example.scenario("shearer-cutting").model_copy(deep=True)
    scenario.duration_s = duration_s
    scenario.duty_cycle = DutyCycle(segments=segments, repeats=repeats, hours=hours)
    return example.model_copy(update={"scenarios": [scenario]})


def _pattern(idle_s: float = 60.0) -> list[DutySegment]:
    return [DutySegment(kind="cut_to_head", haulage_m_min=FAST_M_MIN),
            DutySegment(kind="cut_to_tail", haulage_m_min=FAST_M_MIN),
            DutySegment(kind="idle", duration_s=idle_s)]


def test_the_shift_scenario_unrolls_into_cuts_from_face_end_to_face_end(example: Project) -> None:
    scenario = example.scenario("shift")
    cycle, spec = scenario.duty_cycle, scenario.loading
    assert cycle is not None and cycle.hours == 8.0
    table = duty.cuts(spec, cycle, FACE_M, 2 * scenario.duration_s, lambda t: t)
    speed = cycle.segments[0].haulage_m_min / 60.0
    period = 2 * FACE_M / speed + cycle.segments[2].duration_s
    start, end = spec.start_s, spec.start_s + cycle.hours * 3600.0
    full = int((end - start) // period)
    assert table[0, kernel.D_START] == start and table[-1, kernel.D_END] == pytest.approx(end)
    assert len(table) == 2 * full + 2  # the last cycle cut short during its cut back
    # Cuts alternate from the tail end toward the head and back, each over the whole face.
    assert list(table[:4, kernel.D_DIRECTION]) == [-1.0, 1.0, -1.0, 1.0]
    assert np.allclose(table[:-1:2, kernel.D_POSITION], FACE_M)
    assert np.allclose(table[1::2, kernel.D_POSITION], 0.0, atol=1e-9)
    assert np.allclose(table[:-1, kernel.D_END] - table[:-1, kernel.D_START], FACE_M / speed)
    # The idle time lies between a cut back and the next cut to the head.
    idle = cycle.segments[2].duration_s
    assert np.allclose(table[2::2, kernel.D_START] - table[1:-1:2, kernel.D_END], idle)
    assert np.all(table[:, kernel.D_RATE] == spec.feed_t_h / 3.6)


def test_the_feed_follows_the_pattern(example: Project) -> None:
    """Bulk fed per cycle = rate × cutting time, none while idle (and after the last cycle);
    the run feeds what the kernel's feed gives, step by step."""
    idle = 60.0
    project = _shift(example, _pattern(idle), repeats=2, duration_s=1400.0)
    sim = Simulation(project, elements=8)
    model = sim.model
    steps = np.arange(model.steps)
    feed = np.array([_fed(model, k * model.dt) for k in steps])  # kg/s in each step
    rate = project.scenarios[0].loading.feed_t_h / 3.6
    cut = FACE_M / (FAST_M_MIN / 60.0)
    start, cycle = 20.0, 2 * cut + idle
    t = steps * model.dt
    assert set(np.unique(feed)) == {0.0, rate}
    for k in range(2):
        cycle_start = start + k * cycle
        during = (t >= cycle_start - 1e-9) & (t < cycle_start + cycle - 1e-9)
        assert feed[during].sum() * model.dt == pytest.approx(rate * 2 * cut, rel=1e-9)
        idle_time = during & (t >= cycle_start + 2 * cut - 1e-9)
        assert idle_time.sum() * model.dt == pytest.approx(idle) and not feed[idle_time].any()
    assert not feed[(t < start - 1e-9) | (t >= start + 2 * cycle - 1e-9)].any()
    sim.run_to_end()
    assert sim.bulk_totals[0] == pytest.approx(feed.sum() * model.dt, rel=1e-9)


def _fed(model, t: float) -> float:
    out = np.zeros(model.elements)
    kernel._feed(t, model.loading, model.surges, model.bulk_coef, model.elements // 2, out)
    return float(out.sum())


def _fed_volume(model, t: float) -> int | None:
    out = np.zeros(model.elements)
    kernel._feed(t, model.loading, model.surges, model.bulk_coef, model.elements // 2, out)
    fed = np.flatnonzero(out)
    return int(fed[0]) if len(fed) else None


def test_the_shearer_turns_at_the_face_ends(example: Project) -> None:
    # A cut toward the head lasting longer than the face: the shearer turns at the head.
    long_cut = [DutySegment(kind="cut_to_head", duration_s=400.0, haulage_m_min=FAST_M_MIN),
                DutySegment(kind="idle", duration_s=100.0)]
    project = _shift(example, long_cut, repeats=1)
    model = assemble(project, project.scenarios[0], elements=40)
    pitch = FACE_M / 20
    path = [(t, _fed_volume(model, 20.0 + t)) for t in np.arange(0.0, 400.0, 10.0)]
    volumes = [v for _, v in path]
    assert all(v is not None for v in volumes)
    turn = int(np.argmin(volumes))
    assert volumes[turn] == 0 and path[turn][0] == pytest.approx(FACE_M / 1.0, abs=pitch)
    assert np.all(np.diff(volumes[: turn + 1]) <= 0) and np.all(np.diff(volumes[turn:]) >= 0)
    assert volumes[-1] == round(duty.moved(FACE_M, -1.0, 390.0, FACE_M) / pitch)
    assert _fed_volume(model, 20.0 + 450.0) is None  # idle: no feed


def test_idle_leaves_the_shearer_where_it_stopped(example: Project) -> None:
    pattern = [DutySegment(kind="cut_to_head", duration_s=100.0, haulage_m_min=FAST_M_MIN),
               DutySegment(kind="idle", duration_s=50.0)]
    project = _shift(example, pattern, repeats=2)
    model = assemble(project, project.scenarios[0], elements=40)
    pitch = FACE_M / 20
    # The second cut starts where the first stopped (180 m), not where a moving shearer would be.
    assert _fed_volume(model, 20.0 + 150.0 + 0.5) == round((FACE_M - 100.0) / pitch)
    assert _fed_volume(model, 20.0 + 120.0) is None


def test_a_run_without_duty_cycle_feeds_as_before(example: Project) -> None:
    project = example.model_copy(update={"scenarios": [example.scenario("shearer-cutting")]})
    model = assemble(project, project.scenarios[0], elements=40)
    assert model.loading.shape == (kernel.LOADING_PARAMS,)


def test_a_scenario_may_last_a_day(data: dict[str, Any]) -> None:
    data["scenarios"][0]["duration_s"] = MAX_TIME_S
    project = project_from_dict(copy.deepcopy(data))
    assert project.scenarios[0].duration_s == 24 * 3600.0
    data["scenarios"][0]["duration_s"] = MAX_TIME_S + 1
    with pytest.raises(ProjectError) as error:
        project_from_dict(data)
    assert "scenarios[0].duration_s = 86401" in str(error.value) and "86400" in str(error.value)


@pytest.mark.parametrize("elements", [20, 200])
def test_the_guard_allows_a_day_at_a_coarse_output_interval(example: Project, elements: int) -> None:
    day = example.scenario("shift").model_copy(update={"duration_s": MAX_TIME_S, "output_interval_s": 10.0})
    project = example.model_copy(update={"scenarios": [day]})
    estimate = guard.check(project, assemble(project, day, elements))
    assert estimate.samples == MAX_TIME_S / 10.0 + 1
    assert estimate.wall_time_s < guard.MAX_WALL_TIME_S
    assert "of computing" in estimate.describe()
    fine = day.model_copy(update={"output_interval_s": 0.01})
    with pytest.raises(guard.RunTooLargeError, match=r"GB .*output_interval_s = 0\.01 s"):
        guard.check(project, assemble(project, fine, elements))


@pytest.mark.parametrize(
    ("change", "expected"),
    [
        (lambda c: c["segments"][2].update(duration_s=0.0),
         "scenarios[8].duty_cycle.segments[2].duration_s = 0: an idle segment needs a duration"),
        (lambda c: c.update(repeats=-1), "scenarios[8].duty_cycle.repeats = -1"),
        (lambda c: c.update(repeats=2), "give one of them"),
        (lambda c: c.update(hours=0.0), "give one of them"),
        (lambda c: c.update(hours=25.0), "scenarios[8].duty_cycle.hours = 25"),
        (lambda c: c["segments"][0].update(kind="stand"), "scenarios[8].duty_cycle.segments[0].kind"),
        (lambda c: c["segments"][0].update(haulage_m_min=0.0),
         "scenarios[8].duty_cycle.segments[0].haulage_m_min = 0"),
        (lambda c: c.update(segments=[]), "scenarios[8].duty_cycle.segments"),
    ],
)
def test_duty_cycle_values_are_refused_by_name(data: dict[str, Any], change, expected: str) -> None:
    change(data["scenarios"][8]["duty_cycle"])
    with pytest.raises(ProjectError) as error:
        project_from_dict(data)
    assert expected in str(error.value)


def test_a_duty_cycle_needs_the_shearer(data: dict[str, Any]) -> None:
    data["scenarios"][8]["loading"]["mode"] = "uniform"
    with pytest.raises(ProjectError, match=r"duty_cycle: .*loading.mode must be 'shearer' \(is 'uniform'\)"):
        project_from_dict(data)


def test_a_pattern_that_takes_no_time_is_refused(example: Project) -> None:
    # Standing at the head, a cut to the head takes no time.
    project = _shift(example, [DutySegment(kind="cut_to_head")], repeats=3)
    project.scenarios[0].loading.shearer_position_m = 0.0
    with pytest.raises(ValueError, match="duty_cycle: the pattern takes no time"):
        assemble(project, project.scenarios[0], elements=8)


def test_the_pattern_is_unrolled_up_to_the_end_of_the_run(example: Project) -> None:
    cycle = DutyCycle(segments=_pattern(), repeats=5)
    spec = example.scenario("shift").loading
    table = duty.cuts(spec, cycle, FACE_M, 700.0, lambda t: t)
    # 280 s to the head from 20 s, back until the run's end at 700 s (of 580 s): no more.
    assert table[:, kernel.D_END].tolist() == [300.0, 580.0, 700.0]
    # A haulage speed too small to reach the face end within the run cuts until the end.
    creeping = DutyCycle(segments=[DutySegment(kind="cut_to_head", haulage_m_min=5e-324)], repeats=1)
    assert duty.cuts(spec, creeping, FACE_M, 700.0, lambda t: t)[:, kernel.D_END].tolist() == [700.0]
