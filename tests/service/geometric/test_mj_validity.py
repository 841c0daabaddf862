"""MuJoCo's validity check against the exact FCL distances, on random configurations."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from baton.scenes.loader import load_scene
from baton.service.geometric import mj_validity
from baton.service.geometric.collision import CollisionWorld, ObjectState
from baton.transforms import Transform

MARGIN = 0.01
TOLERANCE = 1e-3  # MuJoCo's convex collision and FCL's distance agree to well under 1 mm


@pytest.fixture(scope="module")
def scene():
    return load_scene("vito")


def _configurations(scene, n: int, seed: int) -> np.ndarray:
    index = scene.index
    rng = np.random.default_rng(seed)
    joints = [j for hand in scene.binding.hands.values() for j in hand.arm_joints]
    out = np.tile(index.home_qpos, (n, 1))
    for name in joints:
        lo, hi = scene.model.joint(name).range
        out[:, index.qpos_address(name)] = rng.uniform(lo, hi, size=n)
    return out


def _situations():
    upright = Transform((0.55, -0.25, 0.80), (1.0, 0.0, 0.0, 0.0))
    held = Transform((0.0, 0.0, 0.065), (0.0, 1.0, 0.0, 0.0))
    return {
        "robot only": [],
        "cylinder on the table": [ObjectState.free("cylinder", upright, on_surfaces=["table"])],
        "cylinder in the right hand": [ObjectState.held("cylinder", "right_hand", held)],
    }


@pytest.mark.parametrize("all_joints", [False, True], ids=["arm joints", "whole qpos"])
@pytest.mark.parametrize("situation", list(_situations()))
def test_mujoco_answers_as_the_exact_distances_say(scene, situation: str, all_joints) -> None:
    """With the whole qpos moving, the objects still go where the query puts them."""
    objects = _situations()[situation]
    arms = [j for hand in scene.binding.hands.values() for j in hand.arm_joints]
    joints = None if all_joints else arms
    fast = CollisionWorld(scene, margin=MARGIN, backend="mujoco").query(None, joints, objects)
    fcl = CollisionWorld(scene, margin=MARGIN, backend="fcl").query(None, joints, objects)
    configs = _configurations(scene, 300, seed=11)
    answers = {True: 0, False: 0}
    agree = 0
    for q in configs:
        valid = fast.is_valid(q)
        answers[valid] += 1
        agree += valid == fcl.is_valid(q)
        closest = fcl.check(q).min_distance
        if valid:
            assert closest >= MARGIN - TOLERANCE, (situation, closest)
        else:
            assert closest < MARGIN + TOLERANCE, (situation, closest)
    assert answers[True] > 30 and answers[False] > 30  # both answers are exercised
    # FCL's fast check inflates primitives, so it rejects a few configurations whose true
    # clearance is just above the margin; otherwise the two agree
    assert agree >= 0.95 * len(configs)


def test_an_unknown_backend_lists_the_known_ones(scene) -> None:
    with pytest.raises(ValueError, match="known: mujoco, fcl"):
        CollisionWorld(scene, backend="bullet")  # type: ignore[arg-type]


def test_queries_sharing_the_scratch_data_answer_as_alone(scene, monkeypatch) -> None:
    """Every query of a thread checks on one scratch MjData: interleaved checks of queries
    with different fixed joints and objects answer as checks on a fresh MjData each do."""
    world = CollisionWorld(scene, margin=MARGIN, backend="mujoco")
    arms = {h: list(b.arm_joints) for h, b in scene.binding.hands.items()}
    situations = list(_situations().values())
    bases = _configurations(scene, 3, seed=5)
    queries = [
        world.query(base, arms[hand], objects)
        for base, objects in zip(bases, situations, strict=True)
        for hand in sorted(arms)
    ]
    configs = _configurations(scene, 60, seed=6)
    with monkeypatch.context() as m:
        m.setattr(mj_validity, "scratch_data", mujoco.MjData)  # a fresh MjData per check
        alone = [[q.is_valid(c) for c in configs] for q in queries]
    interleaved = [[False] * len(configs) for _ in queries]
    for k, c in enumerate(configs):
        for i, q in enumerate(queries):
            interleaved[i][k] = q.is_valid(c)
    assert interleaved == alone
    assert any(any(row) for row in alone) and not all(all(row) for row in alone)
