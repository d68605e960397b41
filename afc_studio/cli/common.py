"""What the commands share: exit codes, the bad-input error, loading a project and running a
scenario with a progress bar on stderr. Heavy modules are imported inside the functions, so
``afc-studio --help`` stays quick."""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

EXIT_OK, EXIT_FAILURE, EXIT_BAD_INPUT = 0, 1, 2


class UsageError(Exception):
    """Bad input on the command line or in a file; exits with code 2."""


def load(path: Path) -> Any:
    """The project in ``path``; a file that cannot be used is a :class:`UsageError`."""
    from afc_studio.project import ProjectError, load_project

    try:
        return load_project(path)
    except ProjectError as exc:
        raise UsageError(str(exc)) from None


def check_output(path: Path) -> None:
    """An output file must go to an existing folder."""
    if not path.parent.is_dir():
        raise UsageError(f"--output {path}: the folder {path.parent} does not exist")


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
    project: Any, scenario: str | None, elements: int | None, quiet: bool, label: str = "{name}"
) -> tuple[Any, bool]:
    """Run one scenario with a progress bar on stderr: (the Simulation, whether it finished
    without a solver failure). Bad input raises :class:`UsageError`."""
    from afc_studio.engine.simulation import Simulation, SolverError

    try:
        sim = Simulation(project, scenario, elements)
    except (KeyError, ValueError) as exc:
        raise UsageError(str(exc).strip("'\"")) from None
    bar = ProgressBar(label.format(name=sim.scenario.name), not quiet)
    try:
        for _ in sim.run():
            bar.update(sim.progress, sim.simulated_time)
        bar.update(1.0, sim.simulated_time, force=True)
    except SolverError as exc:
        bar.close()
        print(f"afc-studio: {sim.scenario.name}: {exc}", file=sys.stderr)
        return sim, False
    bar.close()
    return sim, True
