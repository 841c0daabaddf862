"""The :class:`zenoh.Config` of a Baton process, built from its validated ``ZenohSettings``.

The flags themselves (``--mode/--listen/--connect/--config/--prefix/--multicast``) are in
``baton/cli/zenoh_args.py``; settings come from flags, ``BATON_*`` variables and a settings
file (``baton/settings.py``). Config rules, applied in this order:

1. ``--config FILE`` (JSON5) is loaded first, if given;
2. ``mode`` is set when given; ``listen/endpoints`` and ``connect/endpoints`` are set when
   non-empty (replacing the file's);
3. ``scouting/multicast/enabled`` is always set: ``false`` unless ``--multicast`` (or
   ``multicast: true``) asks for it, so that processes only meet through explicit endpoints;
4. with ``tls_root_ca``, ``transport/link/tls/root_ca_certificate`` is set, and with a
   certificate and key too, mutual TLS: ``connect_certificate``/``connect_private_key`` (and
   the ``listen_*`` pair, for a process that listens on ``tls/...``) and ``enable_mtls``;
   ``verify_name_on_connect`` follows ``tls_verify_name``;
5. with ``username``/``password_file``, ``transport/auth/usrpwd`` (the password is read from
   the file here, never passed on a command line).

Nothing of 4-5 is written when they are unset: loopback peers (tests, ``baton demo``) need
no certificates.

Zenoh's own threads are set by the ``ZENOH_RUNTIME`` environment variable, read once per
process when its first session opens. Zenoh's default spreads one message's path over
several thread pools (``rx``, ``net``, ``acc``, ``tx``, ``app``): a thread hop, a wake-up and a
context switch per stage, which on a small machine costs more than the work itself. The
planner service (:func:`open_with_runtime`) and the router (:data:`ROUTER_RUNTIME`, set
in ``compose.yaml``) receive, accept and run the network tasks on one thread instead, and
send on another; ``bench_service`` measures it. An operator's own ``ZENOH_RUNTIME`` always
wins.
"""

from __future__ import annotations

import json
import logging
import os
import threading
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

from baton.schemas.errors import Unavailable

log = logging.getLogger(__name__)

if TYPE_CHECKING:
    import zenoh

    from baton.settings import ZenohSettings


RUNTIME_ENV = "ZENOH_RUNTIME"

SERVICE_RUNTIME = "(rx: (handover: app), acc: (handover: app), net: (handover: app))"
"""The planner service's Zenoh threads: receiving, accepting and the network tasks run on
the one ``app`` thread; sending keeps its own (``tx``), so replies still leave while that
thread waits to hand a query to a full queue (the node's queues block when full)."""

ROUTER_RUNTIME = SERVICE_RUNTIME
"""The router's, the same. Sending must keep its own thread: a router forwarding a large
message (fragments of a cartesian plan) to a link whose queue is full waits for the sending
task to drain it, which on a single thread would never run. ``compose.yaml`` sets it, and
the tests' router is started with it."""


def has_connection(session: zenoh.Session) -> bool:
    """Whether ``session`` has a transport to any router or peer (a router outage leaves a
    client with none, and every liveliness token then seems gone)."""
    info = session.info
    return bool(list(info.routers_zid()) or list(info.peers_zid()))


def open_session(config: zenoh.Config) -> zenoh.Session:
    """``zenoh.open``; a session that cannot open (no router or peer at the endpoints, a
    refused certificate) is an :class:`~baton.schemas.errors.Unavailable` in one line, not
    Zenoh's error with its source location."""
    import zenoh

    try:
        return zenoh.open(config)
    except zenoh.ZError as exc:
        raise Unavailable(session_failure(exc, config)) from exc


ROUTER_RETRY_S = 1.0
"""Seconds between two attempts to reach a router that is not up yet (``open_waiting``)."""
ROUTER_REMINDER_S = 60.0
"""Seconds between two log lines saying a service is still waiting for its router."""


def open_waiting(
    config: zenoh.Config,
    wait_s: float,
    stop: threading.Event,
    who: str,
    opener: Callable[[zenoh.Config], zenoh.Session] = open_session,
) -> zenoh.Session:
    """Open a long-running process's session; in client mode, a router that is not up yet
    is waited for up to ``wait_s`` seconds (retried every :data:`ROUTER_RETRY_S`, logged when
    the wait starts, every :data:`ROUTER_REMINDER_S` and when it ends), and ``stop`` (a
    signal) ends the wait. Raises :class:`Unavailable` as :func:`open_session` does once the
    wait is over, or at once with ``wait_s`` 0 or in another mode (a peer retries by itself)."""
    started = time.monotonic()
    told: float | None = None  # when the wait was last logged
    while True:
        try:
            session = opener(config)
        except Unavailable as exc:
            waited = time.monotonic() - started
            if wait_s <= 0 or _mode(config) != "client" or waited >= wait_s:
                raise
            if told is None or waited - told >= ROUTER_REMINDER_S:
                log.warning(
                    "%s: %s; waiting up to %.0f s more for the router (retried every %g s; "
                    "SIGTERM or Ctrl-C stops)",
                    who,
                    exc.message,
                    wait_s - waited,
                    ROUTER_RETRY_S,
                )
                told = waited
            if stop.wait(min(ROUTER_RETRY_S, max(0.0, wait_s - waited))):
                raise Unavailable(f"stopped while waiting for the router: {exc.message}") from exc
            continue
        if told is not None:
            log.warning("%s: reached the router after %.1f s", who, time.monotonic() - started)
        return session


def _mode(config: zenoh.Config) -> str | None:
    try:
        mode = json.loads(config.get_json("mode"))
    except Exception:  # Zenoh's default (peer) when unset
        return None
    return mode if isinstance(mode, str) else None


def session_failure(exc: Exception, config: zenoh.Config) -> str:
    """Why a session did not open, for a person: Zenoh's message without its source location,
    and over TLS the other causes that read the same on this side."""
    message = f"cannot open a Zenoh session: {exc}".split("  at ")[0]
    try:
        endpoints = json.loads(config.get_json("connect/endpoints"))
    except Exception:  # a config without connect endpoints, or one Zenoh cannot show
        endpoints = []
    if any(str(e).startswith("tls/") for e in endpoints or []):
        message += (
            "; over TLS this is also how a refused certificate shows here (expired, not yet "
            "valid, not signed by the cell's CA, or a CA that does not sign the router's): "
            "the router's log says which"
        )
    return message


def open_with_runtime(config: zenoh.Config) -> zenoh.Session:
    """Open a session; when it is the process's first, Zenoh's threads follow
    :data:`SERVICE_RUNTIME` unless ``ZENOH_RUNTIME`` is set (and not blank: Zenoh cannot parse an empty value).

    The variable is set only while the session opens (Zenoh reads it then, once per
    process), so processes started later from this one keep Zenoh's default threads."""
    before = os.environ.get(RUNTIME_ENV)
    own = not (before or "").strip()
    if own:
        os.environ[RUNTIME_ENV] = SERVICE_RUNTIME
    try:
        return open_session(config)
    finally:
        if own:
            if before is None:
                del os.environ[RUNTIME_ENV]
            else:
                os.environ[RUNTIME_ENV] = before


def build_config(settings: ZenohSettings) -> zenoh.Config:
    """A :class:`zenoh.Config` following the module's rules."""
    import zenoh

    from baton.settings import SettingsError

    if settings.config is not None:
        try:
            config = zenoh.Config.from_file(str(settings.config))
        except (zenoh.ZError, OSError) as exc:
            raise SettingsError(f"cannot load Zenoh config {settings.config}: {exc}") from exc
    else:
        config = zenoh.Config()
    try:
        if settings.mode is not None:
            config.insert_json5("mode", json.dumps(settings.mode))
        if settings.listen:
            config.insert_json5("listen/endpoints", json.dumps(settings.listen))
        if settings.connect:
            config.insert_json5("connect/endpoints", json.dumps(settings.connect))
        config.insert_json5("scouting/multicast/enabled", json.dumps(settings.multicast))
        for key, value in security_entries(settings).items():
            config.insert_json5(key, json.dumps(value))
    except zenoh.ZError as exc:
        raise SettingsError(f"invalid Zenoh settings: {exc}") from exc
    return config


def security_entries(settings: ZenohSettings) -> dict[str, str | bool]:
    """The TLS and authentication entries of rule 4-5, by config path (empty when unset)."""
    from baton.settings import SettingsError

    entries: dict[str, str | bool] = {}
    tls = "transport/link/tls/"
    if settings.tls_root_ca is not None:
        entries[tls + "root_ca_certificate"] = str(settings.tls_root_ca)
        entries[tls + "verify_name_on_connect"] = settings.tls_verify_name
    if settings.tls_certificate is not None and settings.tls_private_key is not None:
        for side in ("connect", "listen"):
            entries[f"{tls}{side}_certificate"] = str(settings.tls_certificate)
            entries[f"{tls}{side}_private_key"] = str(settings.tls_private_key)
        entries[tls + "enable_mtls"] = True
    if settings.username is not None and settings.password_file is not None:
        try:
            password = settings.password_file.read_text(encoding="utf-8").strip()
        except OSError as exc:
            raise SettingsError(
                f"cannot read password_file {settings.password_file}: {exc.strerror}"
            ) from exc
        if not password:
            raise SettingsError(f"password_file {settings.password_file} is empty")
        entries["transport/auth/usrpwd/user"] = settings.username
        entries["transport/auth/usrpwd/password"] = password
    return entries


def loopback_config(
    *, listen: list[str] | None = None, connect: list[str] | None = None, mode: str = "peer"
) -> zenoh.Config:
    """A config with explicit endpoints and no multicast (tests, benchmarks, the demo)."""
    from baton.settings import ZenohSettings

    config = build_config(
        ZenohSettings.model_validate(
            {"mode": mode, "listen": listen or [], "connect": connect or []}
        )
    )
    # An explicit empty list: a session that only connects opens no listener of its own.
    config.insert_json5("listen/endpoints", json.dumps(listen or []))
    return config


def json_publisher(session: zenoh.Session, key: str, *, drop: bool = False) -> zenoh.Publisher:
    """A publisher of the codec's JSON payloads (``baton.schemas.codec``) on ``key``: every
    message delivered (congestion control BLOCK), or, with ``drop``, the latest ones only
    (DROP: for high-rate state whose next sample supersedes the last)."""
    import zenoh

    from baton.schemas.codec import JSON_ENCODING

    congestion = zenoh.CongestionControl.DROP if drop else zenoh.CongestionControl.BLOCK
    return session.declare_publisher(key, encoding=JSON_ENCODING, congestion_control=congestion)
