"""``afc-studio monitor``: the virtual chain-tension monitor and its tools.

``monitor`` is a parser of actions, each registered by a function of this module:

- ``monitor serve RECORDING``: publish a recorded run over OPC UA as a face's controller
  would (:class:`afc_studio.monitor.server.ReplayServer`), optionally writing the mapping
  file a client needs;
- ``monitor certs --out DIR --name NAME``: a self-signed certificate and key for OPC UA;
- ``monitor run PROJECT (--opcua URL --mapping FILE | --replay FILE) …``: the monitor itself
  (:class:`afc_studio.monitor.session.MonitorSession`): alarms on stdout as JSON lines, a
  summary line at the end, optionally the recording as a result store.
"""

from __future__ import annotations

import argparse
import logging
import math
import os
import sys
from pathlib import Path
from typing import Any

from afc_studio.cli.common import EXIT_FAILURE, EXIT_OK, UsageError, check_paths, load


def register(subparsers: Any) -> None:
    parser = subparsers.add_parser(
        "monitor",
        help="the virtual chain-tension monitor of a running face; its replay server, certificates",
        description="The monitor of a running face and its tools; see afc-studio monitor ACTION "
        "--help. Exit 0 on success, 2 on bad input, 1 when the server cannot run.",
    )
    actions = parser.add_subparsers(dest="action", metavar="ACTION", required=True)
    _register_run(actions)
    _register_serve(actions)
    _register_certs(actions)


def _register_run(actions: Any) -> None:
    parser = actions.add_parser(
        "run",
        help="estimate the chain's tension of a running face from its drive signals",
        description="Run PROJECT's model in lockstep with a face's drive signals (OPC UA, or a "
        "replayed recording), corrected by an ensemble Kalman filter: the tension of every "
        "volume with its uncertainty, alarms (jam, slack, overload, load share, signal loss) on "
        "stdout as JSON lines, a summary line at the end, and with --record the measured and "
        "estimated signals to a result store that opens in stage 3 as a run. Ctrl-C stops and "
        "keeps the recording.",
    )
    parser.add_argument("project", type=Path, help="project file (.afc)")
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--opcua", metavar="URL", help="the face's OPC UA endpoint (opc.tcp://…); "
                        "overrides the mapping file's")
    source.add_argument("--replay", type=Path, metavar="FILE",
                        help="a recording to replay: measured CSV/xlsx or result store (.h5)")
    parser.add_argument("--mapping", type=Path, metavar="FILE",
                        help="mapping file (TOML) of node ids to signals (needed with --opcua)")
    parser.add_argument("--record", type=Path, metavar="FILE.h5", help="record to this result store")
    parser.add_argument("--speed", type=float, default=1.0, metavar="X",
                        help="replay at X times real time (default 1; 0 or inf: as fast as possible)")
    parser.add_argument("--duration", type=float, metavar="S", help="stop after S s of stream time")
    parser.add_argument("--scenario", metavar="NAME", help="the operating scenario (its start "
                        "sequence and feed; default: the project's first pretensioned one without "
                        "a jam or trips)")
    parser.add_argument("--elements", type=int, default=50, metavar="N",
                        help="control volumes of the model (even, 8 … 400; default 50)")
    parser.add_argument("--members", type=int, default=16, metavar="M",
                        help="ensemble members (4 … 64; default 16)")
    parser.add_argument("--open-loop", action="store_true",
                        help="the model alone, not corrected by the measurements (for comparison)")
    parser.add_argument("--quiet", action="store_true", help="no summary line")
    parser.set_defaults(handler=run)


def _register_serve(actions: Any) -> None:
    parser = actions.add_parser(
        "serve",
        help="publish a recorded run over OPC UA, as a face's controller would",
        description="Publish RECORDING (a measured CSV/xlsx file with model signal names in its "
        "header, or a result store .h5) on an OPC UA server: Objects/Drives/<drive>/<signal> and "
        "Objects/Tensioner/<signal>, with units and ranges, each sample stamped with its recorded "
        "time from the server's start. Runs until the recording ends (or for ever with --loop) "
        "or Ctrl-C. The user and password a client must give are read from environment "
        "variables (--user-env, --password-env), never from the command line.",
    )
    parser.add_argument("recording", type=Path, help="measured CSV/xlsx file or result store (.h5)")
    parser.add_argument("--endpoint", default=None, metavar="URL",
                        help="where to listen (default opc.tcp://127.0.0.1:4840/afc-studio/)")
    parser.add_argument("--speed", type=float, default=1.0, metavar="X",
                        help="replay at X times real time (default 1; 0 or inf: as fast as possible)")
    parser.add_argument("--start", type=float, default=0.0, metavar="S",
                        help="begin at the recorded time S seconds (default 0)")
    parser.add_argument("--project", type=Path, metavar="P",
                        help="check the recording's signals against this project's drives")
    parser.add_argument("--write-mapping", type=Path, metavar="FILE",
                        help="write the mapping file (TOML) a monitor needs to read this server")
    parser.add_argument("--certificate", type=Path, metavar="C",
                        help="the server's certificate: offer Basic256Sha256 only")
    parser.add_argument("--private-key", type=Path, metavar="K", help="the server's private key")
    parser.add_argument("--trust", type=Path, nargs="+", action="extend", default=[],
                        metavar="CLIENTCERT", help="client certificates the server admits")
    parser.add_argument("--client-certificate", type=Path, metavar="C",
                        help="the client certificate the written mapping names (default: the first "
                        "--trust, its key the NAME-key.pem beside its NAME-cert.pem)")
    parser.add_argument("--client-key", type=Path, metavar="K",
                        help="the client key the written mapping names")
    parser.add_argument("--security", choices=("Basic256Sha256_SignAndEncrypt", "Basic256Sha256_Sign"),
                        default="Basic256Sha256_SignAndEncrypt",
                        help="the security mode the written mapping asks for (with --certificate)")
    parser.add_argument("--user-env", metavar="NAME",
                        help="admit only the user in the environment variable NAME …")
    parser.add_argument("--password-env", metavar="NAME",
                        help="… with the password in the environment variable NAME")
    parser.add_argument("--loop", action="store_true", help="start the recording again when it ends")
    parser.add_argument("--quiet", action="store_true", help="no status lines")
    parser.set_defaults(handler=serve)


def _register_certs(actions: Any) -> None:
    parser = actions.add_parser(
        "certs",
        help="make a self-signed certificate and key for OPC UA",
        description="Write DIR/NAME-cert.pem and DIR/NAME-key.pem (readable by you only): a "
        "self-signed certificate for an OPC UA client or server with the application URI "
        "urn:afc-studio:NAME.",
    )
    parser.add_argument("--out", type=Path, required=True, metavar="DIR", help="folder to write to")
    parser.add_argument("--name", required=True, metavar="NAME", help="the application's name")
    parser.add_argument("--hostname", nargs="+", action="extend", default=[], metavar="HOST",
                        help="host names the certificate is for (default localhost)")
    parser.add_argument("--days", type=int, default=365, metavar="N", help="valid for N days (default 365)")
    parser.set_defaults(handler=certs)


def _credentials(args: argparse.Namespace) -> tuple[str, str] | None:
    """(user, password) from the environment variables the options name, or None."""
    if args.user_env is None and args.password_env is None:
        return None
    if args.user_env is None or args.password_env is None:
        raise UsageError("--user-env and --password-env go together (the user and the password)")
    missing = [name for name in (args.user_env, args.password_env) if not os.environ.get(name)]
    if missing:
        raise UsageError(f"the environment variable(s) {', '.join(missing)} are not set")
    return os.environ[args.user_env], os.environ[args.password_env]


def _client_files(args: argparse.Namespace) -> tuple[Path | None, Path | None]:
    """The client certificate and key the written mapping names."""
    if args.client_certificate is not None or args.client_key is not None:
        return args.client_certificate, args.client_key
    if not args.trust:
        return None, None
    first: Path = args.trust[0]
    key = first.with_name(first.name.replace("-cert.", "-key."))
    return first, key if key != first and key.is_file() else None


def serve(args: argparse.Namespace) -> int:
    import asyncio

    from afc_studio.monitor.replay import ReplayError
    from afc_studio.monitor.server import DEFAULT_ENDPOINT, ReplayServer, ServerError

    if not (args.speed >= 0):
        raise UsageError(f"--speed = {args.speed}: must be ≥ 0 (0 or inf: as fast as possible)")
    if (args.certificate is None) != (args.private_key is None):
        raise UsageError("--certificate and --private-key go together")
    if args.certificate is None and args.trust:
        raise UsageError("--trust needs --certificate and --private-key (a secured server)")
    inputs = tuple(p for p in (args.recording, args.project, args.certificate, args.private_key,
                               *args.trust) if p is not None)
    check_paths({"--write-mapping": args.write_mapping}, inputs)
    drives = load(args.project).drive_names if args.project is not None else None
    credentials = _credentials(args)
    client_certificate, client_key = _client_files(args)
    if args.write_mapping is not None and args.certificate is not None and client_key is None:
        raise UsageError("--write-mapping of a secured server names the client's certificate and "
                         "key: give --client-certificate and --client-key")
    # asyncua reports each client that goes away as a warning with a traceback: not news here.
    logging.getLogger("asyncua").setLevel(logging.ERROR)
    try:
        server = ReplayServer(args.recording, args.endpoint or DEFAULT_ENDPOINT, speed=args.speed,
                              start_s=args.start, drives=drives, loop=args.loop,
                              certificate=args.certificate, private_key=args.private_key,
                              trusted=args.trust, credentials=credentials)
    except (ReplayError, ServerError) as exc:
        raise UsageError(str(exc)) from None

    async def main() -> int:
        try:
            await server.start()
        except OSError as exc:
            print(f"afc-studio: monitor serve: cannot listen on {server.endpoint} ({exc.strerror or exc})",
                  file=sys.stderr)
            return EXIT_FAILURE
        try:
            if args.write_mapping is not None:
                from afc_studio.monitor.server import write_client_mapping

                try:
                    write_client_mapping(server, args.write_mapping, security=args.security,
                                         client_certificate=client_certificate, client_key=client_key,
                                         user_env=args.user_env, password_env=args.password_env)
                except ServerError as exc:
                    raise UsageError(str(exc)) from None
                if not args.quiet:
                    print(f"wrote the client's mapping to {args.write_mapping}", file=sys.stderr)
            if not args.quiet:
                pace = ("as fast as possible" if args.speed in (0, math.inf)
                        else f"at {args.speed:g}× real time")
                print(f"serving {args.recording} ({len(server.signals)} signals) at {server.endpoint} "
                      f"{pace}{', looping' if args.loop else ''}; Ctrl-C stops", file=sys.stderr)
            samples = await server.run()
        finally:
            await server.stop()
        if not args.quiet:
            print(f"published {samples} samples", file=sys.stderr)
        return EXIT_OK

    try:
        return asyncio.run(main())
    except KeyboardInterrupt:
        print(f"afc-studio: monitor serve: stopped (Ctrl-C) after {server.samples} samples",
              file=sys.stderr)
        return EXIT_OK


def certs(args: argparse.Namespace) -> int:
    from afc_studio.monitor.server import ServerError, make_certificate, name_problem

    if problem := name_problem(args.name):
        raise UsageError(f"--{problem}")
    if not 1 <= args.days <= 36500:
        raise UsageError(f"--days = {args.days}: must be from 1 to 36500")
    outputs = {"certificate": args.out / f"{args.name}-cert.pem", "key": args.out / f"{args.name}-key.pem"}
    if args.out.exists() and not args.out.is_dir():
        raise UsageError(f"--out = {args.out}: not a folder")
    args.out.mkdir(parents=True, exist_ok=True)
    check_paths(outputs)
    try:
        cert, key = make_certificate(args.out, args.name, hostnames=args.hostname or ("localhost",),
                                     days=args.days)
    except ServerError as exc:
        raise UsageError(str(exc)) from None
    except OSError as exc:
        print(f"afc-studio: monitor certs: cannot write to {args.out} ({exc.strerror})", file=sys.stderr)
        return EXIT_FAILURE
    print(f"certificate {cert}\nprivate key {key} (readable by you only)")
    return EXIT_OK


def run(args: argparse.Namespace) -> int:
    import asyncio
    import json

    from afc_studio.monitor.estimator import EstimatorSettings
    from afc_studio.monitor.frames import Source

    if args.opcua is not None and args.mapping is None:
        raise UsageError("--opcua needs --mapping FILE (which node carries which signal)")
    if args.replay is not None and args.mapping is not None:
        raise UsageError("--mapping is for --opcua; a replayed file names its signals itself")
    if not (args.speed >= 0):
        raise UsageError(f"--speed = {args.speed}: must be ≥ 0 (0 or inf: as fast as possible)")
    if args.duration is not None and not 0 < args.duration <= 86400:
        raise UsageError(f"--duration = {args.duration}: must be from 0 to 86400 s")
    if args.elements % 2 or not 8 <= args.elements <= 400:
        raise UsageError(f"--elements = {args.elements}: must be even, from 8 to 400")
    if not 4 <= args.members <= 64:
        raise UsageError(f"--members = {args.members}: must be from 4 to 64")
    if args.record is not None and args.record.suffix != ".h5":
        raise UsageError(f"--record = {args.record}: a result store's name ends in .h5")
    inputs = tuple(p for p in (args.project, args.replay, args.mapping) if p is not None)
    check_paths({"--record": args.record}, inputs)
    project = load(args.project)
    if args.scenario is not None and args.scenario not in [s.name for s in project.scenarios]:
        raise UsageError(f"--scenario = {args.scenario!r}: not a scenario of the project (has "
                         f"{', '.join(s.name for s in project.scenarios)})")
    drives = project.drive_names
    source: Source
    if args.replay is not None:
        from afc_studio.monitor.replay import ReplayError, ReplaySource

        try:
            source = ReplaySource(args.replay, args.speed, drives=drives)
        except ReplayError as exc:
            raise UsageError(str(exc)) from None
        origin = f"replay of {args.replay}"
    else:
        from afc_studio.monitor.mapping import MappingError, load_mapping
        from afc_studio.monitor.opcua import OpcUaSource

        try:
            mapping = load_mapping(args.mapping, drives)
            settings = mapping.settings.model_copy(update={"source": mapping.source.model_copy(
                update={"endpoint": args.opcua})})
            mapping = type(mapping)(type(mapping.settings).model_validate(settings.model_dump()),
                                    mapping.base_dir)
        except (MappingError, ValueError) as exc:
            raise UsageError(str(exc)) from None
        source = OpcUaSource(mapping, drives=drives)
        origin = args.opcua
    from afc_studio.monitor.session import MonitorSession, Update

    # asyncua notes each setting a server revised (a session's timeout …) as a warning: not news.
    logging.getLogger("asyncua").setLevel(logging.ERROR)

    try:
        session = MonitorSession(project, source, scenario=args.scenario, elements=args.elements,
                                 settings=EstimatorSettings(members=args.members, correct=not args.open_loop),
                                 record=args.record, origin=origin, duration_s=args.duration)
    except ValueError as exc:
        raise UsageError(str(exc)) from None

    def alarms(update: Update) -> None:
        for event in update.events:
            print(event.json(), flush=True)

    def gap(_gap: object, events: list[Any]) -> None:
        for event in events:
            print(event.json(), flush=True)

    try:
        asyncio.run(session.run(alarms, gap))
    except KeyboardInterrupt:
        session.status, session.message = "stopped", "Ctrl-C"
    except (OSError, ValueError) as exc:
        print(f"afc-studio: monitor run: {exc}", file=sys.stderr)
        return EXIT_FAILURE
    stats = session.stats
    if not args.quiet:
        latencies = sorted(stats.latencies_s) or [0.0]
        print(json.dumps({
            "summary": session.status, "message": session.message, "frames": stats.frames,
            "gaps": stats.gaps, "windows": stats.windows,
            "latency_ms_median": round(1e3 * latencies[len(latencies) // 2], 2),
            "latency_ms_max": round(1e3 * latencies[-1], 2),
            "estimator_cpu_s": round(stats.cpu_s, 3),
            "active_alarms": session.alarms.active,
            "recording": None if args.record is None else str(args.record),
        }, ensure_ascii=False), flush=True)
    return EXIT_OK if session.status in ("finished", "stopped") else EXIT_FAILURE
