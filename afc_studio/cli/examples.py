"""``afc-studio examples``: list the example projects that ship, with their drive layouts."""

from __future__ import annotations

import argparse
from typing import Any

from afc_studio.cli.common import EXIT_OK, load


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "examples",
        help="list the example projects that ship, with their layouts",
        description="Print one line per example project that ships with AFC Studio: its file, "
        "its drive layout (heads+tails) and its name. Copy a file to work on it.",
    )
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    from afc_studio import paths

    for path in paths.examples():
        project = load(path)
        print(f"{path}  {'{}+{}'.format(*project.layout)}  {project.name}")
    return EXIT_OK
