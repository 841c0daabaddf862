"""Every pick the derived ``vito_objects`` database allows holds physically: for each
(placement, hand grasp) pair, the object resting in that placement on the hand's side of
the table is picked with that grasp only, carried 11 cm and put down in the same placement,
in MuJoCo; the other objects stand on the other side, out of the way (the planner does not
see them, ``test_unseen_obstacles.py``). When this was written 46 of the 47 held; the one
that did not is listed in ``KNOWN`` with why (strict: it fails the test once it passes)."""

from __future__ import annotations

import math
from collections.abc import Iterator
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


def _only(db: Database, placement: str, grasp: str) -> Database:
    """``db`` with one placement and one hand grasp of the object: the plan must use them."""
    keep: list[GraspRecord] = []
    for g in db.grasps:
        if g.id in (placement, grasp):
            keep.append(
                g.model_copy(
                    update={"transitions": [t for t in g.transitions if t.to in (placement, grasp)]}
                )
            )
    return db.model_copy(update={"grasps": keep})


def _resting(placement: GraspRecord, xy: tuple[float, float]) -> Pose:
    assert placement.object_in_end_effector is not None
    T = from_pose(placement.object_in_end_effector)  # in the table's frame (axes = world's)
    return Pose(
        position=(xy[0], xy[1], round(TABLE_Z + float(T[2, 3]), 4)),
        quaternion_wxyz=placement.object_in_end_effector.quaternion_wxyz,
    )


@pytest.fixture(scope="module")
def cell() -> Iterator[tuple[Any, Any, list[Any]]]:
    from baton.executor.engine import Executor, ExecutorConfig
    from baton.executor.scene import load_simulation

    sim = load_simulation("vito_objects")
    events: list[Any] = []
    executor = Executor(
        sim, ExecutorConfig(scene="vito_objects", max_replans=0), events=events.append
    )
    try:
        yield sim, executor, events
    finally:
        executor.close()


KNOWN = {
    ("box.table_face_mz", "box.right_y_from_mx"): (
        "the grasp holds through pick, carry and place; the planned retreat (a joint-space "
        "path, not a straight line) sweeps the open hand up to 8 cm along the closing axis "
        "while backing off, a fingertip grazes the standing 15 cm box and it topples: the "
        "retreat's path (the planner's), not the derived grasp"
    ),
}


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
    from baton.scenes.symmetry import pose_error
    from baton.schemas.execution import ExecuteRequest
    from baton.service.geometric.stage import build_cartesian_stage

    sim, executor, events = cell
    db = _only(_database(), placement, grasp)
    records = {g.id: g for g in db.grasps}
    obj, hand = records[grasp].object, records[grasp].end_effector
    side = 1.0 if hand.startswith("left") else -1.0
    parked = {o: Pose(position=(x, side * -y, z)) for o, (x, y, z) in PARKED.items() if o != obj}
    planner = Planner(
        db,
        version="one-grasp",
        cartesian=build_cartesian_stage(db, "vito_objects", BUDGETS),
        max_rounds=BUDGETS.max_rounds,
    )
    errors = []
    for a, b in PAIRS:
        start = _resting(records[placement], (a[0], side * a[1]))
        target = _resting(records[placement], (b[0], side * b[1]))
        reply = planner.plan(
            PlanRequest(
                object=obj,
                start=Endpoint(pose=start),
                target=Endpoint(pose=target),
                level="cartesian",
                seed=1,
            )
        )
        if reply.ok:
            break
        assert reply.error is not None and reply.error.code == "no_plan", reply.error
        errors.append(reply.error.message)
    assert reply.ok and reply.plan is not None, errors
    assert [s.grasp for s in reply.plan.states] == [placement, grasp, placement]
    assert executor.reset({obj: start, **parked}).ok
    events.clear()
    assert executor.submit(ExecuteRequest(object=obj, plan=reply.plan)).ok
    assert executor.wait_idle(300)
    assert events[-1].kind == "plan_done", [(e.kind, e.message) for e in events if e.message]
    err = pose_error(sim.object_pose(obj), target, sim.index.symmetry(obj))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)
