"""The Twin6 demo experiments (``baton/scenes/twin6/demo.yaml``) end to end on the real parts:
planned at the cartesian level on the derived ``twin6_cylinder`` database (mink IK, MuJoCo
collision checks, OMPL), executed physically in MuJoCo by the executor (position actuators,
friction grasps, no welds), from where only one hand reaches to where only the other hand
does: one handoff through the air, final error <= 1 cm / 5 deg."""

from __future__ import annotations

import math
import time

import pytest
import yaml

from baton.databases import shipped_database
from baton.scenes.loader import scenes_dir
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest

GIVER = {"experiment-1": ("right_hand", "left_hand"), "experiment-2": ("left_hand", "right_hand")}


def _demo() -> dict:  # type: ignore[type-arg]
    text = (scenes_dir() / "twin6" / "demo.yaml").read_text(encoding="utf-8")
    return yaml.safe_load(text)  # type: ignore[no-any-return]


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(GIVER))
def test_twin6_hands_the_cylinder_over_physically(
    name: str, capsys: pytest.CaptureFixture[str]
) -> None:
    from baton.executor.engine import Executor, ExecutorConfig
    from baton.executor.scene import load_simulation
    from baton.scenes.symmetry import pose_error
    from baton.schemas.execution import ExecuteRequest
    from baton.service.factory import build_planner

    demo = _demo()
    (experiment,) = [e for e in demo["experiments"] if e["name"] == name]
    start, target = Pose(**experiment["start"]), Pose(**experiment["target"])

    sim = load_simulation("twin6")
    sim.reset(object_poses={"cylinder": start})
    planner = build_planner(shipped_database(demo["database"]), "twin6")
    began = time.perf_counter()
    reply = planner.plan(
        PlanRequest(
            object=experiment["object"],
            start=Endpoint(pose=sim.object_pose("cylinder")),
            target=Endpoint(pose=target),
            level="cartesian",
            seed=1,
        )
    )
    planning_s = time.perf_counter() - began
    assert reply.ok, reply.error
    plan = reply.plan
    assert plan is not None and plan.cartesian is not None
    cartesian = plan.cartesian
    kinds = [a.kind for a in plan.actions]
    assert kinds.count("handoff") == 1, kinds
    assert plan.states[0].end_effector == "table" and plan.states[-1].end_effector == "table"
    hands = [s.end_effector for s in plan.states if s.end_effector != "table"]
    assert (hands[0], hands[-1]) == GIVER[name]

    events: list = []  # type: ignore[type-arg]
    executor = Executor(sim, ExecutorConfig(scene="twin6", max_replans=0), events=events.append)
    try:
        assert executor.submit(ExecuteRequest(object="cylinder", plan=plan)).ok
        assert executor.wait_idle(300)
    finally:
        executor.close()
    assert events[-1].kind == "plan_done", [(e.kind, e.message) for e in events if "fail" in e.kind]
    err = pose_error(sim.object_pose("cylinder"), target, sim.index.symmetry("cylinder"))
    assert err.position_m <= 0.01 and err.orientation_rad <= math.radians(5)
    assert sim.touching("cylinder") == {"table"}
    with capsys.disabled():
        print(
            f"\ntwin6 {name}: {' -> '.join(kinds)}; planning {planning_s:.2f} s, "
            f"plan {cartesian.duration:.2f} s simulated, final error "
            f"{1000 * err.position_m:.1f} mm / {math.degrees(err.orientation_rad):.2f} deg"
        )
