"""The :class:`zenoh.Config` of a Baton process, built from its validated ``ZenohSettings``.

The flags themselves (``--mode/--listen/--connect/--config/--prefix/--multicast``) are in
``baton/cli/zenoh_args.py``; settings come from flags, ``BATON_*`` variables and a settings
file (``baton/settings.py``). Config rules, applied in this order:

1. ``--config FILE`` (JSON5) is loaded first, if given;
2. ``mode`` is set when given; ``listen/endpoints`` and ``connect/endpoints`` are set when
   non-empty (replacing the file's);
3. ``scouting/multicast/enabled`` is always set: ``false`` unless ``--multicast`` (or
   ``multicast: true``) asks for it, so that processes only meet through explicit endpoints.

"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    import zenoh

    from baton.settings import ZenohSettings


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
    except zenoh.ZError as exc:
        raise SettingsError(f"invalid Zenoh settings: {exc}") from exc
    return config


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
