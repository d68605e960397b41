"""Mutated projects and the contract every one of them must keep (issue 13).

A case is the example project, its scenarios shortened to 2 s (events scaled into them), with one
to three mutations: a value replaced (0, −1, huge, NaN, ±∞, true, text, null, lists, objects,
deep nesting, any float), a section or field dropped, an unknown key added, a list shortened.
:func:`check` loads the case from a file and runs its scenario at n = 8, as ``afc-studio
simulate`` does, and names the outcome: ``ok`` (finished, finite and consistent summary),
``refused`` (ProjectError or bad input naming a field), or a breach of the contract
(``traceback``, ``hang``, ``unnamed``, ``solver-failure``, ``bad-summary``); ``too-long`` cases
(more than MAX_STEPS steps) are counted, not run: refusing them is the run guard's.

Run as a script for the long fuzz (``make fuzz``): ``python tests/project/fuzz_projects.py 10000``.
"""

from __future__ import annotations

import copy
import json
import math
import re
import signal
import sys
import tempfile
import time
import traceback
from collections import Counter
from collections.abc import Iterator
from pathlib import Path
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = ROOT / "resources" / "examples" / "sgz1000-2000.afc"
RUN_S = 2.0  # simulated time per case
ELEMENTS = 8
TIME_LIMIT_S = 60  # per case
# A case needing more steps is not run (the compiled kernel cannot be interrupted mid-chunk):
# counted as too-long, the run guard's to refuse (issue 13, item 3). The example takes 400.
MAX_STEPS = 2_000_000
# Outcomes that keep the contract (too-long is reported apart); everything else is a breach.
KEPT = ("ok", "refused", "too-long")
# A refusal names its field: the project error's field, or a message opening with a field path.
_NAMED = re.compile(r"^(?:\S+: )?[A-Za-z_][\w.\[\]]*(?: = |: )")


def _shortened(data: dict[str, Any]) -> dict[str, Any]:
    """The example with every scenario lasting RUN_S, its event times scaled into it."""
    for s in data["scenarios"]:
        scale = RUN_S / s["duration_s"]
        s["duration_s"] = RUN_S
        s["loading"]["start_s"] *= scale
        for surge in s["loading"]["surges"]:
            surge["time_s"] *= scale
            surge["duration_s"] *= scale
        if s["jam"] is not None:
            s["jam"]["time_s"] = max(s["jam"]["time_s"] * scale, 1.0)
    data["scenarios"][0]["trips"] = [{"drive": "tail", "time_s": 1.5}]
    data["scenarios"][1]["voltage_dip"] = {"time_s": 1.0, "duration_s": 0.2, "remaining": 0.7}
    data["scenarios"][2]["filling"] = [{"time_s": 0.0, "fill": 1.0}, {"time_s": 1.0, "fill": 0.5}]
    data["drives"][1]["motor"]["model"] = "dq"
    return data


BASE = _shortened(json.loads(EXAMPLE.read_text(encoding="utf-8")))


def _paths(node: Any, path: tuple[Any, ...] = ()) -> Iterator[tuple[tuple[Any, ...], Any]]:
    yield path, node
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _paths(value, (*path, key))
    elif isinstance(node, list):
        for index, value in enumerate(node):
            yield from _paths(value, (*path, index))


ALL = [p for p, _ in _paths(BASE) if p and p[0] != "notes"]


def _get(data: Any, path: tuple[Any, ...]) -> Any:
    for part in path:
        data = data[part]
    return data


LEAVES = [p for p in ALL if not isinstance(_get(BASE, p), dict | list)]
NUMERIC = [p for p in LEAVES if type(_get(BASE, p)) in (int, float)]
CONTAINERS = [p for p in ALL if isinstance(_get(BASE, p), dict | list)]
OBJECTS = [p for p in CONTAINERS if isinstance(_get(BASE, p), dict)]
LISTS = [p for p in CONTAINERS if isinstance(_get(BASE, p), list)]


def _nested(depth: int) -> Any:
    value: Any = 1.0
    for _ in range(depth):
        value = [value]
    return value


SPECIAL = st.sampled_from([
    0, 0.0, -1, -1.0, 1e308, -1e308, 1e20, 10**30, math.nan, math.inf, -math.inf, True, False, None,
    "1", "", "yes", "NaN", [], {}, [1.0], 2.5, 1e-9, -1e-9, 3600.0, 3600.1, 86400.0, 86400.1,
    _nested(40), _nested(3), "\x1b[31m", 2**63, -(2**63), 5e-324,
])
VALUES = st.one_of(SPECIAL, st.floats(), st.integers(min_value=-10**6, max_value=10**6),
                   st.text(max_size=8))


@st.composite
def mutations(draw: st.DrawFn) -> tuple[str, tuple[Any, ...], Any]:
    """One mutation: (kind, path, new value)."""
    kind = draw(st.sampled_from(["number", "number", "number", "leaf", "drop", "container", "unknown",
                                 "shorten"]))
    if kind == "number":
        return kind, draw(st.sampled_from(NUMERIC)), draw(VALUES)
    if kind == "leaf":
        return kind, draw(st.sampled_from(LEAVES)), draw(VALUES)
    if kind == "container":
        return kind, draw(st.sampled_from(CONTAINERS)), draw(SPECIAL)
    if kind == "unknown":
        return kind, draw(st.sampled_from(OBJECTS)), draw(VALUES)
    return kind, draw(st.sampled_from(ALL if kind == "drop" else LISTS)), None


def _apply(data: dict[str, Any], kind: str, path: tuple[Any, ...], value: Any) -> None:
    try:
        parent = _get(data, path[:-1]) if path else None
        target = _get(data, path)
    except (KeyError, IndexError, TypeError):
        return  # an earlier mutation removed or replaced the place
    if kind in ("number", "leaf", "container"):
        parent[path[-1]] = copy.deepcopy(value)
    elif kind == "drop":
        del parent[path[-1]]
    elif kind == "unknown" and isinstance(target, dict):
        target["surplus_field"] = copy.deepcopy(value)
    elif kind == "shorten" and isinstance(target, list) and target:
        target.pop()


@st.composite
def cases(draw: st.DrawFn) -> tuple[dict[str, Any], int]:
    """(mutated document, index of the scenario to run)."""
    data = copy.deepcopy(BASE)
    count = draw(st.sampled_from([1, 1, 1, 2, 3]))
    for kind, path, value in draw(st.lists(mutations(), min_size=count, max_size=count)):
        _apply(data, kind, path, value)
    return data, draw(st.integers(min_value=0, max_value=len(BASE["scenarios"]) - 1))


class _TimeLimitError(Exception):
    pass


def _alarm(signum: int, frame: Any) -> None:
    raise _TimeLimitError


def check(case: tuple[dict[str, Any], int], folder: Path) -> tuple[str, str]:
    """(outcome, detail) of one case; see the module docstring."""
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(TIME_LIMIT_S)
    try:
        return _check(case, folder)
    except _TimeLimitError:
        return "hang", f"more than {TIME_LIMIT_S} s"
    except Exception:
        return "traceback", traceback.format_exc()
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def _check(case: tuple[dict[str, Any], int], folder: Path) -> tuple[str, str]:
    from afc_studio.engine.simulation import Simulation, SolverError
    from afc_studio.project import ProjectError, load_project
    from afc_studio.report.exports import summary_document

    data, index = case
    path = folder / "case.afc"
    path.write_text(json.dumps(data, allow_nan=True), encoding="utf-8")
    try:
        project = load_project(path)
    except ProjectError as exc:
        return ("refused", exc.field) if exc.field else ("unnamed", str(exc))
    if not project.scenarios:
        return "refused", "scenarios"  # the command line says the project has none
    scenario = project.scenarios[min(index, len(project.scenarios) - 1)]
    short = scenario.model_copy(update={"duration_s": min(scenario.duration_s,
                                                          max(RUN_S, scenario.output_interval_s))})
    project = project.model_copy(update={"scenarios": [short]})
    try:
        sim = Simulation(project, None, ELEMENTS)  # what the command line does, errors exit 2
    except (KeyError, ValueError) as exc:
        message = str(exc).strip("'\"")
        return ("refused", message) if _NAMED.match(message) else ("unnamed", message)
    if sim.model.steps > MAX_STEPS:
        # Values that take hours (issue 13, item 3): the run guard's to refuse before the run.
        return "too-long", f"{sim.model.steps} steps of {sim.model.dt:.3g} s"
    try:
        for _ in sim.run():
            pass
    except SolverError as exc:
        return "solver-failure", str(exc)
    summary = summary_document(sim.result())
    json.dumps(summary, allow_nan=False)  # as the command line writes it
    problem = summary_problem(summary, sim)
    return ("bad-summary", problem) if problem else ("ok", "")


def _numbers(node: Any, where: str) -> Iterator[tuple[str, Any]]:
    if isinstance(node, dict):
        for key, value in node.items():
            yield from _numbers(value, f"{where}.{key}")
    elif isinstance(node, list | tuple):
        for k, value in enumerate(node):
            yield from _numbers(value, f"{where}[{k}]")
    else:
        yield where, node


def summary_problem(summary: dict[str, Any], sim: Any) -> str:
    """What makes an exit-0 summary non-finite or self-contradictory (empty if nothing)."""
    for section in ("steady", "extremes", "final"):
        for where, value in _numbers(summary[section], section):
            if value is None and where != "steady.head_load_share_pct":
                return f"{where} is not finite"
    steady = summary["steady"]
    if steady["capacity_t_h"] < 0:
        return f"negative capacity {steady['capacity_t_h']}"
    # The chain's mean speed cannot outrun the motors' synchronous speed through gearbox and
    # sprocket (a motor driven beyond it generates; a few per cent is the most a stable drive
    # reaches). Instantaneous speeds may: the elastic chain swings during a start.
    project = sim.project
    limit = max(60.0 * d.motor.frequency_Hz / d.motor.pole_pairs * math.pi / 30.0
                / d.gearbox.total_ratio * d.sprocket.pitch_radius_m for d in project.drives)
    if abs(steady["chain_speed_m_s"]) > 1.1 * limit:
        return (f"steady chain speed {steady['chain_speed_m_s']:.3f} m/s beyond the synchronous "
                f"{limit:.3f} m/s")
    if not steady["window_s"][1] > steady["window_s"][0]:
        return f"empty steady window {steady['window_s']}"
    return ""


def main(examples: int) -> int:
    """Run ``examples`` cases and print the count of each outcome; exit 1 on any breach."""
    counts: Counter[str] = Counter()
    first: dict[str, str] = {}
    started = time.monotonic()
    with tempfile.TemporaryDirectory() as folder:

        @settings(max_examples=examples, deadline=None, database=None, derandomize=False,
                  suppress_health_check=list(HealthCheck))
        @given(cases())
        def run(case: tuple[dict[str, Any], int]) -> None:
            outcome, detail = check(case, Path(folder))
            counts[outcome] += 1
            first.setdefault(outcome, detail)

        run()
    total = sum(counts.values())
    breaches = {k: v for k, v in counts.items() if k not in KEPT}
    print(f"projects: {total} generated in {time.monotonic() - started:.0f} s: "
          f"{counts['ok']} ran (exit 0, finite and consistent), {counts['refused']} refused naming a field")
    for name in ("too-long", "traceback", "hang", "unnamed", "solver-failure", "bad-summary"):
        print(f"  {name}: {counts[name]}" + (f"  first: {first[name][-600:]}" if name in first else ""))
    return 1 if breaches else 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 10_000))
