"""A replay server: a recorded run published over OPC UA as a face's controller would.

:class:`ReplayServer` reads a recording with :class:`~afc_studio.monitor.replay.ReplaySource`
and publishes each of its signals as a Double variable in the namespace :data:`NAMESPACE_URI`:
``Objects/Drives/<drive>/<quantity>`` (``Drives/head/motor_power`` for ``head_motor_power``) and
``Objects/Tensioner/<quantity>`` (``Tensioner/cylinder_pressure``), string node ids
``Drives.head.motor_power``. Every variable carries the properties ``EngineeringUnits`` (UNECE
code of the model unit) and ``EURange`` (the recorded range). A sample's ``SourceTimestamp`` is
the server's start on the wall clock plus its recorded time, and the samples are written at
real time × ``speed``. For tests and demonstrations: the monitor's client cannot tell it from a
face.

Security is none by default; with a certificate and private key the server offers
Basic256Sha256 Sign and SignAndEncrypt only (no open endpoint) and admits only the client
certificates it is told to trust. With ``credentials`` (user, password: the command line takes
them from the environment) it admits only that user. :func:`write_client_mapping` writes the
mapping file a client needs; :func:`make_certificate` makes a self-signed certificate and key.
"""

from __future__ import annotations

import asyncio
import contextlib
import datetime
import hmac
import logging
import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any, cast

from afc_studio.atomic import atomic_output, commit, temporary_beside
from afc_studio.files_policy import InputError, read_bytes
from afc_studio.monitor.frames import DRIVE_SIGNALS, TAIL_SIGNALS, Frame
from afc_studio.monitor.mapping import (
    MappingError,
    MonitorMapping,
    SecurityMode,
    SignalMapping,
    SourceSettings,
    write_mapping,
)
from afc_studio.monitor.replay import ReplaySource

NAMESPACE_URI = "urn:afc-studio:face"
DEFAULT_ENDPOINT = "opc.tcp://127.0.0.1:4840/afc-studio/"
MAX_CERTIFICATE_BYTES = 1_000_000  # a certificate or key is a few kilobytes
# UNECE Recommendation 20 codes of the model units (OPC UA Part 8: EUInformation.UnitId).
UNECE_CODES = {"kW": "KWT", "r/min": "RPM", "N·m": "NU", "A": "AMP", "1": "C62", "bar": "BAR",
               "m": "MTR"}
UNECE_NAMESPACE = "http://www.opcfoundation.org/UA/units/un/cefact"
_log = logging.getLogger(__name__)


class ServerError(ValueError):
    """A replay server that cannot be set up; the message says what and why."""


def node_path(signal: str, drives: Sequence[str] | None = None) -> tuple[str, ...]:
    """Where ``signal`` sits under Objects: ``("Drives", "head", "motor_power")`` or
    ``("Tensioner", "cylinder_pressure")``; ``drives``: the drive names, when known."""
    if signal in TAIL_SIGNALS:
        return ("Tensioner", signal.removeprefix("tail_"))
    for suffix in sorted(DRIVE_SIGNALS, key=len, reverse=True):
        drive = signal.removesuffix(f"_{suffix}")
        if drive != signal and drive and (drives is None or drive in drives):
            return ("Drives", drive, suffix)
    raise ServerError(f"signal {signal!r}: not a signal the face measures")


def unit_id(code: str) -> int:
    """The EUInformation UnitId of a UNECE code (its characters, 8 bits each)."""
    value = 0
    for char in code:
        value = (value << 8) | ord(char)
    return value


def certificate_uri(certificate: bytes) -> str | None:
    """The application URI in a certificate's subject alternative names (PEM or DER)."""
    from cryptography import x509

    cert = (x509.load_pem_x509_certificate(certificate) if certificate.lstrip().startswith(b"-----")
            else x509.load_der_x509_certificate(certificate))
    try:
        names = cert.extensions.get_extension_for_class(x509.SubjectAlternativeName).value
    except x509.ExtensionNotFound:
        return None
    uris = names.get_values_for_type(x509.UniformResourceIdentifier)
    return uris[0] if uris else None


def read_security_file(path: str | os.PathLike[str], what: str) -> bytes:
    """A certificate or key file under the input policy (regular, ≤ 1 MB); ServerError if not."""
    try:
        return read_bytes(path, what, MAX_CERTIFICATE_BYTES)
    except InputError as exc:
        raise ServerError(str(exc)) from None


def _der(certificate: bytes) -> bytes:
    from cryptography import x509
    from cryptography.hazmat.primitives.serialization import Encoding

    if certificate.lstrip().startswith(b"-----"):
        return x509.load_pem_x509_certificate(certificate).public_bytes(Encoding.DER)
    return certificate


def _node_id(text: str, index: int) -> Any:
    """The string node id ``text`` in namespace ``index``."""
    from asyncua import ua

    return ua.NodeId(ua.String(text), ua.Int16(index))


def file_format(path: str | os.PathLike[str]) -> str:
    """``"pem"`` or ``"der"`` (asyncua's name of a certificate's or key's format), by suffix."""
    return "pem" if str(path).lower().endswith(".pem") else "der"


def quiet_debug_log() -> None:
    """Keep asyncua's loggers at INFO at least: at DEBUG they log every request whole, the
    password of a session's activation included (in plain text, even on an encrypted channel)."""
    logger = logging.getLogger("asyncua")
    if logger.getEffectiveLevel() < logging.INFO:
        logger.setLevel(logging.INFO)


class ReplayServer:
    """An OPC UA server replaying ``recording`` (see the module).

    ``endpoint``: ``opc.tcp://host:port/path/`` to listen on; ``speed``, ``start_s``,
    ``drives``: as for :class:`ReplaySource`; ``loop``: start the recording again when it
    ends; ``certificate``/``private_key``: the server's (PEM or DER files) with ``trusted``,
    the client certificates admitted; ``credentials``: (user, password) a client must give."""

    def __init__(self, recording: str | os.PathLike[str], endpoint: str = DEFAULT_ENDPOINT, *,
                 speed: float = 1.0, start_s: float = 0.0, drives: tuple[str, ...] | None = None,
                 loop: bool = False, certificate: str | os.PathLike[str] | None = None,
                 private_key: str | os.PathLike[str] | None = None,
                 trusted: Sequence[str | os.PathLike[str]] = (),
                 credentials: tuple[str, str] | None = None) -> None:
        if not endpoint.startswith("opc.tcp://"):
            raise ServerError(f"endpoint = {endpoint!r}: must start with opc.tcp://")
        if (certificate is None) != (private_key is None):
            raise ServerError("a secured server needs both its certificate and its private key")
        if certificate is not None and not trusted:
            raise ServerError("a secured server needs the client certificates it trusts (--trust): "
                              "without them it admits no client")
        self.recording = Path(recording)
        self.endpoint = endpoint
        self.speed, self.start_s, self.drives, self.loop = speed, start_s, drives, loop
        self.certificate = None if certificate is None else Path(certificate)
        self.private_key = None if private_key is None else Path(private_key)
        self._trusted = [_der(read_security_file(p, "a certificate")) for p in trusted]
        self._credentials = credentials
        self._replay = self._source()  # checks the recording now, before anything listens
        self.signals = self._replay.signals
        self.units = dict(self._replay.units)
        self.node_ids: dict[str, str] = {}  # signal → node id text, once started
        self.samples = 0  # samples published
        self._server: Any = None
        self.listening = False
        self._nodes: dict[str, Any] = {}
        self._stopped = asyncio.Event()

    def _source(self) -> ReplaySource:
        return ReplaySource(self.recording, self.speed, start_s=self.start_s, drives=self.drives)

    @property
    def secured(self) -> bool:
        return self.certificate is not None

    async def start(self) -> None:
        """Listen on the endpoint (the address space built first, if :meth:`prepare` was not
        called)."""
        if self._server is None:
            await self.prepare()
        assert self._server is not None
        await self._server.start()
        self.listening = True

    async def prepare(self) -> None:
        """Build the server and its address space without listening yet (OPC UA's standard
        address space takes a second or two to load: a restart can prepare it beforehand)."""
        from asyncua import ua
        from asyncua.server.server import Server
        from asyncua.server.user_managers import UserManager

        credentials = self._credentials
        if credentials is not None:
            quiet_debug_log()

        class _Users(UserManager):
            """Admits the one user of ``credentials`` (compared in constant time)."""

            def get_user(self, iserver: Any, username: str | None = None,
                         password: str | None = None, certificate: Any = None) -> Any:
                from asyncua.crypto.permission_rules import User, UserRole

                if credentials is None:
                    return User(role=UserRole.User)
                user_ok = hmac.compare_digest((username or "").encode(), credentials[0].encode())
                password_ok = hmac.compare_digest((password or "").encode(), credentials[1].encode())
                return User(role=UserRole.User) if user_ok and password_ok else None

        server = Server(user_manager=_Users())
        await server.init()
        server.set_endpoint(self.endpoint)
        server.set_server_name("AFC Studio replay of " + self.recording.name)
        if self.secured:
            assert self.certificate is not None and self.private_key is not None
            cert = read_security_file(self.certificate, "a certificate")
            key = read_security_file(self.private_key, "a private key")
            await server.load_certificate(cert, file_format(self.certificate))
            await server.load_private_key(key, None, file_format(self.private_key))
            if uri := certificate_uri(cert):
                await server.set_application_uri(uri)
            server.set_security_policy([ua.SecurityPolicyType.Basic256Sha256_SignAndEncrypt,
                                        ua.SecurityPolicyType.Basic256Sha256_Sign])
            server.set_certificate_validator(self._validate_client)
        else:
            server.set_security_policy([ua.SecurityPolicyType.NoSecurity])
        if credentials is not None:
            server.set_identity_tokens([ua.UserNameIdentityToken])
        else:
            server.set_identity_tokens([ua.AnonymousIdentityToken])
        index = await server.register_namespace(NAMESPACE_URI)
        await self._build(server, index)
        self._server = server

    async def _validate_client(self, certificate: Any, description: Any) -> None:
        """Admit a client whose certificate is one of the trusted (byte for byte)."""
        from asyncua.common.utils import ServiceError
        from asyncua.ua.status_codes import StatusCodes
        from cryptography.hazmat.primitives.serialization import Encoding

        der = certificate.public_bytes(Encoding.DER)
        if not any(hmac.compare_digest(der, trusted) for trusted in self._trusted):
            _log.warning("refused a client certificate not among the trusted (%s)",
                         certificate.subject.rfc4514_string())
            raise ServiceError(StatusCodes.BadCertificateUntrusted)

    async def _build(self, server: Any, index: int) -> None:
        """The folders and variables of the recording's signals."""
        from asyncua import ua
        from asyncua.ua.status_codes import StatusCodes

        ranges = self._ranges()
        folders: dict[tuple[str, ...], Any] = {}
        for signal in self.signals:
            path = node_path(signal, self.drives)
            parent = server.nodes.objects
            for depth in range(1, len(path)):
                key = path[:depth]
                if key not in folders:
                    folders[key] = await parent.add_folder(_node_id(".".join(key), index),
                                                           ua.QualifiedName(key[-1], index))
                parent = folders[key]
            text = ".".join(path)
            node = await parent.add_variable(_node_id(text, index), ua.QualifiedName(path[-1], index),
                                             ua.Variant(math.nan, ua.VariantType.Double),
                                             ua.VariantType.Double)
            unit = self.units[signal]
            info = ua.EUInformation(NamespaceUri=UNECE_NAMESPACE,
                                    UnitId=unit_id(UNECE_CODES.get(unit, "C62")),
                                    DisplayName=ua.LocalizedText(unit), Description=ua.LocalizedText(unit))
            # The standard properties' browse names are OPC UA's own (namespace 0).
            await node.add_property(_node_id(f"{text}.EngineeringUnits", index),
                                    ua.QualifiedName("EngineeringUnits", 0), info)
            low, high = ranges[signal]
            await node.add_property(_node_id(f"{text}.EURange", index),
                                    ua.QualifiedName("EURange", 0), ua.Range(Low=low, High=high))
            # No sample yet: a client subscribing now learns so, not a made-up value.
            await server.write_attribute_value(node.nodeid, ua.DataValue(
                ua.Variant(math.nan, ua.VariantType.Double),
                StatusCode=ua.StatusCode(ua.UInt32(StatusCodes.BadWaitingForInitialData))))
            self._nodes[signal] = node
            self.node_ids[signal] = f"ns={index};s={text}"

    def _ranges(self) -> dict[str, tuple[float, float]]:
        """(lowest, highest) recorded value of each signal (model units; NaN left out)."""
        import numpy as np

        low = dict.fromkeys(self.signals, math.inf)
        high = dict.fromkeys(self.signals, -math.inf)
        for _time, columns in self._replay.blocks():
            for signal, values in columns.items():
                finite = values[np.isfinite(values)]
                if len(finite):
                    low[signal] = min(low[signal], float(finite.min()))
                    high[signal] = max(high[signal], float(finite.max()))
        return {s: (low[s], high[s]) if low[s] <= high[s] else (0.0, 0.0) for s in self.signals}

    async def run(self) -> int:
        """Publish the recording (again and again with ``loop``) until it ends or
        :meth:`stop`; returns the samples published. Starts the server if not started."""
        if not self.listening:
            await self.start()
        start = datetime.datetime.now(datetime.UTC)
        replay = self._replay
        while not self._stopped.is_set():
            last = 0.0
            async for item in replay.frames():
                if self._stopped.is_set():
                    break
                if isinstance(item, Frame):
                    await self._publish(start, item)
                    last = item.time_s
            await replay.close()
            if not self.loop or self._stopped.is_set():
                break
            # The next pass goes on from the end of this one on the wall clock: the time
            # stamps keep rising, one sample interval apart.
            start += datetime.timedelta(seconds=last + (replay.interval_s or 0.0))
            replay = self._replay = self._source()
        return self.samples

    async def _publish(self, start: datetime.datetime, frame: Frame) -> None:
        from asyncua import ua

        stamp = start + datetime.timedelta(seconds=frame.time_s)
        now = datetime.datetime.now(datetime.UTC)
        for signal, node in self._nodes.items():
            # A value the recording does not have (NaN) is published as NaN, as a controller
            # passes on a failed sensor's reading; the client flags it.
            value = frame.values.get(signal, math.nan)
            await self._server.write_attribute_value(node.nodeid, ua.DataValue(
                ua.Variant(value, ua.VariantType.Double), SourceTimestamp=cast(ua.DateTime, stamp),
                ServerTimestamp=cast(ua.DateTime, now)))
        self.samples += 1

    async def stop(self) -> None:
        """Stop publishing and listening (the clients' connections close)."""
        self._stopped.set()
        if self._server is not None:
            server, self._server, self.listening = self._server, None, False
            with contextlib.suppress(Exception):  # already half down: nothing left to free
                await server.stop()
        await self._replay.close()

    async def __aenter__(self) -> ReplayServer:
        await self.start()
        return self

    async def __aexit__(self, *exc: object) -> None:
        await self.stop()

    def client_mapping(self, base_dir: str | os.PathLike[str], *,
                       security: SecurityMode = "Basic256Sha256_SignAndEncrypt",
                       client_certificate: str | os.PathLike[str] | None = None,
                       client_key: str | os.PathLike[str] | None = None,
                       user_env: str | None = None, password_env: str | None = None,
                       endpoint: str | None = None) -> MonitorMapping:
        """The mapping a client needs for this server (started: the node ids are known), its
        files given relative to ``base_dir`` (the mapping file's folder)."""
        if not self.node_ids:
            raise ServerError("the server is not started: its node ids are not known yet")
        base = Path(base_dir).resolve()

        def relative(path: str | os.PathLike[str] | None) -> str | None:
            if path is None:
                return None
            full = Path(path).resolve()
            if base not in full.parents:
                raise ServerError(f"{path}: must lie in the mapping file's folder {base} (a "
                                  "mapping names its files relative to itself)")
            return full.relative_to(base).as_posix()

        secured = self.secured
        source = SourceSettings(
            endpoint=endpoint or self.endpoint,
            # The recording's interval: the time stamps, which the client's clock checks,
            # are recorded time whatever the speed.
            sampling_interval_ms=max(1.0, round(1000.0 * (self._replay.interval_s or 0.01), 3)),
            publishing_interval_ms=100.0,
            security=security if secured else "None",
            certificate=relative(client_certificate) if secured else None,
            private_key=relative(client_key) if secured else None,
            server_certificate=relative(self.certificate) if secured else None,
            user_env=user_env, password_env=password_env)
        signals = [SignalMapping(node=self.node_ids[s], signal=s, unit=self.units[s])
                   for s in self.signals]
        return MonitorMapping(source=source, signal=signals)


def write_client_mapping(server: ReplayServer, path: str | os.PathLike[str], **options: Any) -> None:
    """Write the mapping file of :meth:`ReplayServer.client_mapping` to ``path`` (atomically);
    ``options`` as that method's. Names environment variables, never holds a password."""
    path = Path(path)
    try:
        write_mapping(server.client_mapping(path.parent, **options), path)
    except MappingError as exc:
        raise ServerError(str(exc)) from None


def name_problem(name: str) -> str:
    """Why ``name`` cannot name a certificate's files and URI; empty when it can."""
    if not name or not all(c.isascii() and (c.isalnum() or c in "-_.") for c in name) \
            or name.startswith(".") or len(name) > 64:
        return f"name = {name!r}: 1 to 64 letters, digits, '-', '_' and '.' (not first)"
    return ""


def make_certificate(directory: str | os.PathLike[str], name: str, *,
                     hostnames: Sequence[str] = ("localhost",), days: int = 365) -> tuple[Path, Path]:
    """A self-signed certificate and private key for an OPC UA application ``name`` (client
    or server: both uses are in it), its URI ``urn:afc-studio:NAME``: written atomically as
    ``DIR/NAME-cert.pem`` and ``DIR/NAME-key.pem`` (mode 0600). Returns (certificate, key)."""
    import ipaddress

    from asyncua.crypto.cert_gen import (
        dump_private_key_as_pem,
        generate_private_key,
        generate_self_signed_app_certificate,
    )
    from cryptography import x509
    from cryptography.hazmat.primitives.serialization import Encoding
    from cryptography.x509.oid import ExtendedKeyUsageOID

    if problem := name_problem(name):
        raise ServerError(problem)
    folder = Path(directory)
    folder.mkdir(parents=True, exist_ok=True)
    alternative: list[x509.GeneralName] = [x509.UniformResourceIdentifier(f"urn:afc-studio:{name}")]
    for host in hostnames:
        alternative.append(x509.DNSName(host))
    alternative.append(x509.IPAddress(ipaddress.ip_address("127.0.0.1")))
    key = generate_private_key()
    cert = generate_self_signed_app_certificate(
        key, name, {}, alternative, [ExtendedKeyUsageOID.CLIENT_AUTH, ExtendedKeyUsageOID.SERVER_AUTH],
        days=days)
    cert_path, key_path = folder / f"{name}-cert.pem", folder / f"{name}-key.pem"
    _write_private(key_path, dump_private_key_as_pem(key))
    with atomic_output(cert_path) as tmp:
        tmp.write_bytes(cert.public_bytes(Encoding.PEM))
    return cert_path, key_path


def _write_private(path: Path, data: bytes) -> None:
    """Write ``data`` atomically, readable by its owner only (0600) at every moment."""
    tmp = temporary_beside(path)  # mkstemp: 0600 from the start
    try:
        tmp.write_bytes(data)
        # commit() gives the new file the old one's mode: make that 0600 first.
        fd = os.open(path, os.O_WRONLY | os.O_CREAT, 0o600)
        os.close(fd)
        os.chmod(path, 0o600)
        commit(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
    os.chmod(path, 0o600)
