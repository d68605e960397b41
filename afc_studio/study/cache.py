"""Finished cases kept on disk, so that a rerun or an interrupted study resumes.

A case's key is the sha256 of the project content that a run depends on (the document
without its studies, kept runs, calibrations and GUI state), the study job (base scenario,
elements, paths, figures), the case's values and the engine version (the package version
and a digest of the code a case runs). One small JSON file per case, in a two-letter
subfolder, written atomically; only cases with status ``ok`` or ``failed`` are kept (a lost
worker or a cancel is not a result).
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from afc_studio import __version__
from afc_studio.study.cases import Case
from afc_studio.study.worker import CaseResult

# Not inputs of a run: changing them must not invalidate the cache.
_NOT_RUN_INPUTS = ("studies", "compared_runs", "stage_states", "calibrations", "name", "notes")
_CODE = ("engine", "evaluate", "study/worker.py", "study/figures.py", "study/cases.py")


@functools.cache
def engine_version() -> str:
    """The package version and a digest of the code that computes a case."""
    root = Path(__file__).resolve().parent.parent
    digest = hashlib.sha256(__version__.encode())
    for name in _CODE:
        target = root / name
        for file in sorted(target.rglob("*.py")) if target.is_dir() else [target]:
            digest.update(file.read_bytes())
    return f"{__version__}+{digest.hexdigest()[:16]}"


def run_inputs(document: dict[str, Any]) -> str:
    """The project's JSON text of what a run depends on (canonical, for hashing)."""
    kept = {k: v for k, v in document.items() if k not in _NOT_RUN_INPUTS}
    return json.dumps(kept, sort_keys=True, separators=(",", ":"))


class CaseCache:
    """Cases by key in ``folder`` (made when first written)."""

    def __init__(self, folder: Path, project_inputs: str, job_key: str) -> None:
        self.folder = folder
        self._prefix = hashlib.sha256(
            f"{engine_version()}\n{project_inputs}\n{job_key}\n".encode()
        ).digest()

    def key(self, values: Sequence[float]) -> str:
        """A case's key: the prefix's hash extended by its values (exact, as repr)."""
        text = ",".join(repr(float(v)) for v in values)
        return hashlib.sha256(self._prefix + text.encode()).hexdigest()

    def _file(self, values: Sequence[float]) -> Path:
        key = self.key(values)
        return self.folder / key[:2] / f"{key}.json"

    def get(self, case: Case) -> CaseResult | None:
        """The kept result of ``case`` (marked cached), or None."""
        try:
            entry = json.loads(self._file(case.values).read_text(encoding="utf-8"))
            return CaseResult(case.index, case.values, entry["status"], entry["message"],
                              {k: float(v) for k, v in entry["figures"].items()},
                              float(entry["wall_time_s"]), case.origin, cached=True)
        except (OSError, ValueError, KeyError, TypeError):
            return None

    def put(self, result: CaseResult) -> None:
        """Keep a finished case (``ok`` or ``failed``); others are ignored."""
        if result.status not in ("ok", "failed"):
            return
        path = self._file(result.values)
        path.parent.mkdir(parents=True, exist_ok=True)
        temporary = path.with_suffix(f".{os.getpid()}.tmp")
        temporary.write_text(json.dumps(result.to_json()), encoding="utf-8")
        os.replace(temporary, path)
