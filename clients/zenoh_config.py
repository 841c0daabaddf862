"""The Zenoh flags every Baton process shares, and the :class:`zenoh.Config` they build.

As in the zenoh-python examples, one module owns ``--mode``, ``--listen``, ``--connect`` and
``--config``; Baton adds ``--prefix`` (the key prefix of a robot cell), ``--multicast`` and
``--settings``. Flags default to ``None`` so that :func:`zenoh_flags` returns only those the
user gave; environment variables and a settings file fill the rest (``clients.settings``).

Config rules, applied in this order:

1. ``--config FILE`` (JSON5) is loaded first, if given;
2. ``mode`` is set when given; ``listen/endpoints`` and ``connect/endpoints`` are set when
   non-empty (replacing the file's);
3. ``scouting/multicast/enabled`` is always set: ``false`` unless ``--multicast`` (or
   ``multicast: true``) asks for it, so that processes only meet through explicit endpoints.

This module imports neither pydantic nor zenoh at import time (the CLI builds its parser on
every start).
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import zenoh

    from clients.settings import ZenohSettings

ZENOH_FLAG_NAMES = ("mode", "listen", "connect", "config", "prefix", "multicast")


def add_zenoh_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the shared Zenoh flags (and ``--settings``) to ``parser``."""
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
    group.add_argument(
        "--settings",
        type=Path,
        default=None,
        metavar="FILE",
        help="YAML/JSON settings file (also BATON_SETTINGS); flags and BATON_* variables override it",
    )


def zenoh_flags(args: argparse.Namespace) -> dict[str, Any]:
    """The shared Zenoh flags the user gave, by settings field name."""
    return {
        name: getattr(args, name)
        for name in ZENOH_FLAG_NAMES
        if getattr(args, name, None) is not None
    }


def build_config(settings: ZenohSettings) -> zenoh.Config:
    """A :class:`zenoh.Config` following the module's rules."""
    import zenoh

    from clients.settings import SettingsError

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
    except zenoh.ZError as exc:
        raise SettingsError(f"invalid Zenoh settings: {exc}") from exc
    return config


def loopback_config(
    *, listen: list[str] | None = None, connect: list[str] | None = None, mode: str = "peer"
) -> zenoh.Config:
    """A config with explicit endpoints and no multicast (tests, benchmarks, the demo)."""
    from clients.settings import ZenohSettings

    config = build_config(
        ZenohSettings.model_validate({"mode": mode, "listen": listen or [], "connect": connect or []})
    )
    # An explicit empty list: a session that only connects opens no listener of its own.
    config.insert_json5("listen/endpoints", json.dumps(listen or []))
    return config
