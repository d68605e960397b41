"""Loading and saving ``.afc`` project files: validated on the way in, atomic on the way out.

A file is read only if it is a regular file (not a folder, FIFO or device) of at most
:data:`MAX_FILE_BYTES`, UTF-8 JSON nested at most :data:`MAX_DEPTH` deep; it is validated whole
(strict types, required sections, ranges and cross-field checks) before anything uses it, so a
bad file is reported and never half-loaded.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Callable
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from afc_studio.atomic import atomic_write_text
from afc_studio.files_policy import InputError, read_text, too_deep
from afc_studio.project.model import (
    SCHEMA_VERSION,
    Conveyor,
    Discretisation,
    Project,
    allowed_range,
    missing_in_document,
)
from afc_studio.project.positions import position_of

# A project is tens of kilobytes; larger files are refused before reading (/dev/zero is endless).
MAX_FILE_BYTES = 20_000_000
# The deepest a project nests is about 6 (drives → motor → dq); deeper is not a project.
MAX_DEPTH = 32
# A cross-field message that starts with the field it blames: ``rated_speed_rpm = 1600: …``.
_BLAMED = re.compile(r"^([A-Za-z_][\w.\[\]]*) = ")

# Migrations take the raw JSON of version k and return version k + 1; every version below
# SCHEMA_VERSION needs one (tests/project/test_migrations.py checks the registry).
MIGRATIONS: dict[int, Callable[[dict[str, Any]], dict[str, Any]]] = {}


class MigrationError(ValueError):
    """A part of an older file that its migration cannot read; ``field`` names it."""

    def __init__(self, message: str, field: str) -> None:
        super().__init__(message)
        self.field = field


def _whole(value: Any) -> bool:
    return isinstance(value, int) and not isinstance(value, bool)


def _section(data: dict[str, Any], name: str, kind: type = dict) -> Any:
    """The section ``name`` of an older file, of JSON type ``kind`` (empty when absent)."""
    section = data.get(name, kind())
    if not isinstance(section, kind):
        raise MigrationError(f"{name} = {json.dumps(section)[:60]}: must be a JSON "
                             f"{'object' if kind is dict else 'array'}", name)
    return section


def _jam_volume_to_position(data: dict[str, Any]) -> dict[str, Any]:
    """Schema 1 → 2: a jam was a control volume (1-based) of the file's n; it becomes the place
    of that volume on the loop (run and metres from the head), so it stays put for any n."""
    jams = [(k, s["jam"]) for k, s in enumerate(_section(data, "scenarios", list))
            if isinstance(s, dict) and isinstance(s.get("jam"), dict) and "element" in s["jam"]]
    if not jams:
        return data
    n, centre = _jam_frame(data)
    for k, jam in jams:
        element = jam.pop("element")
        if not _whole(element) or not 1 <= element <= n:
            raise MigrationError(
                f"scenarios[{k}].jam.element = {json.dumps(element)[:60]}: must be a whole number "
                f"from 1 to discretisation.elements = {n} (schema 1's jammed volume)",
                f"scenarios[{k}].jam.element")
        run, from_head = position_of(element - 1, n, float(centre))
        jam["run"], jam["position_m"] = run, round(from_head, 6)
    return data


def _jam_frame(data: dict[str, Any]) -> tuple[int, float]:
    """(n, centre distance in m) of a schema-1 file, which placed its jams by them."""
    n = _section(data, "discretisation").get("elements", Discretisation().elements)
    centre = _section(data, "conveyor").get(
        "sprocket_centre_distance_m", Conveyor().sprocket_centre_distance_m
    )
    if not _whole(n) or not 8 <= n <= 2000 or n % 2:
        raise MigrationError(f"discretisation.elements = {json.dumps(n)[:60]}: must be an even whole "
                             "number from 8 to 2000 (schema 1 places its jams by it)",
                             "discretisation.elements")
    if not isinstance(centre, int | float) or isinstance(centre, bool) or not 0 < centre <= 1e5:
        raise MigrationError(f"conveyor.sprocket_centre_distance_m = {json.dumps(centre)[:60]}: must "
                             "be a number above 0 m and at most 1e5 m (schema 1 places its jams by it)",
                             "conveyor.sprocket_centre_distance_m")
    return n, float(centre)


MIGRATIONS[1] = _jam_volume_to_position


def _drive_ends(data: dict[str, Any]) -> dict[str, Any]:
    """Schema 2 → 3: the two drives were the head's and the tail's by their place in the list;
    each drive now names its end (any number of drives at each end)."""
    drives = _section(data, "drives", list)
    for k, drive in enumerate(drives):
        if not isinstance(drive, dict):
            raise MigrationError(f"drives[{k}] = {json.dumps(drive)[:60]}: must be a JSON object "
                                 "(a drive)", f"drives[{k}]")
    if len(drives) > 2:
        raise MigrationError(f"drives: schema 2 has a head and a tail drive, the file {len(drives)}",
                             "drives")
    for drive, end in zip(drives, ("head", "tail"), strict=False):
        drive.setdefault("end", end)
    return data


MIGRATIONS[2] = _drive_ends


def _couplers_keep_constant_fill(data: dict[str, Any]) -> dict[str, Any]:
    """Schema 3 → 4: a coupler may carry a fill control and a flow time constant; a file of
    schema 3 has neither, so each of its couplers stays a constant-fill coupler with the
    static curve (stated explicitly, so the file reads the same in any later default)."""
    for drive in data.get("drives", []) if isinstance(data.get("drives"), list) else []:
        coupler = drive.get("coupler") if isinstance(drive, dict) else None
        if isinstance(coupler, dict):
            coupler.setdefault("control", None)
            coupler.setdefault("flow_time_constant_s", 0.0)
    return data


MIGRATIONS[3] = _couplers_keep_constant_fill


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


def _joined(field: str, msg: str) -> str:
    """A cross-field message under the part it came from: ``drives[0].motor`` and
    ``rated_speed_rpm = 1600: …`` make ``drives[0].motor.rated_speed_rpm = 1600: …``."""
    if blamed := _BLAMED.match(msg):
        name = blamed.group(1)
        if field == name or field.endswith(f".{name}"):  # a field's own check names it too
            return field + msg[len(name):]
        return f"{field}.{msg}" if field else msg
    return f"{field}: {msg}" if field else msg


def blamed_field(line: str) -> str:
    """The field path a formatted problem line starts with (empty if none)."""
    match = re.match(r"^([A-Za-z_][\w.\[\]]*)(?: = |: )", line)
    return match.group(1) if match else ""


def format_validation_error(error: ValidationError, model: type = Project) -> str:
    """One line per problem: ``field = value: what is wrong (allowed range)``."""
    lines = []
    for item in error.errors():
        loc = tuple(item["loc"])
        field = field_path(loc)
        msg = item["msg"].removeprefix("Value error, ")
        if item["type"] == "value_error" or not loc:
            lines.append(_joined(field, msg))
            continue
        if item["type"] == "missing":
            lines.append(f"{field}: is required")
            continue
        value = item.get("input")
        limits = _limits(model, loc)
        shown = "{…}" if isinstance(value, dict) else "[…]" if isinstance(value, list | tuple) else (
            json.dumps(value[:60] + "…" if isinstance(value, str) and len(value) > 60 else value))
        lines.append(f"{field} = {shown}: {msg}" + (f" ({limits})" if limits else ""))
    return "\n".join(lines)


def project_from_dict(data: Any, source: str = "project") -> Project:
    """Validate raw JSON data (after migrating it to the current schema)."""
    if not isinstance(data, dict):
        raise ProjectError(f"{source}: the file must hold a JSON object")
    version = data.get("schema_version")
    if not isinstance(version, int) or isinstance(version, bool) or version < 1:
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
    if missing := missing_in_document(data):
        raise ProjectError(
            "\n".join(f"{source}: {path}: is required (a project file states its physics; "
                      "nothing is filled in)" for path in missing), missing[0])
    try:
        return Project.model_validate(data)
    except ValidationError as exc:
        text = format_validation_error(exc)
        lines = text.splitlines() or [""]
        raise ProjectError("\n".join(f"{source}: {line}" for line in lines),
                           blamed_field(lines[0])) from None


def migrate(data: dict[str, Any], version: int, source: str = "project") -> dict[str, Any]:
    """The raw document of schema ``version`` raised to :data:`SCHEMA_VERSION`, one registered
    migration at a time (each sees its own version's layout)."""
    while version < SCHEMA_VERSION:
        step = MIGRATIONS.get(version)
        if step is None:
            raise ProjectError(
                f"{source}: schema_version = {version}: this AFC Studio has no migration from it "
                f"to {version + 1}", "schema_version")
        try:
            data = step(data)
        except MigrationError as exc:
            raise ProjectError(f"{source}: schema {version}: {exc}", exc.field) from None
        version += 1
        data["schema_version"] = version
    return data


def _read_text(path: Path) -> str:
    """The UTF-8 text of a regular file of at most :data:`MAX_FILE_BYTES` (the input policy
    of :mod:`afc_studio.files_policy`); ProjectError if not."""
    try:
        return read_text(path, "a project file", MAX_FILE_BYTES)
    except InputError as exc:
        raise ProjectError(str(exc)) from None


def _too_deep(data: Any) -> str | None:
    """The path of a place nested deeper than :data:`MAX_DEPTH` (``""`` for the top), or None."""
    loc = too_deep(data, MAX_DEPTH)
    return None if loc is None else field_path(loc[:4]) + ("…" if len(loc) > 4 else "")


def load_project(path: str | os.PathLike[str]) -> Project:
    """Read and validate a project file; raises :class:`ProjectError` naming what is wrong."""
    path = Path(path)
    text = _read_text(path)
    where: str | None = ""  # too deep for the parser itself
    try:
        data = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ProjectError(
            f"{path}: corrupt JSON at line {exc.lineno}, column {exc.colno}: {exc.msg}"
        ) from None
    except RecursionError:
        data = None
    else:
        where = _too_deep(data)
    if where is not None:
        field = where.rstrip("…") or "(top level)"
        raise ProjectError(f"{path}: {where or 'the document'}: the JSON nests deeper than "
                           f"{MAX_DEPTH} levels; a project nests about 6", field)
    return project_from_dict(data, str(path))


def project_to_json(project: Project) -> str:
    """The file text of a project (stable key order, readable)."""
    return json.dumps(project.model_dump(mode="json"), indent=2, ensure_ascii=False) + "\n"


def save_project(project: Project, path: str | os.PathLike[str]) -> None:
    """Save atomically (temporary file in the same folder, then rename)."""
    atomic_write_text(path, project_to_json(project))
