"""The task runner on its own: partial results, progress, result, errors, cancel, supersession."""

from __future__ import annotations

import threading

import pytest

from afc_studio.qt.tasks import TaskCancelled, TaskRunner


def counting(state, n: int):
    """Yields 0…n-1 with progress; returns their sum."""
    for k in range(n):
        state.set_progress((k + 1) / n, f"step {k}")
        yield k
    return sum(range(n))


def endless(state, started: threading.Event):
    """Yields until cancelled; on cancel returns how far it got."""
    k = 0
    try:
        while True:
            started.set()
            state.wait(0.005)
            yield k
            k += 1
    except TaskCancelled:
        return ("stopped at", k)


@pytest.fixture
def runner(qtbot):
    runner = TaskRunner("test")
    yield runner
    runner.shutdown()


def test_a_generator_task_yields_reports_progress_and_returns(qtbot, runner):
    items, steps = [], []
    runner.yielded.connect(items.append)
    runner.progress.connect(lambda fraction, text: steps.append((fraction, text)))
    with qtbot.waitSignal(runner.finished, timeout=10_000) as finished:
        runner.start(counting, 5)
    assert finished.args == [10]
    assert items == [0, 1, 2, 3, 4]
    assert steps[-1] == (1.0, "step 4") and len(steps) == 5
    assert not runner.running


def test_a_plain_function_runs_off_the_gui_thread(qtbot, runner):
    with qtbot.waitSignal(runner.finished, timeout=10_000) as finished:
        runner.start(lambda _state, x: (threading.current_thread() is threading.main_thread(), x * 2), 21)
    assert finished.args == [(False, 42)]


def test_errors_are_reported_by_message_or_traceback(qtbot, runner):
    def bad_input(_state):
        raise ValueError("length = -1: must be > 0")

    def bug(_state):
        return 1 / 0

    with qtbot.waitSignal(runner.failed, timeout=10_000) as failed:
        runner.start(bad_input)
    assert failed.args == ["length = -1: must be > 0"]
    with qtbot.waitSignal(runner.failed, timeout=10_000) as failed:
        runner.start(bug)
    assert "ZeroDivisionError" in failed.args[0] and "Traceback" in failed.args[0]


def test_cancel_stops_the_generator_which_may_return_what_it_has(qtbot, runner):
    started = threading.Event()
    runner.start(endless, started)
    assert started.wait(10)
    with qtbot.waitSignal(runner.cancelled, timeout=10_000) as cancelled:
        runner.cancel()
    label, count = cancelled.args[0]
    assert label == "stopped at" and count >= 0
    assert not runner.running


def test_starting_a_task_supersedes_the_one_before(qtbot, runner):
    started = threading.Event()
    finished, cancelled, items = [], [], []
    runner.finished.connect(finished.append)
    runner.cancelled.connect(cancelled.append)
    runner.yielded.connect(items.append)
    runner.start(endless, started)
    assert started.wait(10)
    with qtbot.waitSignal(runner.finished, timeout=10_000):
        runner.start(counting, 3)
    qtbot.wait(100)  # the superseded task's late signals, if any, have arrived by now
    assert finished == [3] and cancelled == []  # its end is not news
    assert items[-3:] == [0, 1, 2] and all(isinstance(i, int) for i in items)
