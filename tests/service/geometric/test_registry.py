"""The motion planner is chosen by name in the node's ``geometric`` settings, and those
settings reach the stage, its step builder and its collision world."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from baton.schemas.errors import UnknownChoice
from baton.service.geometric.ompl_motion import OmplRRTConnect
from baton.service.geometric.registry import MOTION_PLANNERS, motion_planner
from baton.service.geometric.settings import GeometricSettings
from baton.service.geometric.stage import build_cartesian_stage
from baton.service.node.settings import NodeSettings
from baton.settings import SettingsError, load_one


def test_an_unknown_motion_planner_lists_the_known_ones():
    with pytest.raises(UnknownChoice, match=r"unknown motion planner 'prm'; known: rrt_connect"):
        motion_planner("prm", max_checks=10)
    assert sorted(MOTION_PLANNERS) == ["rrt_connect"]


def test_settings_refuse_an_unknown_motion_planner(fig4_path, tmp_path):
    with pytest.raises(ValidationError, match="known: rrt_connect"):
        NodeSettings.model_validate({"db": fig4_path, "geometric": {"motion_planner": "prm"}})
    file = tmp_path / "serve.yaml"
    file.write_text(f"db: {fig4_path}\ngeometric:\n  motion_planner: rrt-connect\n")
    with pytest.raises(SettingsError, match="geometric=.*known: rrt_connect"):
        load_one(NodeSettings, settings_file=file, environ={})


def test_the_registry_builds_the_named_planner_with_its_options():
    planner = motion_planner("rrt_connect", max_checks=123)
    assert isinstance(planner, OmplRRTConnect) and planner.max_checks == 123


def test_geometric_settings_reach_the_stage(vito_db, tmp_path, vito_path):
    file = tmp_path / "serve.yaml"
    file.write_text(
        f"db: {vito_path}\ngeometric:\n  max_checks: 777\n  motion_budget_s: 0.4\n"
        "  collision_margin: 0.02\n  lift_height: 0.05\n  max_rounds: 3\n"
        "  collision_backend: fcl\n"
    )
    settings = load_one(NodeSettings, settings_file=file, environ={}).geometric
    assert settings == GeometricSettings(
        max_checks=777,
        motion_budget_s=0.4,
        collision_margin=0.02,
        lift_height=0.05,
        max_rounds=3,
        collision_backend="fcl",
    )
    stage = build_cartesian_stage(vito_db, "vito", settings)
    assert isinstance(stage.motion, OmplRRTConnect) and stage.motion.max_checks == 777
    assert stage.settings.motion_budget_s == 0.4 and stage.settings.lift_height == 0.05
    assert stage.robot.collision.margin == 0.02  # type: ignore[attr-defined]
    assert stage.robot.collision.backend == "fcl"  # type: ignore[attr-defined]

    from baton.service.factory import build_planner

    planner = build_planner(vito_path, "vito", settings)
    assert planner.max_rounds == 3
    assert planner.cartesian is not None and planner.cartesian.scene_name == "vito"


class CountingPlanner:
    """Wraps a motion planner and counts the motions it is asked for."""

    def __init__(self, inner: OmplRRTConnect) -> None:
        self.inner = inner
        self.calls = 0

    def plan(self, *args, **kwargs):  # type: ignore[no-untyped-def]
        self.calls += 1
        return self.inner.plan(*args, **kwargs)


def test_the_step_builder_plans_with_the_injected_motion_planner(vito_db):
    from baton.demo.experiments import paper_experiments
    from baton.schemas.wire import Endpoint, PlanRequest
    from baton.service.geometric.stage import GeometricStage
    from baton.service.planner import Planner

    built = build_cartesian_stage(vito_db, "vito")
    counting = CountingPlanner(OmplRRTConnect())
    stage = GeometricStage(built.robot, vito_db, counting, bound_objects=built.bound_objects)
    exp = paper_experiments()[1]
    request = PlanRequest(
        object=exp.object,
        level="cartesian",
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
    )
    reply = Planner(vito_db, version="t", cartesian=stage).plan(request)
    assert reply.ok, reply.error
    planned = [s for s in reply.plan.cartesian.steps if s.kind in ("move", "carry")]
    assert planned and counting.calls >= len(planned)
