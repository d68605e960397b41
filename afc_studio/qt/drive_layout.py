"""Stage 1's drive layout: how many drives at the head and the tail, and what each one is.

:func:`with_layout` is the document change behind the layout choice (pure, so it is tested
without widgets); :class:`DriveLayoutEditor` is the group box of stage 1 that makes it, then
selects every drive again from the catalog for its new share (one undo step), shows each
drive's parts, end share and design split, and picks parts from the catalog.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PySide6.QtCore import QT_TRANSLATE_NOOP, QCoreApplication, Qt, QTimer, Signal
from PySide6.QtWidgets import (
    QAbstractScrollArea,
    QComboBox,
    QGroupBox,
    QHBoxLayout,
    QHeaderView,
    QLabel,
    QPushButton,
    QTableWidget,
    QTableWidgetItem,
    QVBoxLayout,
    QWidget,
)

from afc_studio.project import model
from afc_studio.project.consistency import follow_geometry, follow_masters
from afc_studio.qt.document import ProjectDocument
from afc_studio.qt.forms import ModelForm, fit_rows, format_number, parse_number
from afc_studio.qt.plots import drive_text

# (drives at the head, drives at the tail) offered, the common ones first.
LAYOUTS: tuple[tuple[int, int], ...] = (
    (1, 0), (1, 1), (2, 0), (2, 1), (1, 2), (2, 2), (3, 0), (3, 1), (1, 3), (3, 2), (2, 3), (3, 3))
END_RULE = QT_TRANSLATE_NOOP(
    "DriveLayoutEditor",
    "The head drives together take K/(1 + K) of the power and the tail drives 1/(1 + K) "
    "(all of it without tail drives). Within an end the drives share equally, unless every "
    "drive at that end gives its share of the end (the shares summing to 1).")
COLUMNS = (
    QT_TRANSLATE_NOOP("DriveLayoutEditor", "Drive"),
    QT_TRANSLATE_NOOP("DriveLayoutEditor", "Design share (%)"),
    QT_TRANSLATE_NOOP("DriveLayoutEditor", "Power (kW)"),
    QT_TRANSLATE_NOOP("DriveLayoutEditor", "End share"),
    QT_TRANSLATE_NOOP("DriveLayoutEditor", "Motor"),
    QT_TRANSLATE_NOOP("DriveLayoutEditor", "Coupler"),
    QT_TRANSLATE_NOOP("DriveLayoutEditor", "Gearbox"),
    QT_TRANSLATE_NOOP("DriveLayoutEditor", "Sprocket (one per end)"),
)
DESIGN_SHARE_COLUMN, DESIGN_POWER_COLUMN, SHARE_COLUMN = 1, 2, 3
PART_COLUMNS = {"motor": 4, "coupler": 5, "gearbox": 6, "sprocket": 7}
PART_WORDS = {
    "motor": QT_TRANSLATE_NOOP("DriveLayoutEditor", "motor"),
    "coupler": QT_TRANSLATE_NOOP("DriveLayoutEditor", "coupler"),
    "gearbox": QT_TRANSLATE_NOOP("DriveLayoutEditor", "gearbox"),
    "sprocket": QT_TRANSLATE_NOOP("DriveLayoutEditor", "sprocket"),
}
KINDS = {"motor": "motors", "coupler": "couplers", "gearbox": "gearboxes", "sprocket": "sprockets"}

def layout_text(heads: int, tails: int) -> str:
    """``2+1``: drives at the head + drives at the tail."""
    return f"{heads}+{tails}"


def _source(old_ends: list[str], end: str, k: int) -> int | None:
    """The old drive the ``k``-th drive at ``end`` comes from: the one in its place, else the
    end's first (a new drive is a copy of it), else None (the end had no drive)."""
    at = [i for i, e in enumerate(old_ends) if e == end]
    if not at:
        return None
    return at[k] if k < len(at) else at[0]


def with_layout(project: model.Project, heads: int, tails: int) -> model.Project:
    """``project`` with ``heads`` drives at the head and ``tails`` at the tail.

    Each drive kept keeps its parts; a new drive copies the first drive of its end (a first
    tail drive copies the head drive, on the return sprocket). An end whose count changes
    shares equally again. Each scenario's start delays follow their drives (a new drive's is
    its model's), and a trip of a drive removed trips the first drive of its end (else the
    head). A head-only layout keeps the tail sprocket as its return sprocket."""
    if heads < 1 or tails < 0 or heads + tails > model.MAX_DRIVES:
        raise ValueError(f"layout {layout_text(heads, tails)}: needs 1 to {model.MAX_DRIVES} drives, "
                         "at least one at the head")
    old = project.drives
    old_ends = [d.end for d in old]
    old_names = project.drive_names
    changed = {"head": heads != old_ends.count("head"), "tail": tails != old_ends.count("tail")}
    sources: list[int] = []
    drives = []
    for end, count in (("head", heads), ("tail", tails)):
        for k in range(count):
            source = _source(old_ends, end, k)
            sources.append(0 if source is None else source)
            drive = old[sources[-1]].model_copy(update={"end": end})
            if source is None:  # a first tail drive turns the return sprocket
                drive = drive.model_copy(update={"sprocket": project.tail_sprocket})
            if changed[end]:
                drive = drive.model_copy(update={"end_share": None})
            drives.append(drive)
    names = model.drive_names([d.end for d in drives])
    renamed = {}  # old name → the drive that takes over its trips
    for i, (end, name) in enumerate(zip(old_ends, old_names, strict=True)):
        same = [n for n, s, d in zip(names, sources, drives, strict=True) if s == i and d.end == end]
        first = [n for n, d in zip(names, drives, strict=True) if d.end == end]
        renamed[name] = (same or first or [names[0]])[0]
    data = project.model_dump()
    data["drives"] = [d.model_dump() for d in drives]
    if tails == 0 and project.return_sprocket is None:
        data["return_sprocket"] = project.tail_sprocket.model_dump()
    for scenario in data["scenarios"]:
        delays = list(scenario["start_delay_s"])
        scenario["start_delay_s"] = tuple(
            delays[s] if s < len(delays) else max(delays) for s in sources)
        for trip in scenario["trips"]:
            trip["drive"] = renamed.get(trip["drive"], names[0])
    copies = {i for i, s in enumerate(sources) if s in sources[:i] or drives[i].end != old_ends[s]}
    return model.Project.model_validate(follow_geometry(follow_masters(data, renamed, copies)))


def drive_powers_kW(project: model.Project, design: Any) -> tuple[float, ...]:
    """Each drive's part of the design's power demand, kW (NaN each without a design, or a
    design of another layout than the project's)."""
    if design is None or len(design.drive_power_W) != len(project.drives):
        return tuple(float("nan") for _ in project.drives)
    return tuple(p / 1e3 for p in design.drive_power_W)


# The parts of a layout proposal's reason (design.layout.propose_layout words them in English).
NO_MOTOR = QT_TRANSLATE_NOOP("DriveLayoutEditor", "the catalog has no motor at {voltage:g} V; the project's "
                             "{layout} is kept")
NONE_FITS = QT_TRANSLATE_NOOP("DriveLayoutEditor", "even {layout} needs {need:.0f} kW per drive, more than "
                              "the largest {largest:g} kW motor at {voltage:g} V")
LARGEST_LIMIT = QT_TRANSLATE_NOOP("DriveLayoutEditor", "{limit:g} kW (the largest {voltage:g} V motor in the "
                                  "catalog)")
ONE_DRIVE_LIMIT = QT_TRANSLATE_NOOP("DriveLayoutEditor", "{limit:g} kW (the most proposed on one drive)")
CHOSEN = QT_TRANSLATE_NOOP("DriveLayoutEditor", "at most {need:.0f} kW per drive (demand × margin), within "
                           "{limit}")
SMALLER = QT_TRANSLATE_NOOP("DriveLayoutEditor", "; {layout} would need {need:.0f} kW per drive > {limit}")


def proposal_reason(proposal: Any) -> str:
    """The reason of a layout proposal (:func:`afc_studio.design.layout.propose_layout`'s,
    which is English) in the interface language, from the options it tried."""
    def tr(text: object) -> str:  # QT_TRANSLATE_NOOP's constants are typed object
        return QCoreApplication.translate("DriveLayoutEditor", str(text))

    largest, voltage, options = proposal.largest_motor_kW, proposal.supply_voltage_V, proposal.options
    if largest is None:
        return tr(NO_MOTOR).format(voltage=voltage, layout=proposal.layout)
    chosen = next((o for o in options if o.fits), None)
    if chosen is None:
        return tr(NONE_FITS).format(layout=options[-1].layout, need=max(options[-1].need_kW),
                                    largest=largest, voltage=voltage)

    def limit(option: Any) -> str:
        if option.limit_kW == largest:
            return tr(LARGEST_LIMIT).format(limit=largest, voltage=voltage)
        return tr(ONE_DRIVE_LIMIT).format(limit=option.limit_kW)

    text = tr(CHOSEN).format(need=max(chosen.need_kW), limit=limit(chosen))
    for option in options[: options.index(chosen)]:
        text += tr(SMALLER).format(layout=option.layout, need=max(option.need_kW), limit=limit(option))
    return text


class DriveLayoutEditor(QGroupBox):
    """The layout choice, a row per drive (parts, end share, design split) and, for a
    head-only layout, the return sprocket. ``catalog`` gives the catalog repository; a part
    picked in a row goes into that drive (a sprocket into every drive at its end)."""

    layout_changed = Signal()

    def __init__(self, document: ProjectDocument, catalog: Callable[[], Any],
                 parent: QWidget | None = None) -> None:
        super().__init__(self.tr("Drive layout"), parent)
        self.document = document
        self._catalog = catalog
        self._records: dict[str, list[Any]] = {}
        self.design: Any = None
        self._proposal()
        top = self._top_row()
        self._drive_table()
        rule = QLabel(self.tr(END_RULE))
        rule.setObjectName("endShareRule")
        rule.setWordWrap(True)
        rule.setStyleSheet("color: #444444;")
        self.message = QLabel()
        self.message.setWordWrap(True)
        self.message.setStyleSheet("color: #c62828;")
        self.message.hide()
        self.return_sprocket = ModelForm(
            self.tr("Return sprocket at the tail (an idler: no tail drive)"), document,
            ("return_sprocket",), model.Sprocket)
        layout = QVBoxLayout(self)
        layout.addLayout(top)
        layout.addWidget(self.proposal_text)
        layout.addWidget(self.table)
        layout.addWidget(rule)
        layout.addWidget(self.message)
        layout.addWidget(self.return_sprocket)
        document.changed.connect(self._on_changed)
        self.refresh()

    def _on_changed(self, _path: Any) -> None:
        self.refresh()

    def _drive_table(self) -> None:
        """A row per drive: its label, design share and power, end share and parts."""
        self.table = QTableWidget(0, len(COLUMNS))
        self.table.setObjectName("driveTable")
        self.table.setHorizontalHeaderLabels([self.tr(c) for c in COLUMNS])
        self.table.verticalHeader().hide()
        self.table.horizontalHeader().setSectionResizeMode(QHeaderView.ResizeMode.ResizeToContents)
        self.table.horizontalHeader().setStretchLastSection(True)
        tips = {SHARE_COLUMN: self.tr("This drive's share of its end's power, 0 to 1; empty = equal shares"),
                DESIGN_POWER_COLUMN: self.tr("This drive's part of the design's power demand")}
        for col, tip in tips.items():
            header = self.table.horizontalHeaderItem(col)
            if header is not None:
                header.setToolTip(tip)
        self.table.setSizeAdjustPolicy(QAbstractScrollArea.SizeAdjustPolicy.AdjustToContents)
        self.table.itemChanged.connect(self._on_share_edited)

    def _proposal(self) -> None:
        """The layout the design's power calls for, and the button applying it."""
        self.proposal: Any = None
        self.proposal_text = QLabel()
        self.proposal_text.setObjectName("layoutProposal")
        self.proposal_text.setWordWrap(True)
        self.apply_proposal_button = QPushButton(self.tr("Apply proposed layout"))
        self.apply_proposal_button.setObjectName("applyProposedLayout")
        self.apply_proposal_button.setToolTip(self.tr(
            "Give the project the layout the design's power calls for, with equal drives "
            "(K = drives at the head / at the tail), keeping each drive's parts (undoable)"))
        self.apply_proposal_button.setEnabled(False)
        self.apply_proposal_button.clicked.connect(self.apply_proposal)
        self._proposal_timer = QTimer(self)  # the proposal designs every layout: not per keystroke
        self._proposal_timer.setSingleShot(True)
        self._proposal_timer.setInterval(300)
        self._proposal_timer.timeout.connect(self.update_proposal)

    def _top_row(self) -> QVBoxLayout:
        """The layout choice and the drives' names, the equal-power and proposal buttons under
        them (two lines, so the editor fits the narrow column of a laptop's screen; the proposal's
        text then has a line of its own, whole)."""
        self.choice = QComboBox()
        self.choice.setObjectName("driveLayout")
        for heads, tails in LAYOUTS:
            self.choice.addItem(self._choice_text(heads, tails), layout_text(heads, tails))
        self.choice.activated.connect(self._on_chosen)
        self.names = QLabel()
        self.names.setObjectName("driveNames")
        self.equal_button = QPushButton()
        self.equal_button.setObjectName("equalDrives")
        self.equal_button.setToolTip(self.tr(
            "Set the power ratio K to the drives at the head / the drives at the tail and share "
            "each end equally, so every drive takes the same power (one motor type on the face)"))
        self.equal_button.clicked.connect(self.equal_drives)
        choice = QHBoxLayout()
        choice.addWidget(QLabel(self.tr("Drives at the head + at the tail")))
        choice.addWidget(self.choice)
        choice.addWidget(self.names, 1)
        equal = QHBoxLayout()
        equal.addWidget(self.equal_button)
        equal.addWidget(self.apply_proposal_button)
        equal.addStretch(1)
        top = QVBoxLayout()
        top.addLayout(choice)
        top.addLayout(equal)
        return top

    def _choice_text(self, heads: int, tails: int) -> str:
        if tails == 0:
            where = self.tr("{n} at the head, none at the tail").format(n=heads)
        else:
            where = self.tr("{h} at the head, {t} at the tail").format(h=heads, t=tails)
        return f"{layout_text(heads, tails)}  ({where})"

    # -- the layout ------------------------------------------------------------------------
    def _on_chosen(self, index: int) -> None:
        heads, tails = map(int, self.choice.itemData(index).split("+"))
        self.set_layout(heads, tails)

    def set_layout(self, heads: int, tails: int) -> None:
        """Give the project this layout (one undo step); nothing when it has it already."""
        project = self.document.project
        if project.layout == (heads, tails):
            return
        try:
            changed = with_layout(project, heads, tails)
        except ValueError as exc:
            self._show(str(exc))
            self.refresh()
            return
        self.document.replace(self.reselected(changed), self.tr("Drive layout {layout}").format(
            layout=layout_text(heads, tails)))
        self.layout_changed.emit()

    def reselected(self, project: model.Project) -> model.Project:
        """``project`` (of a new layout) with every drive selected again from the catalog for
        its new share of the power, the user's choices kept: copied drives would keep parts
        chosen for another share, whose chain speeds need not agree. Without a selection (no
        catalog, nothing fits) the drives stay copies, and the message says why."""
        from afc_studio.catalog.repository import CatalogError
        from afc_studio.design.physics import DesignError
        from afc_studio.design.selection import SelectionError, apply_selection
        from afc_studio.design.settle import settle_selection

        ends = {d.end for d in project.drives}
        choices = {p: n for p, n in project.selection_choices.items()
                   if p == "chain" or p.split(".")[0] in ends}
        try:
            settled = settle_selection(project, self._catalog(), choices)
        except (CatalogError, SelectionError, DesignError, ValueError) as exc:
            self._show(self.tr("The drives of the new layout are copies of the old ones: no "
                               "selection ({error})").format(error=exc))
            return project
        self._show(None)
        return apply_selection(project, settled.selection)

    def equal_drives(self) -> None:
        """Every drive the same power: K = heads/tails, equal shares at each end (one undo step)."""
        project = self.document.project
        heads, tails = project.layout
        data = project.model_dump()
        data["design"]["power_ratio_K"] = heads / tails
        for drive in data["drives"]:
            drive["end_share"] = None
        self.document.replace(model.Project.model_validate(data), self.tr("Equal power per drive"))

    def set_design(self, design: Any) -> None:
        """The preliminary design whose power the rows split (None: not computable)."""
        self.design = design
        self._fill_split()
        self._proposal_timer.start()

    def update_proposal(self) -> None:
        """The layout the design's power calls for at the supply, from the catalog's motors."""
        from afc_studio.catalog.repository import CatalogError
        from afc_studio.design.physics import DesignError
        from afc_studio.design.settle import propose

        try:
            self.proposal = None if self.design is None else propose(self.document.project, self._catalog())
        except (CatalogError, DesignError, ValueError) as exc:
            self.proposal = None
            self.proposal_text.setText(self.tr("No layout proposed: {error}").format(error=exc))
        else:
            if self.proposal is not None:
                self.proposal_text.setText(self.tr("Proposed for the power: {layout} ({reason})").format(
                    layout=self.proposal.layout, reason=proposal_reason(self.proposal)))
        own = layout_text(*self.document.project.layout)
        self.apply_proposal_button.setEnabled(self.proposal is not None and self.proposal.layout != own)

    def apply_proposal(self) -> None:
        """The proposed layout, its drives equal (K from the layout), as one undo step."""
        from afc_studio.design.layout import equal_drives_K, parse_layout

        if self.proposal is None:
            return
        heads, tails = parse_layout(self.proposal.layout)
        data = with_layout(self.document.project, heads, tails).model_dump()
        data["design"]["power_ratio_K"] = equal_drives_K((heads, tails))
        self.document.replace(self.reselected(model.Project.model_validate(data)), self.tr(
            "Apply the proposed layout {layout}").format(layout=self.proposal.layout))
        self.layout_changed.emit()

    # -- showing -------------------------------------------------------------------------
    def refresh(self) -> None:
        project = self.document.project
        self.choice.blockSignals(True)
        index = self.choice.findData(layout_text(*project.layout))
        if index < 0:  # a file's layout beyond the offered ones: offered while it is chosen
            self.choice.addItem(self._choice_text(*project.layout), layout_text(*project.layout))
            index = self.choice.count() - 1
        self.choice.setCurrentIndex(index)
        self.choice.blockSignals(False)
        self.names.setText(", ".join(drive_text(n) for n in project.drive_names))
        self.return_sprocket.setVisible(project.layout[1] == 0)
        heads, tails = project.layout
        self.equal_button.setVisible(tails > 0)  # without tail drives K is not used
        if tails:
            self.equal_button.setText(self.tr("Equal power per drive (K = {k})").format(
                k=format_number(heads / tails)))
        shares = project.drive_shares()
        self.equal_button.setEnabled(max(shares) - min(shares) > 1e-9)
        self.table.blockSignals(True)
        self.table.setRowCount(len(project.drives))
        for row, (name, drive) in enumerate(zip(project.drive_names, project.drives, strict=True)):
            self._cell(row, 0, drive_text(name), editable=False)
            for part, col in PART_COLUMNS.items():
                self._picker(row, part, col, getattr(drive, part).name)
            share = "" if drive.end_share is None else format_number(drive.end_share)
            self._cell(row, SHARE_COLUMN, share, editable=True)
        self.table.blockSignals(False)
        self._fill_split()
        self.table.resizeColumnsToContents()
        fit_rows(self.table, scroll_bar=True)

    def _fill_split(self) -> None:
        project = self.document.project
        if self.table.rowCount() != len(project.drives):
            return
        self.table.blockSignals(True)
        powers = drive_powers_kW(project, self.design)
        for row, (share, power) in enumerate(zip(project.drive_shares(), powers, strict=True)):
            self._cell(row, DESIGN_SHARE_COLUMN, f"{100 * share:.1f}", editable=False)
            self._cell(row, DESIGN_POWER_COLUMN, "—" if power != power else f"{power:.0f}",
                       editable=False)
        self.table.blockSignals(False)

    def _cell(self, row: int, col: int, text: str, editable: bool) -> None:
        item = QTableWidgetItem(text)
        if not editable:
            item.setFlags(item.flags() & ~Qt.ItemFlag.ItemIsEditable)
        if col in (DESIGN_SHARE_COLUMN, DESIGN_POWER_COLUMN, SHARE_COLUMN):
            item.setTextAlignment(Qt.AlignmentFlag.AlignRight | Qt.AlignmentFlag.AlignVCenter)
        self.table.setItem(row, col, item)

    def _picker(self, row: int, part: str, col: int, current: str) -> None:
        """A combo of the catalog's parts of this kind, showing the drive's own first."""
        project = self.document.project
        end = project.drives[row].end
        first_at_end = next(k for k, d in enumerate(project.drives) if d.end == end)
        if part == "sprocket" and row != first_at_end:
            self._cell(row, col, QCoreApplication.translate(
                "DriveLayoutEditor", "{name} (same shaft)").format(name=current), editable=False)
            self.table.removeCellWidget(row, col)
            return
        combo = self.table.cellWidget(row, col)
        if not isinstance(combo, QComboBox):
            combo = QComboBox()
            combo.setObjectName(f"drivePart:{row}:{part}")
            combo.setSizeAdjustPolicy(QComboBox.SizeAdjustPolicy.AdjustToContents)
            combo.activated.connect(lambda i, r=row, p=part, c=combo: self._on_picked(r, p, c.itemData(i)))
            self.table.setCellWidget(row, col, combo)
        combo.blockSignals(True)
        combo.clear()
        combo.addItem(current or "—", None)
        combo.setToolTip(self.tr("{name}: this drive's {part} in the project; choose another "
                                 "from the catalog to use it (undoable)").format(
            name=current or "—", part=self.tr(PART_WORDS[part])))
        for record in self._catalog_records(KINDS[part]):
            combo.addItem(record.name, record.name)
        combo.setCurrentIndex(0)
        combo.blockSignals(False)

    def _catalog_records(self, kind: str) -> list[Any]:
        from afc_studio.catalog.repository import CatalogError

        if kind not in self._records:
            try:
                self._records[kind] = self._catalog().list(kind)
            except CatalogError:
                self._records[kind] = []
        return self._records[kind]

    def reload_catalog(self) -> None:
        """The catalog changed: list its parts again."""
        self._records = {}
        self.refresh()

    # -- edits -----------------------------------------------------------------------------
    def _on_picked(self, row: int, part: str, name: str | None) -> None:
        """Put the catalog part ``name`` into the drive of ``row`` (a sprocket: its end's)."""
        if name is None:
            return
        record = next(r for r in self._catalog_records(KINDS[part]) if r.name == name)
        project = self.document.project
        end = project.drives[row].end
        rows = [k for k, d in enumerate(project.drives) if d.end == end] if part == "sprocket" else [row]
        label = drive_text(project.drive_names[row])
        try:
            changed = with_part(project, rows, part, record)
        except ValueError as exc:
            self._show(str(exc))
            self.refresh()
            return
        self._show(None)
        self.document.replace(changed, self.tr("{drive} {part}: {name}").format(
            part=self.tr(PART_WORDS[part]), drive=label, name=name))

    def _on_share_edited(self, item: QTableWidgetItem) -> None:
        """A share typed for one drive: the end's other drives share the rest equally (empty:
        the whole end shares equally), one undo step."""
        if item.column() != SHARE_COLUMN:
            return
        row, text = item.row(), item.text().strip()
        try:
            value = None if not text else float(parse_number(text, False))
            changed = with_end_share(self.document.project, row, value)
        except ValueError as exc:
            self._show(self.tr("Share of its end = {text}: {problem}").format(
                text=repr(text), problem=str(exc)))
            return
        self._show(None)
        label = drive_text(self.document.project.drive_names[row])
        self.document.replace(changed, self.tr("Share of {drive}").format(drive=label))

    def _show(self, message: str | None) -> None:
        self.message.setText(message or "")
        self.message.setVisible(bool(message))


def with_part(project: model.Project, rows: list[int], part: str, record: Any) -> model.Project:
    """``project`` with the catalog ``record`` as the ``part`` of the drives in ``rows``
    (converted as the catalog selection converts it; the loop follows a new sprocket)."""
    from afc_studio.design.selection import DriveSelection, Pick, Selection, apply_selection

    empty = {p: Pick(p, None, "") for p in PART_COLUMNS}
    drives = []  # one per drive of the project (its layout), empty but for the drives in rows
    for k, name in enumerate(project.drive_names):
        picks = dict(empty, **({part: Pick(part, record, "")} if k in rows else {}))
        drives.append(DriveSelection(name, 0.0, chain_speed_m_s=None, speed_error=None, **picks))
    return apply_selection(project, Selection(Pick("chain", None, ""), tuple(drives)))


def with_end_share(project: model.Project, row: int, share: float | None) -> model.Project:
    """``project`` with drive ``row`` taking ``share`` of its end's power and the end's other
    drives the rest in equal parts; ``share`` None: equal shares at that end. Raises
    ValueError for a share that leaves the others nothing (or, alone at its end, is not 1)."""
    end = project.drives[row].end
    at = [k for k, d in enumerate(project.drives) if d.end == end]
    if share is not None and not (0 < share < 1 or (share == 1 and len(at) == 1)):
        raise ValueError("must be between 0 and 1, the end's other drives sharing the rest"
                         if len(at) > 1 else "a drive alone at its end takes all of it (1)")
    data = project.model_dump()
    for k in at:
        rest = None if share is None else (1.0 - share) / max(len(at) - 1, 1)
        data["drives"][k]["end_share"] = share if k == row else rest
    return model.Project.model_validate(data)
