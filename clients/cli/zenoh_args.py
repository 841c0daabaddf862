"""Zenoh connection flags shared by every Baton process (``--mode/--listen/--connect/...``).

Minimal version: the service work extends it (settings from environment and file).
"""

from __future__ import annotations

import argparse
from typing import Any


def add_zenoh_arguments(parser: argparse.ArgumentParser) -> None:
    g = parser.add_argument_group("zenoh")
    g.add_argument(
        "--prefix", default="baton", help="key prefix of the robot cell (default: baton)"
    )
    g.add_argument("--mode", choices=["peer", "client", "router"], default="peer")
    g.add_argument("--listen", action="append", default=[], metavar="ENDPOINT")
    g.add_argument("--connect", action="append", default=[], metavar="ENDPOINT")
    g.add_argument("--config", default=None, metavar="FILE", help="zenoh JSON5 config file")


def zenoh_config_from_args(args: argparse.Namespace) -> Any:
    import json

    import zenoh

    conf = zenoh.Config.from_file(args.config) if args.config else zenoh.Config()
    conf.insert_json5("mode", json.dumps(args.mode))
    if args.listen:
        conf.insert_json5("listen/endpoints", json.dumps(args.listen))
    if args.connect:
        conf.insert_json5("connect/endpoints", json.dumps(args.connect))
        conf.insert_json5("scouting/multicast/enabled", "false")
    return conf
