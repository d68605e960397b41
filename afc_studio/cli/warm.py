"""``afc-studio warm``: compile the simulation engine ahead of its first run."""

from __future__ import annotations

import argparse
import os
import sys
import time
from typing import Any

from afc_studio.cli.common import EXIT_FAILURE, EXIT_OK


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "warm",
        help="compile the simulation engine now, so that no run waits for it",
        description="Compile the engine's kernels into the compilation cache (the user data "
        "folder's, or NUMBA_CACHE_DIR). With --install, also into the installation's cache, "
        "which every new data folder starts from (make setup and the bundle build do this).",
    )
    parser.add_argument("--install", action="store_true",
                        help="also store the compiled code with the installation")
    parser.add_argument("--target", choices=("host", "generic"), default="host",
                        help="this machine's CPU (fastest) or any x86-64 CPU (what a bundle ships)")
    parser.add_argument("--quiet", action="store_true", help="print nothing on success")
    parser.set_defaults(handler=run)


def run(args: argparse.Namespace) -> int:
    if "numba" in sys.modules:
        print("afc-studio: warm must run before numba is imported (in a process of its own)",
              file=sys.stderr)
        return EXIT_FAILURE
    # The target is fixed before numba starts: configure() must not pick another one.
    if args.target == "generic":
        os.environ["NUMBA_CPU_NAME"] = "generic"
    else:
        import llvmlite.binding as llvm

        os.environ["NUMBA_CPU_NAME"] = llvm.get_host_cpu_name()  # what numba's default means
        os.environ.pop("NUMBA_CPU_FEATURES", None)
    from afc_studio.engine import cache
    from afc_studio.evaluate.online import compile_ahead

    started = time.perf_counter()
    runs = cache.compile_kernels()
    compile_ahead()
    folder = cache.user_cache_dir()
    try:
        cache.add_targets(folder, {cache.target()})
        if args.install:
            cache.publish(folder, cache.install_cache_dir())
            cache.prune_installed()
    except OSError as exc:
        print(f"afc-studio: warm: cannot store the compiled code: {exc}", file=sys.stderr)
        return EXIT_FAILURE
    if not args.quiet:
        where = f"{folder}" + (f" and {cache.install_cache_dir()}" if args.install else "")
        print(f"compiled the engine for {cache.target()} ({runs} variants, "
              f"{time.perf_counter() - started:.1f} s) into {where}")
    return EXIT_OK

