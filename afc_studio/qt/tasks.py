"""One task runner for every long job of the GUI (simulation, report; calibration next).

After napari's ``GeneratorWorker`` and Orange's ``ConcurrentMixin``: a task is a function
``task(state, *args)`` run on a QThread of its own. If it returns a generator, each value the
generator yields is a partial result (``yielded``), and its ``return`` value is the result;
otherwise the function's return value is the result. The task reports ``progress`` through
``state.set_progress(fraction, text)`` and may poll ``state.cancelled``; a generator is also
stopped at its next ``yield`` by :class:`TaskCancelled` thrown into it (it may catch it and
return what it has, which ``cancelled`` then carries).

A :class:`TaskRunner` runs one task at a time: starting a task cancels the one before, whose
signals are dropped from then on, so nothing of a superseded task reaches the GUI.

Python's garbage collector does not run on the task threads (``app.create_application``
collects on a GUI-thread timer): a cycle of Qt objects collected here deadlocked the GUI.
"""

from __future__ import annotations

import inspect
import threading
import traceback
from collections.abc import Callable, Generator
from typing import Any

from PySide6.QtCore import QObject, QThread, Signal, Slot

# Failures a task reports by their message alone; anything else is a bug: its traceback is shown.
EXPECTED_ERRORS: tuple[type[Exception], ...] = (OSError, ValueError, KeyError)


class TaskCancelled(Exception):  # noqa: N818 (a request, not an error)
    """Thrown into a task's generator at its ``yield`` when the task is cancelled."""


class TaskState:
    """The running task's side of the runner: progress out, cancellation in (thread-safe)."""

    def __init__(self, emit_progress: Callable[[float, str], None]) -> None:
        self._cancel = threading.Event()
        self._emit_progress = emit_progress

    @property
    def cancelled(self) -> bool:
        return self._cancel.is_set()

    def cancel(self) -> None:
        self._cancel.set()

    def set_progress(self, fraction: float, text: str = "") -> None:
        """Report progress: ``fraction`` 0…1 done and what is being done."""
        self._emit_progress(fraction, text)

    def wait(self, seconds: float) -> bool:
        """Sleep up to ``seconds`` s, woken by a cancel; whether the task was cancelled."""
        return self._cancel.wait(seconds)


class _Worker(QObject):
    """Runs one task on its thread; its signals are queued to the runner on the GUI thread."""

    yielded = Signal(int, object)
    progress = Signal(int, float, str)
    finished = Signal(int, object)
    failed = Signal(int, str)
    cancelled = Signal(int, object)

    def __init__(self, task_id: int, function: Callable[..., Any], args: tuple[Any, ...]) -> None:
        super().__init__()
        self.task_id = task_id
        self.state = TaskState(lambda f, text: self.progress.emit(self.task_id, f, text))
        self._function, self._args = function, args

    @Slot()
    def run(self) -> None:
        try:
            value = self._function(self.state, *self._args)
            if inspect.isgenerator(value):
                value = self._drain(value)
        except TaskCancelled:
            self.cancelled.emit(self.task_id, None)
        except EXPECTED_ERRORS as exc:
            self.failed.emit(self.task_id, str(exc).strip("'\""))
        except Exception:  # a bug in a task must reach the user, not end the thread silently
            self.failed.emit(self.task_id, traceback.format_exc(limit=6))
        else:
            signal = self.cancelled if self.state.cancelled else self.finished
            signal.emit(self.task_id, value)

    def _drain(self, generator: Generator[Any, None, Any]) -> Any:
        """Relay the generator's values; its return value (StopIteration's) is the result."""
        try:
            item = next(generator)
            while True:
                self.yielded.emit(self.task_id, item)
                item = generator.throw(TaskCancelled()) if self.state.cancelled else next(generator)
        except StopIteration as stop:
            return stop.value


class TaskRunner(QObject):
    """Runs tasks one at a time, each on its own QThread; starting one cancels the one before.

    Signals (on the GUI thread, of the current task only): ``started(int)`` its id,
    ``yielded(object)`` a partial result, ``progress(float, str)``, ``finished(object)`` the
    result, ``failed(str)`` the message, ``cancelled(object)`` what a cancelled task returned
    (None if nothing).
    """

    started = Signal(int)
    yielded = Signal(object)
    progress = Signal(float, str)
    finished = Signal(object)
    failed = Signal(str)
    cancelled = Signal(object)

    def __init__(self, name: str = "task", parent: QObject | None = None) -> None:
        super().__init__(parent)
        self._name = name
        self._next_id = 0
        self._current: _Worker | None = None
        self._threads: dict[int, tuple[QThread, _Worker]] = {}

    @property
    def running(self) -> bool:
        return self._current is not None

    @property
    def current_id(self) -> int | None:
        return self._current.task_id if self._current is not None else None

    def start(self, function: Callable[..., Any], *args: Any) -> int:
        """Run ``function(state, *args)`` on a new thread, superseding the current task; its id."""
        self.cancel()
        self._current = None
        self._next_id += 1
        worker = _Worker(self._next_id, function, args)
        thread = QThread()
        thread.setObjectName(f"{self._name}-{self._next_id}")
        worker.moveToThread(thread)
        thread.started.connect(worker.run)
        worker.yielded.connect(self._on_yielded)
        worker.progress.connect(self._on_progress)
        worker.finished.connect(self._on_finished)
        worker.failed.connect(self._on_failed)
        worker.cancelled.connect(self._on_cancelled)
        self._threads[worker.task_id] = (thread, worker)
        self._current = worker
        thread.start()
        self.started.emit(worker.task_id)
        return worker.task_id

    def cancel(self) -> None:
        """Ask the current task to stop; its ``cancelled`` signal follows."""
        if self._current is not None:
            self._current.state.cancel()

    def shutdown(self, timeout_ms: int = 5000) -> None:
        """Cancel every task and wait for the threads (at window close)."""
        for thread, worker in list(self._threads.values()):
            worker.state.cancel()
            thread.quit()
            thread.wait(timeout_ms)
        self._threads.clear()
        self._current = None

    def _is_current(self, task_id: int) -> bool:
        return self._current is not None and self._current.task_id == task_id

    @Slot(int, object)
    def _on_yielded(self, task_id: int, item: Any) -> None:
        if self._is_current(task_id):
            self.yielded.emit(item)

    @Slot(int, float, str)
    def _on_progress(self, task_id: int, fraction: float, text: str) -> None:
        if self._is_current(task_id):
            self.progress.emit(fraction, text)

    @Slot(int, object)
    def _on_finished(self, task_id: int, value: Any) -> None:
        if self._end(task_id):
            self.finished.emit(value)

    @Slot(int, str)
    def _on_failed(self, task_id: int, message: str) -> None:
        if self._end(task_id):
            self.failed.emit(message)

    @Slot(int, object)
    def _on_cancelled(self, task_id: int, value: Any) -> None:
        if self._end(task_id):
            self.cancelled.emit(value)

    def _end(self, task_id: int) -> bool:
        """Retire the task's thread; whether it was the current task (whose end is news)."""
        is_current = self._is_current(task_id)
        if is_current:
            self._current = None
        thread, _worker = self._threads.pop(task_id, (None, None))
        if thread is not None:
            thread.quit()
            thread.wait()
        return is_current
