"""The shipped, derived ``vito_objects`` database (cylinder, 5 x 5 x 15 cm box, sphere on
the ``vito_objects`` scene): it is what ``baton db derive`` writes, and it plans at the
cartesian level what the cylinder-only database cannot, such as turning the box over."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from baton.databases import shipped_database
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.planner import Planner
from tests.derive.placed import assert_left_in_place, others_at
from tests.derive.shipped import assert_derive_writes_the_shipped_file

H = math.sqrt(0.5)


@pytest.fixture(scope="module")
def planner() -> Planner:
    return build_planner(shipped_database("vito_objects"), "vito_objects")


def _plan(  # type: ignore[no-untyped-def]
    planner: Planner,
    obj: str,
    start: Pose,
    target: Pose,
    obstacles: dict[str, Pose] | None = None,
):
    reply = planner.plan(
        PlanRequest(
            object=obj,
            start=Endpoint(pose=start),
            target=Endpoint(pose=target),
            level="cartesian",
            seed=1,
            obstacles=obstacles,
        )
    )
    assert reply.ok, reply.error
    assert reply.plan.cartesian is not None and reply.plan.cartesian.steps
    return reply.plan


def test_the_box_is_turned_over_by_a_table_regrasp(planner: Planner) -> None:
    plan = _plan(
        planner,
        "box",
        Pose(position=(0.52, -0.27, 0.775)),
        Pose(position=(0.55, -0.30, 0.775), quaternion_wxyz=(0.0, 1.0, 0.0, 0.0)),
    )
    assert plan.states[0].grasp == "box.table_face_mz"
    assert plan.states[-1].grasp == "box.table_face_pz"


def test_the_box_goes_from_standing_right_to_lying_left(planner: Planner) -> None:
    plan = _plan(
        planner,
        "box",
        Pose(position=(0.52, -0.27, 0.775)),
        Pose(position=(0.52, 0.27, 0.725), quaternion_wxyz=(H, 0.0, -H, 0.0)),
    )
    assert plan.states[-1].workspace == "left" and plan.states[-1].grasp == "box.table_face_mx"


def test_cylinder_upright_to_lying_which_the_hand_written_database_cannot(
    planner: Planner, vito_path: Path
) -> None:
    start = Pose(position=(0.52, -0.27, 0.80))
    target = Pose(position=(0.52, 0.27, 0.735), quaternion_wxyz=(H, 0.0, H, 0.0))
    plan = _plan(planner, "cylinder", start, target)
    assert plan.states[-1].grasp == "cylinder.table_lying"
    old = Planner.from_path(vito_path).plan(
        PlanRequest(object="cylinder", start=Endpoint(pose=start), target=Endpoint(pose=target))
    )
    assert not old.ok and old.error is not None and old.error.code == "no_plan"


def test_the_sphere_moves_across(planner: Planner) -> None:
    plan = _plan(
        planner, "sphere", Pose(position=(0.52, -0.27, 0.74)), Pose(position=(0.52, 0.27, 0.74))
    )
    assert plan.states[-1].workspace == "left"


@pytest.mark.slow
def test_the_shipped_file_is_what_derive_writes(tmp_path: Path) -> None:
    assert_derive_writes_the_shipped_file("vito_objects", "vito_objects", tmp_path)


@pytest.mark.parametrize(
    ("obj", "target"),
    [
        # turn the box over where it stands (a table regrasp)
        ("box", Pose(position=(0.55, 0.30, 0.775), quaternion_wxyz=(0.0, 1.0, 0.0, 0.0))),
        # the cylinder across the table, clear of the box standing there (an
        # obstacle of the plan, left where it stands)
        ("cylinder", Pose(position=(0.62, 0.42, 0.80))),
    ],
)
def test_derived_plans_execute_physically(obj: str, target: Pose) -> None:
    """Planned by a fresh planner (no pose memory from the other tests), executed in MuJoCo."""
    from baton.executor.engine import Executor, ExecutorConfig
    from baton.executor.scene import load_simulation
    from baton.scenes.symmetry import pose_error
    from baton.schemas.execution import ExecuteRequest

    sim = load_simulation("vito_objects")
    planner = build_planner(shipped_database("vito_objects"), "vito_objects")
    others = others_at(sim, obj)
    plan = _plan(planner, obj, sim.object_pose(obj), target, others)  # as MuJoCo has them
    events: list = []  # type: ignore[type-arg]
    executor = Executor(
        sim, ExecutorConfig(scene="vito_objects", max_replans=0), events=events.append
    )
    try:
        assert executor.submit(ExecuteRequest(object=obj, plan=plan)).ok
        assert executor.wait_idle(300)
    finally:
        executor.close()
    assert events[-1].kind == "plan_done", [(e.kind, e.message) for e in events if "fail" in e.kind]
    err = pose_error(sim.object_pose(obj), target, sim.index.symmetry(obj))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)
    assert_left_in_place(sim, others)
