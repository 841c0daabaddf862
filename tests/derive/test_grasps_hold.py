"""Every pick the derived ``vito_objects`` database allows holds physically: for each
(placement, hand grasp) pair, the object resting in that placement on the hand's side of
the table is picked with that grasp only, carried 11 cm and put down in the same placement,
in MuJoCo; the other objects stand on the other side, out of the way (the planner does not
see them, ``test_unseen_obstacles.py``). Each handoff too: picked by the giver on its side,
handed over, put down by the receiver on the other side. When this was written 46 of the 47
picks and 23 of the 24 handoffs did; since retreats keep to their line, all 47 picks do;
the handoff that does not is in ``KNOWN_HANDOFFS`` with why (strict: such a test fails once
it passes)."""

from __future__ import annotations

import math
from typing import Any

import pytest

from baton.databases import shipped_database
from baton.derive.poses import from_pose
from baton.schemas.common import Pose
from baton.schemas.database import Database, GraspRecord
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.database import read_yaml
from baton.service.geometric.settings import GeometricSettings
from baton.service.planner import Planner

TABLE_Z = 0.70
BUDGETS = GeometricSettings(motion_budget_s=60.0, max_checks=20_000)
# where the object may be picked and put down, on the hand's side (y mirrored for the
# right): the first (start, target) pair the planner finds a plan for is executed (a pose
# the arm cannot reach is the capability map's business, not a grasp that fails to hold)
SPOTS = [(0.55, 0.40), (0.65, 0.45), (0.50, 0.32), (0.62, 0.34), (0.52, 0.50), (0.70, 0.52)]
PAIRS = [(a, b) for a in SPOTS for b in SPOTS if a != b and math.dist(a, b) > 0.07][:10]
# the objects not under test, parked on the other side of the table
PARKED = {"box": (0.85, 0.55, 0.775), "cylinder": (0.85, 0.38, 0.80), "sphere": (0.70, 0.58, 0.74)}


def _database() -> Database:
    return read_yaml(shipped_database("vito_objects"))


def _picks() -> list[tuple[str, str]]:
    db = _database()
    movable = {e.id: e.movable for e in db.end_effectors}
    return [(g.id, t.to) for g in db.grasps if not movable[g.end_effector] for t in g.transitions]


def _only(db: Database, ids: set[str]) -> Database:
    """``db`` with only the grasps ``ids`` of the object: the plan must use them."""
    keep = [
        g.model_copy(update={"transitions": [t for t in g.transitions if t.to in ids]})
        for g in db.grasps
        if g.id in ids
    ]
    return db.model_copy(update={"grasps": keep})


def _handoffs() -> list[tuple[str, str, str, str]]:
    """(placement picked from, giving grasp, receiving grasp, placement put down on) for
    every handoff, with the first placements that pick the giver and take from the receiver."""
    db = _database()
    movable = {e.id: e.movable for e in db.end_effectors}
    by_id = {g.id: g for g in db.grasps}
    picks = {(g.id, t.to) for g in db.grasps if not movable[g.end_effector] for t in g.transitions}
    out = []
    for g in db.grasps:
        if not movable[g.end_effector]:
            continue
        for t in g.transitions:
            if not movable[by_id[t.to].end_effector]:
                continue
            start = next(p for p, h in sorted(picks) if h == g.id)
            places = [
                x.to for x in by_id[t.to].transitions if not movable[by_id[x.to].end_effector]
            ]
            end = start if start in places else sorted(places)[0]
            out.append((start, g.id, t.to, end))
    return out


def _planner(db: Database) -> Planner:
    from baton.service.geometric.stage import build_cartesian_stage

    return Planner(
        db,
        version="restricted",
        cartesian=build_cartesian_stage(db, "vito_objects", BUDGETS),
        max_rounds=BUDGETS.max_rounds,
    )


def _first_plan(
    planner: Planner, obj: str, poses: list[tuple[Pose, Pose]]
) -> tuple[Any, Pose, Pose]:
    """The first (plan, start, target) the planner finds; a pose no arm reaches is skipped."""
    errors = []
    for start, target in poses:
        reply = planner.plan(
            PlanRequest(
                object=obj,
                start=Endpoint(pose=start),
                target=Endpoint(pose=target),
                level="cartesian",
                seed=1,
            )
        )
        if reply.ok and reply.plan is not None:
            return reply.plan, start, target
        # every semantic plan infeasible at this pair: geometry's failure
        assert reply.error is not None and reply.error.code == "geometric_failure", reply.error
        errors.append(reply.error.message)
    raise AssertionError(f"no pose pair planned: {errors}")


def _execute(
    cell: tuple[Any, Any, list[Any]], obj: str, plan: Any, start: Pose, target: Pose,
    parked: dict[str, Pose],
) -> None:  # fmt: skip
    from baton.scenes.symmetry import pose_error
    from baton.schemas.execution import ExecuteRequest

    sim, executor, events = cell
    assert executor.reset({obj: start, **parked}).ok
    events.clear()
    assert executor.submit(ExecuteRequest(object=obj, plan=plan)).ok
    assert executor.wait_idle(300)
    assert events[-1].kind == "plan_done", [(e.kind, e.message) for e in events if e.message]
    err = pose_error(sim.object_pose(obj), target, sim.index.symmetry(obj))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)


def _resting(placement: GraspRecord, xy: tuple[float, float]) -> Pose:
    assert placement.object_in_end_effector is not None
    T = from_pose(placement.object_in_end_effector)  # in the table's frame (axes = world's)
    return Pose(
        position=(xy[0], xy[1], round(TABLE_Z + float(T[2, 3]), 4)),
        quaternion_wxyz=placement.object_in_end_effector.quaternion_wxyz,
    )


KNOWN: dict[tuple[str, str], str] = {}
"""Picks known not to hold, with why. Empty since straight steps may not stray from the
line (``steps.py``, 2 cm): the one listed here before (``box.right_y_from_mx`` from
``box.table_face_mz``) held its grasp, but its retreat, linking two IK solutions of
different arm configurations, swept the open hand 8 cm sideways into the standing box."""


def _cases() -> list[Any]:
    return [
        pytest.param(
            p,
            g,
            id=f"{g}-from-{p}",
            marks=[pytest.mark.xfail(strict=True, reason=KNOWN[(p, g)])] if (p, g) in KNOWN else [],
        )
        for p, g in _picks()
    ]


@pytest.mark.slow
@pytest.mark.parametrize(("placement", "grasp"), _cases())
def test_the_derived_grasp_picks_carries_and_places(
    placement: str, grasp: str, cell: tuple[Any, Any, list[Any]]
) -> None:
    db = _only(_database(), {placement, grasp})
    records = {g.id: g for g in db.grasps}
    obj, hand = records[grasp].object, records[grasp].end_effector
    side = 1.0 if hand.startswith("left") else -1.0
    parked = {o: Pose(position=(x, side * -y, z)) for o, (x, y, z) in PARKED.items() if o != obj}
    poses = [
        (
            _resting(records[placement], (a[0], side * a[1])),
            _resting(records[placement], (b[0], side * b[1])),
        )
        for a, b in PAIRS
    ]
    plan, start, target = _first_plan(_planner(db), obj, poses)
    assert [s.grasp for s in plan.states] == [placement, grasp, placement]
    _execute(cell, obj, plan, start, target, parked)


# the objects not under test during a handoff: at the far end of the table, off both sides
PARKED_FAR = {
    "box": (0.90, 0.58, 0.775),
    "cylinder": (0.90, -0.58, 0.80),
    "sphere": (0.90, 0.0, 0.74),
}


KNOWN_HANDOFFS: dict[tuple[str, str], str] = {}
"""Handoffs that do not plan or hold yet, with why (none: every derived handoff holds)."""


@pytest.mark.slow
@pytest.mark.parametrize(
    ("start", "giver", "receiver", "end"),
    [
        pytest.param(
            *h,
            id=f"{h[1]}-to-{h[2]}",
            marks=[pytest.mark.xfail(strict=True, reason=KNOWN_HANDOFFS[h[1:3]])]
            if h[1:3] in KNOWN_HANDOFFS
            else [],
        )
        for h in _handoffs()
    ],
)
def test_the_derived_handoff_holds(
    start: str, giver: str, receiver: str, end: str, cell: tuple[Any, Any, list[Any]]
) -> None:
    """Picked with the giver on its side, handed to the receiver, put down on the other side."""
    chain = {start: {giver}, giver: {receiver}, receiver: {end}, end: set()}
    chain[start] = {giver}  # no table regrasp instead
    db = _database()
    db = db.model_copy(
        update={
            "grasps": [
                g.model_copy(
                    update={"transitions": [t for t in g.transitions if t.to in chain[g.id]]}
                )
                for g in db.grasps
                if g.id in {start, giver, receiver, end}
            ]
        }
    )
    records = {g.id: g for g in db.grasps}
    obj = records[giver].object
    side = 1.0 if records[giver].end_effector.startswith("left") else -1.0
    parked = {o: Pose(position=p) for o, p in PARKED_FAR.items() if o != obj}
    poses = [
        (
            _resting(records[start], (a[0], side * a[1])),
            _resting(records[end], (b[0], -side * b[1])),
        )
        for a, b in PAIRS
    ]
    plan, s0, t0 = _first_plan(_planner(db), obj, poses)
    grasps = [s.grasp for s in plan.states]
    assert giver in grasps and receiver in grasps and grasps.index(giver) < grasps.index(receiver)
    assert any(a.kind == "handoff" for a in plan.actions)
    _execute(cell, obj, plan, s0, t0, parked)
