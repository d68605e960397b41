"""The first ``afc-studio simulate`` a new user runs: wall time, before and after compiling ahead.

    python benchmarks/bench_first_run.py [--repeat 3] [--bundle]

Each case runs the example's first scenario in a fresh process, with a fresh user data folder
and home, a clean environment (no NUMBA_* settings) and a fresh copy of an installation's
compiled cache (afc_studio/engine/cache.py), as a new user has them:

- ``no compiled cache``: an installation without one (before issue 14): numba compiles;
- ``installed (this CPU)``: ``afc-studio warm --install``, as ``make setup`` runs it;
- ``installed (generic x86-64)``: ``--target generic``, what the bundle ships;
- ``second run``: the same data folder again;
- ``bundle`` (with ``--bundle``, when dist/afc-studio exists): the frozen application.

The installation caches are compiled once, into temporary folders, before the timings.
"""

from __future__ import annotations

import argparse
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "resources" / "examples" / "sgz1000-2000.afc"
BUNDLE = ROOT / "dist" / "afc-studio" / "afc-studio"
COMMAND = [sys.executable, "-m", "afc_studio"]


def clean_env(work: Path, installed: Path | None) -> dict[str, str]:
    """A new user's environment: own data folder and home, no numba settings."""
    env = {key: value for key, value in os.environ.items()
           if not key.startswith(("NUMBA_", "AFC_STUDIO_", "XDG_"))}
    env.update(PYTHONPATH=str(ROOT), HOME=str(work / "home"), AFC_STUDIO_DATA_DIR=str(work / "data"),
               AFC_STUDIO_COMPILED_DIR=str(installed or work / "no-compiled-cache"))
    return env


def timed(command: list[str], env: dict[str, str], cwd: Path) -> float:
    """Wall time of ``command`` in s; exits when it fails."""
    start = time.perf_counter()
    done = subprocess.run(command, env=env, cwd=cwd, capture_output=True, text=True, check=False)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        sys.exit(f"{' '.join(command)} failed:\n{done.stderr}")
    return elapsed


def simulate(program: list[str], work: Path, installed: Path | None) -> float:
    """One first simulate in a fresh folder ``work``, with a copy of ``installed``."""
    for name in ("home", "data"):
        (work / name).mkdir(parents=True, exist_ok=True)
    copy = None
    if installed is not None:
        copy = work / "installed"
        if not copy.exists():
            shutil.copytree(installed, copy)
    env = clean_env(work, copy)
    if program[0] == str(BUNDLE):
        del env["AFC_STUDIO_COMPILED_DIR"]  # the bundle's own compiled cache
    return timed([*program, "simulate", str(EXAMPLE), "--quiet", "--summary", str(work / "out.json")],
                 env, work)


def build_installed(top: Path, target: str) -> tuple[Path, float]:
    """An installation cache compiled for ``target`` (host or generic); its folder and the
    warm step's wall time."""
    installed = top / f"installed-{target}"
    work = top / f"warm-{target}"
    (work / "home").mkdir(parents=True)
    env = clean_env(work, installed)
    return installed, timed([*COMMAND, "warm", "--install", "--target", target, "--quiet"], env, work)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="fresh folders per case (median shown)")
    parser.add_argument("--bundle", action="store_true", help="also time dist/afc-studio")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory(prefix="afc-first-run-") as folder:
        top = Path(folder)
        host, host_warm = build_installed(top, "host")
        generic, generic_warm = build_installed(top, "generic")
        print(f"warm step (install time): this CPU {host_warm:.1f} s, generic {generic_warm:.1f} s")
        cases: list[tuple[str, list[str], Path | None]] = [
            ("no compiled cache (before)", COMMAND, None),
            ("installed, this CPU", COMMAND, host),
            ("installed, generic x86-64", COMMAND, generic),
        ]
        if args.bundle and BUNDLE.is_file():
            cases.append(("bundle (ships generic)", [str(BUNDLE)], None))
        print(f"{'first simulate of the example':34} {'first run':>10} {'second run':>11}")
        for k, (name, program, installed) in enumerate(cases):
            first, second = [], []
            for r in range(args.repeat):
                work = top / f"case{k}-{r}"
                first.append(simulate(program, work, installed))
                second.append(simulate(program, work, installed))
            print(f"{name:34} {statistics.median(first):9.2f}s {statistics.median(second):10.2f}s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
