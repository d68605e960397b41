"""``simulate --summary`` carries the drive figures, the same whether the run streams to a
store (summary computed online) or stays in memory."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from afc_studio import paths
from afc_studio.cli import main
from afc_studio.project import Project, load_project, save_project

OLD_KEYS = {"scenario", "elements", "simulated_time_s", "solve_wall_time_s", "status", "steady",
            "extremes", "fatigue", "final", "message"}


@pytest.fixture
def vfd_jam(tmp_path: Path) -> Path:
    """The VFD example with its jam at 8 s of a 12 s run."""
    data = load_project(paths.examples()[paths.EXAMPLES.index("sgz1000-2000-vfd.afc")]).model_dump()
    jam = next(s for s in data["scenarios"] if s["name"] == "jam")
    jam["duration_s"], jam["jam"]["time_s"] = 12.0, 8.0
    path = tmp_path / "vfd.afc"
    save_project(Project.model_validate(data), path)
    return path


def test_the_summary_gains_the_drive_figures_online_and_from_memory(vfd_jam: Path, tmp_path: Path) -> None:
    documents = []
    for store in (None, tmp_path / "run.h5"):
        out = tmp_path / f"summary-{store is None}.json"
        extra = ["--store", str(store)] if store else []
        assert main(["simulate", str(vfd_jam), "--scenario", "jam", "--quiet", "--summary", str(out),
                     *extra]) == 0
        documents.append(json.loads(out.read_text(encoding="utf-8")))
    memory, stored = documents
    assert OLD_KEYS | {"drive"} == set(memory) == set(stored)
    drive = memory["drive"]
    assert drive["types"] == ["vfd", "vfd"]
    assert 0.0 < drive["start_time_s"] < 8.0
    assert drive["peak_start_tension_kN"] <= memory["extremes"]["max_tension_kN"]
    assert all(e > 0.0 for e in drive["energy_kWh"]) and sum(drive["load_share_pct"]) == pytest.approx(100.0)
    for key, value in drive.items():
        assert stored["drive"][key] == (value if key == "types" else pytest.approx(value, rel=1e-9)), key
