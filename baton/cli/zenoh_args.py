"""Zenoh connection flags shared by every Baton process (``--mode/--listen/--connect/...``).

As in the zenoh-python examples, one module owns ``--mode``, ``--listen``, ``--connect`` and
``--config``; Baton adds ``--prefix`` (the key prefix of a robot cell), ``--multicast`` and
``--settings``. Flags default to ``None`` so that only those the user gave override the
``BATON_*`` environment variables and the settings file (``baton/settings.py``); the
resulting ``ZenohSettings`` builds the :class:`zenoh.Config` (``baton/zenoh_config.py``).

This module imports neither pydantic nor zenoh at import time: the CLI builds its parser on
every start.
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import zenoh

    from baton.settings import ZenohSettings

ZENOH_FLAG_NAMES = (
    "mode",
    "listen",
    "connect",
    "config",
    "prefix",
    "multicast",
    "tls_root_ca",
    "tls_certificate",
    "tls_private_key",
    "tls_verify_name",
    "username",
    "password_file",
    "router_wait_s",
)


def add_zenoh_arguments(parser: argparse.ArgumentParser, *, long_running: bool = False) -> None:
    """Add the shared Zenoh flags (and ``--settings``) to ``parser``; a ``long_running``
    command (a service) also gets ``--router-wait``."""
    group = parser.add_argument_group("zenoh")
    group.add_argument(
        "--mode",
        choices=["peer", "client", "router"],
        default=None,
        help="Zenoh session mode (default: peer, or the --config file's)",
    )
    group.add_argument(
        "--listen",
        "-l",
        action="append",
        default=None,
        metavar="ENDPOINT",
        help="endpoint to listen on, e.g. tcp/127.0.0.1:7447 (repeatable)",
    )
    group.add_argument(
        "--connect",
        "-e",
        action="append",
        default=None,
        metavar="ENDPOINT",
        help="endpoint to connect to, e.g. tcp/127.0.0.1:7447 (repeatable)",
    )
    group.add_argument(
        "--config",
        type=Path,
        default=None,
        metavar="ZENOH_JSON5",
        help="Zenoh configuration file, applied before the other flags",
    )
    group.add_argument(
        "--prefix",
        default=None,
        help="key prefix of the robot cell (default: baton)",
    )
    group.add_argument(
        "--multicast",
        action="store_const",
        const=True,
        default=None,
        help="enable multicast scouting (off by default)",
    )
    security = parser.add_argument_group(
        "zenoh security", "TLS and authentication with the router (deploy/README.md)"
    )
    security.add_argument(
        "--tls-root-ca",
        type=Path,
        default=None,
        metavar="PEM",
        help="CA certificate of the cell (BATON_TLS_ROOT_CA); needed for tls/ endpoints",
    )
    security.add_argument(
        "--tls-certificate",
        type=Path,
        default=None,
        metavar="PEM",
        help="this process's certificate, for mutual TLS (BATON_TLS_CERTIFICATE)",
    )
    security.add_argument(
        "--tls-private-key",
        type=Path,
        default=None,
        metavar="PEM",
        help="the certificate's private key (BATON_TLS_PRIVATE_KEY)",
    )
    security.add_argument(
        "--no-tls-verify-name",
        dest="tls_verify_name",
        action="store_const",
        const=False,
        default=None,
        help="do not check that the router's certificate names the host dialled",
    )
    security.add_argument(
        "--username",
        default=None,
        help="Zenoh user/password authentication: the user name (BATON_USERNAME)",
    )
    security.add_argument(
        "--password-file",
        type=Path,
        default=None,
        metavar="FILE",
        help="file holding the password of --username (BATON_PASSWORD_FILE)",
    )
    if long_running:
        group.add_argument(
            "--router-wait",
            dest="router_wait_s",
            type=float,
            default=None,
            metavar="SECONDS",
            help="client mode: wait up to SECONDS at start for a router that is not up yet, "
            "retrying (BATON_ROUTER_WAIT_S; default 0: exit 1 at once)",
        )
    group.add_argument(
        "--settings",
        type=Path,
        default=None,
        metavar="FILE",
        help="YAML/JSON settings file (or BATON_SETTINGS); flags and BATON_* variables override it",
    )


def zenoh_flags(args: argparse.Namespace) -> dict[str, Any]:
    """The shared Zenoh flags the user gave, by settings field name."""
    return {
        name: getattr(args, name)
        for name in ZENOH_FLAG_NAMES
        if getattr(args, name, None) is not None
    }


def zenoh_settings_from_args(args: argparse.Namespace) -> ZenohSettings:
    """Validated settings from the flags, ``BATON_*`` and the settings file."""
    from baton.settings import ZenohSettings, load_settings

    (settings,) = load_settings(
        [ZenohSettings],
        flags=zenoh_flags(args),
        settings_file=getattr(args, "settings", None),
        ignore_unknown_file_keys=True,
    )
    assert isinstance(settings, ZenohSettings)
    return settings


def zenoh_config_from_args(args: argparse.Namespace) -> zenoh.Config:
    from baton.zenoh_config import build_config

    return build_config(zenoh_settings_from_args(args))
