"""The input policy every file a command or the GUI reads follows (projects, measured files,
result stores, sidecars, catalog files), and the formula quoting of every CSV written.

A file is read only when it is a regular file (a folder, FIFO, device or socket is refused
before it is opened: a FIFO would wait for ever, ``/dev/zero`` never ends) of at most the
caller's size limit, and text only when it decodes. A path that a *received* file names (a
calibration's measured file, written in a project) is resolved inside the folder of that file
and refused when it is absolute or leaves it (``../``, or a symbolic link pointing out): a
project from someone else reaches nothing but its own folder. The user's own choice on the
command line or in a dialog is not so confined.

Errors are :class:`InputError`: the message names the file and what is wrong with it, never
the file's content (a line of an unexpected file is not echoed to a terminal or a log).

This module imports no layer of the application, so every layer may use it.
"""

from __future__ import annotations

import os
import stat
from pathlib import Path
from typing import Any

# Leading characters that make a spreadsheet evaluate a cell (OWASP "CSV injection"), and the
# quote that neutralises them.
FORMULA_STARTS = ("=", "+", "-", "@", "\t", "\r")
_QUOTE = "'"


class InputError(ValueError):
    """A file that may not or cannot be read; the message names it (``path``) and the reason."""

    def __init__(self, message: str, path: str | os.PathLike[str] = "") -> None:
        super().__init__(message)
        self.path = Path(path) if path else None


def kind_of(mode: int) -> str:
    """What a file of ``mode`` (``st_mode``) is, in words: ``a folder``, ``a FIFO`` …"""
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "a device or other special file"


def check_regular(path: Path, what: str, max_bytes: int) -> int:
    """The size in bytes of ``path`` when it is a regular file of at most ``max_bytes``;
    :class:`InputError` naming it and ``what`` it should be otherwise (it is not opened)."""
    try:
        info = path.stat()
    except OSError as exc:
        raise InputError(f"{path}: cannot read the file ({exc.strerror})", path) from None
    if not stat.S_ISREG(info.st_mode):
        raise InputError(f"{path}: cannot read the file: it is {kind_of(info.st_mode)}, not {what}",
                         path)
    if info.st_size > max_bytes:
        raise InputError(f"{path}: the file is {_megabytes(info.st_size)}, larger than "
                         f"{_megabytes(max_bytes)}; {what} is far smaller, is it the right file?",
                         path)
    return int(info.st_size)


def _megabytes(size: int) -> str:
    return f"{size / 1e6:.0f} MB" if size >= 1_000_000 else f"{size} bytes"


def read_bytes(path: str | os.PathLike[str], what: str, max_bytes: int) -> bytes:
    """The bytes of a regular file of at most ``max_bytes`` (``what`` it should be, for the
    message: ``a measured file``); :class:`InputError` otherwise. The file is opened without
    blocking (a FIFO swapped in after the check does not hang) and read at most one byte over
    the limit (a file growing while read is refused too)."""
    path = Path(path)
    check_regular(path, what, max_bytes)
    try:
        fd = os.open(path, os.O_RDONLY | getattr(os, "O_NONBLOCK", 0))
        with os.fdopen(fd, "rb") as handle:
            if not stat.S_ISREG(os.fstat(handle.fileno()).st_mode):
                raise InputError(f"{path}: cannot read the file: it is no longer a regular file",
                                 path)
            raw = handle.read(max_bytes + 1)
    except OSError as exc:
        raise InputError(f"{path}: cannot read the file ({exc.strerror})", path) from None
    if len(raw) > max_bytes:
        raise InputError(f"{path}: the file is larger than {_megabytes(max_bytes)}", path)
    return raw


def decode_text(raw: bytes, path: str | os.PathLike[str], what: str) -> str:
    """``raw`` as UTF-8 (a byte-order mark dropped); :class:`InputError` naming the file, the
    byte and its line (not the text around it) when it is not."""
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise InputError(f"{path}: not a text file ({what} is UTF-8 text; byte {exc.start} on "
                         f"line {line} is not UTF-8: save the file as UTF-8)", path) from None


def read_text(path: str | os.PathLike[str], what: str, max_bytes: int) -> str:
    """The UTF-8 text of a regular file of at most ``max_bytes`` (see :func:`read_bytes`)."""
    return decode_text(read_bytes(path, what, max_bytes), path, what)


def inside(folder: str | os.PathLike[str], named: str, what: str) -> Path:
    """The file ``named`` by a received document, resolved inside ``folder`` (the document's
    own folder). :class:`InputError` when it is absolute, empty, or leads out of the folder
    (``..`` or a symbolic link pointing out): such a file is not read, whatever it is."""
    base = Path(folder).resolve()
    if not named or not named.strip():
        raise InputError(f"{what} = {named!r}: give a file name relative to the folder {base}")
    if any(ord(c) < 32 or ord(c) == 127 for c in named):
        raise InputError(f"{what} = {named!r}: a file name holds no control characters")
    relative = Path(named)
    if relative.is_absolute() or relative.drive or named.startswith(("/", "\\")):
        raise InputError(f"{what} = {named!r}: an absolute path; a file a project names must lie "
                         f"in the project's folder {base}, given relative to it", named)
    target = (base / relative).resolve()
    if target != base and base not in target.parents:
        raise InputError(f"{what} = {named!r}: leads out of the project's folder {base}; a file "
                         "a project names must lie inside it (copy the file there)", named)
    return target


def too_deep(data: Any, max_depth: int) -> tuple[int | str, ...] | None:
    """The location of a place in JSON-like ``data`` nested deeper than ``max_depth``, or
    None; without recursion (a hostile document does not exhaust the stack)."""
    stack: list[tuple[Any, tuple[int | str, ...]]] = [(data, ())]
    while stack:
        item, loc = stack.pop()
        if len(loc) >= max_depth and isinstance(item, dict | list):
            return loc
        if isinstance(item, dict):
            stack.extend((child, (*loc, str(key))) for key, child in item.items())
        elif isinstance(item, list):
            stack.extend((child, (*loc, k)) for k, child in enumerate(item))
    return None


def neutralise(text: str) -> str:
    """A text cell as written to CSV: a leading ``'`` if a spreadsheet would take it for a formula."""
    return _QUOTE + text if text.startswith((*FORMULA_STARTS, _QUOTE)) else text


def unneutralise(cell: str) -> str:
    """The text :func:`neutralise` was given (a hand-typed ``'abc`` stays as it is)."""
    return cell[1:] if cell.startswith(_QUOTE) and cell[1:].startswith((*FORMULA_STARTS, _QUOTE)) else cell
