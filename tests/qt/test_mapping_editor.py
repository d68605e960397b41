"""The mapping editor on real widgets: a browse of a replay server (run in a thread of its own
with its own asyncio loop, as a face's server runs beside the GUI), Suggest filling the table,
Save writing a file the loader reads back equal, a bad row refused with the loader's message
and nothing written, Cancel writing nothing, Undo bringing removed rows back, and the Monitor
page opening the editor and using the file it saved."""

from __future__ import annotations

import asyncio
import functools
import threading
from collections.abc import Iterator
from pathlib import Path

import pytest
from PySide6.QtWidgets import QDialog, QFileDialog

from afc_studio.monitor.mapping import (
    MonitorMapping,
    SignalMapping,
    SourceSettings,
    load_mapping,
    write_mapping,
)
from afc_studio.monitor.opcua import suggest
from afc_studio.monitor.server import ReplayServer
from afc_studio.qt.mapping_editor import MappingEditor, measurable_signals, units_for
from afc_studio.qt.monitor_sources import OPCUA
from tests.monitor.conftest import free_port

DRIVES = ("head", "tail")
QUANTITIES = {"motor_power": "kW", "motor_speed": "r/min", "stator_current": "A"}


class ServerThread:
    """A :class:`ReplayServer` on 127.0.0.1 in a thread running its own asyncio loop."""

    def __init__(self, recording: Path) -> None:
        self.endpoint = f"opc.tcp://127.0.0.1:{free_port()}/afc-studio/"
        self.loop = asyncio.new_event_loop()
        self.thread = threading.Thread(target=self.loop.run_forever, name="replay-server", daemon=True)
        self.thread.start()
        self.server = self._call(self._start(recording))

    async def _start(self, recording: Path) -> ReplayServer:
        server = ReplayServer(recording, self.endpoint)
        await server.start()
        return server

    def _call(self, coroutine):  # type: ignore[no-untyped-def]
        return asyncio.run_coroutine_threadsafe(coroutine, self.loop).result(30)

    def stop(self) -> None:
        self._call(self.server.stop())
        self.loop.call_soon_threadsafe(self.loop.stop)
        self.thread.join(10)
        self.loop.close()


@pytest.fixture
def server(tmp_path: Path) -> Iterator[ServerThread]:
    """Six signals of a two-drive face (kW, r/min, A), 50 samples."""
    signals = [f"{d}_{q}" for d in DRIVES for q in QUANTITIES]
    lines = [",".join(["time [s]", *(f"{s} [{QUANTITIES[s.split('_', 1)[1]]}]" for s in signals)])]
    lines += [",".join([f"{k / 100:.2f}", *(f"{k * (j + 1)}" for j in range(len(signals)))])
              for k in range(50)]
    recording = tmp_path / "run.csv"
    recording.write_text("\n".join(lines) + "\n", encoding="utf-8")
    running = ServerThread(recording)
    yield running
    running.stop()


def editor_on(qtbot, path: Path | None) -> MappingEditor:
    editor = MappingEditor(path, DRIVES)
    qtbot.addWidget(editor)
    editor.show()
    return editor


def browsed(qtbot, editor: MappingEditor) -> None:
    editor.browse_button.click()
    assert editor.busy.isVisible() and not editor.browse_button.isEnabled()
    qtbot.waitUntil(lambda: not editor.browsing, timeout=30_000)
    assert not editor.busy.isVisible() and editor.browse_button.isEnabled()


def test_browse_suggest_and_save_reads_back_equal(qtbot, server, tmp_path) -> None:
    path = tmp_path / "face.toml"
    editor = editor_on(qtbot, path)
    assert "new" not in editor.file_label.text() and str(path) in editor.file_label.text()
    assert (editor.sampling.value(), editor.publishing.value(), editor.timeout.value()) == (10.0, 100.0, 4.0)
    editor.endpoint.setText(server.endpoint)
    browsed(qtbot, editor)
    assert editor.browse_status.text() == "Variables holding a number: 6; naming a model signal: 6."
    listed = {editor.node_list.item(r, 1).text(): (editor.node_list.item(r, 0).text(),
                                                   editor.node_list.item(r, 2).text(),
                                                   editor.node_list.item(r, 3).text())
              for r in range(editor.node_list.rowCount())}
    assert listed == {node: ("/".join(("Drives", *signal.split("_", 1))), "Double",
                             QUANTITIES[signal.split("_", 1)[1]])
                      for signal, node in server.server.node_ids.items()}

    editor.suggest_button.click()
    assert editor.table.rowCount() == 6
    assert editor.fill_suggestions() == 0  # all mapped already: nothing twice
    rows = [editor.row_values(r) for r in range(editor.table.rowCount())]
    assert {r["signal"]: r["node"] for r in rows} == server.server.node_ids
    assert all(r["unit"] == QUANTITIES[r["signal"].split("_", 1)[1]] for r in rows)

    editor.save_button.click()
    assert editor.result() == QDialog.DialogCode.Accepted and editor.saved == path
    mapping = load_mapping(path, DRIVES)
    assert mapping.signals == suggest(editor.nodes, DRIVES)
    assert mapping.source == SourceSettings(endpoint=server.endpoint)


def test_browse_failure_names_what_failed(qtbot, tmp_path) -> None:
    editor = editor_on(qtbot, tmp_path / "face.toml")
    editor.endpoint.setText(f"opc.tcp://127.0.0.1:{free_port()}/nobody/")
    editor.timeout.setValue(2.0)
    browsed(qtbot, editor)
    text = editor.browse_status.text()
    assert text.startswith("Browsing failed: opc.tcp://127.0.0.1:") and "no server listens there" in text
    assert not editor.suggest_button.isEnabled() and not editor.add_nodes.isEnabled()
    editor.endpoint.setText("http://face")
    assert not editor.start_browse()
    assert editor.browse_status.text() == ('Cannot browse: endpoint = "http://face": String should '
                                           "match pattern '^opc\\.tcp://[^\\s]+$'")


def test_chosen_nodes_become_rows(qtbot, server, tmp_path) -> None:
    editor = editor_on(qtbot, tmp_path / "face.toml")
    editor.endpoint.setText(server.endpoint)
    browsed(qtbot, editor)
    editor.node_list.selectRow(0)
    assert editor.add_selected_nodes() == 1
    assert editor.add_selected_nodes() == 0  # that node is mapped already
    first = editor.nodes[0]
    assert editor.row_values(0) == {"node": first.node, "signal": "head_motor_power", "unit": "kW",
                                    "scale": "1", "offset": "0", "min": "", "max": ""}


def new_row(editor: MappingEditor, **cells: str) -> int:
    row = editor.add_row({"node": "ns=2;s=Drives.head.motor_power", "signal": "head_motor_power"})
    for key, text in cells.items():
        if key == "unit":
            editor._combo(row, 2).setCurrentText(text)
        else:
            col = ["node", "signal", "unit", "scale", "offset", "min", "max"].index(key)
            editor.table.item(row, col).setText(text)
    return row


@pytest.mark.parametrize(("cells", "named"), [
    ({"min": "5", "max": "1"}, "face.toml: signals row 2: min = 5: must be below max = 1"),
    ({"unit": "furlong"}, 'face.toml: signals row 2: unit = "furlong": unknown; known: W, kW, MW'),
    ({"scale": "2e12"}, "face.toml: signals row 2: scale = 2000000000000.0: Input should be less than "
                        "or equal to 1000000000 (allowed ≥ -1e+09 and ≤ 1e+09)"),
    ({"offset": "zero"}, "Signals row 2: offset = 'zero': not a number"),
    ({"node": "Drives.head.motor_power"}, 'face.toml: signals row 2: node = "Drives.head.motor_power": '
                                          "not an OPC UA node id"),
])
def test_a_bad_row_is_refused_naming_row_field_and_value(qtbot, tmp_path, cells, named) -> None:
    path = tmp_path / "face.toml"
    editor = editor_on(qtbot, path)
    editor.endpoint.setText("opc.tcp://10.0.0.5:4840/face/")
    editor.add_row({"node": "ns=2;s=Drives.tail.motor_power", "signal": "tail_motor_power"})
    row = new_row(editor, **cells)
    assert not editor.save()
    assert editor.message.isVisible() and editor.message.text().startswith(named)
    assert [i.row() for i in editor.table.selectionModel().selectedRows()] == [row]
    assert editor.isVisible() and not path.exists()


def test_a_bad_source_setting_is_refused(qtbot, tmp_path) -> None:
    path = tmp_path / "face.toml"
    editor = editor_on(qtbot, path)
    editor.endpoint.setText("opc.tcp://10.0.0.5:4840/face/")
    new_row(editor)
    editor.password_env.setText("FACE_PASSWORD")  # a password named, no user
    assert not editor.save()
    assert "user_env: is required when a password is named" in editor.message.text()
    editor.user_env.setText("FACE_USER")
    editor.security.setCurrentIndex(editor.security.findData("Basic256Sha256_SignAndEncrypt"))
    assert not editor.save()
    assert "needs certificate and private_key" in editor.message.text()
    (tmp_path / "pki").mkdir()
    for name in ("monitor-cert.pem", "monitor-key.pem"):
        (tmp_path / "pki" / name).write_text("-----BEGIN-----\n")
    editor.certificate.setText(str(tmp_path / "pki" / "monitor-cert.pem"))  # as a picker gives it
    editor.private_key.setText("pki/monitor-key.pem")
    assert editor.save() and not editor.message.isVisible()
    source = load_mapping(path).source
    assert (source.certificate, source.private_key, source.user_env, source.password_env) == (
        "pki/monitor-cert.pem", "pki/monitor-key.pem", "FACE_USER", "FACE_PASSWORD")
    assert "password =" not in path.read_text(encoding="utf-8")


def test_cancel_writes_nothing(qtbot, tmp_path) -> None:
    path = tmp_path / "face.toml"
    editor = editor_on(qtbot, path)
    editor.endpoint.setText("opc.tcp://10.0.0.5:4840/face/")
    new_row(editor)
    editor.findChild(type(editor.save_button), "mappingCancel").click()
    assert editor.result() == QDialog.DialogCode.Rejected and editor.saved is None
    assert not path.exists()


def test_an_existing_mapping_loads_and_cancel_keeps_it(qtbot, tmp_path) -> None:
    path = tmp_path / "face.toml"
    settings = MonitorMapping(source=SourceSettings(endpoint="opc.tcp://10.0.0.5:4840/face/",
                                                    sampling_interval_ms=20.0, user_env="FACE_USER",
                                                    keyring_service="afc-face-7"),
                              signal=[SignalMapping(node="ns=2;s=p", signal="head_motor_power", unit="W",
                                                    scale=2.0, offset=-1.5, min=0.0, max=1.2e6),
                                      SignalMapping(node="ns=2;s=c", signal="tail_cylinder_pressure",
                                                    unit="MPa")])
    write_mapping(settings, path)
    before = path.read_bytes()
    editor = editor_on(qtbot, path)
    assert editor.sampling.value() == 20.0 and editor.keyring_service.text() == "afc-face-7"
    assert editor.row_values(0) == {"node": "ns=2;s=p", "signal": "head_motor_power", "unit": "W",
                                    "scale": "2", "offset": "-1.5", "min": "0", "max": "1.2e+06"}
    assert editor.row_values(1)["unit"] == "MPa"
    editor.table.selectRow(0)
    editor.remove_selected()
    editor.endpoint.setText("opc.tcp://elsewhere:4840/")
    editor.reject()
    assert path.read_bytes() == before
    # Saved unchanged, it reads back as it was.
    again = editor_on(qtbot, path)
    assert again.save() and load_mapping(path).settings == settings


def test_removed_rows_come_back_with_undo(qtbot, tmp_path) -> None:
    editor = editor_on(qtbot, tmp_path / "face.toml")
    for k, signal in enumerate(("head_motor_power", "head_motor_speed", "tail_motor_power")):
        editor.add_row({"node": f"ns=2;s=n{k}", "signal": signal, "min": 1.0 + k})
    editor.table.item(1, 6).setText("not yet")  # a half-typed cell is restored as typed
    before = [editor.row_values(r) for r in range(3)]
    editor.table.clearSelection()
    editor.table.selectRow(0)
    editor.table.selectionModel().select(editor.table.model().index(1, 0),
                                         editor.table.selectionModel().SelectionFlag.Select
                                         | editor.table.selectionModel().SelectionFlag.Rows)
    editor.remove_selected()
    assert editor.table.rowCount() == 1 and editor.undo_button.isEnabled()
    editor.table.selectRow(0)
    editor.remove_selected()
    assert editor.table.rowCount() == 0
    editor.undo()
    editor.undo()
    assert [editor.row_values(r) for r in range(3)] == before
    assert not editor.undo_button.isEnabled()


def test_each_signal_offers_the_units_of_its_dimension() -> None:
    signals = measurable_signals(DRIVES)
    assert signals[:2] == ["head_motor_power", "head_motor_speed"] and signals[-1] == "tail_frame_extension"
    assert units_for("head_motor_power") == ["kW", "W", "MW"]
    assert units_for("tail_cylinder_pressure") == ["bar", "Pa", "kPa", "MPa"]
    assert units_for("tail_coupler_fill") == ["1", "%"]


def test_the_monitor_page_opens_the_editor_and_uses_the_saved_file(make_window, example, tmp_path,
                                                                   monkeypatch, qtbot) -> None:
    window = make_window(example)
    window.navigator.setCurrentRow(4)
    page = window.monitor_page
    page.kind.setCurrentIndex(page.kind.findData(OPCUA))
    assert page.edit_mapping.isVisible() and page.edit_mapping.text() == "New…"
    path = tmp_path / "face.toml"
    monkeypatch.setattr(QFileDialog, "getSaveFileName", lambda *a, **k: (str(tmp_path / "face"), ""))
    page.edit_mapping.click()
    editor = page.findChild(MappingEditor)
    assert editor is not None and editor.isVisible() and "new" in editor.file_label.text()
    editor.endpoint.setText("opc.tcp://10.0.0.5:4840/face/")
    editor.add_row({"node": "ns=2;s=Drives.head.motor_power"})
    assert editor.row_values(0)["signal"] == f"{example.drive_names[0]}_motor_power"
    editor.save_button.click()  # asks where: "face", given the .toml suffix
    assert path.is_file() and page.mapping.text() == str(path)
    assert page.edit_mapping.text() == "Edit…"
    assert page.read_inputs().choice.mapping == path
    reopened = page.edit_mapping_file()
    assert reopened.row_values(0)["node"] == "ns=2;s=Drives.head.motor_power"
    reopened.reject()


def test_a_browse_cut_short_says_so(qtbot, server, tmp_path, monkeypatch) -> None:
    """A server larger than the browse's node limit: the status says where it stopped."""
    import afc_studio.qt.mapping_editor as module

    monkeypatch.setattr(module, "browse", functools.partial(module.browse, limit=4))
    editor = editor_on(qtbot, tmp_path / "face.toml")
    editor.endpoint.setText(server.endpoint)
    browsed(qtbot, editor)
    # Breadth first: Drives, head, tail and one of head's variables.
    assert editor.browse_status.text() == (
        "Variables holding a number: 1; naming a model signal: 1. The browse stopped "
        "after 4 nodes: the server has more; type their node ids in.")
