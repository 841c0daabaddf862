"""Free TCP ports on loopback for listeners opened a moment later (``baton demo``'s embedded
cell, the tests' sessions).

A port the kernel gives to ``bind(("127.0.0.1", 0))`` is one of its ephemeral ports, the
range it also hands out to outgoing connections: a session that connects between the pick
and the listener's bind may be given that very port, and the listener fails with "address
already in use" (a full test run met it once). Ports are picked below that range instead,
where no outgoing connection is given one.
"""

from __future__ import annotations

import itertools
import os
import random
import socket
from pathlib import Path

EPHEMERAL_RANGE = Path("/proc/sys/net/ipv4/ip_local_port_range")
DEFAULT_EPHEMERAL_LOW = 32768
"""Linux's default first ephemeral port (and the IANA range's is 49152, above it)."""
SPAN = 12_000
"""How many ports below the ephemeral range are drawn from."""
LOWEST = 1024
"""Ports below this need privileges."""


def _ephemeral_low() -> int:
    try:
        return int(EPHEMERAL_RANGE.read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return DEFAULT_EPHEMERAL_LOW


_order: itertools.count[int] | None = None


def _candidates() -> itertools.count[int]:
    """One walk per process through the span, from a point its id chooses (concurrent
    processes start apart; within one a port is not handed out twice before the walk wraps)."""
    global _order
    if _order is None:
        _order = itertools.count(random.Random(os.getpid()).randrange(SPAN))
    return _order


def free_loopback_port() -> int:
    """A TCP port nothing listens on at 127.0.0.1 now, outside the ephemeral range (bound
    and released to check; the caller binds it next)."""
    high = _ephemeral_low()
    low = max(LOWEST, high - SPAN)
    span = high - low
    if span <= 0:  # no room below the ephemeral range: the kernel's own pick
        return _kernel_pick()
    order = _candidates()
    for _ in range(span):
        port = low + next(order) % span
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
        return port
    return _kernel_pick()


def _kernel_pick() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])
