"""``baton scene``: the scenes a binding describes.

``baton scene list`` names the shipped scenes (``baton/scenes/<name>/binding.yaml``).
``baton scene check SCENE`` loads a scene (a shipped name, a folder or a ``binding.yaml``),
validating its binding against its MJCF (``contracts/scene-binding.md``), and prints its
hands (arm joints, tool frame, gripper actuators, fingers and reach: the share of seeded
tool poses above the surfaces each hand reaches by IK, and its radius), its surfaces (top
face extent and height), its objects (shape, size, symmetry) and its home. Exit 0 when the
binding is valid, 2 with the loader's message when it is not. A valid binding that will not
work gets a warning: a hand whose gripper ``baton db derive`` cannot model (pads not on both
sides of the tool frame's x axis, fewer than two finger geoms), a hand that reaches none of
the sampled poses, geoms of the robot within the collision margin at home (the planner checks
them for contact only, or never if they touch), a
surface whose top face (its geom's bounding box) the geom covers less than 95% of (a round or
irregular table: placements may be sampled off its edge).
"""

from __future__ import annotations

import argparse
import json
from typing import Any


def register(subparsers: Any) -> None:
    p = subparsers.add_parser(
        "scene",
        help="list the shipped scenes or check a scene binding against its MJCF",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    sub = p.add_subparsers(dest="scene_command", metavar="SUBCOMMAND", required=True)
    listing = sub.add_parser("list", help="the shipped scenes")
    listing.add_argument("--json", action="store_true", help="print them as JSON")
    listing.set_defaults(func=run_list)
    check = sub.add_parser(
        "check",
        help="validate a binding against its MJCF and describe the scene",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    check.add_argument("scene", help="a shipped scene name, a scene folder or a binding.yaml")
    check.add_argument(
        "--samples",
        type=int,
        default=20,
        help="IK samples per hand and surface for the reach (default 20; 0 skips it)",
    )
    check.add_argument("--seed", type=int, default=0, help="seed of the reach sample (default 0)")
    check.add_argument("--json", action="store_true", help="print the report as JSON")
    check.set_defaults(func=run_check)


def run_list(args: argparse.Namespace) -> int:
    from baton.scenes.loader import available_scenes, scenes_dir

    names = available_scenes()
    if args.json:
        print(json.dumps([{"scene": n, "folder": str(scenes_dir() / n)} for n in names], indent=2))
    else:
        for n in names:
            print(f"{n:<16} {scenes_dir() / n}")
    return 0


def run_check(args: argparse.Namespace) -> int:
    from baton.cli.scene_check import render, scene_report
    from baton.scenes.loader import load_scene
    from baton.schemas.errors import SceneError

    try:
        if args.samples < 0:
            raise SceneError(f"--samples must be 0 or more, got {args.samples}")
        scene = load_scene(args.scene)
    except SceneError as exc:
        if not args.json:
            raise  # exit 2 with its message (baton.cli.main)
        print(json.dumps({"ok": False, "error": exc.message}, indent=2))
        return 2
    report = scene_report(scene, samples=args.samples, seed=args.seed)
    print(json.dumps({"ok": True, **report}, indent=2) if args.json else render(report))
    return 0
