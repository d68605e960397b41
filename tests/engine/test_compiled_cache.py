"""Issue 14: the first run loads the engine's machine code instead of compiling it.

``afc-studio warm --install`` stores the compiled engine with the installation; a new user's
data folder starts from it, so a fresh process's first simulate compiles nothing (numba's
dispatcher statistics say so)."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from afc_studio.engine import cache

ROOT = Path(__file__).resolve().parents[2]

# Runs simulate as the command line does, then reports every compiled function's cache use.
# The last scenario streams to a store (its summary computed online, compiled too).
PROBE = """
import json, sys, tempfile
from afc_studio.cli import main
import afc_studio.engine.cache as cache
for scenario in sys.argv[2:]:
    assert main(["simulate", sys.argv[1], "--scenario", scenario, "--quiet", "--elements", "8"]) == 0
with tempfile.TemporaryDirectory() as folder:
    assert main(["simulate", sys.argv[1], "--scenario", scenario, "--quiet", "--elements", "8",
                 "--store", folder + "/run.afcrun.h5"]) == 0
import numba
from afc_studio.engine import drive_kernels, kernel, modern_drives
from afc_studio.evaluate import online, streaming_rainflow
stats = {f"{module.__name__}.{name}": (len(f.stats.cache_hits), len(f.stats.cache_misses))
         for module in (kernel, drive_kernels, modern_drives, online, streaming_rainflow)
         for name, f in vars(module).items()
         if isinstance(f, numba.core.registry.CPUDispatcher) and f.signatures}
print(json.dumps({"stats": stats, "cache": str(cache.user_cache_dir())}))
"""


def _env(data: Path, installed: Path, numba_cache: str | None) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("NUMBA_", "AFC_STUDIO_"))}
    env.update(PYTHONPATH=str(ROOT), AFC_STUDIO_DATA_DIR=str(data), AFC_STUDIO_COMPILED_DIR=str(installed))
    if numba_cache is not None:
        env["NUMBA_CACHE_DIR"] = numba_cache
    return env


def test_a_fresh_data_folder_starts_from_the_warm_steps_cache(tmp_path: Path, example_path: Path) -> None:
    installed = tmp_path / "installed"
    # The warm step through the suite's shared cache (quick once the suite has compiled).
    warm = subprocess.run([sys.executable, "-m", "afc_studio", "warm", "--install"],
                          env=_env(tmp_path / "warm-data", installed, os.environ.get("NUMBA_CACHE_DIR")),
                          capture_output=True, text=True, timeout=600, check=False)
    assert warm.returncode == 0, warm.stderr
    shipped = installed / cache.cache_tag()
    assert cache.target() in cache.targets(shipped)
    assert any(shipped.glob("kernel.advance-*.nbi"))

    # A new user: a fresh data folder, no NUMBA_CACHE_DIR, the installation's cache.
    data = tmp_path / "data"
    probe = subprocess.run([sys.executable, "-c", PROBE, str(example_path), "start-pretension-0",
                            "jam-without-couplers", "shift"],
                           env=_env(data, installed, None), capture_output=True, text=True,
                           timeout=600, check=False)
    assert probe.returncode == 0, probe.stderr
    report = json.loads(probe.stdout.splitlines()[-1])
    assert Path(report["cache"]).is_relative_to(data)
    compiled = {name: misses for name, (_hits, misses) in report["stats"].items() if misses}
    assert not compiled, f"the first run compiled {compiled}"
    assert report["stats"]["afc_studio.engine.kernel.advance"][0] >= 1  # loaded from the cache
    assert report["stats"]["afc_studio.evaluate.streaming_rainflow._count"][0] >= 1
    seeded = {p.name for folder in cache.COMPILED_SOURCES
              for p in cache.numba_subfolder(Path(report["cache"]), folder).glob("*.nb?")}
    assert seeded == {p.name for p in shipped.glob("*.nb?")}


def test_every_cached_compiled_function_is_in_a_listed_source() -> None:
    """A source with cache=True functions left out of COMPILED_SOURCES would be neither
    warmed nor shipped, nor would its changes change the cache's tag."""
    listed = {cache.PACKAGE_DIR / folder / name for folder, names in cache.COMPILED_SOURCES.items()
              for name in names}
    compiled = {path for path in cache.PACKAGE_DIR.rglob("*.py")
                if re.search(r"@numba\.njit\([^)]*cache=True", path.read_text("utf-8"))}
    assert compiled == listed


@pytest.fixture
def caches(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> tuple[Path, Path]:
    """An installation's cache holding (fake) entries, and the user's cache folder."""
    user = tmp_path / "user" / cache.cache_tag()
    installed = tmp_path / "installed"
    monkeypatch.setattr(cache, "INSTALL_DIR", installed)
    monkeypatch.setenv("NUMBA_CACHE_DIR", str(user))
    monkeypatch.delenv("NUMBA_CPU_NAME", raising=False)
    monkeypatch.setattr(cache, "chosen_generic", [False])
    shipped = cache.install_cache_dir()
    shipped.mkdir(parents=True)
    for name in ("kernel.advance-500.py311.nbi", "kernel.advance-500.py311.1.nbc",
                 "streaming_rainflow._count-43.py311.nbi", "streaming_rainflow._count-43.py311.1.nbc"):
        (shipped / name).write_bytes(name.encode())
    return shipped, user


def test_only_generic_code_is_run_as_generic_code(caches: tuple[Path, Path]) -> None:
    shipped, user = caches
    cache.add_targets(shipped, {cache.GENERIC})
    cache.configure()
    for folder, module in (("engine", b"kernel."), ("evaluate", b"streaming_rainflow.")):
        copied = sorted(p.read_bytes() for p in cache.numba_subfolder(user, folder).iterdir())
        assert copied == sorted(p.read_bytes() for p in shipped.glob("*.nb?")
                                if p.name.encode().startswith(module))
    assert os.environ["NUMBA_CPU_NAME"] == cache.GENERIC
    assert cache.needs_warm()  # this CPU's code would be faster: the GUI compiles it


def test_this_cpus_code_wins_and_a_seeded_cache_is_not_seeded_again(caches: tuple[Path, Path]) -> None:
    shipped, user = caches
    cache.add_targets(shipped, {cache.GENERIC, cache.target()})
    cache.configure()
    assert "NUMBA_CPU_NAME" not in os.environ and not cache.needs_warm()
    index = next(cache.numba_subfolder(user).glob("*.nbi"))
    index.write_bytes(b"written by numba since")
    assert not cache.seed(user, shipped)
    assert index.read_bytes() == b"written by numba since"


def test_a_cache_lacking_some_entries_gets_those_and_keeps_its_own(caches: tuple[Path, Path]) -> None:
    """A cache that holds the engine but not the online summary (made before the installation's
    cache held it) gets what it lacks; what numba wrote into it stays."""
    shipped, user = caches
    cache.add_targets(shipped, {cache.target()})
    own = cache.numba_subfolder(user, "engine")
    own.mkdir(parents=True)
    for name in ("kernel.advance-500.py311.nbi", "kernel.advance-500.py311.1.nbc"):
        (own / name).write_bytes(b"written by numba")
    assert cache.seed(user, shipped)
    assert {p.read_bytes() for p in own.iterdir()} == {b"written by numba"}
    seeded = cache.numba_subfolder(user, "evaluate")
    assert sorted(p.name for p in seeded.iterdir()) == sorted(
        p.name for p in shipped.glob("streaming_rainflow.*"))
    assert cache.compiled(user) and not cache.seed(user, shipped)


def test_without_an_installation_cache_nothing_is_seeded(caches: tuple[Path, Path]) -> None:
    _shipped, user = caches  # no manifest: not a finished warm step
    cache.configure()
    assert not user.exists() and cache.needs_warm() and "NUMBA_CPU_NAME" not in os.environ


def test_the_installation_keeps_only_this_version_s_cache(caches: tuple[Path, Path]) -> None:
    shipped, _user = caches
    old = shipped.parent / "engine-0123456789ab"
    old.mkdir()
    (old / "kernel.advance-500.py311.nbi").write_bytes(b"an earlier version's")
    assert cache.prune_installed() == [old]
    assert not old.exists() and shipped.is_dir() and any(shipped.iterdir())
