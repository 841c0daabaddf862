"""``baton viewer``: watch plans and execution in Rerun, live or recorded."""

from __future__ import annotations

import argparse
import os


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "viewer",
        help="show the semantic graph, the plans and the execution in Rerun",
        description=(
            "Subscribes to the plans and the execution of a robot cell and logs them to "
            "Rerun: a spawned viewer, an .rrd file, a served web viewer or a running viewer."
        ),
    )
    out = p.add_mutually_exclusive_group(required=True)
    out.add_argument("--spawn", action="store_true", help="spawn a local Rerun viewer")
    out.add_argument("--save", metavar="FILE.rrd", help="record to an .rrd file (rerun FILE.rrd)")
    out.add_argument(
        "--serve", action="store_true", help="serve gRPC and Rerun's web viewer (headless)"
    )
    out.add_argument(
        "--connect-rerun",
        type=_rerun_url,
        metavar="URL",
        help="log to a running viewer, e.g. rerun+http://127.0.0.1:9876/proxy",
    )
    p.add_argument(
        "--web-port", type=_port, default=None, help="web viewer port with --serve (default 9090)"
    )
    p.add_argument(
        "--grpc-port", type=_port, default=None, help="gRPC port with --serve (default 9876)"
    )
    p.add_argument(
        "--bind",
        default=None,
        metavar="ADDRESS",
        help="with --serve: the address both ports listen on (default 127.0.0.1, this machine "
        "only; 0.0.0.0: every interface, so anyone who reaches them reads the recording and "
        "can log into it: the router's TLS and access control do not cover them)",
    )
    p.add_argument(
        "--memory-limit",
        type=_memory_limit,
        default=None,
        metavar="SIZE",
        help="with --serve: the recording kept in memory for viewers that connect, oldest "
        "dropped first (Rerun's server memory limit, e.g. 256MiB, 2GiB; default 1GiB)",
    )
    p.add_argument(
        "--scene",
        default=None,
        help="scene to draw: a name under scenes/ (vito) or an MJCF path "
        "(default: the scene the planner reports)",
    )
    p.add_argument(
        "--db", default=None, help="database (.db or .yaml): workspaces and graphs without asking"
    )
    p.add_argument(
        "--state-queue",
        type=_queue_size,
        default=512,
        metavar="N",
        help="robot-state frames held while Rerun is busy; older ones are dropped (default 512)",
    )
    from baton.cli.zenoh_args import add_zenoh_arguments

    add_zenoh_arguments(p, long_running=True)
    p.set_defaults(func=run)


SERVE_ONLY = ("web_port", "grpc_port", "bind", "memory_limit")
"""Options of ``--serve`` alone: given with another output, a usage error (they were
ignored without a word: outside trial)."""


def _whole(text: str, low: int, high: int, what: str) -> int:
    """``text`` as a whole number in ``low..high``, else an argparse error naming ``what``."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a whole number") from None
    if not low <= value <= high:
        raise argparse.ArgumentTypeError(f"{what} {value} is not in {low}..{high}")
    return value


def _port(text: str) -> int:
    """A TCP port to listen on, 1 to 65535 (0, "any free one", would not be the port the
    printed URLs name)."""
    return _whole(text, 1, 65535, "port")


def _queue_size(text: str) -> int:
    return _whole(text, 1, 1_000_000, "a queue of")


def _rerun_url(text: str) -> str:
    """A Rerun viewer's gRPC URL: ``rerun+http://HOST:PORT/proxy`` (or ``rerun+https``)."""
    import urllib.parse

    url = urllib.parse.urlparse(text)
    if url.scheme not in ("rerun+http", "rerun+https", "rerun") or not url.hostname:
        raise argparse.ArgumentTypeError(
            f"{text!r} is not a Rerun viewer URL; give e.g. rerun+http://127.0.0.1:9876/proxy"
        )
    try:
        url.port  # noqa: B018 (a port out of range raises here)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r}: its port is not in 0..65535") from None
    return text


def _memory_limit(text: str) -> str:
    """A size Rerun's server takes (``256MiB``, ``1.5GB``), checked here: Rerun's own error
    would come once the viewer is serving."""
    import re

    if not re.fullmatch(r"\d+(\.\d+)?(B|kB|KB|KiB|MB|MiB|GB|GiB|TB|TiB)", text.strip()):
        raise argparse.ArgumentTypeError(
            f"{text!r} is not a size: a number and a unit (B, kB, KiB, MB, MiB, GB, GiB), "
            "e.g. 256MiB"
        )
    return text.strip()


def _output(args: argparse.Namespace):  # type: ignore[no-untyped-def]
    from pathlib import Path

    from baton.viewer.output import Output

    if args.save:
        return Output("save", path=Path(args.save))
    if args.spawn:
        return Output("spawn")
    if args.connect_rerun:
        return Output("connect", url=args.connect_rerun)
    return Output(
        "serve",
        web_port=args.web_port or 9090,
        grpc_port=args.grpc_port or 9876,
        memory_limit=args.memory_limit or "1GiB",
        bind=args.bind or "127.0.0.1",
    )


def _usage_problem(args: argparse.Namespace) -> str | None:
    """What is wrong with the options together, before anything starts."""
    from pathlib import Path

    if not args.serve:
        given = [f"--{n.replace('_', '-')}" for n in SERVE_ONLY if getattr(args, n) is not None]
        if given:
            return f"{', '.join(given)} only apply with --serve"
    if args.save:
        folder = Path(args.save).parent
        if not folder.is_dir():
            return f"--save {args.save}: folder {str(folder)!r} does not exist"
        if not os.access(folder, os.W_OK):
            return f"--save {args.save}: folder {str(folder)!r} is not writable"
    return None


def run(args: argparse.Namespace) -> int:
    import logging
    import signal
    import sys
    import threading
    from pathlib import Path

    from baton.cli.zenoh_args import zenoh_settings_from_args
    from baton.schemas.errors import BatonError
    from baton.viewer.node import ViewerNode, ViewerSettings
    from baton.viewer.output import close_recording, open_recording
    from baton.viewer.recorder import Recorder
    from baton.viewer.scenes import load_scene, load_shipped_scene
    from baton.zenoh_config import build_config, open_waiting
    from baton.zenoh_watch import watch_routers

    log = logging.getLogger("baton.viewer")
    problem = _usage_problem(args)
    if problem is not None:
        print(f"baton viewer: error: {problem}", file=sys.stderr)
        return 2
    try:
        zenoh_settings = zenoh_settings_from_args(args)
        config = build_config(zenoh_settings)
        scene = load_scene(args.scene) if args.scene else None
        database = local_graphs = None
        if args.db:
            from baton.service.database import load_database
            from baton.service.planner import Planner

            loaded = load_database(Path(args.db))
            database = loaded.db
            local_graphs = Planner(loaded.db, version=loaded.version, path=loaded.path, warm=False)
    except BatonError as exc:
        print(f"baton viewer: {exc.message}", file=sys.stderr)
        return 2

    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())

    prefix = zenoh_settings.prefix
    settings = ViewerSettings(prefix=prefix, state_queue_size=args.state_queue)
    # the session first: a viewer that cannot reach its router writes no recording
    with open_waiting(config, zenoh_settings.router_wait_s, stop, "viewer") as session:
        _routers = watch_routers(session, "viewer")  # held: the log's "lost/connected again"
        try:
            opened = open_recording(_output(args))
        except (BatonError, RuntimeError) as exc:  # Rerun's own: no file, no viewer binary
            message = exc.message if isinstance(exc, BatonError) else str(exc)
            print(f"baton viewer: error: {message}", file=sys.stderr)
            return 2
        recorder = Recorder(opened.rec, scene=scene, database=database)
        node = ViewerNode(session, recorder, settings, scene_loader=load_shipped_scene)
        if local_graphs is not None:
            remote = node.queries.graph

            def graph_source(object_id: str):  # type: ignore[no-untyped-def]
                graph = remote(object_id)
                return graph if graph is not None else local_graphs.graph(object_id)

            recorder.graph_source = graph_source
        node.start()
        print(f"baton viewer: {opened.description}; watching prefix {prefix!r}", flush=True)
        try:
            stop.wait()
        finally:
            node.close()
            stats = node.stats
            log.info(
                "viewer stopping: %d messages, %d malformed, %d state frames dropped",
                stats.received,
                stats.malformed,
                stats.states_dropped,
            )
    failure = close_recording(opened)
    print(
        f"baton viewer: stopped after {node.stats.received} messages "
        f"({node.stats.states_dropped} state frames dropped, {node.stats.malformed} malformed)",
        flush=True,
    )
    if failure is not None:
        print(f"baton viewer: error: {failure}", file=sys.stderr, flush=True)
        return 1
    return 0
