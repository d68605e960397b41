"""Running a study: its cases through an executor, the cache, progress, cancel, optimisation.

:class:`StudyRun` is made from a project and one of its studies (checked at once: a study that
cannot run raises :class:`StudyInputError`). Iterating :meth:`StudyRun.run` yields each
:class:`CaseResult` as it arrives: cached cases first, then the computed ones in completion
order, then, with an optimisation, each case the optimiser evaluates (``origin
"optimisation"``). :meth:`StudyRun.cancel` (from any thread) stops it at the next result;
:attr:`StudyRun.progress` says how far it got.
"""

from __future__ import annotations

import math
import queue
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Literal

from afc_studio.project.model import Project
from afc_studio.project.study import Study
from afc_studio.study.budget import check_study_size
from afc_studio.study.cache import CaseCache, run_inputs
from afc_studio.study.cases import Case, check_study, find_study, scenario_index, study_cases
from afc_studio.study.executor import Executor, PoolExecutor
from afc_studio.study.worker import CaseJob, CaseResult, document_digest, job_key

USER_CACHE: Literal["user"] = "user"  # the cache_dir that means the user data folder's cache
MAX_BATCH = 64  # cases per task at most; smaller batches report progress more often
BATCHES_PER_WORKER = 8  # so that the last batches even out the workers' load
Evaluate = Callable[[Sequence[tuple[float, ...]]], list[CaseResult]]


class StudyCancelledError(Exception):
    """Raised inside an optimisation when the study is cancelled."""


@dataclass(frozen=True)
class StudyProgress:
    """How far a study got: cases in total (grows while an optimisation runs), finished
    (``done``, including failures and cached ones), failed (status failed or error), taken
    from the cache, wall time so far and the estimate of what is left (s; None before the
    first computed case)."""

    total: int
    done: int
    failed: int
    cached: int
    elapsed_s: float
    remaining_s: float | None


def default_cache_dir() -> Path:
    """The per-user cache of study cases."""
    from afc_studio.paths import user_data_dir

    return user_data_dir() / "study-cache"


class StudyRun:
    """One run of ``study`` (its name, the Study, or None for the project's first) of
    ``project``. ``executor`` defaults to a :class:`PoolExecutor` on every core, made and
    closed by the run; ``cache_dir`` is the cache folder (default :data:`USER_CACHE`: the
    user data folder's, see :func:`default_cache_dir`; None keeps no cache); ``elements`` overrides the
    project's number of control volumes."""

    def __init__(self, project: Project, study: str | Study | None = None, *,
                 executor: Executor | None = None, elements: int | None = None,
                 cache_dir: Path | Literal["user"] | None = USER_CACHE,
                 batch_size: int | None = None) -> None:
        if isinstance(study, Study):
            self.study = study
        else:
            self.study = find_study(project, study)[1]
        check_study(project, self.study)
        # Counted and costed before a case is built: beyond the limits, refused here.
        self.estimate = check_study_size(project, self.study, elements)
        self.project = project
        self.elements = elements
        document = project.model_dump(mode="json")
        # The study travels in the job, not in the document each worker receives.
        self.document = project.model_copy(update={"studies": [], "compared_runs": {}}).model_dump_json()
        paths = tuple(p.path for p in self.study.parameters)
        self.job = CaseJob(document_digest(self.document), self.study.scenario,
                           scenario_index(project, self.study.scenario), elements, paths,
                           tuple(self.study.figures))
        folder = default_cache_dir() if cache_dir == USER_CACHE else cache_dir
        self.cache = CaseCache(Path(folder), run_inputs(document), job_key(self.job)) if folder else None
        self.cases: list[Case] = study_cases(self.study)
        self.results: dict[int, CaseResult] = {}
        self.warnings: list[str] = []  # what went wrong beside the cases (the cache)
        self.optimisation: dict[str, object] | None = None
        self.executor = executor  # may be set until run() starts
        self._batch_size = batch_size
        self._cancel = threading.Event()
        self._started = 0.0
        self._computed_time = 0.0

    # -- control ---------------------------------------------------------------------------
    def cancel(self) -> None:
        """Stop at the next result (safe from any thread); unfinished cases stay cancelled."""
        self._cancel.set()

    @property
    def cancelled(self) -> bool:
        return self._cancel.is_set()

    @property
    def progress(self) -> StudyProgress:
        results = list(self.results.values())  # one C-level copy: safe against the running thread
        done = len(results)
        computed = sum(1 for r in results if not r.cached)
        elapsed = time.monotonic() - self._started if self._started else 0.0
        remaining = None
        if computed:
            remaining = (elapsed - self._computed_time) / computed * max(len(self.cases) - done, 0)
        failed = sum(1 for r in results if r.status in ("failed", "error"))
        cached = sum(1 for r in results if r.cached)
        return StudyProgress(len(self.cases), done, failed, cached, elapsed, remaining)

    # -- running ---------------------------------------------------------------------------
    def run(self) -> Iterator[CaseResult]:
        """Every case's result as it arrives (see the module's description)."""
        self._started = time.monotonic()
        executor = self.executor or PoolExecutor()
        try:
            yield from self._evaluate(executor, self.cases)
            if self.study.optimisation is not None and not self.cancelled:
                yield from self._optimise(executor)
        except GeneratorExit:  # the caller stopped listening: stop the optimisation thread too
            self.cancel()
            raise
        finally:
            if self.executor is None:
                executor.close()

    def _evaluate(self, executor: Executor, cases: Sequence[Case]) -> Iterator[CaseResult]:
        todo = []
        cached_started = time.monotonic()
        for case in cases:
            hit = self.cache.get(case) if self.cache else None
            if hit is None:
                todo.append(case)
            else:
                self.results[case.index] = hit
                yield hit
        self._computed_time += time.monotonic() - cached_started
        if not todo or self.cancelled:
            return
        size = self._batch_size or max(1, min(MAX_BATCH, math.ceil(
            len(todo) / (BATCHES_PER_WORKER * executor.workers))))
        batches = [todo[k:k + size] for k in range(0, len(todo), size)]
        for batch in executor.run(self.document, self.job, batches, self._cancel):
            for result in batch:
                self._keep(result)
                self.results[result.index] = result
                yield result

    def _keep(self, result: CaseResult) -> None:
        """Cache a finished case; a cache that cannot be written (a full disk, a file where
        its folder should be) is given up with a warning, the study goes on."""
        if self.cache is None:
            return
        try:
            self.cache.put(result)
        except OSError as exc:
            self.warnings.append(f"cache {self.cache.folder}: not written ({exc.strerror or exc}); "
                                 "the rest of the cases are not cached")
            self.cache = None

    def _optimise(self, executor: Executor) -> Iterator[CaseResult]:
        """The optimisation in a thread of its own (scipy calls back; this generator yields)."""
        from afc_studio.study.optimise import optimise

        arrived: queue.Queue[CaseResult | None] = queue.Queue()

        def evaluate(points: Sequence[tuple[float, ...]]) -> list[CaseResult]:
            if self.cancelled:
                raise StudyCancelledError
            start = len(self.cases)
            cases = [Case(start + k, tuple(float(v) for v in p), "optimisation")
                     for k, p in enumerate(points)]
            self.cases.extend(cases)
            found = list(self._evaluate(executor, cases))
            for result in found:
                arrived.put(result)
            if len(found) < len(cases):
                raise StudyCancelledError
            return sorted(found, key=lambda r: r.index)

        def work() -> None:
            try:
                self.optimisation = optimise(self.study, list(self.results.values()), evaluate)
            except StudyCancelledError:
                self.optimisation = {"success": False, "message": "cancelled"}
            except Exception as exc:  # reported in the summary, the cases stay
                self.optimisation = {"success": False, "message": f"{type(exc).__name__}: {exc}"}
            finally:
                arrived.put(None)

        thread = threading.Thread(target=work, name="study-optimisation", daemon=True)
        thread.start()
        while (result := arrived.get()) is not None:
            yield result
        thread.join()

    # -- what it found -----------------------------------------------------------------------
    def ordered_results(self) -> list[CaseResult]:
        """A result for every case in case order (``cancelled`` where none arrived)."""
        nan = {f.name: math.nan for f in self.study.figures}
        return [self.results.get(c.index) or CaseResult(c.index, c.values, "cancelled", figures=nan,
                                                        origin=c.origin) for c in self.cases]


def run_study(project: Project, study: str | Study | None = None, *, executor: Executor | None = None,
              elements: int | None = None, cache_dir: Path | Literal["user"] | None = USER_CACHE) -> StudyRun:
    """Run a study to its end and return it (``ordered_results()``, ``optimisation``)."""
    run = StudyRun(project, study, executor=executor, elements=elements, cache_dir=cache_dir)
    for _ in run.run():
        pass
    return run

