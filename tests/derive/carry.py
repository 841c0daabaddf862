"""Plan a derived database's object from one resting pose to another and run the plan in
MuJoCo on the scene, as the derivation tests of user scenes check a database."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

from baton.scenes.symmetry import pose_error
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.factory import build_planner
from baton.service.geometric.settings import GeometricSettings

BUDGETS = GeometricSettings(motion_budget_s=60.0, max_checks=20_000)


def carry_in_mujoco(
    db: Path, scene: Path, obj: str, start: Pose, target: Pose, *, seed: int = 1
) -> tuple[Any, Any]:
    """Plan ``obj`` from ``start`` to ``target`` (cartesian, ``seed``), execute it in the
    scene's simulation (no replans) and assert it ended ``plan_done`` within 1 cm and 5
    degrees of ``target``; returns the plan and the simulation."""
    from baton.executor.engine import Executor, ExecutorConfig
    from baton.executor.scene import load_simulation
    from baton.schemas.execution import ExecuteRequest

    sim = load_simulation(f"{scene}/")
    events: list[Any] = []
    config = ExecutorConfig(scene=sim.scene_name, max_replans=0)
    executor = Executor(sim, config, events=events.append)
    try:
        assert executor.reset({obj: start}).ok
        planner = build_planner(db, f"{scene}/", BUDGETS)
        request = PlanRequest(
            object=obj,
            start=Endpoint(pose=start),
            target=Endpoint(pose=target),
            level="cartesian",
            seed=seed,
        )
        reply = planner.plan(request)
        assert reply.ok and reply.plan is not None, reply.error
        assert executor.submit(ExecuteRequest(object=obj, plan=reply.plan)).ok
        assert executor.wait_idle(300)
        assert events[-1].kind == "plan_done", [(e.kind, e.message) for e in events]
        err = pose_error(sim.object_pose(obj), target, sim.index.symmetry(obj))
        assert err.position_m < 0.01 and err.orientation_rad < math.radians(5), err
        return reply.plan, sim
    finally:
        executor.close()
