"""First start: the simulation engine compiled in the background while the window is idle.

On a machine whose compilation cache lacks the engine (or holds only the generic x86-64 code a
bundle ships), ``afc-studio warm`` runs in a process of its own, on the task runner, with a
message in the status bar: the window never waits for it, and the first run that follows (or
the next start, for this CPU's faster code) loads instead of compiling.
"""

from __future__ import annotations

import subprocess
import sys

from PySide6.QtCore import QObject, QTimer
from PySide6.QtWidgets import QStatusBar

from afc_studio.qt.tasks import TaskRunner, TaskState

IDLE_DELAY_MS = 1500  # after the first window is up and its first events are handled
POLL_S = 0.2


def warm_command() -> list[str]:
    """The command that compiles the engine: this program's ``warm`` (frozen or not)."""
    if getattr(sys, "frozen", False):
        return [sys.executable, "warm", "--quiet"]
    return [sys.executable, "-m", "afc_studio", "warm", "--quiet"]


def compile_engine(state: TaskState, command: list[str]) -> bool:
    """Run ``command`` until it ends (True) or the task is cancelled (False, process ended)."""
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    while process.poll() is None:
        if state.wait(POLL_S):
            process.terminate()
            process.wait()
            return False
    if process.returncode != 0:
        error = process.stderr.read() if process.stderr is not None else ""
        raise OSError(f"compiling the engine failed: {error.strip()[-500:]}")
    return True


class EngineWarmer(QObject):
    """Starts the compilation once the window is idle, if it would spare a later wait."""

    def __init__(self, status_bar: QStatusBar, parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._status_bar = status_bar
        self.runner = TaskRunner("engine-warm", self)
        self.runner.finished.connect(self._finished)
        self.runner.failed.connect(lambda message: self._status_bar.showMessage(message, 8000))
        self._timer = QTimer(self)
        self._timer.setSingleShot(True)
        self._timer.timeout.connect(self.start)

    def start_when_idle(self, delay_ms: int = IDLE_DELAY_MS) -> None:
        self._timer.start(delay_ms)

    def start(self) -> bool:
        """Start compiling when the cache needs it; whether it started."""
        from afc_studio.engine import cache  # configures numba's cache; imports no numba

        if self.runner.running or not cache.needs_warm():
            return False
        self._status_bar.showMessage(
            self.tr("Preparing the simulation engine (compiled once, in the background)…"))
        self.runner.start(compile_engine, warm_command())
        return True

    def _finished(self, done: bool) -> None:
        if done:
            self._status_bar.showMessage(self.tr("The simulation engine is ready."), 5000)

    def shutdown(self) -> None:
        self._timer.stop()
        self.runner.shutdown()
