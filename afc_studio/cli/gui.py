"""``afc-studio gui [PROJECT]``: the graphical application."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "gui",
        help="open the graphical application (the default without a command)",
        description="Open AFC Studio's window on PROJECT, or on the SGZ1000/2000 example project.",
    )
    parser.add_argument("project", nargs="?", type=Path, help="project file (.afc) to open")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from afc_studio.qt.app import run_gui

    return run_gui(args.project)
