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
import contextlib
import json
import multiprocessing
import os
import re
import signal
import stat
import threading
import time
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
# A Dask cluster without a connected scheduler, or without a worker, this long is lost: the
# cases not finished are reported as errors instead of waiting for ever.
LOST_AFTER_S = 10.0
Batch = Sequence[Case]


def max_workers() -> int:
    """The most local worker processes a pool takes: one per core (a case fills a core; more
    only add memory, ~100 MB each, and start-up)."""
    return os.cpu_count() or 1


class ExecutorInputError(ValueError):
    """An executor that cannot be made as asked (workers out of range, a bad scheduler)."""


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
        most = max_workers()
        if workers is not None and not 1 <= workers <= most:
            raise ExecutorInputError(f"workers = {workers}: must be from 1 to {most} (the cores "
                                     "of this machine)")
        self._workers = workers or most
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
                initializer=start_worker, initargs=(document, digest, os.getpid()),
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
        """Stop the workers now (a batch they are running is dropped: its cases stay
        unfinished) and release the pool."""
        if self._pool is not None:
            processes = list((getattr(self._pool, "_processes", None) or {}).values())
            self._pool.shutdown(wait=False, cancel_futures=True)
            for process in processes:  # do not wait for a running batch to end
                if process.is_alive():
                    process.terminate()
            for process in processes:
                process.join(timeout=5.0)
            self._pool = None


def start_worker(document: str, digest: str, parent: int) -> None:
    """A pool worker's start: Ctrl-C is the study's (it stops the workers), the worker ends
    with the study's process even when that is killed, and the document is parsed once."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threading.Thread(target=_exit_with, args=(parent,), name="exit-with-parent", daemon=True).start()
    remember(document, digest)


def _exit_with(parent: int) -> None:
    """End this process as soon as process ``parent`` has ended (a pidfd where Linux has
    one, else a look twice a second). POSIX only: elsewhere the workers end with the pool's
    shutdown, as before."""
    import select

    if os.name != "posix":  # os.kill(pid, 0) would end the process there, not look at it
        return
    try:
        handle = os.pidfd_open(parent)
    except (AttributeError, OSError):
        handle = -1
    if handle >= 0:
        select.select([handle], [], [])
    else:
        while _alive(parent):
            time.sleep(0.5)
    os._exit(1)


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def pool_context() -> multiprocessing.context.BaseContext:
    """The fork server preloaded with the warm engine, or spawn where there is no fork server."""
    if "forkserver" not in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("spawn")
    context = multiprocessing.get_context("forkserver")
    context.set_forkserver_preload(["afc_studio.study.warm"])
    return context


class DaskExecutor(Executor):
    """An existing Dask cluster: its scheduler's address (``tcp://HOST:8786``), a scheduler
    file, or a ``dask.distributed.Client`` made by the caller (then not closed here). A
    scheduler file is read here (a small JSON object with the ``address``), never waited for;
    a malformed address is refused before anything connects (:func:`scheduler_address`)."""

    def __init__(self, address: str | None = None, scheduler_file: Path | None = None,
                 client: Any = None, timeout_s: float = 10.0) -> None:
        from dask.distributed import Client

        self._own = client is None
        if client is None:
            target = read_scheduler_file(scheduler_file) if scheduler_file is not None else address
            # dask.distributed is not typed.
            client = Client(scheduler_address(target or ""), timeout=timeout_s)  # type: ignore[no-untyped-call]
        self.client = client

    @property
    def workers(self) -> int:
        return max(1, int(sum(self.client.nthreads().values())))

    def run(self, document: str, job: CaseJob, batches: Sequence[Batch],
            cancel: threading.Event) -> Iterator[list[CaseResult]]:
        shared = self.client.scatter(document, broadcast=True, hash=False)
        token = uuid.uuid4().hex[:8]
        futures = {
            self.client.submit(run_batch, shared, job, batch, pure=False,
                               key=f"afc-study-{token}-{k}"): batch
            for k, batch in enumerate(batches)
        }
        try:
            yield from self._collect(futures, cancel)
        finally:
            with contextlib.suppress(Exception):  # a lost scheduler: nothing left to cancel there
                self.client.cancel([*futures, shared])

    def _collect(self, futures: dict[Any, Batch], cancel: threading.Event) -> Iterator[list[CaseResult]]:
        """Each batch as it finishes; the rest as errors once the cluster is lost."""
        from dask.distributed import wait

        pending = set(futures)
        healthy = time.monotonic()
        while pending and not cancel.is_set():
            try:  # a short wait, so that cancel is seen
                done = wait(pending, timeout=POLL_S,  # type: ignore[no-untyped-call]
                            return_when="FIRST_COMPLETED").done
            except TimeoutError:
                done = set()
            except Exception as exc:  # FuturesCancelledError: the client lost its scheduler
                yield from self._give_up(futures, pending, _cancel_reason(exc))
                return
            for future in done:
                pending.discard(future)
                yield self._result(future, futures[future])
            problem = self._trouble()
            if not problem:
                healthy = time.monotonic()
            elif time.monotonic() - healthy > LOST_AFTER_S:
                yield from self._give_up(futures, pending, f"{problem} for {LOST_AFTER_S:g} s")
                return

    def _give_up(self, futures: dict[Any, Batch], pending: set[Any],
                 problem: str) -> Iterator[list[CaseResult]]:
        """The pending batches: those that finished after all, the others as errors."""
        for future in pending:
            if getattr(future, "status", "") == "finished":
                yield self._result(future, futures[future])
            else:
                yield lost(futures[future], f"not run: {problem}")

    def _trouble(self) -> str:
        """What keeps the cluster from computing now ("" when it can)."""
        status = getattr(self.client, "status", "running")
        if status != "running":
            return f"the Dask scheduler was lost (client {status})"
        try:
            workers = self.client.scheduler_info().get("workers", {})
        except Exception:  # any failure to ask is a lost scheduler
            return "the Dask scheduler does not answer"
        return "" if workers else "the Dask cluster has no worker"

    @staticmethod
    def _result(future: Any, batch: Batch) -> list[CaseResult]:
        try:
            return list(future.result())
        except Exception as exc:
            # run_batch turns a case's own failure into its result, so a task that raises is one
            # Dask did not run to its end: cancelled with the lost worker that held the project
            # document, or given up on after its workers kept dying.
            from dask.distributed import CancelledError

            cancelled = isinstance(exc, CancelledError)
            reason = _cancel_reason(exc) if cancelled else f"{type(exc).__name__}: {exc}"
            return lost(batch, f"not run: {reason}")

    def close(self) -> None:
        if self._own:
            with contextlib.suppress(Exception):  # a lost scheduler: the client is closed anyway
                self.client.close(timeout=5)


def _cancel_reason(exc: Exception) -> str:
    """Why Dask cancelled the study's futures, in a few words."""
    text = str(exc)
    if "scheduler-connection-lost" in text or "lost the connection" in text:
        return "the Dask scheduler was lost"
    found = re.search(r"reason: ([^\n.]{1,80})", text)
    return f"Dask cancelled the cases ({found.group(1).strip() if found else type(exc).__name__})"


# A scheduler's address: tcp://HOST:PORT (or HOST:PORT); HOST a name, IPv4 or [IPv6].
_ADDRESS = re.compile(r"^(?:(?P<scheme>[a-z][a-z0-9+.-]*)://)?(?P<host>\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+)"
                      r":(?P<port>[0-9]{1,5})$")
MAX_SCHEDULER_FILE_BYTES = 1_000_000  # Dask writes a few hundred bytes


def scheduler_address(text: str) -> str:
    """``text`` as a Dask scheduler address ``tcp://HOST:PORT``; :class:`ExecutorInputError`
    naming what is wrong (TLS and other protocols need settings this command does not take)."""
    shown = json.dumps(text[:80])
    match = _ADDRESS.match(text)
    if match is None:
        raise ExecutorInputError(f"--scheduler = {shown}: not a scheduler address; give "
                                 "tcp://HOST:PORT (e.g. tcp://127.0.0.1:8786) or a scheduler file (.json)")
    scheme = match.group("scheme") or "tcp"
    if scheme != "tcp":
        raise ExecutorInputError(f"--scheduler = {shown}: the {scheme}:// protocol is not supported "
                                 "(TLS needs certificates this command does not take); use tcp://HOST:PORT")
    port = int(match.group("port"))
    if not 1 <= port <= 65535:
        raise ExecutorInputError(f"--scheduler = {shown}: port {port} must be from 1 to 65535")
    return f"tcp://{match.group('host')}:{port}"


def read_scheduler_file(path: Path) -> str:
    """The ``address`` in a Dask scheduler file: a regular file of at most 1 MB holding a JSON
    object; :class:`ExecutorInputError` naming the file and what is wrong (never waits for one
    that does not exist, never reads a FIFO)."""
    where = f"--scheduler {path}"
    try:
        info = path.stat()
    except OSError as exc:
        raise ExecutorInputError(f"{where}: cannot read the scheduler file ({exc.strerror})") from None
    if not stat.S_ISREG(info.st_mode):
        raise ExecutorInputError(f"{where}: not a regular file (a folder, FIFO or device); give the "
                                 "scheduler file dask-scheduler --scheduler-file wrote")
    if info.st_size > MAX_SCHEDULER_FILE_BYTES:
        raise ExecutorInputError(f"{where}: {info.st_size} bytes: too large for a scheduler file "
                                 f"(at most {MAX_SCHEDULER_FILE_BYTES})")
    try:
        with path.open("rb") as handle:
            data = json.loads(handle.read(MAX_SCHEDULER_FILE_BYTES + 1).decode("utf-8"))
    except OSError as exc:
        raise ExecutorInputError(f"{where}: cannot read the scheduler file ({exc.strerror})") from None
    except (UnicodeDecodeError, json.JSONDecodeError, RecursionError):
        raise ExecutorInputError(f"{where}: not a scheduler file (not JSON text)") from None
    address = data.get("address") if isinstance(data, dict) else None
    if not isinstance(address, str):
        raise ExecutorInputError(f"{where}: not a scheduler file (no \"address\" text in a JSON object)")
    return address


def resolve_scheduler(scheduler: str) -> str:
    """The scheduler address ``scheduler`` names: itself (checked), or the address in the
    scheduler file it names (ending in .json, or an existing path)."""
    if scheduler.endswith(".json") or os.path.lexists(scheduler):
        return scheduler_address(read_scheduler_file(Path(scheduler)))
    return scheduler_address(scheduler)


def make_executor(workers: int | None = None, scheduler: str | None = None,
                  timeout_s: float = 10.0) -> Executor:
    """A Dask executor for ``scheduler`` (see :func:`resolve_scheduler`; connected within
    ``timeout_s``), else a local pool of ``workers`` processes (default: the core count).
    Raises :class:`ExecutorInputError` for bad input before connecting."""
    if scheduler is not None:
        return DaskExecutor(resolve_scheduler(scheduler), timeout_s=timeout_s)
    return PoolExecutor(workers)
