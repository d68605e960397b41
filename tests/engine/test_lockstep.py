"""The model advanced window by window (the monitor's ensemble member) is the same model."""

from __future__ import annotations

import numpy as np

from afc_studio.engine.lockstep import Lockstep
from afc_studio.engine.simulation import Simulation

SIGNALS = {"head_motor_power": (0, "motor_power"), "tail_sprocket_speed": (1, "sprocket_speed"),
           "head_motor_speed": (0, "motor_speed")}


def _windows(model: Lockstep, windows: int, samples: int) -> dict[str, np.ndarray]:
    rows: dict[str, list[np.ndarray]] = {n: [] for n in SIGNALS}
    for _ in range(windows):
        for name, values in model.measured(model.advance(samples), SIGNALS).items():
            rows[name].append(values.copy())
    return {n: np.concatenate(v) for n, v in rows.items()}


def test_window_by_window_is_the_run_itself(example):
    """Steps are counted globally: 0.07 s windows give the run's own samples, bit for bit."""
    scenario = example.scenario("start-pretension-190")
    run = Simulation(example, scenario.name, elements=20).run_to_end()
    got = _windows(Lockstep(example, scenario, 20), 200, 7)
    for name, values in got.items():
        np.testing.assert_array_equal(values, run.signals[name][: len(values)])


def test_restore_goes_back_exactly_whatever_was_changed_since(example):
    scenario = example.scenario("start-empty-then-load")
    model = Lockstep(example, scenario, 20)
    _windows(model, 300, 5)  # 15 s: running, loading begun
    snap = model.snapshot()
    first = _windows(model, 40, 5)
    model.set_friction(1.3)
    model.set_jam(7, model.step, 5e6)
    _windows(model, 40, 5)
    model.restore(snap)
    assert model.friction == 1.0 and model.events.jam.element == -1
    again = _windows(model, 40, 5)
    for name in SIGNALS:
        np.testing.assert_array_equal(first[name], again[name])


def test_more_friction_asks_more_power_and_a_jam_stops_the_chain(example):
    """Friction scales every run's resistance: steady power rises with it (less than in
    proportion: gravity and the drives' own losses do not scale); a jam stops the sprockets."""
    scenario = example.scenario("start-pretension-190")
    powers = []
    for factor in (1.0, 1.2):
        model = Lockstep(example, scenario, 20)
        model.set_friction(factor)
        powers.append(_windows(model, 60, 50)["head_motor_power"][-50:].mean())
    assert 1.05 < powers[1] / powers[0] < 1.2
    model = Lockstep(example, scenario, 20)
    _windows(model, 30, 50)
    model.set_jam(5, model.step, 5e6)
    after = _windows(model, 10, 50)
    assert abs(after["tail_sprocket_speed"][-1]) < 0.01 * abs(after["tail_sprocket_speed"][0])
