"""``baton demo``: a scene's experiments (the paper's on Vito by default), end to end, in one
process (planner, executor and viewer on an embedded peer-to-peer Zenoh)."""

from __future__ import annotations

import argparse

from baton.cli.numbers import seconds
from baton.settings import DEFAULT_SCENE


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    from baton.cli.commands.plan import _pose

    p = sub.add_parser(
        "demo",
        help="run a scene's experiments: plan, execute in MuJoCo, measure (one process)",
        description=(
            "Starts a planner on a scene and its database, a MuJoCo executor and a Rerun "
            "recorder on an embedded peer-to-peer Zenoh, then runs the scene's experiments "
            "(its demo.yaml) through Zenoh, as a client would. Without --scene: the paper's "
            f"experiments on {DEFAULT_SCENE} (experiment 1: upright cylinder right -> left, "
            "aerial handoff; experiment 2: lying cylinder, the table as temporary support). "
            "Exits non-zero if an experiment fails."
        ),
    )
    p.add_argument(
        "--db",
        default=None,
        help="database (default: the one the scene's demo.yaml names; vito_cylinder for vito)",
    )
    p.add_argument(
        "--scene",
        default=None,
        help=(
            "scene the planner plans for and the executor simulates, a shipped name or a "
            f"folder (default {DEFAULT_SCENE})"
        ),
    )
    p.add_argument(
        "--object",
        default=None,
        help=(
            "object of --start-pose/--target-pose and --trials (default: the scene demo's, "
            "else the database's only object)"
        ),
    )
    p.add_argument("--json", action="store_true", help="print the summary as one JSON document")
    p.add_argument("--start-pose", type=_pose, default=None, metavar="X,Y,Z[,QW,QX,QY,QZ]")
    p.add_argument("--target-pose", type=_pose, default=None, metavar="X,Y,Z[,QW,QX,QY,QZ]")
    p.add_argument(
        "--trials",
        type=int,
        default=0,
        help=(
            "run N random start/target pairs with a semantic path instead; report planning, "
            "execution and end-to-end success (every planner failure counts)"
        ),
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the random pairs (default 0)")
    p.add_argument(
        "--faces",
        choices=("any", "same"),
        default="any",
        help=(
            "random pairs: each end rests on any placement of the database (default: the "
            "object may have to be turned over or moved to another surface), or both on the "
            "same one, in two different workspaces"
        ),
    )
    p.add_argument("--realtime", action="store_true", help="pace the simulation to the wall clock")
    p.add_argument("--max-replans", type=int, default=3, help="replans per plan (default 3)")
    p.add_argument(
        "--no-servo",
        dest="servo",
        action="store_false",
        help="the executor runs plans' trajectories as they are (see baton execute --help)",
    )
    p.add_argument(
        "--plan-timeout", type=seconds, default=120.0, help="seconds per planning request"
    )
    out = p.add_mutually_exclusive_group()
    out.add_argument(
        "--save",
        "--record",
        dest="record",
        default="demo.rrd",
        metavar="FILE.rrd",
        help="Rerun recording (default demo.rrd; open it with `rerun demo.rrd`)",
    )
    out.add_argument(
        "--serve",
        action="store_true",
        help="serve Rerun's web viewer (and gRPC) instead of recording; the URL is printed",
    )
    out.add_argument("--no-record", action="store_true", help="neither record nor serve")
    p.add_argument("--web-port", type=int, default=9090, help="web viewer port with --serve")
    p.add_argument("--grpc-port", type=int, default=9876, help="gRPC port with --serve")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from baton.cli.demo_runner import run_demo

    return run_demo(args)
