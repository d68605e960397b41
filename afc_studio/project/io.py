"""Loading and saving ``.afc`` project files: validated on the way in, atomic on the way out."""

from __future__ import annotations

import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from afc_studio.atomic import atomic_write_text
from afc_studio.project.model import (
    SCHEMA_VERSION,
    Conveyor,
    Discretisation,
    Project,
    allowed_range,
)
from afc_studio.project.positions import position_of

# Migrations take the raw JSON of version k and return version k + 1; every version below
# SCHEMA_VERSION needs one (tests/project/test_migrations.py checks the registry).
MIGRATIONS: dict[int, Callable[[dict[str, Any]], dict[str, Any]]] = {}


def _jam_volume_to_position(data: dict[str, Any]) -> dict[str, Any]:
    """Schema 1 → 2: a jam was a control volume (1-based) of the file's n; it becomes the place
    of that volume on the loop (run and metres from the head), so it stays put for any n."""
    n = data.get("discretisation", {}).get("elements", Discretisation().elements)
    centre = data.get("conveyor", {}).get(
        "sprocket_centre_distance_m", Conveyor().sprocket_centre_distance_m
    )
    for scenario in data.get("scenarios", []):
        jam = scenario.get("jam") if isinstance(scenario, dict) else None
        if isinstance(jam, dict) and "element" in jam:
            element = jam.pop("element")
            if isinstance(element, int) and isinstance(n, int) and 1 <= element <= n and n >= 2:
                run, from_head = position_of(element - 1, n, float(centre))
                jam["run"], jam["position_m"] = run, round(from_head, 6)
            else:
                jam["element"] = element  # left for validation to name
    return data


MIGRATIONS[1] = _jam_volume_to_position


class ProjectError(ValueError):
    """A project file that cannot be used; the message names the field, value and range."""

    def __init__(self, message: str, field: str = "") -> None:
        super().__init__(message)
        self.field = field


def field_path(loc: tuple[int | str, ...]) -> str:
    """``drives[0].motor.rated_power_kW`` for a location in the document."""
    path = ""
    for part in loc:
        path += f"[{part}]" if isinstance(part, int) else (f".{part}" if path else str(part))
    return path


def _limits(model: type, loc: tuple[int | str, ...]) -> str:
    """The allowed range of the field at ``loc``, from its metadata (empty if none)."""
    from pydantic import BaseModel

    current: Any = model
    info = None
    for part in loc:
        if isinstance(part, int) or not (isinstance(current, type) and issubclass(current, BaseModel)):
            continue
        info = current.model_fields.get(str(part))
        if info is None:
            return ""
        annotation = info.annotation
        current = next(
            (a for a in getattr(annotation, "__args__", (annotation,))
             if isinstance(a, type) and issubclass(a, BaseModel)),
            annotation,
        )
    return "" if info is None else allowed_range(info)


def format_validation_error(error: ValidationError, model: type = Project) -> str:
    """One line per problem: ``field = value: what is wrong (allowed range)``."""
    lines = []
    for item in error.errors():
        loc = tuple(item["loc"])
        field = field_path(loc)
        msg = item["msg"].removeprefix("Value error, ")
        if item["type"] == "value_error" or not loc:
            lines.append(f"{field}: {msg}" if field else msg)
            continue
        value = item.get("input")
        limits = _limits(model, loc)
        shown = json.dumps(value) if not isinstance(value, dict | list) else "{…}"
        lines.append(f"{field} = {shown}: {msg}" + (f" ({limits})" if limits else ""))
    return "\n".join(lines)


def project_from_dict(data: Any, source: str = "project") -> Project:
    """Validate raw JSON data (after migrating it to the current schema)."""
    if not isinstance(data, dict):
        raise ProjectError(f"{source}: the file must hold a JSON object")
    version = data.get("schema_version")
    if not isinstance(version, int) or version < 1:
        raise ProjectError(
            f"{source}: schema_version = {json.dumps(version)}: must be a whole number "
            f"from 1 to {SCHEMA_VERSION}",
            "schema_version",
        )
    if version > SCHEMA_VERSION:
        raise ProjectError(
            f"{source}: schema_version = {version}: this AFC Studio reads up to "
            f"{SCHEMA_VERSION}; the file was written by a newer version",
            "schema_version",
        )
    data = migrate(data, version, source)
    try:
        return Project.model_validate(data)
    except ValidationError as exc:
        first = exc.errors()[0]["loc"] if exc.errors() else ()
        raise ProjectError(f"{source}: {format_validation_error(exc)}", field_path(tuple(first))) from None


def migrate(data: dict[str, Any], version: int, source: str = "project") -> dict[str, Any]:
    """The raw document of schema ``version`` raised to :data:`SCHEMA_VERSION`, one registered
    migration at a time (each sees its own version's layout)."""
    while version < SCHEMA_VERSION:
        step = MIGRATIONS.get(version)
        if step is None:
            raise ProjectError(
                f"{source}: schema_version = {version}: this AFC Studio has no migration from it "
                f"to {version + 1}", "schema_version")
        data = step(data)
        version += 1
        data["schema_version"] = version
    return data


def load_project(path: str | os.PathLike[str]) -> Project:
    """Read and validate a project file; raises :class:`ProjectError` naming what is wrong."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as exc:
        raise ProjectError(f"{path}: cannot read the file ({exc.strerror})") from None
    except UnicodeDecodeError:
        raise ProjectError(f"{path}: not a text file (an .afc project is JSON)") from None
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ProjectError(
            f"{path}: corrupt JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}"
        ) from None
    return project_from_dict(data, str(path))


def project_to_json(project: Project) -> str:
    """The file text of a project (stable key order, readable)."""
    return json.dumps(project.model_dump(mode="json"), indent=2, ensure_ascii=False) + "\n"


def save_project(project: Project, path: str | os.PathLike[str]) -> None:
    """Save atomically (temporary file in the same folder, then rename)."""
    atomic_write_text(path, project_to_json(project))
