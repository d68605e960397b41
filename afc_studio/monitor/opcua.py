"""The face's controller as a source: an OPC UA client subscribed to the mapped nodes.

:class:`OpcUaSource` connects as its mapping (:mod:`afc_studio.monitor.mapping`) says: the
endpoint, the security mode with this client's certificate and key (and the server's, to pin
it), the user from an environment variable and the password from another or from the system
keyring. It checks that every mapped node exists and holds a number, then subscribes to all
of them at the mapping's sampling interval. Each monitored item asks the server to keep a
queue of samples long enough for a publishing interval several times over, and to report
every new time stamp (``StatusValueTimestamp``, not only changed values): at 100 Hz and a
publishing interval of 100 ms, ten samples of each node come in each publish, none lost.

Samples are grouped into frames by their ``SourceTimestamp`` (the controller's time of the
sample; frame time = seconds since the first one), converted and checked by the mapping (a NaN,
a value out of range, or a bad status code is named in ``Frame.flags``). A lost connection is
retried with exponential back-off (:data:`BACKOFF_S`), the nodes checked and subscribed again;
when samples flow again a :class:`~afc_studio.monitor.frames.Gap` covers the outage, with its
reason. The clock checks of :class:`~afc_studio.monitor.stream.Clock` give gaps for time stamps
that jump. :attr:`OpcUaSource.status` says at any moment whether the source is connected or
reconnecting, how many attempts it made and the last error (a GUI shows it).

:func:`browse` connects the same way (the same security and credentials) and lists the
server's numeric variables under Objects, with their units and ranges; :func:`suggest`
proposes mappings for those whose browse path names a model signal (the mapping editor's).

No password or secret is logged or kept beyond the client that needs it.
"""

from __future__ import annotations

import asyncio
import contextlib
import datetime
import logging
import math
import os
import re
import time
from collections.abc import AsyncIterator, Callable, Coroutine, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Literal

from afc_studio.monitor.frames import TAIL_SIGNALS, Frame, Gap, signal_unit
from afc_studio.monitor.mapping import UNITS, MappingError, SignalMapping, SourceSettings, settings_file
from afc_studio.monitor.mapping import Mapping as MonitorMapping
from afc_studio.monitor.server import (
    ServerError,
    certificate_uri,
    file_format,
    quiet_debug_log,
    read_security_file,
)
from afc_studio.monitor.stream import Channel, Clock, Conditioner

BACKOFF_S = (0.5, 10.0)  # the first retry after 0.5 s, doubling up to 10 s between attempts
# Samples a node's queue on the server holds: this many publishing intervals' worth, and at
# least QUEUE_S of them, so that a monitor busy for a moment (a jam's first search, a loaded
# machine) loses nothing; the server keeps them, a few kB a node.
QUEUE_PUBLISHES = 4
QUEUE_S = 5.0
MAX_QUEUE = 10_000
# A sample whose fellows (same time stamp, other nodes) have not all come within this many
# publishing intervals, and at least FLUSH_S, is passed on with what it has (a node the server
# updates less often). Not less than a second: a loaded server or client may take that long to
# send or read the rest of a sample split over two publishes, which passed on early would come
# back as a sample of its own, out of order.
FLUSH_PUBLISHES = 3
FLUSH_S = 1.0
# A node's value for a stamp passed on without it comes later still: it is dropped (the frame
# went without it), not passed on as a sample of its own, out of order (a false clock jump).
# The stamps passed on incomplete are remembered this many deep.
LATE_KEPT = 1000
EVENT_QUEUE = 1_000_000  # the client's buffer of notifications: minutes at 100 Hz × 10 nodes
_log = logging.getLogger(__name__)

State = Literal["connecting", "connected", "reconnecting", "closed"]
FileOf = Callable[[str], Path | None]  # a [source] key (certificate, …) → the file it names
# A browse's bounds: levels below Objects, nodes looked at, and the time it may take (s).
BROWSE_DEPTH = 8
BROWSE_LIMIT = 5000
BROWSE_TIMEOUT_S = 30.0
BROWSE_BATCH = 200  # nodes per Read request (servers cap a request's size; 200 is well below)


class OpcUaError(ValueError):
    """The server cannot be used as mapped: the message says which node, setting or refusal."""


@dataclass(frozen=True)
class SourceStatus:
    """What the source is doing (for a status line): ``state``; reconnect ``attempts`` since
    the connection was lost; the ``last_error`` met; ``since`` (time.time() of the change);
    the ``frames`` and ``gaps`` passed on, and the ``late`` node values dropped (they came
    after their sample had been passed on without them)."""

    state: State = "connecting"
    attempts: int = 0
    last_error: str = ""
    since: float = 0.0
    frames: int = 0
    gaps: int = 0
    late: int = 0


class OpcUaSource:
    """The mapped nodes of an OPC UA server as a :class:`~afc_studio.monitor.frames.Source`.

    ``mapping``: a loaded mapping; ``drives``: the project's drive names (the units are
    those of its signals); ``environ``: where the environment variables named in the mapping
    are read (default ``os.environ``); ``backoff_s``: (first, longest) wait between reconnect
    attempts, s; ``on_status``: called with every new :class:`SourceStatus`."""

    def __init__(self, mapping: MonitorMapping, *, drives: tuple[str, ...] | None = None,
                 environ: Mapping[str, str] | None = None,
                 backoff_s: tuple[float, float] = BACKOFF_S, watchdog_s: float = 1.0,
                 on_status: Callable[[SourceStatus], None] | None = None) -> None:
        self.mapping = mapping
        self.environ = os.environ if environ is None else environ
        self.backoff_s = backoff_s
        self.watchdog_s = watchdog_s
        self.on_status = on_status
        settings = mapping.source
        self.sampling_s = settings.sampling_interval_ms / 1000.0
        self.publishing_s = settings.publishing_interval_ms / 1000.0
        self.queue_size = int(min(MAX_QUEUE, max(2, math.ceil(
            max(QUEUE_PUBLISHES * settings.publishing_interval_ms, 1000.0 * QUEUE_S)
            / settings.sampling_interval_ms))))
        # One channel per node, keyed by the monitored item's client handle (1, 2, …).
        self._channels = {k + 1: Channel(s.signal, mapping.factor(s, drives), s.scale, s.offset,
                                         s.min, s.max, s.unit)
                          for k, s in enumerate(mapping.signals)}
        self._conditioner = Conditioner(self._channels)
        self._status = SourceStatus(since=time.time())
        self._client: Any = None
        self._subscription: Any = None
        self._closed = False
        self._lost = ""  # why the connection was lost, set by the client's callback

    # -- status ---------------------------------------------------------------------------
    @property
    def status(self) -> SourceStatus:
        return self._status

    def _set_status(self, **changes: Any) -> None:
        if "state" in changes and changes["state"] != self._status.state:
            changes["since"] = time.time()
        self._status = replace(self._status, **changes)
        if self.on_status is not None:
            self.on_status(self._status)

    # -- connecting -----------------------------------------------------------------------
    async def _open(self) -> None:
        """Connect, check the nodes and subscribe; :class:`OpcUaError` (or the transport's
        error) when it fails, with nothing left open."""
        source = self.mapping.source

        async def lost(exc: Exception) -> None:
            self._lost = ("the server closed the connection"
                          if isinstance(exc, ConnectionError) and not isinstance(exc, ConnectionRefusedError)
                          else _describe(exc, source))

        self._lost = ""
        client = await connect(source, self.mapping.file, self.environ, watchdog_s=self.watchdog_s,
                               on_lost=lost)
        try:
            await self._check_nodes(client)
            self._subscription = await self._subscribe(client)
        except BaseException:
            with contextlib.suppress(Exception):
                await client.disconnect()
            raise
        self._client = client

    async def _check_nodes(self, client: Any) -> None:
        """Every mapped node exists, is a variable and holds a number; else OpcUaError."""
        from asyncua import ua
        from asyncua.ua.status_codes import StatusCodes
        from asyncua.ua.uaerrors import UaStatusCodeError

        for item in self.mapping.signals:
            node = client.get_node(item.node)
            where = f"node {item.node} (signal {item.signal})"
            try:
                node_class = await node.read_node_class()
                data_type = await node.read_data_type() if node_class == ua.NodeClass.Variable else None
            except UaStatusCodeError as exc:
                if exc.code in (StatusCodes.BadNodeIdUnknown, StatusCodes.BadNodeIdInvalid):
                    raise OpcUaError(f"{where}: the server has no such node; check the node id in "
                                     "the mapping (namespace index and name)") from None
                raise OpcUaError(f"{where}: cannot be read ({exc})") from None
            if data_type is None:
                raise OpcUaError(f"{where}: is a {node_class.name}, not a variable")
            if data_type.NamespaceIndex != 0 or data_type.Identifier not in _NUMERIC_TYPES:
                name = await _type_name(client, data_type)
                raise OpcUaError(f"{where}: holds {name}, not a number (Double, Float or an "
                                 "integer type)")

    async def _subscribe(self, client: Any) -> Any:
        from asyncua import ua
        from asyncua.common.subscription import OverflowPolicy
        from asyncua.ua.attribute_ids import AttributeIds

        subscription = await client.create_subscription(
            self.mapping.source.publishing_interval_ms, None, queue_maxsize=EVENT_QUEUE,
            overflow=OverflowPolicy.DROP_OLDEST)
        requests = []
        for handle, item in zip(self._channels, self.mapping.signals, strict=True):
            read = ua.ReadValueId(NodeId=ua.NodeId.from_string(item.node),
                                  AttributeId=ua.UInt32(AttributeIds.Value))
            parameters = ua.MonitoringParameters(
                ClientHandle=handle, SamplingInterval=self.mapping.source.sampling_interval_ms,
                # Every sample, not only changed values: a steady signal is sampled too.
                Filter=ua.DataChangeFilter(Trigger=ua.DataChangeTrigger.StatusValueTimestamp),
                QueueSize=self.queue_size, DiscardOldest=True)
            requests.append(ua.MonitoredItemCreateRequest(
                ItemToMonitor=read, MonitoringMode=ua.MonitoringMode.Reporting,
                RequestedParameters=parameters))
        results = await subscription.create_monitored_items(requests)
        for item, result in zip(self.mapping.signals, results, strict=True):
            if isinstance(result, ua.StatusCode):
                raise OpcUaError(f"node {item.node} (signal {item.signal}): the server refused to "
                                 f"monitor it ({result.name})")
        return subscription

    async def _disconnect(self) -> None:
        client, self._client, self._subscription = self._client, None, None
        if client is not None:
            with contextlib.suppress(Exception):  # a dead connection has nothing to close
                await asyncio.wait_for(client.disconnect(), self.mapping.source.timeout_s)

    async def _reconnect(self, reason: str) -> str:
        """Retry until connected (or closed); the outage's reason for its Gap."""
        await self._disconnect()
        self._set_status(state="reconnecting", attempts=0, last_error=reason)
        delay, attempts = self.backoff_s[0], 0
        while not self._closed:
            attempts += 1
            self._set_status(attempts=attempts)
            try:
                await self._open()
            except (TimeoutError, OpcUaError, OSError) as exc:
                self._set_status(last_error=str(exc))
                _log.info("reconnect attempt %d failed: %s", attempts, exc)
                await asyncio.sleep(delay)
                delay = min(2.0 * delay, self.backoff_s[1])
                continue
            self._set_status(state="connected")
            return (f"connection lost ({reason}); reconnected after {attempts} "
                    f"attempt{'s' if attempts > 1 else ''}")
        return reason

    # -- the stream -----------------------------------------------------------------------
    async def frames(self) -> AsyncIterator[Frame | Gap]:
        """Connect (an :class:`OpcUaError` when the first connection fails: a wrong setting is
        said at once) and yield the frames as they come, until :meth:`close`."""
        from asyncua.common.subscription import DataChangeEvent, StatusChangeEvent
        from asyncua.ua.status_codes import StatusCodes

        self._set_status(state="connecting")
        await self._open()
        self._set_status(state="connected")
        clock = Clock(self.sampling_s)
        flush_s = max(FLUSH_PUBLISHES * self.publishing_s, FLUSH_S)
        pending: dict[float, _Pending] = {}  # by stamp, in the order they came
        late: dict[float, set[int]] = {}  # stamps passed on incomplete: the handles they lacked
        fresh: set[int] = set()  # handles whose first sample since resubscribing is to come
        outage = ""
        waiting = StatusCodes.BadWaitingForInitialData
        # Stamps count from here (the clock's own origin is the first sample's stamp).
        reference = datetime.datetime.now(datetime.UTC).replace(microsecond=0)
        try:
            while not self._closed:
                subscription = self._subscription
                event = None if subscription is None else await subscription.next_event(
                    min(flush_s, 0.25))
                lost = self._lost or _lost_status(event, StatusChangeEvent)
                if lost:
                    for item in self._emit(pending, late, clock, outage, flush_s=-1.0):
                        outage = ""
                        yield item
                    outage = await self._reconnect(lost)
                    fresh = set(self._channels)
                    continue
                if isinstance(event, DataChangeEvent):
                    notification = event.data.monitored_item
                    value = notification.Value
                    status = value.StatusCode
                    if status is not None and status.value == waiting:
                        continue  # no sample yet: nothing to pass on
                    stamp = _seconds(value.SourceTimestamp or value.ServerTimestamp, reference)
                    handle = notification.ClientHandle
                    if stamp is None or handle not in self._channels:
                        continue
                    if handle in fresh:
                        fresh.discard(handle)
                        last = clock.last_stamp
                        # A server sends each node's current value on subscribing: after a
                        # reconnect to a server that ran on, the last sample again.
                        if last is not None and stamp <= last:
                            continue
                    if handle in late.get(stamp, ()):
                        late[stamp].discard(handle)
                        self._set_status(late=self._status.late + 1)
                        continue
                    entry = pending.get(stamp)
                    if entry is None:
                        entry = pending[stamp] = _Pending(set(self._channels))
                    # A node's samples come in their order: one that reports this stamp has
                    # none left to report for the stamps before it.
                    for other in pending.values():
                        if other is entry:
                            break
                        other.missing.discard(handle)
                    entry.missing.discard(handle)
                    if status is not None and not status.is_good():
                        entry.flags[self._channels[handle].signal] = f"status {status.name}"
                    else:
                        entry.raw[handle] = event.value
                for item in self._emit(pending, late, clock, outage, flush_s):
                    outage = ""
                    yield item
        finally:
            await self._disconnect()
            self._set_status(state="closed")

    def _emit(self, pending: dict[float, _Pending], late: dict[float, set[int]], clock: Clock,
              outage: str, flush_s: float) -> list[Frame | Gap]:
        """The frames of the oldest pending stamps that every node has reported (or gone past),
        and of those that waited longer than ``flush_s`` (all of them when it is negative);
        those passed on incomplete are kept in ``late`` with the handles they lacked."""
        out: list[Frame | Gap] = []
        now = time.monotonic()
        while pending:
            stamp, first = next(iter(pending.items()))
            if first.missing and now - first.received <= flush_s:
                break
            del pending[stamp]
            if first.missing:
                late[stamp] = first.missing
                if len(late) > LATE_KEPT:
                    del late[next(iter(late))]
            raw, flags = first.raw, first.flags
            time_s, gap = clock.step(stamp, outage)
            outage = ""
            if gap is not None:
                out.append(gap)
                self._set_status(gaps=self._status.gaps + 1)
            out.append(self._conditioner.frame(time_s, raw, flags))
        if out:
            self._set_status(frames=self._status.frames + sum(isinstance(o, Frame) for o in out))
        return out

    async def close(self) -> None:
        """Stop: the stream ends at its next turn, the connection closes."""
        self._closed = True
        await self._disconnect()
        self._set_status(state="closed")


# -- connecting (the source and a browse alike) -----------------------------------------------
def _credentials(source: SourceSettings, environ: Mapping[str, str]) -> tuple[str | None, str | None]:
    """(user, password) from the environment variables and keyring ``source`` names."""
    if source.user_env is None:
        return None, None
    user = environ.get(source.user_env)
    if not user:
        raise OpcUaError(f"source.user_env = {source.user_env!r}: the environment variable "
                         f"{source.user_env} is not set (it holds the OPC UA user)")
    password: str | None = None
    if source.password_env is not None:
        password = environ.get(source.password_env)
        if password is None:
            raise OpcUaError(f"source.password_env = {source.password_env!r}: the environment "
                             f"variable {source.password_env} is not set (it holds the password)")
    elif source.keyring_service is not None:
        import keyring
        from keyring.errors import KeyringError

        try:
            password = keyring.get_password(source.keyring_service, user)
        except KeyringError as exc:
            raise OpcUaError(f"source.keyring_service = {source.keyring_service!r}: the "
                             f"system keyring cannot be read ({type(exc).__name__})") from None
        if password is None:
            raise OpcUaError(f"source.keyring_service = {source.keyring_service!r}: the keyring "
                             f"holds no password for the user {user!r} of that service")
    return user, password


async def _secure(client: Any, source: SourceSettings, file: FileOf) -> None:
    from asyncua import ua
    from asyncua.crypto.security_policies import SecurityPolicyBasic256Sha256
    from asyncua.crypto.uacrypto import CertProperties

    files, raw = {}, {}
    for key in ("certificate", "private_key", "server_certificate"):
        path = file(key)
        if path is not None:
            raw[key] = read_security_file(path, f"source.{key}")
            files[key] = CertProperties(raw[key], file_format(path))
    uri = certificate_uri(raw["certificate"])
    if uri:  # the client's URI must be the one in its certificate, or servers refuse it
        client.application_uri = uri
    mode = (ua.MessageSecurityMode.Sign if source.security == "Basic256Sha256_Sign"
            else ua.MessageSecurityMode.SignAndEncrypt)
    try:
        await client.set_security(SecurityPolicyBasic256Sha256, files["certificate"],
                                  files["private_key"], None, files.get("server_certificate"),
                                  mode)
    except Exception as exc:
        with contextlib.suppress(Exception):
            await client.disconnect()
        raise OpcUaError(_describe(exc, source)) from None


async def connect(source: SourceSettings, file: FileOf, environ: Mapping[str, str], *,
                  watchdog_s: float = 1.0,
                  on_lost: Callable[[Exception], Coroutine[Any, Any, None]] | None = None) -> Any:
    """An asyncua client connected as ``source`` says: its security with the certificate
    files ``file(key)`` resolves, the user and password from ``environ`` or the keyring.
    :class:`OpcUaError` naming the setting or the server's refusal, with nothing left open."""
    from asyncua.client.client import Client

    user, password = _credentials(source, environ)
    client = Client(source.endpoint, timeout=source.timeout_s, watchdog_intervall=watchdog_s)
    client.application_uri = "urn:afc-studio:monitor"
    client.name = client.description = "AFC Studio monitor"
    if source.security != "None":
        await _secure(client, source, file)
    if user is not None:
        client.set_user(user)
    if password is not None:
        quiet_debug_log()
        client.set_password(password)
    del password  # held by the client only
    if on_lost is not None:
        client.connection_lost_callback = on_lost
    try:
        await client.connect()
    except BaseException as exc:
        with contextlib.suppress(Exception):
            await client.disconnect()
        if isinstance(exc, Exception):
            raise OpcUaError(_describe(exc, source)) from None
        raise
    return client


@dataclass
class _Pending:
    """A time stamp's samples so far: ``raw`` by handle, ``flags`` by signal, the handles
    still ``missing``, when it was first ``received`` (time.monotonic())."""

    missing: set[int]
    raw: dict[int, object] = field(default_factory=dict)
    flags: dict[str, str] = field(default_factory=dict)
    received: float = field(default_factory=time.monotonic)


# Built-in numeric DataTypes (namespace 0): SByte … UInt64, Float, Double, Number, Integer,
# UInteger, Decimal.
_NUMERIC_TYPES = frozenset({2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 26, 27, 28, 50})


async def _type_name(client: Any, data_type: Any) -> str:
    with contextlib.suppress(Exception):
        return str((await client.get_node(data_type).read_browse_name()).Name)
    return str(data_type.to_string())


def _seconds(stamp: datetime.datetime | None, reference: datetime.datetime) -> float | None:
    """A time stamp as seconds since ``reference`` (UTC; asyncua's may come without a zone).
    From a near reference the seconds are exact to the stamp's microsecond (from 1970 a
    double would keep only a few tenths of a microsecond, and 0.01 s steps came out ragged)."""
    if stamp is None:
        return None
    if stamp.tzinfo is None:
        stamp = stamp.replace(tzinfo=datetime.UTC)
    return (stamp - reference).total_seconds()


def _lost_status(event: Any, status_type: type[Any]) -> str:
    """The reason of a subscription status change that means the connection is gone."""
    if isinstance(event, status_type):
        status = event.notification.Status
        if not status.is_good():
            return f"the subscription ended ({status.name})"
    return ""


def _describe(exc: BaseException, source: SourceSettings) -> str:
    """A connection error in words, with what to do; never the credentials."""
    from asyncua.ua.uaerrors import UaStatusCodeError

    endpoint = source.endpoint
    if isinstance(exc, OpcUaError):
        return str(exc)
    if isinstance(exc, UaStatusCodeError):
        name = type(exc).__name__
        if name in ("BadCertificateUntrusted", "BadCertificateInvalid", "BadSecurityChecksFailed"):
            return (f"{endpoint}: the server refused this client's certificate ({name}): add "
                    f"{source.certificate} to the server's trusted certificates")
        if name in ("BadUserAccessDenied", "BadIdentityTokenRejected", "BadIdentityTokenInvalid"):
            return (f"{endpoint}: the server refused the user ({name}): check the user and "
                    f"password in the environment variables {source.user_env} and "
                    f"{source.password_env or source.keyring_service}")
        if name in ("BadSecurityPolicyRejected", "BadSecurityModeRejected"):
            return (f"{endpoint}: the server does not offer security = "
                    f"{source.security!r} ({name})")
        return f"{endpoint}: the server answered {name}"
    if isinstance(exc, ConnectionRefusedError):
        return f"{endpoint}: no server listens there (connection refused)"
    if isinstance(exc, TimeoutError):
        return f"{endpoint}: no answer within {source.timeout_s:g} s"
    if isinstance(exc, OSError):
        return f"{endpoint}: cannot connect ({exc.strerror or type(exc).__name__})"
    if type(exc).__name__ == "UaError" and "certificate" in str(exc).lower():
        return f"{endpoint}: {exc} (is server_certificate in the mapping the server's?)"
    return f"{endpoint}: {type(exc).__name__}: {exc}"


# -- browsing the server (the mapping editor's "Browse server…") --------------------------------
@dataclass(frozen=True)
class NodeInfo:
    """A numeric variable found under Objects: its ``node`` id (``ns=2;s=Drives.head.motor_power``),
    ``path`` of browse names from Objects (``Drives/head/motor_power``), ``data_type`` (Double,
    Int32, …), engineering ``unit`` (its EUInformation's display name, "" without one) and
    ``eu_range`` (low, high, in that unit; None without one)."""

    node: str
    path: str
    data_type: str
    unit: str = ""
    eu_range: tuple[float, float] | None = None


@dataclass(frozen=True)
class Browsed:
    """What a browse found: the ``nodes``, and ``stopped``, what kept it from looking further:
    "" (it saw the whole address space under Objects), "limit" (it looked at ``limit`` nodes) or
    "depth" (nodes ``depth`` levels below Objects were not looked into)."""

    nodes: list[NodeInfo]
    stopped: Literal["", "limit", "depth"] = ""
    limit: int = BROWSE_LIMIT
    depth: int = BROWSE_DEPTH


async def browse(target: MonitorMapping | SourceSettings, *, base_dir: str | os.PathLike[str] = ".",
                 environ: Mapping[str, str] | None = None, limit: int = BROWSE_LIMIT,
                 depth: int = BROWSE_DEPTH, timeout_s: float = BROWSE_TIMEOUT_S) -> Browsed:
    """Every variable holding a number (as the source accepts: Double, Float, an integer type)
    under the server's Objects folder, in browse order. ``target``: a loaded mapping, or the
    ``[source]`` settings alone with ``base_dir`` the folder their certificate files lie in;
    ``environ``: where the user and password variables are read (default ``os.environ``).
    Bounded: ``depth`` levels below Objects, ``limit`` nodes looked at (which of them stopped
    it is in :attr:`Browsed.stopped`), ``timeout_s`` s in all.
    OPC UA's own nodes (namespace 0: the Server object's diagnostics) are left out, and so are
    properties (a variable's EngineeringUnits, EURange: read as its unit and range).
    :class:`OpcUaError` when the server cannot be reached or refuses, as the source says it."""
    if isinstance(target, SourceSettings):
        source = target
        folder = Path(base_dir)

        def file(key: str) -> Path | None:
            return settings_file(source, folder, key)
    else:
        source, file = target.source, target.file
    try:
        for key in ("certificate", "private_key", "server_certificate"):
            file(key)  # a file out of the mapping's folder is said before connecting
    except MappingError as exc:
        raise OpcUaError(str(exc)) from None
    try:
        client = await connect(source, file, os.environ if environ is None else environ)
    except ServerError as exc:  # a certificate or key file that cannot be read
        raise OpcUaError(str(exc)) from None
    try:
        async with asyncio.timeout(timeout_s):
            return await _walk(client, limit, depth)
    except TimeoutError:
        raise OpcUaError(f"{source.endpoint}: browsing took longer than {timeout_s:g} s (the "
                         "server is slow or its address space large); the nodes can be typed "
                         "in by their ids") from None
    except OpcUaError:
        raise
    except Exception as exc:
        raise OpcUaError(_describe(exc, source)) from None
    finally:
        with contextlib.suppress(Exception):  # a dead connection has nothing to close
            await asyncio.wait_for(client.disconnect(), source.timeout_s)


async def _walk(client: Any, limit: int, depth: int) -> Browsed:
    """Breadth first from Objects: the numeric variables, their units and ranges."""
    from asyncua import ua
    from asyncua.ua.attribute_ids import AttributeIds
    from asyncua.ua.object_ids import ObjectIdNames, ObjectIds

    mask: Any = ua.NodeClass.Object | ua.NodeClass.Variable  # a mask (an int), no member
    level: list[tuple[Any, str]] = [(client.nodes.objects, "")]
    seen = {client.nodes.objects.nodeid}
    variables: list[tuple[Any, str]] = []
    properties: dict[Any, dict[str, Any]] = {}  # a variable's NodeId → {"EURange": node, …}
    browsed: set[Any] = set()

    def is_property(ref: Any) -> bool:
        kind = ref.ReferenceTypeId
        return bool(kind.NamespaceIndex == 0 and kind.Identifier == ObjectIds.HasProperty)

    def keep_property(parent: Any, ref: Any) -> None:
        name = str(ref.BrowseName.Name)
        if name in ("EngineeringUnits", "EURange"):
            properties.setdefault(parent, {})[name] = client.get_node(ref.NodeId)

    for _level in range(depth):
        below: list[tuple[Any, str]] = []
        for node, path in level:
            if len(seen) > limit:
                break
            browsed.add(node.nodeid)
            for ref in await node.get_children_descriptions(nodeclassmask=mask):
                if is_property(ref):  # describes its parent: read as its unit and range
                    keep_property(node.nodeid, ref)
                    continue
                # OPC UA's own nodes (the Server object, its diagnostics) are no face's signals.
                if ref.NodeId in seen or ref.NodeId.NamespaceIndex == 0 or len(seen) > limit:
                    continue
                seen.add(ref.NodeId)
                child = client.get_node(ref.NodeId)
                child_path = f"{path}/{ref.BrowseName.Name}" if path else str(ref.BrowseName.Name)
                if ref.NodeClass == ua.NodeClass.Variable:
                    variables.append((child, child_path))
                below.append((child, child_path))
        level = below
    stopped: Literal["", "limit", "depth"] = "limit" if len(seen) > limit else "depth" if level else ""
    # The variables of the deepest level (or those past the limit) were not browsed: their
    # properties are looked up on their own.
    for node, _path in variables:
        if node.nodeid not in browsed:
            for ref in await node.get_children_descriptions(refs=ObjectIds.HasProperty):
                keep_property(node.nodeid, ref)
    types = await _read(client, [v for v, _p in variables], AttributeIds.DataType)
    found = []
    for (node, path), value in zip(variables, types, strict=True):
        data_type = value.Value.Value if value.Value is not None else None
        if not isinstance(data_type, ua.NodeId) or data_type.NamespaceIndex != 0 \
                or data_type.Identifier not in _NUMERIC_TYPES:
            continue
        found.append((node, path, str(ObjectIdNames.get(int(data_type.Identifier), data_type))))
    wanted = [(node.nodeid, name, prop) for node, _p, _t in found
              for name, prop in properties.get(node.nodeid, {}).items()]
    values = await _read(client, [prop for _id, _name, prop in wanted], AttributeIds.Value)
    described: dict[Any, dict[str, Any]] = {}
    for (nodeid, name, _prop), value in zip(wanted, values, strict=True):
        if value.Value is not None:
            described.setdefault(nodeid, {})[name] = value.Value.Value
    infos = []
    for node, path, type_name in found:
        extra = described.get(node.nodeid, {})
        eu, eu_range = extra.get("EngineeringUnits"), extra.get("EURange")
        unit = str(eu.DisplayName.Text or "") if isinstance(eu, ua.EUInformation) and eu.DisplayName else ""
        bounds = ((float(eu_range.Low), float(eu_range.High)) if isinstance(eu_range, ua.Range)
                  else None)
        infos.append(NodeInfo(node.nodeid.to_string(), path, type_name, unit, bounds))
    return Browsed(infos, stopped, limit, depth)


async def _read(client: Any, nodes: list[Any], attribute: Any) -> list[Any]:
    """One attribute of many nodes, :data:`BROWSE_BATCH` a request."""
    out: list[Any] = []
    for k in range(0, len(nodes), BROWSE_BATCH):
        out += await client.read_attributes(nodes[k:k + BROWSE_BATCH], attribute)
    return out


def _snake(name: str) -> str:
    """A browse name as a model signal's word: ``MotorPower``, ``motor-power`` → ``motor_power``."""
    name = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", name)
    return re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")


def suggested_signal(path: str, drives: tuple[str, ...]) -> str | None:
    """The model signal a browse path names, if any: ``Drives/head/motor_power`` →
    ``head_motor_power``, ``Tensioner/cylinder_pressure`` → ``tail_cylinder_pressure``, a leaf
    ``head_motor_power`` itself."""
    parts = [_snake(p) for p in path.split("/") if p]
    if not parts:
        return None
    leaf = parts[-1]
    candidates = [f"{parts[-2]}_{leaf}"] if len(parts) > 1 else []
    candidates.append(leaf)
    for name in candidates:
        if signal_unit(name, drives) is not None:
            return name
    # The tensioner's quantities under a folder of their own (the replay server's Tensioner).
    return f"tail_{leaf}" if f"tail_{leaf}" in TAIL_SIGNALS else None


def suggest(nodes: list[NodeInfo], drives: tuple[str, ...]) -> list[SignalMapping]:
    """Mappings for the ``nodes`` whose browse path names a model signal of a face with
    ``drives`` (:func:`suggested_signal`), the first node of each signal. The unit is the
    node's engineering unit when it is one the mapping converts to the signal's (kW, W …),
    with its EURange as the allowed [min, max]; else the model signal's unit and no range."""
    mappings: list[SignalMapping] = []
    taken: set[str] = set()
    for info in nodes:
        signal = suggested_signal(info.path, drives)
        if signal is None or signal in taken:
            continue
        model = signal_unit(signal, drives)
        assert model is not None
        unit, low, high = model, None, None
        if info.unit in UNITS and UNITS[info.unit][0] == UNITS[model][0]:
            unit = info.unit
            if info.eu_range is not None and all(map(math.isfinite, info.eu_range)) \
                    and info.eu_range[0] < info.eu_range[1]:
                low, high = info.eu_range
        taken.add(signal)
        mappings.append(SignalMapping(node=info.node, signal=signal, unit=unit, min=low, max=high))
    return mappings
