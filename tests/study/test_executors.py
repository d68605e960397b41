"""The same study serially, on a local process pool and on a Dask cluster; lost workers."""

from __future__ import annotations

import os
import signal
import time
from typing import Any

import pyarrow as pa
import pytest

from afc_studio.project import Project
from afc_studio.study import DaskExecutor, PoolExecutor, SerialExecutor, StudyRun
from afc_studio.study.results import table


def _table(project: Project, executor: Any, **options: Any) -> pa.Table:
    run = StudyRun(project, "s", executor=executor, cache_dir=None, **options)
    for _ in run.run():
        pass
    return table(run.study, run.ordered_results()).drop_columns(["wall_time_s"])


@pytest.fixture(scope="module")
def serial(sweep: Project) -> pa.Table:
    """The sweep run in this process: the reference table."""
    return _table(sweep, SerialExecutor())


def test_serial_pool_and_dask_give_identical_tables(sweep: Project, cluster: Any, serial: pa.Table) -> None:
    assert serial.column("status").to_pylist() == ["ok"] * 4
    tail = serial.column("tail_tension_kN").to_pylist()
    assert tail == sorted(tail) and tail[-1] > tail[0] + 50  # more pretension, tauter tail
    with PoolExecutor(2) as pool:
        assert _table(sweep, pool, batch_size=1).equals(serial)
    assert _table(sweep, DaskExecutor(client=cluster), batch_size=1).equals(serial)


def test_a_killed_pool_worker_breaks_the_pool_and_its_cases_are_rerun(make_project: Any) -> None:
    # Eight cases, one per task: most are still to run when the first one arrives.
    project = make_project({"figures": [{"name": "tail_tension_kN"}], "parameters": [
        {"path": "scenario.pretension_kN", "start": 160.0, "stop": 230.0, "step": 10.0}]})
    serial = _table(project, SerialExecutor())
    with PoolExecutor(2) as pool:
        run = StudyRun(project, "s", executor=pool, batch_size=1, cache_dir=None)
        for k, _ in enumerate(run.run()):
            if k == 0:
                os.kill(pool.worker_pids()[0], signal.SIGKILL)
        assert pool.restarts >= 1
    got = table(run.study, run.ordered_results()).drop_columns(["wall_time_s"]).sort_by("case")
    assert got.equals(serial)


def test_dask_reruns_the_cases_of_a_killed_worker(sweep: Project, cluster: Any, serial: pa.Table) -> None:
    pids = cluster.run(os.getpid)
    run = StudyRun(sweep, "s", executor=DaskExecutor(client=cluster), batch_size=1, cache_dir=None)
    for k, _ in enumerate(run.run()):
        if k == 0:
            os.kill(next(iter(pids.values())), signal.SIGKILL)
    got = table(run.study, run.ordered_results()).drop_columns(["wall_time_s"]).sort_by("case")
    assert got.equals(serial)
    assert _restarted(cluster, set(pids.values()))  # the nanny restarted the killed one


def _restarted(client: Any, before: set[int], timeout_s: float = 30.0) -> bool:
    """Whether two workers are up again with a process that was not there ``before``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        try:
            now = set(client.run(os.getpid).values())
        except OSError:  # the scheduler still lists the killed worker
            now = set()
        if len(now) == 2 and now != before:
            return True
        time.sleep(0.2)
    return False
