"""Studies that end cleanly (issue 26): bounded size, capped workers, children that end with
their parent, Ctrl-C honoured, a lost Dask scheduler or worker reported with the finished
cases written, scheduler addresses checked, outputs written each on its own."""

from __future__ import annotations

import contextlib
import csv
import errno
import json
import math
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from afc_studio.cli import main
from afc_studio.project import Project
from afc_studio.project.io import save_project
from afc_studio.study import StudyInputError, StudyRun
from afc_studio.study.budget import MAX_CASES, StudyTooLargeError, case_count
from afc_studio.study.executor import max_workers

ROOT = Path(__file__).resolve().parents[2]
FIGURES = [{"name": "tail_tension_kN"}]


def _file(tmp_path: Path, project: Project, name: str = "p.afc") -> Path:
    path = tmp_path / name
    save_project(project, path)
    return path


def _sweep(make_project: Any, count: int) -> Project:
    return make_project({"figures": FIGURES, "parameters": [
        {"path": "scenario.pretension_kN", "start": 150.0, "stop": 150.0 + count - 1, "step": 1.0}]})


@contextlib.contextmanager
def _deadline(seconds: int) -> Iterator[None]:
    """Fail instead of waiting for ever (a FIFO, a scheduler file that never appears)."""
    def expired(_signum: int, _frame: Any) -> None:
        raise AssertionError(f"still waiting after {seconds} s")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(seconds)
    try:
        yield
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


# -- size -----------------------------------------------------------------------------------
def test_a_range_of_10_to_the_12_cases_is_refused_with_its_count_without_building_it(
        make_project: Any, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    project = make_project({"figures": FIGURES, "parameters": [
        {"path": "scenario.pretension_kN", "start": 0.0, "stop": 1e6, "step": 1e-6}]})
    assert case_count(project.studies[0]) == 10**12 + 1
    started = time.perf_counter()
    assert main(["study", str(_file(tmp_path, project)), "s", "--quiet", "--no-cache"]) == 2
    assert time.perf_counter() - started < 10.0  # counted, not built (10¹² cases would not fit)
    err = capsys.readouterr().err
    assert "1e+12 cases (1e+12 values of scenario.pretension_kN); the limit is 1e+06" in err
    assert "Traceback" not in err


def test_a_million_case_sample_gets_an_estimate_and_more_is_refused(make_project: Any) -> None:
    sample = {"figures": FIGURES, "sampling": "lhs", "samples": MAX_CASES,
              "parameters": [{"path": "scenario.pretension_kN", "lower": 100.0, "upper": 300.0}]}
    run = StudyRun(make_project(sample), "s", cache_dir=None)
    assert run.estimate.cases == MAX_CASES and run.estimate.case.wall_time_s > 0
    assert run.estimate.compute_s == pytest.approx(MAX_CASES * run.estimate.case.wall_time_s)
    assert f"{MAX_CASES} cases of about" in run.estimate.describe()
    saltelli = {**sample, "sampling": "saltelli", "samples": MAX_CASES // 4}  # × (2·1 + 2)
    assert case_count(make_project(saltelli).studies[0]) == MAX_CASES
    too_many = {**sample, "sampling": "saltelli", "samples": MAX_CASES // 4 + 1}
    with pytest.raises(StudyTooLargeError, match=r"1e\+06 cases .*samples = 250001 × \(2 × 1 parameters"):
        StudyRun(make_project(too_many), "s", cache_dir=None)


def test_a_study_beyond_a_week_of_computing_is_refused(make_project: Any) -> None:
    long = make_project({"figures": FIGURES, "sampling": "lhs", "samples": MAX_CASES,
                         "parameters": [{"path": "scenario.pretension_kN", "lower": 100.0, "upper": 300.0}]})
    long.scenarios[0].duration_s = 20000.0  # cases of minutes each
    long.scenarios[0].output_interval_s = 1.0
    with pytest.raises(StudyTooLargeError, match=r"refused: 1000000 cases of about .* \(limit 168 h\)"):
        StudyRun(long, "s", elements=200, cache_dir=None)


def test_a_study_whose_cases_the_run_guard_refuses_is_refused_naming_the_case(make_project: Any) -> None:
    one = make_project({"figures": FIGURES, "parameters": [
        {"path": "scenario.duration_s", "values": [25.0, 20000.0]}]})
    # One corner too large: that case fails on its own when run, the other is the estimate.
    assert StudyRun(one, "s", elements=200, cache_dir=None).estimate.case.samples == 2501
    project = make_project({"figures": FIGURES, "parameters": [
        {"path": "scenario.duration_s", "values": [20000.0, 30000.0]}]})
    with pytest.raises(StudyInputError, match=r"the case scenario.duration_s = 20000: .*run refused: its "
                       r"time series would take 10.1 GB \(limit 4.29 GB\)"):
        StudyRun(project, "s", elements=200, cache_dir=None)


# -- workers and addresses ------------------------------------------------------------------
def test_more_workers_than_cores_is_refused_with_the_bound(
        sweep: Project, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["study", str(_file(tmp_path, sweep)), "s", "--workers", "1000"]) == 2
    err = capsys.readouterr().err
    assert f"--workers = 1000: must be from 1 to {max_workers()} (the cores of this machine" in err


def _scheduler_files(tmp_path: Path) -> dict[str, Path]:
    os.mkfifo(tmp_path / "fifo.json")
    (tmp_path / "empty.json").write_text("")
    (tmp_path / "bad.json").write_text("{")
    (tmp_path / "list.json").write_text("[1, 2]")
    (tmp_path / "folder.json").mkdir()
    return {name: tmp_path / name for name in ("fifo.json", "empty.json", "bad.json", "list.json",
                                               "folder.json", "missing.json")}


@pytest.mark.parametrize(("address", "expected"), [
    ("tcp://127.0.0.1:notaport", 'not a scheduler address; give tcp://HOST:PORT'),
    ("garbage", '--scheduler = "garbage": not a scheduler address'),
    ("tls://127.0.0.1:8786", "the tls:// protocol is not supported"),
    ("tcp://127.0.0.1:70000", "port 70000 must be from 1 to 65535"),
    ("", '--scheduler = "": not a scheduler address'),
    ("fifo.json", "not a regular file (a folder, FIFO or device)"),
    ("folder.json", "not a regular file"),
    ("empty.json", "not a scheduler file (not JSON text)"),
    ("bad.json", "not a scheduler file (not JSON text)"),
    ("list.json", 'not a scheduler file (no "address" text in a JSON object)'),
    ("missing.json", "cannot read the scheduler file (No such file or directory)"),
])
def test_a_bad_scheduler_is_refused_without_a_traceback_or_a_wait(
        sweep: Project, tmp_path: Path, capsys: pytest.CaptureFixture[str], address: str,
        expected: str) -> None:
    files = _scheduler_files(tmp_path)
    given = str(files[address]) if address in files else address
    with _deadline(30):
        assert main(["study", str(_file(tmp_path, sweep)), "s", "--scheduler", given, "--quiet"]) == 2
    err = capsys.readouterr().err
    assert expected in err and "Traceback" not in err


def test_an_unreachable_scheduler_is_refused(sweep: Project, tmp_path: Path,
                                             capsys: pytest.CaptureFixture[str],
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    import afc_studio.cli.study as command

    monkeypatch.setattr(command, "SCHEDULER_TIMEOUT_S", 1.0)  # refused after 1 s, not 10
    with _deadline(60):
        assert main(["study", str(_file(tmp_path, sweep)), "s", "--scheduler", "tcp://127.0.0.1:1",
                     "--quiet", "--no-cache"]) == 2
    assert "cannot reach the Dask scheduler" in capsys.readouterr().err


# -- outputs --------------------------------------------------------------------------------
def test_a_plot_that_is_no_image_and_a_cache_that_is_a_file_are_refused_up_front(
        sweep: Project, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = _file(tmp_path, sweep)
    assert main(["study", str(path), "s", "--plot", str(tmp_path / "x.docx")]) == 2
    assert "--plot" in capsys.readouterr().err and not (tmp_path / "x.docx").exists()
    (tmp_path / "cache").write_text("a file")
    assert main(["study", str(path), "s", "--cache", str(tmp_path / "cache")]) == 2
    assert "is a file, not a folder" in capsys.readouterr().err


def test_a_full_disk_for_one_output_keeps_the_others(
        make_project: Any, tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch) -> None:
    import afc_studio.study.results as results

    def full(*_args: Any) -> None:
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(results, "write_summary", full)
    path = _file(tmp_path, _sweep(make_project, 2))
    code = main(["study", str(path), "s", "--workers", "1", "--no-cache", "--quiet",
                 "-o", str(tmp_path / "r.csv"), "--summary", str(tmp_path / "s.json"),
                 "--plot", str(tmp_path / "p.png")])
    err = capsys.readouterr().err
    assert code == 1, err
    assert "--summary" in err and "No space left on device" in err and "Traceback" not in err
    assert _statuses(tmp_path / "r.csv") == ["ok", "ok"]
    assert (tmp_path / "p.png").stat().st_size > 0 and not (tmp_path / "s.json").exists()


def test_a_cache_that_cannot_be_written_is_given_up_with_a_warning(
        make_project: Any, tmp_path: Path) -> None:
    from afc_studio.study import SerialExecutor

    blocked = tmp_path / "blocked"
    blocked.write_text("a file where the cache folder should be")
    run = StudyRun(_sweep(make_project, 2), "s", executor=SerialExecutor(), cache_dir=blocked)
    assert [r.status for r in run.run()] == ["ok", "ok"]
    assert run.cache is None and len(run.warnings) == 1 and "not written" in run.warnings[0]


def _statuses(path: Path) -> list[str]:
    with path.open(encoding="utf-8") as handle:
        return [row["status"] for row in csv.DictReader(handle)]


# -- processes ------------------------------------------------------------------------------
def _children(pid: int) -> set[int]:
    """Every live descendant of ``pid``."""
    parents: dict[int, int] = {}
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            with contextlib.suppress(OSError, IndexError, ValueError):
                parents[int(entry.name)] = int((entry / "stat").read_text().rsplit(")", 1)[1].split()[1])
    found, todo = set(), [pid]
    while todo:
        current = todo.pop()
        kids = [p for p, parent in parents.items() if parent == current]
        found.update(kids)
        todo.extend(kids)
    return found


def _running(pid: int) -> bool:
    """Whether ``pid`` is a process that has not exited (a zombie has)."""
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state != "Z"


def _start_study(path: Path, *extra: str) -> subprocess.Popen[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.Popen(
        [sys.executable, "-m", "afc_studio", "study", str(path), "s", "--workers", "2", *extra], env=env,
        stderr=subprocess.PIPE, text=True,
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))


def _wait_for_workers(process: subprocess.Popen[str], count: int, timeout_s: float = 120.0) -> set[int]:
    """The study's descendants once ``count`` or more are up (fork server, tracker, workers)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        assert process.poll() is None, process.stderr.read() if process.stderr else ""
        if len(_children(process.pid)) >= count:
            time.sleep(1.0)  # the workers started their first cases
            return _children(process.pid)
        time.sleep(0.2)
    raise AssertionError("the study's workers did not start")


def _wait_for_a_case(process: subprocess.Popen[str], cache: Path, timeout_s: float = 120.0) -> None:
    """Until the study has finished a case: its result is in the study's cache (kept as each
    case arrives, before the next one is taken)."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        assert process.poll() is None, process.stderr.read() if process.stderr else ""
        if any(cache.glob("*/*.json")):
            return
        time.sleep(0.05)
    raise AssertionError("the study finished no case")


def test_a_killed_local_study_leaves_no_process_behind(make_project: Any, tmp_path: Path) -> None:
    # At n = 1000 a case takes about half a second: the study is still running when its workers
    # are seen (at n = 20 a warm engine may finish all 40 cases first).
    process = _start_study(_file(tmp_path, _sweep(make_project, 40)), "--quiet", "--no-cache",
                           "--elements", "1000")
    kids = _wait_for_workers(process, 4)  # tracker, fork server, two workers
    process.kill()
    process.wait()
    deadline = time.monotonic() + 5.0
    while time.monotonic() < deadline and any(_running(p) for p in kids):
        time.sleep(0.1)
    assert not [p for p in kids if _running(p)], "children of the killed study still run"


def test_ctrl_c_stops_a_local_study_promptly_and_writes_what_was_computed(
        make_project: Any, tmp_path: Path) -> None:
    """Ctrl-C once a case is done: at n = 1000 a case takes about half a second, so most of
    the 40 are still to come (at the conftest's n = 20 a warm engine runs all 40 in a second,
    before a fixed wait is over)."""
    out, cache = tmp_path / "r.csv", tmp_path / "cache"
    process = _start_study(_file(tmp_path, _sweep(make_project, 40)), "--quiet", "--elements", "1000",
                           "--cache", str(cache), "-o", str(out), "--summary", str(tmp_path / "s.json"))
    kids = _wait_for_workers(process, 4)
    _wait_for_a_case(process, cache)
    started = time.monotonic()
    process.send_signal(signal.SIGINT)
    _, err = process.communicate(timeout=60)
    assert time.monotonic() - started < 15.0
    assert process.returncode == 1, err
    assert "interrupted" in err and "Traceback" not in err
    statuses = _statuses(out)
    assert len(statuses) == 40 and set(statuses) == {"ok", "cancelled"}
    summary = json.loads((tmp_path / "s.json").read_text())
    assert (summary["ok"], summary["cancelled"]) == (statuses.count("ok"), statuses.count("cancelled"))
    time.sleep(1.0)
    assert not [p for p in kids if _running(p)]


# -- a Dask cluster lost mid-study ----------------------------------------------------------
def _dask(tmp_path: Path, *command: str) -> subprocess.Popen[bytes]:
    return subprocess.Popen([sys.executable, "-m", *command], cwd=tmp_path,
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


@pytest.fixture
def scheduler(tmp_path: Path) -> Iterator[tuple[Path, subprocess.Popen[bytes], subprocess.Popen[bytes]]]:
    """A scheduler on 127.0.0.1 and one worker without a nanny (nobody restarts it), as
    processes of their own that a test may kill: (scheduler file, scheduler, worker)."""
    file = tmp_path / "scheduler.json"
    server = _dask(tmp_path, "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
                   "--no-dashboard", "--scheduler-file", str(file))
    deadline = time.monotonic() + 60.0
    while not (file.exists() and file.stat().st_size) and time.monotonic() < deadline:
        time.sleep(0.2)
    worker = _dask(tmp_path, "distributed.cli.dask_worker", "--scheduler-file", str(file), "--nthreads",
                   "1", "--no-nanny", "--no-dashboard", "--host", "127.0.0.1")
    yield file, server, worker
    for process in (worker, server):
        if process.poll() is None:
            process.kill()
        process.wait()


@pytest.mark.parametrize("lose", ["scheduler", "worker"])
def test_a_lost_dask_cluster_is_reported_with_every_finished_case_written(
        make_project: Any, tmp_path: Path, capsys: pytest.CaptureFixture[str],
        monkeypatch: pytest.MonkeyPatch, scheduler: Any, lose: str) -> None:
    import afc_studio.cli.study as command

    file, server, worker = scheduler
    shown = command.CasesBar.cases

    def kill_after_the_first(bar: Any, progress: Any, force: bool = False) -> None:
        if progress.done >= 1:
            victim = server if lose == "scheduler" else worker
            if victim.poll() is None:
                victim.kill()
        shown(bar, progress, force)

    monkeypatch.setattr(command.CasesBar, "cases", kill_after_the_first)
    out, summary = tmp_path / "r.csv", tmp_path / "s.json"
    started = time.monotonic()
    with _deadline(180):
        code = main(["study", str(_file(tmp_path, _sweep(make_project, 6))), "s", "--scheduler", str(file),
                     "--no-cache", "-o", str(out), "--summary", str(summary)])
    err = capsys.readouterr().err
    assert code == 1, err
    assert time.monotonic() - started < 150.0
    assert "Traceback" not in err
    statuses = _statuses(out)
    assert len(statuses) == 6 and "ok" in statuses and "error" in statuses, statuses
    written = json.loads(summary.read_text())
    assert written["ok"] == statuses.count("ok") and written["error"] == statuses.count("error")
    # The last worker held the project document: Dask cancels what needs it, or finds no worker.
    lost = ("the Dask scheduler",) if lose == "scheduler" else (
        "the Dask cluster has no worker", "Dask cancelled the cases")
    assert all(f["message"].startswith("not run: ") for f in written["failures"])
    assert any(m in f["message"] for f in written["failures"] for m in lost), written["failures"]


# -- definitions the validation let through crashed the commands -------------------------
def _first(data: dict[str, Any]) -> dict[str, Any]:
    return data["studies"][0]["parameters"][0]  # type: ignore[no-any-return]


@pytest.mark.parametrize(("edit", "field"), [
    (lambda d: _first(d).update(stop=math.inf), "studies[0].parameters[0].stop = Infinity"),
    (lambda d: _first(d).update(start=math.nan), "studies[0].parameters[0].start = NaN"),
    (lambda d: _first(d).update(start=None, stop=None, step=None),
     "a path alone varies nothing"),
    (lambda d: d["studies"][0].update(seed=-1), "studies[0].seed = -1"),
])
def test_a_study_the_validation_let_through_exits_2_naming_the_field(
        example_path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], edit: Any,
        field: str) -> None:
    data = json.loads(example_path.read_text(encoding="utf-8"))
    edit(data)
    path = tmp_path / "p.afc"
    path.write_text(json.dumps(data), encoding="utf-8")
    assert main(["study", str(path), "pretension-sweep", "--quiet", "--no-cache"]) == 2
    err = capsys.readouterr().err
    assert field in err and "Traceback" not in err


@pytest.mark.parametrize(("edit", "field"), [
    (lambda t: t[0].update(value=math.nan), "calibrations[0].targets[0].summary.value = NaN"),
    (lambda t: t[0].update(value=math.inf), "calibrations[0].targets[0].summary.value = Infinity"),
    (lambda t: t[0].update(tolerance=1e-300), "tolerance = 1e-300: must be at least"),
    (lambda t: t[7].update(element=99), "calibrations[0].targets[7].element = 99: must be from 1 to"),
])
def test_a_calibration_the_validation_let_through_exits_2_naming_the_field(
        example_path: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str], edit: Any,
        field: str) -> None:
    data = json.loads(example_path.read_text(encoding="utf-8"))
    edit(data["calibrations"][0]["targets"])
    path = tmp_path / "p.afc"
    path.write_text(json.dumps(data), encoding="utf-8")
    assert main(["calibrate", str(path), "--quiet", "--json", str(tmp_path / "r.json")]) == 2
    err = capsys.readouterr().err
    assert field in err and "Traceback" not in err and not (tmp_path / "r.json").exists()
