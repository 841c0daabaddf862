"""The demo experiments of the ``vito_objects`` scene (``baton/scenes/vito_objects/demo.yaml``):
each planned on its database and executed in MuJoCo through the planner and the executor
directly, as ``baton demo --scene vito_objects`` runs them (reset the world with the object
at its start, plan from the start pose, execute).

The file is read here as plain YAML in the agreed per-scene format (``database`` and
``experiments`` with ``name``, ``description``, ``object``, ``start`` and ``target``); its
schema and loader belong to the scene loader."""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import pytest
import yaml

from baton.databases import shipped_database
from baton.scenes.loader import scenes_dir
from baton.scenes.symmetry import pose_error
from baton.schemas.common import Pose
from baton.schemas.wire import Endpoint, PlanRequest
from baton.service.database import read_yaml
from baton.service.factory import build_planner
from baton.service.geometric.settings import GeometricSettings
from baton.service.planner import Planner
from tests.derive.placed import assert_left_in_place, others_at

DEMO = scenes_dir() / "vito_objects" / "demo.yaml"
KEYS = {"name", "description", "object", "start", "target"}
BUDGETS = GeometricSettings(motion_budget_s=60.0, max_checks=20_000)
"""Motion plans bounded by validity checks (reason ``no_path``, the same on any machine)
rather than by seconds: on a loaded machine a time budget run out is a ``timeout`` reply,
which says nothing about the experiment."""


def _experiments() -> list[dict[str, Any]]:
    doc = yaml.safe_load(DEMO.read_text(encoding="utf-8"))
    assert set(doc) == {"database", "experiments"}
    return list(doc["experiments"])


def _request(
    exp: dict[str, Any], level: str, obstacles: dict[str, Pose] | None = None
) -> PlanRequest:
    return PlanRequest(
        request_id=exp["name"],
        object=exp["object"],
        start=Endpoint(pose=Pose.model_validate(exp["start"])),
        target=Endpoint(pose=Pose.model_validate(exp["target"])),
        level=level,  # type: ignore[arg-type]
        seed=1,
        obstacles=obstacles,
    )


def test_the_demo_file_names_the_derived_database_and_plans_semantically() -> None:
    doc = yaml.safe_load(DEMO.read_text(encoding="utf-8"))
    assert doc["database"] == "vito_objects"
    db_path = shipped_database(doc["database"])
    objects = {o.id for o in read_yaml(db_path).objects}
    experiments = _experiments()
    names = [e["name"] for e in experiments]
    assert len(set(names)) == len(names)
    assert {e["object"] for e in experiments} == objects  # every object has a turn
    assert sum(e["object"] == "box" for e in experiments) >= 3
    planner = Planner.from_path(db_path)
    for exp in experiments:
        assert set(exp) == KEYS, exp["name"]
        reply = planner.plan(_request(exp, "semantic"))
        assert reply.ok and reply.plan is not None, (exp["name"], reply.error)


def test_one_box_experiment_turns_it_over_by_a_table_regrasp() -> None:
    """Upside down where it stands: pick, put down on another face, pick again (or one
    regrasp through the table), which the cylinder-only database cannot plan."""
    (exp,) = [e for e in _experiments() if e["name"] == "box-turn-over"]
    start, target = (Pose.model_validate(exp[k]) for k in ("start", "target"))
    assert start.quaternion_wxyz == (1.0, 0.0, 0.0, 0.0)
    assert abs(target.quaternion_wxyz[0]) < 1e-9  # a half turn about a horizontal axis
    reply = Planner.from_path(shipped_database("vito_objects")).plan(_request(exp, "semantic"))
    assert reply.ok and reply.plan is not None
    faces = [s.grasp for s in reply.plan.states if s.end_effector == "table"]
    assert faces[0] == "box.table_face_mz" and faces[-1] == "box.table_face_pz"


@pytest.mark.slow
@pytest.mark.parametrize("exp", _experiments(), ids=lambda e: e["name"])
def test_demo_experiment_executes_physically(
    exp: dict[str, Any], cell: tuple[Any, Any, list[Any]]
) -> None:
    from baton.schemas.execution import ExecuteRequest

    sim, executor, events = cell
    start, target = (Pose.model_validate(exp[k]) for k in ("start", "target"))
    ack = executor.reset({exp["object"]: start})
    assert ack.ok, ack.message
    planner = build_planner(shipped_database("vito_objects"), "vito_objects", BUDGETS)  # fresh
    others = others_at(sim, exp["object"])  # obstacles where MuJoCo has them, as the node does
    reply = planner.plan(_request(exp, "cartesian", others))
    assert reply.ok and reply.plan is not None, reply.error
    events.clear()
    assert executor.submit(ExecuteRequest(object=exp["object"], plan=reply.plan)).ok
    assert executor.wait_idle(300)
    assert events[-1].kind == "plan_done", [(e.kind, e.message) for e in events]
    err = pose_error(sim.object_pose(exp["object"]), target, sim.index.symmetry(exp["object"]))
    assert err.position_m < 0.01 and err.orientation_rad < math.radians(5)
    assert_left_in_place(sim, others)


def test_the_demo_file_is_package_data() -> None:
    assert DEMO.is_file() and DEMO.parent == Path(scenes_dir()) / "vito_objects"
