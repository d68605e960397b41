"""Where a study's cases run: in this process, on a local process pool, or on a Dask cluster.

Every back-end takes batches of cases and hands back each batch's results as soon as it
finishes (:meth:`Executor.run`, a generator in completion order); setting the ``cancel``
event stops it at the next completion, dropping what has not started. The project document
goes to each worker once: the pool's initializer, a broadcast ``scatter`` on Dask.

- :class:`SerialExecutor`: one batch after the other, here (tests, one-case evaluations).
- :class:`PoolExecutor`: ``concurrent.futures.ProcessPoolExecutor`` on the ``forkserver``
  context where there is one (else ``spawn``): never a fork of the threaded, Qt-carrying
  parent, but of a clean server that has imported the engine and loaded the compiled kernel
  once (:mod:`afc_studio.study.warm`), so a worker, or a new pool, starts in a fraction of a
  second instead of a few seconds each. When a worker dies the pool breaks;
  the unfinished batches are resubmitted on a new pool (up to :data:`MAX_RESTARTS` times,
  then recorded as errors).
- :class:`DaskExecutor`: a ``dask.distributed.Client`` on an existing scheduler; Dask itself
  reschedules the tasks of a lost worker.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
import threading
import uuid
from abc import ABC, abstractmethod
from collections.abc import Iterator, Sequence
from pathlib import Path
from types import TracebackType
from typing import Any

from afc_studio.study.cases import Case
from afc_studio.study.worker import CaseJob, CaseResult, remember, run_batch

MAX_RESTARTS = 3
POLL_S = 0.1  # how often a waiting executor looks at the cancel event
Batch = Sequence[Case]


def lost(batch: Batch, message: str) -> list[CaseResult]:
    """Error results for a batch whose worker or transport failed."""
    return [CaseResult(c.index, c.values, "error", message, origin=c.origin) for c in batch]


class Executor(ABC):
    """Runs batches of cases; a context manager that releases its workers on exit."""

    @property
    @abstractmethod
    def workers(self) -> int:
        """How many cases can run at once."""

    @abstractmethod
    def run(self, document: str, job: CaseJob, batches: Sequence[Batch],
            cancel: threading.Event) -> Iterator[list[CaseResult]]:
        """Each batch's results as it finishes; stops early once ``cancel`` is set."""

    @abstractmethod
    def close(self) -> None:
        """Release the workers."""

    def __enter__(self) -> Executor:
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()


class SerialExecutor(Executor):
    """Every case in this process, one after the other."""

    @property
    def workers(self) -> int:
        return 1

    def run(self, document: str, job: CaseJob, batches: Sequence[Batch],
            cancel: threading.Event) -> Iterator[list[CaseResult]]:
        for batch in batches:
            if cancel.is_set():
                return
            yield run_batch(document, job, batch)

    def close(self) -> None:
        """Nothing to release: the cases ran here."""


class PoolExecutor(Executor):
    """A local pool of ``workers`` processes (default: the number of cores)."""

    def __init__(self, workers: int | None = None) -> None:
        self._workers = workers or os.cpu_count() or 1
        self._pool: cf.ProcessPoolExecutor | None = None
        self._digest = ""
        self.restarts = 0  # pools replaced after a worker died

    @property
    def workers(self) -> int:
        return self._workers

    def worker_pids(self) -> list[int]:
        """Process ids of the current pool's workers (for monitoring; empty before the first task)."""
        processes = getattr(self._pool, "_processes", None) or {}  # CPython keeps them here
        return [int(pid) for pid in processes]

    def _ensure_pool(self, document: str, digest: str) -> cf.ProcessPoolExecutor:
        if self._pool is None or self._digest != digest:
            self.close()
            self._pool = cf.ProcessPoolExecutor(
                self._workers, mp_context=pool_context(),
                initializer=remember, initargs=(document, digest),
            )
            self._digest = digest
        return self._pool

    def run(self, document: str, job: CaseJob, batches: Sequence[Batch],
            cancel: threading.Event) -> Iterator[list[CaseResult]]:
        pending = dict(enumerate(batches))
        restarts = 0
        while pending and not cancel.is_set():
            pool = self._ensure_pool(document, job.digest)
            futures = {pool.submit(run_batch, None, job, batch): k for k, batch in pending.items()}
            try:
                yield from self._collect(futures, pending, cancel)
            except cf.process.BrokenProcessPool:
                # A worker died: everything unfinished goes to a fresh pool.
                self.close()
                restarts += 1
                self.restarts += 1
                if restarts > MAX_RESTARTS:
                    for batch in pending.values():
                        yield lost(batch, "a worker process died (pool restarted too often)")
                    return
            finally:
                for future in futures:
                    future.cancel()

    @staticmethod
    def _collect(futures: dict[cf.Future[list[CaseResult]], int], pending: dict[int, Batch],
                 cancel: threading.Event) -> Iterator[list[CaseResult]]:
        waiting = set(futures)
        while waiting and not cancel.is_set():
            done, waiting = cf.wait(waiting, timeout=POLL_S, return_when=cf.FIRST_COMPLETED)
            for future in done:
                results = future.result()  # BrokenProcessPool goes to the caller
                yield results
                del pending[futures[future]]

    def close(self) -> None:
        if self._pool is not None:
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = None


def pool_context() -> multiprocessing.context.BaseContext:
    """The fork server preloaded with the warm engine, or spawn where there is no fork server."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(["afc_studio.study.warm"])
    return context


class DaskExecutor(Executor):
    """An existing Dask cluster: its scheduler's address (``tcp://HOST:8786``), a scheduler
    file, or a ``dask.distributed.Client`` made by the caller (then not closed here)."""

    def __init__(self, address: str | None = None, scheduler_file: Path | None = None,
                 client: Any = None, timeout_s: float = 10.0) -> None:
        from dask.distributed import Client

        self._own = client is None
        if client is None:
            # dask.distributed is not typed.
            client = (Client(scheduler_file=str(scheduler_file), timeout=timeout_s)  # type: ignore[no-untyped-call]
                      if scheduler_file is not None
                      else Client(address, timeout=timeout_s))  # type: ignore[no-untyped-call]
        self.client = client

    @property
    def workers(self) -> int:
        return max(1, int(sum(self.client.nthreads().values())))

    def run(self, document: str, job: CaseJob, batches: Sequence[Batch],
            cancel: threading.Event) -> Iterator[list[CaseResult]]:
        from dask.distributed import wait

        shared = self.client.scatter(document, broadcast=True, hash=False)
        token = uuid.uuid4().hex[:8]
        futures = {
            self.client.submit(run_batch, shared, job, batch, pure=False,
                               key=f"afc-study-{token}-{k}"): batch
            for k, batch in enumerate(batches)
        }
        pending = set(futures)
        try:
            while pending and not cancel.is_set():
                try:  # a short wait, so that cancel is seen
                    done = wait(pending, timeout=POLL_S,  # type: ignore[no-untyped-call]
                                return_when="FIRST_COMPLETED").done
                except TimeoutError:
                    continue
                for future in done:
                    pending.discard(future)
                    yield self._result(future, futures[future])
        finally:
            self.client.cancel(list(futures))
            self.client.cancel([shared])

    @staticmethod
    def _result(future: Any, batch: Batch) -> list[CaseResult]:
        try:
            return list(future.result())
        except Exception as exc:  # a task Dask gave up on (e.g. its workers kept dying)
            return lost(batch, f"{type(exc).__name__}: {exc}")

    def close(self) -> None:
        if self._own:
            self.client.close()


def make_executor(workers: int | None = None, scheduler: str | None = None) -> Executor:
    """A Dask executor for ``scheduler`` (an address, or a scheduler file's path ending in
    .json), else a local pool of ``workers`` processes (default: the core count)."""
    if scheduler:
        if scheduler.endswith(".json") or Path(scheduler).is_file():
            return DaskExecutor(scheduler_file=Path(scheduler))
        return DaskExecutor(scheduler)
    return PoolExecutor(workers)
