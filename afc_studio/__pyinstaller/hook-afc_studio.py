# ruff: noqa: N999 (PyInstaller finds hooks by this file name)
"""PyInstaller hook for ``afc_studio``: shipped data, migrations and the compiled modules' sources.

The frozen layout mirrors the wheel's, so :mod:`afc_studio.paths` needs no special case for
shipped data: ``resources/`` and ``database/`` go to ``afc_studio/_data/``.
"""

from __future__ import annotations

from pathlib import Path

from PyInstaller.utils.hooks import collect_submodules

from afc_studio import paths

_PACKAGE_DIR = Path(paths.__file__).resolve().parent
_MIGRATIONS = _PACKAGE_DIR / "catalog" / "migrations"


def _tree(source: Path, target: str) -> list[tuple[str, str]]:
    """(file, destination folder) pairs for every file under ``source``, bytecode left out."""
    pairs = []
    for path in sorted(source.rglob("*")):
        relative = path.relative_to(source)
        compiled = "__pycache__" in relative.parts or path.suffix == ".pyc"
        if path.is_file() and not compiled and _ships(relative):
            pairs.append((str(path), str(Path(target) / relative.parent)))
    return pairs


def _ships(relative: Path) -> bool:
    """Translations ship compiled (``.qm``); their ``.ts`` sources are for translators only."""
    return relative.parts[0] != "translations" or relative.suffix == ".qm"


# The command handlers (afc_studio.cli.*) import what they run inside the handler, and the
# catalog and design packages load lazily, which PyInstaller's import scan cannot see. The hook
# itself and the migrations (read as files by Alembic, below) are not modules of the app.
hiddenimports = collect_submodules(
    "afc_studio",
    filter=lambda name: not name.startswith(("afc_studio.__pyinstaller", "afc_studio.catalog.migrations")),
)

# Alembic runs env.py and versions/*.py from its script folder as files, so they must be on
# disk as source next to afc_studio/catalog/repository.py's __file__, as in a source tree.
datas = [
    *_tree(paths.resources_dir(), "afc_studio/_data/resources"),
    *_tree(paths.database_dir(), "afc_studio/_data/database"),
    *_tree(_MIGRATIONS, "afc_studio/catalog/migrations"),
]

# numba's on-disk cache (cache=True) finds a compiled function's cache through the function's
# source file, taken from its code object's file name. Modules in PyInstaller's archive carry a
# relative name there, which makes numba fall back to a cache under ~/.cache/numba; collected
# as plain source, they are imported from disk with their real path, and afc_studio.engine can
# hash them to name its cache folder.
module_collection_mode = {f"afc_studio.{folder}.{name.removesuffix('.py')}": "py"
                          for folder, names in paths.COMPILED_SOURCES.items() for name in names}
