"""Runs kept with their project: the hash of what a run simulated, and the sidecar file that
holds the time series of the runs saved with a project (``name.afc`` → ``name.runs.npz``).

The sidecar is a compressed NumPy archive (numpy is already a dependency; no pickles: every
entry is a plain array, the metadata JSON text). It is written atomically next to the project.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np

from afc_studio.atomic import atomic_output
from afc_studio.engine.result import SimulationResult
from afc_studio.project.model import Project

SIDECAR_SUFFIX = ".runs.npz"
# Project parts a run does not depend on (bookkeeping, metadata and the evaluation's objectives).
NOT_SIMULATED = {"objectives", "compared_runs", "name", "notes", "stage_states", "info", "kept_runs"}


def inputs_hash(project: Project, scenario: str) -> str:
    """SHA-256 of what a run of ``scenario`` simulates: the project's inputs without the other
    scenarios and without the scenario's own name and description (a rename keeps its runs).
    Empty when the project has no such scenario."""
    chosen = next((s for s in project.scenarios if s.name == scenario), None)
    if chosen is None:
        return ""
    data = project.model_dump(mode="json", exclude=NOT_SIMULATED | {"scenarios"})
    data["scenario"] = chosen.model_dump(mode="json", exclude={"name", "description"})
    return hashlib.sha256(json.dumps(data, sort_keys=True).encode("utf-8")).hexdigest()


def sidecar_path(project_path: Path) -> Path:
    """Where the time series of a project's runs are kept: beside it, ``name.runs.npz``."""
    return project_path.with_name(project_path.stem + SIDECAR_SUFFIX)


def save_series(path: Path, results: dict[str, SimulationResult]) -> None:
    """Write the results (scenario name → result) to the sidecar ``path`` atomically."""
    arrays: dict[str, np.ndarray] = {}
    index: list[dict[str, Any]] = []
    for k, (name, result) in enumerate(results.items()):
        arrays[f"r{k}_time"] = result.time
        for s, values in enumerate(result.signals.values()):
            arrays[f"r{k}_s{s}"] = values
        index.append({"scenario": name, "signals": list(result.signals), "units": result.units,
                      "descriptions": result.descriptions, "meta": _plain(result.meta)})
    arrays["index"] = np.array(json.dumps(index, ensure_ascii=False))
    with atomic_output(path) as tmp, open(tmp, "wb") as out:
        np.savez_compressed(out, **arrays)  # type: ignore[arg-type]


def load_series(path: Path) -> dict[str, SimulationResult]:
    """The results kept in the sidecar ``path`` (scenario name → result); {} when there is
    none. Raises ValueError for a file that is not one."""
    if not path.is_file():
        return {}
    try:
        with np.load(path, allow_pickle=False) as data:
            index = json.loads(str(data["index"]))
            results = {}
            for k, entry in enumerate(index):
                signals = {name: data[f"r{k}_s{s}"] for s, name in enumerate(entry["signals"])}
                results[entry["scenario"]] = SimulationResult(
                    time=data[f"r{k}_time"], signals=signals, units=entry["units"],
                    descriptions=entry["descriptions"], meta=entry["meta"])
    except (OSError, KeyError, TypeError, ValueError, json.JSONDecodeError) as exc:
        raise ValueError(f"{path}: not a runs file of AFC Studio ({exc})") from None
    return results


def _plain(value: Any) -> Any:
    """``value`` with NumPy scalars and arrays turned into JSON's numbers and lists."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value
