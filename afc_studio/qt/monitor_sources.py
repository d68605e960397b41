"""The sources the Monitor page can watch, made from the user's choice in one place.

:func:`make_source` turns a :class:`SourceChoice` (OPC UA: a mapping file and an endpoint;
replay: a recorded file and a speed) into a :class:`~afc_studio.monitor.frames.Source`: an
:class:`~afc_studio.monitor.opcua.OpcUaSource` on the mapping
(:func:`~afc_studio.monitor.mapping.load_mapping`, checked against the project's drives), or
a :class:`~afc_studio.monitor.replay.ReplaySource`. It runs on the session's thread (a large
recording is read whole, a mapping's files are checked), so the GUI stays responsive; what it
raises names the file or setting, and the page shows it.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from pathlib import Path
from typing import Literal

from pydantic import ValidationError

from afc_studio.monitor.frames import Source
from afc_studio.monitor.mapping import MappingError, SourceSettings, load_mapping
from afc_studio.monitor.opcua import OpcUaSource
from afc_studio.monitor.replay import ReplaySource
from afc_studio.project.io import format_validation_error
from afc_studio.project.model import Project

OPCUA: Literal["opcua"] = "opcua"
REPLAY: Literal["replay"] = "replay"


@dataclass(frozen=True)
class SourceChoice:
    """What the user chose on the Connect panel: ``kind`` (:data:`OPCUA` or :data:`REPLAY`);
    for OPC UA the ``mapping`` file and the ``endpoint`` (empty: the mapping's own); for a
    replay the recorded ``file`` and the ``speed`` (× real time; 0: as fast as it is taken)."""

    kind: Literal["opcua", "replay"]
    mapping: Path | None = None
    endpoint: str = ""
    file: Path | None = None
    speed: float = 1.0

    def describe(self) -> str:
        """Where the data come from, for the recording's origin (plain text)."""
        if self.kind == OPCUA:
            return f"OPC UA {self.endpoint or '(the mapping endpoint)'}, mapping {self.mapping}"
        return f"replay of {self.file} at x{self.speed:g}"


def make_source(choice: SourceChoice, project: Project) -> Source:
    """The source ``choice`` names, checked against ``project``'s drives. Raises ValueError
    (a :class:`~afc_studio.monitor.mapping.MappingError`, a
    :class:`~afc_studio.monitor.replay.ReplayError`) naming the file or setting."""
    drives = tuple(project.drive_names)
    if choice.kind == OPCUA:
        if choice.mapping is None:
            raise ValueError("Mapping file: choose the TOML file that maps the server's nodes")
        mapping = load_mapping(choice.mapping, drives)
        if choice.endpoint:  # the page's field overrides the mapping's endpoint, checked alike
            try:
                source = SourceSettings.model_validate(
                    {**mapping.source.model_dump(), "endpoint": choice.endpoint})
            except ValidationError as exc:
                problem = format_validation_error(exc, SourceSettings)
                raise MappingError(f"Endpoint URL: {problem}", "source.endpoint") from None
            mapping = replace(mapping, settings=mapping.settings.model_copy(update={"source": source}))
        return OpcUaSource(mapping, drives=drives)
    if choice.file is None:
        raise ValueError("Recording: choose a CSV, .xlsx or result store (.h5) file")
    return ReplaySource(choice.file, choice.speed, drives=drives)
