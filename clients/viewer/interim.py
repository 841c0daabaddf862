"""INTERIM: what the viewer needs from the service helper's work before it lands on main.

``schemas/keys.py`` (key expressions), ``schemas.wire.PlanPublication`` (the payload of
``PREFIX/plans/*``) and ``clients/zenoh_config.py`` (the shared ``--mode/--listen/--connect/
--config/--prefix`` flags) are being written on the ``service`` branch. This module mirrors
the parts the viewer uses, with the same names and fields, so switching is a change of
imports; delete it once they are on main.
"""

from __future__ import annotations

import argparse
import json
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from schemas.common import Id, Strict
from schemas.wire import Level, Plan

if TYPE_CHECKING:
    import zenoh


class PlanPublication(Strict):
    """Published on ``PREFIX/plans/semantic`` and ``PREFIX/plans/cartesian``."""

    request_id: str | None = None
    planner_id: str | None = None
    object: Id
    level: Level
    database_version: str
    plan: Plan
    execute: bool = False


@dataclass(frozen=True)
class Keys:
    prefix: str = "baton"

    @property
    def info(self) -> str:
        return f"{self.prefix}/info"

    @property
    def graph(self) -> str:
        return f"{self.prefix}/graph"

    @property
    def plans(self) -> str:
        return f"{self.prefix}/plans/*"

    @property
    def plans_semantic(self) -> str:
        return f"{self.prefix}/plans/semantic"

    @property
    def plans_cartesian(self) -> str:
        return f"{self.prefix}/plans/cartesian"

    @property
    def execution(self) -> str:
        return f"{self.prefix}/execution/**"

    @property
    def execution_state(self) -> str:
        return f"{self.prefix}/execution/state"

    @property
    def execution_events(self) -> str:
        return f"{self.prefix}/execution/events"

    @property
    def alive(self) -> str:
        return f"{self.prefix}/alive/**"

    def alive_viewer(self, viewer_id: str) -> str:
        return f"{self.prefix}/alive/viewer/{viewer_id}"


def add_zenoh_arguments(parser: argparse.ArgumentParser) -> None:
    group = parser.add_argument_group("zenoh")
    group.add_argument("--mode", choices=["peer", "client", "router"], default=None)
    group.add_argument("--listen", "-l", action="append", default=None, metavar="ENDPOINT")
    group.add_argument("--connect", "-e", action="append", default=None, metavar="ENDPOINT")
    group.add_argument("--config", type=Path, default=None, metavar="ZENOH_JSON5")
    group.add_argument(
        "--prefix", default=None, help="key prefix of the robot cell (default: baton)"
    )
    group.add_argument("--multicast", action="store_const", const=True, default=None)


def build_config(args: argparse.Namespace) -> zenoh.Config:
    import zenoh

    config = zenoh.Config.from_file(str(args.config)) if args.config else zenoh.Config()
    if args.mode is not None:
        config.insert_json5("mode", json.dumps(args.mode))
    if args.listen:
        config.insert_json5("listen/endpoints", json.dumps(args.listen))
    if args.connect:
        config.insert_json5("connect/endpoints", json.dumps(args.connect))
    config.insert_json5("scouting/multicast/enabled", json.dumps(bool(args.multicast)))
    return config
