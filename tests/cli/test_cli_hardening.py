"""Issue 13's command-line reproducers (defects 3–8 and 12): each asserts the exit code, that
the message names the field or the path, and that no input was overwritten."""

from __future__ import annotations

import errno
import itertools
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from afc_studio.cli import main
from afc_studio.project import Project, save_project

SHORT = "start-pretension-190"


@pytest.fixture
def project_file(example: Project, tmp_path: Path) -> Path:
    """The example with its start-up cut to 5 s, saved as P.afc."""
    project = example.model_copy(deep=True)
    project.scenario(SHORT).duration_s = 5.0
    path = tmp_path / "P.afc"
    save_project(project, path)
    return path


def _variant(example: Project, tmp_path: Path, change) -> Path:
    project = example.model_copy(deep=True)
    change(project)
    path = tmp_path / "variant.afc"
    save_project(project, path)
    return path


def _raw_variant(example: Project, tmp_path: Path, change) -> Path:
    """The example as JSON, changed by ``change(data)`` where the model itself would refuse
    the assignment (what a hand-edited file can hold)."""
    data = example.model_dump(mode="json")
    change(data)
    path = tmp_path / "variant.afc"
    path.write_text(json.dumps(data), encoding="utf-8")
    return path


def _scenario(data: dict, name: str) -> dict:
    return next(s for s in data["scenarios"] if s["name"] == name)


# -- defect 3: the run guard -------------------------------------------------------------------

@pytest.mark.parametrize(("field", "change"), [
    ("chain_loop_length_m", lambda p: setattr(p.conveyor, "chain_loop_length_m", 1e-9)),
    ("chain.mass_per_m_kg", lambda p: setattr(p.chain, "mass_per_m_kg", 1e-9)),
])
def test_a_run_that_would_never_finish_is_refused_by_name(
        example: Project, tmp_path: Path, capsys: pytest.CaptureFixture[str], field: str, change) -> None:
    path = _variant(example, tmp_path, change)
    before = path.read_bytes()
    started = time.monotonic()
    assert main(["simulate", str(path), "--scenario", SHORT, "--quiet",
                 "--summary", str(tmp_path / "s.json")]) == 2
    assert time.monotonic() - started < 30
    err = capsys.readouterr().err
    assert field in err, err  # by the project's validation or by the run guard
    assert path.read_bytes() == before and not (tmp_path / "s.json").exists()


def test_a_vanishing_inertia_is_refused_by_the_guard_not_a_division_by_zero(
        example: Project, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    """Found by ``make fuzz``: a denormal inertia made the motor's step limit 0."""
    def denormal(project: Project) -> None:
        project.head.motor.rotor_inertia_kgm2 = 5e-324
        project.head.coupler.impeller_inertia_kgm2 = 5e-324
    path = _variant(example, tmp_path, denormal)
    assert main(["simulate", str(path), "--scenario", SHORT, "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "rotor_inertia_kgm2" in err and "steps" in err and "Traceback" not in err


@pytest.mark.parametrize(("field", "change"), [
    ("conveyor.chain_loop_length_m = 1e-09 m", lambda p: setattr(p.conveyor, "chain_loop_length_m", 1e-9)),
    ("chain.mass_per_m_kg = 1e-09 kg/m", lambda p: setattr(p.chain, "mass_per_m_kg", 1e-9)),
])
def test_the_run_guard_names_the_fields_that_set_the_step(example: Project, field: str, change) -> None:
    from afc_studio.engine.guard import RunTooLargeError
    from afc_studio.engine.simulation import Simulation

    project = example.model_copy(deep=True)  # assigned, not validated: the guard's own check
    change(project)
    with pytest.raises(RunTooLargeError) as refused:
        Simulation(project, SHORT)
    message = str(refused.value)
    assert field in message and "steps (limit 1e+09)" in message, message


def test_duration_shorter_than_an_output_interval_is_refused(
        example: Project, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    def tiny(data: dict) -> None:
        _scenario(data, SHORT)["duration_s"] = 1e-9

    path = _raw_variant(example, tmp_path, tiny)
    assert main(["simulate", str(path), "--scenario", SHORT, "--quiet"]) == 2
    assert "duration_s = 1e-09" in capsys.readouterr().err


def test_kernel_calls_are_short_even_when_a_sample_spans_a_second(example: Project) -> None:
    from afc_studio.engine.simulation import Simulation

    project = example.model_copy(deep=True)
    project.scenario(SHORT).output_interval_s = 10.0  # ~1e5 steps of 0.1 ms per sample at n = 2000
    sim = Simulation(project, SHORT, elements=2000)
    assert sim.model.stride > 50_000
    calls: list[float] = []

    def between() -> None:
        calls.append(time.perf_counter())
        if len(calls) == 6:
            sim.cancel()

    chunks = list(sim.run(between))
    assert sum(len(c) for c in chunks) <= 1  # the sample at t = 0 at most: cancelled within 10 s
    gaps = [b - a for a, b in itertools.pairwise(calls[1:])]
    assert sim.status == "cancelled" and max(gaps) < 0.2, gaps


def test_ctrl_c_writes_what_was_computed(project_file: Path, tmp_path: Path,
                                         monkeypatch: pytest.MonkeyPatch,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    from afc_studio.cli import common

    calls = []

    def interrupt(self, fraction: float, simulated: float, force: bool = False) -> None:
        calls.append(simulated)
        if simulated > 1.0:
            raise KeyboardInterrupt

    monkeypatch.setattr(common.ProgressBar, "update", interrupt)
    monkeypatch.setattr("afc_studio.engine.simulation.CHUNK_WALL_TIME_S", 1e-4)
    summary, series = tmp_path / "s.json", tmp_path / "t.csv"
    assert main(["simulate", str(project_file), "--scenario", SHORT, "--summary", str(summary),
                 "--timeseries", str(series)]) == 1
    assert "interrupted (Ctrl-C) at" in capsys.readouterr().err
    document = json.loads(summary.read_text(encoding="utf-8"))
    assert document["failure"].startswith("interrupted (Ctrl-C) at")
    rows = series.read_text(encoding="utf-8").splitlines()
    # Interrupted once the run passed 1 s: the samples up to there are kept (the last one may
    # fall on 1 s itself, depending on where the chunk ended).
    assert 1.0 <= float(rows[-1].split(",")[0]) < 5.0


def test_sigint_stops_a_long_run_and_keeps_it(tmp_path: Path, example_path: Path) -> None:
    summary = tmp_path / "s.json"
    process = subprocess.Popen(
        [sys.executable, "-m", "afc_studio", "simulate", str(example_path), "--scenario",
         "jam-with-couplers", "--elements", "2000", "--summary", str(summary)],
        stderr=subprocess.PIPE, text=True, env={**os.environ, "PYTHONPATH": os.getcwd()},
        # Ctrl-C as at a terminal: a shell's background job (a suite started with &) passes
        # SIGINT on ignored, and Python then never raises KeyboardInterrupt.
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    # Wait for the progress bar: the run has started.
    assert process.stderr is not None
    seen = ""
    while "t =" not in seen:
        seen += process.stderr.read(1)
        assert process.poll() is None, seen
    time.sleep(1.0)
    sent = time.monotonic()
    process.send_signal(signal.SIGINT)
    rest = process.communicate(timeout=60)[1]
    assert process.returncode == 1, rest
    assert "interrupted (Ctrl-C)" in rest
    assert json.loads(summary.read_text(encoding="utf-8"))["failure"].startswith("interrupted")
    assert time.monotonic() - sent < 30  # writing the summary is most of it


# -- defects 4 and 5: output paths --------------------------------------------------------------

@pytest.mark.parametrize(("command", "option", "link"), [
    ("simulate", "--summary", None),
    ("simulate", "--timeseries", None),
    ("export", "-o", "P.json"),  # export and report want their extension: a link to P.afc
    ("report", "-o", "P.html"),
    ("design", "--json", None),
])
def test_an_output_never_overwrites_the_input(project_file: Path, tmp_path: Path, command: str,
                                              option: str, link: str | None,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    target = project_file
    if link is not None:
        target = tmp_path / link
        target.symlink_to(project_file)
    before = project_file.read_bytes()
    assert main([command, str(project_file), option, str(target)]) == 2
    err = capsys.readouterr().err
    label = "--output" if option == "-o" else option
    assert f"{label} {target}: is the input file" in err, err
    assert project_file.read_bytes() == before


def test_summary_and_timeseries_on_one_path(project_file: Path, tmp_path: Path,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "out.csv"
    assert main(["simulate", str(project_file), "--summary", str(out), "--timeseries", str(out)]) == 2
    assert f"--timeseries {out}: is also the --summary output" in capsys.readouterr().err
    assert not out.exists()


@pytest.mark.parametrize(("where", "message"), [
    ("missing/s.json", "does not exist"),
    ("afile/s.json", "is not a folder"),
    ("adir", "is a folder"),
])
def test_bad_output_paths_are_refused_before_the_run(project_file: Path, tmp_path: Path, where: str,
                                                     message: str, capsys: pytest.CaptureFixture[str],
                                                     monkeypatch: pytest.MonkeyPatch) -> None:
    (tmp_path / "afile").write_text("x", encoding="utf-8")
    (tmp_path / "adir").mkdir()
    monkeypatch.setattr("afc_studio.cli.common.run_with_progress", _never_run)
    for option in ("--summary", "--timeseries"):
        assert main(["simulate", str(project_file), option, str(tmp_path / where)]) == 2
        err = capsys.readouterr().err
        assert f"{option} {tmp_path / where}" in err and message in err, err


def _never_run(*args, **kwargs):
    raise AssertionError("the run must not start when an output cannot be written")


def test_a_full_disk_keeps_the_other_output(project_file: Path, tmp_path: Path,
                                            monkeypatch: pytest.MonkeyPatch,
                                            capsys: pytest.CaptureFixture[str]) -> None:
    def full(result, path) -> None:
        raise OSError(errno.ENOSPC, "No space left on device", str(path))

    monkeypatch.setattr("afc_studio.report.exports.write_csv", full)
    summary, series = tmp_path / "s.json", tmp_path / "t.csv"
    assert main(["simulate", str(project_file), "--scenario", SHORT, "--quiet",
                 "--summary", str(summary), "--timeseries", str(series)]) == 1
    assert f"--timeseries {series}: not written: No space left on device" in capsys.readouterr().err
    assert json.loads(summary.read_text(encoding="utf-8"))["steady"]
    assert not series.exists()


# -- defect 6: atomic writes and stale temporary files ---------------------------------------

def test_design_json_is_atomic_on_a_full_disk(project_file: Path, tmp_path: Path,
                                              monkeypatch: pytest.MonkeyPatch,
                                              capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "design.json"
    assert main(["design", str(project_file), "--json", str(out)]) == 0
    good = out.read_bytes()
    real_write = Path.write_text

    def full(self: Path, *args, **kwargs):
        real_write(self, "{\"trunc", encoding="utf-8")
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(Path, "write_text", full)
    assert main(["design", str(project_file), "--json", str(out)]) == 1
    assert "No space left on device" in capsys.readouterr().err
    assert out.read_bytes() == good
    assert sorted(p.name for p in tmp_path.iterdir()) == ["P.afc", "design.json", "user-data"]


def test_stale_temporary_files_of_ours_are_removed(project_file: Path, tmp_path: Path) -> None:
    out = tmp_path / "s.json"
    old = time.time() - 7200
    stale = tmp_path / ".s.json.afc-999999999-abcd.tmp"  # no such process
    live = tmp_path / ".s.json.afc-1-abcd.tmp"  # process 1 runs, and it is recent
    foreign = tmp_path / ".s.json.x1y2.tmp"  # not named by us
    for path in (stale, live, foreign):
        path.write_text("partial", encoding="utf-8")
    os.utime(stale, (old, old))
    os.utime(foreign, (old, old))
    assert main(["simulate", str(project_file), "--scenario", SHORT, "--quiet", "--summary", str(out)]) == 0
    assert not stale.exists() and live.exists() and foreign.exists() and out.exists()


def test_catalog_export_full_disk_and_onto_the_catalog(isolated_user_data: Path, tmp_path: Path,
                                                       monkeypatch: pytest.MonkeyPatch,
                                                       capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["catalog", "list", "chains"]) == 0
    database = isolated_user_data / "catalog.sqlite"
    before = database.read_bytes()
    assert main(["catalog", "export", "chains", str(database)]) == 2
    assert "input file" in capsys.readouterr().err and database.read_bytes() == before

    def full(*args, **kwargs):
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr("afc_studio.catalog.files.write_csv", full)
    assert main(["catalog", "export", "chains", str(tmp_path / "c.csv")]) == 1
    assert "No space left on device" in capsys.readouterr().err


# -- defect 12 and the rest of the command-line misuse -----------------------------------------

def test_an_unknown_command_lists_the_commands(monkeypatch: pytest.MonkeyPatch, tmp_path: Path,
                                               capsys: pytest.CaptureFixture[str]) -> None:
    opened: list[Path | None] = []
    monkeypatch.setattr("afc_studio.qt.app.run_gui", lambda project: opened.append(project) or 0)
    assert main(["simulte", "P.afc"]) == 2
    err = capsys.readouterr().err
    assert "'simulte' is neither a command nor a project file" in err
    listed = err.split("the commands are ")[1].split(" (afc-studio")[0].split(", ")
    assert {"simulate", "export", "report", "design", "catalog", "gui"} <= set(listed)
    assert opened == []
    project = tmp_path / "P.afc"
    project.write_text("{}", encoding="utf-8")
    assert main([str(project)]) == 0 and opened == [project]


def test_terminal_escapes_in_names_are_never_printed_raw(project_file: Path,
                                                         capsys: pytest.CaptureFixture[str]) -> None:
    evil = "evil\x1b[2J\x9b31m\u202e"
    assert main(["simulate", str(project_file), "--scenario", evil]) == 2
    assert main(["simulate", str(project_file.parent / f"{evil}.afc")]) == 2
    assert main([f"{evil}-command"]) == 2
    err = capsys.readouterr().err
    assert "\x1b" not in err and "\x9b" not in err and "\u202e" not in err
    assert err.count("evil") == 3 and "evil\\u001b[2J\\u009b31m\\u202e.afc" in err


def test_a_jam_at_the_start_has_no_steady_state(example: Project, tmp_path: Path,
                                                capsys: pytest.CaptureFixture[str]) -> None:
    def jam_at_zero(data: dict) -> None:
        scenario = _scenario(data, "jam-with-couplers")
        scenario["jam"]["time_s"] = 0.0
        scenario["duration_s"] = 3.0

    path = _raw_variant(example, tmp_path, jam_at_zero)
    assert main(["simulate", str(path), "--scenario", "jam-with-couplers"]) == 2
    err = capsys.readouterr().err
    assert "steady chain speed" not in err
    assert "jam.time_s = 0" in err and "steady" in err


def test_a_data_folder_that_cannot_be_made_does_not_stop_simulate(project_file: Path,
                                                                  tmp_path: Path) -> None:
    blocker = tmp_path / "not-a-folder"
    blocker.write_text("x", encoding="utf-8")
    env = {**os.environ, "PYTHONPATH": os.getcwd(), "AFC_STUDIO_DATA_DIR": str(blocker / "data")}
    env.pop("NUMBA_CACHE_DIR", None)
    done = subprocess.run([sys.executable, "-c", "import afc_studio.engine, os; "
                           "print(os.environ['NUMBA_CACHE_DIR'])"],
                          capture_output=True, text=True, env=env, timeout=120)
    assert done.returncode == 0, done.stderr
    assert not done.stdout.startswith(str(blocker))


@pytest.mark.parametrize("code", [errno.ENOSPC, errno.EDQUOT, errno.EIO])
def test_a_catalog_export_to_a_failing_device_exits_1_with_a_message(
        code: int, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
        capsys: pytest.CaptureFixture[str]) -> None:
    out = tmp_path / "motors.csv"

    def failing(_fd: int) -> None:
        raise OSError(code, os.strerror(code))

    assert main(["catalog", "list", "motors"]) == 0
    monkeypatch.setattr(os, "fsync", failing)
    assert main(["catalog", "export", "motors", str(out)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("afc-studio: export ") and os.strerror(code) in err
    assert "Traceback" not in err and not out.exists()


def test_a_data_folder_that_cannot_be_made_costs_no_command(tmp_path: Path) -> None:
    """Importing the engine makes no data folder: one that cannot be made (its path runs
    through a file) moves the compiled code's cache to the temporary folder."""
    (tmp_path / "file").write_text("", encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env["AFC_STUDIO_DATA_DIR"] = str(tmp_path / "file" / "data")
    code = ("import os, tempfile, afc_studio.engine; "
            "assert os.environ['NUMBA_CACHE_DIR'].startswith(tempfile.gettempdir()); "
            "from afc_studio.cli import main; raise SystemExit(main(['examples']))")
    done = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "sgz1000-2000.afc" in done.stdout and "Traceback" not in done.stderr
