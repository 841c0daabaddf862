"""What ``baton scene check`` reports about a loaded scene: its hands (arm joints, tool frame,
gripper actuators, fingers, reach by a seeded IK sample), surfaces (top face, height, frame),
objects (shape, size, symmetry) and home configuration, as plain data for text or JSON."""

from __future__ import annotations

import math
import os
from typing import TYPE_CHECKING, Any

import mujoco
import numpy as np

from baton.scenes.loader import Scene
from baton.scenes.resolve import SurfaceTop
from baton.schemas.errors import IKFailure, SceneError
from baton.schemas.scene import HandSpec, SurfaceSpec

if TYPE_CHECKING:
    from baton.derive.gripper import Gripper

FINGER_TRAVEL_M = 0.001
"""Less travel between a hand's open and closed controls than this is no travel."""
PALM_AHEAD_M = 0.005
"""A hand's other geoms further ahead of its tool frame than this (on average, along z) mean
the tool frame's z points into the palm, not out of it."""
Z_OUT_OF_THE_PALM = (
    "z should point out of the palm, towards the fingertips (the approach); turn the tool "
    "frame (tool.offset's quaternion, or the site)"
)
SIDEWAYS_DEG = 45.0
"""A tool frame's z further than this off the palm-to-fingers direction points sideways."""
CLOSING_DEG = 10.0
"""A tool frame's x further than this from the line joining the fingers is turned off it."""
APPROACH_MIN_M = 0.005
"""Palm and fingers closer than this (their centres) give no palm-to-fingers direction."""
REACH_CLEARANCE = 0.10
"""Height (m) of the sampled tool positions above each surface's top face."""


def _geom_type(model: mujoco.MjModel, g: int) -> str:
    return str(mujoco.mjtGeom(int(model.geom_type[g])).name).removeprefix("mjGEOM_").lower()


def _joint_type(model: mujoco.MjModel, j: int) -> str:
    return str(mujoco.mjtJoint(int(model.jnt_type[j])).name).removeprefix("mjJNT_").lower()


def _r(x: float, digits: int = 4) -> float:
    return round(float(x), digits)


def _name(model: mujoco.MjModel, obj: mujoco.mjtObj, i: int) -> str:
    return mujoco.mj_id2name(model, obj, i) or f"#{i}"


def scene_report(scene: Scene, *, samples: int, seed: int) -> dict[str, Any]:
    """The whole report; ``samples`` tool poses per hand and surface for the reach (0: none)."""
    data = scene.make_data()
    grippers = _grippers(scene)
    hands = {
        ee: _hand(scene, data, ee, grippers[ee], samples=samples, seed=seed)
        for ee in sorted(scene.binding.hands)
    }
    contacts = _home_contacts(scene)
    surfaces = {ee: _surface(scene, data, ee) for ee in sorted(scene.binding.surfaces)}
    return {
        "scene": scene.name,
        "directory": str(scene.directory),
        "mjcf": os.path.relpath(scene.mjcf_path, scene.directory),  # as the binding names it
        "added": list(scene.added),
        "home": _home(scene),
        "hands": hands,
        "surfaces": surfaces,
        "objects": {o: _object(scene, o) for o in sorted(scene.binding.objects)},
        "home_contacts": contacts,
        "warnings": _warnings(hands, contacts)
        + _surface_warnings(surfaces)
        + _rolling_warnings(scene)
        + _friction_warnings(scene)
        + _servo_warnings(scene)
        + _derivable_warnings(scene, grippers)
        + _object_overlap_warnings(scene)
        + scene.object_geom_warnings(),
    }


OVERLAP_M = 0.002
"""An object's geom sunk this far (m) into another geom at home is an overlap, not a rest."""


def _object_overlap_warnings(scene: Scene) -> list[str]:
    """Objects that interpenetrate another geom at home (another object, a surface, the
    robot): the simulation pushes them apart when it starts, throwing the object."""
    m, d = scene.model, scene.make_data()  # at home, forwarded: its contacts are there
    owner = {g: o for o, obj in scene.index.objects.items() for g in obj.geoms}

    def label(g: int) -> str:
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g)
        body = scene.index.body_names[int(m.geom_bodyid[g])]
        return f"geom {name or f'#{g}'} (body {body})"

    worst: dict[tuple[int, int], float] = {}
    for c in d.contact[: d.ncon]:
        a, b = int(c.geom1), int(c.geom2)
        if (a in owner or b in owner) and c.dist < -OVERLAP_M:
            key = (min(a, b), max(a, b))
            worst[key] = min(worst.get(key, 0.0), float(c.dist))
    out = []
    for (a, b), dist in sorted(worst.items()):
        obj, other = (a, b) if a in owner else (b, a)
        out.append(
            f"{owner[obj]}: at home its {label(obj)} and {label(other)} overlap by "
            f"{-1e3 * dist:.1f} mm: the simulation pushes them apart as it starts, throwing "
            "the object; move it in the MJCF (or the keyframe) to rest on its surface"
        )
    return out


ROLLING_GEOMS = ("cylinder", "capsule", "sphere", "ellipsoid")
"""Geoms that roll on a flat surface (a cylinder or capsule lying on its side)."""


def _contact_condim(m: mujoco.MjModel, a: int, b: int) -> int:
    """The condim MuJoCo gives a contact of geoms ``a`` and ``b``: the higher priority's,
    else the larger."""
    pa, pb = int(m.geom_priority[a]), int(m.geom_priority[b])
    if pa != pb:
        return int(m.geom_condim[a if pa > pb else b])
    return max(int(m.geom_condim[a]), int(m.geom_condim[b]))


def _rolling_warnings(scene: Scene) -> list[str]:
    """An object that can roll (a cylinder lying on its side, a sphere) meeting a surface
    without rolling friction (contact condim < 6) rolls at the slightest push once placed:
    placements drift, and it may roll off the table mid-plan."""
    m, out = scene.model, []
    for object_id in sorted(scene.binding.objects):
        for g in scene.index.object(object_id).bound_geoms:
            if _geom_type(m, g) not in ROLLING_GEOMS:
                continue
            name = _name(m, mujoco.mjtObj.mjOBJ_GEOM, g)
            for ee in sorted(scene.binding.surfaces):
                top = scene.index.surface(ee).geom
                condim = _contact_condim(m, g, top)
                if condim < 6:
                    out.append(
                        f"{object_id}: its {_geom_type(m, g)} geom {name} meets surface {ee} "
                        f"with contact condim {condim}, no rolling friction: lying on its "
                        "side it rolls at the slightest push (placements drift, it may roll "
                        f'off); give geom {name} condim="6" (rolling friction: the third '
                        'value of friction, e.g. friction="1 0.01 0.001")'
                    )
    return out


def _servo_warnings(scene: Scene) -> list[str]:
    """An arm actuator that is not a position servo (a ``general`` actuator without
    ``biastype="affine"`` and a negative bias slope is a motor: its force follows the
    control, nothing pulls the joint to it): the executor's joint targets do not hold, the
    arm sags, and plans fail as joints outside their limits (outside trial)."""
    from baton.scenes.checks import is_position_servo

    m, out = scene.model, []
    for ee, hand in sorted(scene.index.hands.items()):
        motors = [
            f"{_name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, a)} ({joint})"
            for joint, a in zip(hand.arm_joints, hand.arm_actuators.tolist(), strict=True)
            if not is_position_servo(m, a)
        ]
        if motors:
            out.append(
                f"{ee}: arm actuator(s) {', '.join(motors)} are not position servos (a bias "
                "not affine with a negative slope: motors): the executor commands joint "
                "positions, which they will not hold; make them <position> actuators, or "
                '<general> ones with biastype="affine" biasprm="0 -kp -kv"'
            )
    return out


IMPRATIO_MIN = 5.0
"""Below this ``impratio`` MuJoCo's friction is too soft to hold an object in a gripper."""


def _friction_warnings(scene: Scene) -> list[str]:
    """Soft friction (MuJoCo's default ``impratio`` of 1): an object held between two fingers
    slides out of them under its own weight in the executor, though every plan is sound.
    Measured on a Panda-like cell's 5 cm cylinder (outside trial): it slipped 3.3 cm in the
    lift at impratio 1 and 1.1 cm at 2, and held (0.3-0.6 mm) at 5 and 10."""
    impratio = float(scene.model.opt.impratio)
    if impratio >= IMPRATIO_MIN or not scene.binding.hands:
        return []
    return [
        f"option impratio is {impratio:g} (MuJoCo's default is 1): friction this soft lets "
        "objects slip out of the grippers in the executor (lifts and carries fail as "
        f"'slipped'); set impratio to at least {IMPRATIO_MIN:g} in the MJCF's <option> (the "
        'shipped scenes: <option cone="elliptic" impratio="10" noslip_iterations="10"/>)'
    ]


def _grippers(scene: Scene) -> dict[str, Gripper | SceneError]:
    """Each hand's gripper as ``baton db derive`` models it, or why it cannot (made once:
    each closes the hand in a simulated second)."""
    from baton.derive.gripper import gripper_of

    out: dict[str, Gripper | SceneError] = {}
    for hand in scene.binding.hands:
        try:
            out[hand] = gripper_of(scene, hand)
        except SceneError as exc:
            out[hand] = exc
    return out


def _derivable_warnings(scene: Scene, grippers: dict[str, Gripper | SceneError]) -> list[str]:
    """An object whose grasps ``baton db derive`` cannot derive (its shape or its geoms, or
    no hand's gripper spans any of its faces): better said by the check than at the end of
    a derivation."""
    from baton.derive.grasps import GraspParams, derive_grasps
    from baton.derive.report import Report
    from baton.derive.shapes import object_shape
    from baton.schemas.database import ObjectRecord

    # a hand derivation cannot model is warned about with the hand
    models = {h: g for h, g in grippers.items() if not isinstance(g, SceneError)}
    out = []
    for object_id in sorted(scene.binding.objects):
        try:
            shape = object_shape(scene, object_id)
            if models:
                record = ObjectRecord(id=object_id, name=object_id, shape=shape)
                derive_grasps(record, models, GraspParams(), Report())
        except SceneError as exc:
            why = exc.message.removeprefix(f"object {object_id!r}: ")
            out.append(
                f"{object_id}: baton db derive cannot derive its grasps ({why}); a "
                "hand-written database may still use it"
            )
    return out


def _surface_warnings(surfaces: dict[str, dict[str, Any]]) -> list[str]:
    """A surface whose top face is a round geom's bounding square: placements may be
    sampled where the table is not."""
    out = []
    for ee, s in surfaces.items():
        if s.get("filled", 1.0) < 0.95:
            w, h = s["size"]
            out.append(
                f"{ee}: its top face is the bounding box of its {s['top_face']} ({w:g} x {h:g} "
                f"m), of which the geom covers {100 * s['filled']:.0f}%: placements may be "
                "sampled off its edge; give a polygon (and height) to follow the outline"
            )
    return out


def _home_contacts(scene: Scene) -> list[dict[str, Any]]:
    """Geom pairs of the robot and the static scene within the planner's collision margin
    at home: the planner checks those apart for contact only (``checked: contact``) and lets
    those touching or overlapping touch (``checked: never``)."""
    from baton.service.geometric.collision import CollisionWorld
    from baton.service.geometric.settings import GeometricSettings

    m = scene.model
    world = CollisionWorld(scene, margin=GeometricSettings().collision_margin)

    def label(g: int) -> str:
        body = scene.index.body_names[int(m.geom_bodyid[g])]
        name = mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_GEOM, g)
        return f"{name or f'unnamed geom #{g}'} (body {body})"

    return [
        {"geoms": [label(a), label(b)], "distance_m": _r(d), "checked": _checked(d)}
        for a, b, d in world.home_contacts
    ]


def _checked(distance_at_home: float) -> str:
    """How the planner checks a pair within the margin at home (``CollisionWorld``)."""
    return "contact" if distance_at_home > 0.0 else "never"


def _derivation(scene: Scene, gripper: Gripper | SceneError) -> dict[str, Any]:
    """Whether ``baton db derive`` can model this hand's gripper (its pads on both sides of
    the tool's x axis): its opening, or why not. A scene used only with a hand-written
    database does not need it."""
    from baton.derive.gripper import pad_gaps

    try:
        if isinstance(gripper, SceneError):
            raise gripper
        at_open, at_closed = pad_gaps(scene, gripper)
    except SceneError as exc:
        return {"ok": False, "problem": exc.message}
    return {
        "ok": True,
        "open_width": _r(gripper.open_width),
        "closed_width": _r(gripper.closed_width),
        "gap_at_open_m": _r(at_open),
        "gap_at_closed_m": _r(at_closed),
    }


def _warnings(hands: dict[str, dict[str, Any]], contacts: list[dict[str, Any]]) -> list[str]:
    """What the binding allows but will not work: a hand derivation cannot model, a hand
    that reaches none of the sampled poses above the surfaces, geoms within the margin at
    home (the planner checks them for contact only, or never if they touch)."""
    out = []
    if contacts:
        from baton.service.geometric.settings import GeometricSettings

        margin = GeometricSettings().collision_margin
    for c in contacts:
        a, b = c["geoms"]
        d = c["distance_m"]
        if c["checked"] == "contact":
            out.append(
                f"at home {a} and {b} are {1e3 * d:.1f} mm apart, within the planner's "
                f"collision margin ({1e3 * margin:.0f} mm): it checks this pair for contact "
                "only, without the margin, in every configuration; move them further apart in "
                "the MJCF or the home to keep the margin between them"
            )
            continue
        how = f"overlap by {-1e3 * d:.1f} mm" if d < 0 else "touch"
        out.append(
            f"at home {a} and {b} {how}, within the planner's collision margin "
            f"({1e3 * margin:.0f} mm): it never checks this pair against each other, "
            "in any configuration; if they are not meant to touch, move them further apart in "
            "the MJCF or the home"
        )
    for ee, h in hands.items():
        d = h["derivation"]
        closing = h.get("closing_angle_deg")
        # gaps are measured along the tool frame's x axis: meaningless when the fingers
        # close along another line (said below), and read as "the fingers do not move"
        across = closing is None or closing <= CLOSING_DEG
        if not d["ok"]:
            out.append(
                f"{ee}: baton db derive cannot model its gripper ({d['problem']}); "
                "list both pads in finger_geoms, and put the tool frame's x axis across the "
                "fingers (tool.offset's quaternion)"
            )
        elif across and d["gap_at_open_m"] < d["gap_at_closed_m"] - FINGER_TRAVEL_M:
            out.append(
                f"{ee}: its pads are {1e3 * d['gap_at_open_m']:.1f} mm apart after the hand's "
                f"open controls and {1e3 * d['gap_at_closed_m']:.1f} mm after its closed ones: "
                "hand.open and hand.closed look swapped"
            )
        elif across and abs(d["gap_at_open_m"] - d["gap_at_closed_m"]) <= FINGER_TRAVEL_M:
            out.append(
                f"{ee}: its pads are {1e3 * d['gap_at_open_m']:.1f} mm apart after the hand's "
                f"open controls and {1e3 * d['gap_at_closed_m']:.1f} mm after its closed ones: "
                "the fingers do not move; check hand.open, hand.closed and the actuators"
            )
        out += _still_finger_warnings(ee, h["fingers"])
        ahead = h.get("palm_ahead_m")
        if ahead is not None and ahead > PALM_AHEAD_M:
            out.append(
                f"{ee}: the hand's other geoms (its palm) lie {1e3 * ahead:.0f} mm ahead of the "
                f"tool frame along its z axis: {Z_OUT_OF_THE_PALM}"
            )
        angle = h.get("approach_angle_deg")
        if (ahead is None or ahead <= PALM_AHEAD_M) and angle is not None and angle > SIDEWAYS_DEG:
            out.append(
                f"{ee}: the tool frame's z axis is {angle:.0f} degrees off the direction from "
                f"the hand's palm to its fingers: {Z_OUT_OF_THE_PALM}"
            )
        unlisted = h.get("unlisted_chain_joints") or []
        if unlisted:
            out.append(
                f"{ee}: joint(s) {', '.join(unlisted)} lie between its first arm joint and its "
                "tool frame but are not in arm_joints: the planner never moves them (they keep "
                "their home values); list every joint of the arm, base to tip"
            )
        if not across:
            out.append(
                f"{ee}: the fingers close along a line {closing:.0f} degrees from the tool "
                "frame's x axis (seen along z): x should be the closing axis, as grasps are "
                "expressed; turn the tool frame about its z (tool.offset's quaternion, or the "
                "site)"
            )
        r = h["reach"]
        if r["samples"] and r["reached"] == 0:
            out.append(
                f"{ee}: reaches none of {r['samples']} sampled tool poses above the surfaces "
                "(tool z down): is the tool frame's z axis pointing out of the gripper?"
            )
    return out + _unreached_surface_warnings(hands)


def _unreached_surface_warnings(hands: dict[str, dict[str, Any]]) -> list[str]:
    """A surface no hand reaches any sampled pose above (while some hand reaches others):
    nothing is picked from it or placed on it, and derive drops it (outside trial: no
    warning, a 'far 0/20' in the reach line only)."""
    sampled: dict[str, int] = {}
    reached: dict[str, int] = {}
    for h in hands.values():
        for surface, v in h["reach"].get("per_surface", {}).items():
            sampled[surface] = sampled.get(surface, 0) + v["samples"]
            reached[surface] = reached.get(surface, 0) + v["reached"]
    if not any(reached.values()):
        return []  # no surface reached: said per hand (the tool frame), above
    return [
        f"{surface}: no hand reaches any of the {n} tool poses sampled above it (tool z down, "
        f"{len(hands)} hand(s)): no object can be picked from it or placed on it, and "
        "baton db derive drops it; move it within the arms' reach"
        for surface, n in sorted(sampled.items())
        if n and reached[surface] == 0
    ]


def _home(scene: Scene) -> dict[str, Any]:
    user = scene.user_binding
    if user is not None and user.home is not None:
        source = "joint values"
    elif user is not None and user.home_keyframe is None and scene.binding.home_keyframe != "home":
        source = "qpos0 (the model has no 'home' keyframe)"
    else:
        source = f"keyframe {scene.binding.home_keyframe!r}"
    return {
        "source": source,
        "keyframe": scene.binding.home_keyframe,
        "joints": {j: _r(v) for j, v in scene.index.home().items()},
    }


def _still_finger_warnings(ee: str, fingers: list[dict[str, Any]]) -> list[str]:
    """Finger geoms that stay put while the hand's other finger geoms close: a palm or a
    finger's base listed in ``finger_geoms`` (the executor takes its contacts with the
    object for the grasp's, and derive measures the opening between it and a pad)."""
    moving = [f["travel_m"] for f in fingers if f["travel_m"] >= FINGER_TRAVEL_M]
    still = [f for f in fingers if f["travel_m"] < FINGER_TRAVEL_M]
    if not moving or not still:
        return []  # every one moves, or none (said apart: the fingers do not move)
    names = ", ".join(f"{f['geom']} (body {f['body']})" for f in still)
    return [
        f"{ee}: finger geom(s) {names} move less than {1e3 * FINGER_TRAVEL_M:.0f} mm between "
        f"the hand's open and closed controls, the others up to {1e3 * max(moving):.0f} mm: "
        "a palm or a finger's base taken for a pad (the executor counts its contacts with the "
        "object as the grasp's, and db derive measures the opening against it); list only "
        "the geoms that close on the object in finger_geoms"
    ]


def _hand(
    scene: Scene,
    data: mujoco.MjData,
    ee: str,
    modelled: Gripper | SceneError,
    *,
    samples: int,
    seed: int,
) -> dict[str, Any]:
    m, h, b = scene.model, scene.index.hand(ee), scene.binding.hands[ee]
    user = scene.user_binding.end_effectors.get(ee) if scene.user_binding else None
    if isinstance(user, HandSpec) and user.tool is not None:
        offset = user.tool.offset
        tool = (
            f"body {user.tool.body} + offset {list(offset.position)} "
            f"quaternion_wxyz {list(offset.quaternion_wxyz)}"
        )
    else:
        tool = f"site {b.site}"
    joints = []
    for name in h.arm_joints:
        j = m.joint(name).id
        joints.append(
            {
                "name": name,
                "type": _joint_type(m, j),
                "range": [_r(m.jnt_range[j, 0]), _r(m.jnt_range[j, 1])]
                if m.jnt_limited[j]
                else None,
                "actuator": b.arm_actuators[h.arm_joints.index(name)],
            }
        )
    gripper = []
    for k, a in enumerate(h.actuators):
        kind, target = int(m.actuator_trntype[a]), int(m.actuator_trnid[a, 0])
        driven = (
            _name(m, mujoco.mjtObj.mjOBJ_JOINT, target)
            if kind == int(mujoco.mjtTrn.mjTRN_JOINT)
            else None
        )
        pulled = (
            _name(m, mujoco.mjtObj.mjOBJ_TENDON, target)
            if kind == int(mujoco.mjtTrn.mjTRN_TENDON)
            else None
        )
        gripper.append(
            {
                "actuator": b.hand.actuators[k],
                "joint": driven,
                "tendon": pulled,
                "open": _r(h.ctrl_open[k]),
                "closed": _r(h.ctrl_closed[k]),
            }
        )
    from baton.derive.gripper import finger_travel

    travel = finger_travel(scene, ee)
    fingers = [
        {
            "geom": _name(m, mujoco.mjtObj.mjOBJ_GEOM, g),
            "body": scene.index.body_names[int(m.geom_bodyid[g])],
            "travel_m": _r(travel[g]),
        }
        for g in sorted(h.finger_geoms)
    ]
    anchors = [data.xanchor[m.joint(j).id].copy() for j in h.arm_joints]
    tip = data.site_xpos[h.site].copy()
    chain = [*anchors, tip]
    radius = sum(float(np.linalg.norm(q - p)) for p, q in zip(chain, chain[1:], strict=False))
    return {
        "arm_joints": joints,
        "tool_frame": tool,
        "tool_site": b.site,
        "tool_at_home": [_r(x) for x in tip],
        "gripper": gripper,
        "fingers": fingers,
        "derivation": _derivation(scene, modelled),
        "palm_ahead_m": _palm_ahead(scene, data, ee),
        "approach_angle_deg": _approach_angle(scene, data, ee),
        "closing_angle_deg": _closing_angle(scene, data, ee),
        "unlisted_chain_joints": _unlisted_chain_joints(scene, ee),
        "reach": {
            "base": [_r(x) for x in anchors[0]],
            "radius": _r(radius, 3),
            **_reach(scene, ee, samples=samples, seed=seed),
        },
    }


def _palm_ahead(scene: Scene, data: mujoco.MjData, ee: str) -> float | None:
    """How far ahead of the tool frame, along its z, the hand's other geoms (its palm, the
    fingers' stems) lie on average at home; None when the hand has no other geom. Negative
    when z points out of the palm, as the binding's tool frame must."""
    h = scene.index.hand(ee)
    others = sorted(h.geoms - h.finger_geoms)  # the tool body's subtree, fingers aside
    if not others:
        return None
    origin, R = data.site_xpos[h.site], data.site_xmat[h.site].reshape(3, 3)
    return _r(float(np.mean([(R.T @ (data.geom_xpos[g] - origin))[2] for g in others])))


def _approach_angle(scene: Scene, data: mujoco.MjData, ee: str) -> float | None:
    """The angle in degrees, at home, between the tool frame's z and the direction from the
    hand's other geoms (its palm) to its fingers, on average; None without both, or when
    they are less than 5 mm apart. Near 0 for a tool frame whose z is the approach."""
    h = scene.index.hand(ee)
    others, fingers = sorted(h.geoms - h.finger_geoms), sorted(h.finger_geoms)
    if not others or not fingers:
        return None
    palm = np.mean([data.geom_xpos[g] for g in others], axis=0)
    tips = np.mean([data.geom_xpos[g] for g in fingers], axis=0)
    direction = tips - palm
    length = float(np.linalg.norm(direction))
    if length < APPROACH_MIN_M:
        return None
    z = data.site_xmat[h.site].reshape(3, 3)[:, 2]
    cosine = float(np.clip(direction @ z / length, -1.0, 1.0))
    return _r(math.degrees(math.acos(cosine)), 1)


def _unlisted_chain_joints(scene: Scene, ee: str) -> list[str]:
    """Hinge and slide joints between the hand's first arm joint and its tool frame that
    the binding's ``arm_joints`` leave out (the planner would never move them)."""
    m, h = scene.model, scene.index.hand(ee)
    listed = set(h.arm_joints)
    first = int(m.jnt_bodyid[m.joint(h.arm_joints[0]).id])
    body = int(m.site_bodyid[h.site])
    chain = []
    while body > 0 and body != first:
        chain.append(body)
        body = int(m.body_parentid[body])
    if body != first:
        return []
    chain.append(first)
    out = []
    for b in reversed(chain):
        for j in range(int(m.body_jntadr[b]), int(m.body_jntadr[b]) + int(m.body_jntnum[b])):
            name = _name(m, mujoco.mjtObj.mjOBJ_JOINT, j)
            kind = int(m.jnt_type[j])
            one_dof = kind in (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
            if one_dof and name not in listed:
                out.append(name)
    return out


def _closing_angle(scene: Scene, data: mujoco.MjData, ee: str) -> float | None:
    """The angle in degrees, at home, between the tool frame's x axis and the line joining
    the two fingers' pads (their bodies' geoms, on average), seen along the tool's z; None
    for a hand whose pads are on fewer than two bodies. Near 0 for a tool frame whose x is
    the closing axis, as grasps are expressed."""
    m, h = scene.model, scene.index.hand(ee)
    by_body: dict[int, list[int]] = {}
    for g in sorted(h.finger_geoms):
        by_body.setdefault(int(m.geom_bodyid[g]), []).append(g)
    if len(by_body) < 2:
        return None
    centres = [np.mean([data.geom_xpos[g] for g in gs], axis=0) for gs in by_body.values()]
    a, b = max(
        ((p, q) for i, p in enumerate(centres) for q in centres[i + 1 :]),
        key=lambda pq: float(np.linalg.norm(pq[0] - pq[1])),
    )
    R = data.site_xmat[h.site].reshape(3, 3)
    across = R.T @ (a - b)
    planar = float(np.hypot(across[0], across[1]))
    if planar < APPROACH_MIN_M:
        return None
    return _r(math.degrees(math.acos(min(1.0, abs(float(across[0])) / planar))), 1)


def _reach(scene: Scene, hand: str, *, samples: int, seed: int) -> dict[str, Any]:
    """The fraction of sampled tool poses above each surface the hand reaches by IK (tool z
    pointing down, a random yaw; kinematics only, no collision check)."""
    if samples <= 0 or not scene.tops:
        return {"samples": 0, "reached": 0, "fraction": None, "per_surface": {}}
    from baton.service.geometric.kinematics import IKSettings, IKSolver
    from baton.transforms import Transform, rot_x, rot_z

    ik = IKSolver(scene, IKSettings(seeds=4))
    rng = np.random.default_rng(seed)
    per_surface: dict[str, dict[str, int]] = {}
    for surface, top in sorted(scene.tops.items()):
        reached = 0
        for point in _points_in(top, samples, rng):
            R = rot_z(float(rng.uniform(-math.pi, math.pi)))[:3, :3] @ rot_x(math.pi)[:3, :3]
            target = Transform.from_matrix(R, [point[0], point[1], top.height + REACH_CLEARANCE])
            try:
                ik.solve({hand: target}, rng)
            except IKFailure:
                continue
            reached += 1
        per_surface[surface] = {"samples": samples, "reached": reached}
    total = sum(s["samples"] for s in per_surface.values())
    hits = sum(s["reached"] for s in per_surface.values())
    return {
        "samples": total,
        "reached": hits,
        "fraction": _r(hits / total, 3),
        "per_surface": per_surface,
    }


def _points_in(top: SurfaceTop, count: int, rng: np.random.Generator) -> list[np.ndarray]:
    """``count`` points uniform in the outline (rejection from its bounds)."""
    (x0, y0), (x1, y1) = top.bounds
    polygon = np.array(top.outline)
    out: list[np.ndarray] = []
    for _ in range(1000 * count):
        if len(out) == count:
            break
        p = rng.uniform([x0, y0], [x1, y1])
        if _inside(polygon, p):
            out.append(p)
    return out


def _inside(polygon: np.ndarray, p: np.ndarray) -> bool:
    """Even-odd rule."""
    inside = False
    n = len(polygon)
    for i in range(n):
        (xa, ya), (xb, yb) = polygon[i], polygon[(i + 1) % n]
        if (ya > p[1]) != (yb > p[1]) and p[0] < xa + (p[1] - ya) * (xb - xa) / (yb - ya):
            inside = not inside
    return inside


def _surface(scene: Scene, data: mujoco.MjData, ee: str) -> dict[str, Any]:
    m, s, b = scene.model, scene.index.surface(ee), scene.binding.surfaces[ee]
    user = scene.user_binding.end_effectors.get(ee) if scene.user_binding else None
    top = scene.tops.get(ee)
    if isinstance(user, SurfaceSpec) and user.polygon is not None:
        face = "polygon"
    else:
        face = f"{_geom_type(m, s.geom)} geom {b.geom}"
    out: dict[str, Any] = {
        "geom": b.geom,
        "top_face": face,
        "frame_site": b.frame_site,
        "frame_origin": [_r(x) for x in data.site_xpos[s.frame_site]],
    }
    if top is not None:
        (x0, y0), (x1, y1) = top.bounds
        # along the surface frame's x and y (a turned table's own edges, not the world's)
        R = data.site_xmat[s.frame_site].reshape(3, 3)
        local = (np.array(top.outline) - data.site_xpos[s.frame_site][:2]) @ R[:2, :2]
        size = local.max(axis=0) - local.min(axis=0)
        out |= {
            "height": _r(top.height),
            "extent": {"x": [_r(x0), _r(x1)], "y": [_r(y0), _r(y1)]},
            "size": [_r(size[0]), _r(size[1])],
            "outline": [[_r(x), _r(y)] for x, y in top.outline],
            "filled": _r(_top_fill(m, s.geom), 3),
        }
    return out


def _top_fill(m: mujoco.MjModel, g: int) -> float:
    """The share of the top face's outline the geom's top really covers: pi/4 for a
    cylinder (its outline is its bounding square), 1 otherwise (a box's or a mesh's outline
    is the hull of its highest corners or vertices)."""
    return math.pi / 4 if int(m.geom_type[g]) == int(mujoco.mjtGeom.mjGEOM_CYLINDER) else 1.0


def _object(scene: Scene, object_id: str) -> dict[str, Any]:
    m, o = scene.model, scene.index.object(object_id)
    geoms = []
    for g in o.bound_geoms:
        kind = _geom_type(m, g)
        size = m.geom_size[g]
        if kind == "box":
            dims: dict[str, Any] = {"half_sizes": [_r(x) for x in size]}
        elif kind in ("cylinder", "capsule"):
            dims = {"radius": _r(size[0]), "half_length": _r(size[1])}
        elif kind == "sphere":
            dims = {"radius": _r(size[0])}
        else:
            dims = {"aabb_half_sizes": [_r(x) for x in m.geom_aabb[g, 3:]]}
        geoms.append({"geom": _name(m, mujoco.mjtObj.mjOBJ_GEOM, g), "shape": kind, **dims})
    return {
        "body": scene.binding.objects[object_id].body,
        "mass": _r(m.body_subtreemass[o.body]),
        "geoms": geoms,
        "symmetry": o.symmetry.kind,
    }


# ---------------------------------------------------------------- text
def render(report: dict[str, Any]) -> str:
    where = os.path.normpath(os.path.join(report["directory"], report["mjcf"]))
    lines = [f"scene {report['scene']}: {where}"]
    if report["added"]:
        lines.append(f"  added to the model (not to the file): {', '.join(report['added'])}")
    home = report["home"]
    lines.append(
        f"home: {home['source']}: " + ", ".join(f"{j} {v:g}" for j, v in home["joints"].items())
    )
    lines.append("hands:")
    for ee, h in report["hands"].items():
        lines.append(f"  {ee}: {len(h['arm_joints'])} arm joints")
        for j in h["arm_joints"]:
            rng = f"[{j['range'][0]:g}, {j['range'][1]:g}]" if j["range"] else "unlimited"
            lines.append(f"    {j['name']:<20} {j['type']:<6} {rng:<22} actuator {j['actuator']}")
        lines.append(
            f"    tool frame: {h['tool_frame']} (site {h['tool_site']}), at home {h['tool_at_home']}"
        )
        for g in h["gripper"]:
            drives = f"tendon {g['tendon']}" if g.get("tendon") else f"joint {g['joint'] or '-'}"
            lines.append(
                f"    gripper: {g['actuator']} ({drives}) open {g['open']:g} closed {g['closed']:g}"
            )
        lines.append(
            "    fingers: "
            + ", ".join(
                f"{f['geom']} ({f['body']}, travels {1e3 * f['travel_m']:.0f} mm)"
                for f in h["fingers"]
            )
        )
        d = h["derivation"]
        lines.append(
            f"    derivation: gripper opens {d['open_width']:g} m, closes to {d['closed_width']:g} m"
            if d["ok"]
            else f"    derivation: not possible: {d['problem']}"
        )
        r = h["reach"]
        if r["samples"]:
            per = ", ".join(
                f"{s} {v['reached']}/{v['samples']}" for s, v in r["per_surface"].items()
            )
            lines.append(
                f"    reach: {r['reached']}/{r['samples']} sampled poses {REACH_CLEARANCE:g} m above "
                f"the surfaces, tool z down ({100 * r['fraction']:.0f}%: {per}); radius "
                f"{r['radius']:g} m from {r['base']}"
            )
        else:
            lines.append(f"    reach: radius {r['radius']:g} m from {r['base']} (not sampled)")
    lines.append("surfaces:")
    for ee, s in report["surfaces"].items():
        if "extent" in s:
            e = s["extent"]
            lines.append(
                f"  {ee}: {s['top_face']}, top face x [{e['x'][0]:g}, {e['x'][1]:g}] "
                f"y [{e['y'][0]:g}, {e['y'][1]:g}] ({s['size'][0]:g} x {s['size'][1]:g} m, "
                f"{len(s['outline'])} vertices) at height {s['height']:g}; frame {s['frame_site']} "
                f"at {s['frame_origin']}"
            )
        else:
            lines.append(
                f"  {ee}: geom {s['geom']}; frame {s['frame_site']} at {s['frame_origin']}"
            )
    lines.append("objects:")
    for o, v in report["objects"].items():
        shapes = "; ".join(
            f"{g['geom']} {g['shape']} "
            + " ".join(f"{k} {val}" for k, val in g.items() if k not in ("geom", "shape"))
            for g in v["geoms"]
        )
        lines.append(
            f"  {o}: body {v['body']} ({v['mass']:g} kg), {shapes}; symmetry {v['symmetry']}"
        )
    for warning in report["warnings"]:
        lines.append(f"warning: {warning}")
    return "\n".join(lines)
