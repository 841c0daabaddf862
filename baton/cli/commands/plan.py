"""``baton plan``: one plan request, in-process (``--db``) or to a running service."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

from baton.cli.numbers import seconds
from baton.schemas.errors import REQUEST_ERROR_CODES

if TYPE_CHECKING:
    from baton.schemas.execution import ExecutionEvent
    from baton.schemas.wire import PlanReply, PlanRequest


def _pose(text: str) -> dict[str, list[float]]:
    try:
        values = [float(v) for v in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(
            f"pose {text!r} must be X,Y,Z or X,Y,Z,QW,QX,QY,QZ (numbers)"
        ) from None
    if len(values) == 3:
        return {"position": values, "quaternion_wxyz": [1.0, 0.0, 0.0, 0.0]}
    if len(values) == 7:
        return {"position": values[:3], "quaternion_wxyz": values[3:]}
    raise argparse.ArgumentTypeError(
        f"pose {text!r} has {len(values)} numbers; give X,Y,Z or X,Y,Z,QW,QX,QY,QZ"
    )


def _obstacle(text: str) -> tuple[str, dict[str, list[float]]]:
    name, sep, pose = text.partition("=")
    if not sep or not name:
        raise argparse.ArgumentTypeError(
            f"obstacle {text!r} must be NAME=X,Y,Z or NAME=X,Y,Z,QW,QX,QY,QZ, e.g. box=0.5,0.2,0.775"
        )
    return name, _pose(pose)


def _state(text: str) -> dict[str, str]:
    parts = text.split(":")
    if len(parts) != 3 or not all(parts):
        raise argparse.ArgumentTypeError(
            f"state {text!r} must be END_EFFECTOR:GRASP:WORKSPACE, e.g. e1:g3:w3"
        )
    return {"end_effector": parts[0], "grasp": parts[1], "workspace": parts[2]}


def register(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "plan",
        help="plan moving an object from a start to a target",
        description="Plan in-process from a database (--db) or ask a running planner over Zenoh.",
    )
    p.add_argument("--object", required=True, help="object id")
    start = p.add_mutually_exclusive_group()
    start.add_argument("--start", type=_state, metavar="E:G:W", help="start state")
    start.add_argument("--start-pose", type=_pose, metavar="X,Y,Z[,QW,QX,QY,QZ]")
    target = p.add_mutually_exclusive_group(required=True)
    target.add_argument("--target", type=_state, metavar="E:G:W", help="target state")
    target.add_argument("--target-pose", type=_pose, metavar="X,Y,Z[,QW,QX,QY,QZ]")
    p.add_argument("--level", choices=["semantic", "cartesian"], default="semantic")
    p.add_argument("--execute", action="store_true", help="also execute (service only)")
    p.add_argument(
        "--wait",
        type=seconds,
        nargs="?",
        const=600.0,
        default=None,
        metavar="SECONDS",
        help="with --execute: follow the execution to its end (at most SECONDS, default "
        "600), print its events, exit 0 only when the plan is done",
    )
    p.add_argument("--seed", type=int, default=None, help="seed of the cartesian planning")
    p.add_argument("--request-id", default=None)
    from baton.cli.costs_arg import add_costs_argument, quality_weight_value

    costs = p.add_mutually_exclusive_group()
    add_costs_argument(costs)
    costs.add_argument(
        "--quality-weight",
        type=quality_weight_value,
        default=None,
        help="add W * (1 - quality) of the receiving grasp to each transition "
        "(the same as --costs quality_weight=W)",
    )
    p.add_argument(
        "--obstacle",
        type=_obstacle,
        action="append",
        default=None,
        metavar="NAME=X,Y,Z[,QW,QX,QY,QZ]",
        help="another object of the scene at a world pose, kept clear of by a cartesian plan "
        "(repeatable; the request's obstacles: with any, only those given)",
    )
    p.add_argument(
        "--scene-obstacles",
        action="store_true",
        help="with --db: the scene's other objects where its scene file puts them (its home "
        "keyframe) are obstacles, besides any --obstacle (which wins for its object)",
    )
    p.add_argument("--json", action="store_true", help="print exactly the PlanReply JSON")
    p.add_argument("--db", default=None, help="plan in-process from this .db or .yaml")
    p.add_argument(
        "--scene",
        default=None,
        help="scene for cartesian plans with --db (default for --level cartesian: the one "
        "the database was derived from, else baton.settings.DEFAULT_SCENE, vito)",
    )
    from baton.cli.zenoh_args import add_zenoh_arguments

    add_zenoh_arguments(p)
    p.add_argument("--timeout", type=seconds, default=10.0, help="seconds to wait for a reply")
    p.set_defaults(func=run)


def build_request(args: argparse.Namespace) -> dict[str, object]:
    request: dict[str, object] = {"object": args.object, "level": args.level}
    if args.start is not None:
        request["start"] = {"state": args.start}
    elif args.start_pose is not None:
        request["start"] = {"pose": args.start_pose}
    request["target"] = (
        {"state": args.target} if args.target is not None else {"pose": args.target_pose}
    )
    if args.execute:
        request["execute"] = True
    if args.seed is not None:
        request["seed"] = args.seed
    if args.request_id is not None:
        request["request_id"] = args.request_id
    if args.obstacle:
        request["obstacles"] = dict(args.obstacle)
    if args.costs is not None:
        request["costs"] = args.costs.model_dump(exclude_unset=True)
    elif args.quality_weight is not None:
        request["costs"] = {"quality_weight": args.quality_weight}
    return request


def run(args: argparse.Namespace) -> int:
    from pydantic import ValidationError

    from baton.schemas.codec import error_reply, reply_for_exception
    from baton.schemas.errors import BatonError
    from baton.schemas.wire import MAX_REQUEST_ID, PlanRequest

    raw = build_request(args)
    try:
        request = PlanRequest.model_validate(raw)
    except ValidationError as exc:
        first = exc.errors()[0]
        where = ".".join(str(p) for p in first["loc"])
        rid = args.request_id
        reply = error_reply(  # the id echoed as the service echoes it: only a valid one
            "invalid_request",
            f"{where}: {first['msg']}",
            request_id=rid if rid is not None and len(rid) <= MAX_REQUEST_ID else None,
        )
        return _emit(reply, args.json)
    if args.execute and args.db is not None:
        print(
            "baton plan: error: --execute sends the plan to a service's executor; with --db "
            "the plan is made here and nothing would run (leave out --db, or --execute)",
            file=sys.stderr,
        )
        return 2
    if args.wait is not None and (not args.execute or args.db is not None):
        print(
            "baton plan: error: --wait follows an execution: it needs --execute, and a "
            "service (not --db)",
            file=sys.stderr,
        )
        return 2
    if args.scene_obstacles and (args.db is None or args.level != "cartesian"):
        print(
            "baton plan: error: --scene-obstacles needs --db and --level cartesian (a service "
            "plans around what its executor sees; give --obstacle NAME=POSE to name objects)",
            file=sys.stderr,
        )
        return 2
    if args.wait is not None:
        return _plan_and_follow(args, request)
    try:
        if args.db is not None:
            reply = _plan_in_process(args, request)
        else:
            reply = _plan_remote(args, request)
    except BatonError as exc:
        reply = reply_for_exception(exc, request_id=request.request_id)
    return _emit(reply, args.json)


def _plan_and_follow(args: argparse.Namespace, request: PlanRequest) -> int:
    """``--execute --wait``: the reply, then the execution's events (text lines, or one JSON
    document each with --json) until the one that ends it; 0 only for ``plan_done``."""
    import uuid

    from baton.cli.zenoh_args import zenoh_settings_from_args
    from baton.client import PlannerClient
    from baton.executions import TERMINAL, ExecutionEvents
    from baton.schemas.codec import reply_for_exception
    from baton.schemas.errors import BatonError
    from baton.schemas.keys import Keys
    from baton.zenoh_config import build_config, open_session

    if request.request_id is None:  # the execution's plan id is the request's id
        request = request.model_copy(update={"request_id": f"cli-{uuid.uuid4().hex[:16]}"})
    plan_id = request.request_id
    assert plan_id is not None
    settings = zenoh_settings_from_args(args)
    try:
        session = open_session(build_config(settings))
    except BatonError as exc:  # as without --wait: a PlanReply saying so
        return _emit(reply_for_exception(exc, request_id=plan_id), args.json)
    with session:
        events = ExecutionEvents(session, Keys(settings.prefix))  # before the plan is sent
        try:
            with PlannerClient(session, prefix=settings.prefix) as client:
                reply = client.plan(request, timeout=args.timeout)
        except BatonError as exc:
            reply = reply_for_exception(exc, request_id=plan_id)
        code = _emit(reply, args.json)
        if code != 0:
            return code
        last = None
        followed: list[ExecutionEvent] = []
        for event in events.follow(plan_id, args.wait):
            followed.append(event)
            last = event
            if args.json:
                sys.stdout.write(event.model_dump_json(exclude_none=True) + "\n")
            else:
                print(_event_line(event))
            sys.stdout.flush()
        events.close()
    gap = _missed_steps(followed)
    if gap:
        print(f"baton plan: warning: {gap}", file=sys.stderr)
    if events.lost is not None and (last is None or last.kind not in TERMINAL):
        print(f"baton plan: error: {events.lost}", file=sys.stderr)
        return 1
    if last is None or last.kind not in TERMINAL:
        print(f"baton plan: error: {unfinished(plan_id, args.wait, last)}", file=sys.stderr)
        return 1
    return 0 if last.kind == "plan_done" else 1


def unfinished(plan_id: str, wait: float, last: ExecutionEvent | None) -> str:
    """Why ``--wait`` ended before the execution did: no event at all, or one under way
    (which asked 'is an executor running?' after the executor had accepted it: operations
    trial)."""
    if last is None:
        why = "(is an executor running? see PREFIX/execution/events)"
    else:
        why = (
            f"(it is still running: the last event was {last.kind}; a longer --wait follows "
            "it to its end, and PREFIX/execution/events has the rest)"
        )
    return f"no end of execution of {plan_id} within {wait:g} s {why}"


def _missed_steps(events: list[ExecutionEvent]) -> str | None:
    """The steps of the last attempt below the last one reached of which no event was
    received (a subscriber cut off, e.g. by a router restart, is not sent what it missed;
    steps of different hands may start out of order, so this is read at the end)."""
    steps = [e for e in events if e.step_index is not None]
    if not steps:
        return None
    attempt = steps[-1].attempt
    seen = {e.step_index for e in steps if e.attempt == attempt}
    missing = sorted(set(range(max(i for i in seen if i is not None))) - seen)
    if not missing:
        return None
    listed = ", ".join(str(i) for i in missing)
    return (
        f"no events of step(s) {listed} were received (lost on the way: the execution went "
        "on without them being seen here)"
    )


def _event_line(event: ExecutionEvent) -> str:
    step = "" if event.step_index is None else f" step {event.step_index + 1} ({event.step_kind})"
    why = f" [{event.reason}]" if event.reason else ""
    text = f": {event.message}" if event.message else ""
    return f"execution {event.kind}{step}{why}{text}"


def _plan_in_process(args: argparse.Namespace, request: PlanRequest) -> PlanReply:
    from baton.service.factory import build_planner

    planner = build_planner(
        args.db, args.scene, scene_of_database=request.level == "cartesian", warm=False
    )
    if args.scene_obstacles and planner.cartesian is not None:
        placed = planner.cartesian.scene_objects
        others = {k: v for k, v in placed.items() if k != request.object}
        request = request.model_copy(update={"obstacles": others | dict(request.obstacles or {})})
    return planner.plan(request)


def _plan_remote(args: argparse.Namespace, request: PlanRequest) -> PlanReply:
    from baton.cli.zenoh_args import zenoh_settings_from_args
    from baton.client import plan_remote
    from baton.zenoh_config import build_config

    settings = zenoh_settings_from_args(args)
    return plan_remote(
        build_config(settings), request, prefix=settings.prefix, timeout=args.timeout
    )


def _emit(reply: PlanReply, as_json: bool) -> int:
    from baton.cli.render import render_reply

    if as_json:
        sys.stdout.write(reply.model_dump_json(exclude_none=False) + "\n")
    else:
        stream = sys.stdout if reply.ok else sys.stderr
        print(render_reply(reply), file=stream)
    if reply.ok:
        return 0
    assert reply.error is not None
    return 2 if reply.error.code in REQUEST_ERROR_CODES else 1
