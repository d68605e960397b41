"""Result stores and sidecars under the input and output policies: checksums verified, other
files never read through a store, attributes checked before anything is allocated, a store
replaced only when the new one is complete, an output claimed by one process at a time, and a
full disk during ``--store`` a message with the summary still written."""

from __future__ import annotations

import contextlib
import json
import os
import resource
import signal
import subprocess
import sys
import time
import zipfile
from pathlib import Path

import h5py
import numpy as np
import pytest

from afc_studio.engine.simulation import Simulation
from afc_studio.engine.store import DamagedStoreError, StoreError, open_store
from afc_studio.qt import run_store
from afc_studio.qt.run_store import load_runs, save_series

ROOT = Path(__file__).resolve().parents[2]
SHORT = "jam-with-couplers"  # 140 s: what simulate runs
STEADY = "start-pretension-190"  # its first 10 s: the stores the tests damage


@pytest.fixture(scope="module")
def stored(example, tmp_path_factory) -> Path:
    """A complete store of a short run (10 s of a start)."""
    project = example.model_copy(deep=True)
    project.scenario(STEADY).duration_s = 10.0
    path = tmp_path_factory.mktemp("stores") / "run.afcrun.h5"
    Simulation(project, STEADY, store=path).run_to_end().close()
    return path


def _copy(source: Path, folder: Path, name: str = "run.afcrun.h5") -> Path:
    target = folder / name
    target.write_bytes(source.read_bytes())
    return target


def damage_chunk(path: Path, dataset: str, index: int = 0, size: int = 512) -> None:
    """Overwrite ``size`` bytes in the middle of chunk ``index`` of ``dataset`` (on disk)."""
    with h5py.File(path, "r") as handle:
        info = handle[dataset].id.get_chunk_info(index)
    offset = info.byte_offset + max(0, info.size // 2 - size // 2)
    with open(path, "r+b") as raw:
        raw.seek(offset)
        raw.write(bytes((b ^ 0xA5) for b in raw.read(min(size, info.size))))


def test_every_dataset_carries_a_checksum(stored: Path) -> None:
    with h5py.File(stored, "r") as handle:
        datasets = [handle["time"], *handle["signals"].values()]
        assert handle.attrs["version"] == 2
        assert datasets and all(d.fletcher32 for d in datasets)


def test_a_damaged_chunk_is_reported_naming_the_run_and_signal(stored: Path, tmp_path: Path) -> None:
    path = _copy(stored, tmp_path)
    damage_chunk(path, "signals/tension")
    result = open_store(path)  # the layout is intact: the damage is met on reading
    with pytest.raises(DamagedStoreError) as caught:
        result.element("tension", 1)
    assert str(caught.value) == (
        f"{path}: the run of {STEADY!r}, signal 'tension': a damaged chunk (its checksum does "
        "not match); the stored run is not used — run the scenario again")
    assert len(result["head_motor_power"]) == len(result)  # the other signals still read
    result.close()


def test_a_damaged_sidecar_is_reported_when_the_project_opens(stored: Path, tmp_path: Path) -> None:
    project = tmp_path / "p.afc"
    with contextlib.closing(open_store(stored)) as result:
        save_series(run_store.sidecar_path(project), {STEADY: result})
    sidecar = run_store.sidecar_path(project)
    damage_chunk(sidecar, "r0/signals/velocity")
    runs = load_runs(project)
    with pytest.raises(DamagedStoreError, match=r"\(r0\): the run of 'start-pretension-190', signal "
                                                r"'velocity': a damaged chunk"):
        runs[STEADY]["velocity"]
    runs[STEADY].close()


def test_an_external_link_in_a_sidecar_is_refused(stored: Path, tmp_path: Path) -> None:
    elsewhere = tmp_path / "elsewhere"
    elsewhere.mkdir()
    _copy(stored, elsewhere, "other.h5")
    project = tmp_path / "p.afc"
    with h5py.File(run_store.sidecar_path(project), "w") as out:
        out.attrs["format"], out.attrs["runs"] = run_store.SIDECAR_FORMAT, json.dumps([SHORT])
        out["r0"] = h5py.ExternalLink(str(elsewhere / "other.h5"), "/")
    with pytest.raises(ValueError, match=r"p.runs.h5: not a runs file of AFC Studio \(the run of "
                                         r"'jam-with-couplers' is missing or a link\)"):
        load_runs(project)


def test_an_external_link_inside_a_run_is_refused(stored: Path, tmp_path: Path) -> None:
    path = _copy(stored, tmp_path)
    with h5py.File(path, "r+") as handle:
        del handle["signals/tension"]
        handle["signals/tension"] = h5py.ExternalLink("/etc/passwd", "/")
    with pytest.raises(StoreError, match=r"/signals/tension is an external link to another file"):
        open_store(path)


def test_external_raw_storage_is_refused(stored: Path, tmp_path: Path) -> None:
    """A dataset whose bytes live in another file would turn any readable file into a signal."""
    path = _copy(stored, tmp_path)
    secret = tmp_path / "secret.bin"
    secret.write_bytes(b"secret bytes of another file".ljust(8 * 2000, b"!"))
    with h5py.File(path, "r+") as handle:
        samples = int(handle.attrs["samples"])
        del handle["signals/chain_speed"]
        handle["signals"].create_dataset("chain_speed", shape=(samples,), dtype="f8",
                                         external=[(str(secret), 0, h5py.h5f.UNLIMITED)])
    with pytest.raises(StoreError, match=r"signal 'chain_speed': its data is stored in an external file"):
        open_store(path)


def test_a_virtual_dataset_is_refused(stored: Path, tmp_path: Path) -> None:
    path = _copy(stored, tmp_path)
    other = _copy(stored, tmp_path, "other.h5")
    with h5py.File(path, "r+") as handle:
        samples = int(handle.attrs["samples"])
        layout = h5py.VirtualLayout(shape=(samples,), dtype="f8")
        layout[:] = h5py.VirtualSource(str(other), "signals/chain_speed", shape=(samples,))
        del handle["signals/chain_speed"]
        handle["signals"].create_virtual_dataset("chain_speed", layout)
    with pytest.raises(StoreError, match=r"signal 'chain_speed': a virtual dataset"):
        open_store(path)


@pytest.mark.parametrize(("value", "message"), [
    (10**12, "shape (1001,) does not hold the store's samples = 1000000000000"),
    (-1, "samples = -1: not a count of samples"),
    ("many", "samples = 'many': not a count of samples"),
])
def test_a_samples_attribute_that_disagrees_is_refused_at_once(stored: Path, tmp_path: Path,
                                                               value: object, message: str) -> None:
    path = _copy(stored, tmp_path)
    with h5py.File(path, "r+") as handle:
        handle.attrs["samples"] = value
    started = time.perf_counter()
    with pytest.raises(StoreError) as caught:
        open_store(path)
    assert message in str(caught.value)
    assert time.perf_counter() - started < 5.0


def test_a_dataset_missing_its_chunks_is_refused(stored: Path, tmp_path: Path) -> None:
    path = _copy(stored, tmp_path)
    with h5py.File(path, "r+") as handle:
        samples = int(handle.attrs["samples"])
        del handle["signals/chain_speed"]
        handle["signals"].create_dataset("chain_speed", shape=(samples,), dtype="f8", chunks=(64,),
                                         fletcher32=True)  # never written: no chunk allocated
    with pytest.raises(DamagedStoreError, match=r"signal 'chain_speed': 0 of its 16 chunks are in the file"):
        open_store(path)


def test_a_fifo_is_never_opened_as_a_store(tmp_path: Path) -> None:
    path = tmp_path / "pipe.h5"
    os.mkfifo(path)
    with pytest.raises(StoreError, match=r"pipe.h5: cannot read the file: it is a FIFO, not a result store"):
        open_store(path)
    project = tmp_path / "pipe.afc"
    os.mkfifo(run_store.sidecar_path(project))
    with pytest.raises(ValueError, match=r"it is a FIFO, not a runs file"):
        load_runs(project)


def _npz_member(archive: zipfile.ZipFile, name: str, shape: tuple[int, ...], data: bytes) -> None:
    header = {"descr": "<f8", "fortran_order": False, "shape": shape}
    text = repr(header).encode("latin1")
    text += b" " * (63 - (len(text) + 10) % 64) + b"\n"
    archive.writestr(name + ".npy", b"\x93NUMPY\x01\x00" + len(text).to_bytes(2, "little") + text + data)


def test_an_old_sidecar_claiming_a_huge_array_is_refused_before_unpacking(tmp_path: Path) -> None:
    """An array whose header says 12 GB in a member of a few bytes is never allocated."""
    project = tmp_path / "p.afc"
    with zipfile.ZipFile(run_store.old_sidecar_path(project), "w", zipfile.ZIP_DEFLATED) as archive:
        _npz_member(archive, "r0_time", (1_500_000_000,), np.zeros(16).tobytes())
    with pytest.raises(ValueError, match=r"r0_time.npy: its header says 12000000000 bytes, the "
                                         r"archive holds 128"):
        load_runs(project)


def test_an_old_sidecar_larger_than_memory_allows_is_refused(tmp_path: Path, monkeypatch) -> None:
    monkeypatch.setattr(run_store, "MAX_OLD_SIDECAR_BYTES", 1000)
    project = tmp_path / "p.afc"
    with zipfile.ZipFile(run_store.old_sidecar_path(project), "w", zipfile.ZIP_DEFLATED) as archive:
        _npz_member(archive, "r0_time", (200,), np.zeros(200).tobytes())
    with pytest.raises(ValueError, match=r"its arrays would take more than"):
        load_runs(project)


# -- the output policy for stores ---------------------------------------------------------

def _limited(limit: int):
    def apply() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return apply


def _simulate(args: list[str], **kwargs) -> subprocess.Popen[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.Popen([sys.executable, "-m", "afc_studio", "simulate", *args], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kwargs)


def test_a_full_disk_during_store_keeps_the_earlier_store_and_writes_the_summary(
        example_path: Path, stored: Path, tmp_path: Path) -> None:
    """The store fails part way (files beyond 1 MB cannot be written, as on a full disk): the
    run stops with a message (exit 1), the earlier store is as it was, the summary is written
    from what was computed, and no temporary file is left."""
    store = _copy(stored, tmp_path, "S.h5")
    before = store.read_bytes()
    child = _simulate([str(example_path), "--scenario", SHORT, "--store", str(store), "--summary",
                       str(tmp_path / "s.json"), "--quiet"], preexec_fn=_limited(1_000_000))
    _out, err = child.communicate(timeout=600)
    assert child.returncode == 1, err
    assert f"--store {store}: the result store could not be written (File too large)" in err
    assert "Traceback" not in err
    assert store.read_bytes() == before
    summary = json.loads((tmp_path / "s.json").read_text(encoding="utf-8"))
    assert summary["status"] == "failed" and "could not be written" in summary["failure"]
    assert summary["steady"]["chain_speed_m_s"] > 1.0
    assert sorted(p.name for p in tmp_path.iterdir()) == ["S.h5", "s.json"]


def test_a_second_simulate_on_the_same_store_is_refused(example_path: Path, tmp_path: Path,
                                                        capsys) -> None:
    from afc_studio.cli import main

    store = tmp_path / "S.h5"
    first = _simulate([str(example_path), "--scenario", SHORT, "--store", str(store), "--quiet"])
    deadline = time.monotonic() + 120
    while not (tmp_path / ".S.h5.afc-lock").exists():  # the first has claimed its output
        assert time.monotonic() < deadline and first.poll() is None
        time.sleep(0.05)
    assert main(["simulate", str(example_path), "--scenario", SHORT, "--store", str(store),
                 "--quiet"]) == 2
    err = capsys.readouterr().err
    assert (f"--store {store}: is being written by another AFC Studio process (process "
            f"{first.pid}); wait for it to end or choose another file") in err
    assert first.wait(600) == 0
    result = open_store(store)
    assert result.meta["status"] == "finished" and len(result) == 14_001
    result.close()
    assert not (tmp_path / ".S.h5.afc-lock").exists()


def test_an_output_that_is_the_project_s_sidecar_is_refused(example_path: Path, tmp_path: Path,
                                                           capsys) -> None:
    """A project's kept runs are an input: no output of a command on it may replace them."""
    from afc_studio.cli import main
    from afc_studio.cli.common import with_sidecars

    project = tmp_path / "p.afc"
    project.write_bytes(example_path.read_bytes())
    assert with_sidecars((project,))[1:] == [run_store.sidecar_path(project),
                                             run_store.old_sidecar_path(project)]
    sidecar = run_store.sidecar_path(project)
    sidecar.write_bytes(b"the runs")
    assert main(["simulate", str(project), "--summary", str(sidecar), "--quiet"]) == 2
    assert f"--summary {sidecar}: is the input file {sidecar}" in capsys.readouterr().err
    assert sidecar.read_bytes() == b"the runs"


def test_a_sidecar_that_links_out_of_the_project_folder_is_refused(stored: Path, tmp_path: Path) -> None:
    project, elsewhere = tmp_path / "project", tmp_path / "elsewhere"
    project.mkdir()
    elsewhere.mkdir()
    with contextlib.closing(open_store(stored)) as result:
        save_series(elsewhere / "x.runs.h5", {STEADY: result})
    run_store.sidecar_path(project / "p.afc").symlink_to(elsewhere / "x.runs.h5")
    with pytest.raises(ValueError, match=r"runs file = 'p.runs.h5': leads out of the project's folder"):
        load_runs(project / "p.afc")
