"""The same study serially, on a local process pool and on a Dask cluster; lost workers."""

from __future__ import annotations

import os
import signal
from typing import Any

import psutil
import pyarrow as pa
import pytest

from afc_studio.project import Project
from afc_studio.study import DaskExecutor, PoolExecutor, SerialExecutor, StudyRun
from afc_studio.study.results import table


def _table(project: Project, executor: Any, **options: Any) -> pa.Table:
    run = StudyRun(project, "s", executor=executor, **options)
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


def _pool_workers() -> list[psutil.Process]:
    return [p for p in psutil.Process().children(recursive=True)
            if "spawn_main" in " ".join(p.cmdline())]


def test_a_killed_pool_worker_breaks_the_pool_and_its_cases_are_rerun(
    sweep: Project, serial: pa.Table
) -> None:
    with PoolExecutor(2) as pool:
        run = StudyRun(sweep, "s", executor=pool, batch_size=1)
        for k, _ in enumerate(run.run()):
            if k == 0:
                for worker in _pool_workers():
                    worker.send_signal(signal.SIGKILL)
        assert pool.restarts >= 1
    got = table(run.study, run.ordered_results()).drop_columns(["wall_time_s"]).sort_by("case")
    assert got.equals(serial)


def test_dask_reruns_the_cases_of_a_killed_worker(sweep: Project, cluster: Any, serial: pa.Table) -> None:
    pids = cluster.run(os.getpid)
    run = StudyRun(sweep, "s", executor=DaskExecutor(client=cluster), batch_size=1)
    for k, _ in enumerate(run.run()):
        if k == 0:
            os.kill(next(iter(pids.values())), signal.SIGKILL)
    got = table(run.study, run.ordered_results()).drop_columns(["wall_time_s"]).sort_by("case")
    assert got.equals(serial)
    cluster.wait_for_workers(2, timeout=30)  # the nanny restarted the killed one
    assert set(cluster.run(os.getpid).values()) != set(pids.values())
