"""Small studies on a short start-up of the example project (n = 20, 25 s)."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

import pytest

from afc_studio.project import Project
from afc_studio.project.study import Study

BASE = "start-pretension-190"


def short_project(example: Project, study: dict[str, Any]) -> Project:
    """The example with only a 25 s start-up at n = 20 and the given study."""
    project = example.model_copy(deep=True)
    project.scenarios = [project.scenario(BASE).model_copy(update={"duration_s": 25.0})]
    project.discretisation.elements = 20
    project.studies = [Study.model_validate({"name": "s", "scenario": BASE, **study})]
    return project


SWEEP = {
    "parameters": [{"path": "scenario.pretension_kN", "values": [150.0, 190.0, 230.0, 270.0]}],
    "figures": [{"name": "tail_tension_kN"}, {"name": "max_tension_kN"},
                {"name": "head_power", "figure": "motor_power_pct_rated", "drive": "head"}],
}


@pytest.fixture(scope="module")
def sweep(example: Project) -> Project:
    """Four pretensions; three figures. Not changed by the tests (module-wide)."""
    return short_project(example, SWEEP)


@pytest.fixture(scope="module")
def cluster() -> Iterator[Any]:
    """A two-worker Dask cluster on this machine (processes), and a client on it."""
    from dask.distributed import Client, LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address=None) as local, Client(local) as client:
        yield client


@pytest.fixture
def make_project(example: Project) -> Any:
    """make_project(study fields) -> the short project with that study, named "s"."""
    return lambda study: short_project(example, study)
