"""The measured-file reader under the input policy, and ``calibrate`` with measured files:
files as loggers write them, bad files refused naming file, row and column (never printing
the file), paths kept inside the project's folder, measured files never overwritten by an
output, and Ctrl-C writing the best point so far."""

from __future__ import annotations

import json
import os
import signal
from pathlib import Path

import numpy as np
import pytest

from afc_studio.calibrate.measured import MeasuredFileError, column_unit, read_table, sniff
from afc_studio.calibrate.targets import series_path
from afc_studio.cli import main
from afc_studio.project import Project, load_project, save_project
from afc_studio.project.calibration import Calibration, SeriesTarget

STEADY = "start-pretension-190"


def test_a_german_logger_file_is_read_with_its_units(tmp_path: Path) -> None:
    path = tmp_path / "de.csv"
    path.write_bytes("\ufeffZeit s;Kettenzug kN;\n0;191,5;\n0,5;192,1;\n1;-1,25e1;\n".encode())
    table = read_table(path)
    assert (table.delimiter, table.decimal) == (";", ",")
    assert table.header == ["Zeit s", "Kettenzug kN"]
    assert table.units == {"Zeit s": "s", "Kettenzug kN": "kN"}
    assert table.data.tolist() == [[0.0, 191.5], [0.5, 192.1], [1.0, -12.5]]


@pytest.mark.parametrize(("cell", "expected"), [
    ("Kettenzug [kN]", ("Kettenzug", "kN")), ("Kettenzug (kN)", ("Kettenzug", "kN")),
    ("Kettenzug kN", ("Kettenzug", "kN")), ("Kettenzug_kN", ("Kettenzug", "kN")),
    ("speed_rpm", ("speed", "r/min")), ("Leistung kW", ("Leistung", "kW")),
    ("kN", ("kN", "")), ("Zeit", ("Zeit", "")),
])
def test_header_units(cell: str, expected: tuple[str, str]) -> None:
    assert column_unit(cell) == expected


@pytest.mark.parametrize(("text", "expected"), [
    ("t,p\n0,1.5\n", (",", ".")), ("t;p\n0;1.5\n", (";", ".")), ("t\tp\n0\t1,5\n", ("\t", ",")),
    ("t;p\n0;1,5\n", (";", ",")),
])
def test_delimiter_and_decimal_mark(text: str, expected: tuple[str, str]) -> None:
    assert sniff(text) == expected


def test_an_xlsx_workbook_is_read_like_a_csv(tmp_path: Path) -> None:
    import xlsxwriter

    path = tmp_path / "m.xlsx"
    book = xlsxwriter.Workbook(str(path))
    sheet = book.add_worksheet()
    sheet.write_row(0, 0, ["time [s]", "Kettenzug [kN]"])
    for row, values in enumerate([[0, 191.5], [0.5, 192.1], [1.0, 190.0]], start=1):
        sheet.write_row(row, 0, values)
    book.close()
    table = read_table(path)
    assert table.units == {"time [s]": "s", "Kettenzug [kN]": "kN"}
    assert table.data.tolist() == [[0.0, 191.5], [0.5, 192.1], [1.0, 190.0]]


def _fifo(tmp_path: Path) -> Path:
    path = tmp_path / "pipe.csv"
    os.mkfifo(path)
    return path


def _written(content: bytes):
    def make(tmp_path: Path) -> Path:
        path = tmp_path / "m.csv"
        path.write_bytes(content)
        return path
    return make


@pytest.mark.parametrize(("make", "message"), [
    (_fifo, "pipe.csv: cannot read the file: it is a FIFO, not a measured file"),
    (lambda _: Path("/dev/zero"), "/dev/zero: cannot read the file: it is a device or other special "
                                  "file, not a measured file"),
    (lambda p: p, "cannot read the file: it is a folder, not a measured file"),
    (_written(b"t,p\n0,1\n1,caf\xe9\n"), "m.csv: not a text file (a measured CSV is UTF-8 text; byte 13 "
                                        "on line 3 is not UTF-8: save the file as UTF-8)"),
    (_written(b"t,p\n0,1\n1," + b"9" * 50_000_000 + b"\n"), "m.csv: row 3: not a readable CSV row"),
    (_written(b"t,p\n0,1\n1," + b"9" * 100 + b"\n"), "m.csv: row 3, column 2 (p): a cell of 100 "
                                                    "characters; a number has at most 64"),
    (_written(b"t,p\n0,1\nnan,2\n2,3\n"), "m.csv: row 3, column 1 (t): not a finite number"),
    (_written(b"t,p\n0,1\n1,1e308\n"), "m.csv: row 3, column 2 (p): 1e+308 is beyond ±1e+15"),
    (_written(b"t,p\n0,1\n1,-inf\n"), "m.csv: row 3, column 2 (p): not a finite number"),
    (_written(b"t,p\n0,1\n1,2,3\n"), "m.csv: row 3: 3 cells, the header has 2 columns"),
    (_written(b"t,p\n0,1\n0,2\n"), "m.csv: row 3, column 't': the time must rise from row to row"),
    (_written(b"t,p\n0,1\n"), "m.csv: needs a header row and at least two rows of numbers"),
    (_written(b"t,t\n0,1\n1,2\n"), "m.csv: row 1: column(s) t appear more than once"),
    (_written(b"t,\x07\n0,1\n1,2\n"), "m.csv: row 1, column 2: a column name must be printable"),
])
def test_bad_measured_files_are_refused_naming_the_file(tmp_path: Path, make, message: str) -> None:
    path = make(tmp_path)
    with pytest.raises(MeasuredFileError) as caught:
        read_table(path)
    assert message in str(caught.value)


def test_a_broken_xlsx_is_named_not_a_traceback(tmp_path: Path) -> None:
    path = tmp_path / "m.xlsx"
    path.write_bytes(b"PK\x03\x04 not really a zip")
    with pytest.raises(MeasuredFileError, match=r"m.xlsx: not an .xlsx workbook"):
        read_table(path)


def test_an_error_never_prints_the_file(tmp_path: Path) -> None:
    """The reader once printed the second line of /etc/passwd: a file's lines are not echoed."""
    secret = "daemon:x:1:1:daemon:/usr/sbin:/usr/sbin/nologin"
    for content in (f"root:x:0:0:root:/root:/bin/bash\n{secret}\nbin:x:2:2\n",
                    f"a,b\n{secret},1\n2,3\n", f"a;b\n1;{secret}\n2;3\n"):
        path = tmp_path / "x.csv"
        path.write_text(content, encoding="utf-8")
        with pytest.raises(MeasuredFileError) as caught:
            read_table(path)
        assert secret not in str(caught.value) and "daemon" not in str(caught.value)


# -- calibrate with a measured file -------------------------------------------------------

def _series_project(example: Project, folder: Path, file: str) -> Path:
    project = example.model_copy(deep=True)
    project.scenarios = [project.scenario(STEADY).model_copy(update={"duration_s": 6.0})]
    project.calibrations = [Calibration.model_validate({
        "name": "logger",
        "parameters": [{"path": "friction.loaded.sliding", "lower": 0.15, "upper": 0.4,
                        "plausible": [0.15, 0.45],
                        "tied": [{"path": "friction.loaded.static", "factor": 1.25}]}],
        "targets": [{"kind": "series", "name": "logger", "scenario": STEADY, "file": file,
                     "time_column": "Zeit s", "start_s": 2.0, "samples": 20, "columns": [
                         {"column": "Kettenzug kN", "signal": "tension", "element": 10,
                          "unit": "kN", "tolerance": 5.0}]}],
    })]
    path = folder / "p.afc"
    save_project(project, path)
    return path


def _measured(path: Path) -> bytes:
    rows = "".join(f"{t:g};{150 + t:.1f}\n".replace(".", ",") for t in np.arange(0.0, 6.01, 0.5))
    content = f"Zeit s;Kettenzug kN\n{rows}".encode()
    path.write_bytes(content)
    return content


@pytest.mark.parametrize("named", ["/etc/passwd", "../outside/m.csv", "link.csv"])
def test_a_measured_file_outside_the_project_folder_is_refused(example: Project, tmp_path: Path,
                                                              named: str, capsys) -> None:
    folder, outside = tmp_path / "project", tmp_path / "outside"
    folder.mkdir()
    outside.mkdir()
    _measured(outside / "m.csv")
    (folder / "link.csv").symlink_to(outside / "m.csv")
    project = _series_project(example, folder, named)
    assert main(["calibrate", str(project), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert f"logger: file = {named!r}: " in err
    assert ("an absolute path" if named.startswith("/") else "leads out of the project's folder") in err
    assert "root:" not in err and "Traceback" not in err


@pytest.mark.parametrize("option", ["-o", "--json"])
def test_an_output_that_is_the_measured_file_is_refused(example: Project, tmp_path: Path,
                                                         option: str, capsys) -> None:
    content = _measured(tmp_path / "m.csv")
    project = _series_project(example, tmp_path, "m.csv")
    assert main(["calibrate", str(project), option, str(tmp_path / "m.csv")]) == 2
    err = capsys.readouterr().err
    label = "--output" if option == "-o" else "--json"
    assert f"{label} {tmp_path / 'm.csv'}: is the input file {tmp_path / 'm.csv'}" in err
    assert (tmp_path / "m.csv").read_bytes() == content


def test_the_chosen_file_of_a_dialog_is_read_wherever_it_is(tmp_path: Path) -> None:
    target = SeriesTarget.model_validate({
        "kind": "series", "name": "logger", "scenario": STEADY, "file": str(tmp_path / "m.csv"),
        "time_column": "t", "columns": [{"column": "p", "signal": "tension", "element": 1,
                                          "unit": "kN", "tolerance": 1.0}]})
    folder = tmp_path / "project"
    folder.mkdir()
    assert series_path(target, folder, [tmp_path / "m.csv"]) == tmp_path / "m.csv"
    with pytest.raises(ValueError, match="an absolute path"):
        series_path(target, folder)


def test_ctrl_c_writes_the_best_point_so_far(example: Project, tmp_path: Path, monkeypatch) -> None:
    """The first Ctrl-C stops the fit after the run under way; -o and --json are written."""
    from afc_studio.calibrate import command

    _measured(tmp_path / "m.csv")
    project = _series_project(example, tmp_path, "m.csv")
    real = command.progress_line

    def interrupt(it):
        os.kill(os.getpid(), signal.SIGINT)
        return real(it)

    monkeypatch.setattr("afc_studio.calibrate.progress_line", interrupt)
    out, report = tmp_path / "out.afc", tmp_path / "r.json"
    assert main(["calibrate", str(project), "-o", str(out), "--json", str(report)]) == 1
    result = load_project(out).calibrations[0].last_result
    assert result is not None and result.status == "cancelled"
    assert json.loads(report.read_text(encoding="utf-8"))["status"] == "cancelled"


def test_a_german_logger_file_imports_and_fits(example: Project, tmp_path: Path) -> None:
    # What a German logger or Excel writes: semicolons, decimal commas, units in the heads. The
    # series is the model's own running tension at volume 1 (the head's, which the loaded run's
    # friction sets; volume 10's is slack at this pretension) with the loaded friction at 0.21;
    # the fit starts from the example's and must find 0.21 again from the file.
    from afc_studio.engine.simulation import simulate

    truth = example.model_copy(deep=True)
    truth.friction.loaded.sliding, truth.friction.loaded.static = 0.21, 0.21 * 1.25
    truth.scenarios = [truth.scenario(STEADY).model_copy(update={"duration_s": 30.0})]
    run = simulate(truth, STEADY)
    keep = run.time >= 20.0
    rows = "".join(f"{t:.2f};{f:.3f}\n".replace(".", ",")
                   for t, f in zip(run.time[keep], run["tension"][keep, 0], strict=True))  # kN
    (tmp_path / "Kettenzug.csv").write_bytes(("\ufeffZeit s;Kettenzug kN\n" + rows).encode())
    data = json.loads(_series_project(example, tmp_path, "Kettenzug.csv").read_text())
    data["scenarios"][0]["duration_s"] = 30.0
    data["calibrations"][0]["targets"][0]["start_s"] = 20.0
    data["calibrations"][0]["targets"][0]["columns"][0]["element"] = 1
    project = tmp_path / "p.afc"
    save_project(Project.model_validate(data), project)
    report = tmp_path / "fit.json"
    assert main(["calibrate", str(project), "--quiet", "--json", str(report)]) == 0
    (fitted,) = json.loads(report.read_text())["parameters"]
    assert fitted["value"] == pytest.approx(0.21, rel=0.01)
