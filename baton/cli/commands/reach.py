"""``baton reach``: check a database's workspaces against the robot by IK sampling.

For every hand, grasp (with a pick/place partner on a surface) and workspace it samples
object poses resting in the workspace and reports the share of positions where the hand
can approach, grasp and lift the object without collisions; then every hand-to-hand
transition in the workspaces both hands reach. ``listed`` says whether the database's
reachability table claims the workspace for the hand. Exit 0 when every listed cell is
reachable at every sampled position, 1 otherwise, 2 for bad input. Progress goes to stderr
(a bar on a terminal, plain lines otherwise).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from baton.settings import DEFAULT_SCENE

DEFAULT_DB = Path("vito_cylinder")  # the shipped database of that name


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "reach",
        help="check which workspaces each hand reaches with each grasp (IK sampling)",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument(
        "--db", type=Path, default=DEFAULT_DB, help=f"DB.yaml or DB.db (default {DEFAULT_DB})"
    )
    p.add_argument(
        "--scene",
        help="scene name or folder (default: the shipped scene the database was derived from, "
        f"else {DEFAULT_SCENE})",
    )
    p.add_argument("--object", help="object id (default: the database's first object)")
    p.add_argument(
        "--positions", type=int, default=10, help="object positions per workspace (default 10)"
    )
    p.add_argument(
        "--rotations",
        type=int,
        default=8,
        help="rotations about the normal per position (default 8)",
    )
    p.add_argument(
        "--handoff-samples", type=int, default=10, help="object poses per handoff cell (default 10)"
    )
    p.add_argument(
        "--listed-only", action="store_true", help="only the workspaces the database lists per hand"
    )
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--json", action="store_true", help="print the cells as JSON")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import numpy as np

    from baton.cli.progress import progress
    from baton.scenes.loader import load_scene
    from baton.schemas.errors import BatonError
    from baton.service.database import load_database
    from baton.service.factory import default_scene
    from baton.service.geometric.reachability import Reachability

    try:
        db = load_database(args.db).db
        scene = load_scene(args.scene or default_scene(db, args.db))
        reach = Reachability(scene, db, object_id=args.object)
    except BatonError as exc:
        print(f"baton reach: {exc.message}", file=sys.stderr)
        return 2
    rng = np.random.default_rng(args.seed)
    listed = {e.id: set(e.workspaces) for e in db.end_effectors}
    cells = []
    handoffs = []
    with progress("baton reach", None) as bar:
        for cell in reach.survey(
            rng,
            positions=args.positions,
            rotations=args.rotations,
            all_workspaces=not args.listed_only,
        ):
            cells.append(cell)
            bar.advance(1, f"{cell.end_effector} {cell.grasp} {cell.workspace}")
        for handoff in reach.handoffs(rng, samples=args.handoff_samples):
            handoffs.append(handoff)
            bar.advance(1, f"handoff {handoff.giver_grasp} -> {handoff.receiver_grasp}")
    complete = all(
        c.reachable == c.positions for c in cells if c.workspace in listed[c.end_effector]
    )
    if args.json:
        out = {
            "cells": [
                {
                    "end_effector": c.end_effector,
                    "grasp": c.grasp,
                    "workspace": c.workspace,
                    "listed": c.workspace in listed[c.end_effector],
                    "positions": c.positions,
                    "reachable": c.reachable,
                    "rotation_fraction": round(c.rotation_fraction, 3),
                }
                for c in cells
            ],
            "handoffs": [
                {
                    "giver_grasp": h.giver_grasp,
                    "receiver_grasp": h.receiver_grasp,
                    "workspace": h.workspace,
                    "samples": h.samples,
                    "feasible": h.feasible,
                }
                for h in handoffs
            ],
        }
        print(json.dumps(out, indent=2))
    else:
        # columns as wide as their longest entry (long grasp ids pushed the others right)
        wh = max([4, *(len(c.end_effector) for c in cells)])
        wg = max([5, *(len(c.grasp) for c in cells)])
        ww = max([9, *(len(c.workspace) for c in cells)])
        print(
            f"{'hand':{wh}} {'grasp':{wg}} {'workspace':{ww}} {'listed':6} {'positions':>10} "
            f"{'rotations':>10}"
        )
        for c in cells:
            mark = "yes" if c.workspace in listed[c.end_effector] else "no"
            print(
                f"{c.end_effector:{wh}} {c.grasp:{wg}} {c.workspace:{ww}} {mark:6} "
                f"{c.reachable:>4}/{c.positions:<5} {100 * c.rotation_fraction:>9.0f}%"
            )
        for h in handoffs:
            print(
                f"handoff {h.giver_grasp} -> {h.receiver_grasp} in {h.workspace}: {h.feasible}/{h.samples} poses"
            )
    return 0 if complete else 1
