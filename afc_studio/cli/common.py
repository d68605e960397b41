"""What the commands share: exit codes, the bad-input error, loading a project, the output
policy (:mod:`afc_studio.outputs`) and running a scenario with a progress bar on stderr.
Heavy modules are imported inside the functions, so ``afc-studio --help`` stays quick."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from afc_studio.outputs import OutputError, check_outputs, claim_outputs, write_error

if TYPE_CHECKING:
    from afc_studio.project.model import Project

EXIT_OK, EXIT_FAILURE, EXIT_BAD_INPUT = 0, 1, 2


class UsageError(Exception):
    """Bad input on the command line or in a file; exits with code 2."""


def check_paths(outputs: Mapping[str, Path | None], inputs: tuple[Path, ...] = ()) -> None:
    """The output policy before anything is computed: each output (option → path) writable,
    none an input or another output, none being written by another process (each is claimed
    until the command ends); else a :class:`UsageError` naming both."""
    try:
        check_outputs(outputs, with_sidecars(inputs))
        claim_outputs(outputs)
    except OutputError as exc:
        raise UsageError(str(exc)) from None


# The files beside a project ``NAME.afc`` that hold its kept runs (afc_studio.qt.run_store).
SIDECAR_SUFFIXES = (".runs.h5", ".runs.npz")


def with_sidecars(inputs: tuple[Path, ...]) -> list[Path]:
    """The inputs and, for each project among them, the sidecars that hold its runs: inputs
    too, which no output may overwrite."""
    return [*inputs, *(path.with_name(path.stem + suffix) for path in inputs
                       if path.suffix.lower() == ".afc" for suffix in SIDECAR_SUFFIXES)]


def write_output(label: str, path: Path, write: Callable[[], None]) -> int:
    """Run ``write()`` for the output ``label`` at ``path``; an ``OSError`` is reported on
    stderr as the policy says and gives its exit code (1 disk full, 2 bad path), so that
    the caller goes on with its other outputs. Returns 0 when written."""
    try:
        write()
    except OSError as exc:
        error = write_error(label, path, exc)
        print(f"afc-studio: {error}", file=sys.stderr)
        return error.code
    return EXIT_OK


def load(path: Path) -> Any:
    """The project in ``path``; a file that cannot be used is a :class:`UsageError`."""
    from afc_studio.project import ProjectError, load_project

    try:
        return load_project(path)
    except ProjectError as exc:
        raise UsageError(str(exc)) from None


class ProgressBar:
    """A one-line progress bar on stderr, redrawn at most 10 times a second."""

    def __init__(self, label: str, enabled: bool) -> None:
        self.label, self.enabled, self._last = label, enabled, 0.0

    def update(self, fraction: float, simulated: float, force: bool = False) -> None:
        """Redraw for ``fraction`` (0 to 1) of the run done, ``simulated`` seconds of it."""
        now = time.monotonic()
        if not self.enabled or (not force and now - self._last < 0.1):
            return
        self._last = now
        filled = int(30 * fraction)
        sys.stderr.write(
            f"\r{self.label} [{'#' * filled}{'.' * (30 - filled)}] {100 * fraction:5.1f} %"
            f"  t = {simulated:7.2f} s"
        )
        sys.stderr.flush()

    def close(self) -> None:
        if self.enabled:
            sys.stderr.write("\n")


def run_with_progress(
    project: Any, scenario: str | None, elements: int | None, quiet: bool, label: str = "{name}",
    store: Path | None = None, on_chunk: Callable[[Any, Any], object] | None = None,
    history: bool = True,
) -> tuple[Any, bool]:
    """Run one scenario with a progress bar on stderr: (the Simulation, whether it finished
    without a solver failure or Ctrl-C; its result holds what was computed either way). Bad
    input and a run beyond the run guard's limits raise :class:`UsageError`. With ``store``
    the run streams to that result store (one that cannot be written stops the run: see
    :meth:`Simulation.store_failed`); ``on_chunk(sim, chunk)`` sees each chunk as it comes;
    without ``history`` (and without a store) the run keeps none: ``on_chunk`` is all there is."""
    from afc_studio.engine.guard import CONFIRM_WALL_TIME_S
    from afc_studio.engine.simulation import Simulation, SolverError

    try:
        sim = Simulation(project, scenario, elements, store=store, history=history)
    except (KeyError, ValueError) as exc:
        raise UsageError(str(exc).strip("'\"")) from None
    if sim.estimate.wall_time_s > CONFIRM_WALL_TIME_S and not quiet:
        print(f"afc-studio: {sim.scenario.name}: a long run: {sim.estimate.describe()}",
              file=sys.stderr)
    bar = ProgressBar(label.format(name=sim.scenario.name), not quiet)
    try:
        for chunk in sim.run(lambda: bar.update(sim.progress, sim.simulated_time)):
            if on_chunk is not None:
                on_chunk(sim, chunk)
        bar.update(1.0, sim.simulated_time, force=True)
    except SolverError as exc:
        bar.close()
        print(f"afc-studio: {sim.scenario.name}: {exc}", file=sys.stderr)
        return sim, False
    except OSError as exc:  # the store could not be written: the caller reports it
        if store is None:
            raise
        bar.close()
        sim.store_failed(exc)
        return sim, False
    except KeyboardInterrupt:
        bar.close()
        sim.interrupted("interrupted (Ctrl-C)")
        print(f"afc-studio: {sim.scenario.name}: {sim.message}; writing what was computed",
              file=sys.stderr)
        return sim, False
    bar.close()
    return sim, True


# Control characters (C0 but tab, newline and carriage return; DEL; C1) and the Unicode
# bidirectional controls: a name from a file holding them could rewrite the terminal.
_UNSAFE = {c for c in range(0x20) if c not in (9, 10, 13)} | set(range(0x7F, 0xA0)) \
    | set(range(0x202A, 0x202F)) | set(range(0x2066, 0x206A))
_ESCAPES = {c: f"\\u{c:04x}" for c in _UNSAFE}


def printable(text: str) -> str:
    """``text`` with control characters written as ``\\uXXXX`` (also valid inside JSON)."""
    return text.translate(_ESCAPES)


class SafeStream:
    """A text stream that escapes control characters (:func:`printable`) on their way to
    the terminal; everything else is the wrapped stream's."""

    def __init__(self, stream: Any) -> None:
        self._stream = stream

    def write(self, text: str) -> int:
        return int(self._stream.write(printable(text)))

    def __getattr__(self, name: str) -> Any:
        return getattr(self._stream, name)


def open_runs(paths: Sequence[Path], project: Project, option: str = "--run") -> dict[str, Any]:
    """The result stores ``paths`` (the files named on the command line, nothing else) opened
    as runs of ``project``, by the name stage 3 gives them (``recorded: NAME`` …). A file that
    is not a complete store, or whose drives or volumes are not the project's, is bad input
    (exit 2) naming the file and what differs."""
    from afc_studio.evaluate.stored import open_stored_run, stored_run_name

    runs: dict[str, Any] = {}
    for path in paths:
        try:
            result = open_stored_run(path, project)
        except ValueError as exc:  # StoreError, StoredRunError: the file named
            raise UsageError(f"{option}: {exc}") from None
        runs[stored_run_name(path, result.meta)] = result
    return runs
