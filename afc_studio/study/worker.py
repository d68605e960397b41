"""What runs on a worker: a batch of cases of one study against one project document.

Everything a worker needs travels with the task: the project document (JSON text, sent once
per worker and kept here, parsed once, by its digest) and a :class:`CaseJob`. A case that
fails (values that make an invalid project, a solver failure, a run that cannot be
summarised) comes back with its message; the batch itself never raises for one case.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

from afc_studio.project.model import Project
from afc_studio.project.study import StudyFigure
from afc_studio.study.cases import Case, Origin, StudyInputError, apply_case

# ok: computed; failed: the case itself fails (deterministic, cached); error: the worker or
# the transport failed (not cached, rerun next time); cancelled: not run.
Status = Literal["ok", "failed", "error", "cancelled"]
FAILURES = (ValueError, KeyError, IndexError, ZeroDivisionError, ArithmeticError)


@dataclass(frozen=True)
class CaseJob:
    """The study as a worker sees it: base scenario (name and position), elements (None =
    the project's), the parameter paths and the figures."""

    digest: str
    scenario: str
    scenario_index: int
    elements: int | None
    paths: tuple[str, ...]
    figures: tuple[StudyFigure, ...]


@dataclass(frozen=True)
class CaseResult:
    """One finished (or failed, or cancelled) case.

    ``figures`` maps each study figure's name to its value (NaN when the case failed);
    ``wall_time_s`` is the case's time on its worker (0 when cached or not run);
    ``cached`` says it came from the cache instead of a run.
    """

    index: int
    values: tuple[float, ...]
    status: Status
    message: str = ""
    figures: dict[str, float] = field(default_factory=dict)
    wall_time_s: float = 0.0
    origin: Origin = "study"
    cached: bool = False

    def to_json(self) -> dict[str, Any]:
        """The cache's form (NaN and ∞ kept: Python's JSON writes them)."""
        return {"status": self.status, "message": self.message, "figures": self.figures,
                "wall_time_s": self.wall_time_s}


_PROJECTS: dict[str, tuple[Project, dict[str, Any]]] = {}
_RUNS = [0]  # engine runs in this process (the resume test counts them)


def engine_runs() -> int:
    """How many cases this process has run through the engine."""
    return _RUNS[0]


def remember(document: str, digest: str) -> None:
    """Parse and keep the project document (a process pool's initializer)."""
    if digest not in _PROJECTS:
        project = Project.model_validate_json(document)
        _PROJECTS.clear()  # one study at a time per worker; do not pile up projects
        _PROJECTS[digest] = (project, project.model_dump(mode="json"))


def run_batch(document: str | None, job: CaseJob, cases: Sequence[Case]) -> list[CaseResult]:
    """Run each case; ``document`` may be None once :func:`remember` has seen the digest."""
    if job.digest not in _PROJECTS:
        if document is None:
            raise RuntimeError("the worker has not received the project document")
        remember(document, job.digest)
    _, data = _PROJECTS[job.digest]
    return [run_case(data, job, case) for case in cases]


def run_case(data: dict[str, Any], job: CaseJob, case: Case) -> CaseResult:
    """One case: set its values on a copy of the project's JSON form, run, read the figures."""
    from afc_studio.engine.result import SimulationResult
    from afc_studio.engine.simulation import Simulation, SolverError
    from afc_studio.study.figures import CaseKeeper, RunFigures, needs_history, read_figure

    started = time.perf_counter()
    nan = {f.name: math.nan for f in job.figures}

    def failed(message: str) -> CaseResult:
        return CaseResult(case.index, case.values, "failed", message, nan,
                          time.perf_counter() - started, case.origin)

    try:
        project = apply_case(data, job.scenario_index, job.paths, case.values)
        # The whole history only for the figures that read the full summary; else the run
        # keeps none, and the case only the few series (and the steady window) it reads.
        history = needs_history(job.figures)
        sim = Simulation(project, job.scenario, job.elements, history=history)
        _RUNS[0] += 1
        if history:
            result = sim.run_to_end()
            assert isinstance(result, SimulationResult)  # a study's runs stay in memory (no store)
            run = RunFigures.of_history(result, project)
        else:
            keeper = CaseKeeper(sim.meta)
            for chunk in sim.run():
                keeper.add(chunk)
            run = keeper.figures(sim.result().meta, project)
        figures = {f.name: read_figure(f, run) for f in job.figures}
    except StudyInputError as exc:
        return failed(str(exc))
    except SolverError as exc:
        return failed(str(exc))
    except FAILURES as exc:
        return failed(f"{type(exc).__name__}: {exc}")
    return CaseResult(case.index, case.values, "ok", "", figures, time.perf_counter() - started, case.origin)


def document_digest(document: str) -> str:
    """The digest a worker keeps a document by (sha256 of its text)."""
    import hashlib

    return hashlib.sha256(document.encode()).hexdigest()


def job_key(job: CaseJob) -> str:
    """A stable text of the job for the cache key."""
    return json.dumps({"scenario": job.scenario, "elements": job.elements, "paths": job.paths,
                       "figures": [f.model_dump() for f in job.figures]}, sort_keys=True)


def warm_up() -> None:
    """Load the compiled kernel: a 1 s start-up of the shipped example at n = 8."""
    from afc_studio.engine.simulation import Simulation
    from afc_studio.paths import example_project
    from afc_studio.project.io import load_project

    project = load_project(example_project())
    project.scenarios = [project.scenarios[0].model_copy(update={"duration_s": 1.0})]
    Simulation(project, elements=8).run_to_end()
