"""A bare Zenoh queryable answering every query at once with a fixed payload: the transport's
own round trip, for ``bench_service`` to set beside the planner's.

    python -m tests.benchmarks.zenoh_echo [zenoh flags of baton serve] --reply-bytes N

It opens its session as ``baton serve`` does (the same flags, the same Zenoh threads:
:func:`baton.zenoh_config.open_with_runtime`) and serves ``<prefix>/planner/echo/plan`` (a key
the secure cell's access control lets a planner serve and a client query) from one receiving
thread, as the planner's semantic lane does: receive, read the payload, reply, drop. No
validation, no planning, no JSON: what is left of a round trip is Zenoh's and the machine's.
"""

from __future__ import annotations

import argparse
import logging
import signal
import sys
import threading
from contextlib import nullcontext

ECHO_READY = "echo serving"
KEY_SUFFIX = "planner/echo/plan"


def main(argv: list[str] | None = None) -> int:
    import zenoh

    from baton.cli.zenoh_args import (
        add_zenoh_arguments,
        zenoh_config_from_args,
        zenoh_settings_from_args,
    )
    from baton.service.node.cpu_latency import hold
    from baton.zenoh_config import open_with_runtime

    parser = argparse.ArgumentParser(description=__doc__)
    add_zenoh_arguments(parser)
    parser.add_argument("--reply-bytes", type=int, required=True)
    parser.add_argument(
        "--cpu-latency-us", type=int, default=None, help="hold this CPU latency request, as serve"
    )
    args = parser.parse_args(argv)
    body = b"x" * args.reply_bytes
    key = f"{zenoh_settings_from_args(args).prefix}/{KEY_SUFFIX}"
    stop = threading.Event()
    signal.signal(signal.SIGTERM, lambda *_: stop.set())
    held = nullcontext() if args.cpu_latency_us is None else hold(args.cpu_latency_us)
    with held, open_with_runtime(zenoh_config_from_args(args)) as session:
        queryable = session.declare_queryable(key, zenoh.handlers.FifoChannel(256), complete=True)

        def serve() -> None:
            while True:
                try:
                    query = queryable.handler.recv()
                except zenoh.ZError:
                    return
                if query.payload is not None:
                    query.payload.to_bytes()
                query.reply(key, body, encoding="application/json")
                query.drop()

        threading.Thread(target=serve, daemon=True).start()
        print(ECHO_READY, flush=True)
        stop.wait()
        queryable.undeclare()
    return 0


if __name__ == "__main__":
    logging.basicConfig(level=logging.WARNING)
    sys.exit(main())
