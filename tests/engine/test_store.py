"""The streamed result store: what a stored run reads back, lazily, and a killed run's store."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from afc_studio.engine.simulation import Simulation
from afc_studio.engine.store import IncompleteStoreError, StoredResult, StoreError, open_store, store_info

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def stored(example, tmp_path_factory):
    """(in-memory result, stored result) of the same run of jam-with-couplers."""
    path = tmp_path_factory.mktemp("store") / "jam.afcrun.h5"
    memory = Simulation(example, "jam-with-couplers").run_to_end()
    result = Simulation(example, "jam-with-couplers", store=path).run_to_end()
    assert isinstance(result, StoredResult)
    yield memory, result
    result.close()


def test_a_stored_run_reads_back_what_was_computed(stored):
    memory, result = stored
    assert len(result) == len(memory) > 0
    np.testing.assert_array_equal(result.time, memory.time)
    assert list(result.signals) == list(memory.signals)
    for name, data in memory.signals.items():
        np.testing.assert_array_equal(result[name], data)
    assert result.units == memory.units and result.descriptions == memory.descriptions
    assert result.meta["status"] == "finished" and result.meta["scenario"] == "jam-with-couplers"
    assert result.meta["event_times_s"] == memory.meta["event_times_s"]
    assert result.elements == memory.elements and result.duration == memory.duration


def test_a_streamed_run_s_chunks_are_bounded_and_end_on_the_store_s_chunks(example, tmp_path):
    """Memory flat in simulated time: every chunk in the writer's queue holds at most
    STORED_CHUNK_VALUES values, and each (but the first and the last) ends where a chunk of
    the store does, so it is written as it comes; the store still holds every sample."""
    from afc_studio.engine.simulation import STORED_CHUNK_VALUES
    from afc_studio.engine.store import row_width

    long = example.model_copy(deep=True)
    long.scenario("shearer-cutting").duration_s = 300.0
    sim = Simulation(long, "shearer-cutting", store=tmp_path / "long.afcrun.h5")
    chunks = [(len(c), row_width(c)) for c in sim.run()]
    result = sim.result()
    assert len(chunks) > 3
    done = 0
    for rows, (width, chunk_rows) in chunks[:-1]:
        done += rows
        assert rows * width <= STORED_CHUNK_VALUES
        assert done % chunk_rows == 0 or done < chunk_rows  # the first may be short (progress)
    assert len(result) == sum(rows for rows, _w in chunks)
    assert np.all(np.diff(result.time) > 0)
    result.close()


def test_a_window_a_volume_and_a_signal_are_read_alone(stored):
    memory, result = stored
    view = result.between(99.0, 101.0)
    expected = memory.between(99.0, 101.0)
    assert 0 < len(view) == len(expected) < len(result) / 50
    np.testing.assert_array_equal(view.time, expected.time)
    np.testing.assert_array_equal(view["tension"], expected["tension"])
    assert view["tension"].shape == (len(expected), memory.elements)
    np.testing.assert_array_equal(view.element("tension", 7), expected.element("tension", 7))
    np.testing.assert_array_equal(result.element("velocity", 3), memory.element("velocity", 3))
    with pytest.raises(IndexError):
        result.element("tension", memory.elements + 1)
    with pytest.raises(KeyError, match="no signal"):
        result["nothing"]
    pieces = list(result.blocks(["chain_speed"], values=5000))
    assert len(pieces) > 1 and all(list(p.signals) == ["chain_speed"] for p in pieces)
    np.testing.assert_array_equal(np.concatenate([p["chain_speed"] for p in pieces]), memory["chain_speed"])


def test_the_csv_of_a_stored_run_is_the_same_file(stored, tmp_path):
    memory, result = stored
    stored_columns = list(result.columns())
    assert [n for n, _ in stored_columns] == [n for n, _ in memory.columns()]
    for (_name, a), (_same, b) in zip(stored_columns, memory.columns(), strict=True):
        np.testing.assert_array_equal(a, b)
    memory.to_csv(tmp_path / "memory.csv")
    result.to_csv(tmp_path / "stored.csv")
    assert (tmp_path / "memory.csv").read_bytes() == (tmp_path / "stored.csv").read_bytes()


def test_a_cancelled_run_leaves_a_complete_store_saying_so(example, tmp_path):
    path = tmp_path / "cancelled.h5"
    sim = Simulation(example, "shearer-cutting", store=path)
    for _chunk in sim.run():
        sim.cancel()
    result = sim.result()
    assert result.meta["status"] == "cancelled" and len(result) > 0
    assert store_info(path)["complete"] is True


def test_a_file_that_is_no_store_is_refused(tmp_path):
    path = tmp_path / "other.h5"
    path.write_bytes(b"not hdf5")
    with pytest.raises(StoreError, match=r"other\.h5"):
        open_store(path)


KILLED_RUN = """
import sys
from afc_studio.engine.simulation import Simulation
from afc_studio.paths import example_project
from afc_studio.project import load_project
sim = Simulation(load_project(example_project()), "shearer-cutting", 200, store=sys.argv[1])
for chunk in sim.run():
    print(sim.simulated_time, flush=True)
"""


def test_a_killed_run_leaves_the_earlier_store_and_an_incomplete_temporary(example, tmp_path):
    """A store is written under a temporary name and renamed when complete: a killed run
    leaves the earlier store of that name as it was, and its own temporary file (which the
    next write of that name removes) is reported incomplete, never read as a run."""
    path = tmp_path / "killed.afcrun.h5"
    earlier = example.model_copy(deep=True)
    earlier.scenario("start-pretension-190").duration_s = 2.0
    Simulation(earlier, "start-pretension-190", store=path).run_to_end().close()
    before = path.read_bytes()
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    child = subprocess.Popen([sys.executable, "-c", KILLED_RUN, str(path)], stdout=subprocess.PIPE,
                             env=env, text=True)
    try:
        deadline = time.monotonic() + 120
        assert child.stdout is not None
        while time.monotonic() < deadline:  # killed once rows have reached the file
            line = child.stdout.readline()
            assert line, "the run ended before it could be killed"
            temporaries = list(tmp_path.glob(".killed.afcrun.h5.afc-*.tmp"))
            if float(line) > 60.0 and temporaries and written(temporaries[0]):
                break
        child.send_signal(signal.SIGKILL)
    finally:
        child.wait(30)
    assert path.read_bytes() == before
    assert open_store(path).meta["scenario"] == "start-pretension-190"
    (temporary,) = tmp_path.glob(".killed.afcrun.h5.afc-*.tmp")
    info = store_info(temporary)
    assert info["complete"] is False and info["samples"] > 0
    assert info["meta"]["scenario"] == "shearer-cutting"
    with pytest.raises(IncompleteStoreError, match=r"incomplete result store") as caught:
        open_store(temporary)
    assert str(temporary) in str(caught.value) and "killed" in str(caught.value)


def written(path: Path) -> bool:
    """Whether the store being written at ``path`` holds samples (read without its lock)."""
    try:
        return store_info(path, locking=False)["samples"] > 0
    except StoreError:  # between two writes
        return False


def test_simulate_store_writes_the_same_summary_and_series(example_path, tmp_path, capsys):
    from afc_studio.cli import main

    def simulate(name: str, *extra: str) -> dict:
        outputs = ["--summary", str(tmp_path / f"{name}.json"), "--timeseries", str(tmp_path / f"{name}.csv")]
        code = main(["simulate", str(example_path), "--scenario", "jam-with-couplers", "--quiet",
                     *outputs, *extra])
        assert code == 0
        return json.loads((tmp_path / f"{name}.json").read_text(encoding="utf-8"))

    memory = simulate("memory")
    stored = simulate("stored", "--store", str(tmp_path / "run.h5"))
    for document in (memory, stored):
        document.pop("solve_wall_time_s"), document.pop("message")
    assert stored["drive"].pop("types") == memory["drive"].pop("types") == ["dol", "dol"]
    assert flat(stored) == pytest.approx(flat(memory), rel=1e-9)
    assert (tmp_path / "memory.csv").read_bytes() == (tmp_path / "stored.csv").read_bytes()
    result = open_store(tmp_path / "run.h5")
    assert result.meta["status"] == "finished" and len(result) == 14_001
    result.close()


def test_simulate_refuses_a_store_that_is_its_input(example_path, capsys):
    from afc_studio.cli import main

    assert main(["simulate", str(example_path), "--store", str(example_path), "--quiet"]) == 2
    assert "--store" in capsys.readouterr().err


def flat(document: dict, prefix: str = "") -> dict:
    """Every number of a JSON document by its path."""
    out = {}
    for key, value in document.items():
        if isinstance(value, dict):
            out.update(flat(value, f"{prefix}{key}."))
        elif isinstance(value, list):
            out.update({f"{prefix}{key}[{i}]": v for i, v in enumerate(value)})
        elif not isinstance(value, str):
            out[f"{prefix}{key}"] = value
    return out
