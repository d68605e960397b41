"""File ▸ Project properties…: the project's name and metadata for the report's title page."""

from __future__ import annotations

from PySide6.QtWidgets import QDialog, QDialogButtonBox, QVBoxLayout, QWidget

from afc_studio.project import model
from afc_studio.qt.document import ProjectDocument
from afc_studio.qt.forms import ModelForm


class ProjectPropertiesDialog(QDialog):
    """Edits apply as they are typed (each one an undo step); Close closes."""

    def __init__(self, document: ProjectDocument, parent: QWidget | None = None) -> None:
        super().__init__(parent)
        self.setObjectName("projectProperties")
        self.setWindowTitle(self.tr("Project properties"))
        layout = QVBoxLayout(self)
        layout.addWidget(ModelForm(self.tr("Project"), document, (), model.Project, fields=("name",),
                                   labels={"name": self.tr("Project name")}))
        self.info_form = ModelForm(self.tr("For the report's title page"), document, ("info",),
                                   model.ProjectInfo)
        layout.addWidget(self.info_form)
        buttons = QDialogButtonBox(QDialogButtonBox.StandardButton.Close)
        buttons.rejected.connect(self.reject)
        layout.addWidget(buttons)
        self.resize(460, self.sizeHint().height())
