"""Stage 2, dynamic simulation: component parameters, scenarios, Run/Cancel and live plots."""

from __future__ import annotations

import gc
import math
from datetime import datetime
from typing import TYPE_CHECKING

from PySide6.QtCore import QT_TRANSLATE_NOOP, Qt, Signal
from PySide6.QtWidgets import (
    QDoubleSpinBox,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QInputDialog,
    QLabel,
    QLineEdit,
    QListWidget,
    QMessageBox,
    QProgressBar,
    QPushButton,
    QScrollArea,
    QSplitter,
    QTabWidget,
    QVBoxLayout,
    QWidget,
)

from afc_studio.engine.result import SimulationResult
from afc_studio.project import model
from afc_studio.project.positions import RunName, position_of, volume_at
from afc_studio.qt.document import FieldPath, ProjectDocument
from afc_studio.qt.dq_panel import DqCircuitPanel
from afc_studio.qt.forms import INVALID_STYLE, ListTable, ModelForm, OptionalForm
from afc_studio.qt.loop_diagram import LoopDiagram
from afc_studio.qt.measured import overlay_run_plots
from afc_studio.qt.plots import RunPlots, drive_text, typical_volumes
from afc_studio.qt.scenario_editor import ScenarioEditor
from afc_studio.qt.session import Session
from afc_studio.qt.worker import DEFAULT_PLAYBACK_S

if TYPE_CHECKING:
    from afc_studio.evaluate.run import EvaluatedRun

# The loop's runs as the legends name them ("upper 140 m").
RUN_WORDS = (QT_TRANSLATE_NOOP("Stage2Page", "upper"), QT_TRANSLATE_NOOP("Stage2Page", "return"))
# Titles of a drive's forms and its tab, for its label ("Head", "Head 2", "Tail").
DRIVE_TITLES = (
    QT_TRANSLATE_NOOP("Stage2Page", "{drive} motor"),
    QT_TRANSLATE_NOOP("Stage2Page", "{drive} fluid coupler"),
    QT_TRANSLATE_NOOP("Stage2Page", "{drive} gearbox"),
    QT_TRANSLATE_NOOP("Stage2Page", "{drive} sprocket"),
    QT_TRANSLATE_NOOP("Stage2Page", "{drive} drive"),
)
# From this many drives on, their tabs ("Head 1 drive" …) would not fit beside the scenario's
# and the chain's: one "Drives" tab holds a tab per drive, labelled with the drive alone.
MANY_DRIVES = 4


def run_label(scenario: str, when: datetime) -> str:
    """``jam-with-couplers, 14:05`` — a run's scenario and the time it started."""
    return f"{scenario}, {when:%H:%M}"


def _place_volume(token: str, elements: int, centre_m: float) -> int:
    """The 1-based volume nearest to ``140`` (upper run, m from the head) or ``r140``
    (return run); ValueError names a token that is neither or off the face."""
    token = token.strip().lower()
    run: RunName = "return" if token.startswith("r") else "upper"
    number = token.removeprefix("r").removesuffix("m").strip()
    try:
        x = float(number)
    except ValueError:
        raise ValueError(f"{token!r} is not a distance") from None
    return volume_at(run, x, elements, centre_m) + 1


def scroll(widget: QWidget) -> QScrollArea:
    area = QScrollArea()
    area.setWidgetResizable(True)
    area.setFrameShape(QScrollArea.Shape.NoFrame)
    area.setWidget(widget)
    return area


def column(*widgets: QWidget) -> QWidget:
    holder = QWidget()
    layout = QVBoxLayout(holder)
    layout.setContentsMargins(4, 4, 4, 4)
    for widget in widgets:
        layout.addWidget(widget)
    layout.addStretch(1)
    return holder


class ScenarioList(QGroupBox):
    """The project's named scenarios: select, add, duplicate, rename, delete."""

    selected = Signal(int)

    def __init__(self, document: ProjectDocument, parent: QWidget | None = None) -> None:
        super().__init__(self.tr("Scenarios"), parent)
        self.document = document
        self.list = QListWidget()
        self.list.setObjectName("scenarioList")
        self.list.setMaximumHeight(120)
        self.list.currentRowChanged.connect(self._on_row)
        buttons = QHBoxLayout()
        self.buttons = {}
        for name, slot in (
            (QT_TRANSLATE_NOOP("ScenarioList", "Add"), self.add),
            (QT_TRANSLATE_NOOP("ScenarioList", "Duplicate"), self.duplicate),
            (QT_TRANSLATE_NOOP("ScenarioList", "Rename"), self.rename),
            (QT_TRANSLATE_NOOP("ScenarioList", "Delete"), self.delete),
        ):
            button = QPushButton(self.tr(name))
            button.clicked.connect(slot)
            buttons.addWidget(button)
            self.buttons[name] = button
        layout = QVBoxLayout(self)
        layout.addWidget(self.list)
        layout.addLayout(buttons)
        document.changed.connect(
            lambda path: self.refresh() if path is None or path[:1] == ("scenarios",) else None
        )
        self.refresh()

    @property
    def current(self) -> int:
        return max(0, self.list.currentRow())

    @property
    def current_name(self) -> str | None:
        scenarios = self.document.project.scenarios
        return scenarios[self.current].name if scenarios else None

    def refresh(self) -> None:
        names = [s.name for s in self.document.project.scenarios]
        if names != [self.list.item(i).text() for i in range(self.list.count())]:
            row = min(self.list.currentRow(), len(names) - 1)
            self.list.blockSignals(True)
            self.list.clear()
            self.list.addItems(names)
            self.list.setCurrentRow(max(row, 0))
            self.list.blockSignals(False)
            self.selected.emit(self.current)
        self.buttons["Delete"].setEnabled(len(names) > 1)

    def select(self, name: str) -> None:
        for i in range(self.list.count()):
            if self.list.item(i).text() == name:
                self.list.setCurrentRow(i)

    def _on_row(self, row: int) -> None:
        if row >= 0:
            self.selected.emit(row)

    def _unique(self, base: str) -> str:
        names = {s.name for s in self.document.project.scenarios}
        candidate, k = base, 2
        while candidate in names:
            candidate, k = f"{base} ({k})", k + 1
        return candidate

    def _replace_scenarios(self, scenarios: list[model.Scenario], text: str, select: str) -> None:
        project = self.document.project.model_copy(update={"scenarios": scenarios})
        self.document.replace(model.Project.model_validate(project.model_dump()), text)
        self.select(select)

    def add(self) -> None:
        name = self._unique("new scenario")
        # The default start: the head drives at once, the tail drives half a second later.
        delays = tuple(0.5 if d.end == "tail" else 0.0 for d in self.document.project.drives)
        scenario = model.Scenario(name=name, description=self.tr("Direct start at full load"),
                                  start_delay_s=delays)
        self._replace_scenarios(
            [*self.document.project.scenarios, scenario],
            self.tr("Add scenario {name}").format(name=name),
            name,
        )

    def duplicate(self) -> None:
        source = self.document.project.scenarios[self.current]
        name = self._unique(f"{source.name} copy")
        copy = source.model_copy(update={"name": name})
        scenarios = list(self.document.project.scenarios)
        scenarios.insert(self.current + 1, copy)
        self._replace_scenarios(
            scenarios, self.tr("Duplicate scenario {name}").format(name=source.name), name
        )

    def rename(self) -> None:
        source = self.document.project.scenarios[self.current]
        name, ok = QInputDialog.getText(
            self, self.tr("Rename scenario"), self.tr("New name (unique, 1–80 characters):"), text=source.name
        )
        name = name.strip()
        if not ok or name == source.name:
            return
        message = self.document.set_value(("scenarios", self.current, "name"), name, self.tr("scenario name"))
        if message:
            QMessageBox.warning(self, self.tr("Rename scenario"), message)
        else:
            self.select(name)

    def delete(self) -> None:
        scenarios = list(self.document.project.scenarios)
        if len(scenarios) < 2:
            return
        removed = scenarios.pop(self.current)
        self._replace_scenarios(
            scenarios,
            self.tr("Delete scenario {name}").format(name=removed.name),
            scenarios[min(self.current, len(scenarios) - 1)].name,
        )


class Stage2Page(QWidget):
    """Parameters on the left, the run bar and live plots on the right: a view of the session's
    document and of its run controller."""

    run_started = Signal(str)
    run_ended = Signal(object)  # EvaluatedRun | None, when a run finishes, fails or is cancelled

    def __init__(self, session: Session, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.session = session
        self.document = document = session.document
        self.controller = controller = session.controller
        self._scenario_running: str | None = None

        self.scenarios = ScenarioList(document)
        self.scenario_editor = ScenarioEditor(document)
        self.scenarios.selected.connect(self.scenario_editor.show_scenario)
        self.scenarios.selected.connect(lambda _row: self._update_run_button())

        self.tabs = self._parameter_tabs()
        bar = self._run_bar()

        self.plots = RunPlots()
        self.plots.set_drives(document.project.drive_names)
        self.measured_overlays = overlay_run_plots(session.measured, self.plots)
        grid = QGridLayout()
        grid.setSpacing(4)
        self.plot_grid = grid
        right = QWidget()
        right_layout = QVBoxLayout(right)
        right_layout.addLayout(bar)
        self.loop = LoopDiagram()
        right_layout.addWidget(self.loop)
        right_layout.addLayout(grid, 1)

        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(self.tabs)
        splitter.addWidget(right)
        splitter.setStretchFactor(0, 0)
        splitter.setStretchFactor(1, 1)
        splitter.setSizes([470, 1100])
        layout = QVBoxLayout(self)
        layout.setContentsMargins(0, 0, 0, 0)
        layout.addWidget(splitter)

        controller.chunk.connect(self._on_chunk)
        controller.progress.connect(self._on_progress)
        controller.finished.connect(self._on_finished)
        controller.failed.connect(self._on_failed)
        controller.cancelled.connect(self._on_cancelled)
        document.validity_changed.connect(lambda _valid: self._update_run_button())
        document.changed.connect(lambda _path: self._update_run_button())
        document.changed.connect(lambda _path: self._arrange_plots())
        self.scenarios.selected.connect(lambda _row: self._arrange_plots())
        document.changed.connect(self._on_layout)
        document.changed.connect(lambda _path: self._update_loop())
        self.scenarios.selected.connect(lambda _row: self._update_loop())
        self.scenarios.selected.connect(lambda _row: self._show_last_run())
        self._set_plot_volumes(typical_volumes(document.project.discretisation.elements))
        self.scenario_editor.show_scenario(0)
        self._update_loop()
        self._update_run_button()
        self._arrange_plots()
        session.runs_changed.connect(lambda _name: self._on_project_replaced(False))
        document.file_changed.connect(lambda *_args: self._on_project_replaced(True))
        if session.last_run is not None:  # a project opened with its runs: its last run's scenario
            self.scenarios.select(session.last_run.scenario)
        self._show_last_run()

    def _on_layout(self, path: FieldPath | None) -> None:
        """A new layout (a whole-document change): a tab per drive; the plots' curves follow
        unless they show a run of another layout."""
        if path is not None:
            return
        self._drive_tabs()
        if self.last_result is None and not self.controller.running:
            self.plots.set_drives(self.document.project.drive_names)
            for overlay in self.measured_overlays:  # a measured drive's curve on its drive's plot
                overlay.refresh()

    @property
    def shown_run(self) -> EvaluatedRun | None:
        """The run the plots show: the session's latest run of the selected scenario (None
        when it has none), so a measured overlay lands on the run of the scenario chosen."""
        name = self.scenarios.current_name
        return self.session.runs.get(name) if name else None

    def _show_last_run(self) -> None:
        """The plots of the selected scenario's latest run (one reopened with its time series
        too); empty plots when the scenario has no run yet."""
        if self.controller.running:
            return
        run = self.shown_run
        if run is not None:
            self.plots.show(run.result)
            self.plots.set_run(self._label_of(run.scenario))
        elif self.plots.run_label:
            self.plots.clear()
            self.plots.set_run("")

    def _label_of(self, scenario: str) -> str:
        record = self.session.records.get(scenario)
        started = record.started if record is not None else ""
        when = started.replace("T", " ")[:16] if started else ""
        stale = self.tr(" (out of date: the design or scenario changed)") if self.session.is_stale(
            scenario) else ""
        return f"{scenario}, {when}{stale}" if when else f"{scenario}{stale}"

    def _on_project_replaced(self, opened: bool) -> None:
        """Another project (File ▸ New or Open) leaves no trace of the last one's run: status,
        progress, plots and their legends start afresh, or show the run reopened with it."""
        if self.controller.running:
            return
        if self.session.last_run is not None:
            if opened:  # the scenario of the run reopened last is the one shown
                self.scenarios.select(self.session.last_run.scenario)
                self._show_last_run()
            return
        self.status.setText(self.tr("Choose a scenario and press Run."))
        self.status.setStyleSheet("")
        self.progress.setValue(0)
        self.progress.setFormat("")
        self.volumes_edit.clear()
        self.volumes_message.hide()
        self._set_plot_volumes(typical_volumes(self.document.project.discretisation.elements))
        self.plots.clear()
        self.plots.set_run("")
        self._update_loop()

    @property
    def last_result(self) -> SimulationResult | None:
        """The result the plots show: the selected scenario's latest run (the session's, so it
        outlives the page)."""
        run = self.shown_run
        return None if run is None else run.result

    def _parameter_tabs(self) -> QTabWidget:
        """The inputs of a run: the scenario, each drive, the chain and friction."""
        tabs = QTabWidget()
        tabs.setObjectName("parameterTabs")
        tabs.addTab(scroll(column(self.scenarios, self.scenario_editor)), self.tr("Scenario"))
        self._tab_drives: tuple[str, ...] = ()
        tabs.addTab(self._chain_and_friction(), self.tr("Chain and friction"))
        self.tabs = tabs
        self._drive_tabs()
        return tabs

    def _drive_tabs(self) -> None:
        """A tab per drive of the project, after the scenario's; rebuilt when the layout
        changes (the forms of the drives removed let go of the document first)."""
        names = self.document.project.drive_names
        if names == self._tab_drives:
            return
        for _ in range(self.tabs.count() - 2):  # the drives' tabs, or the one holding them
            page = self.tabs.widget(1)
            self.tabs.removeTab(1)
            self._release(page)
        if len(names) < MANY_DRIVES:
            for d, name in enumerate(names):
                self.tabs.insertTab(1 + d, self._drive_tab(d, name),
                                    self.tr(DRIVE_TITLES[-1]).format(drive=drive_text(name)))
        else:
            drives = QTabWidget()
            drives.setObjectName("driveTabs")
            drives.setDocumentMode(True)
            drives.setUsesScrollButtons(False)  # short labels: every drive in sight
            for d, name in enumerate(names):
                drives.addTab(self._drive_tab(d, name), drive_text(name))
            self.tabs.insertTab(1, drives, self.tr("Drives"))
        self._tab_drives = names

    def _release(self, page: QWidget) -> None:
        """Disconnect a removed tab's forms from the document and forget their invalid
        inputs (a drive that is gone cannot block a run), then delete the tab."""
        for kind in (ModelForm, OptionalForm, ListTable, DqCircuitPanel):
            for form in page.findChildren(kind):
                self.document.changed.disconnect(form._on_changed)
        for key in [k for k in self.document.invalid_inputs if k.startswith("drives[")]:
            self.document.report_invalid(key, None)
        page.deleteLater()

    def _drive_tab(self, d: int, name: str) -> QWidget:
        """The motor, its dq circuit, drive type, coupler, gearbox and sprocket of drive ``d``."""
        base: FieldPath = ("drives", d)
        label = drive_text(name)
        motor, coupler, gearbox, sprocket = (self.tr(t).format(drive=label) for t in DRIVE_TITLES[:4])
        return scroll(
            column(
                ModelForm(
                    motor,
                    self.document,
                    (*base, "motor"),
                    model.Motor,
                    labels={"model": self.tr("Motor model (dq: two-axis electrical circuit)")},
                    exclude=("dq",),  # the circuit has its own panel: estimate or override
                ),
                DqCircuitPanel(self.document, d, label),
                # Converter or CST settings: empty takes the defaults.
                ModelForm(self.tr("Drive type"), self.document, base, model.Drive,
                          fields=("drive_type", "vfd", "cst")),
                ModelForm(coupler, self.document, (*base, "coupler"), model.Coupler),
                ModelForm(gearbox, self.document, (*base, "gearbox"), model.Gearbox),
                ModelForm(sprocket, self.document, (*base, "sprocket"), model.Sprocket),
            )
        )

    def _chain_and_friction(self) -> QScrollArea:
        document = self.document
        return scroll(
            column(
                ModelForm(
                    self.tr("Discretisation"),
                    document,
                    ("discretisation",),
                    model.Discretisation,
                    labels={
                        "elements": QT_TRANSLATE_NOOP(
                            "fields", "Control volumes n in the chain loop (even, 8–2000)"
                        )
                    },
                ),
                ModelForm(self.tr("Chain"), document, ("chain",), model.Chain),
                OptionalForm(self.tr("Hydraulic tail tensioner (none: a fixed tail)"), document,
                             ("tensioner",), model.Tensioner),
                ModelForm(
                    self.tr("Friction on the loaded run"),
                    document,
                    ("friction", "loaded"),
                    model.FrictionRun,
                ),
                ModelForm(
                    self.tr("Friction on the return run"),
                    document,
                    ("friction", "unloaded"),
                    model.FrictionRun,
                ),
                ModelForm(
                    self.tr("Friction model"),
                    document,
                    ("friction",),
                    model.Friction,
                    ("viscous_Ns_m_per_t", "stick_band_m_s"),
                ),
            )
        )

    def _run_bar(self) -> QGridLayout:
        """Run and Cancel, progress, status, playback time and the volumes plotted."""
        self.run_button = QPushButton(self.tr("Run"))
        self.run_button.setObjectName("runButton")
        self.run_button.setToolTip(self.tr("Simulate the selected scenario (F5)"))
        self.run_button.setShortcut("F5")
        self.cancel_button = QPushButton(self.tr("Cancel"))
        self.cancel_button.setObjectName("cancelButton")
        self.cancel_button.setToolTip(self.tr("Stop the run; what was computed is kept (Esc)"))
        self.cancel_button.setShortcut("Esc")
        self.cancel_button.setEnabled(False)
        self.run_button.clicked.connect(self.run)
        self.cancel_button.clicked.connect(self.cancel)
        self.progress = QProgressBar()
        self.progress.setRange(0, 1000)
        self.progress.setTextVisible(True)
        self.progress.setFormat("")
        self.status = QLabel(self.tr("Choose a scenario and press Run."))
        self.status.setObjectName("runStatus")
        self.status.setWordWrap(True)
        self.playback = QDoubleSpinBox()
        self.playback.setRange(0.0, 60.0)
        self.playback.setDecimals(1)
        self.playback.setSingleStep(0.5)
        self.playback.setSuffix(" s")
        self.playback.setValue(DEFAULT_PLAYBACK_S)
        self.playback.setToolTip(
            self.tr(
                "Show a fast run over at least this much time, so its curves can be "
                "followed; 0 = as fast as it computes"
            )
        )
        self.volumes_edit = QLineEdit()
        self.volumes_edit.setObjectName("volumesEdit")
        self.volumes_edit.setToolTip(
            self.tr(
                "Places whose velocity and tension are plotted, each the control volume nearest "
                "to it: metres from the head along the face on the upper run, r… on the return "
                "run, comma separated (e.g. 0, 140, r28); empty = head, either side of the tail "
                "and the last volume"
            )
        )
        self.volumes_edit.setPlaceholderText(self.tr("e.g. 0, 140, r28 (m)"))
        self.volumes_edit.editingFinished.connect(self._apply_volumes)
        self.volumes_message = QLabel()
        self.volumes_message.setStyleSheet("color: #c62828;")
        self.volumes_message.hide()

        bar = QGridLayout()
        bar.addWidget(self.run_button, 0, 0)
        bar.addWidget(self.cancel_button, 0, 1)
        bar.addWidget(self.progress, 0, 2)
        bar.addWidget(QLabel(self.tr("Show over at least")), 0, 3)
        bar.addWidget(self.playback, 0, 4)
        bar.addWidget(self.status, 1, 0, 1, 3)
        bar.addWidget(QLabel(self.tr("Places plotted")), 1, 3)
        bar.addWidget(self.volumes_edit, 1, 4)
        bar.addWidget(self.volumes_message, 2, 0, 1, 5)
        bar.setColumnStretch(2, 1)
        return bar

    # -- running -------------------------------------------------------------------------
    def run(self) -> None:
        """Run the selected scenario (cancelling one still running)."""
        if not self.run_button.isEnabled():
            return
        name = self.scenarios.current_name
        if name is None:
            return
        volumes = self._volumes()
        if volumes is None or not self._confirm_long_run(name):
            return
        self._set_plot_volumes(volumes)
        self.plots.set_drives(self.document.project.drive_names)
        self._project_legends()
        self.plots.clear()
        self.plots.set_run(run_label(name, datetime.now()))
        self.plots.expect(self.document.project.scenario(name).duration_s)
        self._scenario_running = name
        self.progress.setValue(0)
        self.progress.setFormat("%p %")
        self.status.setText(self.tr("Starting {name}…").format(name=name))
        self.status.setStyleSheet("")
        # The GUI thread's garbage collections (app.create_application) would traverse every
        # object of the session in each full collection, ~30 ms that stall the live plots:
        # what lives now is set aside until the run ends (_end unfreezes it).
        gc.collect()
        gc.freeze()
        self.session.start_run(name, self.playback.value())
        self.cancel_button.setEnabled(True)
        self.run_started.emit(name)

    def cancel(self) -> None:
        self.controller.cancel()

    def _confirm_long_run(self, name: str) -> bool:
        """Ask before a run the run guard estimates at over a minute of computing. A run it
        refuses goes ahead, to fail with the guard's message naming the fields."""
        from afc_studio.engine.assembly import assemble
        from afc_studio.engine.guard import CONFIRM_WALL_TIME_S, check

        project = self.document.project
        try:
            estimate = check(project, assemble(project, project.scenario(name)))
        except (KeyError, ValueError):
            return True
        if estimate.wall_time_s <= CONFIRM_WALL_TIME_S:
            return True
        answer = QMessageBox.question(
            self, self.tr("Long run"),
            self.tr("{name} will take a while: {estimate}. Run it?").format(
                name=name, estimate=estimate.describe()))
        return answer == QMessageBox.StandardButton.Yes

    def _on_chunk(self, chunk: SimulationResult) -> None:
        self.plots.append(chunk)

    def _on_progress(self, fraction: float, simulated_s: float, left_s: float) -> None:
        self.progress.setValue(round(1000 * fraction))
        duration = (
            self.document.project.scenario(self._scenario_running).duration_s
            if self._scenario_running in {s.name for s in self.document.project.scenarios}
            else math.nan
        )
        left = "" if math.isnan(left_s) else self.tr(" · about {left} s left").format(left=f"{left_s:.1f}")
        self.status.setText(
            self.tr("Running {name}: t = {time} s of {duration} s").format(
                name=self._scenario_running, time=f"{simulated_s:.1f}", duration=f"{duration:g}"
            )
            + left
        )

    def _on_finished(self, run: EvaluatedRun) -> None:
        result = run.result
        self._end(
            run,
            self.tr(
                "Finished {name}: {simulated} s simulated ({wall} s of computing). "
                "See stage 3 for the evaluation."
            ).format(
                name=result.meta["scenario"],
                simulated=f"{result.duration:g}",
                # A short run computes in milliseconds: two significant figures, not "0.00".
                wall=f"{result.meta['solve_wall_time_s']:.2g}" if result.meta["solve_wall_time_s"] < 0.1
                else f"{result.meta['solve_wall_time_s']:.2f}",
            ),
            error=False,
        )

    def _on_failed(self, message: str, run: EvaluatedRun | None) -> None:
        kept = (
            self.tr(" The {count} samples computed before are kept.").format(count=len(run.result))
            if run is not None
            else ""
        )
        self._end(run, self.tr("Run failed: {message}.").format(message=message) + kept, error=True)

    def _on_cancelled(self, run: EvaluatedRun | None) -> None:
        if run is None:
            self._end(None, self.tr("Cancelled before any samples were computed."), error=False)
        else:
            self._end(
                run,
                self.tr(
                    "{message}; the {count} samples computed are kept (stage 3 can evaluate them)."
                ).format(message=run.result.meta["message"].capitalize(), count=len(run.result)),
                error=False,
            )

    def _end(self, run: EvaluatedRun | None, text: str, error: bool) -> None:
        gc.unfreeze()
        self.cancel_button.setEnabled(self.controller.running)
        self.status.setText(text)
        self.status.setStyleSheet("color: #c62828;" if error else "")
        if run is not None:
            self.plots.show(run.result)
        self.progress.setFormat("%p %" if run is not None else "")
        self._scenario_running = None
        self._update_run_button()
        self.run_ended.emit(run)

    # -- helpers -------------------------------------------------------------------------
    def _volumes(self) -> list[int] | None:
        """The 1-based volumes nearest to the places typed (metres from the head, ``r`` for
        the return run), or the typical four when empty; None (and a message) when invalid."""
        project = self.document.project
        n, centre = project.discretisation.elements, project.conveyor.sprocket_centre_distance_m
        text = self.volumes_edit.text().strip()
        message = None
        volumes = typical_volumes(n)
        if text:
            try:
                volumes = sorted({_place_volume(t, n, centre) for t in text.replace(";", ",").split(",")
                                  if t.strip()})
            except ValueError as exc:
                message = self.tr(
                    "places plotted = {text}: {problem}; give metres from the head, r… for the "
                    "return run, comma separated (e.g. 0, 140, r28)"
                ).format(text=repr(text), problem=str(exc))
            if not volumes and message is None:
                message = self.tr("places plotted = {text}: none given").format(text=repr(text))
        self.volumes_message.setText(message or "")
        self.volumes_message.setVisible(bool(message))
        self.volumes_edit.setStyleSheet(INVALID_STYLE if message else "")
        return None if message else volumes

    def _set_plot_volumes(self, volumes: list[int]) -> None:
        """Plot these 1-based volumes, each named by its place on the loop."""
        project = self.document.project
        n, centre = project.discretisation.elements, project.conveyor.sprocket_centre_distance_m
        places = []
        for k in volumes:
            run, x = position_of(k - 1, n, centre)
            places.append(self.tr("{run} {x} m").format(run=self.tr(run), x=f"{x:.4g}"))
        self.plots.set_volumes(volumes, places)

    def _update_loop(self) -> None:
        """The loop diagram for the project's n, the selected scenario's jam and the plotted
        volumes (as they will be plotted: the typed places when they are valid)."""
        project = self.document.project
        self.loop.set_loop(project.discretisation.elements, project.conveyor.sprocket_centre_distance_m)
        self.loop.set_drives(*project.layout)
        scenarios = project.scenarios
        jam = scenarios[self.scenarios.current].jam if scenarios else None
        self.loop.set_jam(None if jam is None else (jam.run, jam.position_m))
        volumes = self._volumes()
        self.loop.set_volumes(self.plots.volumes if volumes is None else volumes)

    def _apply_volumes(self) -> None:
        volumes = self._volumes()
        self._update_loop()
        if volumes is None or volumes == self.plots.volumes:
            return
        self._set_plot_volumes(volumes)
        if not self.controller.running and self.last_result is not None:
            self.plots.show(self.last_result)

    def _project_legends(self) -> None:
        """The drive plots' legends name the project's drives with the plot's signals: the dq
        drives in the stator current and electrical power, the direct-on-line ones in the
        coupler speeds."""
        project = self.document.project
        pairs = list(zip(project.drive_names, project.drives, strict=True))
        dq = [name for name, d in pairs if d.motor.model == "dq"]
        for plot in ("current", "electric_power"):
            self.plots.set_legend_drives(plot, dq)
        self.plots.set_legend_drives("coupler", [name for name, d in pairs if d.drive_type == "dol"])

    def _arrange_plots(self) -> None:
        """Lay out the live plots that apply to the project and the selected scenario, two a
        row: stator current and electrical power with a dq drive, capacity with a varying load,
        the coupler speeds with a coupler in use (converter and CST drives have none)."""
        project = self.document.project
        scenarios = project.scenarios
        scenario = scenarios[self.scenarios.current] if scenarios else None
        loading = scenario.loading if scenario is not None else None
        dol = any(d.drive_type == "dol" for d in project.drives)
        if self.last_result is None:  # else the legends name the drives of the run shown
            self._project_legends()
        shown = self.plots.visible_widgets(
            dq_drives=any(d.motor.model == "dq" for d in project.drives),
            varying_load=loading is not None and loading.mode != "constant",
            couplers=dol and (scenario is None or scenario.couplers),
        )
        placed = [self.plot_grid.itemAt(i).widget() for i in range(self.plot_grid.count())]
        if placed == shown:
            return
        for widget in self.plots.widgets:
            self.plot_grid.removeWidget(widget)
        for i, widget in enumerate(shown):
            self.plot_grid.addWidget(widget, i // 2, i % 2)
            widget.show()
        for widget in self.plots.widgets:
            if widget not in shown:
                widget.hide()
                # Kept in this page, so a plot not laid out never becomes a window of its own.
                widget.setParent(self)

    def _update_run_button(self) -> None:
        invalid = self.document.invalid_inputs
        self.run_button.setEnabled(not invalid and bool(self.document.project.scenarios))
        if invalid:
            first = next(iter(invalid.values())).splitlines()[0]
            self.run_button.setToolTip(
                self.tr("Fix the invalid input first: {problem}").format(problem=first)
            )
        else:
            self.run_button.setToolTip(self.tr("Simulate the selected scenario (F5)"))
