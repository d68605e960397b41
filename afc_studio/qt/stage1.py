"""Stage 1, preliminary design: inputs, the live design table and the catalog selection."""

from __future__ import annotations

from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, QTimer, Signal
from PySide6.QtGui import QColor
from PySide6.QtWidgets import (
    QCheckBox,
    QComboBox,
    QDialog,
    QDialogButtonBox,
    QGridLayout,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QLineEdit,
    QPushButton,
    QSplitter,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.design.checks import drive_check
from afc_studio.design.figures import FRICTION_NOTE
from afc_studio.project import model
from afc_studio.project.consistency import DESIGN_OBJECTIVES
from afc_studio.qt.document import FieldPath, ProjectDocument
from afc_studio.qt.drive_layout import DriveLayoutEditor
from afc_studio.qt.forms import ModelForm
from afc_studio.qt.plots import drive_text
from afc_studio.qt.stage2 import column, scroll

DESIGN_GROUPS: tuple[tuple[str, FieldPath, type, tuple[str, ...] | None], ...] = (
    (
        QT_TRANSLATE_NOOP("Stage1Page", "Conveyor"),
        ("conveyor",),
        model.Conveyor,
        # The geometry's inputs first; the centre distance and the loop follow them.
        ("type_name", "conveying_length_m", "head_overhang_m", "tail_overhang_m", "chain_extra_length_m",
         "sprocket_centre_distance_m", "chain_loop_length_m", "installation_angle_deg",
         "lay_angle_amplitude_deg", "lay_angle_waves"),
    ),
    (QT_TRANSLATE_NOOP("Stage1Page", "Material"), ("material",), model.Material, None),
    (QT_TRANSLATE_NOOP("Stage1Page", "Chute"), ("design",), model.DesignInputs, ("chute_area_m2",)),
    (
        QT_TRANSLATE_NOOP("Stage1Page", "Objectives of the design (shared with stage 3)"),
        ("objectives",),
        model.Objectives,
        DESIGN_OBJECTIVES,
    ),
    (
        QT_TRANSLATE_NOOP("Stage1Page", "Running resistance and bend friction"),
        ("design",),
        model.DesignInputs,
        ("mu_loaded", "mu_unloaded", "mu_bend"),
    ),
    (
        QT_TRANSLATE_NOOP("Stage1Page", "Friction of the simulation"),
        ("friction",),
        model.Friction,
        ("basis",),
    ),
    (
        QT_TRANSLATE_NOOP("Stage1Page", "Bend of the snaked pan line"),
        ("design",),
        model.DesignInputs,
        ("advance_step_m", "max_pan_angle_deg", "pan_length_m"),
    ),
    (
        QT_TRANSLATE_NOOP("Stage1Page", "Drives"),
        ("design",),
        model.DesignInputs,
        ("power_ratio_K", "drive_efficiency", "power_margin"),
    ),
)
PARTS = (
    "chain",
    "head.motor",
    "head.coupler",
    "head.gearbox",
    "head.sprocket",
    "tail.motor",
    "tail.coupler",
    "tail.gearbox",
    "tail.sprocket",
)
KIND_OF = {
    "chain": "chains",
    "motor": "motors",
    "coupler": "couplers",
    "gearbox": "gearboxes",
    "sprocket": "sprockets",
}
AUTOMATIC = QT_TRANSLATE_NOOP("Stage1Page", "Automatic (best fit)")
CHECKS_HEADING = QT_TRANSLATE_NOOP("Stage1Page", "Checks against the objectives")
FIGURES_HEADING = QT_TRANSLATE_NOOP("Stage1Page", "Figures of the design")
FAILED_COLOUR, PASSED_COLOUR = "#c62828", "#1b5e20"
CHECK_DECIMALS = {"t/h": 0, "m/s": 3}  # a check's value and margin; ratios get 2
# Where the design puts zero tension (the slack point row shows them translated).
SLACK_POINTS = (
    QT_TRANSLATE_NOOP("Stage1Page", "head"),
    QT_TRANSLATE_NOOP("Stage1Page", "tail"),
    QT_TRANSLATE_NOOP("Stage1Page", "both"),
)
# A catalog record's key figures by kind (see specification).
SPECIFICATIONS = {
    "motors": QT_TRANSLATE_NOOP("Stage1Page", "{power:g} kW, {voltage:g} V, {speed:g} r/min, λm {ratio:g}"),
    "couplers": QT_TRANSLATE_NOOP(
        "Stage1Page", "{low:g}–{high:g} kW at {speed:g} r/min, D {diameter:g} m, {control}"),
    "gearboxes": QT_TRANSLATE_NOOP("Stage1Page", "ratio {ratio:.2f}, {torque:g} kN·m, η {efficiency:g}"),
    "chains": QT_TRANSLATE_NOOP("Stage1Page", "{force:g} kN breaking, {mass:g} kg/m, grade {grade}"),
    "sprockets": QT_TRANSLATE_NOOP("Stage1Page", "{teeth} teeth, pitch radius {radius:g} m"),
    "conveyors": QT_TRANSLATE_NOOP(
        "Stage1Page", "{length:g} m, {capacity:g} t/h, {speed:g} m/s, {power:g} kW"),
}
# A coupler record's fill control (the specification line shows it translated).
FILL_CONTROLS = {
    "valve": QT_TRANSLATE_NOOP("Stage1Page", "valve-regulated"),
    "constant": QT_TRANSLATE_NOOP("Stage1Page", "constant fill"),
}
PART_NAMES = {
    "chain": QT_TRANSLATE_NOOP("Stage1Page", "Chain"),
    "head.motor": QT_TRANSLATE_NOOP("Stage1Page", "Head motor"),
    "head.coupler": QT_TRANSLATE_NOOP("Stage1Page", "Head coupler"),
    "head.gearbox": QT_TRANSLATE_NOOP("Stage1Page", "Head gearbox"),
    "head.sprocket": QT_TRANSLATE_NOOP("Stage1Page", "Head sprocket"),
    "tail.motor": QT_TRANSLATE_NOOP("Stage1Page", "Tail motor"),
    "tail.coupler": QT_TRANSLATE_NOOP("Stage1Page", "Tail coupler"),
    "tail.gearbox": QT_TRANSLATE_NOOP("Stage1Page", "Tail gearbox"),
    "tail.sprocket": QT_TRANSLATE_NOOP("Stage1Page", "Tail sprocket"),
}


def _end_part(drive: Any, pick: Any) -> str:
    """A pick's picker: ``head.motor`` for the motor of head, head1 or head2."""
    return f"{drive.end}.{pick.part.rsplit('.', 1)[-1]}"


def design_text(text: str) -> str:
    """A text of afc_studio.design (figure labels, check names, notes) in the interface's
    language; a per-drive check's name is its translated template with the drive's label."""
    if (split := drive_check(text)) is not None:
        template, drive = split
        return QCoreApplication.translate("design", template).format(drive=drive_text(drive))
    return QCoreApplication.translate("design", text)


def specification(record: Any) -> str:
    """A catalog record's key figures in one line, with units, in the interface's language."""
    kind = record.KIND
    if kind not in SPECIFICATIONS:
        return ""
    if kind == "motors":
        values = {"power": record.rated_power_kW, "voltage": record.line_voltage_V,
                  "speed": record.rated_speed_rpm, "ratio": record.breakdown_torque_ratio}
    elif kind == "couplers":
        values = {"low": record.min_power_kW, "high": record.max_power_kW,
                  "speed": record.reference_speed_rpm, "diameter": record.diameter_m,
                  "control": QCoreApplication.translate("Stage1Page", FILL_CONTROLS[record.fill_control])}
    elif kind == "gearboxes":
        values = {"ratio": record.total_ratio, "torque": record.rated_output_torque_kNm,
                  "efficiency": record.efficiency}
    elif kind == "chains":
        values = {"force": record.breaking_force_kN, "mass": record.mass_per_m_kg, "grade": record.grade}
    elif kind == "sprockets":
        values = {"teeth": record.teeth, "radius": record.pitch_radius_m}
    else:
        values = {"length": record.length_m, "capacity": record.capacity_t_h,
                  "speed": record.chain_speed_m_s, "power": record.installed_power_kW}
    return QCoreApplication.translate("Stage1Page", SPECIFICATIONS[kind]).format(**values)


def design_wording(why: Any) -> str:
    """A reason of afc_studio.design (a phrase of afc_studio.design.wording, or a plain text) in
    the interface's language: each template translated in context ``design``, then filled in."""
    from afc_studio.design.wording import wording

    return wording(why, lambda template: QCoreApplication.translate("design", template))


class ReferenceDialog(QDialog):
    """Pick an existing conveyor to start the design from."""

    def __init__(self, conveyors: list[Any], parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setWindowTitle(self.tr("Start from a reference conveyor"))
        self.conveyors = conveyors
        self.table = QTableWidget(len(conveyors), 8)
        self.table.setHorizontalHeaderLabels(
            [
                self.tr("Type"),
                self.tr("Length (m)"),
                self.tr("Capacity (t/h)"),
                self.tr("Chain speed (m/s)"),
                self.tr("Installed power (kW)"),
                self.tr("Drives (head+tail)"),
                self.tr("Chain"),
                self.tr("Motor"),
            ]
        )
        for row, c in enumerate(conveyors):
            for col, value in enumerate(
                (
                    c.name,
                    c.length_m,
                    c.capacity_t_h,
                    c.chain_speed_m_s,
                    c.installed_power_kW,
                    c.layout,
                    c.chain,
                    c.motor,
                )
            ):
                item = QTableWidgetItem(f"{value:g}" if isinstance(value, float) else str(value))
                item.setToolTip(c.provenance)
                self.table.setItem(row, col, item)
        self.table.setSelectionBehavior(QTableWidget.SelectionBehavior.SelectRows)
        self.table.setSelectionMode(QTableWidget.SelectionMode.SingleSelection)
        self.table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.verticalHeader().hide()
        self.table.doubleClicked.connect(self.accept)
        if conveyors:
            self.table.selectRow(0)
        buttons = QDialogButtonBox(
            QDialogButtonBox.StandardButton.Ok | QDialogButtonBox.StandardButton.Cancel
        )
        buttons.accepted.connect(self.accept)
        buttons.rejected.connect(self.reject)
        layout = QVBoxLayout(self)
        layout.addWidget(
            QLabel(
                self.tr(
                    "The conveyor's length, capacity and chain speed become the design's inputs "
                    "and targets; its drive layout, chain and drive components go into the project."
                )
            )
        )
        layout.addWidget(self.table)
        layout.addWidget(buttons)
        self.resize(760, 320)

    @property
    def chosen(self) -> Any:
        row = self.table.currentRow()
        return self.conveyors[row] if 0 <= row < len(self.conveyors) else None


class Stage1Page(QWidget):
    """Inputs on the left; the design table and the component pickers on the right."""

    design_applied = Signal()
    catalog_requested = Signal()
    checks_changed = Signal()

    def __init__(
        self, document: ProjectDocument, catalog_provider: Any, parent: QWidget | None = None
    ) -> None:
        super().__init__(parent)
        self.document = document
        self._catalog_provider = catalog_provider
        self.design: Any = None
        self.selection: Any = None
        self.settled: Any = None
        self.checks: list[Any] = []
        self._records: dict[str, list[Any]] = {}

        forms = [
            ModelForm(self.tr(title), document, path, cls, fields)
            for title, path, cls, fields in DESIGN_GROUPS
        ]
        inputs = scroll(column(*forms))
        inputs.setMinimumWidth(430)

        self.reference_button = QPushButton(self.tr("Start from a reference conveyor…"))
        self.reference_button.clicked.connect(self.start_from_reference)
        self.catalog_button = QPushButton(self.tr("Catalog…"))
        self.catalog_button.clicked.connect(self.catalog_requested)
        top = QHBoxLayout()
        top.addWidget(self.reference_button)
        top.addWidget(self.catalog_button)
        top.addStretch(1)

        design_box = self._design_box()
        self.layout_editor = DriveLayoutEditor(document, self.catalog)
        picks = self._pickers()

        right = QSplitter(Qt.Orientation.Vertical)
        right.addWidget(design_box)
        right.addWidget(scroll(self.layout_editor))
        right.addWidget(scroll(picks))
        right.setSizes([340, 340, 320])
        holder = QWidget()
        holder_layout = QVBoxLayout(holder)
        holder_layout.setContentsMargins(0, 0, 0, 0)
        holder_layout.addLayout(top)
        holder_layout.addWidget(right, 1)

        splitter = QSplitter(Qt.Orientation.Horizontal)
        splitter.addWidget(inputs)
        splitter.addWidget(holder)
        splitter.setSizes([470, 1100])
        layout = QVBoxLayout(self)
        layout.setContentsMargins(4, 4, 4, 4)
        layout.addWidget(splitter)

        # Selecting queries the catalog: debounce it, the design table itself is instant.
        self._selection_timer = QTimer(self)
        self._selection_timer.setSingleShot(True)
        self._selection_timer.setInterval(150)
        self._selection_timer.timeout.connect(self.update_selection)
        document.changed.connect(lambda _path: self.recompute())
        self.recompute()

    def _design_box(self) -> QGroupBox:
        """The preliminary design's table and its message."""
        self.table = QTableWidget(0, 4)
        self.table.setObjectName("designTable")
        self.table.setHorizontalHeaderLabels(
            [self.tr("Quantity"), self.tr("Value"), self.tr("Unit"), self.tr("Eq. / required")]
        )
        self.table.verticalHeader().hide()
        self.table.verticalHeader().setDefaultSectionSize(22)
        self.table.setEditTriggers(QTableWidget.EditTrigger.NoEditTriggers)
        self.table.horizontalHeader().setSectionResizeMode(0, QHeaderView.ResizeMode.Stretch)
        for col in (1, 2, 3):
            self.table.horizontalHeader().setSectionResizeMode(col, QHeaderView.ResizeMode.ResizeToContents)
        self.message = QLabel()
        self.message.setObjectName("designMessage")
        self.message.setWordWrap(True)
        self.message.setStyleSheet("color: #c62828;")
        self.message.hide()
        self.friction_note = QLabel(design_text(FRICTION_NOTE))
        self.friction_note.setObjectName("frictionNote")
        self.friction_note.setWordWrap(True)
        self.friction_note.setStyleSheet("color: #444444;")
        design_box = QGroupBox(self.tr("Preliminary design (recomputed as you type)"))
        design_layout = QVBoxLayout(design_box)
        design_layout.addWidget(self.message)
        design_layout.addWidget(self.table)
        design_layout.addWidget(self.friction_note)
        return design_box

    def _pickers(self) -> QGroupBox:
        """A component picker per part, the filter, and the button applying the selection."""
        picks = QGroupBox(self.tr("Components from the catalog"))
        grid = QGridLayout(picks)
        self.filter_edit = QLineEdit()
        self.filter_edit.setPlaceholderText(self.tr("Filter by name, e.g. YBSS or 42x146"))
        self.filter_edit.textChanged.connect(lambda _t: self._fill_pickers())
        self.fitting_only = QCheckBox(self.tr("Only components that fit the design"))
        self.fitting_only.setChecked(True)
        self.fitting_only.toggled.connect(lambda _on: self._fill_pickers())
        grid.addWidget(self.filter_edit, 0, 0, 1, 2)
        grid.addWidget(self.fitting_only, 0, 2)
        self.pickers: dict[str, QComboBox] = {}
        self.reasons: dict[str, QLabel] = {}
        self.picker_labels: dict[str, QLabel] = {}
        for row, part in enumerate(PARTS, start=1):
            label = QLabel(self.tr(PART_NAMES[part]))
            combo = QComboBox()
            combo.setObjectName(f"pick:{part}")
            combo.setMinimumContentsLength(28)
            combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToMinimumContentsLengthWithIcon)
            combo.activated.connect(lambda _i, part=part, combo=combo: self.choose(part, combo.currentData()))
            reason = QLabel()
            reason.setWordWrap(True)
            reason.setStyleSheet("color: #444444;")
            grid.addWidget(label, row, 0)
            grid.addWidget(combo, row, 1)
            grid.addWidget(reason, row, 2)
            self.pickers[part] = combo
            self.reasons[part] = reason
            self.picker_labels[part] = label
        grid.setColumnStretch(2, 1)
        self.apply_button = QPushButton(self.tr("Use these components in the project"))
        self.apply_button.setObjectName("applySelection")
        self.apply_button.setToolTip(
            self.tr("Copy the selected components into the drives and chain for stage 2 (undoable)")
        )
        self.apply_button.clicked.connect(self.apply_selection)
        self.selection_status = QLabel()
        self.selection_status.setWordWrap(True)
        grid.addWidget(self.selection_status, len(PARTS) + 1, 0, 1, 2)
        grid.addWidget(self.apply_button, len(PARTS) + 1, 2, alignment=Qt.AlignmentFlag.AlignRight)
        return picks

    # -- design --------------------------------------------------------------------------
    def recompute(self) -> None:
        """Redo the preliminary design for the current project and refresh the table."""
        from afc_studio.design.checks import design_checks
        from afc_studio.design.figures import design_figures
        from afc_studio.design.physics import DesignError
        from afc_studio.design.preliminary import preliminary_design

        try:
            self.design = preliminary_design(self.document.project)
        except (DesignError, ValueError, ZeroDivisionError) as exc:
            self.design = None
            self.checks = []
            self.message.setText(self.tr("The design cannot be computed: {error}").format(error=exc))
            self.message.show()
            self.table.setRowCount(0)
            self.layout_editor.set_design(None)
            self.checks_changed.emit()
            return
        self.message.hide()
        self.layout_editor.set_design(self.design)
        self.checks = design_checks(self.document.project, self.design)
        rows = design_figures(self.design)
        # The checks first: a shortfall is what the user must see without scrolling.
        self.table.setRowCount(len(self.checks) + len(rows) + 2)
        self._set_heading(0, self.tr(CHECKS_HEADING))
        for row, check in enumerate(self.checks, start=1):
            self._set_check_row(row, check)
        first = len(self.checks) + 2
        self._set_heading(first - 1, self.tr(FIGURES_HEADING))
        for row, figure in enumerate(rows, start=first):
            # Labels and sources are English from afc_studio.design.figures; slack points are ours.
            self._set_row(row, (design_text(figure.label), self.tr(figure.text()), figure.shown_unit,
                                design_text(figure.source)))
        self.checks_changed.emit()
        self._schedule_selection()

    def _set_heading(self, row: int, text: str) -> None:
        items = self._set_row(row, (text, "", "", ""))
        font = items[0].font()
        font.setBold(True)
        items[0].setFont(font)

    def _set_row(self, row: int, cells: tuple[str, str, str, str]) -> list[QTableWidgetItem]:
        items = []
        for col, cell in enumerate(cells):
            item = QTableWidgetItem(cell)
            if col == 1:
                item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
            self.table.setItem(row, col, item)
            items.append(item)
        return items

    def _set_check_row(self, row: int, check: Any) -> None:
        """A check: ✔ or ✘ and its name, value, unit, and its limit with the margin; red when
        it fails (the detail in the tooltip)."""
        decimals = CHECK_DECIMALS.get(check.unit, 2)
        mark = "✔" if check.passed else "✘"
        limit = self.tr("{limit}, margin {margin}").format(
            limit=design_text(check.limit), margin=f"{check.margin:+.{decimals}f}")
        items = self._set_row(row, (f"{mark} {design_text(check.name)}", f"{check.value:.{decimals}f}",
                                    check.unit, limit))
        colour = QColor(PASSED_COLOUR if check.passed else FAILED_COLOUR)
        for item in items:
            item.setForeground(colour)
            item.setToolTip(design_wording(getattr(check, "wording", None) or check.detail))

    @property
    def failed_checks(self) -> list[Any]:
        """The checks of the current design that do not pass."""
        return [c for c in self.checks if not c.passed]

    def _schedule_selection(self) -> None:
        self._selection_timer.start()

    def catalog(self) -> Any:
        return self._catalog_provider()

    def update_selection(self) -> None:
        """Draw the power train from the catalog, honouring the user's picks."""
        from afc_studio.catalog.repository import CatalogError
        from afc_studio.design.physics import DesignError
        from afc_studio.design.selection import SelectionError
        from afc_studio.design.settle import settle_selection

        if self.design is None:
            return
        try:
            catalog = self.catalog()
            if not self._records:
                self._records = {kind: catalog.list(kind) for kind in set(KIND_OF.values())}
            # Redone with the chain it picks until the picks repeat: what is shown is what is copied.
            self.settled = settle_selection(self.document.project, catalog, self.overrides())
            self.selection = self.settled.selection
        except (CatalogError, SelectionError, DesignError) as exc:
            self.selection = self.settled = None
            self.selection_status.setText(self.tr("No selection: {error}").format(error=exc))
            self.apply_button.setEnabled(False)
            return
        self._fill_pickers()
        self.selection_status.setText(self._selection_text())
        self.apply_button.setEnabled(True)

    def _selection_text(self) -> str:
        settled = self.settled
        found = (
            self.tr("Every component found.")
            if settled.selection.complete
            else self.tr(
                "Some components are missing from the catalog (see the reasons); "
                "the project keeps its own for those."
            )
        )
        design = settled.design
        demands = [round(power / 1e3) for power in design.drive_power_W]
        if len(set(demands)) == 1:
            basis = self.tr("Selected for the design with the {chain} chain: {demand} kW per drive.").format(
                chain=settled.project.chain.name, demand=demands[0])
        else:  # drives of unequal shares (K, end shares): each drive's own demand
            each = self.tr(", ").join(
                self.tr("{drive} {demand} kW").format(drive=drive_text(name), demand=demand)
                for name, demand in zip(design.drive_names, demands, strict=True))
            basis = self.tr("Selected for the design with the {chain} chain: {demands}.").format(
                chain=settled.project.chain.name, demands=each)
        if not settled.converged:
            basis += " " + self.tr("The picks still changed after {rounds} rounds; check them.").format(
                rounds=settled.rounds)
        return f"{found} {basis}"

    def overrides(self) -> dict[str, str]:
        """The parts the user chose by hand (catalog names), as the project keeps them
        (``Project.selection_choices``); a head.* or tail.* choice holds for every drive at
        that end, and is left out when the project has no drive there."""
        ends = {d.end for d in self.document.project.drives}
        return {part: name for part, name in self.document.project.selection_choices.items()
                if part == "chain" or part.split(".")[0] in ends}

    def choose(self, part: str, name: str | None) -> None:
        """The user's choice for ``part`` (a catalog name; None: automatic) into the project,
        one undo step; the selection follows the document's change."""
        project = self.document.project
        choices = dict(project.selection_choices)
        if name is None:
            choices.pop(part, None)
        else:
            choices[part] = name
        if choices == project.selection_choices:
            return
        text = (self.tr("Choose {part}: {name}").format(part=self.tr(PART_NAMES[part]), name=name)
                if name is not None else
                self.tr("Choose {part} automatically").format(part=self.tr(PART_NAMES[part])))
        self.document.replace(project.model_copy(update={"selection_choices": choices}), text)

    def picked(self) -> dict[str, Any]:
        """The record now selected for each part (None where nothing fits)."""
        if self.selection is None:
            return {}
        out = {"chain": self.selection.chain.record}
        for drive in self.selection.drives:
            for pick in drive.picks():
                # The pickers are per end: the first drive at an end shows (head1 of a 2+1).
                out.setdefault(_end_part(drive, pick), pick.record)
        return out

    def reload_catalog(self) -> None:
        """The catalog changed (the catalog window): read it again."""
        self._records = {}
        self.layout_editor.reload_catalog()
        self._schedule_selection()

    def _show_picker_rows(self) -> None:
        """A picker row per end the layout has drives at: a 1+0 layout shows no tail rows
        (nothing is picked there, and "none fits" would read as a failed search)."""
        ends = {d.end for d in self.document.project.drives}
        for part, combo in self.pickers.items():
            shown = part == "chain" or part.split(".")[0] in ends
            for widget in (self.picker_labels[part], combo, self.reasons[part]):
                widget.setVisible(shown)

    def _fill_pickers(self) -> None:
        from afc_studio.design.selection import fits

        self._show_picker_rows()
        if self.selection is None or self.settled is None:
            return
        design = self.settled.design  # the design the picks were made for (their chain)
        chosen = self.picked()
        overrides = self.overrides()
        needle = self.filter_edit.text().strip().lower()
        reasons = {"chain": design_wording(self.selection.chain.why)}
        for drive in self.selection.drives:
            for pick in drive.picks():
                reasons.setdefault(_end_part(drive, pick), design_wording(pick.why))
        for part, combo in self.pickers.items():
            kind = KIND_OF[part.split(".")[-1]]
            records = self._records.get(kind, [])
            current = overrides.get(part)
            automatic = chosen.get(part)
            combo.blockSignals(True)
            combo.clear()
            combo.addItem(
                f"{self.tr(AUTOMATIC)}: {automatic.name if automatic else self.tr('none fits')}", None
            )
            for record in records:
                keep = record.name == current
                if not keep and needle and needle not in record.name.lower():
                    continue
                if (
                    not keep
                    and self.fitting_only.isChecked()
                    and not fits(part, record, design, chosen)
                ):
                    continue
                combo.addItem(f"{record.name} — {specification(record)}", record.name)
                combo.setItemData(combo.count() - 1, record.provenance, Qt.ItemDataRole.ToolTipRole)
            index = combo.findData(current) if current else 0
            combo.setCurrentIndex(max(index, 0))
            combo.blockSignals(False)
            shown, reason = chosen.get(part), reasons.get(part, "")
            self.reasons[part].setText(
                self.tr("{name}: {specification}. {reason}").format(
                    name=shown.name, specification=specification(shown), reason=reason)
                if shown else reason
            )

    def apply_selection(self) -> None:
        """Copy the selected components into the project (one undo step)."""
        from afc_studio.design.selection import apply_selection

        if self.settled is None:
            return
        # The settled picks onto the project as it is now (an edit may have come since).
        project = apply_selection(self.document.project, self.settled.selection)
        self.document.replace(project, self.tr("Use the catalog selection"))
        self.design_applied.emit()

    def start_from_reference(self) -> None:
        """Take length, capacity and chain speed from an existing conveyor of the catalog."""
        from afc_studio.catalog.repository import CatalogError

        try:
            conveyors = self.catalog().list("conveyors")
        except CatalogError as exc:
            self.message.setText(str(exc))
            self.message.show()
            return
        dialog = ReferenceDialog(conveyors, self)
        if dialog.exec() != QDialog.DialogCode.Accepted or dialog.chosen is None:
            return
        self.apply_reference(dialog.chosen)

    def apply_reference(self, reference: Any) -> None:
        """Make the project the reference conveyor: its length (the centre distance and loop
        follow), capacity, chain speed, drive layout, chain and drive components (one undo step)."""
        from afc_studio.catalog.repository import CatalogError
        from afc_studio.design.reference import ReferenceConveyorError, project_from_reference

        try:
            project = project_from_reference(self.catalog(), reference, self.document.project)
        except (CatalogError, ReferenceConveyorError, ValueError) as exc:
            self.message.setText(str(exc))
            self.message.show()
            return
        # The reference's parts are the project's own (its drives and chain), not choices of the
        # user: the selection proposes for the new project afresh.
        self.document.replace(project, self.tr("Start from {name}").format(name=reference.name))
        self.design_applied.emit()  # the project is the reference's complete design: stage 1 is done
        self._schedule_selection()
