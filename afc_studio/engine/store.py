"""The on-disk result store: a run streamed to an HDF5 file while it is computed, read lazily.

Layout of a store (one run per file):

- file attributes: ``format`` (:data:`FORMAT`), ``version``, ``meta`` (the run's ``meta``
  as JSON), ``signals`` (the signal names in the engine's order, JSON), ``samples`` (rows
  written) and, written last of all, ``complete`` = True;
- ``time`` (samples,) in s, and ``signals/NAME`` (samples,) or (samples, elements) with the
  attributes ``unit`` and ``description``.

Datasets are chunked by rows (and by columns for wide per-volume signals, so one volume is
read without the others), compressed with Blosc-LZ4 (fast: the store must not slow a run
down; ``hdf5plugin`` provides the filter) and carry a Fletcher-32 checksum per chunk (version
2), which HDF5 verifies on every read: a damaged chunk is a :class:`DamagedStoreError` naming
the file, the run and the signal, never numbers that silently changed. Rows are buffered and
written a whole chunk at a time, so a chunk is compressed once, on a writer thread.

A store is written under a temporary name beside its path (``.NAME.afc-PID-XXXX.tmp``, as
:mod:`afc_studio.atomic` names them) and renamed to its path when the run has ended, so an
earlier store of that name survives a failed or killed run. A store whose ``complete`` flag is
missing was written by a run that was killed (or by a machine that crashed):
:func:`open_store` refuses it with :class:`IncompleteStoreError`, naming the file, so it is
never read as a finished run.

A store is read only when it is a store of this layout and nothing else (:func:`check_run`):
no external links, external raw storage or virtual datasets (which would read other files),
numeric datasets whose rows agree with the ``samples`` attribute and whose chunks are all
there, checked before anything is read or allocated.
"""

from __future__ import annotations

import contextlib
import ctypes
import errno
import functools
import json
import math
import os
import queue
import re
import sys
import threading
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

import h5py
import hdf5plugin
import numpy as np

from afc_studio.atomic import commit, temporary_beside
from afc_studio.engine.result import SimulationResult, write_csv
from afc_studio.files_policy import InputError, check_regular

FORMAT = "afc-studio-run"
VERSION = 2  # 2: every dataset with a Fletcher-32 checksum per chunk; 1 is still read
MAX_STORE_BYTES = 1 << 40  # a store is read lazily: any size a disk holds, but a regular file
MAX_COLUMNS = 4096  # volumes of a per-volume signal (the engine allows 2000)
MAX_OBJECTS = 10_000  # groups and datasets of a sidecar: a few per signal and run
MAX_DEPTH = 4  # sidecar → run → signals → dataset
MAX_TEXT_BYTES = 16 << 20  # a text attribute: a run's meta is kilobytes
# What h5py raises for a damaged file, by the part of HDF5 that meets the damage.
HDF5_ERRORS = (OSError, RuntimeError, KeyError, TypeError, IndexError, ValueError)
SUFFIX = ".afcrun.h5"
BUFFER_VALUES = 1 << 18  # values per block written: 2 MB (h5py holds the GIL while it writes one)
MAX_CHUNK_ROWS = 4096
CHUNK_COLUMNS = 64  # volumes per chunk of a per-volume signal: one volume reads 1/(n/64)
READ_BLOCK_VALUES = 1 << 18  # values read at a time by :meth:`StoredResult.blocks` (2 MB)
# Samples of one volume's series per piece: its rainflow count takes ~4 times its size.
ELEMENT_BLOCK_ROWS = 1 << 16
M_MMAP_THRESHOLD = -3  # mallopt's parameter number, from glibc's malloc.h
MMAP_THRESHOLD_BYTES = 1 << 20
QUEUED_CHUNKS = 2  # chunks waiting for the writer thread, at most (each ≤ 4 MB, see Simulation)
# Blosc's LZ4 with byte shuffling: GB/s, where zlib or LZF would take longer than the run.
COMPRESSION = dict(hdf5plugin.Blosc(cname="lz4", clevel=1, shuffle=hdf5plugin.Blosc.SHUFFLE),
                   fletcher32=True)


class StoreError(ValueError):
    """A file that is not a result store of AFC Studio, or cannot be read."""


class IncompleteStoreError(StoreError):
    """A store whose run never finished writing it (killed, or the machine stopped)."""


class DamagedStoreError(StoreError):
    """A store whose data fails its checksum (a damaged chunk), or cannot be read back."""


@functools.cache
def bound_heap() -> None:
    """Fix glibc's mmap threshold at :data:`MMAP_THRESHOLD_BYTES` (once per process).

    glibc raises the threshold whenever a big block is freed, after which blocks of that size
    come from the heap; a long run's chunks of varying size then fragment it and its resident
    memory creeps up with simulated time. Fixed, every chunk-sized array is mapped and given
    back when freed, so a streamed run's memory stays flat. Elsewhere: nothing to do."""
    if sys.platform.startswith("linux"):
        with contextlib.suppress(OSError, AttributeError):
            ctypes.CDLL("libc.so.6").mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD_BYTES)


def chunk_rows(row_values: int) -> int:
    """Rows per chunk (a power of two) for ``row_values`` values per sample: ~256 k values
    buffered at most, at least 64 rows."""
    rows = BUFFER_VALUES // max(row_values, 1)
    return int(min(MAX_CHUNK_ROWS, max(64, 1 << max(0, int(math.log2(max(rows, 1)))))))


def row_width(result: SimulationResult) -> tuple[int, int]:
    """(values per sample, rows per chunk) of a store of ``result``'s signals."""
    width = 1 + sum(int(np.prod(v.shape[1:])) for v in result.signals.values())
    return width, chunk_rows(width)


def _plain(value: Any) -> Any:
    """``value`` with NumPy scalars and arrays as JSON's numbers and lists."""
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    return value


def _meta_text(meta: Mapping[str, Any]) -> str:
    return json.dumps(_plain(dict(meta)), allow_nan=True)


class StoreWriter:
    """Appends the chunks of one run to a new store at ``path`` (which it replaces when
    closed; until then the store is a temporary file beside it, and an earlier store at
    ``path`` is untouched).

    A writer thread gathers the chunks into whole chunks of rows, compresses and writes
    them while the (GIL-free) kernel computes the next ones; at most :data:`QUEUED_CHUNKS`
    chunks wait, so memory stays bounded. :meth:`close` writes the final ``meta`` and then
    the completion flag; a writer that is never closed leaves a store :func:`open_store`
    reports as incomplete. An error of the writer thread is raised by the next call."""

    def __init__(self, path: str | Path, meta: Mapping[str, Any]) -> None:
        bound_heap()
        self.path = Path(path)
        self.temporary = temporary_beside(self.path)
        # No chunk cache: whole chunks are written, each once. HDF5's default cache (1 MB
        # per dataset) made a long run's resident memory grow by ~200 MB over its first
        # hours (measured), and cost time.
        try:
            self._file = h5py.File(self.temporary, "w", rdcc_nbytes=0)
        except BaseException:
            self.temporary.unlink(missing_ok=True)
            raise
        attrs = self._file.attrs
        put_text(attrs, "format", FORMAT)
        attrs["version"], attrs["complete"], attrs["samples"] = VERSION, False, 0
        put_text(attrs, "meta", _meta_text(meta))
        self._file.flush()
        self._pending: list[SimulationResult] = []
        self._pending_rows = 0
        self._rows = 0
        self._chunk = 0
        self._datasets: dict[str, h5py.Dataset] = {}
        self._queue: queue.Queue[SimulationResult | None] = queue.Queue(QUEUED_CHUNKS)
        self._failure: BaseException | None = None
        self._thread = threading.Thread(target=self._writer, name=f"store {self.path.name}", daemon=True)
        self._thread.start()

    def append(self, chunk: SimulationResult) -> None:
        """Add a chunk's samples (written by the writer thread)."""
        self._raise_failure()
        if len(chunk):
            self._queue.put(chunk)

    def _writer(self) -> None:
        """The writer thread: chunks from the queue to the file until None, then the rest."""
        while (chunk := self._queue.get()) is not None:
            if self._failure is None:  # after a failure: drained, the caller is told
                self._guarded(self._add, chunk)
        if self._failure is None and self._datasets:
            self._guarded(self._write, False)

    def _guarded(self, action: Any, argument: Any) -> None:
        try:
            action(argument)
        except OSError as exc:
            self._failure = plain_os_error(exc, self.path)
        except BaseException as exc:
            self._failure = exc

    def _add(self, chunk: SimulationResult) -> None:
        if not self._datasets:
            self._create(chunk)
        self._pending.append(chunk)
        self._pending_rows += len(chunk)
        if self._pending_rows >= self._chunk:
            self._write(True)

    def _create(self, first: SimulationResult) -> None:
        self._chunk = row_width(first)[1]
        group = self._file.create_group("signals")
        self._datasets["time"] = self._dataset(self._file, "time", first.time)
        put_text(self._file["time"].attrs, "unit", "s")
        for name, data in first.signals.items():
            dataset = self._dataset(group, name, data)
            put_text(dataset.attrs, "unit", first.units.get(name, ""))
            put_text(dataset.attrs, "description", first.descriptions.get(name, ""))
            self._datasets[name] = dataset
        put_text(self._file.attrs, "signals", json.dumps(list(first.signals)))

    def _dataset(self, group: h5py.Group, name: str, like: np.ndarray) -> h5py.Dataset:
        columns = tuple(like.shape[1:])
        chunks = (self._chunk, *(min(c, CHUNK_COLUMNS) for c in columns))
        return group.create_dataset(name, shape=(0, *columns), maxshape=(None, *columns),
                                    dtype=like.dtype, chunks=chunks, **COMPRESSION)

    def _write(self, whole_chunks: bool) -> None:
        """Write the buffered rows: only whole chunks (the rest stays buffered) unless at the end."""
        rows = self._pending_rows - (self._pending_rows % self._chunk if whole_chunks else 0)
        if rows == 0:
            return
        # One chunk pending (the simulation's chunks end on the store's): written as it is.
        joined = (self._pending[0] if len(self._pending) == 1
                  else SimulationResult.concatenate(self._pending, {}))
        start, end = self._rows, self._rows + rows
        for name, dataset in self._datasets.items():
            data = joined.time if name == "time" else joined.signals[name]
            dataset.resize(end, axis=0)
            dataset[start:end] = data[:rows]
        rest = self._pending_rows - rows
        self._pending = [_rows(joined, slice(rows, None))] if rest else []
        self._pending_rows, self._rows = rest, end
        self._file.attrs["samples"] = end
        self._file.flush()  # the file stays readable (and says how far it got) if the run is killed

    def _stop_writer(self) -> None:
        if self._thread.is_alive():
            self._queue.put(None)
            self._thread.join()

    def _raise_failure(self) -> None:
        if self._failure is not None:
            failure, self._failure = self._failure, None
            raise failure

    def close(self, meta: Mapping[str, Any]) -> None:
        """Write what is queued and the final ``meta``, then mark the store complete."""
        if not self._file:
            return
        self._stop_writer()
        self._raise_failure()
        try:
            put_text(self._file.attrs, "meta", _meta_text(meta))
            self._file.flush()
            self._file.attrs["complete"] = True  # last: a store without it was never finished
            self._file.close()
        except OSError as exc:
            raise plain_os_error(exc, self.path) from None
        commit(self.temporary, self.path)

    def abandon(self) -> None:
        """Close without the completion flag and remove the temporary file (the run did not
        end normally, or its store could not be written): an earlier store is left as it was."""
        self._stop_writer()
        with contextlib.suppress(OSError, RuntimeError):
            if self._file:
                self._file.close()
        self.temporary.unlink(missing_ok=True)


def plain_os_error(exc: OSError, path: Path) -> OSError:
    """HDF5's write error as the system's: its ``errno`` (HDF5 gives it only in its text,
    ``errno = 28``) and message, so that a full disk reads "No space left on device"."""
    found = re.search(r"errno = (\d+)", str(exc))
    number = exc.errno or (int(found.group(1)) if found else 0)
    if not number:
        return OSError(errno.EIO, f"cannot write the store ({str(exc).splitlines()[0][:200]})", str(path))
    return OSError(number, os.strerror(number), str(path))


def _rows(result: SimulationResult, rows: slice) -> SimulationResult:
    return SimulationResult(result.time[rows], {k: v[rows] for k, v in result.signals.items()},
                            result.units, result.descriptions)


def store_info(path: str | Path, locking: bool = True) -> dict[str, Any]:
    """``{"complete", "samples", "meta"}`` of a store without opening it as a result; raises
    :class:`StoreError` for a file that is not one (or not a regular file),
    :class:`IncompleteStoreError` for an HDF5 file left unreadable (its writer was killed in
    the middle of a write). Without ``locking`` a store still being written can be looked at
    (what it says may be stale)."""
    _regular(path)
    try:
        with h5py.File(path, "r", locking=None if locking else False) as handle:
            attrs = handle.attrs
            if get_text(attrs, "format", path, _version(attrs)) != FORMAT:
                raise StoreError(f"{path}: not a result store of AFC Studio")
            return {"complete": bool(attrs.get("complete", False)), "samples": _samples(attrs, path),
                    "meta": _meta(attrs, path)}
    except HDF5_ERRORS as exc:
        if isinstance(exc, StoreError):
            raise
        if _hdf5_signature(path):
            raise IncompleteStoreError(
                f"{path}: incomplete result store: the file is damaged, its run was stopped "
                f"(killed or crashed) while writing it ({exc}); run the scenario again") from None
        raise StoreError(f"{path}: not a readable result store ({exc})") from None


def _regular(path: str | Path) -> None:
    """The input policy: a store is a regular file (a FIFO or device is never opened)."""
    try:
        check_regular(Path(path), "a result store", MAX_STORE_BYTES)
    except InputError as exc:
        raise StoreError(str(exc)) from None


def put_text(attrs: h5py.AttributeManager, name: str, text: str) -> None:
    """A text attribute as a fixed-length UTF-8 string (from version 2): its size is in its
    type, so a reader checks it before reading. A variable-length string lives in the file's
    global heap, whose damaged reference made HDF5 allocate 3 GB (measured) before failing."""
    attrs[name] = np.bytes_(text.encode("utf-8"))


def get_text(attrs: h5py.AttributeManager, name: str, where: str | Path, version: int = VERSION) -> str:
    """A text attribute: fixed-length of at most :data:`MAX_TEXT_BYTES` (checked in its type,
    before it is read), or in a store of version 1 also variable-length. KeyError if missing."""
    kind = attrs.get_id(name).dtype
    info = h5py.check_string_dtype(kind)
    if info is None or (info.length is None and version >= 2):
        raise StoreError(f"{where}: attribute {name!r}: not a fixed-length text")
    if info.length is not None and info.length > MAX_TEXT_BYTES:
        raise StoreError(f"{where}: attribute {name!r}: {info.length} bytes, more than "
                         f"{MAX_TEXT_BYTES} a store's text holds")
    value = attrs[name]
    if isinstance(value, bytes):
        try:
            return value.decode("utf-8")
        except UnicodeDecodeError:
            raise StoreError(f"{where}: attribute {name!r}: not UTF-8 text") from None
    if not isinstance(value, str):
        raise StoreError(f"{where}: attribute {name!r}: not a text")
    return value


def _version(attrs: h5py.AttributeManager) -> int:
    """The store's version (0 when it is not a whole number)."""
    value = attrs.get("version")
    if isinstance(value, np.ndarray | np.generic) and np.ndim(value) == 0:
        value = value.item()
    return int(value) if isinstance(value, int) and not isinstance(value, bool) else 0


def _samples(attrs: h5py.AttributeManager, where: str | Path) -> int:
    value = attrs.get("samples")
    if isinstance(value, np.ndarray | np.generic) and np.ndim(value) == 0:
        value = value.item()
    if isinstance(value, bool | np.bool_) or not isinstance(value, int | np.integer) or value < 0:
        raise StoreError(f"{where}: samples = {value!r}: not a count of samples")
    return int(value)


def _meta(attrs: h5py.AttributeManager, where: str | Path) -> dict[str, Any]:
    try:
        meta = json.loads(get_text(attrs, "meta", where, _version(attrs)))
    except (KeyError, TypeError, ValueError, RecursionError):
        raise StoreError(f"{where}: meta: not the JSON of a run's description") from None
    if not isinstance(meta, dict):
        raise StoreError(f"{where}: meta: not the JSON of a run's description")
    return meta


def check_run(root: h5py.Group, where: str) -> tuple[int, list[str]]:
    """(samples, signal names) of the run stored in ``root`` (a file's root or a sidecar's
    group) once its layout is the store's: numeric datasets of 1 or 2 dimensions holding
    exactly ``samples`` rows with every chunk present, with a checksum from version 2 on; no
    link, external storage or virtual dataset. Raises :class:`StoreError` naming ``where``;
    reads no data and allocates nothing by what the attributes claim."""
    attrs = root.attrs
    version = _version(attrs)
    if not 1 <= version <= VERSION:
        raise StoreError(f"{where}: version = {attrs.get('version')!r}: this AFC Studio reads store "
                         f"versions 1 to {VERSION}")
    if get_text(attrs, "format", where, version) != FORMAT:
        raise StoreError(f"{where}: not a result store of AFC Studio")
    samples = _samples(attrs, where)
    _meta(attrs, where)
    try:
        names = json.loads(get_text(attrs, "signals", where, version)) if "signals" in attrs else []
    except (TypeError, ValueError, RecursionError):
        names = None
    if not isinstance(names, list) or not all(isinstance(n, str) and n for n in names):
        raise StoreError(f"{where}: signals: not the list of the run's signal names")
    try:
        _check_links(root, where, 0, [0])
    except HDF5_ERRORS as exc:
        if isinstance(exc, StoreError):
            raise
        raise DamagedStoreError(f"{where}: the store's structure is damaged ({exc})") from None
    if samples == 0:  # a run that stored no sample made no dataset
        if "time" in root or "signals" in root:
            raise StoreError(f"{where}: samples = 0 but the store holds series")
        return samples, names
    signals = root.get("signals", getclass=True)
    if "time" not in root or signals is not h5py.Group:
        raise StoreError(f"{where}: samples = {samples} but the store holds no time or signals")
    for name in ("time", *names):
        if name != "time" and name not in root["signals"]:
            raise StoreError(f"{where}: signals: {name!r} is named but not stored")
        dataset = root["time"] if name == "time" else root["signals"][name]
        _check_dataset(dataset, name, samples, int(version), where)
    return samples, names


def _check_links(group: h5py.Group, where: str, depth: int, count: list[int]) -> None:
    """Every member of ``group`` a hard-linked group or numeric dataset, none an external or
    soft link (which would read another file or place), at most :data:`MAX_DEPTH` deep and
    :data:`MAX_OBJECTS` in all."""
    for name in group:
        count[0] += 1
        if count[0] > MAX_OBJECTS or depth >= MAX_DEPTH:
            raise StoreError(f"{where}: more objects or nesting than a store has")
        link = group.get(name, getlink=True)
        if isinstance(link, h5py.ExternalLink):
            raise StoreError(f"{where}: {group.name.rstrip('/')}/{name} is an external link to "
                             "another file; a store holds its own data, it is not read")
        if not isinstance(link, h5py.HardLink):
            raise StoreError(f"{where}: {group.name.rstrip('/')}/{name} is a soft link; a store "
                             "holds no links, it is not read")
        kind = group.get(name, getclass=True)
        if kind is h5py.Group:
            _check_links(group[name], where, depth + 1, count)
        elif kind is not h5py.Dataset:
            raise StoreError(f"{where}: {group.name.rstrip('/')}/{name}: not a group or a dataset")


def _check_dataset(dataset: Any, name: str, samples: int, version: int, where: str) -> None:
    what = f"{where}: signal {name!r}"
    if not isinstance(dataset, h5py.Dataset):
        raise StoreError(f"{what}: not a dataset")
    plist = dataset.id.get_create_plist()
    if plist.get_layout() == h5py.h5d.VIRTUAL:
        raise StoreError(f"{what}: a virtual dataset (it reads other files); not read")
    if plist.get_external_count() > 0:
        raise StoreError(f"{what}: its data is stored in an external file; not read")
    if dataset.dtype.kind not in "fiub" or dataset.ndim not in (1, 2):
        raise StoreError(f"{what}: not a numeric series ({dataset.dtype}, {dataset.ndim} dimensions)")
    if dataset.shape[0] != samples or (dataset.ndim == 2 and not 1 <= dataset.shape[1] <= MAX_COLUMNS):
        raise StoreError(f"{what}: shape {dataset.shape} does not hold the store's samples = {samples}")
    if version >= 2 and not dataset.fletcher32:
        raise StoreError(f"{what}: written without its checksum (a store of version {version} has one)")
    if dataset.chunks is None:
        return  # contiguous: its size is what the file holds
    expected = math.prod(-(-size // chunk) for size, chunk in zip(dataset.shape, dataset.chunks,
                                                                   strict=True))
    if dataset.id.get_num_chunks() != expected:
        raise DamagedStoreError(f"{what}: {dataset.id.get_num_chunks()} of its {expected} chunks "
                                "are in the file; the store is damaged or was not written whole")


def _hdf5_signature(path: str | Path) -> bool:
    try:
        with open(path, "rb") as handle:
            return handle.read(8) == b"\x89HDF\r\n\x1a\n"
    except OSError:
        return False


def read_handle(path: str | Path) -> h5py.File:
    """A store opened for lazy reading with bounded caches: no raw-chunk cache (a series is
    read through once, chunk by chunk) and a metadata cache of at most 4 MB. With HDF5's
    defaults, reading one volume's series of an 8-hour run at n = 200 grew the process by
    27 MB (the chunk index), so the end of a long run outgrew a short one's; so bounded, by
    11 MB, and 20 % faster (measured)."""
    handle = h5py.File(path, "r", rdcc_nbytes=0)
    config = handle.id.get_mdc_config()
    config.set_initial_size, config.initial_size = True, 1 << 20
    config.min_size, config.max_size = 1 << 20, 4 << 20
    handle.id.set_mdc_config(config)
    return handle


def open_store(path: str | Path) -> StoredResult:
    """The finished run stored at ``path``. Raises :class:`IncompleteStoreError` for a store
    its run never finished writing, :class:`StoreError` for a file that is not a store (or
    not one of this layout only: see :func:`check_run`)."""
    info = store_info(path)
    if not info["complete"]:
        raise IncompleteStoreError(
            f"{path}: incomplete result store: the run that wrote it was stopped before it "
            f"finished (killed or crashed) after {info['samples']} samples were written; "
            "it is not a finished run — run the scenario again (and delete this file)")
    try:
        return StoredResult(Path(path))
    except HDF5_ERRORS as exc:
        if isinstance(exc, StoreError):
            raise
        raise StoreError(f"{path}: not a readable result store ({exc})") from None


class _LazySignals(Mapping[str, np.ndarray]):
    """``result.signals`` of a store: names and shapes without reading; a value is read
    (whole, in the rows of the view) when asked for."""

    def __init__(self, owner: StoredResult) -> None:
        self._owner = owner

    def __getitem__(self, name: str) -> np.ndarray:
        return self._owner._read(name, slice(None))

    def __iter__(self) -> Iterator[str]:
        return iter(self._owner._names)

    def __len__(self) -> int:
        return len(self._owner._names)


class StoredResult:
    """A finished run read lazily from its store: the access API of
    :class:`~afc_studio.engine.result.SimulationResult` (``result[name]``, ``time``,
    ``signals``, ``units``, ``meta``, ``between``, ``element``, ``to_csv``) reading only the
    rows, signals and volumes asked for. :meth:`between` gives a view of a time window (no
    data read); :meth:`blocks` iterates the samples in bounded pieces. ``path`` is the file.
    A store is checked (:func:`check_run`) when opened, not for each view of it; a damaged
    chunk met while reading is a :class:`DamagedStoreError` naming the run and the signal."""

    def __init__(self, path: Path, rows: slice = slice(None), handle: h5py.File | None = None,
                 group: str = "/", view: bool = False) -> None:
        self.path = path
        self._file = handle if handle is not None else read_handle(path)
        self.group = group
        self._root = self._file[group]
        attrs = self._root.attrs
        where = str(path) if group == "/" else f"{path} run {group.strip('/')}"
        version = _version(attrs)
        if view:
            total = int(attrs["samples"])
            names = json.loads(get_text(attrs, "signals", where, version)) if "signals" in attrs else []
        else:
            try:
                total, names = check_run(self._root, where)
            except StoreError:
                if handle is None:
                    self._file.close()
                raise
        self._start, self._stop, _ = rows.indices(total)
        self._stop = max(self._stop, self._start)
        self.meta: dict[str, Any] = _meta(attrs, where)
        self._names: list[str] = names
        signals = self._root.get("signals", {})
        self.units = {n: get_text(signals[n].attrs, "unit", where, version) for n in self._names}
        self.descriptions = {n: get_text(signals[n].attrs, "description", where, version)
                             for n in self._names}
        self._total = total
        self.signals: Mapping[str, np.ndarray] = _LazySignals(self)
        self._time: np.ndarray | None = None

    # -- the SimulationResult API ---------------------------------------------------------
    @property
    def time(self) -> np.ndarray:
        """Time of the samples in the view, s (read once; one value per sample)."""
        if self._time is None:
            self._time = self._read("time", slice(None))
        return self._time

    def __getitem__(self, name: str) -> np.ndarray:
        if name not in self._names:
            raise KeyError(f"no signal {name!r}; the result has {', '.join(self._names)}")
        return self._read(name, slice(None))

    def __len__(self) -> int:
        return self._stop - self._start

    @property
    def elements(self) -> int:
        return int(self._dataset("tension").shape[1])

    @property
    def duration(self) -> float:
        return float(self._time_at(-1) - self._time_at(0)) if len(self) else 0.0

    def between(self, start: float, end: float, *, before_end: bool = False) -> StoredResult:
        """A view of the samples with start ≤ t ≤ end (s), start ≤ t < end with
        ``before_end``; nothing is read but the time."""
        time = self.time
        first = int(np.searchsorted(time, start - 1e-9, side="left"))
        last = int(np.searchsorted(time, end - 1e-9, side="left") if before_end
                   else np.searchsorted(time, end + 1e-9, side="right"))
        view = StoredResult(self.path, slice(self._start + first, self._start + max(first, last)),
                            self._file, self.group, view=True)
        view._time = time[first:max(first, last)]
        return view

    def shape(self, name: str) -> tuple[int, ...]:
        """The shape of signal ``name`` in the view, (samples,) or (samples, volumes); nothing read."""
        return (len(self), *self._dataset(name).shape[1:])

    def element(self, name: str, number: int) -> np.ndarray:
        """The series of volume ``number`` (1-based) of a per-volume signal (one column read)."""
        dataset = self._dataset(name)
        if dataset.ndim != 2 or not 1 <= number <= dataset.shape[1]:
            raise IndexError(f"{name}: element {number} is not from 1 to {self.elements}")
        with self._reading(name):
            return np.asarray(dataset[self._start:self._stop, number - 1])

    def element_blocks(self, name: str, number: int, rows: int = ELEMENT_BLOCK_ROWS) -> Iterator[np.ndarray]:
        """The series of volume ``number`` (1-based) in consecutive pieces of ``rows`` samples."""
        dataset = self._dataset(name)
        if dataset.ndim != 2 or not 1 <= number <= dataset.shape[1]:
            raise IndexError(f"{name}: element {number} is not from 1 to {self.elements}")
        for begin in range(self._start, self._stop, rows):
            with self._reading(name):
                piece = np.asarray(dataset[begin:min(self._stop, begin + rows), number - 1])
            yield piece

    def columns(self) -> Iterator[tuple[str, np.ndarray]]:
        """Flat named columns, as :meth:`SimulationResult.columns` (each read when reached)."""
        names = (name for name, _empty in self._empty().columns())
        yield next(names), self.time
        for signal in self._names:
            dataset = self._dataset(signal)
            if dataset.ndim == 1:
                yield next(names), self._read(signal, slice(None))
            else:
                for j in range(dataset.shape[1]):
                    yield next(names), self.element(signal, j + 1)

    def to_csv(self, path: str | Path) -> None:
        """The CSV of :meth:`SimulationResult.to_csv`, written block by block from the store."""
        write_csv(path, self._empty(), self.blocks())

    # -- lazy reading ---------------------------------------------------------------------
    def blocks(self, names: Sequence[str] | None = None,
               values: int = READ_BLOCK_VALUES) -> Iterator[SimulationResult]:
        """The view's samples as in-memory results of about ``values`` values each (all
        signals, or ``names``)."""
        chosen = list(self._names if names is None else names)
        width = 1 + sum(int(np.prod(self._dataset(n).shape[1:])) for n in chosen)
        rows = max(1, values // width)
        for begin in range(0, len(self), rows):
            part = slice(begin, min(len(self), begin + rows))
            yield SimulationResult(self.time[part], {n: self._read(n, part) for n in chosen},
                                   {n: self.units[n] for n in chosen},
                                   {n: self.descriptions[n] for n in chosen}, self.meta)

    def close(self) -> None:
        """Close the file (views of it too)."""
        self._file.close()

    @property
    def closed(self) -> bool:
        return not self._file

    @property
    def whole(self) -> bool:
        """Whether the view holds every sample of its store (not a window of it)."""
        return self._start == 0 and self._stop == self._total

    def copy_to(self, group: h5py.Group, name: str) -> None:
        """The whole stored run into ``group[name]`` (another file's), its chunks copied as
        they are compressed; a window is written afresh, a block at a time."""
        if self.whole:
            group.copy(self._root, name)
        else:
            write_result(group.create_group(name), self)

    def _dataset(self, name: str) -> h5py.Dataset:
        return self._root["time"] if name == "time" else self._root["signals"][name]

    def _read(self, name: str, rows: slice) -> np.ndarray:
        if name == "time" and "time" not in self._root:
            return np.zeros(0)  # a run that stored no sample
        begin, end, _ = rows.indices(len(self))
        with self._reading(name):
            return np.asarray(self._dataset(name)[self._start + begin:self._start + max(begin, end)])

    def _time_at(self, index: int) -> float:
        if self._time is not None:
            return float(self._time[index])
        position = self._start + index if index >= 0 else self._stop + index
        with self._reading("time"):
            return float(self._root["time"][position])

    def _checked(self, name: str) -> bool:
        """Whether signal ``name`` carries a checksum per chunk (stores of version 2)."""
        with contextlib.suppress(KeyError, OSError):
            return bool(self._dataset(name).fletcher32)
        return False

    @contextlib.contextmanager
    def _reading(self, name: str) -> Iterator[None]:
        """A read of signal ``name``: HDF5's error (a chunk failing its checksum, or one that
        does not decompress) becomes a :class:`DamagedStoreError` naming the run and signal."""
        try:
            yield
        except (OSError, RuntimeError):
            run = self.meta.get("scenario", "?")
            where = self.path if self.group == "/" else f"{self.path} ({self.group.strip('/')})"
            # The checksum is the last filter written, so the first read: with one, a damaged
            # chunk fails it before anything decompresses (HDF5 says only "filter failure").
            checksum = self._checked(name)
            raise DamagedStoreError(
                f"{where}: the run of {run!r}, signal {name!r}: "
                + ("a damaged chunk (its checksum does not match)" if checksum
                   else "a chunk that cannot be read back (damaged)")
                + "; the stored run is not used — run the scenario again") from None

    def _empty(self) -> SimulationResult:
        """No samples, the signals' shapes: what :meth:`SimulationResult.columns` names."""
        signals = {n: np.zeros((0, *self._dataset(n).shape[1:])) for n in self._names}
        return SimulationResult(np.zeros(0), signals, dict(self.units), dict(self.descriptions), self.meta)


AnyResult = SimulationResult | StoredResult  # a run in memory or in its store


def write_result(group: h5py.Group, result: AnyResult) -> None:
    """A complete store of ``result`` in ``group`` (a file's root or a group of it), written
    a block at a time (a stored run is not loaded whole)."""
    attrs = group.attrs
    put_text(attrs, "format", FORMAT)
    attrs["version"], attrs["complete"], attrs["samples"] = VERSION, False, len(result)
    put_text(attrs, "meta", _meta_text(result.meta))
    put_text(attrs, "signals", json.dumps(list(result.signals)))
    if len(result) == 0:
        attrs["complete"] = True
        return
    names = list(result.signals)
    first = next(iter(result.blocks(names)))
    rows = row_width(first)[1]
    datasets = {"time": _fixed_dataset(group, "time", first.time, len(result), rows)}
    put_text(datasets["time"].attrs, "unit", "s")
    signals = group.create_group("signals")
    for name in names:
        dataset = _fixed_dataset(signals, name, first.signals[name], len(result), rows)
        put_text(dataset.attrs, "unit", result.units.get(name, ""))
        put_text(dataset.attrs, "description", result.descriptions.get(name, ""))
        datasets[name] = dataset
    at = 0
    for block in result.blocks(names):
        end = at + len(block)
        for name, dataset in datasets.items():
            dataset[at:end] = block.time if name == "time" else block.signals[name]
        at = end
    attrs["complete"] = True


def _fixed_dataset(group: h5py.Group, name: str, like: np.ndarray, samples: int, rows: int) -> h5py.Dataset:
    columns = tuple(like.shape[1:])
    chunks = (min(rows, samples), *(min(c, CHUNK_COLUMNS) for c in columns))
    return group.create_dataset(name, shape=(samples, *columns), dtype=like.dtype, chunks=chunks,
                                **COMPRESSION)
