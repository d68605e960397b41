"""Project files: round trip, validation messages, corrupt files, atomic saves."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import pytest

from afc_studio.project import SCHEMA_VERSION, ProjectError, load_project, save_project
from afc_studio.project.io import project_to_json


def test_example_round_trips_exactly(example_path: Path, tmp_path: Path) -> None:
    project = load_project(example_path)
    out = tmp_path / "copy.afc"
    save_project(project, out)
    again = load_project(out)
    assert again == project
    assert out.read_text(encoding="utf-8") == project_to_json(project)
    assert json.loads(out.read_text())["schema_version"] == SCHEMA_VERSION


def _write(tmp_path: Path, data: object) -> Path:
    path = tmp_path / "p.afc"
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def _example_data(example_path: Path) -> dict:
    return json.loads(example_path.read_text(encoding="utf-8"))


@pytest.mark.parametrize(
    ("edit", "expected"),
    [
        (lambda d: d["drives"][1]["gearbox"].update(efficiency=1.5),
         ["drives[1].gearbox.efficiency = 1.5", "≤ 1"]),
        (lambda d: d["chain"].update(damping_ratio="soft"), ["chain.damping_ratio", "soft"]),
        (lambda d: d["discretisation"].update(elements=21), ["elements = 21", "even"]),
        (lambda d: d["scenarios"][0].update(pretension_kN=-1),
         ["scenarios[0].pretension_kN = -1", "allowed ≥ 0 and ≤ 5000 kN"]),
        (lambda d: d["conveyor"].update(colour="red"), ["conveyor.colour"]),
        (lambda d: d["drives"][0]["motor"].update(rated_speed_rpm=1600),
         ["rated_speed_rpm = 1600", "synchronous speed 1500"]),
        (lambda d: d["drives"][0]["coupler"].update(speed_ratio=[0.0, 0.5, 0.9, 1.0],
                                                    torque_coefficient=[0.01, 0.005, 0.001]),
         ["speed_ratio has 4", "torque_coefficient 3"]),
        (lambda d: d["scenarios"].append(dict(d["scenarios"][0])), ["names", "unique"]),
    ],
)
def test_invalid_fields_are_named_with_value_and_range(
    example_path: Path, tmp_path: Path, edit, expected: list[str]
) -> None:
    data = _example_data(example_path)
    edit(data)
    with pytest.raises(ProjectError) as error:
        load_project(_write(tmp_path, data))
    for text in expected:
        assert text in str(error.value)


@pytest.mark.parametrize(
    ("content", "expected"),
    [
        ('{"schema_version": 1, "name": ', "corrupt JSON at line 1"),
        ("[1, 2]", "must hold a JSON object"),
        ('{"name": "x"}', "schema_version = null"),
        ('{"schema_version": 99}', "newer version"),
    ],
)
def test_corrupt_files_are_reported_not_half_loaded(tmp_path: Path, content: str, expected: str) -> None:
    path = tmp_path / "bad.afc"
    path.write_text(content, encoding="utf-8")
    with pytest.raises(ProjectError, match=expected):
        load_project(path)


def test_binary_file_is_reported(tmp_path: Path) -> None:
    path = tmp_path / "bin.afc"
    path.write_bytes(b"\xff\xfe\x00\x81")
    with pytest.raises(ProjectError, match="not a text file"):
        load_project(path)


def test_failed_save_leaves_the_old_file_and_no_temporary(
    example_path: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    project = load_project(example_path)
    target = tmp_path / "p.afc"
    save_project(project, target)
    before = target.read_bytes()
    changed = project.model_copy(update={"name": "changed"})

    def broken_replace(src, dst):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", broken_replace)
    with pytest.raises(OSError, match="disk full"):
        save_project(changed, target)
    assert target.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["p.afc"]


def test_the_next_save_removes_what_an_interrupted_save_left(example_path: Path, tmp_path: Path) -> None:
    target = tmp_path / "p.afc"
    old = time.time() - 7200
    crashed = tmp_path / ".p.afc.afc-999999999-x1y2.tmp"  # its process is gone
    writing = tmp_path / ".p.afc.afc-1-x1y2.tmp"  # process 1 runs: a live writer's, kept
    other = tmp_path / ".q.afc.afc-999999999-x1y2.tmp"  # another file's: its own save cleans it
    for path in (crashed, writing, other):
        path.write_text("{partial", encoding="utf-8")
        os.utime(path, (old, old))
    os.utime(writing, None)
    save_project(load_project(example_path), target)
    assert not crashed.exists() and writing.exists() and other.exists()
    assert load_project(target).name
