"""Shared fixtures: every test gets its own user data directory (catalog, caches); the
hypothesis profiles of the property-based tests.

Profiles: ``ci`` (the default) runs each property in the suite in seconds; ``fuzz`` is the long
run for ``make fuzz``: ``pytest --hypothesis-profile=fuzz tests/catalog/test_catalog_csv_fuzz.py``
(or ``HYPOTHESIS_PROFILE=fuzz pytest …``). A profile chosen on the command line wins.
"""

from __future__ import annotations

import gc
import os
from pathlib import Path

import pytest
from hypothesis import settings

from afc_studio import paths
from afc_studio.project import Project, load_project


def pytest_collection_finish(session: pytest.Session) -> None:
    """Freeze what the collection imported (numba, scipy, Qt, pyqtgraph …: some 300,000
    objects that live as long as the process): Python's collections during the tests then no
    longer walk them each time."""
    gc.collect()
    gc.freeze()


@pytest.fixture(autouse=True)
def isolated_user_data(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    """Point the catalog database and settings at a fresh folder, keep the numba cache shared."""
    data = tmp_path / "user-data"
    monkeypatch.setenv("AFC_STUDIO_DATA_DIR", str(data))
    return data


@pytest.fixture
def example_path() -> Path:
    return paths.example_project()


@pytest.fixture(scope="session")
def example() -> Project:
    return load_project(paths.example_project())


@pytest.fixture(scope="session")
def run(example: Project):
    """run(scenario, step_scale=1.0) -> result of the example project, cached for the session."""
    from afc_studio.engine.simulation import simulate

    runs = {}

    def _run(scenario: str, step_scale: float = 1.0):
        key = (scenario, step_scale)
        if key not in runs:
            runs[key] = simulate(example, scenario, step_scale=step_scale)
        return runs[key]

    return _run


os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
# One compilation cache for the whole run, not one per test's data folder.
os.environ.setdefault("NUMBA_CACHE_DIR", str(Path(__file__).resolve().parents[1] / ".pytest_cache" / "numba"))


# Examples per property: the suite's quick run and the long fuzzing run (≥ 2000 catalog CSVs).
# No deadline: two cores shared by several jobs make single examples slow at times.
HYPOTHESIS_PROFILES = {"ci": 100, "fuzz": 2500}
for _name, _examples in HYPOTHESIS_PROFILES.items():
    settings.register_profile(_name, max_examples=_examples, deadline=None, database=None, print_blob=True)
if settings.get_current_profile_name() == "default":
    settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


# -- result stores opened as runs: a stored run and monitor recordings ---------------------
RECORDING = {"endpoint": "opc.tcp://face-7.example:4840", "start": "2026-12-23T06:00:00+08:00",
             "estimator": {"elements": 20, "process_noise_kN": 2.0}}


def _stored_run(scenario: str, path: Path, **changes) -> Path:
    """``scenario`` of the example (with ``changes``) run at n = 20 into the store ``path``."""
    from afc_studio.engine.simulation import Simulation

    project = load_project(paths.example_project())
    chosen = project.scenario(scenario).model_copy(update=changes)
    data = project.model_dump()
    data["scenarios"] = [chosen.model_dump() if s["name"] == scenario else s for s in data["scenarios"]]
    Simulation(Project.model_validate(data), scenario, elements=20, store=path).run_to_end().close()
    return path


@pytest.fixture(scope="session")
def stored_start(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A stored run as ``afc-studio simulate --store`` writes it: the example's start with
    190 kN pretension cut to 12 s."""
    folder = tmp_path_factory.mktemp("stored")
    return _stored_run("start-pretension-190", folder / "start-190.afcrun.h5", duration_s=12.0)


@pytest.fixture(scope="session")
def recorded_start(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A monitor recording made by rewriting a stored run's meta in place (the 12 s start):
    the monitor's ``source`` and ``recording`` keys added, the rest as the run wrote it."""
    import json

    import h5py

    from afc_studio.engine.store import put_text

    folder = tmp_path_factory.mktemp("recorded")
    path = _stored_run("start-pretension-190", folder / "start-2026-12-23.h5", duration_s=12.0)
    with h5py.File(path, "r+") as handle:
        meta = json.loads(handle.attrs["meta"].decode("utf-8"))
        meta.update(source="monitor recording", recording=RECORDING)
        put_text(handle.attrs, "meta", json.dumps(meta))
    return path


@pytest.fixture(scope="session")
def recorded_hour(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A monitor recording of an hour written by StoreWriter as the monitor writes one: the
    example's shift cut to an hour (a sample every 10 s, n = 20) as the "measured" drive
    signals and the estimate (tension, tension_sd, velocity, chain_speed, estimated_NAME)."""
    import numpy as np

    from afc_studio.engine.result import SimulationResult
    from afc_studio.engine.store import StoreWriter, open_store

    folder = tmp_path_factory.mktemp("hour")
    model = open_store(_stored_run("shift", folder / "model-hour.afcrun.h5",
                                   duration_s=3600.0, output_interval_s=10.0))
    measured = ("head_motor_power", "tail_motor_power", "head_motor_speed", "tail_motor_speed",
                "head_sprocket_speed", "tail_sprocket_speed")
    # What the face measures, and the estimate of the rest (tension, velocity, chain speed,
    # capacity, torques …: the monitor's model of the face, here the run's own).
    signals = {name: model[name] for name in model.signals if name != "bulk"}
    units = {name: model.units[name] for name in signals}
    # The estimate's spread, and the model's prediction of each measured signal (here the
    # measured one off by 1 %: the monitor's filter never matches the plant exactly).
    signals["tension_sd"] = 0.02 * np.abs(signals["tension"]) + 1.0
    units["tension_sd"] = "kN"
    for name in measured:
        signals[f"estimated_{name}"] = 1.01 * signals[name]
        units[f"estimated_{name}"] = units[name]
    meta = {**model.meta, "source": "monitor recording", "recording": RECORDING}
    path = folder / "shift-2026-12-23.h5"
    writer = StoreWriter(path, meta)
    writer.append(SimulationResult(model.time, signals, units, {}, meta))
    writer.close(meta)
    model.close()
    return path


@pytest.fixture(scope="session")
def monitored_hour(tmp_path_factory: pytest.TempPathFactory):
    """An hour of a face monitored and recorded: the example's shift (10 Hz, n = 20) with
    friction +20 % and three feed surges, its drive signals with 1 % noise on power and 0.2 % on
    speed through the monitor (8 members), recorded to ``shift-hour.h5``. Returns the project
    the monitor ran on (the shift at 10 Hz), the truth, the estimates, the monitor's alarm log and
    the recording. Tests using it share one xdist group, so it is made once."""
    import asyncio
    from types import SimpleNamespace

    from afc_studio.monitor import experiment as ex
    from afc_studio.monitor.estimator import EstimatorSettings
    from afc_studio.monitor.session import MonitorSession

    example = load_project(paths.example_project())
    operating = example.scenario("shift").model_copy(update={"output_interval_s": 0.1, "duration_s": 3600.0})
    project = example.model_copy(update={"scenarios": [operating]})
    hidden = ex.HiddenTruth(jam_time_s=None, duration_s=3600.0,
                            surges=((300.0, 60.0, 1.8), (1500.0, 120.0, 0.5), (2500.0, 30.0, 2.0)))
    truth = ex.run_truth(project, operating, hidden, 20)
    frames = list(ex.noisy_frames(truth, ex.measured_signals(truth, project.drive_names)))

    class Frames:
        async def frames(self):
            for frame in frames:
                yield frame

        async def close(self) -> None:
            return None

    path = tmp_path_factory.mktemp("monitored") / "shift-hour.h5"
    session = MonitorSession(project, Frames(), scenario="shift", elements=20,
                             settings=EstimatorSettings(members=8, window_s=1.0, analysis_s=2.0),
                             record=path, origin="replay of the face's hour")
    updates = []
    asyncio.run(session.run(updates.append))
    return SimpleNamespace(project=project, hidden=hidden, truth=truth, path=path,
                           estimates=[u.estimate for u in updates], alarms=session.alarms)
