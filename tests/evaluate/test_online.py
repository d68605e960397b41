"""The online summary (fed chunk by chunk, no history kept) equals the summary of the whole
history on every scenario of every example (drive figures included: dol, vfd and cst drives),
and the streaming rainflow the library's count."""

from __future__ import annotations

import math
from dataclasses import asdict
from typing import Any

import numpy as np
import pytest
import rainflow

from afc_studio.engine.result import SimulationResult
from afc_studio.engine.simulation import Simulation
from afc_studio.evaluate.fatigue import _turning_points
from afc_studio.evaluate.online import OnlineSummary, summarize_blocks
from afc_studio.evaluate.streaming_rainflow import StreamingRainflow
from afc_studio.evaluate.summary import EvaluationError, summarize_with_spectrum
from afc_studio.paths import examples
from afc_studio.project import load_project

PROJECTS = {path.stem: load_project(path) for path in examples()}
SCENARIOS = [(stem, s.name) for stem, project in PROJECTS.items() for s in project.scenarios]


def flat(value: Any, prefix: str = "") -> dict[str, Any]:
    """Every number of a summary by its path (``extremes.motor_max_power_kW[1]``)."""
    out: dict[str, Any] = {}
    items = asdict(value).items() if not isinstance(value, dict) else value.items()
    for key, item in items:
        if isinstance(item, dict):
            out.update(flat(item, f"{prefix}{key}."))
        elif isinstance(item, list | tuple):
            out.update({f"{prefix}{key}[{i}]": v for i, v in enumerate(item)})
        else:
            out[f"{prefix}{key}"] = item
    return out


def assert_same(expected: Any, actual: Any, rel: float = 1e-9) -> None:
    a, b = flat(expected), flat(actual)
    assert a.keys() == b.keys()
    a["solve_wall_time_s"] = b["solve_wall_time_s"]  # two runs: two wall times
    for key, x in a.items():
        y = b[key]
        if isinstance(x, str | int) and not isinstance(x, bool | float):
            assert x == y, key
        elif math.isnan(x):
            assert math.isnan(y), key
        else:
            assert y == pytest.approx(x, rel=rel, abs=0.0), key


def pieces(result: SimulationResult, rows: int):
    for start in range(0, len(result), rows):
        part = slice(start, start + rows)
        yield SimulationResult(result.time[part], {k: v[part] for k, v in result.signals.items()},
                               result.units, result.descriptions)


@pytest.mark.parametrize(("example_name", "scenario"), SCENARIOS)
def test_the_online_summary_is_the_summary_of_the_history(example_name, scenario):
    sim = Simulation(PROJECTS[example_name], scenario)
    online = OnlineSummary(sim.meta)
    chunks = 0
    for chunk in sim.run():
        online.add(chunk)
        chunks += 1
    result = sim.result()
    expected, spectrum = summarize_with_spectrum(result)
    summary, online_spectrum = online.summary(result.meta,
                                              lambda j: np.array_split(result["tension"][:, j], 7))
    assert chunks > 1
    assert expected.drive.types == tuple(result.meta["drive_types"])
    assert_same(expected, summary)
    assert summary.fatigue.damage_per_hour_by_element == pytest.approx(
        expected.fatigue.damage_per_hour_by_element, rel=1e-9)
    np.testing.assert_array_equal(online_spectrum.counts, spectrum.counts)
    np.testing.assert_array_equal(online_spectrum.range_edges_kN, spectrum.range_edges_kN)


@pytest.mark.parametrize("scenario", ["jam-with-couplers", "shearer-cutting"])
@pytest.mark.parametrize("rows", [1, 7, 1000])
def test_the_online_summary_does_not_depend_on_the_pieces(run, scenario, rows):
    result = run(scenario)
    if rows == 1:  # one sample at a time over the steady window and the event
        result = result.between(85.0, 105.0) if scenario.startswith("jam") else result.between(0, 12.0)
    expected = summarize_with_spectrum(result)[0]
    assert_same(expected, summarize_blocks(result.meta, pieces(result, rows))[0])


def test_a_stored_run_is_summarized_from_its_store(example, tmp_path):
    memory = Simulation(example, "jam-without-couplers").run_to_end()
    stored = Simulation(example, "jam-without-couplers", store=tmp_path / "run.h5").run_to_end()
    expected, spectrum = summarize_with_spectrum(memory)
    summary, stored_spectrum = summarize_with_spectrum(stored)
    assert_same(expected, summary)
    np.testing.assert_array_equal(stored_spectrum.counts, spectrum.counts)


def test_no_samples_no_summary(example):
    with pytest.raises(EvaluationError):
        OnlineSummary(Simulation(example, "jam-with-couplers").meta).summary()


def test_the_streaming_rainflow_counts_the_library_s_cycles_in_order():
    rng = np.random.default_rng(7)
    for trial in range(60):
        data = np.round(np.cumsum(rng.normal(size=(int(rng.integers(1, 400)), 3)), axis=0) * 2) / 2
        if trial % 3 == 0:  # plateaus
            data = np.repeat(data, int(rng.integers(2, 4)), axis=0)
        counter = StreamingRainflow(3)
        cycles, start = [], 0
        while start < len(data):
            rows = int(rng.integers(1, 25))
            cycles.append(counter.add(data[start:start + rows]))
            start += rows
        cycles.append(counter.finish())
        found = np.concatenate(cycles)
        for j in range(3):
            expected = [c[:3] for c in rainflow.extract_cycles(_turning_points(data[:, j]))]
            assert [tuple(c[:3]) for c in found if c[3] == j] == expected
