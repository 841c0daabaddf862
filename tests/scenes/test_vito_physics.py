"""The Vito hands really hold the cylinder: friction only, no welds, no teleports.

Scripted joint targets (from IK) drive the position actuators: approach from above the
pre-grasp pose, close the hand, lift 15 cm, carry 20 cm sideways at a realistic speed
(peak ~0.4 m/s) and hold for 2 s. The object must stay put in the hand (< 5 mm slip).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import mujoco
import numpy as np
import pytest
import yaml

from baton.scenes.loader import Scene, load_scene
from baton.schemas.database import Database, GraspRecord
from baton.schemas.errors import IKFailure
from baton.service.geometric.kinematics import IKSolution, IKSolver
from baton.transforms import Transform

DB_PATH = Path(__file__).resolve().parents[2] / "baton" / "databases" / "vito_cylinder.yaml"
TABLE_TOP = 0.70


@dataclass(frozen=True)
class Outcome:
    slip: float
    """Largest displacement of the object in the hand frame after closing, metres."""
    rise: float
    """Height gained by the object, metres."""
    pushed: float
    """How far the approach moved the object before closing, metres."""
    table_contact: bool


class Script:
    def __init__(self, scene: Scene, hand: str) -> None:
        self.scene = scene
        self.model = scene.model
        self.binding = scene.hand(hand)
        self.hand = hand
        m = self.model
        self.arm_act = [m.actuator(a).id for a in self.binding.arm_actuators]
        self.hand_act = [m.actuator(a).id for a in self.binding.hand.actuators]
        self.site = m.site(self.binding.site).id
        self.body = m.body("cylinder").id
        self.object_qpos = m.jnt_qposadr[m.body_jntadr[self.body]]

    def object_pose(self, data: mujoco.MjData) -> Transform:
        return Transform.from_matrix(data.xmat[self.body].reshape(3, 3), data.xpos[self.body])

    def site_pose(self, data: mujoco.MjData) -> Transform:
        return Transform.from_matrix(
            data.site_xmat[self.site].reshape(3, 3), data.site_xpos[self.site]
        )

    def move(
        self,
        data: mujoco.MjData,
        q_to: IKSolution,
        duration: float,
        closure: float,
        trace: list[Transform] | None = None,
    ) -> None:
        """Minimum-jerk joint interpolation of the arm actuators' targets."""
        q_from = data.ctrl[self.arm_act].copy()
        target = np.array(q_to.positions)
        steps = int(duration / self.model.opt.timestep)
        for i in range(steps):
            s = (i + 1) / steps
            s = 10 * s**3 - 15 * s**4 + 6 * s**5
            data.ctrl[self.arm_act] = q_from + s * (target - q_from)
            data.ctrl[self.hand_act] = self.binding.hand.ctrl(closure)
            mujoco.mj_step(self.model, data)
            if trace is not None:
                trace.append(self.site_pose(data).inverse() @ self.object_pose(data))


def _waypoints(
    ik: IKSolver,
    hand: str,
    T_world_object: Transform,
    grasp: GraspRecord,
    qpos: np.ndarray,
    rng: np.random.Generator,
) -> list[IKSolution]:
    """IK for: above the pre-grasp, pre-grasp, grasp, lifted, carried; yaw about z chosen."""
    assert grasp.approach is not None
    for k in range(24):
        yaw = 2 * math.pi * k / 24
        spin = Transform(quaternion_wxyz=(math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)))
        T_wo = (
            Transform(T_world_object.translation)
            @ spin
            @ Transform(quaternion_wxyz=T_world_object.quaternion_wxyz)
        )
        pre = T_wo @ Transform.from_pose(grasp.approach[0])
        at = T_wo @ Transform.from_pose(grasp.approach[-1])
        lifted = Transform((0.0, 0.0, 0.15)) @ at
        carried = Transform((0.0, 0.20 if hand == "right_hand" else -0.20, 0.0)) @ lifted
        try:
            above = ik.solve({hand: Transform((0.0, 0.0, 0.12)) @ pre}, rng, qpos=qpos)
            chain = [above]
            for target in (pre, at, lifted, carried):
                chain.append(ik.solve({hand: target}, rng, qpos=chain[-1].qpos, seeds=1))
            return chain
        except IKFailure:
            continue
    raise AssertionError(f"no yaw lets {hand} do {grasp.id}")


def grasp_lift_hold(
    scene: Scene, hand: str, grasp: GraspRecord, object_qpos: list[float], seed: int = 0
) -> Outcome:
    ik = IKSolver(scene)
    script = Script(scene, hand)
    model = scene.model
    data = scene.make_data()
    data.qpos[script.object_qpos : script.object_qpos + 7] = object_qpos
    mujoco.mj_forward(model, data)
    for _ in range(100):  # let the object settle on the table
        mujoco.mj_step(model, data)
    start = script.object_pose(data)
    above, pre, at, lifted, carried = _waypoints(
        ik, hand, start, grasp, data.qpos.copy(), np.random.default_rng(seed)
    )
    script.move(data, above, 2.0, 0.0)
    script.move(data, pre, 1.0, 0.0)
    script.move(data, at, 1.0, 0.0)
    pushed = script.object_pose(data).distance(start)
    script.move(data, at, 0.6, 1.0)  # close
    trace: list[Transform] = [script.site_pose(data).inverse() @ script.object_pose(data)]
    script.move(data, lifted, 1.5, 1.0, trace)
    script.move(data, carried, 1.0, 1.0, trace)
    script.move(data, carried, 2.0, 1.0, trace)  # hold
    table = model.geom("table_top").id
    cylinder = model.geom("cylinder").id
    table_contact = any({c.geom1, c.geom2} == {table, cylinder} for c in data.contact[: data.ncon])
    return Outcome(
        slip=max(t.distance(trace[0]) for t in trace),
        rise=script.object_pose(data).translation[2] - start.translation[2],
        pushed=pushed,
        table_contact=table_contact,
    )


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene("vito")


@pytest.fixture(scope="module")
def grasps() -> dict[str, GraspRecord]:
    db = Database.model_validate(yaml.safe_load(DB_PATH.read_text()))
    return {g.id: g for g in db.grasps}


STANDING = lambda x, y: [x, y, TABLE_TOP + 0.10, 1.0, 0.0, 0.0, 0.0]  # noqa: E731
LYING = lambda x, y: [x, y, TABLE_TOP + 0.035, math.sqrt(0.5), 0.0, math.sqrt(0.5), 0.0]  # noqa: E731


@pytest.mark.parametrize(
    ("hand", "grasp_id", "object_qpos"),
    [
        ("right_hand", "right_top", STANDING(0.55, -0.25)),
        ("right_hand", "right_side", LYING(0.55, -0.25)),
        ("right_hand", "right_bottom", STANDING(0.55, -0.25)),
        ("left_hand", "left_top", STANDING(0.50, 0.20)),
        ("left_hand", "left_side", LYING(0.50, 0.20)),
    ],
)
def test_hand_holds_the_cylinder(
    scene: Scene, grasps: dict[str, GraspRecord], hand: str, grasp_id: str, object_qpos: list[float]
) -> None:
    outcome = grasp_lift_hold(scene, hand, grasps[grasp_id], object_qpos)
    assert outcome.pushed < 0.002, f"approach pushed the object {outcome.pushed * 1e3:.1f} mm"
    assert outcome.slip < 0.005, f"object slipped {outcome.slip * 1e3:.1f} mm in the hand"
    assert outcome.rise > 0.14, f"object rose only {outcome.rise * 1e3:.0f} mm"
    assert not outcome.table_contact


def test_open_hand_does_not_lift(scene: Scene, grasps: dict[str, GraspRecord]) -> None:
    """The same script with the hand left open leaves the object on the table."""
    ik = IKSolver(scene)
    script = Script(scene, "right_hand")
    data = scene.make_data()
    start = script.object_pose(data)
    above, pre, at, lifted, _ = _waypoints(
        ik, "right_hand", start, grasps["right_top"], data.qpos.copy(), np.random.default_rng(0)
    )
    for q in (above, pre, at):
        script.move(data, q, 1.0, 0.0)
    script.move(data, lifted, 1.5, 0.0)
    assert abs(script.object_pose(data).translation[2] - start.translation[2]) < 0.005
