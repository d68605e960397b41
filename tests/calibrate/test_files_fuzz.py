"""Property: every generated measured file is read (finite, time rising) or refused naming the
file, and every damaged store or sidecar is refused naming the file or reads back exactly the
undamaged values; never a traceback, a hang, a quoted line of another file or a read outside
the case's folder (issue 26). The cases and the contract are in fuzz_files.py (also the long
``make fuzz`` run); the counts here follow the hypothesis profile (``ci``: 300 measured files,
100 damaged stores). Below: the cases the fuzzing found, kept as regression tests."""

from __future__ import annotations

import io
import json
import random
import zipfile
from collections import Counter
from pathlib import Path

import h5py
import numpy as np
import pytest
from fuzz_files import KEPT, check_measured, check_store, make_base, measured_case, store_case
from hypothesis import settings

from afc_studio.calibrate.parameters import CalibrationInputError
from afc_studio.calibrate.targets import read_series_file
from afc_studio.engine.store import StoreError, open_store
from afc_studio.project import Project, ProjectError, project_from_dict
from afc_studio.project.calibration import SeriesTarget
from afc_studio.qt.run_store import load_runs, old_sidecar_path


@pytest.fixture(scope="module")
def base(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return make_base(tmp_path_factory.mktemp("base"))


def _breaches(outcomes: list[tuple[str, str]]) -> dict[str, str]:
    return {outcome: detail for outcome, detail in outcomes if outcome not in KEPT}


def test_generated_measured_files_keep_the_contract(tmp_path: Path) -> None:
    rng = random.Random(2026)
    outcomes = [check_measured(measured_case(rng), tmp_path / f"m{k}")
                for k in range(3 * settings().max_examples)]
    counts = Counter(outcome for outcome, _ in outcomes)
    assert not _breaches(outcomes), counts
    assert counts["ok"] > 0 and counts["refused"] > 0  # both sides of the contract were met


def test_damaged_stores_and_sidecars_keep_the_contract(base: Path, tmp_path: Path) -> None:
    rng = random.Random(26)
    outcomes = [check_store(store_case(rng), base, tmp_path / f"s{k}")
                for k in range(settings().max_examples)]
    counts = Counter(outcome for outcome, _ in outcomes)
    assert not _breaches(outcomes), counts
    assert counts["refused"] > 0


# -- what the fuzzing found --------------------------------------------------------------

_LOGGER = {"kind": "series", "name": "logger", "scenario": "s", "file": "m.csv\x00x", "time_column": "t",
           "columns": [{"column": "p", "signal": "tension", "element": 1, "unit": "kN",
                        "tolerance": 1.0}]}


def test_a_control_character_in_a_measured_file_name_is_refused(example: Project, tmp_path: Path) -> None:
    """Refused where the project is read (the calibration's texts hold no control characters,
    issue 26), naming the field and its value; and by the reader too, for a target that was
    never validated (built in code)."""
    data = example.model_dump(mode="json")
    data["calibrations"][0]["targets"].append(_LOGGER)
    with pytest.raises(ProjectError) as caught:
        project_from_dict(data, "p.afc")
    field = f"calibrations[0].targets[{len(data['calibrations'][0]['targets']) - 1}].series.file"
    assert caught.value.field == field, caught.value.field
    assert f'{field} = "m.csv\\u0000x": holds the control character \'\\x00\'' in str(caught.value)
    target = SeriesTarget.model_construct(**_LOGGER)
    with pytest.raises(CalibrationInputError, match=r"logger: file = 'm.csv\\x00x': a file name "
                                                   r"holds no control characters"):
        read_series_file(target, tmp_path)


def _copy(base: Path, folder: Path) -> Path:
    path = folder / "run.afcrun.h5"
    path.write_bytes(base.read_bytes())
    return path


def test_samples_zero_over_stored_series_is_refused(base: Path, tmp_path: Path) -> None:
    """Read as an empty run, every value would have been lost without a word."""
    path = _copy(base, tmp_path)
    with h5py.File(path, "r+") as handle:
        handle.attrs["samples"] = 0
    with pytest.raises(StoreError, match=r"run.afcrun.h5: samples = 0 but the store holds series"):
        open_store(path)


def test_a_group_where_a_signal_belongs_is_refused(base: Path, tmp_path: Path) -> None:
    path = _copy(base, tmp_path)
    with h5py.File(path, "r+") as handle:
        del handle["time"]
        handle["time"] = handle["signals"]  # a second hard link: the group stands for a dataset
    with pytest.raises(StoreError, match=r"run.afcrun.h5: signal 'time': not a dataset"):
        open_store(path)


def test_a_damaged_object_header_is_refused_not_a_traceback(base: Path, tmp_path: Path) -> None:
    path = _copy(base, tmp_path)
    with h5py.File(path, "r") as handle:
        header = h5py.h5o.get_info(handle["signals/tension"].id).addr
    data = bytearray(path.read_bytes())
    for k in range(header + 16, header + 80):
        data[k] ^= 0x5A
    path.write_bytes(bytes(data))
    with pytest.raises(StoreError) as caught:
        open_store(path)
    assert str(caught.value).startswith(f"{path}: ")


def test_an_old_sidecar_whose_compressed_data_is_damaged_is_refused(tmp_path: Path) -> None:
    project = tmp_path / "p.afc"
    path = old_sidecar_path(project)
    index = [{"scenario": "s", "signals": ["tension"], "units": {"tension": "kN"},
              "descriptions": {"tension": ""}, "meta": {}}]
    np.savez_compressed(path, index=json.dumps(index), r0_time=np.linspace(0, 1, 500),
                        r0_s0=np.random.default_rng(1).random((500, 8)))
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo("r0_s0.npy")
    data = bytearray(path.read_bytes())
    start = info.header_offset + 30 + len(info.filename) + len(info.extra) + info.compress_size // 2
    for k in range(start, start + 64):
        data[k] ^= 0xFF
    path.write_bytes(bytes(data))
    with pytest.raises(ValueError, match=r"p.runs.npz: not a runs file of AFC Studio"):
        load_runs(project)


def test_an_old_sidecar_whose_header_parses_only_as_python_2s_is_refused(tmp_path: Path) -> None:
    """NumPy reads such a header with a warning (an error under the test's filters), not a
    refusal: a damaged header that happens to read as Python 2's must be refused by name."""
    project = tmp_path / "p.afc"
    path = old_sidecar_path(project)
    index = [{"scenario": "s", "signals": ["tension"], "units": {"tension": "kN"},
              "descriptions": {"tension": ""}, "meta": {}}]
    members = {"index": np.array(json.dumps(index)), "r0_time": np.linspace(0, 1, 11),
               "r0_s0": np.ones((11, 8))}
    with zipfile.ZipFile(path, "w") as archive:
        for name, array in members.items():
            buffer = io.BytesIO()
            np.save(buffer, array)
            member = buffer.getvalue()
            if name == "r0_s0":  # of the same length: the header's length stays right
                member = member.replace(b"(11, 8)", b"(11L,8)", 1)
            archive.writestr(f"{name}.npy", member)
    with pytest.raises(ValueError, match=r"p.runs.npz: not a runs file of AFC Studio \(r0_s0.npy: "
                                         r"its array header is not a Python literal"):
        load_runs(project)
