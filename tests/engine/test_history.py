"""Runs keep only what is asked for, and the run guard's limits are the README's (issue 26)."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from afc_studio.cli import main
from afc_studio.engine import guard
from afc_studio.engine.simulation import Simulation
from afc_studio.evaluate.online import OnlineSummary
from afc_studio.evaluate.summary import summarize
from afc_studio.project import Project

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = "start-pretension-190"


def _short(example: Project, duration_s: float = 20.0) -> Project:
    scenario = example.scenario(SCENARIO).model_copy(update={"duration_s": duration_s})
    return example.model_copy(update={"scenarios": [scenario]})


def test_a_run_without_history_keeps_one_chunk_and_gives_the_same_summary(example: Project) -> None:
    project = _short(example)
    full = Simulation(project, SCENARIO).run_to_end()
    sim = Simulation(project, SCENARIO, history=False)
    online = OnlineSummary(sim.meta)
    largest = 0
    for chunk in sim.run():
        online.add(chunk)
        largest = max(largest, len(chunk))
    assert sim._out is not None and len(sim._out.t) <= largest < len(full)  # one chunk's arrays
    result = sim.result()
    assert len(result) == 2 and result.meta["history"] == "not kept"
    assert result.time[0] == full.time[0] and result.time[-1] == full.time[-1]
    assert float(result["tension"][-1, 3]) == float(full["tension"][-1, 3])
    with pytest.raises(RuntimeError, match="iterate run"):
        Simulation(project, SCENARIO, history=False).run_to_end()
    ours, theirs = online.summary(result.meta)[0], summarize(full)
    assert ours.steady == theirs.steady and ours.extremes == theirs.extremes
    assert ours.fatigue.life_hours_min == pytest.approx(theirs.fatigue.life_hours_min, rel=1e-9)


def test_simulate_summary_alone_keeps_no_history_and_writes_the_same_summary(
        example: Project, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from afc_studio.project import save_project

    path = tmp_path / "p.afc"
    save_project(_short(example), path)
    kept: list[bool] = []
    original = Simulation.__init__

    def spy(self: Simulation, *args: object, **kwargs: object) -> None:
        original(self, *args, **kwargs)  # type: ignore[arg-type]
        kept.append(self.history)

    monkeypatch.setattr(Simulation, "__init__", spy)
    assert main(["simulate", str(path), "--quiet", "--summary", str(tmp_path / "a.json")]) == 0
    assert main(["simulate", str(path), "--quiet", "--summary", str(tmp_path / "b.json"),
                 "--timeseries", str(tmp_path / "b.csv")]) == 0
    assert kept == [False, True]
    a, b = (json.loads((tmp_path / f"{n}.json").read_text()) for n in "ab")
    for doc in (a, b):
        doc.pop("message"), doc.pop("solve_wall_time_s")
    _close(a, b)  # the online summary equals the whole history's to 1e-9 (evaluate.online)


def _close(a: object, b: object, where: str = "") -> None:
    if isinstance(a, dict) and isinstance(b, dict):
        assert a.keys() == b.keys(), where
        for key in a:
            _close(a[key], b[key], f"{where}.{key}")
    elif isinstance(a, list) and isinstance(b, list):
        assert len(a) == len(b), where
        for k, (x, y) in enumerate(zip(a, b, strict=True)):
            _close(x, y, f"{where}[{k}]")
    elif isinstance(a, float) and isinstance(b, float):
        assert a == pytest.approx(b, rel=1e-9, abs=1e-12), where
    else:
        assert a == b, where


def test_an_in_memory_history_beyond_the_available_memory_is_refused_up_front(
        example: Project, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(guard, "available_memory", lambda: 1_000_000)
    project = _short(example, 100.0)
    with pytest.raises(guard.RunTooLargeError, match=r"in memory and this machine has 0.001 GB "
                       r"available: 10001 samples × .* stream it to a store \(--store\)"):
        Simulation(project, SCENARIO)
    assert not Simulation(project, SCENARIO, history=False).history  # summary only: no history
    Simulation(project, SCENARIO, store=tmp_path / "s.h5")  # streamed: the disk's free space


def test_the_readme_states_the_run_guards_limits() -> None:
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    assert guard.MAX_STEPS == 10**9 and "more than 10⁹\n  steps" in readme
    assert f"more than {guard.MAX_WALL_TIME_S / 3600:g} h of computing" in readme
    assert guard.MAX_RESULT_BYTES == 4 * 1024**3 and "over 4 GiB" in readme
