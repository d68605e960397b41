"""The mapping file: which OPC UA node carries which model signal, and how to reach the server.

A mapping is a TOML file (read with :mod:`tomllib`) of a ``[source]`` table and one
``[[signal]]`` table per mapped node::

    [source]
    endpoint = "opc.tcp://10.0.0.5:4840/face/"
    sampling_interval_ms = 10          # the controller's sample period
    publishing_interval_ms = 100       # how often the server sends what it sampled
    security = "Basic256Sha256_SignAndEncrypt"   # or "None", "Basic256Sha256_Sign"
    certificate = "pki/monitor-cert.pem"          # this client's, relative to this file
    private_key = "pki/monitor-key.pem"
    server_certificate = "pki/face-cert.pem"
    user_env = "AFC_OPCUA_USER"        # the NAMES of environment variables …
    password_env = "AFC_OPCUA_PASSWORD"
    keyring_service = "afc-studio-face-7"   # … and/or a keyring service holding the password

    [[signal]]
    node = "ns=2;s=Drives.head.motor_power"
    signal = "head_motor_power"
    unit = "kW"          # the node's unit; converted to the model signal's
    scale = 1.0          # value = node × scale + offset, in ``unit``
    offset = 0.0
    min = 0.0            # a value outside [min, max] (in ``unit``) is flagged, not passed on
    max = 1200.0

A mapping holds no password, secret or token: such a key is refused with a message saying
where the password goes instead. It is validated whole like a project (strict types, no
unknown key, each error naming the field, its value and the allowed range) and read under the
input-file policy (:mod:`afc_studio.files_policy`: a regular UTF-8 file of at most
:data:`MAX_FILE_BYTES`); the files it names must lie in its own folder.
"""

from __future__ import annotations

import json
import math
import os
import re
import tomllib
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Annotated, Any, Literal

from pydantic import Field, ValidationError, model_validator

from afc_studio.atomic import atomic_write_text
from afc_studio.calibrate.targets import UNITS as MEASURED_UNITS
from afc_studio.files_policy import InputError, inside, read_text
from afc_studio.monitor.frames import DRIVE_SIGNALS, TAIL_SIGNALS, signal_unit
from afc_studio.project.fields import StrictData, described
from afc_studio.project.io import format_validation_error

MAX_FILE_BYTES = 1_000_000  # a mapping of a face is a few kilobytes
MAX_SIGNALS = 500
# Units a node may carry: (dimension, factor to the dimension's base unit); the measured
# files' table and the pressures and lengths of the tail tensioner.
UNITS: dict[str, tuple[str, float]] = {
    **MEASURED_UNITS,
    "Pa": ("pressure", 1.0), "kPa": ("pressure", 1e3), "bar": ("pressure", 1e5),
    "MPa": ("pressure", 1e6),
    "m": ("length", 1.0), "mm": ("length", 1e-3), "cm": ("length", 1e-2),
}
SecurityMode = Literal["None", "Basic256Sha256_Sign", "Basic256Sha256_SignAndEncrypt"]
SECURITY_MODES: tuple[SecurityMode, ...] = ("None", "Basic256Sha256_Sign", "Basic256Sha256_SignAndEncrypt")
# Keys that would hold a secret itself; the mapping names where the secret is instead.
_SECRET_KEY = re.compile(r"(pass(word|wd|phrase)?|pwd|secret|token|credential|api_?key)$",
                         re.IGNORECASE)
_ENV_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]{0,127}$")
# OPC UA's string form of a node id: ns=2;s=…, i=85, ns=1;g=<guid>, ns=3;b=<base64>.
_NODE_ID = re.compile(r"^(ns=\d{1,5};)?(i=\d{1,10}|s=.{1,512}|g=[0-9A-Fa-f-]{36}|b=[A-Za-z0-9+/=]{1,1024})$")


class MappingError(ValueError):
    """A mapping file that cannot be used; the message names the file, field, value and range."""

    def __init__(self, message: str, field: str = "") -> None:
        super().__init__(message)
        self.field = field


def conversion(unit: str, to: str, what: str) -> float:
    """The factor taking a value in ``unit`` to ``to`` (both in :data:`UNITS`)."""
    for u in (unit, to):
        if u not in UNITS:
            raise MappingError(f"{what}: unit {u!r} unknown (known: {', '.join(UNITS)})", "unit")
    (dim_a, fa), (dim_b, fb) = UNITS[unit], UNITS[to]
    if dim_a != dim_b:
        raise MappingError(f"{what}: a {dim_a} in {unit} cannot give {to}", "unit")
    return fa / fb


def model_unit(name: str, drives: tuple[str, ...] | None = None) -> str | None:
    """The unit of the measurable model signal ``name`` (:func:`frames.signal_unit`); without
    ``drives`` (no project given) any drive name before a drive signal's suffix is taken."""
    if drives is not None:
        return signal_unit(name, drives)
    if name in TAIL_SIGNALS:
        return TAIL_SIGNALS[name]
    for suffix, unit in DRIVE_SIGNALS.items():
        if name.endswith(f"_{suffix}") and len(name) > len(suffix) + 1:
            return unit
    return None


Interval = Annotated[float, described("ms", "", ge=1, le=60_000)]
Finite = Annotated[float, Field(ge=-1e15, le=1e15, strict=True)]
EnvName = Annotated[str, Field(min_length=1, max_length=128, strict=True)]
RelativeFile = Annotated[str, Field(min_length=1, max_length=1024, strict=True)]


class SourceSettings(StrictData):
    """The ``[source]`` table: where the server is and how to talk to it."""

    endpoint: Annotated[str, Field(min_length=11, max_length=2048, pattern=r"^opc\.tcp://[^\s]+$",
                                   strict=True)]
    sampling_interval_ms: Interval = 10.0
    publishing_interval_ms: Interval = 100.0
    security: SecurityMode = "None"
    certificate: RelativeFile | None = None
    private_key: RelativeFile | None = None
    server_certificate: RelativeFile | None = None
    user_env: EnvName | None = None
    password_env: EnvName | None = None
    keyring_service: Annotated[str, Field(min_length=1, max_length=256, strict=True)] | None = None
    timeout_s: Annotated[float, described("s", "", gt=0, le=600)] = 4.0

    @model_validator(mode="after")
    def _consistent(self) -> SourceSettings:
        for name in ("user_env", "password_env"):
            value = getattr(self, name)
            if value is not None and not _ENV_NAME.match(value):
                # The value is not echoed: it may be the password itself, put in by mistake.
                raise ValueError(f"{name} = (not shown): must be the NAME of an environment "
                                 "variable (letters, digits, _; not starting with a digit), not "
                                 "the value itself")
        secured = self.security != "None"
        files = (self.certificate, self.private_key)
        if secured and None in files:
            raise ValueError(f"security = {json.dumps(self.security)}: needs certificate and "
                             "private_key (this client's, files beside the mapping)")
        if not secured and any(f is not None for f in (*files, self.server_certificate)):
            raise ValueError('certificate = …: security = "None" uses no certificates; set security '
                             'to "Basic256Sha256_Sign" or "Basic256Sha256_SignAndEncrypt", or '
                             "remove the certificate keys")
        if (self.password_env or self.keyring_service) and not self.user_env:
            raise ValueError("user_env: is required when a password is named (password_env or "
                             "keyring_service): the NAME of the environment variable holding the user")
        return self


class SignalMapping(StrictData):
    """One ``[[signal]]`` table: a node and the model signal it measures."""

    node: Annotated[str, Field(min_length=3, max_length=1100, strict=True)]
    signal: Annotated[str, Field(min_length=1, max_length=128, pattern=r"^[a-z][a-z0-9_]*$",
                                 strict=True)]
    unit: Annotated[str, Field(min_length=1, max_length=16, strict=True)]
    scale: Annotated[float, Field(ge=-1e9, le=1e9, strict=True)] = 1.0
    offset: Finite = 0.0
    min: Finite | None = None
    max: Finite | None = None

    @model_validator(mode="after")
    def _consistent(self) -> SignalMapping:
        if not _NODE_ID.match(self.node):
            raise ValueError(f"node = {json.dumps(self.node[:60])}: not an OPC UA node id; write "
                             'it as "ns=2;s=Drives.head.motor_power" (or i=, g=, b= forms)')
        if self.scale == 0:
            raise ValueError("scale = 0: must not be 0 (every value would read 0)")
        if self.unit not in UNITS:
            raise ValueError(f"unit = {json.dumps(self.unit)}: unknown; known: {', '.join(UNITS)}")
        if self.min is not None and self.max is not None and not self.min < self.max:
            raise ValueError(f"min = {self.min:g}: must be below max = {self.max:g}")
        return self


class MonitorMapping(StrictData):
    """A whole mapping file. ``base_dir`` (not in the file) is its folder, where the
    certificate files it names lie."""

    source: SourceSettings
    signal: Annotated[list[SignalMapping], Field(min_length=1, max_length=MAX_SIGNALS)]

    @model_validator(mode="after")
    def _distinct(self) -> MonitorMapping:
        for what in ("signal", "node"):
            seen: set[str] = set()
            for k, item in enumerate(self.signal):
                value = getattr(item, what)
                if value in seen:
                    raise ValueError(f"signal[{k}].{what} = {json.dumps(value[:60])}: mapped twice; "
                                     f"each {what} appears once")
                seen.add(value)
        return self


def settings_file(source: SourceSettings, base_dir: str | os.PathLike[str], key: str) -> Path | None:
    """The file ``source.key`` names (certificate, private_key, server_certificate), resolved
    inside ``base_dir`` (the mapping file's folder); :class:`MappingError` when it leads out."""
    named = getattr(source, key)
    if named is None:
        return None
    try:
        return inside(Path(base_dir), named, f"source.{key}")
    except InputError as exc:
        raise MappingError(str(exc).replace("project", "mapping"), f"source.{key}") from None


@dataclass(frozen=True)
class Mapping:
    """A validated mapping and the folder of its file (``base_dir``, for the files it names)."""

    settings: MonitorMapping
    base_dir: Path

    @property
    def source(self) -> SourceSettings:
        return self.settings.source

    @property
    def signals(self) -> list[SignalMapping]:
        return self.settings.signal

    def file(self, key: str) -> Path | None:
        """The file ``[source].key`` names (certificate, private_key, server_certificate),
        resolved inside :attr:`base_dir`; :class:`MappingError` when it leads out of it."""
        return settings_file(self.source, self.base_dir, key)

    def factor(self, item: SignalMapping, drives: tuple[str, ...] | None = None) -> float:
        """The factor taking ``item``'s value (in its ``unit``) to its model signal's unit."""
        to = model_unit(item.signal, drives)
        if to is None:
            raise MappingError(f"signal {item.signal!r}: not a signal the face measures", "signal")
        return conversion(item.unit, to, f"signal {item.signal!r} ({item.node})")


def _secret_keys(data: Any, where: str = "") -> Iterable[str]:
    """The places of keys in ``data`` (TOML tables and arrays) that would hold a secret."""
    if isinstance(data, dict):
        for key, value in data.items():
            place = f"{where}.{key}" if where else str(key)
            if _SECRET_KEY.search(str(key)):
                yield place
            yield from _secret_keys(value, place)
    elif isinstance(data, list):
        for k, value in enumerate(data):
            yield from _secret_keys(value, f"{where}[{k}]")


def mapping_from_dict(data: Any, source: str = "mapping", base_dir: str | os.PathLike[str] = ".",
                      drives: tuple[str, ...] | None = None) -> Mapping:
    """Validate a mapping's TOML data; with ``drives`` (the project's drive names) every
    signal must be one the project's face measures. Raises :class:`MappingError`."""
    if not isinstance(data, dict):
        raise MappingError(f"{source}: a mapping is a TOML document of tables")
    for place in _secret_keys(data):
        raise MappingError(
            f"{source}: {place}: a mapping file holds no password, secret or token (it would sit "
            "in plain text on disk); name the environment variable that holds it "
            '(password_env = "AFC_OPCUA_PASSWORD") or a keyring service (keyring_service = '
            '"afc-studio-face")', place)
    try:
        settings = MonitorMapping.model_validate(data)
    except ValidationError as exc:
        lines = format_validation_error(exc, MonitorMapping).splitlines() or [""]
        raise MappingError("\n".join(f"{source}: {line}" for line in lines)) from None
    mapping = Mapping(settings, Path(base_dir))
    for k, item in enumerate(settings.signal):
        if model_unit(item.signal, drives) is None:
            known = (f"the project's drives are {', '.join(drives)}" if drives is not None
                     else "a drive's name then one of " + ", ".join(DRIVE_SIGNALS))
            raise MappingError(
                f"{source}: signal[{k}].signal = {json.dumps(item.signal)}: not a signal the face "
                f"measures ({known}; or {', '.join(TAIL_SIGNALS)})", f"signal[{k}].signal")
        try:
            mapping.factor(item, drives)
        except MappingError as exc:
            raise MappingError(f"{source}: signal[{k}].unit = {json.dumps(item.unit)}: {exc}",
                               f"signal[{k}].unit") from None
    for key in ("certificate", "private_key", "server_certificate"):
        try:
            mapping.file(key)
        except MappingError as exc:
            raise MappingError(f"{source}: {exc}", exc.field) from None
    return mapping


def load_mapping(path: str | os.PathLike[str], drives: tuple[str, ...] | None = None) -> Mapping:
    """Read and validate the mapping file ``path`` (see the module); ``drives``: the project's
    drive names, to check the signals against. Raises :class:`MappingError`."""
    path = Path(path)
    try:
        text = read_text(path, "a mapping file", MAX_FILE_BYTES)
    except InputError as exc:
        raise MappingError(str(exc)) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        raise MappingError(f"{path}: not a TOML file: {exc}") from None
    return mapping_from_dict(data, str(path), path.parent, drives)


def _toml_value(value: Any) -> str:
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=True)  # a JSON string is a TOML basic string
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float) and math.isfinite(value):
        return repr(value)
    if isinstance(value, int):
        return str(value)
    raise TypeError(f"no TOML form for {value!r}")


def mapping_to_toml(settings: MonitorMapping) -> str:
    """The text of a mapping file (the keys of :class:`MonitorMapping`, unset ones left out)."""
    lines = ["# AFC Studio monitor: OPC UA nodes → model signals (see docs/monitor.md)",
             "# No password here: user_env / password_env name environment variables.", "",
             "[source]"]
    lines += [f"{key} = {_toml_value(value)}"
              for key, value in settings.source.model_dump().items() if value is not None]
    for item in settings.signal:
        lines += ["", "[[signal]]"]
        lines += [f"{key} = {_toml_value(value)}"
                  for key, value in item.model_dump().items() if value is not None]
    return "\n".join(lines) + "\n"


def write_mapping(settings: MonitorMapping, path: str | os.PathLike[str]) -> None:
    """Write a mapping file atomically; it reads back as ``settings`` (checked before
    writing, with ``path``'s folder as the one its files lie in)."""
    path = Path(path)
    text = mapping_to_toml(settings)
    mapping_from_dict(tomllib.loads(text), str(path), path.parent)
    atomic_write_text(path, text)
