"""Build the frozen application: ``python packaging/build.py [--if-stale]``.

Runs PyInstaller with this interpreter on ``packaging/afc-studio.spec``, into
``dist/afc-studio`` (work files under ``build/``). ``--if-stale`` keeps an existing bundle
that was built from the same inputs: the package, its data, the packaging files and the
versions of Python and of every installed distribution. The packaging test uses it so that a
test run rebuilds only after a change. The built application then compiles its engine for a
generic x86-64 CPU into its own compiled cache (``afc-studio warm --install --target generic``),
so that its first run on any machine loads machine code instead of compiling it.
"""

from __future__ import annotations

import argparse
import hashlib
import importlib.metadata
import importlib.util
import os
import subprocess
import sys
import tempfile
from collections.abc import Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SPEC = ROOT / "packaging" / "afc-studio.spec"
DIST = ROOT / "dist"
WORK = ROOT / "build"
BUNDLE = DIST / "afc-studio"
EXECUTABLE = BUNDLE / ("afc-studio.exe" if sys.platform == "win32" else "afc-studio")
# Beside, not inside, the bundle: nothing but the build itself may write into dist/.
STAMP = WORK / "afc-studio.inputs"
_INPUTS = ("afc_studio", "resources", "database", "packaging", "pyproject.toml")


def inputs_digest() -> str:
    """A hash of everything a build depends on; changes whenever a rebuild is needed."""
    digest = hashlib.sha256(sys.version.encode())
    versions = sorted(f"{d.metadata['Name']}=={d.version}" for d in importlib.metadata.distributions())
    digest.update("\n".join(versions).encode())
    for name in _INPUTS:
        top = ROOT / name
        for path in sorted([top] if top.is_file() else top.rglob("*")):
            # afc_studio/_compiled is this machine's compiled cache (make setup), not shipped.
            if path.is_file() and not {"__pycache__", "_compiled"} & set(path.parts):
                digest.update(path.relative_to(ROOT).as_posix().encode() + b"\0" + path.read_bytes())
    return digest.hexdigest()


def is_fresh() -> bool:
    """Whether ``dist/afc-studio`` holds a complete build of the current inputs."""
    return EXECUTABLE.is_file() and STAMP.is_file() and STAMP.read_text().strip() == inputs_digest()


def build() -> None:
    """Run PyInstaller; raises :class:`SystemExit` with a message when it is missing or fails."""
    if importlib.util.find_spec("PyInstaller") is None:
        raise SystemExit(
            "PyInstaller is not installed in this environment: pip install -e '.[bundle]' "
            "(make bundle and make test install it)"
        )
    STAMP.unlink(missing_ok=True)  # a failed build must not leave an old stamp standing
    command = [sys.executable, "-m", "PyInstaller", "--noconfirm", "--log-level", "WARN",
               "--distpath", str(DIST), "--workpath", str(WORK), str(SPEC)]
    if subprocess.run(command, cwd=ROOT, check=False).returncode != 0:
        raise SystemExit("PyInstaller failed (its messages are above)")
    warm()
    WORK.mkdir(exist_ok=True)
    STAMP.write_text(inputs_digest() + "\n")


def warm() -> None:
    """Compile the bundle's engine with the bundle itself (numba stamps a frozen build's cache
    with its executable) for any x86-64 CPU, into the bundle; a throw-away data folder."""
    env = {key: value for key, value in os.environ.items()
           if not key.startswith(("NUMBA_", "AFC_STUDIO_", "PYTHON"))}
    with tempfile.TemporaryDirectory() as data:
        env["AFC_STUDIO_DATA_DIR"] = data
        done = subprocess.run([str(EXECUTABLE), "warm", "--install", "--target", "generic"],
                              env=env, check=False)
    if done.returncode != 0:
        raise SystemExit("the bundle could not compile its engine (its messages are above)")


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--if-stale", action="store_true", help="keep a bundle built from the same inputs")
    args = parser.parse_args(argv)
    if args.if_stale and is_fresh():
        print(f"{BUNDLE} is up to date")
    else:
        build()
        print(f"built {BUNDLE}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
