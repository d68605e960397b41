"""The *Monitor* page (the navigator's fifth row): the virtual chain-tension sensor on a
running face, or on a recording replayed as one.

On the left the Connect panel: the source (an OPC UA server through a mapping file, or a
recorded CSV, .xlsx or result store replayed at a speed), the operating scenario, the
model's control volumes and ensemble members, the estimator on or off (off: the open-loop
model), the recording, Start and Stop. On the right the status line, the estimated factors,
four live plots (:mod:`afc_studio.qt.monitor_plots`) and the alarm list.

The session runs on the page's :class:`~afc_studio.qt.tasks.TaskRunner` (see
:mod:`afc_studio.qt.monitor_live`); a timer drains what it computed every
:data:`~afc_studio.qt.monitor_live.REFRESH_MS`. Stop, closing the window, opening another
project or quitting stop the session; its recording is then closed complete. A session under
way survives a language switch: the rebuilt page takes it over (:meth:`MonitorPage.kept`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass
from datetime import datetime
from pathlib import Path
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt, QTimer, Signal
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDoubleSpinBox,
    QFileDialog,
    QFormLayout,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QPushButton,
    QScrollArea,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio import paths
from afc_studio.monitor.alarms import AlarmEvent
from afc_studio.monitor.estimator import EstimatorSettings, operating_scenario
from afc_studio.monitor.experiment import places
from afc_studio.monitor.frames import Source
from afc_studio.monitor.session import MonitorSession, SessionStats
from afc_studio.qt.forms import INVALID_STYLE, file_row
from afc_studio.qt.mapping_editor import MappingEditor
from afc_studio.qt.monitor_live import REFRESH_MS, LiveMonitor, MonitorHistory, monitor_task
from afc_studio.qt.monitor_plots import MonitorPlots
from afc_studio.qt.monitor_sources import OPCUA, REPLAY, SourceChoice, make_source
from afc_studio.qt.session import DONE, NOT_STARTED, RUNNING, Session
from afc_studio.qt.tasks import TaskRunner

SourceFactory = Any  # Callable[[SourceChoice, Project], Source]; tests give their own
ELEMENTS = (8, 2000)  # control volumes n, even (the model's range)
MEMBERS = (2, 64)  # ensemble members: two for a spread, more than 64 cannot keep real time
SPEED = (0.0, 100.0)  # replay speed, × real time (0: as fast as it computes)
ACTIVE_COLOUR = QColor("#fdecea")
ERROR_STYLE = "color: #c62828;"
RECORD_FILTER = QT_TRANSLATE_NOOP("MonitorPage", "Result store (*.h5)")
REPLAY_FILTER = QT_TRANSLATE_NOOP("MonitorPage", "Recordings (*.csv *.xlsx *.h5);;All files (*)")
MAPPING_FILTER = QT_TRANSLATE_NOOP("MonitorPage", "OPC UA mapping (*.toml)")
ALARM_NAMES = {
    "jam": QT_TRANSLATE_NOOP("MonitorPage", "Jam"),
    "slack": QT_TRANSLATE_NOOP("MonitorPage", "Slack chain"),
    "overload": QT_TRANSLATE_NOOP("MonitorPage", "Overload"),
    "load_share": QT_TRANSLATE_NOOP("MonitorPage", "Load share"),
    "signal_loss": QT_TRANSLATE_NOOP("MonitorPage", "Signal loss"),
}
STATES = {"raised": QT_TRANSLATE_NOOP("MonitorPage", "raised"),
          "cleared": QT_TRANSLATE_NOOP("MonitorPage", "cleared")}
ALARM_COLUMNS = (
    QT_TRANSLATE_NOOP("MonitorPage", "Time (s)"),
    QT_TRANSLATE_NOOP("MonitorPage", "Alarm"),
    QT_TRANSLATE_NOOP("MonitorPage", "State"),
    QT_TRANSLATE_NOOP("MonitorPage", "Message"),
    QT_TRANSLATE_NOOP("MonitorPage", "Value"),
)


class InputError(ValueError):
    """A field of the Connect panel that cannot be used; ``field`` is its editor."""

    def __init__(self, message: str, field: QWidget) -> None:
        super().__init__(message)
        self.field = field


@dataclass(frozen=True)
class MonitorInputs:
    """The Connect panel read and checked: the source, the model and the recording."""

    choice: SourceChoice
    scenario: str
    elements: int
    members: int
    correct: bool
    record: Path | None


@dataclass
class MonitorKept:
    """What a rebuilt page (another language) takes over: the fields' values and a session
    under way with its runner and what it showed."""

    fields: dict[str, Any]
    runner: TaskRunner | None
    live: LiveMonitor | None
    inputs: MonitorInputs | None
    history: MonitorHistory | None
    events: list[AlarmEvent]
    ended: bool
    recording: Path | None


def default_recording(project_path: Path | None, when: datetime) -> Path:
    """A new recording's file: beside the project file (else in the user's data folder)."""
    folder = project_path.parent if project_path is not None else paths.user_data_dir() / "recordings"
    stem = project_path.stem if project_path is not None else "monitor"
    return folder / f"{stem}-monitor-{when:%Y%m%d-%H%M%S}.h5"


class MonitorPage(QWidget):
    """The Monitor page of the session's project.

    Signals: ``monitor_ended(str)`` the status text when a session ends (stopped, finished
    or failed); ``recording_written(str)`` the path of a complete recording; ``open_stage(int)``
    show that stage (0-based): stage 3 once it opens the recording."""

    monitor_ended = Signal(str)
    recording_written = Signal(str)
    open_stage = Signal(int)

    def __init__(self, session: Session, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("monitorPage")
        self.session = session
        self.document = session.document
        self.source_factory: SourceFactory = make_source
        self.runner = TaskRunner("monitor", self)
        self.live: LiveMonitor | None = None
        self.inputs: MonitorInputs | None = None
        self.history: MonitorHistory | None = None
        self.events: list[AlarmEvent] = []  # every alarm event of the session shown
        self._active_rows: dict[str, int] = {}  # alarm → the table row that raised it
        self._ended = False  # a session ran and ended (the navigator's "done")
        self.recording: Path | None = None  # the last session's complete recording
        self.plots = MonitorPlots()
        self.plots.set_drives(tuple(self.document.project.drive_names))
        self._timer = QTimer(self)
        self._timer.setInterval(REFRESH_MS)
        self._timer.timeout.connect(self._refresh)
        self._build()
        self._connect_runner()
        self.document.changed.connect(self._on_document_changed)
        self.document.loaded.connect(self._on_project_loaded)
        self._fill_scenarios()
        self._on_kind_changed()
        self._update_buttons()

    # -- building ------------------------------------------------------------------------
    def _build(self) -> None:
        left = QWidget()
        column = QVBoxLayout(left)
        column.setContentsMargins(4, 4, 4, 4)
        column.addWidget(self._connect_box())
        column.addStretch(1)
        area = QScrollArea()
        area.setObjectName("monitorConnectScroll")
        area.setWidgetResizable(True)
        area.setFrameShape(QScrollArea.Shape.NoFrame)
        area.setWidget(left)
        area.setMinimumWidth(330)

        self.status = QLabel(self.tr("Choose a source and press Start."))
        self.status.setObjectName("monitorStatus")
        self.status.setWordWrap(True)
        self.open_button = QPushButton(self.tr("Open the recording in stage 3"))
        self.open_button.setObjectName("monitorOpenRecording")
        self.open_button.setToolTip(self.tr("Evaluate the recording as a run: its checks, fatigue "
                                            "and tension surface"))
        self.open_button.clicked.connect(self.open_recording)
        self.open_button.hide()
        self.readouts = QLabel()
        self.readouts.setObjectName("monitorReadouts")
        self.readouts.setWordWrap(True)
        self._show_readouts()
        grid_holder = QWidget()
        grid = QGridLayout(grid_holder)
        grid.setContentsMargins(0, 0, 0, 0)
        grid.setSpacing(4)
        for i, widget in enumerate(self.plots.widgets):
            grid.addWidget(widget, i // 2, i % 2)
        results = QSplitter(Qt.Orientation.Vertical)
        results.addWidget(grid_holder)
        results.addWidget(self._alarm_box())
        results.setStretchFactor(0, 3)
        results.setStretchFactor(1, 1)
        results.setSizes([520, 170])
        right = QWidget()
        side = QVBoxLayout(right)
        side.setContentsMargins(4, 4, 4, 4)
        status_row = QHBoxLayout()
        status_row.addWidget(self.status, 1)
        status_row.addWidget(self.open_button)
        side.addLayout(status_row)
        side.addWidget(self.readouts)
        side.addWidget(results, 1)

        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(area)
        splitter.addWidget(right)
        splitter.setStretchFactor(1, 1)
        splitter.setSizes([360, 1040])
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(splitter)

    def _connect_box(self) -> QGroupBox:
        box = QGroupBox(self.tr("Connect"))
        form = QFormLayout(box)
        form.setRowWrapPolicy(QFormLayout.RowWrapPolicy.WrapLongRows)
        self.kind = QComboBox()
        self.kind.setObjectName("monitorSource")
        self.kind.addItem(self.tr("OPC UA server"), OPCUA)
        self.kind.addItem(self.tr("Replay a recording"), REPLAY)
        self.kind.setCurrentIndex(1)
        self.kind.currentIndexChanged.connect(lambda _i: self._on_kind_changed())
        form.addRow(self.tr("Source"), self.kind)

        self.endpoint = QLineEdit()
        self.endpoint.setObjectName("monitorEndpoint")
        self.endpoint.setPlaceholderText(self.tr("opc.tcp://host:4840 (empty: the mapping's)"))
        self.mapping = QLineEdit()
        self.mapping.setObjectName("monitorMapping")
        self.mapping.setPlaceholderText(self.tr("mapping of nodes to signals (.toml)"))
        self.opcua_widgets = QWidget()
        opcua = QFormLayout(self.opcua_widgets)
        opcua.setContentsMargins(0, 0, 0, 0)
        opcua.addRow(self.tr("Endpoint URL"), self.endpoint)
        mapping_row = file_row(self.mapping, self._pick_mapping, self.tr("Choose the file"))
        self.edit_mapping = QPushButton()
        self.edit_mapping.setObjectName("monitorEditMapping")
        self.edit_mapping.setToolTip(self.tr("The mapping editor: the server's settings, a browse of "
                                             "its nodes and the signals they carry"))
        self.edit_mapping.clicked.connect(lambda: self.edit_mapping_file())
        self.mapping.textChanged.connect(lambda _text: self._name_edit_mapping())
        self._name_edit_mapping()
        row_layout = mapping_row.layout()
        assert row_layout is not None
        row_layout.addWidget(self.edit_mapping)
        opcua.addRow(self.tr("Mapping file"), mapping_row)
        form.addRow(self.opcua_widgets)

        self.replay_file = QLineEdit()
        self.replay_file.setObjectName("monitorReplayFile")
        self.replay_file.setPlaceholderText(self.tr("measured CSV, .xlsx or result store (.h5)"))
        self.speed = QDoubleSpinBox()
        self.speed.setObjectName("monitorSpeed")
        self.speed.setRange(*SPEED)
        self.speed.setDecimals(1)
        self.speed.setValue(1.0)
        self.speed.setSuffix(" ×")
        self.speed.setSpecialValueText(self.tr("as fast as it computes"))
        self.speed.setToolTip(self.tr("Replay at this many times real time (0: as fast as the "
                                      "estimator takes the samples)"))
        self.replay_widgets = QWidget()
        replay = QFormLayout(self.replay_widgets)
        replay.setContentsMargins(0, 0, 0, 0)
        replay.addRow(self.tr("Recording"),
                      file_row(self.replay_file, self._pick_replay, self.tr("Choose the file")))
        replay.addRow(self.tr("Speed (× real time)"), self.speed)
        form.addRow(self.replay_widgets)

        self.scenario = QComboBox()
        self.scenario.setObjectName("monitorScenario")
        self.scenario.setToolTip(self.tr("The scenario the face runs as: its loading, tensioning "
                                         "and drive settings are the model's"))
        form.addRow(self.tr("Operating scenario"), self.scenario)
        self.elements = QLineEdit("50")
        self.elements.setObjectName("monitorElements")
        self.elements.setToolTip(self.tr("Control volumes n of the model (even, {low}–{high}); "
                                         "fewer compute faster").format(low=ELEMENTS[0], high=ELEMENTS[1]))
        form.addRow(self.tr("Control volumes n"), self.elements)
        self.members = QLineEdit(str(EstimatorSettings().members))
        self.members.setObjectName("monitorMembers")
        self.members.setToolTip(self.tr("Models run side by side, each with its own guess of friction "
                                        "and bulk ({low}–{high}); their spread is the band").format(
                                            low=MEMBERS[0], high=MEMBERS[1]))
        form.addRow(self.tr("Ensemble members"), self.members)
        self.correct = QCheckBox(self.tr("Correct the model from the measurements"))
        self.correct.setObjectName("monitorCorrect")
        self.correct.setChecked(True)
        self.correct.setToolTip(self.tr("On: the ensemble Kalman filter follows friction, bulk and a "
                                        "jam. Off: the open-loop model alone, one member"))
        self.correct.toggled.connect(lambda on: self.members.setEnabled(on))
        form.addRow(self.tr("Estimator"), self.correct)
        self.record = QCheckBox(self.tr("Record to a result store"))
        self.record.setObjectName("monitorRecord")
        self.record.setToolTip(self.tr("Measured and estimated signals, written as a run that "
                                       "stage 3 can evaluate"))
        self.record_path = QLineEdit()
        self.record_path.setObjectName("monitorRecordPath")
        self.record_path.setPlaceholderText(self.tr("empty: a new file beside the project (.h5)"))
        self.record_row = file_row(self.record_path, self._pick_record, self.tr("Choose the file"))
        self.record_row.setEnabled(False)
        self.record.toggled.connect(self.record_row.setEnabled)
        form.addRow(self.tr("Recording"), self.record)
        form.addRow(self.record_row)

        self.start_button = QPushButton(self.tr("Start"))
        self.start_button.setObjectName("monitorStart")
        self.start_button.clicked.connect(self.start)
        self.stop_button = QPushButton(self.tr("Stop"))
        self.stop_button.setObjectName("monitorStop")
        self.stop_button.setToolTip(self.tr("End the session; the recording is closed complete"))
        self.stop_button.clicked.connect(self.stop)
        buttons = QHBoxLayout()
        buttons.addWidget(self.start_button)
        buttons.addWidget(self.stop_button)
        form.addRow(buttons)
        self.message = QLabel()
        self.message.setObjectName("monitorMessage")
        self.message.setWordWrap(True)
        self.message.setStyleSheet(ERROR_STYLE)
        self.message.hide()
        form.addRow(self.message)
        return box

    def _alarm_box(self) -> QGroupBox:
        box = QGroupBox(self.tr("Alarms"))
        layout = QVBoxLayout(box)
        layout.setContentsMargins(4, 4, 4, 4)
        self.alarms = QTableWidget(0, len(ALARM_COLUMNS))
        self.alarms.setObjectName("monitorAlarms")
        self.alarms.setHorizontalHeaderLabels([self.tr(str(c)) for c in ALARM_COLUMNS])
        self.alarms.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        self.alarms.setSelectionBehavior(QTableWidget.SelectionBehavior.SelectRows)
        self.alarms.verticalHeader().setVisible(False)
        header = self.alarms.horizontalHeader()
        for col in range(len(ALARM_COLUMNS)):
            header.setSectionResizeMode(col, QHeaderView.ResizeMode.ResizeToContents)
        header.setSectionResizeMode(3, QHeaderView.ResizeMode.Stretch)
        self.alarms.setMinimumHeight(90)
        layout.addWidget(self.alarms)
        return box

    # -- state -------------------------------------------------------------------------------
    @property
    def running(self) -> bool:
        return self.runner.running

    def state(self) -> str:
        """The navigator's state: running, done once a session ended, else not started."""
        if self.running:
            return str(RUNNING)
        return str(DONE if self._ended else NOT_STARTED)

    def _connect_runner(self) -> None:
        self.runner.finished.connect(self._on_finished)
        self.runner.failed.connect(self._on_failed)
        self.runner.cancelled.connect(self._on_finished)

    def _update_buttons(self) -> None:
        running = self.running
        self.start_button.setEnabled(not running)
        self.stop_button.setEnabled(running)
        for widget in (self.kind, self.opcua_widgets, self.replay_widgets, self.scenario,
                       self.elements, self.correct, self.record):
            widget.setEnabled(not running)
        self.members.setEnabled(not running and self.correct.isChecked())
        self.record_row.setEnabled(not running and self.record.isChecked())

    def _on_kind_changed(self) -> None:
        opcua = self.kind.currentData() == OPCUA
        self.opcua_widgets.setVisible(opcua)
        self.replay_widgets.setVisible(not opcua)

    def _fill_scenarios(self) -> None:
        project = self.document.project
        names = [s.name for s in project.scenarios]
        if names == [self.scenario.itemText(i) for i in range(self.scenario.count())]:
            return
        current = self.scenario.currentText()
        self.scenario.clear()
        self.scenario.addItems(names)
        chosen = current if current in names else (
            operating_scenario(project).name if project.scenarios else None)
        if chosen is not None:
            self.scenario.setCurrentText(chosen)

    def _on_document_changed(self, path: Any) -> None:
        if path is None or path[:1] == ("scenarios",):
            self._fill_scenarios()
        if path is None and not self.running:
            self.plots.set_drives(tuple(self.document.project.drive_names))

    def _on_project_loaded(self) -> None:
        """Another project: the session of this one ends (its recording closed)."""
        self.stop()

    # -- file pickers ------------------------------------------------------------------------
    def _pick(self, edit: QLineEdit, caption: str, filters: str, save: bool = False) -> None:
        folder = str(self.document.path.parent) if self.document.path is not None else ""
        start = edit.text().strip() or folder
        ask = QFileDialog.getSaveFileName if save else QFileDialog.getOpenFileName
        path, _ = ask(self, caption, start, filters)
        if path:
            edit.setText(path)

    def _pick_mapping(self) -> None:
        self._pick(self.mapping, self.tr("OPC UA mapping file"), self.tr(str(MAPPING_FILTER)))

    def _name_edit_mapping(self) -> None:
        named = Path(self.mapping.text().strip()).expanduser()
        self.edit_mapping.setText(self.tr("Edit…") if self.mapping.text().strip() and named.is_file()
                                  else self.tr("New…"))

    def edit_mapping_file(self) -> MappingEditor:
        """Open the mapping editor on the field's file (a new mapping when it names none); the
        file it saves becomes the field's, which Start then uses."""
        text = self.mapping.text().strip()
        editor = MappingEditor(Path(text).expanduser() if text else None,
                               tuple(self.document.project.drive_names), self)

        def edited(_result: int) -> None:
            if editor.saved is not None:
                self.mapping.setText(str(editor.saved))
            editor.deleteLater()

        editor.finished.connect(edited)
        editor.open()
        return editor

    def _pick_replay(self) -> None:
        self._pick(self.replay_file, self.tr("Recording to replay"), self.tr(str(REPLAY_FILTER)))

    def _pick_record(self) -> None:
        self._pick(self.record_path, self.tr("Record to"), self.tr(str(RECORD_FILTER)), save=True)

    # -- inputs --------------------------------------------------------------------------------
    def _integer(self, edit: QLineEdit, label: str, limits: tuple[int, int], even: bool = False) -> int:
        text = edit.text().strip()
        low, high = limits
        allowed = (self.tr("an even whole number from {low} to {high}") if even
                   else self.tr("a whole number from {low} to {high}")).format(low=low, high=high)
        try:
            value = int(text)
        except ValueError:
            raise InputError(self.tr("{field} = {value}: not a whole number; allowed: {allowed}").format(
                field=label, value=repr(text), allowed=allowed), edit) from None
        if not low <= value <= high or (even and value % 2):
            raise InputError(self.tr("{field} = {value}: out of range; allowed: {allowed}").format(
                field=label, value=value, allowed=allowed), edit)
        return value

    def _existing_file(self, edit: QLineEdit, label: str) -> Path:
        text = edit.text().strip()
        if not text:
            raise InputError(self.tr("{field}: choose a file").format(field=label), edit)
        path = Path(text).expanduser()
        if not path.is_file():
            raise InputError(self.tr("{field} = {value}: no such file").format(field=label, value=text), edit)
        return path

    def read_inputs(self) -> MonitorInputs:
        """The Connect panel's values, checked; raises :class:`InputError` naming the field,
        the value and what is allowed."""
        if self.kind.currentData() == OPCUA:
            endpoint = self.endpoint.text().strip()
            if endpoint and (not endpoint.startswith("opc.tcp://") or len(endpoint) <= len("opc.tcp://")
                             or any(c.isspace() for c in endpoint)):
                raise InputError(self.tr("Endpoint URL = {value}: allowed: opc.tcp://host:port, or empty "
                                         "for the mapping's").format(value=repr(endpoint)), self.endpoint)
            choice = SourceChoice(OPCUA, mapping=self._existing_file(self.mapping, self.tr("Mapping file")),
                                  endpoint=endpoint)
        else:
            choice = SourceChoice(REPLAY, file=self._existing_file(self.replay_file, self.tr("Recording")),
                                  speed=self.speed.value())
        scenario = self.scenario.currentText()
        if not scenario:
            raise InputError(self.tr("Operating scenario: the project has none"), self.scenario)
        elements = self._integer(self.elements, self.tr("Control volumes n"), ELEMENTS, even=True)
        correct = self.correct.isChecked()
        members = self._integer(self.members, self.tr("Ensemble members"), MEMBERS) if correct else 1
        record = None
        if self.record.isChecked():
            text = self.record_path.text().strip()
            record = (Path(text).expanduser() if text
                      else default_recording(self.document.path, datetime.now()))
            if record.suffix.lower() != ".h5":
                raise InputError(self.tr("Recording file = {value}: allowed: a file name ending in "
                                         ".h5").format(value=str(record)), self.record_path)
            if text and not record.parent.is_dir():
                raise InputError(self.tr("Recording file = {value}: its folder does not exist").format(
                    value=str(record)), self.record_path)
        return MonitorInputs(choice, scenario, elements, members, correct, record)

    def _show_problem(self, message: str, field: QWidget | None) -> None:
        for widget in (self.endpoint, self.mapping, self.replay_file, self.elements, self.members,
                       self.record_path):
            widget.setStyleSheet(INVALID_STYLE if widget is field else "")
        self.message.setText(message)
        self.message.setVisible(bool(message))

    # -- running -------------------------------------------------------------------------------
    def start(self) -> bool:
        """Start a session with the Connect panel's values; False (the reason shown) if not."""
        if self.running:
            return False
        try:
            inputs = self.read_inputs()
        except InputError as exc:
            self._show_problem(str(exc), exc.field)
            return False
        self._show_problem("", None)
        if inputs.record is not None:
            try:
                inputs.record.parent.mkdir(parents=True, exist_ok=True)
            except OSError as exc:
                self._show_problem(self.tr("Recording file = {value}: {problem}").format(
                    value=str(inputs.record), problem=exc.strerror or exc), self.record_path)
                return False
        project = self.document.project
        live = LiveMonitor()
        factory = self.source_factory

        def make() -> MonitorSession:
            source: Source = factory(inputs.choice, project)
            settings = EstimatorSettings(members=inputs.members, correct=inputs.correct)
            return MonitorSession(project, source, scenario=inputs.scenario, elements=inputs.elements,
                                  settings=settings, record=inputs.record, origin=inputs.choice.describe())

        self.live, self.inputs = live, inputs
        self.history = MonitorHistory(places(inputs.elements))
        self.events, self._active_rows = [], {}
        self.recording = None
        self.open_button.hide()
        self.alarms.setRowCount(0)
        self.plots.set_drives(tuple(project.drive_names))
        self.plots.clear()
        self._show_readouts()
        self.status.setStyleSheet("")
        self.status.setText(self.tr("Starting: reading the source and building {members} models of "
                                    "{n} volumes…").format(members=inputs.members, n=inputs.elements))
        self.runner.start(monitor_task, live, make)
        self._timer.start()
        self._update_buttons()
        self.session.states_changed.emit()
        return True

    def stop(self) -> None:
        """End the session after the sample in hand (the recording is closed complete)."""
        if self.live is not None and self.running:
            self.live.stop()
            self.status.setText(self.tr("Stopping…"))

    def shutdown(self, timeout_ms: int = 10_000) -> None:
        """Stop the session and wait for its thread (at window close): the recording is complete."""
        self._timer.stop()
        if self.live is not None:
            self.live.stop()
        self.runner.shutdown(timeout_ms)

    # -- what the session sends -----------------------------------------------------------------
    def _refresh(self) -> None:
        """Drain what the session computed since the last tick: plots, readouts, alarms, status."""
        live, history = self.live, self.history
        if live is None or history is None:
            return
        updates = []
        while live.updates:
            updates.append(live.updates.popleft())
        events = []
        while live.events:
            events.append(live.events.popleft())
        if updates:
            history.add(updates)
            self.plots.show(history, self.document.project.conveyor.chain_loop_length_m)
            self._show_readouts()
        if events:
            self._add_events(events)
        if self.running:
            self._show_running()

    def _show_readouts(self) -> None:
        history = self.history
        if history is None or not history.factors:
            self.readouts.setText(self.tr("Friction factor —  ·  bulk on the chain —  ·  jam: none"))
            return
        f, sd = history.factors, history.factor_sd
        if not history.jam:
            jam = self.tr("none")
        elif history.jam_place_m is None:
            jam = self.tr("detected, finding its place…")
        else:
            jam = self.tr("at {place} m along the loop from the head, since {since} s").format(
                place=f"{history.jam_place_m:.0f}",
                since=f"{history.jam_since_s:.2f}" if history.jam_since_s is not None else "?")
        text = self.tr("Friction factor <b>{friction}</b> ± {friction_sd}  ·  bulk on the chain "
                       "<b>{bulk} t</b> ± {bulk_sd} %  ·  jam: {jam}").format(
            friction=f"{f.get('friction', math.nan):.3f}",
            friction_sd=f"{f.get('friction', math.nan) * sd.get('friction', math.nan):.3f}",
            bulk=f"{f.get('bulk_t', math.nan):.2f}", bulk_sd=f"{100 * sd.get('bulk_t', math.nan):.1f}",
            jam=f"<b style='color:#c62828'>{jam}</b>" if history.jam else jam)
        self.readouts.setText(text)

    def _source_text(self) -> str:
        """Connected / reconnecting / replaying, for the status line."""
        inputs, live = self.inputs, self.live
        if inputs is None:
            return ""
        if inputs.choice.kind == REPLAY:
            assert inputs.choice.file is not None
            speed = (self.tr("as fast as it computes") if inputs.choice.speed == 0
                     else f"×{inputs.choice.speed:g}")
            return self.tr("Replaying {file} ({speed})").format(file=inputs.choice.file.name, speed=speed)
        status = getattr(live.session.source, "status", None) if live and live.session else None
        state = getattr(status, "state", "")
        words = {"connecting": self.tr("Connecting to {endpoint}"),
                 "connected": self.tr("Connected to {endpoint}"),
                 "reconnecting": self.tr("Reconnecting to {endpoint}"),
                 "closed": self.tr("Disconnected from {endpoint}")}
        text = words.get(state, words["connecting"]).format(
            endpoint=inputs.choice.endpoint or self.tr("the mapping's server"))
        error = getattr(status, "last_error", "")
        return f"{text} ({error})" if error and state == "reconnecting" else text

    def _stats_text(self, stats: SessionStats, wall_s: float) -> str:
        recent = stats.latencies_s[-20:]
        latency = f"{1000 * sum(recent) / len(recent):.1f}" if recent else "—"
        cpu = f"{100 * stats.cpu_s / wall_s:.0f}" if wall_s > 0 else "—"
        return self.tr("{frames} frames · {gaps} gaps · latency {latency} ms · CPU {cpu} % of a core").format(
            frames=stats.frames, gaps=stats.gaps, latency=latency, cpu=cpu)

    def _show_running(self) -> None:
        live = self.live
        if live is None or live.session is None:
            return
        if live.stop_requested.is_set():
            return  # "Stopping…" stays
        wall = time.monotonic() - live.started_wall
        self.status.setText(f"{self._source_text()} · {self._stats_text(live.session.stats, wall)}")

    def _alarm_message(self, event: AlarmEvent) -> str:
        """The event's message in the interface language (the core's English one as the tip)."""
        name = self.tr(str(ALARM_NAMES.get(event.alarm, event.alarm)))
        if event.state == "cleared":
            return self.tr("{alarm} cleared").format(alarm=name)
        value, threshold = event.value, event.threshold
        if event.alarm == "jam":
            return (self.tr("Jam {place} m along the loop from the head").format(place=f"{value:.0f}")
                    if value is not None else self.tr("Jam: the drives stall against the model; "
                                                      "its place is being found"))
        if event.alarm == "slack" and value is not None and threshold is not None:
            return self.tr("Slack chain at the tail sprocket: {value} kN (minimum {limit} kN)").format(
                value=f"{value:.0f}", limit=f"{threshold:g}")
        if event.alarm == "overload" and value is not None and threshold is not None:
            return self.tr("Tension {value} kN above the allowed {limit} kN").format(
                value=f"{value:.0f}", limit=f"{threshold:.0f}")
        if event.alarm == "load_share" and value is not None and threshold is not None:
            return self.tr("Head share of the power {value} % against {expected} %").format(
                value=f"{value:.0f}", expected=f"{threshold:.0f}")
        if event.alarm == "signal_loss" and event.unit == "s":
            return self.tr("No data for {seconds} s: {reason}").format(
                seconds=f"{value:.2f}" if value is not None else "?",
                reason=event.message.removeprefix("no data: "))
        if event.alarm == "signal_loss":
            return self.tr("No valid value of {signals}").format(
                signals=event.message.removeprefix("no valid value of "))
        return event.message

    def _add_events(self, events: list[AlarmEvent]) -> None:
        """Rows for the new events; a raised alarm's row is highlighted until it clears."""
        table = self.alarms
        for event in events:
            self.events.append(event)
            row = table.rowCount()
            table.insertRow(row)
            value = "" if event.value is None else f"{event.value:.4g} {event.unit}".rstrip()
            cells = (f"{event.time_s:.2f}", self.tr(str(ALARM_NAMES.get(event.alarm, event.alarm))),
                     self.tr(str(STATES.get(event.state, event.state))), self._alarm_message(event), value)
            for col, text in enumerate(cells):
                item = QTableWidgetItem(text)
                item.setToolTip(event.message)
                if col in (0, 4):
                    item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
                table.setItem(row, col, item)
            if event.state == "raised":
                self._active_rows[event.alarm] = row
                self._highlight(row, True)
            elif event.alarm in self._active_rows:
                self._highlight(self._active_rows.pop(event.alarm), False)
        table.scrollToBottom()

    def _highlight(self, row: int, active: bool) -> None:
        for col in range(self.alarms.columnCount()):
            item = self.alarms.item(row, col)
            if item is not None:
                item.setBackground(ACTIVE_COLOUR if active else QColor(0, 0, 0, 0))
                font = item.font()
                font.setBold(active)
                item.setFont(font)

    @property
    def active_alarms(self) -> list[str]:
        """The alarms raised and not cleared, as the table shows them."""
        return list(self._active_rows)

    # -- the end -------------------------------------------------------------------------------
    def _on_finished(self, stats: SessionStats | None) -> None:
        self._refresh()
        self._timer.stop()
        live = self.live
        session = live.session if live is not None else None
        if session is None:
            self._end(self.tr("Stopped before the session started."), error=False)
            return
        wall = time.monotonic() - live.started_wall if live is not None else 0.0
        how = {"stopped": self.tr("Stopped"), "finished": self.tr("Finished: the source ended")}
        text = how.get(session.status, session.status)
        if live is not None and live.cancelled_source:
            text = self.tr("Stopped (the source did not answer and was cancelled)")
        text += " · " + self._stats_text(stats or session.stats, wall)
        self._end(text + self._recording_text(session), error=False)

    def _on_failed(self, message: str) -> None:
        self._refresh()
        self._timer.stop()
        live = self.live
        session = live.session if live is not None else None
        recording = self._recording_text(session) if session is not None else ""
        # A bug's traceback (tasks.py reports one for an unexpected error) would push the plots
        # off the page: its last line in the status, the whole of it in the tip.
        lines = [line for line in message.strip().splitlines() if line.strip()] or [""]
        short = lines[-1] if lines[0].startswith("Traceback") else lines[0]
        self._end(self.tr("The monitor stopped: {message}").format(message=short) + recording, error=True)
        self.status.setToolTip(message)

    def _recording_text(self, session: MonitorSession) -> str:
        recorder = session.recorder
        if recorder is None or not recorder.path.is_file():
            return ""
        self.recording = recorder.path
        self.open_button.show()
        self.recording_written.emit(str(recorder.path))
        return self.tr(". Recorded {samples} samples to {file}").format(
            samples=recorder.samples, file=str(recorder.path))

    def _end(self, text: str, error: bool) -> None:
        self._ended = True
        self.status.setText(text)
        self.status.setToolTip("")
        self.status.setStyleSheet(ERROR_STYLE if error else "")
        self._update_buttons()
        self.session.states_changed.emit()
        self.monitor_ended.emit(text)

    def open_recording(self) -> None:
        """The last session's recording as a run in stage 3 (checked and evaluated off the GUI
        thread by the session, like File ▸ Open Recording)."""
        if self.recording is None:
            return
        self.session.open_stored(self.recording)
        self.open_stage.emit(2)

    # -- a language switch ------------------------------------------------------------------------
    def kept(self) -> MonitorKept:
        """What the rebuilt page takes over (this page lets go of a session under way)."""
        fields = {"kind": self.kind.currentIndex(), "endpoint": self.endpoint.text(),
                  "mapping": self.mapping.text(), "replay": self.replay_file.text(),
                  "speed": self.speed.value(), "scenario": self.scenario.currentText(),
                  "elements": self.elements.text(), "members": self.members.text(),
                  "correct": self.correct.isChecked(), "record": self.record.isChecked(),
                  "record_path": self.record_path.text()}
        runner = None
        self._timer.stop()
        if self.runner.running:
            for signal in (self.runner.finished, self.runner.failed, self.runner.cancelled):
                signal.disconnect()
            runner, self.runner = self.runner, TaskRunner("monitor", self)
        return MonitorKept(fields, runner, self.live, self.inputs, self.history, self.events, self._ended,
                           self.recording)

    def restore(self, kept: MonitorKept) -> None:
        f = kept.fields
        self.kind.setCurrentIndex(f["kind"])
        self.endpoint.setText(f["endpoint"])
        self.mapping.setText(f["mapping"])
        self.replay_file.setText(f["replay"])
        self.speed.setValue(f["speed"])
        if f["scenario"]:
            self.scenario.setCurrentText(f["scenario"])
        self.elements.setText(f["elements"])
        self.members.setText(f["members"])
        self.correct.setChecked(f["correct"])
        self.record.setChecked(f["record"])
        self.record_path.setText(f["record_path"])
        self.live, self.inputs, self.history, self._ended = kept.live, kept.inputs, kept.history, kept.ended
        self.recording = kept.recording
        self.open_button.setVisible(self.recording is not None and kept.runner is None)
        self._add_events(kept.events)
        if kept.runner is not None:
            self.runner.deleteLater()
            self.runner = kept.runner
            kept.runner.setParent(self)
            self._connect_runner()
            self._timer.start()
        if self.history is not None and self.history.windows:
            self.plots.show(self.history, self.document.project.conveyor.chain_loop_length_m)
        self._show_readouts()
        self._update_buttons()
