"""A small test world for the executor: two gantry grippers, a table and one object.

The object is a cylinder by default, or a box or a sphere (``model(shape)``); its id and body
name are the shape's name.

Each "arm" is three slide joints (x, y, z: joint values are the base's world coordinates)
driven by position actuators, so hand-made trajectories need no IK. The right gripper
points down (top grasps), the left one points along -y (side grasps), so an aerial handoff
right -> left is possible. Fingers are two coupled slide joints with one position actuator
whose force is limited: they hold the cylinder by friction only.

``handoff_plan`` / ``pick_place_plan`` build cartesian plans the way the planner shapes them
(steps with kinds, holders, expected object poses, trajectories sampled at 20 ms).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from baton.scenes.index import SceneIndex
from baton.scenes.loader import bind_model
from baton.schemas.cartesian import CartesianPlan, CartesianStep, HandCommand, JointTrajectory
from baton.schemas.common import Pose, State
from baton.schemas.scene import SceneBinding
from baton.schemas.wire import Action, Plan

TABLE_Z = 0.70
UPRIGHT_Z = TABLE_Z + 0.10
RIGHT_SITE = np.array([0.0, 0.0, -0.07])  # site in the right base frame
LEFT_SITE = np.array([0.0, -0.07, 0.0])
RIGHT_HOME = np.array([0.45, -0.30, 1.15])  # base positions
LEFT_HOME = np.array([0.45, 0.40, 1.00])
START = np.array([0.50, -0.27, UPRIGHT_Z])
MIDDLE = np.array([0.50, 0.00, 0.95])
TARGET = np.array([0.50, 0.27, UPRIGHT_Z])


@dataclass(frozen=True)
class ObjectShape:
    geom: str
    """The MJCF attributes of the object's one geom."""
    half_height: float
    top: float
    """Height of the right (top) grasp's site above the object's centre."""
    low: float
    """Height of the left (side) grasp's site relative to the object's centre."""

    def on_table(self, p: np.ndarray) -> np.ndarray:
        return np.array([p[0], p[1], TABLE_Z + self.half_height])


SHAPES = {
    "cylinder": ObjectShape('type="cylinder" size="0.035 0.1" mass="0.3"', 0.10, 0.07, -0.05),
    "box": ObjectShape('type="box" size="0.025 0.035 0.1" mass="0.3"', 0.10, 0.07, -0.05),
    # the pads grip a sphere at its equator; rolling friction keeps it where it is put
    "sphere": ObjectShape(
        'type="sphere" size="0.035" mass="0.1" condim="6" friction="1 0.005 0.001"',
        0.035,
        -0.01,
        0.0,
    ),
}


def xml(shape: str = "cylinder") -> str:
    obj = SHAPES[shape]
    start = obj.on_table(START)
    return _XML.format(
        name=shape,
        geom=obj.geom,
        x=start[0],
        y=start[1],
        z=start[2],
    )


_XML = f"""
<mujoco model="gantry">
  <compiler angle="radian"/>
  <option timestep="0.002" cone="elliptic" impratio="10" integrator="implicitfast"/>
  <default>
    <geom friction="1.0 0.005 0.0001" solref="0.01 1" solimp="0.95 0.99 0.001"/>
    <default class="axis"><joint type="slide" damping="60" range="-2 2"/></default>
    <default class="finger"><joint type="slide" damping="5" range="0 0.06"/></default>
  </default>
  <worldbody>
    <light pos="0 0 3"/>
    <geom name="floor" type="plane" size="2 2 0.1"/>
    <geom name="table_top" type="box" size="0.3 0.6 0.35" pos="0.5 0 0.35"/>
    <site name="table_frame" pos="0.5 0 {TABLE_Z}"/>
    <body name="right_base" gravcomp="1">
      <joint name="right_x" class="axis" axis="1 0 0"/>
      <joint name="right_y" class="axis" axis="0 1 0"/>
      <joint name="right_z" class="axis" axis="0 0 1"/>
      <geom name="right_palm" type="box" size="0.03 0.07 0.015" mass="1"/>
      <site name="right_site" pos="{RIGHT_SITE[0]} {RIGHT_SITE[1]} {RIGHT_SITE[2]}" quat="0 1 0 0"/>
      <body name="right_finger_a" pos="0 0.06 -0.06" gravcomp="1">
        <joint name="right_fa" class="finger" axis="0 -1 0"/>
        <geom name="right_pad_a" type="box" size="0.015 0.008 0.03" mass="0.05"/>
      </body>
      <body name="right_finger_b" pos="0 -0.06 -0.06" gravcomp="1">
        <joint name="right_fb" class="finger" axis="0 1 0"/>
        <geom name="right_pad_b" type="box" size="0.015 0.008 0.03" mass="0.05"/>
      </body>
    </body>
    <body name="left_base" gravcomp="1">
      <joint name="left_x" class="axis" axis="1 0 0"/>
      <joint name="left_y" class="axis" axis="0 1 0"/>
      <joint name="left_z" class="axis" axis="0 0 1"/>
      <geom name="left_palm" type="box" size="0.07 0.015 0.03" mass="1"/>
      <site name="left_site" pos="{LEFT_SITE[0]} {LEFT_SITE[1]} {LEFT_SITE[2]}" quat="0.7071068 0.7071068 0 0"/>
      <body name="left_finger_a" pos="0.06 -0.06 0" gravcomp="1">
        <joint name="left_fa" class="finger" axis="-1 0 0"/>
        <geom name="left_pad_a" type="box" size="0.008 0.03 0.015" mass="0.05"/>
      </body>
      <body name="left_finger_b" pos="-0.06 -0.06 0" gravcomp="1">
        <joint name="left_fb" class="finger" axis="1 0 0"/>
        <geom name="left_pad_b" type="box" size="0.008 0.03 0.015" mass="0.05"/>
      </body>
    </body>
    <body name="{{name}}" pos="{{x}} {{y}} {{z}}">
      <freejoint name="{{name}}_free"/>
      <geom name="{{name}}_geom" {{geom}}/>
    </body>
  </worldbody>
  <equality>
    <joint joint1="right_fa" joint2="right_fb"/>
    <joint joint1="left_fa" joint2="left_fb"/>
  </equality>
  <actuator>
    <position name="right_x" joint="right_x" kp="3000"/>
    <position name="right_y" joint="right_y" kp="3000"/>
    <position name="right_z" joint="right_z" kp="3000"/>
    <position name="left_x" joint="left_x" kp="3000"/>
    <position name="left_y" joint="left_y" kp="3000"/>
    <position name="left_z" joint="left_z" kp="3000"/>
    <position name="right_hand" joint="right_fa" kp="400" forcerange="-40 40" ctrlrange="0 0.06"/>
    <position name="left_hand" joint="left_fa" kp="400" forcerange="-40 40" ctrlrange="0 0.06"/>
  </actuator>
  <keyframe>
    <key name="home" qpos="{" ".join(f"{v:g}" for v in RIGHT_HOME)} 0 0 {" ".join(f"{v:g}" for v in LEFT_HOME)} 0 0 {{x}} {{y}} {{z}} 1 0 0 0"
         ctrl="{" ".join(f"{v:g}" for v in RIGHT_HOME)} {" ".join(f"{v:g}" for v in LEFT_HOME)} 0 0"/>
  </keyframe>
</mujoco>
"""

RIGHT_JOINTS = ("right_x", "right_y", "right_z")
LEFT_JOINTS = ("left_x", "left_y", "left_z")
HOME = dict(zip(RIGHT_JOINTS + LEFT_JOINTS, [*RIGHT_HOME, *LEFT_HOME], strict=True))


XML = xml()


def model(shape: str = "cylinder"):
    import mujoco

    return mujoco.MjModel.from_xml_string(xml(shape))


def binding(shape: str = "cylinder") -> SceneBinding:
    hands = {
        f"{side}_hand": {
            "kind": "hand",
            "site": f"{side}_site",
            "arm_joints": list(joints),
            "arm_actuators": list(joints),
            "hand": {"actuators": [f"{side}_hand"], "open": [0.0], "closed": [0.06]},
            "finger_geoms": [f"{side}_pad_a", f"{side}_pad_b"],
        }
        for side, joints in (("right", RIGHT_JOINTS), ("left", LEFT_JOINTS))
    }
    return SceneBinding.model_validate(
        {
            "scene": "gantry",
            "mjcf": "gantry.xml",
            "end_effectors": {
                **hands,
                "table": {"kind": "surface", "geom": "table_top", "frame_site": "table_frame"},
            },
            "objects": {shape: {"body": shape, "geoms": [f"{shape}_geom"]}},
        }
    )


def index(m, shape: str = "cylinder") -> SceneIndex:
    """The scene index of a gantry model (every binding name checked, as for a shipped scene)."""
    return bind_model(m, binding(shape))


def upright(p, quaternion_wxyz=(1.0, 0.0, 0.0, 0.0)) -> Pose:
    return Pose(position=tuple(float(v) for v in p), quaternion_wxyz=tuple(quaternion_wxyz))


def min_jerk(a, b, duration: float, dt: float = 0.02) -> tuple[list[float], list[list[float]]]:
    n = max(1, int(np.ceil(duration / dt)))
    s = np.linspace(0.0, 1.0, n + 1)
    s = 10 * s**3 - 15 * s**4 + 6 * s**5
    a, b = np.asarray(a, float), np.asarray(b, float)
    rows = a[None, :] + s[:, None] * (b - a)[None, :]
    return (np.arange(n + 1) * dt).tolist(), rows.tolist()


class PlanBuilder:
    """Builds steps while tracking where each gantry base is."""

    def __init__(self, start: np.ndarray, quaternion_wxyz=(1.0, 0.0, 0.0, 0.0)) -> None:
        self.base = {"right_hand": RIGHT_HOME.copy(), "left_hand": LEFT_HOME.copy()}
        self.steps: list[CartesianStep] = []
        self.quaternion_wxyz = tuple(quaternion_wxyz)
        """The object frame the plan expects (a symmetric frame of the real one, say)."""
        self.object = upright(start, self.quaternion_wxyz)
        self.poses = [self.object]

    def move(self, kind, hand, site_target, holder, obj=None, duration=1.0, action=0):
        offset = RIGHT_SITE if hand == "right_hand" else LEFT_SITE
        goal = np.asarray(site_target, float) - offset
        names = RIGHT_JOINTS if hand == "right_hand" else LEFT_JOINTS
        times, rows = min_jerk(self.base[hand], goal, duration)
        self.base[hand] = goal
        if obj is not None:
            self.object = upright(obj, self.quaternion_wxyz)
        self.steps.append(
            CartesianStep(
                kind=kind,
                action_index=action,
                end_effectors=[hand],
                trajectory=JointTrajectory(joint_names=list(names), times=times, positions=rows),
                holder=holder,
                expected_object_pose=self.object,
            )
        )

    def hand(self, kind, hand, closure, holder, action=0):
        self.steps.append(
            CartesianStep(
                kind=kind,
                action_index=action,
                end_effectors=[hand],
                hand=[HandCommand(end_effector=hand, closure=closure)],
                holder=holder,
                expected_object_pose=self.object,
            )
        )

    def plan(self, actions: list[Action], states: list[State]) -> Plan:
        return Plan(
            cost=float(len(actions)),
            states=states,
            actions=actions,
            cartesian=CartesianPlan(
                scene="gantry",
                seed=0,
                object_poses=[*self.poses, self.object],
                initial_joints=dict(HOME),
                steps=self.steps,
            ),
        )


def _state(e, g, w) -> State:
    return State(end_effector=e, grasp=g, workspace=w)


def handoff_plan(
    start=START, middle=MIDDLE, target=TARGET, *, shape="cylinder", quaternion_wxyz=(1, 0, 0, 0)
) -> Plan:
    """Right picks from the top, hands over to the left in the air, left places."""
    obj = SHAPES[shape]
    start, middle, target = (np.asarray(v, float) for v in (start, middle, target))
    start, target = obj.on_table(start), obj.on_table(target)
    b = PlanBuilder(start, quaternion_wxyz)
    top = np.array([0.0, 0.0, obj.top])
    low = np.array([0.0, 0.0, obj.low])
    up = np.array([0.0, 0.0, 0.12])
    side = np.array([0.0, 0.12, 0.0])
    b.move("move", "right_hand", start + top + up, "table", action=0)
    b.move("approach", "right_hand", start + top, "table", action=0)
    b.hand("close", "right_hand", 1.0, "right_hand", action=0)
    lifted = start + np.array([0.0, 0.0, 0.15])
    b.move("lift", "right_hand", lifted + top, "right_hand", obj=lifted, action=0)
    b.move("move", "right_hand", middle + top, "right_hand", obj=middle, duration=1.5, action=1)
    b.move("move", "left_hand", middle + low + side, "right_hand", action=2)
    b.move("approach", "left_hand", middle + low, "right_hand", action=2)
    b.hand("close", "left_hand", 1.0, "left_hand", action=2)
    b.hand("open", "right_hand", 0.0, "left_hand", action=2)
    b.move("retreat", "right_hand", middle + top + up, "left_hand", action=2)
    above = target + np.array([0.0, 0.0, 0.15])
    b.move("carry", "left_hand", above + low, "left_hand", obj=above, duration=1.5, action=3)
    placed = target + np.array([0.0, 0.0, 0.002])
    b.move("lower", "left_hand", placed + low, "left_hand", obj=target, action=4)
    b.hand("open", "left_hand", 0.0, "table", action=4)
    b.move("retreat", "left_hand", target + low + side, "table", action=4)
    s0 = _state("table", "table_upright", "right")
    s1 = _state("right_hand", "right_top", "right")
    s2 = _state("right_hand", "right_top", "middle")
    s3 = _state("left_hand", "left_bottom", "middle")
    s4 = _state("left_hand", "left_bottom", "left")
    s5 = _state("table", "table_upright", "left")
    actions = [
        Action(kind="pick", start=s0, end=s1, cost=2),
        Action(kind="move", start=s1, end=s2, cost=1),
        Action(kind="handoff", start=s2, end=s3, cost=2),
        Action(kind="move", start=s3, end=s4, cost=1),
        Action(kind="place", start=s4, end=s5, cost=2),
    ]
    return b.plan(actions, [s0, s1, s2, s3, s4, s5])


def pick_place_plan(start=START, target=None) -> Plan:
    """The right hand picks from the top and places elsewhere on its side of the table."""
    start = np.asarray(start, float)
    target = np.asarray(target if target is not None else start + np.array([0.0, 0.12, 0.0]), float)
    b = PlanBuilder(start)
    top = np.array([0.0, 0.0, SHAPES["cylinder"].top])
    up = np.array([0.0, 0.0, 0.12])
    b.move("move", "right_hand", start + top + up, "table")
    b.move("approach", "right_hand", start + top, "table")
    b.hand("close", "right_hand", 1.0, "right_hand")
    lifted = start + np.array([0.0, 0.0, 0.15])
    b.move("lift", "right_hand", lifted + top, "right_hand", obj=lifted)
    above = target + np.array([0.0, 0.0, 0.15])
    b.move("carry", "right_hand", above + top, "right_hand", obj=above, duration=1.2)
    b.move("lower", "right_hand", target + top + np.array([0, 0, 0.002]), "right_hand", obj=target)
    b.hand("open", "right_hand", 0.0, "table", action=1)
    b.move("retreat", "right_hand", target + top + up, "table", action=1)
    b.move("move", "right_hand", RIGHT_HOME + RIGHT_SITE, "table", action=1)
    s0 = _state("table", "table_upright", "right")
    s1 = _state("right_hand", "right_top", "right")
    s2 = _state("table", "table_upright", "right")
    actions = [
        Action(kind="pick", start=s0, end=s1, cost=2),
        Action(kind="place", start=s1, end=s2, cost=2),
    ]
    return b.plan(actions, [s0, s1, s2])
