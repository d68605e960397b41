"""Numeric fields of the project document named by a path, read and written in its JSON form.

A path is dotted field names with list indices: ``friction.loaded.sliding``,
``drives[k].motor.rated_power_kW`` for the drive k (in the order of the project's drives:
the head drives, then the tail drives, as ``Project.drive_names`` names them), and
``drives[*]…`` for every drive at once (reading gives the first). The drives at one end turn
one sprocket shaft, so a sprocket field written for drive k is written for every drive at its
end (``drives[0].sprocket.pitch_radius_m`` of a 2+1 layout sets both head drives'). Values
are set in the JSON form (``project.model_dump(mode="json")``) so that the caller validates
the whole document once, after every value is in. Shared by calibrations and design studies.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

_PATH = re.compile(r"[A-Za-z_]\w*(?:\.[A-Za-z_]\w*|\[(?:\d+|\*)\])*")
_TOKEN = re.compile(r"([A-Za-z_]\w*)|\[(\d+|\*)\]")
ALL = -1  # the index "[*]"


class FieldPathError(ValueError):
    """A path that is malformed or that the document does not have."""


def parse_path(path: str) -> list[str | int]:
    """``drives[*].sprocket.r`` → ['drives', ALL, 'sprocket', 'r'] (``[k]`` gives k)."""
    if not _PATH.fullmatch(path):
        raise FieldPathError(f"path = {path!r}: not a field path like friction.loaded.sliding")
    return [
        name if name else (ALL if index == "*" else int(index))
        for name, index in _TOKEN.findall(path)
    ]


def targets(data: Any, tokens: Sequence[str | int], path: str) -> list[tuple[Any, str | int]]:
    """Every (container, key) the path reaches in the JSON data ([*] fans out)."""
    found: list[tuple[Any, str | int]] = [(None, "")]
    current: list[Any] = [data]
    for depth, token in enumerate(tokens):
        found, nxt = [], []
        for node in current:
            keys: list[str | int]
            if token == ALL:
                if not isinstance(node, list):
                    raise FieldPathError(f"path = {path!r}: [*] on a field that is not a list")
                keys = list(range(len(node)))
            else:
                keys = [token]
            for key in keys:
                ok = (isinstance(node, dict) and isinstance(key, str) and key in node) or (
                    isinstance(node, list) and isinstance(key, int) and 0 <= key < len(node)
                )
                if not ok:
                    shown = ".".join(str(t) for t in tokens[: depth + 1])
                    raise FieldPathError(f"path = {path!r}: the project has no {shown}")
                found.append((node, key))
                nxt.append(node[key])
        current = nxt
    return found


def get_value(data: Any, path: str) -> Any:
    """The JSON value at ``path`` (the first one with ``[*]``)."""
    node, key = targets(data, parse_path(path), path)[0]
    return node[key]


def write_targets(data: Any, path: str) -> list[tuple[Any, str | int]]:
    """Every (container, key) that writing at ``path`` sets: :func:`targets`, and for a
    sprocket field of drive k the same field of every other drive at its end (one shaft)."""
    tokens = parse_path(path)
    found = targets(data, tokens, path)
    k = tokens[1] if len(tokens) > 3 and tokens[0] == "drives" and tokens[2] == "sprocket" else ALL
    if k != ALL:
        drives = data["drives"]
        end = _end(drives[k])
        for j, drive in enumerate(drives):
            if j != k and _end(drive) == end:
                found += targets(data, ["drives", j, *tokens[2:]], path)
    return found


def _end(drive: Any) -> Any:
    """A JSON drive's end (a drive without one is a head drive, as the model's default)."""
    return drive.get("end", "head") if isinstance(drive, dict) else None


def set_value(data: Any, path: str, value: Any) -> None:
    """Write ``value`` at every place ``path`` reaches in the JSON data (see :func:`write_targets`)."""
    for node, key in write_targets(data, path):
        node[key] = value


def copy_along(data: Any, path: str) -> Any:
    """A copy of the JSON data in which every container ``path`` passes through is new and the
    rest is shared: writing at ``path`` in it leaves ``data`` as it was (cheaper than a deep
    copy of the whole document)."""
    tokens = parse_path(path)
    if len(tokens) > 3 and tokens[0] == "drives" and tokens[2] == "sprocket":
        tokens[1] = ALL  # the drives on its shaft are written too (write_targets)
    top = _shallow(data)
    current = [top]
    for token in tokens[:-1]:
        nxt = []
        for node in current:
            keys = range(len(node)) if token == ALL and isinstance(node, list) else [token]
            for key in keys:
                try:
                    node[key] = _shallow(node[key])
                except (KeyError, IndexError, TypeError):
                    continue  # get_value/set_value report the missing field
                nxt.append(node[key])
        current = nxt
    return top


def _shallow(value: Any) -> Any:
    return dict(value) if isinstance(value, dict) else list(value) if isinstance(value, list) else value


def set_number(data: Any, path: str, value: float) -> None:
    """Write a number in the field's own kind: a real as float, a whole-number field only a
    whole value, a yes/no field 0 or 1. Raises :class:`FieldPathError` otherwise."""
    current = get_value(data, path)
    if isinstance(current, bool):
        if value not in (0.0, 1.0):
            raise FieldPathError(f"{path} = {value:g}: a yes/no field takes 0 or 1")
        set_value(data, path, bool(value))
    elif isinstance(current, int):
        if float(value) != round(value):
            raise FieldPathError(f"{path} = {value:g}: a whole-number field")
        set_value(data, path, round(value))
    elif isinstance(current, float):
        set_value(data, path, float(value))
    else:
        raise FieldPathError(f"path = {path!r}: {current!r} is not a number")
