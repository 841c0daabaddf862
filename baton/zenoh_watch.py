"""The Zenoh routers a process is connected to, in its log: an operator sees a router restart
as "lost" then "connected again", instead of a silent gap.

:func:`watch_routers` declares a transport-events listener on the session: a transport to a
router that closes is a WARNING (Zenoh keeps retrying the configured endpoints by itself), and
one that opens after a loss is a WARNING too, so both show at the default log level; the
first connection is INFO. Transports to peers and clients (e.g. every ``baton plan`` that
connects to a planner's listener) are not logged.
"""

from __future__ import annotations

import logging
import threading
import time
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import zenoh

log = logging.getLogger(__name__)


class RouterWatch:
    """Logs router transports opening and closing for one process (``who``: its role)."""

    def __init__(self, who: str) -> None:
        self.who = who
        self._lock = threading.Lock()
        self._routers: set[str] = set()
        self._lost_at: float | None = None

    def on_event(self, event: zenoh.TransportEvent) -> None:
        import zenoh

        transport = event.transport
        if transport.whatami != zenoh.WhatAmI.ROUTER:
            return
        zid = str(transport.zid)
        with self._lock:
            if event.kind == zenoh.SampleKind.PUT:
                self._routers.add(zid)
                lost_at, self._lost_at = self._lost_at, None
                if lost_at is None:
                    log.info("%s: connected to Zenoh router %s", self.who, zid)
                else:
                    log.warning(
                        "%s: connected to Zenoh router %s again, %.1f s after losing it",
                        self.who,
                        zid,
                        time.monotonic() - lost_at,
                    )
                return
            self._routers.discard(zid)
            if self._routers:
                log.warning("%s: lost Zenoh router %s (others remain)", self.who, zid)
                return
            self._lost_at = time.monotonic()
        log.warning(
            "%s: lost Zenoh router %s, its only one: nothing reaches this process until it "
            "is back (Zenoh retries the configured endpoints by itself)",
            self.who,
            zid,
        )


def watch_routers(
    session: zenoh.Session, who: str
) -> tuple[RouterWatch, zenoh.TransportEventsListener[None]]:
    """Start logging ``session``'s router transports; returns the watch and the listener
    (hold it while the session is open; undeclare it, or close the session, to stop)."""
    watch = RouterWatch(who)
    listener = session.info.declare_transport_events_listener(watch.on_event, history=True)
    return watch, listener
