"""The *Mapping editor*: the OPC UA mapping file (:mod:`afc_studio.monitor.mapping`) as a form.

Opened from the Monitor page beside its mapping file field (Edit… / New…). On the left the
``[source]`` settings (endpoint, intervals in ms, timeout in s, security with this client's
certificate and key and the server's certificate, the NAMES of the environment variables of
the user and password or a keyring service: the password itself is never stored) and the
table of signals (node id, model signal, the node's unit, scale, offset, min and max in that
unit). On the right the server's nodes: *Browse server…* runs
:func:`~afc_studio.monitor.opcua.browse` on a :class:`~afc_studio.qt.tasks.TaskRunner` thread
(its own asyncio loop, as the monitor's session runs), the nodes found are listed with their
path, id, type and unit, and the chosen ones are added as rows; *Suggest* fills rows from
:func:`~afc_studio.monitor.opcua.suggest`.

Save checks the whole file as the loader does (:func:`~afc_studio.monitor.mapping.mapping_from_dict`,
against the project's drives) and writes it with :func:`~afc_studio.monitor.mapping.write_mapping`
(atomic); a bad row or field is named with its value and the allowed range and nothing is
written. Cancel discards every change; rows removed are restored by Undo (Ctrl+Z).
"""

from __future__ import annotations

import asyncio
import functools
import os
import re
from collections.abc import Mapping as EnvMapping
from pathlib import Path
from typing import Any

from pydantic import ValidationError
from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt
from PySide6.QtGui import QAction, QKeySequence
from PySide6.QtWidgets import (
    QAbstractItemView,
    QComboBox,
    QDialog,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QProgressBar,
    QPushButton,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.monitor.frames import DRIVE_SIGNALS, TAIL_SIGNALS
from afc_studio.monitor.mapping import (
    SECURITY_MODES,
    UNITS,
    MappingError,
    SignalMapping,
    SourceSettings,
    load_mapping,
    mapping_from_dict,
    model_unit,
    write_mapping,
)
from afc_studio.monitor.opcua import (
    Browsed,
    NodeInfo,
    browse,
    suggest,
    suggested_signal,
)
from afc_studio.project.io import format_validation_error
from afc_studio.qt.forms import file_row
from afc_studio.qt.tasks import TaskRunner, TaskState

ERROR_STYLE = "color: #c62828;"
MAPPING_FILTER = QT_TRANSLATE_NOOP("MappingEditor", "OPC UA mapping (*.toml)")
CERTIFICATE_FILTER = QT_TRANSLATE_NOOP("MappingEditor", "Certificates and keys (*.pem *.der);;All files (*)")
SECURITY_LABELS = {
    "None": QT_TRANSLATE_NOOP("MappingEditor", "None (no signing, no encryption)"),
    "Basic256Sha256_Sign": QT_TRANSLATE_NOOP("MappingEditor", "Sign (Basic256Sha256)"),
    "Basic256Sha256_SignAndEncrypt": QT_TRANSLATE_NOOP("MappingEditor", "Sign and encrypt (Basic256Sha256)"),
}
# The signal table's columns: (key in [[signal]], title). Scale is a factor, the others in the
# row's unit (the node's).
COLUMNS = (
    ("node", QT_TRANSLATE_NOOP("MappingEditor", "Node id")),
    ("signal", QT_TRANSLATE_NOOP("MappingEditor", "Model signal")),
    ("unit", QT_TRANSLATE_NOOP("MappingEditor", "Node's unit")),
    ("scale", QT_TRANSLATE_NOOP("MappingEditor", "Scale (×)")),
    ("offset", QT_TRANSLATE_NOOP("MappingEditor", "Offset (in unit)")),
    ("min", QT_TRANSLATE_NOOP("MappingEditor", "Min (in unit)")),
    ("max", QT_TRANSLATE_NOOP("MappingEditor", "Max (in unit)")),
)
NODE_COLUMNS = (
    QT_TRANSLATE_NOOP("MappingEditor", "Path"),
    QT_TRANSLATE_NOOP("MappingEditor", "Node id"),
    QT_TRANSLATE_NOOP("MappingEditor", "Type"),
    QT_TRANSLATE_NOOP("MappingEditor", "Unit"),
)
NUMBER_COLUMNS = ("scale", "offset", "min", "max")
CANCEL_POLL_S = 0.05  # how often a browse's thread looks whether the dialog went away
# "signal[3].min = …" in a loader's message: the table's row 4.
_ROW_IN_MESSAGE = re.compile(r"signal\[(\d+)\]\.")


def measurable_signals(drives: tuple[str, ...]) -> list[str]:
    """The model signals a face with ``drives`` measures: each drive's, then the tail's."""
    return [f"{drive}_{suffix}" for drive in drives for suffix in DRIVE_SIGNALS] + list(TAIL_SIGNALS)


def units_for(signal: str) -> list[str]:
    """The units a node of ``signal`` may carry (those of its dimension), its model unit first."""
    model = model_unit(signal)
    if model is None or model not in UNITS:
        return list(UNITS)
    dimension = UNITS[model][0]
    return [model] + [u for u, (dim, _f) in UNITS.items() if dim == dimension and u != model]


def browse_task(state: TaskState, settings: SourceSettings, base_dir: Path,
                environ: EnvMapping[str, str] | None) -> Browsed:
    """Browse on the runner's thread in an asyncio loop of its own; a dialog closed meanwhile
    cancels it (polled every :data:`CANCEL_POLL_S`), so closing never waits for the server."""

    async def run() -> Browsed:
        task = asyncio.ensure_future(browse(settings, base_dir=base_dir, environ=environ))
        while not task.done():
            await asyncio.wait({task}, timeout=CANCEL_POLL_S)
            if state.cancelled:
                task.cancel()
                return Browsed([])
        return task.result()

    return asyncio.run(run())


class MappingEditor(QDialog):
    """The mapping file ``path`` (None: a new one, saved where the user says) of a project
    with ``drives``. ``environ``: where a browse reads the user and password variables
    (default ``os.environ``). :attr:`saved` is the file written when the dialog is accepted."""

    def __init__(self, path: Path | None, drives: tuple[str, ...], parent: QWidget | None = None,
                 environ: EnvMapping[str, str] | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("mappingEditor")
        self.setWindowTitle(self.tr("Mapping editor"))
        self.path = path
        self.drives = drives
        self.environ = environ
        self.saved: Path | None = None
        self.nodes: list[NodeInfo] = []
        self._found = ""  # what the last browse found, in words
        self.signals = measurable_signals(drives)
        self._removed: list[list[tuple[int, dict[str, Any]]]] = []  # undo: rows removed, by action
        self.runner = TaskRunner("browse", self)
        self.runner.finished.connect(self._on_browsed)
        self.runner.failed.connect(self._on_browse_failed)
        self._build()
        if path is None or not path.is_file() or not self.load(path):
            self._set_defaults()
            self._show_path()
        self._on_security_changed()
        self.resize(1340, 700)  # within a 1366×768 laptop's screen

    # -- building ------------------------------------------------------------------------
    def _build(self) -> None:
        self.file_label = QLabel()
        self.file_label.setObjectName("mappingFile")
        self.file_label.setWordWrap(True)
        left = QWidget()
        column = QVBoxLayout(left)
        column.setContentsMargins(0, 0, 0, 0)
        column.addWidget(self._source_box())
        column.addWidget(self._signal_box(), 1)
        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(left)
        splitter.addWidget(self._nodes_box())
        splitter.setStretchFactor(0, 3)
        splitter.setStretchFactor(1, 2)
        splitter.setSizes([860, 480])

        self.message = QLabel()
        self.message.setObjectName("mappingMessage")
        self.message.setWordWrap(True)
        self.message.setStyleSheet(ERROR_STYLE)
        self.message.setTextInteractionFlags(Qt.TextInteractionFlag.TextSelectableByMouse)
        self.message.hide()
        load = QPushButton(self.tr("Load…"))
        load.setObjectName("mappingLoad")
        load.setToolTip(self.tr("Read another mapping file into the editor"))
        load.clicked.connect(self._pick_load)
        self.save_button = QPushButton(self.tr("Save"))
        self.save_button.setObjectName("mappingSave")
        self.save_button.setDefault(True)
        self.save_button.clicked.connect(lambda: self.save())
        save_as = QPushButton(self.tr("Save as…"))
        save_as.setObjectName("mappingSaveAs")
        save_as.clicked.connect(lambda: self.save(ask=True))
        cancel = QPushButton(self.tr("Cancel"))
        cancel.setObjectName("mappingCancel")
        cancel.setToolTip(self.tr("Close without writing: every change is discarded"))
        cancel.clicked.connect(self.reject)
        buttons = QHBoxLayout()
        buttons.addWidget(load)
        buttons.addStretch(1)
        buttons.addWidget(self.save_button)
        buttons.addWidget(save_as)
        buttons.addWidget(cancel)
        layout = QVBoxLayout(self)
        layout.addWidget(self.file_label)
        layout.addWidget(splitter, 1)
        layout.addWidget(self.message)
        layout.addLayout(buttons)

        undo = QAction(self.tr("Undo"), self)
        undo.setShortcut(QKeySequence.StandardKey.Undo)
        undo.triggered.connect(self.undo)
        self.addAction(undo)

    def _interval(self, name: str, tip: str) -> QDoubleSpinBox:
        box = QDoubleSpinBox()
        box.setObjectName(name)
        box.setRange(1.0, 60_000.0)  # SourceSettings' range, ms
        box.setDecimals(1)
        box.setSuffix(" ms")
        box.setToolTip(tip)
        return box

    def _source_box(self) -> QGroupBox:
        box = QGroupBox(self.tr("Server"))
        form = QFormLayout(box)
        form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.DontWrapRows)
        self.endpoint = QLineEdit()
        self.endpoint.setObjectName("mappingEndpoint")
        self.endpoint.setPlaceholderText("opc.tcp://10.0.0.5:4840/face/")
        form.addRow(self.tr("Endpoint URL"), self.endpoint)
        self.sampling = self._interval("mappingSampling", self.tr("The controller's sample period: "
                                                                  "how often the server samples each node"))
        self.publishing = self._interval("mappingPublishing", self.tr("How often the server sends "
                                                                      "what it sampled"))
        self.timeout = QDoubleSpinBox()
        self.timeout.setObjectName("mappingTimeout")
        self.timeout.setRange(0.1, 600.0)  # SourceSettings: > 0, ≤ 600 s
        self.timeout.setDecimals(1)
        self.timeout.setSuffix(" s")
        self.timeout.setToolTip(self.tr("How long an answer of the server may take"))
        intervals = QHBoxLayout()
        for label, spin in ((self.tr("sampling"), self.sampling),
                            (self.tr("publishing"), self.publishing),
                            (self.tr("timeout"), self.timeout)):
            intervals.addWidget(QLabel(label))
            intervals.addWidget(spin, 1)
        form.addRow(self.tr("Intervals"), intervals)
        self.security = QComboBox()
        self.security.setObjectName("mappingSecurity")
        for mode in SECURITY_MODES:
            self.security.addItem(self.tr(str(SECURITY_LABELS[mode])), mode)
        self.security.currentIndexChanged.connect(lambda _i: self._on_security_changed())
        form.addRow(self.tr("Security"), self.security)
        self.certificate = QLineEdit()
        self.certificate.setObjectName("mappingCertificate")
        self.certificate.setPlaceholderText(self.tr("this client's certificate, e.g. pki/monitor-cert.pem"))
        self.private_key = QLineEdit()
        self.private_key.setObjectName("mappingPrivateKey")
        self.private_key.setPlaceholderText(self.tr("this client's private key"))
        self.server_certificate = QLineEdit()
        self.server_certificate.setObjectName("mappingServerCertificate")
        self.server_certificate.setPlaceholderText(
            self.tr("optional: the server's, to be sure it is the face's"))
        hint = self.tr("Choose the file (it must lie in the mapping file's folder)")
        self.certificate_rows = [file_row(e, functools.partial(self._pick_certificate, e), hint)
                                 for e in (self.certificate, self.private_key, self.server_certificate)]
        for label, row in zip((self.tr("Certificate"), self.tr("Private key"), self.tr("Server certificate")),
                              self.certificate_rows, strict=True):
            form.addRow(label, row)
        self.user_env = QLineEdit()
        self.user_env.setObjectName("mappingUserEnv")
        self.user_env.setPlaceholderText("AFC_OPCUA_USER")
        self.password_env = QLineEdit()
        self.password_env.setObjectName("mappingPasswordEnv")
        self.password_env.setPlaceholderText("AFC_OPCUA_PASSWORD")
        self.keyring_service = QLineEdit()
        self.keyring_service.setObjectName("mappingKeyring")
        self.keyring_service.setPlaceholderText(self.tr(
            "or: the password from the system keyring's entry of this service, e.g. afc-studio-face"))
        credentials = QHBoxLayout()
        for label, widget in ((self.tr("user"), self.user_env), (self.tr("password"), self.password_env)):
            credentials.addWidget(QLabel(label))
            credentials.addWidget(widget, 1)
        form.addRow(self.tr("Environment variables"), credentials)
        form.addRow(self.tr("Keyring service"), self.keyring_service)
        note = QLabel(self.tr("The NAMES of the environment variables holding the user and the "
                              "password (or a keyring service holding the password): the password "
                              "itself is never stored in the mapping. Empty: no user."))
        note.setObjectName("mappingPasswordNote")
        note.setWordWrap(True)
        form.addRow(note)
        return box

    def _signal_box(self) -> QGroupBox:
        box = QGroupBox(self.tr("Signals"))
        layout = QVBoxLayout(box)
        self.table = QTableWidget(0, len(COLUMNS))
        self.table.setObjectName("mappingSignals")
        self.table.setHorizontalHeaderLabels([self.tr(str(title)) for _key, title in COLUMNS])
        self.table.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.table.verticalHeader().setDefaultSectionSize(26)
        # A long node id keeps its end, where its ids differ (ns=2;s=…head.motor_power).
        self.table.setTextElideMode(Qt.TextElideMode.ElideLeft)
        header = self.table.horizontalHeader()
        header.setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        for col in range(1, len(COLUMNS)):
            header.setSectionResizeMode(col, QHeaderView.ResizeMode.ResizeToContents)
        self.table.setToolTip(self.tr("value = node × scale + offset, in the node's unit; a value "
                                      "outside [min, max] is flagged, not passed on (empty: no limit)"))
        layout.addWidget(self.table, 1)
        add = QPushButton(self.tr("Add row"))
        add.setObjectName("mappingAddRow")
        add.clicked.connect(lambda: self.add_row())
        remove = QPushButton(self.tr("Remove rows"))
        remove.setObjectName("mappingRemoveRows")
        remove.setToolTip(self.tr("Remove the selected rows (Undo, Ctrl+Z, brings them back)"))
        remove.clicked.connect(self.remove_selected)
        self.undo_button = QPushButton(self.tr("Undo removal"))
        self.undo_button.setObjectName("mappingUndo")
        self.undo_button.setEnabled(False)
        self.undo_button.clicked.connect(self.undo)
        row = QHBoxLayout()
        row.addWidget(add)
        row.addWidget(remove)
        row.addWidget(self.undo_button)
        row.addStretch(1)
        layout.addLayout(row)
        return box

    def _nodes_box(self) -> QGroupBox:
        box = QGroupBox(self.tr("The server's nodes"))
        layout = QVBoxLayout(box)
        self.browse_button = QPushButton(self.tr("Browse server…"))
        self.browse_button.setObjectName("mappingBrowse")
        self.browse_button.setToolTip(self.tr("Connect with the settings on the left and list the "
                                              "variables holding a number under Objects"))
        self.browse_button.clicked.connect(self.start_browse)
        self.busy = QProgressBar()
        self.busy.setObjectName("mappingBusy")
        self.busy.setRange(0, 0)  # a browse says nothing of its progress: busy, not a fraction
        self.busy.setMaximumHeight(14)
        self.busy.setTextVisible(False)
        self.busy.hide()
        top = QHBoxLayout()
        top.addWidget(self.browse_button)
        top.addWidget(self.busy, 1)
        layout.addLayout(top)
        self.browse_status = QLabel(self.tr("Not browsed yet."))
        self.browse_status.setObjectName("mappingBrowseStatus")
        self.browse_status.setWordWrap(True)
        layout.addWidget(self.browse_status)
        self.node_list = QTableWidget(0, len(NODE_COLUMNS))
        self.node_list.setObjectName("mappingNodes")
        self.node_list.setHorizontalHeaderLabels([self.tr(str(c)) for c in NODE_COLUMNS])
        self.node_list.setEditTriggers(QAbstractItemView.EditTrigger.NoEditTriggers)
        self.node_list.setSelectionBehavior(QAbstractItemView.SelectionBehavior.SelectRows)
        self.node_list.setSelectionMode(QAbstractItemView.SelectionMode.ExtendedSelection)
        self.node_list.verticalHeader().setVisible(False)
        self.node_list.setWordWrap(False)
        self.node_list.setTextElideMode(Qt.TextElideMode.ElideLeft)
        header = self.node_list.horizontalHeader()
        for col in range(len(NODE_COLUMNS)):
            header.setSectionResizeMode(col, QHeaderView.ResizeMode.ResizeToContents)
        header.setSectionResizeMode(1, QHeaderView.ResizeMode.Stretch)
        self.node_list.doubleClicked.connect(lambda _index: self.add_selected_nodes())
        layout.addWidget(self.node_list, 1)
        self.add_nodes = QPushButton(self.tr("Add selected"))
        self.add_nodes.setObjectName("mappingAddNodes")
        self.add_nodes.setToolTip(self.tr("A row for each selected node (double-click adds one)"))
        self.add_nodes.clicked.connect(self.add_selected_nodes)
        self.suggest_button = QPushButton(self.tr("Suggest"))
        self.suggest_button.setObjectName("mappingSuggest")
        self.suggest_button.setToolTip(self.tr("A row for each node whose path names a model signal "
                                               "(Drives/head/motor_power → head_motor_power) not "
                                               "mapped yet"))
        self.suggest_button.clicked.connect(self.fill_suggestions)
        row = QHBoxLayout()
        row.addWidget(self.add_nodes)
        row.addWidget(self.suggest_button)
        row.addStretch(1)
        layout.addLayout(row)
        self._update_node_buttons()
        return box

    # -- the [source] fields ---------------------------------------------------------------
    def _show_path(self) -> None:
        self.file_label.setText(self.tr("Mapping file: {path}").format(path=str(self.path)) if self.path
                                else self.tr("Mapping file: new (Save asks where)"))

    def _set_defaults(self) -> None:
        """A new mapping's intervals and timeout: the mapping file's defaults."""
        fields = SourceSettings.model_fields
        self.sampling.setValue(fields["sampling_interval_ms"].default)
        self.publishing.setValue(fields["publishing_interval_ms"].default)
        self.timeout.setValue(fields["timeout_s"].default)

    def _on_security_changed(self) -> None:
        secured = self.security.currentData() != "None"
        for row in self.certificate_rows:
            row.setEnabled(secured)

    def _set_source(self, source: SourceSettings) -> None:
        self.endpoint.setText(source.endpoint)
        self.sampling.setValue(source.sampling_interval_ms)
        self.publishing.setValue(source.publishing_interval_ms)
        self.timeout.setValue(source.timeout_s)
        self.security.setCurrentIndex(self.security.findData(source.security))
        for edit, value in ((self.certificate, source.certificate), (self.private_key, source.private_key),
                            (self.server_certificate, source.server_certificate),
                            (self.user_env, source.user_env), (self.password_env, source.password_env),
                            (self.keyring_service, source.keyring_service)):
            edit.setText(value or "")

    def source_data(self) -> dict[str, Any]:
        """The ``[source]`` table as the fields give it (empty fields left out)."""
        data: dict[str, Any] = {"endpoint": self.endpoint.text().strip(),
                                "sampling_interval_ms": self.sampling.value(),
                                "publishing_interval_ms": self.publishing.value(),
                                "timeout_s": self.timeout.value(),
                                "security": self.security.currentData()}
        keys = ["user_env", "password_env", "keyring_service"]
        if data["security"] != "None":  # certificates of a mode that uses none would be refused
            keys = ["certificate", "private_key", "server_certificate", *keys]
        for key in keys:
            text = getattr(self, key).text().strip()
            if text:
                data[key] = self._relative(text) if key.endswith(("certificate", "key")) else text
        return data

    def _relative(self, text: str) -> str:
        """A picked file as the mapping names it: relative to the mapping's folder when it
        lies in it (else as given: the check then says it must)."""
        if self.path is None or not Path(text).is_absolute():
            return text
        folder = self.path.parent.resolve()
        full = Path(text).resolve()
        return full.relative_to(folder).as_posix() if folder in full.parents else text

    def _pick_certificate(self, edit: QLineEdit) -> None:
        folder = str(self.path.parent) if self.path is not None else ""
        path, _ = QFileDialog.getOpenFileName(self, self.tr("Certificate or key file"), folder,
                                              self.tr(str(CERTIFICATE_FILTER)))
        if path:
            edit.setText(self._relative(path))

    # -- the signal rows -------------------------------------------------------------------
    def add_row(self, values: dict[str, Any] | None = None, at: int | None = None) -> int:
        """A row of ``values`` (the keys of a ``[[signal]]``; a new row: the first signal not
        mapped yet, in its model unit) at ``at`` (default: the end); its index."""
        values = dict(values or {})
        if not values.get("signal"):
            mapped = {self.row_values(r)["signal"] for r in range(self.table.rowCount())}
            values["signal"] = next((s for s in self.signals if s not in mapped), self.signals[0])
        row = self.table.rowCount() if at is None else at
        self.table.insertRow(row)
        self.table.setItem(row, 0, QTableWidgetItem(str(values.get("node", ""))))
        signal = QComboBox()
        signal.addItems(self.signals)
        if values["signal"] not in self.signals:  # a mapping of another project's drives
            signal.addItem(values["signal"])
        signal.setCurrentText(values["signal"])
        unit = QComboBox()
        # Editable: a unit may be typed as the server's documentation gives it; Save refuses
        # one the mapping does not know, naming those it does.
        unit.setEditable(True)
        signal.currentTextChanged.connect(lambda name, unit=unit: self._fill_units(unit, name))
        self._fill_units(unit, values["signal"], values.get("unit"))
        self.table.setCellWidget(row, 1, signal)
        self.table.setCellWidget(row, 2, unit)
        defaults = {"scale": 1.0, "offset": 0.0}
        for col, (key, _title) in enumerate(COLUMNS[3:], start=3):
            value = values.get(key, defaults.get(key))
            # A text is a cell as it was typed (an undone removal of a row not saved yet).
            text = value if isinstance(value, str) else "" if value is None else f"{value:g}"
            item = QTableWidgetItem(text)
            item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
            self.table.setItem(row, col, item)
        return row

    def _fill_units(self, combo: QComboBox, signal: str, unit: str | None = None) -> None:
        """The units of ``signal``'s dimension; ``unit`` (or the one shown, when it fits) chosen."""
        keep = unit if unit is not None else combo.currentText()
        units = units_for(signal)
        combo.blockSignals(True)
        combo.clear()
        combo.addItems(units)
        if keep and keep not in units:  # a unit the file gave that does not fit: shown, refused on save
            combo.addItem(keep)
        combo.setCurrentText(keep if keep and (keep in units or unit is not None) else units[0])
        combo.blockSignals(False)

    def _combo(self, row: int, col: int) -> QComboBox:
        widget = self.table.cellWidget(row, col)
        assert isinstance(widget, QComboBox)
        return widget

    def row_values(self, row: int) -> dict[str, Any]:
        """A row as its cells give it: text of the node and numbers, the combos' choices."""
        values: dict[str, Any] = {"node": self._text(row, 0), "signal": self._combo(row, 1).currentText(),
                                  "unit": self._combo(row, 2).currentText()}
        for col, (key, _title) in enumerate(COLUMNS[3:], start=3):
            values[key] = self._text(row, col)
        return values

    def _text(self, row: int, col: int) -> str:
        item = self.table.item(row, col)
        return item.text().strip() if item is not None else ""

    def set_rows(self, signals: list[SignalMapping]) -> None:
        self.table.setRowCount(0)
        for item in signals:
            self.add_row(item.model_dump())

    def remove_selected(self) -> None:
        """Remove the selected rows at once (no question: Undo brings them back)."""
        rows = sorted({index.row() for index in self.table.selectionModel().selectedRows()})
        if not rows and self.table.currentRow() >= 0:
            rows = [self.table.currentRow()]
        if not rows:
            return
        self._removed.append([(r, self.row_values(r)) for r in rows])
        for r in reversed(rows):
            self.table.removeRow(r)
        self.undo_button.setEnabled(True)

    def undo(self) -> None:
        """Put back the rows the last removal took, where they were."""
        if not self._removed:
            return
        for row, values in self._removed.pop():
            self.add_row(self._typed(values), at=min(row, self.table.rowCount()))
        self.undo_button.setEnabled(bool(self._removed))

    @staticmethod
    def _typed(values: dict[str, Any]) -> dict[str, Any]:
        """A row's texts with its numbers as numbers again (a text that is none kept as text
        would be lost: it goes back as it was typed)."""
        out = dict(values)
        for key in NUMBER_COLUMNS:
            try:
                out[key] = float(values[key]) if values[key] != "" else None
            except ValueError:
                out[key] = values[key]
        return out

    # -- the whole mapping -----------------------------------------------------------------
    def mapping_data(self) -> dict[str, Any]:
        """The mapping's TOML data from the fields; :class:`MappingError` naming the row and
        field of a number that is none."""
        signals = []
        for row in range(self.table.rowCount()):
            values = self.row_values(row)
            item: dict[str, Any] = {"node": values["node"], "signal": values["signal"],
                                    "unit": values["unit"]}
            for key in NUMBER_COLUMNS:
                text = values[key].replace(",", ".") if values[key].count(",") == 1 else values[key]
                if text == "":
                    if key in ("scale", "offset"):
                        raise MappingError(self.tr("Signals row {row}: {field} = (empty): give a "
                                                   "number ({default} by default)").format(
                            row=row + 1, field=key, default=1 if key == "scale" else 0),
                            f"signal[{row}].{key}")
                    continue
                try:
                    item[key] = float(text)
                except ValueError:
                    raise MappingError(self.tr("Signals row {row}: {field} = {value}: not a number").format(
                        row=row + 1, field=key, value=repr(values[key])), f"signal[{row}].{key}") from None
            signals.append(item)
        return {"source": self.source_data(), "signal": signals}

    def validated(self, path: Path) -> Any:
        """The fields as a mapping file at ``path``, checked as the loader checks one (and
        against the project's drives); :class:`MappingError` with the rows named 1, 2, …"""
        data = self.mapping_data()
        if not data["signal"]:
            raise MappingError(self.tr("Signals: map at least one node (Add row, or Browse server… "
                                       "then Suggest)"), "signal")
        try:
            return mapping_from_dict(data, path.name, path.parent, self.drives)
        except MappingError as exc:
            # The row's place for the table: the loader's field, else its message's signal[k].
            where = _ROW_IN_MESSAGE.search(exc.field) or _ROW_IN_MESSAGE.search(str(exc))
            raise MappingError(self._rows_named(str(exc)), where.group(0) if where else "") from None

    def _rows_named(self, message: str) -> str:
        return _ROW_IN_MESSAGE.sub(
            lambda m: self.tr("signals row {row}: ").format(row=int(m.group(1)) + 1), message)

    def save(self, ask: bool = False) -> bool:
        """Check and write the mapping (to a file the user picks when it has none, or ``ask``);
        the dialog is accepted then. False, the reason shown and nothing written, if not."""
        path = self.path
        if path is None or ask:
            start = str(path) if path is not None else ""
            chosen, _ = QFileDialog.getSaveFileName(self, self.tr("Save the mapping"), start,
                                                    self.tr(str(MAPPING_FILTER)))
            if not chosen:
                return False
            path = Path(chosen) if chosen.lower().endswith(".toml") else Path(chosen + ".toml")
        try:
            mapping = self.validated(path)
            write_mapping(mapping.settings, path)
        except MappingError as exc:
            self._show_problem(str(exc), exc.field)
            return False
        except OSError as exc:
            self._show_problem(self.tr("{path}: cannot be written ({problem})").format(
                path=str(path), problem=exc.strerror or exc))
            return False
        self._show_problem("")
        self.path = self.saved = path
        self.accept()
        return True

    def load(self, path: Path) -> bool:
        """Read the mapping file ``path`` into the fields (not checked against the project's
        drives, so that a mapping of other drive names opens; Save checks it)."""
        try:
            mapping = load_mapping(path)
        except MappingError as exc:
            self._show_problem(str(exc))
            return False
        self.path = path
        self._set_source(mapping.source)
        self.set_rows(mapping.signals)
        self._removed.clear()
        self.undo_button.setEnabled(False)
        self._show_path()
        self._show_problem("")
        return True

    def _pick_load(self) -> None:
        start = str(self.path.parent) if self.path is not None else ""
        chosen, _ = QFileDialog.getOpenFileName(self, self.tr("Load a mapping"), start,
                                                self.tr(str(MAPPING_FILTER)))
        if chosen:
            self.load(Path(chosen))

    def _show_problem(self, message: str, field: str = "") -> None:
        """The message under the form; the row its ``field`` (``signal[k]…``) names selected."""
        self.message.setText(message)
        self.message.setVisible(bool(message))
        match = _ROW_IN_MESSAGE.search(field)
        if match and int(match.group(1)) < self.table.rowCount():
            self.table.selectRow(int(match.group(1)))

    # -- browsing the server ----------------------------------------------------------------
    @property
    def browsing(self) -> bool:
        return self.runner.running

    def start_browse(self) -> bool:
        """Browse the server the [source] fields name, on the runner's thread; False (the
        reason shown) when the fields cannot be used."""
        if self.browsing:
            return False
        try:
            settings = SourceSettings.model_validate(self.source_data())
        except ValidationError as exc:
            problem = format_validation_error(exc, SourceSettings).replace("\n", "; ")
            self.browse_status.setText(self.tr("Cannot browse: {problem}").format(problem=problem))
            self.browse_status.setStyleSheet(ERROR_STYLE)
            return False
        base = self.path.parent if self.path is not None else Path.cwd()
        self.browse_status.setStyleSheet("")
        self.browse_status.setText(self.tr("Browsing {endpoint}…").format(endpoint=settings.endpoint))
        self.busy.show()
        self.browse_button.setEnabled(False)
        self.runner.start(browse_task, settings, base, self.environ if self.environ is not None
                          else os.environ)
        return True

    def _on_browsed(self, browsed: Browsed) -> None:
        self._browse_ended()
        self.nodes = nodes = browsed.nodes
        self.node_list.setRowCount(0)
        for info in nodes:
            row = self.node_list.rowCount()
            self.node_list.insertRow(row)
            # The range in the tip: a column of its own would crowd out the path and id.
            tip = "" if info.eu_range is None else self.tr("EURange {low} … {high} {unit}").format(
                low=f"{info.eu_range[0]:g}", high=f"{info.eu_range[1]:g}", unit=info.unit)
            for col, text in enumerate((info.path, info.node, info.data_type, info.unit)):
                item = QTableWidgetItem(text)
                item.setToolTip(tip)
                self.node_list.setItem(row, col, item)
        self._found = self.tr("Variables holding a number: {count}; naming a model signal: "
                              "{signals}.").format(
            count=len(nodes), signals=sum(suggested_signal(n.path, self.drives) is not None for n in nodes))
        if browsed.stopped == "limit":
            self._found += " " + self.tr("The browse stopped after {limit} nodes: the server has "
                                         "more; type their node ids in.").format(limit=browsed.limit)
        elif browsed.stopped == "depth":
            self._found += " " + self.tr("The browse stopped {depth} levels below Objects: deeper "
                                         "nodes were not looked at; type their node ids in.").format(
                depth=browsed.depth)
        self.browse_status.setText(self._found)
        self._update_node_buttons()

    def _on_browse_failed(self, message: str) -> None:
        self._browse_ended()
        self.browse_status.setText(self.tr("Browsing failed: {message}").format(message=message))
        self.browse_status.setStyleSheet(ERROR_STYLE)

    def _browse_ended(self) -> None:
        self.busy.hide()
        self.browse_button.setEnabled(True)

    def _update_node_buttons(self) -> None:
        self.add_nodes.setEnabled(bool(self.nodes))
        self.suggest_button.setEnabled(bool(self.nodes))

    def _mapped(self) -> tuple[set[str], set[str]]:
        """The nodes and signals the table maps already."""
        rows = [self.row_values(r) for r in range(self.table.rowCount())]
        return {r["node"] for r in rows}, {r["signal"] for r in rows}

    def add_selected_nodes(self) -> int:
        """A row for each selected node not mapped yet (its signal the one its path names, if
        any; its unit the node's when it fits); how many were added."""
        nodes, _signals = self._mapped()
        added = 0
        for row in sorted({index.row() for index in self.node_list.selectionModel().selectedRows()}):
            info = self.nodes[row]
            if info.node in nodes:
                continue
            signal = suggested_signal(info.path, self.drives) or ""
            unit = info.unit if signal and info.unit in units_for(signal) else None
            self.add_row({"node": info.node, "signal": signal, "unit": unit})
            nodes.add(info.node)
            added += 1
        return added

    def fill_suggestions(self) -> int:
        """Rows from :func:`suggest` for the signals and nodes not mapped yet; how many."""
        nodes, signals = self._mapped()
        added = 0
        for item in suggest(self.nodes, self.drives):
            if item.node not in nodes and item.signal not in signals:
                self.add_row(item.model_dump())
                added += 1
        self.browse_status.setStyleSheet("")
        self.browse_status.setText(self._found + " " + self.tr("Suggest added {count} rows.").format(
            count=added))
        return added

    def done(self, result: int) -> None:
        """Closing (Save, Cancel, Esc): a browse under way is cancelled and its thread ended."""
        self.runner.shutdown()
        super().done(result)
