"""Generated measured files and damaged result stores and sidecars, and the contract every one
of them must keep (issue 26).

Measured files: a logger's table (``,`` ``;`` or tab, decimal point or comma, units in the
header in any of the spellings read, sometimes an .xlsx workbook) with one to three mutations
(a cell replaced by NaN, ±∞, 1e308, text, a 100 kB cell, a latin-1 or control byte, quotes; a
cell dropped or added; rows swapped, so time falls; the file cut short; random bytes), and the
name a calibration gives it (inside the folder, ``../``, absolute, a symbolic link out, a FIFO,
a folder, /dev/zero). :func:`check_measured` reads it as a calibration does and names the
outcome: ``ok`` (a table, every value finite, time rising), ``refused`` (the reader's or the
calibration's error naming the file), or a breach: ``traceback``, ``hang``, ``unnamed`` (an error
not naming the file), ``leak`` (an error quoting the file's content) or ``outside`` (a file
outside the case's folder opened).

Stores and sidecars: a complete store of a short run and a sidecar holding it, damaged: bytes
flipped or cut anywhere (headers, chunk index, data), attributes replaced (``samples`` 10¹²,
``signals`` and ``meta`` garbage), links and external storage or virtual datasets to a file
outside, datasets replaced by ones of another shape or type, and old ``.npz`` sidecars whose
headers lie. :func:`check_store` opens it and reads every signal, as opening a project and
plotting do: ``ok`` only if every value read equals the undamaged store's, ``refused`` for a
StoreError / ValueError naming the file; breaches: ``traceback``, ``hang``, ``crash`` (the
reading process died), ``silent`` (values that differ read without an error), ``outside``.

Run as a script for the long fuzz (``make fuzz``):
``python tests/calibrate/fuzz_files.py 10000 1000`` (measured files, damaged stores).
"""

from __future__ import annotations

import contextlib
import io
import json
import os
import random
import shutil
import signal
import sys
import tempfile
import time
import traceback
from collections import Counter
from collections.abc import Callable, Iterator
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
TIME_LIMIT_S = 20  # per case
KEPT = ("ok", "refused")
SECRET = "s3cr3t-line-of-another-file"  # in the file outside: never in a message
SECRET_VALUE = 271828.125  # its number: never read as a measured or stored value
HEADS = [("Zeit s", "Kettenzug kN"), ("time [s]", "tension [kN]"), ("t (s)", "P (kW)"),
         ("time_s", "power_kW"), ("t", "speed rpm")]


# -- measured files ------------------------------------------------------------------------

def measured_case(rng: random.Random) -> dict[str, Any]:
    """One generated measured-file case: the file's bytes, its suffix and the name given."""
    delimiter = rng.choice([",", ";", "\t"])
    decimal = "," if delimiter != "," and rng.random() < 0.5 else "."
    heads = list(rng.choice(HEADS)) + [f"x{k} kN" for k in range(rng.randrange(0, 3))]
    rows = [[f"{0.5 * r:g}", *(f"{rng.uniform(-500, 500):.4f}" for _ in heads[1:])]
            for r in range(rng.randrange(2, 40))]
    if decimal == ",":
        rows = [[c.replace(".", ",") for c in row] for row in rows]
    table = [heads, *rows]
    for _ in range(rng.choice([0, 1, 1, 2, 3])):
        _mutate_table(rng, table)
    text = "\r\n" if rng.random() < 0.3 else "\n"
    body = text.join(delimiter.join(row) for row in table) + text
    data = body.encode("utf-8")
    if rng.random() < 0.1:
        data = b"\xef\xbb\xbf" + data
    for _ in range(rng.choice([0, 0, 0, 1])):
        data = _mutate_bytes(rng, data)
    name = rng.choice(["m.csv"] * 12 + ["sub/../m.csv", "../outside/secret.csv", "{outside}/secret.csv",
                                        "link.csv", "fifo.csv", "folder", "/dev/zero", "", " ",
                                        "m.csv\x00x", "a" * 300 + ".csv", "/etc/passwd"])
    xlsx = rng.random() < 0.05 and name == "m.csv"
    return {"data": data, "table": table, "name": "m.xlsx" if xlsx else name, "xlsx": xlsx,
            "damage_xlsx": xlsx and rng.random() < 0.5, "seed": rng.random()}


def _mutate_table(rng: random.Random, table: list[list[str]]) -> None:
    r = rng.randrange(len(table))
    row = table[r]
    kind = rng.randrange(6)
    if kind == 0 and row:
        row[rng.randrange(len(row))] = rng.choice([
            "nan", "NaN", "inf", "-inf", "1e308", "-1e308", "1e400", "", "x", "1,2,3", '"', '"1"',
            "9" * 100, "9" * 100_000, "\x00", "\x1b[31m", "=HYPERLINK(1)", SECRET, "0x10", "1_000",
            "  3 ", "1e-320", "١٢", "∞"])
    elif kind == 1 and row:
        row.pop(rng.randrange(len(row)))
    elif kind == 2:  # SECRET only as a cell: a column's name is named in messages, by design
        row.append(rng.choice(["", "1", SECRET] if r else ["", "x", "t"]))
    elif kind == 3 and len(table) > 2:
        a, b = rng.randrange(1, len(table)), rng.randrange(1, len(table))
        table[a], table[b] = table[b], table[a]
    elif kind == 4 and len(table) > 1:
        del table[rng.randrange(1, len(table)):]
    else:
        # A column's name is named in a message (the file is the user's measured file); its
        # cells never are (SECRET in a cell must not show).
        table[0] = [rng.choice(["t", "t", "", "\x07", "a" * 80, "x [kN]"]) for _ in table[0]]


def _mutate_bytes(rng: random.Random, data: bytes) -> bytes:
    kind = rng.randrange(4)
    at = rng.randrange(max(1, len(data)))
    if kind == 0:
        return data[:at] + bytes([rng.choice([0xE9, 0xFF, 0x80, 0xC3, 0x00])]) + data[at + 1:]
    if kind == 1:
        return data[:at]
    if kind == 2:
        return data[:at] + rng.randbytes(rng.randrange(1, 64)) + data[at:]
    return rng.randbytes(rng.randrange(0, 2000))


def _prepare(case: dict[str, Any], folder: Path) -> None:
    """The case's folder: the measured file (or workbook), a folder, a FIFO, a link out;
    beside it, ``outside/secret.csv``: a valid measured file that must never be read."""
    project, outside = folder / "project", folder / "outside"
    project.mkdir()
    outside.mkdir()
    (outside / "secret.csv").write_text(f"t,p\n0,{SECRET_VALUE}\n1,{SECRET_VALUE}\n{SECRET},1\n",
                                        encoding="utf-8")
    (project / "folder").mkdir()
    os.mkfifo(project / "fifo.csv")
    (project / "link.csv").symlink_to(outside / "secret.csv")
    if case["xlsx"]:
        _write_xlsx(case, project / "m.xlsx")
    else:
        (project / "m.csv").write_bytes(case["data"])


def _write_xlsx(case: dict[str, Any], path: Path) -> None:
    import xlsxwriter

    book = xlsxwriter.Workbook(str(path), {"strings_to_numbers": True})
    sheet = book.add_worksheet()
    for r, row in enumerate(case["table"]):
        for c, cell in enumerate(row):
            sheet.write_string(r, c, cell) if r == 0 else sheet.write(r, c, cell.replace(",", "."))
    book.close()
    if case["damage_xlsx"]:
        data = bytearray(path.read_bytes())
        rng = random.Random(case["seed"])
        for _ in range(rng.randrange(1, 8)):
            data[rng.randrange(len(data))] ^= 0xFF
        path.write_bytes(bytes(data))


class _TimeLimitError(Exception):
    pass


def _alarm(signum: int, frame: Any) -> None:
    raise _TimeLimitError


@contextlib.contextmanager
def watched(folder: Path) -> Iterator[list[str]]:
    """The files opened (by Python's open/os.open) outside ``folder`` while inside, listed."""
    allowed = (str(folder.resolve()), str(folder))
    outside: list[str] = []
    active = [True]

    def hook(event: str, args: tuple[Any, ...]) -> None:
        if active[0] and event == "open" and isinstance(args[0], str | bytes | os.PathLike):
            name = os.fsdecode(args[0])
            try:
                real = os.path.realpath(name)
            except ValueError:  # a NUL in the name: open refuses it itself
                return
            inside_case = real.startswith(allowed)
            if (inside_case and "outside" in Path(real).parts) or name.startswith("/etc/") \
                    or name == "/dev/zero":
                outside.append(name)

    _HOOKS.append(hook)
    try:
        yield outside
    finally:
        active[0] = False
        _HOOKS.remove(hook)


_HOOKS: list[Callable[[str, tuple[Any, ...]], None]] = []
sys.addaudithook(lambda event, args: [h(event, args) for h in list(_HOOKS)] and None)


def limited(action: Callable[[], tuple[str, str]]) -> tuple[str, str]:
    """``action()`` under the time limit; a traceback or hang named as the contract's breach."""
    previous = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(TIME_LIMIT_S)
    try:
        return action()
    except _TimeLimitError:
        return "hang", f"more than {TIME_LIMIT_S} s"
    except Exception:
        return "traceback", traceback.format_exc()
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def check_measured(case: dict[str, Any], folder: Path) -> tuple[str, str]:
    """(outcome, detail) of one measured-file case; see the module docstring."""
    folder.mkdir(parents=True, exist_ok=True)
    try:
        _prepare(case, folder)
        return limited(lambda: _check_measured(case, folder))
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _check_measured(case: dict[str, Any], folder: Path) -> tuple[str, str]:
    from afc_studio.calibrate.parameters import CalibrationInputError
    from afc_studio.calibrate.targets import read_series_file
    from afc_studio.project.calibration import SeriesTarget

    project = folder / "project"
    name = case["name"].replace("{outside}", str(folder / "outside"))
    heads = case["table"][0] if case["table"] and case["table"][0] else ["t"]
    try:
        target = SeriesTarget.model_validate({
            "kind": "series", "name": "logger", "scenario": "s", "file": name,
            "time_column": heads[0] or "t", "columns": [{"column": heads[-1] or "p", "signal": "tension",
                                                        "element": 1, "unit": "kN", "tolerance": 1.0}]})
    except ValueError:
        return "refused", "file"  # the project's validation refuses the name itself
    with watched(folder) as outside:
        try:
            table = read_series_file(target, project)
        except CalibrationInputError as exc:
            message = str(exc)
            if outside:
                return "outside", f"{outside} opened for {name!r}"
            if SECRET in message or str(SECRET_VALUE) in message:
                return "leak", message
            named = "file = " in message or name in message or str(project / name) in message or \
                os.path.realpath(project / name) in message
            return ("refused", message) if named else ("unnamed", message)
    if outside:
        return "outside", f"{outside} opened for {name!r}"
    data = table.data
    if not np.all(np.isfinite(data)) or np.any(np.abs(data) >= 1e15):
        return "traceback", f"non-finite or huge values accepted from {name!r}"
    if np.any(data == SECRET_VALUE):
        return "outside", f"the outside file's values were read for {name!r}"
    if np.any(np.diff(table.column(target.time_column)) <= 0):
        return "traceback", "a falling time column accepted"
    return "ok", ""


# -- damaged stores and sidecars -----------------------------------------------------------

STORE_KINDS = ("bytes", "bytes", "bytes", "truncate", "attribute", "attribute", "structure",
               "structure", "sidecar", "npz")


def make_base(folder: Path) -> Path:
    """A complete store of a 2 s run at n = 8 (``base.afcrun.h5``) and the secret file beside."""
    from afc_studio.engine.simulation import Simulation
    from afc_studio.paths import example_project
    from afc_studio.project import load_project

    project = load_project(example_project())
    project.scenario("start-pretension-190").duration_s = 2.0
    path = folder / "base.afcrun.h5"
    Simulation(project, "start-pretension-190", 8, store=path).run_to_end().close()
    return path


def store_case(rng: random.Random) -> dict[str, Any]:
    """One damage: its kind and the random numbers that place it."""
    return {"kind": rng.choice(STORE_KINDS), "seed": rng.randrange(1 << 30)}


def _damage_bytes(path: Path, rng: random.Random) -> None:
    data = bytearray(path.read_bytes())
    for _ in range(rng.randrange(1, 4)):
        start = rng.randrange(len(data))
        for k in range(start, min(len(data), start + rng.choice([1, 8, 64, 512]))):
            data[k] ^= rng.randrange(1, 256)
    path.write_bytes(bytes(data))


def _damage_attribute(path: Path, rng: random.Random) -> None:
    import h5py

    values: list[Any] = [10**12, -1, 0, 1, "many", 1.5, np.int64(2**62), "", "[]", '["time"]',
                         '{"a": 1}', "[" * 5000, "not json", '["tension", "nope"]', True, 2, 99]
    with h5py.File(path, "r+") as handle:
        target = handle if rng.random() < 0.7 else handle["signals/tension"]
        name = rng.choice(["samples", "version", "format", "signals", "meta", "complete"])
        target.attrs[name] = rng.choice(values)


def _damage_structure(path: Path, rng: random.Random, outside: Path) -> None:
    import h5py

    with h5py.File(path, "r+") as handle:
        samples = int(handle.attrs["samples"])
        name = rng.choice(["time", "signals/tension", "signals/chain_speed", "signals/head_motor_power"])
        group = handle[name.rpartition("/")[0] or "/"]
        leaf = name.rpartition("/")[2]
        del group[leaf]
        kind = rng.randrange(7)
        if kind == 0:
            group[leaf] = h5py.ExternalLink(str(outside / "secret.h5"), "/secret")
        elif kind == 1:
            group[leaf] = h5py.SoftLink("/time")
        elif kind == 2:
            group.create_dataset(leaf, shape=(samples,), dtype="f8",
                                 external=[(str(outside / "secret.bin"), 0, h5py.h5f.UNLIMITED)])
        elif kind == 3:
            layout = h5py.VirtualLayout(shape=(samples,), dtype="f8")
            layout[:] = h5py.VirtualSource(str(outside / "secret.h5"), "secret", shape=(samples,))
            group.create_virtual_dataset(leaf, layout)
        elif kind == 4:
            group.create_dataset(leaf, data=np.array([b"x"] * samples))
        elif kind == 5:
            group.create_dataset(leaf, shape=(rng.choice([samples - 1, samples + 1, 10**9]),),
                                 dtype="f8", chunks=(64,), fletcher32=True)
        else:
            group[leaf] = handle["/"] if leaf != "time" else handle["signals"]  # a cycle


def _make_sidecar(base: Path, project: Path) -> Path:
    from afc_studio.engine.store import open_store
    from afc_studio.qt.run_store import save_series, sidecar_path

    result = open_store(base)
    try:
        save_series(sidecar_path(project), {"start-pretension-190": result})
    finally:
        result.close()
    return sidecar_path(project)


def _damage_sidecar(path: Path, rng: random.Random, outside: Path) -> None:
    import h5py

    kind = rng.randrange(4)
    if kind == 0:
        _damage_bytes(path, rng)
        return
    with h5py.File(path, "r+") as handle:
        if kind == 1:
            handle.attrs["runs"] = rng.choice(['["a", "a"]', "[1]", "{}", "[", '["a", "b"]',
                                               json.dumps(["x"] * 2000)])
        elif kind == 2:
            del handle["r0"]
            handle["r0"] = h5py.ExternalLink(str(outside / "secret.h5"), "/")
        else:
            handle["r0/signals"].attrs["x"] = 1
            handle["r0"].attrs["samples"] = rng.choice([10**12, -5, "x"])


def _make_npz(path: Path, rng: random.Random) -> None:
    """An older NumPy sidecar, then a member's header or bytes lied about or damaged."""
    import zipfile

    time_ = np.linspace(0.0, 1.0, 11)
    index = [{"scenario": "s", "signals": ["tension"], "units": {"tension": "kN"},
              "descriptions": {"tension": ""}, "meta": {"scenario": "s"}}]
    buffer = io.BytesIO()
    np.savez_compressed(buffer, index=json.dumps(index), r0_time=time_, r0_s0=np.ones((11, 8)))
    data = buffer.getvalue()
    kind = rng.randrange(3)
    if kind == 0:
        path.write_bytes(data)
        _damage_bytes(path, rng)
        return
    with zipfile.ZipFile(io.BytesIO(data)) as source, zipfile.ZipFile(path, "w") as out:
        for info in source.infolist():
            member = source.read(info)
            if info.filename == "r0_s0.npy":
                shape = rng.choice(["(1500000000,)", "(11, 8000000000)", "(-1,)", "(11, 8)"])
                header = member[10:10 + int.from_bytes(member[8:10], "little")]
                header = header.replace(b"(11, 8)", shape.encode()).ljust(len(header))
                member = member[:10] + header[:len(header)] + member[10 + len(header):]
                if kind == 2:
                    member = member[:rng.randrange(len(member))]
            out.writestr(info.filename, member, zipfile.ZIP_DEFLATED)


def _reference(base: Path) -> dict[str, np.ndarray]:
    import h5py

    with h5py.File(base, "r") as handle:
        return {"time": handle["time"][()], **{n: d[()] for n, d in handle["signals"].items()}}


def check_store(case: dict[str, Any], base: Path, folder: Path) -> tuple[str, str]:
    """(outcome, detail) of one damaged store or sidecar; see the module docstring."""
    folder.mkdir(parents=True, exist_ok=True)
    try:
        return limited(lambda: _check_store(case, base, folder))
    finally:
        shutil.rmtree(folder, ignore_errors=True)


def _outside_files(outside: Path) -> None:
    import h5py

    outside.mkdir()
    (outside / "secret.bin").write_bytes(np.full(4096, SECRET_VALUE).tobytes())
    with h5py.File(outside / "secret.h5", "w") as handle:
        handle["secret"] = np.full(4096, SECRET_VALUE)


def _check_store(case: dict[str, Any], base: Path, folder: Path) -> tuple[str, str]:
    from afc_studio.engine.store import StoreError, open_store
    from afc_studio.qt.run_store import load_runs

    rng = random.Random(case["seed"])
    outside, project = folder / "outside", folder / "project"
    _outside_files(outside)
    project.mkdir()
    kind = case["kind"]
    if kind in ("sidecar", "npz"):
        if kind == "sidecar":
            path = _make_sidecar(base, project / "p.afc")
            _damage_sidecar(path, rng, outside)
        else:
            path = project / "p.runs.npz"
            _make_npz(path, rng)
        opener: Callable[[], dict[str, Any]] = lambda: load_runs(project / "p.afc")  # noqa: E731
        errors: tuple[type[Exception], ...] = (ValueError,)
    else:
        path = project / "run.afcrun.h5"
        shutil.copy(base, path)
        if kind == "bytes":
            _damage_bytes(path, rng)
        elif kind == "truncate":
            path.write_bytes(path.read_bytes()[:rng.randrange(path.stat().st_size)])
        elif kind == "attribute":
            _damage_attribute(path, rng)
        else:
            _damage_structure(path, rng, outside)
        opener = lambda: {"run": open_store(path)}  # noqa: E731
        errors = (StoreError,)
    with watched(folder) as opened:
        try:
            runs = opener()
            values = {name: _read_all(result) for name, result in runs.items()}
        except errors as exc:
            message = str(exc)
            if opened:
                return "outside", f"{opened}"
            return ("refused", message) if str(path) in message else ("unnamed", message)
        finally:
            with contextlib.suppress(Exception):
                for result in runs.values():  # type: ignore[possibly-undefined]
                    if hasattr(result, "close"):
                        result.close()
    if opened:
        return "outside", f"{opened}"
    return _compare(values, _reference(base), kind)


def _read_all(result: Any) -> dict[str, np.ndarray]:
    """Every signal of a run, as a plot or export reads it (whole series, and by volume)."""
    out = {"time": np.asarray(result.time)}
    for name in result.signals:
        out[name] = np.asarray(result[name])
        if out[name].ndim == 2 and hasattr(result, "element"):
            np.asarray(result.element(name, out[name].shape[1]))
    return out


def _compare(values: dict[str, dict[str, np.ndarray]], reference: dict[str, np.ndarray],
             kind: str) -> tuple[str, str]:
    for run in values.values():
        for name, data in run.items():
            if np.any(data == SECRET_VALUE):
                return "outside", f"signal {name!r} holds the outside file's values"
            if kind == "npz":
                continue  # an old sidecar carries no checksum: its values are its own
            if name not in reference or data.shape != reference[name].shape or not np.array_equal(
                    data, reference[name], equal_nan=True):
                return "silent", f"signal {name!r} read without an error but differs"
    return "ok", ""


# -- the long run ----------------------------------------------------------------------------

def _store_batch(cases: list[dict[str, Any]], base: str, folder: str) -> list[tuple[str, str]]:
    """A child's work: the store cases, one after the other (a crash of HDF5 ends the child)."""
    outcomes = [check_store(case, Path(base), Path(folder) / f"s{k}") for k, case in enumerate(cases)]
    return [(outcome, f"{detail} (case {case})" if outcome not in KEPT else detail)
            for (outcome, detail), case in zip(outcomes, cases, strict=True)]


def run_stores(cases: list[dict[str, Any]], base: Path, folder: Path) -> list[tuple[str, str]]:
    """Each store case in a child process of its own pool, so that a crash of the HDF5
    library is counted (``crash``) and the rest go on."""
    outcomes: list[tuple[str, str]] = []
    pending = list(cases)
    while pending:
        batch, pending = pending[:50], pending[50:]
        with ProcessPoolExecutor(1) as pool:
            try:
                outcomes.extend(pool.submit(_store_batch, batch, str(base), str(folder)).result(
                    timeout=TIME_LIMIT_S * len(batch) + 60))
                continue
            except BrokenProcessPool:
                pass
        for case in batch:  # one case at a time, to name the one that crashed
            with ProcessPoolExecutor(1) as pool:
                try:
                    outcomes.extend(pool.submit(_store_batch, [case], str(base), str(folder)).result(
                        timeout=TIME_LIMIT_S + 60))
                except BrokenProcessPool:
                    outcomes.append(("crash", f"the reading process died on {case}"))
    return outcomes


def report(label: str, counts: Counter[str], first: dict[str, str], breaches: tuple[str, ...]) -> None:
    total = sum(counts.values())
    print(f"{label}: {total} generated: {counts['ok']} read, {counts['refused']} refused naming the file")
    for name in breaches:
        print(f"  {name}: {counts[name]}" + (f"  first: {first[name][-600:]}" if name in first else ""))


def main(measured: int, stores: int, seed: int = 26) -> int:
    """Run the cases and print the counts of each outcome; exit 1 on any breach."""
    started = time.monotonic()
    rng = random.Random(seed)
    counts: Counter[str] = Counter()
    first: dict[str, str] = {}
    with tempfile.TemporaryDirectory() as folder:
        for k in range(measured):
            outcome, detail = check_measured(measured_case(rng), Path(folder) / f"m{k}")
            counts[outcome] += 1
            first.setdefault(outcome, detail)
        report("measured files", counts, first, ("traceback", "hang", "unnamed", "leak", "outside"))
        base = make_base(Path(folder))
        store_counts: Counter[str] = Counter()
        store_first: dict[str, str] = {}
        for outcome, detail in run_stores([store_case(rng) for _ in range(stores)], base, Path(folder)):
            store_counts[outcome] += 1
            store_first.setdefault(outcome, detail)
        report("damaged stores and sidecars", store_counts, store_first,
               ("traceback", "hang", "crash", "unnamed", "silent", "outside"))
    print(f"in {time.monotonic() - started:.0f} s")
    bad = sum(v for k, v in (counts + store_counts).items() if k not in KEPT)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main(int(sys.argv[1]) if len(sys.argv) > 1 else 10_000,
                  int(sys.argv[2]) if len(sys.argv) > 2 else 1_000))
