"""The ``afc-studio`` command line: the GUI and every headless command.

One module per command in this package (``simulate``, ``export``, ``report``, ``design``,
``calibrate``, ``study``, ``catalog``, ``monitor``, ``examples``, ``gui``, ``warm``); each exposes
``register(subparsers)``, which adds its parser and sets ``handler`` to a function
``(args) -> int`` returning the exit code. This package sits on top of the layers: it
imports the others, none imports it. Handlers import heavy modules themselves, so
``afc-studio --help`` stays quick.

Exit codes: 0 success, 1 a failure while computing (the message says when and why),
2 bad input (the message names the field, its value and the allowed range). Outputs follow
:mod:`afc_studio.outputs` (checked before the run, written atomically); everything printed
goes through :class:`~afc_studio.cli.common.SafeStream`, so names from files cannot send
terminal escape sequences.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from afc_studio import __version__
from afc_studio.cli import (
    calibrate,
    catalog,
    design,
    examples,
    export,
    gui,
    monitor,
    report,
    simulate,
    study,
    warm,
)
from afc_studio.cli.common import EXIT_BAD_INPUT, EXIT_FAILURE, EXIT_OK, SafeStream, UsageError
from afc_studio.outputs import release_outputs

__all__ = ["EXIT_BAD_INPUT", "EXIT_FAILURE", "EXIT_OK", "UsageError", "build_parser", "main"]

# In the order `afc-studio --help` lists them.
COMMANDS = (simulate, export, report, design, calibrate, study, catalog, monitor, examples, gui,
            warm)


def build_parser() -> argparse.ArgumentParser:
    """The parser of every command; ``args.handler(args)`` runs the chosen one."""
    parser = argparse.ArgumentParser(
        prog="afc-studio",
        description="Design and dynamic analysis of armored face conveyor power trains. "
        "Without a command, opens the graphical application (optionally on PROJECT).",
    )
    parser.add_argument("--version", action="version", version=f"AFC Studio {__version__}")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for command in COMMANDS:
        command.register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line on ``argv`` (default ``sys.argv[1:]``); returns the exit code.
    Without a command, or with an existing project file as the first argument, it opens the
    GUI; any other first word that is not a command is an error (exit 2)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    streams = sys.stdout, sys.stderr
    sys.stdout, sys.stderr = SafeStream(sys.stdout), SafeStream(sys.stderr)
    try:
        return _main(argv)
    finally:
        release_outputs()  # the outputs claimed by the command's output policy
        sys.stdout, sys.stderr = streams


def _main(argv: list[str]) -> int:
    parser = build_parser()
    commands = list(parser._subparsers._group_actions[0].choices)  # type: ignore[union-attr]
    if argv and argv[0] not in commands and not argv[0].startswith("-"):
        if not Path(argv[0]).is_file():
            print(f"afc-studio: error: {argv[0]!r} is neither a command nor a project file; "
                  f"the commands are {', '.join(commands)} (afc-studio COMMAND --help), "
                  "or give an existing .afc file to open it in the GUI", file=sys.stderr)
            return EXIT_BAD_INPUT
        argv.insert(0, "gui")
    elif not argv:
        argv.insert(0, "gui")
    args = parser.parse_args(argv)
    try:
        return int(args.handler(args))
    except UsageError as exc:
        print(f"afc-studio: error: {exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        print("afc-studio: interrupted", file=sys.stderr)
        return EXIT_FAILURE
