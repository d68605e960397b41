"""The one place that finds shipped data and per-user directories.

Shipped data (``resources/`` and ``database/``) sits at the top of a source checkout and is
mapped into the wheel as ``afc_studio/_data/``; a frozen build puts it beside the package the
same way. Nothing else in the code may build paths relative to the working directory.
"""

from __future__ import annotations

import os
from pathlib import Path

import platformdirs

_PACKAGE_DIR = Path(__file__).resolve().parent
APP_NAME = "afc-studio"
# Every source of compiled (numba, cache=True) functions, by package folder: numba keeps each
# folder's cache entries apart (afc_studio.engine.cache), and a frozen build must ship these as
# source files for numba to find their cache at all (afc_studio/__pyinstaller). The
# evaluation's are the online summary's, which every streamed run calls.
COMPILED_SOURCES = {"engine": ("kernel.py", "drive_kernels.py", "modern_drives.py"),
                    "evaluate": ("online.py", "streaming_rainflow.py")}


def _shipped(name: str) -> Path:
    for candidate in (_PACKAGE_DIR / "_data" / name, _PACKAGE_DIR.parent / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(f"AFC Studio's shipped folder '{name}' is missing from the installation")


def resources_dir() -> Path:
    """Icons, stylesheets, translations and example projects."""
    return _shipped("resources")


def database_dir() -> Path:
    """Seed data and schema notes of the component catalog."""
    return _shipped("database")


# The example projects that ship with the application, in the order a list shows them: the
# paper's case study first, then a small single-drive face and a large face with two head drives.
EXAMPLES = ("sgz1000-2000.afc", "sgb620-40t-single-drive.afc", "sgz1000-3x1000-2+1.afc",
            "sgz1000-2000-vfd.afc", "sgz1000-2000-cst.afc", "sgz1000-2000-tensioning.afc",
            "sgz1000-2000-twin.afc")


def example_project() -> Path:
    """The SGZ1000/2000 case study that ships with the application."""
    return resources_dir() / "examples" / EXAMPLES[0]


def examples() -> list[Path]:
    """Every example project that ships with the application (see :data:`EXAMPLES`)."""
    return [resources_dir() / "examples" / name for name in EXAMPLES]


def user_data_dir(create: bool = True) -> Path:
    """Per-user writable data (catalog database, compilation cache), made when ``create``
    (which raises ``OSError`` when it cannot be).

    ``AFC_STUDIO_DATA_DIR`` overrides it, which tests and portable installs use.
    """
    override = os.environ.get("AFC_STUDIO_DATA_DIR")
    path = Path(override) if override else Path(platformdirs.user_data_dir(APP_NAME, appauthor=False))
    if create:
        path.mkdir(parents=True, exist_ok=True)
    return path
