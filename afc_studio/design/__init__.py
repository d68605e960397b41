"""Preliminary design (section 1 of the model) and component selection. No Qt.

The names below load on first use, so the command line's ``--help`` stays quick.
"""

from __future__ import annotations

import importlib
from typing import Any

_EXPORTS = {
    **dict.fromkeys(("DesignError", "RunSplit", "drive_split"), "afc_studio.design.physics"),
    **dict.fromkeys(("DesignResult", "preliminary_design"), "afc_studio.design.preliminary"),
    **dict.fromkeys(("Check", "design_checks"), "afc_studio.design.checks"),
    **dict.fromkeys(("Settled", "settle_selection"), "afc_studio.design.settle"),
    **dict.fromkeys(("Pick", "Selection", "SelectionError", "apply_selection", "select_components"),
                    "afc_studio.design.selection"),
}
__all__ = sorted(_EXPORTS)


def __getattr__(name: str) -> Any:
    if name not in _EXPORTS:
        raise AttributeError(f"module 'afc_studio.design' has no attribute {name!r}")
    return getattr(importlib.import_module(_EXPORTS[name]), name)
