"""A face with a tail tensioner: its cylinder pressure, measured beside the drives, tells the
friction from the bulk, which the drives' power alone does not fully (docs/monitor.md)."""

from __future__ import annotations

import pytest

from afc_studio.engine.result import SimulationResult
from afc_studio.monitor import experiment as ex
from afc_studio.monitor.estimator import EstimatorSettings
from afc_studio.paths import example_project
from afc_studio.project import Project, load_project

HIDDEN = ex.HiddenTruth(jam_time_s=None, duration_s=100.0)  # friction +20 %, two feed surges


@pytest.fixture(scope="module")
def face() -> tuple[Project, SimulationResult]:
    """The tensioning example held by its pressure tensioner, fed as the example's
    start-empty-then-load (a moving load: the bulk is estimated too), at n = 20: its truth."""
    tensioning = load_project(example_project().with_name("sgz1000-2000-tensioning.afc"))
    loading = load_project(example_project()).scenario("start-empty-then-load").loading
    operating = tensioning.scenario("start-pressure").model_copy(update={"loading": loading})
    project = tensioning.model_copy(update={"scenarios": [operating]})
    return project, ex.run_truth(project, operating, HIDDEN, 20)


def test_the_cylinder_pressure_tells_the_friction_from_the_bulk(face) -> None:
    project, truth = face
    signals = ex.measured_signals(truth, ("head", "tail"))
    assert "tail_cylinder_pressure" in signals
    estimates = ex.estimate_run(project, project.scenarios[0], ex.noisy_frames(truth, signals), 20,
                                EstimatorSettings())
    compared = ex.compare(truth, estimates, HIDDEN)
    assert not compared.false_jam
    assert max(compared.rms.values()) < 0.03  # the tension at the four places, over the run
    # The last 30 s' friction factor against the truth's 1.2 (the drives alone: 1.22).
    last = [e.factors["friction"] for e in estimates if e.times_s[0] > HIDDEN.duration_s - 30.0]
    assert sum(last) / len(last) == pytest.approx(HIDDEN.friction, rel=0.01)
