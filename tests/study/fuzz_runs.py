"""Mutated studies, calibrations and scheduler addresses, and the contract each keeps (issue 26).

A study or calibration case starts from one of the examples' (or a valid one written here: every
sampling, every optimisation method, signal and series targets) and gets one to three mutations
inside it: a value replaced (0, −1, huge, NaN, ±∞, true, text, null, lists, objects, any float),
a field dropped, an unknown key added, a list shortened. :func:`check_document` loads the
project holding it from a file, then (a study) makes the :class:`~afc_studio.study.StudyRun`
(validation, the size estimate, the cases when they are few) and runs ``afc-studio study`` on
it in this process with an executor that computes nothing (every case cancelled: the command
still writes its table and summary, exit 1), or (a calibration) sets up the fit's problem.
A scheduler case is an address string or a scheduler file's content (or a FIFO, a folder, a
missing file) given to ``afc-studio study --scheduler``, with connecting replaced by a refusal.

Outcomes: ``ok``, ``refused`` (exit 2 or the loader's error, naming a field or the option), or
a breach: ``traceback``, ``hang``, ``unnamed``. Run as a script for the long fuzz (``make
fuzz``): ``python tests/study/fuzz_runs.py 10000``.
"""

from __future__ import annotations

import contextlib
import copy
import io
import json
import math
import os
import signal
import sys
import tempfile
import threading
import time
import traceback
from collections import Counter
from collections.abc import Iterator, Sequence
from pathlib import Path
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

# Loaded before any case's time limit starts: on a loaded machine the first import of the
# table and plot libraries alone takes tens of seconds, which is no hang of a case.
import SALib.analyze.sobol  # noqa: E402
import SALib.sample.sobol  # noqa: E402, F401

import afc_studio.calibrate.fit  # noqa: E402
import afc_studio.cli.study  # noqa: E402
import afc_studio.study.optimise  # noqa: E402
import afc_studio.study.results  # noqa: E402, F401

EXAMPLES = sorted((ROOT / "resources" / "examples").glob("*.afc"))
BASE = json.loads((ROOT / "resources" / "examples" / "sgz1000-2000.afc").read_text(encoding="utf-8"))
TIME_LIMIT_S = 60  # per case
BUILT_CASES = 20_000  # a study's cases are built (and its CLI run) up to this many
KEPT = ("ok", "refused")
SCENARIO = "start-pretension-190"

VALID_STUDIES: list[dict[str, Any]] = [
    {"name": "lhs", "scenario": SCENARIO, "sampling": "lhs", "samples": 8, "seed": 3, "parameters": [
        {"path": "scenario.pretension_kN", "lower": 100.0, "upper": 250.0},
        {"path": "friction.loaded.sliding", "lower": 0.2, "upper": 0.3}],
     "figures": [{"name": "tail_tension_kN"}, {"name": "p", "figure": "motor_power_kW", "drive": "max"}],
     "sensitivity": True},
    {"name": "sobol", "scenario": SCENARIO, "sampling": "sobol", "samples": 16, "parameters": [
        {"path": "scenario.pretension_kN", "lower": 100.0, "upper": 250.0}],
     "figures": [{"name": "max_tension_kN"}, {"name": "speed", "figure": "steady.chain_speed_m_s"}]},
    {"name": "saltelli", "scenario": SCENARIO, "sampling": "saltelli", "samples": 4, "parameters": [
        {"path": "scenario.pretension_kN", "lower": 100.0, "upper": 250.0},
        {"path": "drives[*].sprocket.pitch_radius_m", "lower": 0.25, "upper": 0.26}],
     "figures": [{"name": "tail_tension_kN"}], "sensitivity": True},
    {"name": "grid", "scenario": SCENARIO, "parameters": [
        {"path": "scenario.pretension_kN", "lower": 100.0, "upper": 250.0, "count": 4},
        {"path": "scenario.couplers", "values": [1.0, 0.0]}],
     "figures": [{"name": "fatigue_life_h"}, {"name": "head", "figure": "motor_max_torque_Nm",
                                              "drive": "head"}]},
    {"name": "de", "scenario": SCENARIO, "parameters": [
        {"path": "scenario.pretension_kN", "lower": 100.0, "upper": 250.0}],
     "figures": [{"name": "tail_tension_kN"}, {"name": "max_tension_kN"}],
     "optimisation": {"objective": "max_tension_kN", "method": "differential_evolution",
                      "constraints": [{"figure": "tail_tension_kN", "lower": 1.0, "upper": 500.0}],
                      "max_iterations": 3, "population": 4, "seed": 7}},
    {"name": "scalar", "scenario": SCENARIO, "parameters": [
        {"path": "scenario.pretension_kN", "start": 100.0, "stop": 250.0, "step": 50.0}],
     "figures": [{"name": "max_tension_kN"}],
     "optimisation": {"objective": "max_tension_kN", "sense": "maximise", "method": "bounded_scalar",
                      "tolerance": 1.0}},
]
VALID_CALIBRATIONS: list[dict[str, Any]] = [
    {"name": "signal", "parameters": [
        {"path": "friction.loaded.sliding", "lower": 0.2, "upper": 0.3, "plausible": [0.15, 0.45],
         "initial": 0.25, "tied": [{"path": "friction.loaded.static", "factor": 1.25}]}],
     "targets": [
        {"kind": "signal", "name": "t", "scenario": SCENARIO, "signal": "tension", "element": 10,
         "statistic": "mean", "start_s": 50.0, "end_s": 90.0, "value": 150.0, "tolerance": 5.0},
        {"kind": "summary", "name": "v", "scenario": SCENARIO, "figure": "steady.chain_speed_m_s",
         "value": 1.5, "tolerance": 0.01, "unit": "m/s"}]},
    {"name": "series", "parameters": [
        {"path": "drives[*].coupler.lambda_scale", "lower": 0.9, "upper": 1.1, "plausible": [0.5, 2.0]}],
     "targets": [{"kind": "series", "name": "m", "scenario": SCENARIO, "file": "measured.csv",
                  "columns": [{"column": "p", "signal": "head_motor_power", "unit": "kW",
                               "tolerance": 10.0}], "start_s": 10.0, "samples": 20}]},
]


def _documents(key: str, valid: list[dict[str, Any]]) -> list[dict[str, Any]]:
    """The examples' studies (or calibrations) whose scenario the base example has, and ``valid``."""
    names = {s["name"] for s in BASE["scenarios"]}
    found = []
    for path in EXAMPLES:
        for item in json.loads(path.read_text(encoding="utf-8")).get(key, []):
            scenarios = {item.get("scenario")} if key == "studies" else {
                t.get("scenario") for t in item.get("targets", [])}
            if scenarios <= names:
                found.append(item)
    return found + valid


STUDIES = _documents("studies", VALID_STUDIES)
CALIBRATIONS = _documents("calibrations", VALID_CALIBRATIONS)


def _paths(node: Any, path: tuple[Any, ...] = ()) -> Iterator[tuple[tuple[Any, ...], Any]]:
    yield path, node
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _paths(value, (*path, key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from _paths(value, (*path, index))


def _nested(depth: int) -> Any:
    value: Any = 1.0
    for _ in range(depth):
        value = [value]
    return value


SPECIAL = st.sampled_from([
    0, 0.0, -1, -1.0, 1e308, -1e308, 1e20, 10**30, 1e-300, -1e-300, math.nan, math.inf, -math.inf,
    True, False, None, "1", "0.15", "", "yes", "NaN", [], {}, [1.0], ["100", "190"], [True, False],
    2.5, 1e-9, 1e-6, 1e6, 1e15, 1e16, 2**32, 2**63, -(2**63), 5e-324, "\x1b[31m", _nested(40),
    "lhs", "saltelli", "grid", "boundary", "differential_evolution", "max", "tail", "head9", "series",
    "signal", "summary", "tension", "scenario.pretension_kN", "drives[9].motor.rated_power_kW",
    "steady.tension_kN[99]", "../../etc/passwd", "/dev/zero",
])
VALUES = st.one_of(SPECIAL, st.floats(), st.integers(min_value=-10**7, max_value=10**7),
                   st.text(max_size=8))


@st.composite
def documents(draw: st.DrawFn, pool: Sequence[dict[str, Any]]) -> dict[str, Any]:
    """One study or calibration of ``pool`` with one to three mutations inside it."""
    data = copy.deepcopy(draw(st.sampled_from(list(pool))))
    for _ in range(draw(st.sampled_from([1, 1, 1, 2, 3]))):
        places = [p for p, _ in _paths(data) if p]
        path = draw(st.sampled_from(places))
        kind = draw(st.sampled_from(["value", "value", "value", "drop", "unknown", "shorten"]))
        parent, target = _get(data, path[:-1]), _get(data, path)
        if kind == "value":
            parent[path[-1]] = copy.deepcopy(draw(VALUES))
        elif kind == "drop":
            del parent[path[-1]]
        elif kind == "unknown" and isinstance(target, dict):
            target["surplus_field"] = copy.deepcopy(draw(VALUES))
        elif kind == "shorten" and isinstance(target, list) and target:
            target.pop()
    return data


def _get(data: Any, path: tuple[Any, ...]) -> Any:
    for part in path:
        data = data[part]
    return data


ADDRESSES = st.one_of(
    st.sampled_from(["tcp://127.0.0.1:8786", "127.0.0.1:8786", "tcp://[::1]:8786", "tcp://127.0.0.1:notaport",
                     "garbage", "tls://127.0.0.1:8786", "ws://h:1", "tcp://:8786", "tcp://127.0.0.1:",
                     "tcp://127.0.0.1:0", "tcp://127.0.0.1:99999", "", " ", "tcp://a b:1", "inproc://x",
                     "\x00", "tcp://" + "h" * 300 + ":1", "x.json", "-", "--workers"]),
    st.text(max_size=40),
    st.builds(lambda host, port: f"tcp://{host}:{port}", st.text(max_size=12),
              st.integers(min_value=-10, max_value=70000)),
)
FILES = st.one_of(
    st.sampled_from(["", "{", "[]", "null", "{}", '{"address": 5}', '{"address": "garbage"}',
                     '{"address": "tcp://127.0.0.1:8786"}', '{"address": "tls://127.0.0.1:8786"}',
                     "\xff\xfe", "fifo", "folder", "missing", "huge", "deep"]),
    st.builds(lambda a: json.dumps({"address": a, "type": "Scheduler"}), st.text(max_size=30)),
    st.binary(max_size=40).map(lambda b: b.decode("latin-1")),
)


@st.composite
def scheduler_cases(draw: st.DrawFn) -> tuple[str, str]:
    """("address", text) or ("file", content or a special kind)."""
    if draw(st.booleans()):
        return "address", draw(ADDRESSES)
    return "file", draw(FILES)


class _TimeLimitError(Exception):
    pass


def _alarm(signum: int, frame: Any) -> None:
    raise _TimeLimitError


def guarded(check: Any, *args: Any) -> tuple[str, str]:
    """(outcome, detail) of ``check(*args)``: a hang after TIME_LIMIT_S, any escaping exception
    a traceback."""
    if threading.current_thread() is not threading.main_thread():
        raise RuntimeError("the fuzz cases run in the main thread (SIGALRM)")
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(TIME_LIMIT_S)
    try:
        return check(*args)  # type: ignore[no-any-return]
    except _TimeLimitError:
        return "hang", f"more than {TIME_LIMIT_S} s"
    except Exception:
        return "traceback", traceback.format_exc()
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


class _NoWork:
    """An executor that computes nothing: every case stays cancelled."""

    workers = 1

    def run(self, *_args: Any) -> Iterator[Any]:
        return iter(())

    def __enter__(self) -> _NoWork:
        return self

    def __exit__(self, *_exc: Any) -> None:
        return None


@contextlib.contextmanager
def _quiet_cli(executor: Any = None) -> Iterator[io.StringIO]:
    """The command line in this process: stderr captured, the executor replaced."""
    import afc_studio.cli.study as command

    err = io.StringIO()
    saved = command._executor
    if executor is not None:
        command._executor = lambda _args: executor  # type: ignore[assignment]
    try:
        with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
            yield err
    finally:
        command._executor = saved  # type: ignore[assignment]


def _project_file(folder: Path, key: str, item: dict[str, Any]) -> Path:
    data = copy.deepcopy(BASE)
    data["studies"], data["calibrations"] = [], []
    data[key] = [item]
    path = folder / "case.afc"
    path.write_text(json.dumps(data, allow_nan=True), encoding="utf-8")
    (folder / "measured.csv").write_text("time_s,p\n0,100\n50,200\n100,300\n", encoding="utf-8")
    return path


def check_document(key: str, item: dict[str, Any], folder: Path, cli: bool = True) -> tuple[str, str]:
    """The outcome of one mutated study (``key`` "studies") or calibration ("calibrations")."""
    from afc_studio.project import ProjectError, load_project

    path = _project_file(folder, key, item)
    try:
        project = load_project(path)
    except ProjectError as exc:
        return ("refused", exc.field) if exc.field else ("unnamed", str(exc))
    if key == "calibrations":
        return _check_calibration(project, folder)
    return _check_study(project, path, folder, cli)


def _check_calibration(project: Any, folder: Path) -> tuple[str, str]:
    from afc_studio.calibrate import CalibrationInputError
    from afc_studio.calibrate.fit import Problem

    try:
        Problem(project, project.calibrations[0], folder)
    except CalibrationInputError as exc:
        return ("refused", exc.field) if exc.field or " = " in str(exc) else ("unnamed", str(exc))
    return "ok", ""


def _check_study(project: Any, path: Path, folder: Path, cli: bool) -> tuple[str, str]:
    from afc_studio.cli import main
    from afc_studio.study import StudyInputError, StudyRun

    try:
        run = StudyRun(project, None, cache_dir=None, executor=_NoWork())  # type: ignore[arg-type]
    except StudyInputError as exc:
        return ("refused", exc.field) if exc.field else ("unnamed", str(exc))
    if run.estimate.cases > BUILT_CASES or not cli:
        return "ok", f"{run.estimate.cases} cases"
    out, summary = folder / "r.csv", folder / "s.json"
    with _quiet_cli(_NoWork()) as err:
        code = main(["study", str(path), project.studies[0].name, "--quiet", "--no-cache",
                     "-o", str(out), "--summary", str(summary)])
    if code != 1 or not out.exists() or not summary.exists():
        return "traceback", f"exit {code} without its outputs: {err.getvalue()[-400:]}"
    json.loads(summary.read_text(encoding="utf-8"))
    return "ok", ""


def check_scheduler(kind: str, text: str, folder: Path, project: Path) -> tuple[str, str]:
    """The outcome of one scheduler address or file given to ``study --scheduler``: exit 2
    with a message always (connecting is refused here), never a traceback or a wait."""
    import afc_studio.study.executor as executor
    from afc_studio.cli import main

    given = text
    if kind == "file":
        given = str(_scheduler_file(folder, text))
    if given.startswith("-"):
        return "ok", "an option, not an address (argparse's)"

    def refuse(*_args: Any, **_kwargs: Any) -> None:
        raise OSError("connecting is not part of the fuzz")

    saved = executor.DaskExecutor.__init__
    executor.DaskExecutor.__init__ = refuse  # type: ignore[method-assign]
    try:
        with _quiet_cli() as err:
            code = main(["study", str(project), "pretension-sweep", "--scheduler", given, "--quiet"])
    finally:
        executor.DaskExecutor.__init__ = saved  # type: ignore[method-assign]
    message = err.getvalue()
    if code != 2 or "--scheduler" not in message:
        return "unnamed", f"exit {code}: {message[-300:]}"
    return "refused", ""


def _scheduler_file(folder: Path, content: str) -> Path:
    path = folder / "scheduler.json"
    if path.is_dir():
        path.rmdir()
    elif path.exists() or path.is_symlink():
        path.unlink()
    if content == "fifo":
        os.mkfifo(path)
    elif content == "folder":
        path.mkdir()
    elif content == "huge":
        path.write_text(json.dumps({"address": "tcp://127.0.0.1:8786", "pad": "x" * 2_000_000}))
    elif content == "deep":
        path.write_text("[" * 100_000 + "]" * 100_000)
    elif content != "missing":
        path.write_bytes(content.encode("utf-8", "surrogatepass"))
    return path


def main(examples: int) -> int:
    """``examples`` cases in all (studies 45 %, calibrations 45 %, schedulers 10 %) with the
    count of each outcome; exit 1 on any breach."""
    counts: dict[str, Counter[str]] = {key: Counter() for key in ("studies", "calibrations", "schedulers")}
    first: dict[str, str] = {}
    started = time.monotonic()
    share = {"studies": examples * 45 // 100, "calibrations": examples * 45 // 100}
    share["schedulers"] = examples - share["studies"] - share["calibrations"]
    with tempfile.TemporaryDirectory() as name:
        folder = Path(name)
        project = folder / "project.afc"
        project.write_text(json.dumps(BASE), encoding="utf-8")
        for key, pool in (("studies", STUDIES), ("calibrations", CALIBRATIONS)):
            _documents_run(key, pool, share[key], folder, counts[key], first)()

        @settings(max_examples=share["schedulers"], deadline=None, database=None,
                  suppress_health_check=list(HealthCheck))
        @given(scheduler_cases())
        def schedulers(case: tuple[str, str]) -> None:
            outcome, detail = guarded(check_scheduler, *case, folder, project)
            counts["schedulers"][outcome] += 1
            first.setdefault(f"schedulers {outcome}", f"{case!r}\n{detail}")

        schedulers()
    return _report(counts, first, time.monotonic() - started)


def _documents_run(key: str, pool: list[dict[str, Any]], examples: int, folder: Path,
                   count: Counter[str], first: dict[str, str]) -> Any:
    """The hypothesis run of ``examples`` mutated documents of ``pool``."""
    @settings(max_examples=examples, deadline=None, database=None, suppress_health_check=list(HealthCheck))
    @given(documents(pool), st.integers(0, 9))
    def run(item: dict[str, Any], draw: int) -> None:
        case = folder / "case"
        case.mkdir(exist_ok=True)
        # The command line for every tenth study (each loads the project again).
        outcome, detail = guarded(check_document, key, item, case, draw < 1)
        count[outcome] += 1
        if sum(count.values()) % 500 == 0:  # a long run's counts so far
            print(f"  … {key}: {dict(count)}", file=sys.stderr, flush=True)
        first.setdefault(f"{key} {outcome}", f"{json.dumps(item, allow_nan=True)[:400]}\n{detail}")

    return run


def _report(counts: dict[str, Counter[str]], first: dict[str, str], elapsed_s: float) -> int:
    total = sum(sum(c.values()) for c in counts.values())
    print(f"studies, calibrations and schedulers: {total} generated in {elapsed_s:.0f} s")
    breach = False
    for key, count in counts.items():
        bad = {k: v for k, v in count.items() if k not in KEPT}
        breach = breach or bool(bad)
        print(f"  {key}: {sum(count.values())}: {count['ok']} ok, {count['refused']} refused naming a "
              f"field; traceback {count['traceback']}, hang {count['hang']}, unnamed {count['unnamed']}")
        for outcome in bad:
            print(f"    first {outcome}: {first[f'{key} {outcome}'][-1200:]}")
    return 1 if breach else 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 10_000))
