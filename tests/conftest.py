"""Shared fixtures: every test gets its own user data directory (catalog, caches); the
hypothesis profiles of the property-based tests.

Profiles: ``ci`` (the default) runs each property in the suite in seconds; ``fuzz`` is the long
run for ``make fuzz``: ``pytest --hypothesis-profile=fuzz tests/catalog/test_catalog_csv_fuzz.py``
(or ``HYPOTHESIS_PROFILE=fuzz pytest …``). A profile chosen on the command line wins.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import settings

from afc_studio import paths
from afc_studio.project import Project, load_project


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
