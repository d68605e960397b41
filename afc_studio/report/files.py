"""File names made from user text (a project's name) that every platform accepts."""

from __future__ import annotations

import re
import unicodedata

# Windows refuses these names with any extension; POSIX refuses only "/" and NUL.
RESERVED = {"CON", "PRN", "AUX", "NUL", *(f"{port}{i}" for port in ("COM", "LPT") for i in range(1, 10))}
MAX_STEM = 100  # characters; leaves room for a folder and an extension under common limits


def safe_file_stem(name: str, fallback: str = "project") -> str:
    """``name`` as a file name without extension: path separators, characters Windows
    reserves (``<>:"/\\|?*``) and control characters become "-", runs of them one, no leading
    or trailing dots, dashes or spaces, no device name (``CON``…), at most 100 characters;
    ``fallback`` when nothing is left. Letters of any script (Chinese too) are kept."""
    text = unicodedata.normalize("NFC", name)
    text = "".join("-" if unicodedata.category(c).startswith("C") else c for c in text)
    text = re.sub(r'[<>:"/\\|?*]+', "-", text)
    text = re.sub(r"-{2,}", "-", text).strip(" .-")[:MAX_STEM].rstrip(" .-")
    if not text:
        return fallback
    if text.split(".")[0].upper() in RESERVED:
        text = f"{text}-{fallback}"
    return text
