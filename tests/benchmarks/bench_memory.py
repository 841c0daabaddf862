"""Planner memory under clients that come and go with large requests (security trial).

    python -m tests.benchmarks.bench_memory [--rounds 8] [--requests 300] [--arcs 300]

A `baton serve` (vito_cylinder) and, beside it, the bare Zenoh echo of ``zenoh_echo.py``
(the planner's flags and threads; no Baton code on the request path) each take ``--rounds``
rounds of ``--requests`` plan queries of the same payload (a valid request with ``--arcs``
excluded arcs, about 47 kB with 300), sent one after another. Two ways: every round from a
new client session (closed after it), and every round from one session. It prints the
server's RSS after each round and the growth per round over the last half.

Measured on Zenoh 1.10.2 (2026-12-24): a new session per round grows both the planner and
the bare echo by about 16 MB a round (14 MB received per round), without levelling off, and
one session does not grow after its first round. It is Zenoh's (the echo, with no Baton
code, grows alike; ``MALLOC_ARENA_MAX`` and ``malloc_trim`` do not stop it), so this prints
figures and sets no floor; the planner's own share is the difference of the two rows.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
STATES = [
    {"end_effector": "table", "grasp": "table_upright", "workspace": w}
    for w in ("left", "middle", "right")
]


def _payload(arcs: int) -> bytes:
    excluded = [{"source": STATES[i % 3], "target": STATES[(i + 1) % 3]} for i in range(arcs)]
    request = {
        "object": "cylinder",
        "start": {"state": STATES[2]},
        "target": {"state": STATES[0]},
        "exclude_arcs": excluded,
    }
    return json.dumps(request, separators=(",", ":")).encode()


def _rss_mb(pid: int) -> float:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    raise RuntimeError(f"no VmRSS for process {pid}")


def _rounds(
    pid: int, endpoint: str, key: str, payload: bytes, rounds: int, requests: int, fresh: bool
) -> list[float]:
    import zenoh

    from baton.zenoh_config import loopback_config

    def one_round(session: zenoh.Session) -> None:
        for _ in range(requests):
            answered = any(r.ok is not None for r in session.get(key, payload=payload, timeout=30))
            if not answered:
                raise RuntimeError(f"no reply on {key}")

    config = lambda: loopback_config(connect=[endpoint])  # noqa: E731
    rss = [_rss_mb(pid)]
    shared = None if fresh else zenoh.open(config())
    try:
        for _ in range(rounds):
            if fresh:
                with zenoh.open(config()) as session:
                    time.sleep(0.2)
                    one_round(session)
            else:
                assert shared is not None
                one_round(shared)
            time.sleep(0.3)
            rss.append(_rss_mb(pid))
    finally:
        if shared is not None:
            shared.close()
    return rss


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--rounds", type=int, default=8)
    parser.add_argument("--requests", type=int, default=300)
    parser.add_argument("--arcs", type=int, default=300)
    args = parser.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    from baton.settings import ZenohSettings
    from tests.benchmarks.zenoh_echo import ECHO_READY, KEY_SUFFIX
    from tests.zenoh_util import SERVE_READY, endpoint, free_port, running, serve_argv

    payload = _payload(args.arcs)
    prefix = ZenohSettings().prefix
    print(
        f"{args.rounds} rounds of {args.requests} plan queries of {len(payload)} bytes "
        f"({args.requests * len(payload) / 1e6:.1f} MB a round), one after another"
    )
    rows = []
    for server in ("planner", "echo"):
        for fresh in (True, False):
            port = free_port()
            if server == "planner":
                db = ROOT / "baton" / "databases" / "vito_cylinder.yaml"
                argv = [*serve_argv(db, port=port), "--no-reload"]
                ready, key = SERVE_READY, f"{prefix}/plan"
            else:
                argv = [sys.executable, "-m", "tests.benchmarks.zenoh_echo", "--reply-bytes"]
                argv += ["1200", "--listen", endpoint(port)]
                ready, key = ECHO_READY, f"{prefix}/{KEY_SUFFIX}"
            with running(argv, ready=ready, timeout=120) as proc:
                rss = _rounds(
                    proc.popen.pid, endpoint(port), key, payload, args.rounds, args.requests, fresh
                )
            half = rss[len(rss) // 2 :]
            growth = statistics.mean(b - a for a, b in zip(half, half[1:], strict=False))
            how = "a new session a round" if fresh else "one session"
            rows.append((server, how, rss, growth))
    for server, how, rss, growth in rows:
        print(
            f"{server:<7} {how:<21}: RSS {' '.join(f'{r:.0f}' for r in rss)} MB; "
            f"{growth:+.1f} MB a round over the last half"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
