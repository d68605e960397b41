"""The runs' stores and the project's sidecar: save, read back lazily, older sidecars, freeing."""

from __future__ import annotations

import json

import numpy as np

from afc_studio.engine.simulation import Simulation, simulate
from afc_studio.engine.store import StoredResult
from afc_studio.qt.run_store import (
    discard,
    load_runs,
    new_store_path,
    old_sidecar_path,
    save_series,
    sidecar_path,
)


def same(a, b) -> None:
    np.testing.assert_array_equal(a.time, b.time)
    assert list(a.signals) == list(b.signals)
    for name in a.signals:
        np.testing.assert_array_equal(a[name], b[name])
    assert a.units == b.units and a.meta["scenario"] == b.meta["scenario"]


def test_the_sidecar_keeps_stored_and_in_memory_runs_and_reads_them_lazily(short_project, tmp_path):
    stored = Simulation(short_project, "start-pretension-190", store=new_store_path()).run_to_end()
    memory = simulate(short_project, "jam-with-couplers")
    window = stored.between(2.0, 3.0)  # a cancelled run's shown samples: a window of its store
    project = tmp_path / "kept.afc"
    save_series(sidecar_path(project), {"a": stored, "b": memory, "c": window})
    runs = load_runs(project)
    assert list(runs) == ["a", "b", "c"]
    assert all(isinstance(r, StoredResult) for r in runs.values())
    same(runs["a"], stored)
    same(runs["b"], memory)
    same(runs["c"], window)
    assert runs["a"].meta["status"] == "finished"
    for result in runs.values():
        discard(result)  # closed, and not deleted: the sidecar is the project's
    assert sidecar_path(project).is_file()
    discard(stored)  # the session's own store goes
    assert not stored.path.exists()


def test_an_older_numpy_sidecar_is_still_read(short_project, tmp_path):
    result = simulate(short_project, "start-pretension-190")
    project = tmp_path / "old.afc"
    index = [{"scenario": "start", "signals": list(result.signals), "units": result.units,
              "descriptions": result.descriptions, "meta": {"scenario": "start-pretension-190"}}]
    arrays = {"r0_time": result.time, "index": np.array(json.dumps(index))}
    arrays.update({f"r0_s{s}": values for s, values in enumerate(result.signals.values())})
    with open(old_sidecar_path(project), "wb") as out:
        np.savez_compressed(out, **arrays)
    runs = load_runs(project)
    same(runs["start"], result)


def test_no_sidecar_no_runs(tmp_path):
    assert load_runs(tmp_path / "none.afc") == {}


def test_a_new_session_removes_the_stores_of_ended_sessions_only(isolated_user_data, tmp_path):
    import os
    import subprocess
    import sys
    import time

    from afc_studio.qt import run_store

    base = isolated_user_data / run_store.RUNS_FOLDER
    ended = base / "session-999999-dead"  # a crashed session: its lock file is free
    ended.mkdir(parents=True)
    (base / f"session-999999-dead{run_store.LOCK_SUFFIX}").write_bytes(b"")
    (ended / f"{'a' * 32}.afcrun.h5").write_bytes(b"run")
    old_flat, new_flat = base / f"{'b' * 32}.afcrun.h5", base / f"{'c' * 32}.afcrun.h5"
    sidecar = base / "kept.runs.h5"  # a project saved in this folder: its sidecar stays
    for path in (old_flat, new_flat, sidecar):
        path.write_bytes(b"run")
    week = time.time() - run_store.FLAT_STORE_AGE_S - 60
    os.utime(old_flat, (week, week))
    os.utime(sidecar, (week, week))
    # A live session of another process holds its folder's lock.
    live = base / "session-1-live"
    live.mkdir()
    (live / "run.afcrun.h5").write_bytes(b"run")
    holder = subprocess.Popen(
        [sys.executable, "-c", "import fcntl, sys; f = open(sys.argv[1], 'wb'); "
         "fcntl.flock(f, fcntl.LOCK_EX); print('locked', flush=True); sys.stdin.read()",
         str(base / f"session-1-live{run_store.LOCK_SUFFIX}")],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        mine = run_store.new_store_path().parent
        assert mine.parent == base and mine.name.startswith(f"session-{os.getpid()}-")
        assert not ended.exists() and not old_flat.exists()
        assert not (base / f"session-999999-dead{run_store.LOCK_SUFFIX}").exists()
        assert list(mine.iterdir()) == []  # the session's folder holds its stores only
        assert new_flat.exists() and sidecar.exists() and (live / "run.afcrun.h5").exists()
        # Another session starting now sees ours locked, and leaves it.
        assert run_store.remove_stale_stores(base) == [] and mine.is_dir()
    finally:
        holder.communicate("")
    assert run_store.remove_stale_stores(base) == [live]  # its process has ended


def test_a_discarded_run_deletes_its_store_in_the_session_folder(short_project):
    stored = Simulation(short_project, "start-pretension-190", store=new_store_path()).run_to_end()
    assert stored.path.is_file() and stored.path.parent.name.startswith("session-")
    discard(stored)
    assert not stored.path.exists()
