"""Older project files: the migration registry and the path a file of an older schema takes."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from afc_studio.project import SCHEMA_VERSION, ProjectError, io, load_project, project_from_dict
from afc_studio.project.model import Loading, Objectives

# The example project as the first release wrote it (schema 1, before objectives, loading
# models, surges, voltage dips, dq circuits and compared runs existed).
FIRST_LAYOUT = Path(__file__).parent / "data" / "first-layout.afc"


def _subset(old: Any, new: Any, where: str = "") -> list[str]:
    """Where ``new`` differs from ``old`` in a value ``old`` has (extra keys in ``new`` allowed)."""
    if isinstance(old, dict):
        return [d for key, value in old.items() for d in _subset(value, new.get(key), f"{where}.{key}")]
    if isinstance(old, list):
        if not isinstance(new, list) or len(old) != len(new):
            return [where]
        pairs = enumerate(zip(old, new, strict=True))
        return [d for k, (a, b) in pairs for d in _subset(a, b, f"{where}[{k}]")]
    return [] if old == new else [f"{where}: {old!r} became {new!r}"]


def test_every_older_version_has_a_migration() -> None:
    assert sorted(io.MIGRATIONS) == list(range(1, SCHEMA_VERSION))


def test_the_first_layout_loads_with_its_values_and_defaults_for_what_came_later() -> None:
    old = json.loads(FIRST_LAYOUT.read_text(encoding="utf-8"))
    assert old["schema_version"] == 1 and "objectives" not in old
    project = load_project(FIRST_LAYOUT)
    assert project.schema_version == SCHEMA_VERSION
    new = project.model_dump(mode="json")
    # Stage 1's targets moved into the one set of objectives (the first layout had none).
    moved = {key: old["design"].pop(key) for key in
             ("target_capacity_t_h", "target_chain_speed_m_s", "required_chain_safety_factor")}
    assert _subset({k: v for k, v in old.items() if k != "schema_version"}, new) == []
    assert (project.objectives.min_capacity_t_h, project.objectives.target_chain_speed_m_s,
            project.objectives.min_static_safety_factor) == tuple(moved.values())
    assert project.objectives == Objectives()
    assert project.compared_runs == {}
    assert [s.loading for s in project.scenarios] == [Loading()] * len(old["scenarios"])
    assert all(d.motor.dq is None for d in project.drives)


def _pretend_newer(monkeypatch: pytest.MonkeyPatch, steps: int) -> list[tuple[int, str]]:
    """Make this AFC Studio's schema ``steps`` versions newer, with a migration per step that
    records the version it saw and marks the notes; the log of calls is returned."""
    seen: list[tuple[int, str]] = []

    def step(version: int):
        def migrate(data: dict[str, Any]) -> dict[str, Any]:
            seen.append((data["schema_version"], data["notes"]))
            return {**data, "notes": data["notes"] + f"[{version}→{version + 1}]"}
        return migrate

    monkeypatch.setattr(io, "SCHEMA_VERSION", SCHEMA_VERSION + steps)
    monkeypatch.setattr(io, "MIGRATIONS", {v: step(v) for v in range(SCHEMA_VERSION, SCHEMA_VERSION + steps)})
    return seen


def test_migrations_run_in_order_each_on_its_own_version(monkeypatch: pytest.MonkeyPatch) -> None:
    seen = _pretend_newer(monkeypatch, 2)
    data = json.loads(FIRST_LAYOUT.read_text(encoding="utf-8"))
    data["schema_version"] = SCHEMA_VERSION
    v = SCHEMA_VERSION
    project = project_from_dict(data)
    assert seen == [(v, ""), (v + 1, f"[{v}→{v + 1}]")]
    assert project.notes == f"[{v}→{v + 1}][{v + 1}→{v + 2}]"
    assert project.schema_version == v + 2


def test_a_missing_migration_is_named_not_a_crash(monkeypatch: pytest.MonkeyPatch) -> None:
    _pretend_newer(monkeypatch, 2)
    monkeypatch.delitem(io.MIGRATIONS, SCHEMA_VERSION + 1)
    data = json.loads(FIRST_LAYOUT.read_text(encoding="utf-8"))
    data["schema_version"] = SCHEMA_VERSION
    with pytest.raises(ProjectError, match=f"schema_version = {SCHEMA_VERSION + 1}: .*no migration") as error:
        project_from_dict(data, "old.afc")
    assert error.value.field == "schema_version"


def test_a_newer_file_is_refused_with_both_versions() -> None:
    data = json.loads(FIRST_LAYOUT.read_text(encoding="utf-8"))
    data["schema_version"] = newer = SCHEMA_VERSION + 1
    with pytest.raises(ProjectError, match=f"schema_version = {newer}: .*up to {SCHEMA_VERSION}"):
        project_from_dict(data)
