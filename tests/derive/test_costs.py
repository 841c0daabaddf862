"""Derived grasp qualities give the semantic graph's quality-weighted costs data: with a
quality weight, a plan avoids a lower-quality grasp when a better one of the same length
exists (the paper's future work)."""

from __future__ import annotations

from baton.databases import shipped_database
from baton.demo.experiments import paper_experiments
from baton.schemas.wire import CostModel, Endpoint, PlanRequest
from baton.service.database import read_yaml
from baton.service.planner import Planner


def test_quality_weight_prefers_the_better_derived_grasp() -> None:
    path = shipped_database("vito_objects")
    quality = {g.id: g.quality for g in read_yaml(path).grasps}
    planner = Planner.from_path(path)
    exp = paper_experiments()[0]

    def plan(weight: float) -> list[str]:
        reply = planner.plan(
            PlanRequest(
                object="cylinder",
                start=Endpoint(pose=exp.start_pose),
                target=Endpoint(pose=exp.target_pose),
                costs=CostModel(quality_weight=weight),
            )
        )
        assert reply.ok, reply.error
        return [a.end.grasp for a in reply.plan.actions]

    plain, weighted = plan(0.0), plan(1.0)
    assert len(plain) == len(weighted)
    changed = [(a, b) for a, b in zip(plain, weighted, strict=True) if a != b]
    assert changed, "the quality weight changed nothing"
    for a, b in changed:
        qa, qb = quality[a], quality[b]
        assert qa is not None and qb is not None and qb > qa


def test_baton_plan_quality_weight_option() -> None:
    import json
    import subprocess
    import sys
    from pathlib import Path

    def grasps(*extra: str) -> list[str]:
        done = subprocess.run(
            [sys.executable, "-m", "baton.cli", "plan", "--db", "vito_objects",
             "--object", "cylinder", "--start-pose", "0.52,-0.27,0.80",
             "--target-pose", "0.52,0.27,0.80", "--json", *extra],
            cwd=Path(__file__).resolve().parents[2], capture_output=True, text=True,
            timeout=120, check=False,
        )  # fmt: skip
        assert done.returncode == 0, done.stderr
        return [a["end"]["grasp"] for a in json.loads(done.stdout)["plan"]["actions"]]

    assert "cylinder.left_side_0" in grasps()
    weighted = grasps("--quality-weight", "1")
    assert "cylinder.left_side_0" not in weighted and "cylinder.left_side_1" in weighted
