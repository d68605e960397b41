"""The frozen application (PyInstaller, one folder), built by ``packaging/build.py`` and run as a user would.

Slow: the first run on a machine builds the bundle (a minute or two on two cores); later runs
reuse it while its inputs are unchanged. Every run of the bundle gets a fresh user data folder
and home, so a cold compilation cache is really cold and anything written elsewhere shows.
"""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD_SCRIPT = ROOT / "packaging" / "build.py"
BUNDLE = ROOT / "dist" / "afc-studio"
EXECUTABLE = BUNDLE / ("afc-studio.exe" if sys.platform == "win32" else "afc-studio")
# PyInstaller 6 puts everything but the executable into _internal; the hook maps resources/
# there as afc_studio/_data/resources, as in the wheel.
BUNDLED_EXAMPLE = BUNDLE / "_internal/afc_studio/_data/resources/examples/sgz1000-2000.afc"
SHIPPED_CACHE = BUNDLE / "_internal/afc_studio/_compiled"  # packaging/build.py's warm step
SUMMARY_KEYS = {"scenario", "elements", "simulated_time_s", "solve_wall_time_s", "status",
                "steady", "extremes", "fatigue", "final"}
GUI_SETTLE_S = 8.0
pytestmark = pytest.mark.slow  # builds the bundle and times it


@pytest.fixture(scope="module")
def bundle() -> Path:
    """The bundle's executable, built now unless dist/ holds a build of the current inputs."""
    if importlib.util.find_spec("PyInstaller") is None:
        pytest.fail("PyInstaller is not installed, so the bundle cannot be built: "
                    "pip install -e '.[bundle]' (make test installs it)", pytrace=False)
    done = subprocess.run([sys.executable, str(BUILD_SCRIPT), "--if-stale"], cwd=ROOT,
                          capture_output=True, text=True, timeout=1800, check=False)
    assert done.returncode == 0, f"building the bundle failed:\n{done.stdout}\n{done.stderr}"
    assert EXECUTABLE.is_file()
    return EXECUTABLE


@pytest.fixture
def user(tmp_path: Path) -> dict[str, Path]:
    """A user's folders: data (AFC_STUDIO_DATA_DIR), home and a working folder."""
    folders = {name: tmp_path / name for name in ("data", "home", "work")}
    for folder in folders.values():
        folder.mkdir()
    return folders


def user_env(user: dict[str, Path]) -> dict[str, str]:
    """The environment of a user's shell: none of the test run's Python, numba or XDG settings."""
    env = {key: value for key, value in os.environ.items()
           if not key.startswith(("PYTHON", "NUMBA_", "XDG_", "VIRTUAL_ENV"))}
    env.update(AFC_STUDIO_DATA_DIR=str(user["data"]), HOME=str(user["home"]), QT_QPA_PLATFORM="offscreen")
    return env


def run_bundle(
    bundle: Path, user: dict[str, Path], *args: str
) -> tuple[subprocess.CompletedProcess[str], float]:
    """Run the bundle in the user's working folder; the finished process and its wall time in s."""
    start = time.perf_counter()
    done = subprocess.run([str(bundle), *args], cwd=user["work"], env=user_env(user),
                          capture_output=True, text=True, timeout=300, check=False)
    return done, time.perf_counter() - start


def snapshot(folder: Path) -> dict[str, tuple[int, int]]:
    """Size and modification time of every entry under ``folder``, links not followed."""
    return {path.relative_to(folder).as_posix(): (path.lstat().st_size, path.lstat().st_mtime_ns)
            for path in folder.rglob("*")}


def compilation_cache(data: Path) -> dict[Path, int]:
    """numba's cache files under the user data folder, with their modification times."""
    return {path: path.stat().st_mtime_ns for path in (data / "numba-cache").rglob("*") if path.is_file()}


def assert_unchanged(before: dict[str, tuple[int, int]]) -> None:
    after = snapshot(BUNDLE)
    changed = sorted(set(before.items()) ^ set(after.items()))
    assert not changed, f"the application wrote into its install folder: {changed[:10]}"


def test_simulate_writes_its_cache_and_catalog_only_to_the_user_data_folder(
    bundle: Path, user: dict[str, Path]
) -> None:
    before = snapshot(BUNDLE)
    assert BUNDLED_EXAMPLE.is_file(), "the example project is not in the bundle"
    simulate = ("simulate", str(BUNDLED_EXAMPLE), "--scenario", "jam-with-couplers",
                "--summary", "out.json", "--quiet")

    cold, cold_s = run_bundle(bundle, user, *simulate)
    assert cold.returncode == 0, cold.stderr
    assert "Traceback" not in cold.stderr
    summary = json.loads((user["work"] / "out.json").read_text())
    assert summary.keys() >= SUMMARY_KEYS
    assert summary["scenario"] == "jam-with-couplers"
    assert summary["simulated_time_s"] == pytest.approx(140.0)
    cache = compilation_cache(user["data"])
    assert any(path.name.startswith("kernel.advance") and path.suffix == ".nbi" for path in cache), \
        "the compiled kernel was not cached in the user data folder"
    # The first run loaded the code the bundle ships (compiled for any x86-64 CPU): the user's
    # cache holds the shipped files, none rewritten and none added by a compilation.
    shipped = {path.name: path.read_bytes() for path in SHIPPED_CACHE.glob("engine-*/*.nb?")}
    assert shipped, "the bundle ships no compiled engine"
    assert any(name.startswith("streaming_rainflow.") for name in shipped), \
        "the bundle ships no compiled online summary (a streamed run would compile it)"
    assert {path.name: path.read_bytes() for path in cache if path.suffix in (".nbi", ".nbc")} == shipped, \
        "the first run compiled instead of loading the bundle's compiled engine"
    assert not list(user["home"].rglob("*.nbi")), "numba cached into the home folder instead"

    warm, warm_s = run_bundle(bundle, user, *simulate)
    assert warm.returncode == 0, warm.stderr
    assert compilation_cache(user["data"]) == cache, "the warm run recompiled instead of loading the cache"
    print(f"bundle simulate jam-with-couplers: cold cache {cold_s:.1f} s, warm cache {warm_s:.1f} s")

    listing, _ = run_bundle(bundle, user, "catalog", "list", "motors", "--json")
    assert listing.returncode == 0, listing.stderr
    assert json.loads(listing.stdout), "the seeded catalog has no motors"
    assert (user["data"] / "catalog.sqlite").is_file()

    assert_unchanged(before)


def test_gui_starts_offscreen_and_keeps_running(bundle: Path, user: dict[str, Path]) -> None:
    before = snapshot(BUNDLE)
    process = subprocess.Popen([str(bundle), "gui", str(BUNDLED_EXAMPLE)], cwd=user["work"],
                               env=user_env(user), stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        exited = process.wait(timeout=GUI_SETTLE_S)
    except subprocess.TimeoutExpired:
        exited = None  # still running: the window is up and waiting for the user
    process.terminate()
    try:
        stdout, stderr = process.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        process.kill()
        stdout, stderr = process.communicate()
    assert exited is None, f"the GUI exited with code {exited} within {GUI_SETTLE_S} s:\n{stdout}\n{stderr}"
    assert "Traceback" not in stderr, stderr
    assert_unchanged(before)
