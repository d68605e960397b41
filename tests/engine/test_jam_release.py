"""A jam holds its volume while the force on it stays within the obstacle's stopping force and
releases it above (docs/model.md, "Scenarios"): the obstacle acts as a friction whose limit
is the stopping force."""

from __future__ import annotations

import numpy as np
import pytest

from afc_studio.engine.simulation import Simulation
from afc_studio.project.model import Project

JAM = "jam-with-couplers"
JAM_AT_S, AFTER_S = 40.0, 12.0


def _jammed(example: Project, stopping_force_kN: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Time (s), the jammed volume's velocity (m/s) and the force on it (kN: the spring behind
    pulling it on, less the spring ahead, plus gravity) from the jam on, with the obstacle's
    ``stopping_force_kN``."""
    scenario = example.scenario(JAM)
    jam = scenario.jam.model_copy(update={"time_s": JAM_AT_S, "stopping_force_kN": stopping_force_kN})
    project = example.model_copy(update={"scenarios": [scenario.model_copy(
        update={"jam": jam, "duration_s": JAM_AT_S + AFTER_S})]})
    sim = Simulation(project, JAM)
    e = sim.model.jam_element
    result = sim.run_to_end().between(JAM_AT_S, JAM_AT_S + AFTER_S)
    tension = result["tension"]
    force = tension[:, e - 1] - tension[:, e] + sim.model.f_gravity[e] / 1e3
    return result.time, result.element("velocity", e + 1), force


@pytest.fixture(scope="module")
def held(example: Project) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    return _jammed(example, 5000.0)


def test_a_jam_holds_its_volume_while_the_force_stays_below_the_stopping_force(held) -> None:
    _, velocity, force = held
    caught = np.flatnonzero(velocity == 0.0)
    assert caught.size, "the obstacle stopped the volume"
    assert np.all(velocity[caught[0]:] == 0.0), "and holds it to the end"
    assert force[caught[0]:].max() < 5000.0
    assert force[-1] > 1000.0, "kN: the drives push the stalled chain hard against it"


def test_a_jam_releases_its_volume_when_the_force_exceeds_the_stopping_force(held, example: Project) -> None:
    # Half the force the held obstacle meets: the volume stops first, then breaks through.
    limit = 0.5 * float(held[2].max())
    _, velocity, force = _jammed(example, limit)
    rest = np.flatnonzero(velocity == 0.0)
    assert rest.size, "the obstacle stopped the volume"
    moving = np.flatnonzero(velocity[rest[0]:] > 1e-3) + rest[0]
    assert moving.size, "released: it moves again after it stood"
    # Released only above the stopping force: at rest the force on it stays within it (2 %:
    # a sample is taken once per output interval, the hold is decided every step).
    assert force[rest].max() <= 1.02 * limit
    first = moving[0]
    assert force[first - 1] > 0.98 * limit, "it broke loose at the stopping force"
