"""``--mirror FROM:TO``: the grasps of hand FROM, mirrored about the robot's symmetry plane,
become the grasps of hand TO (TO's own derived grasps are replaced).

The plane is the one bisecting the two hands' end-effector sites at the home keyframe
(normal: from FROM's site to TO's). A grasp is the site pose in the object frame, so only
the plane's normal matters, expressed in the frame of the object as it stands in the scene
at home; it must be a mirror plane of the object (any for a sphere, one holding or normal to
a cylinder's axis, a box's face plane), within ``SNAP_DEG`` degrees, to which it is snapped.

A mirrored grasp's id is FROM's with TO's prefix and ``_m`` appended (``left_x_from_py``
-> ``right_x_from_py_m``: the kind names FROM's geometry, which the mirror turns into
another; its ``name`` says "mirror of left_x_from_py").

A site pose ``T = (R, p)`` reflected by ``S = I - 2 n n^T`` is left-handed; the gripper is
taken to be mirror-symmetric across its own site xz plane (two pads closing along x), so
the mirrored site is ``(S R F, S p)`` with ``F = diag(1, -1, 1)``: approach and closing axes
are the reflected ones, y flipped to stay right-handed. Quality and hand closure are kept.
Mirroring twice gives the original grasp back.
"""

from __future__ import annotations

import math

import numpy as np

from baton.derive.grasps import hand_prefix
from baton.derive.poses import from_pose, inverse, to_pose
from baton.derive.report import Report
from baton.scenes.loader import Scene
from baton.schemas.database import (
    BoxShape,
    CylinderShape,
    GraspRecord,
    ObjectRecord,
    SphereShape,
)
from baton.schemas.errors import SceneError

__all__ = [
    "SNAP_DEG",
    "mirror_grasp",
    "mirror_hands",
    "mirror_normal",
    "object_plane_normal",
    "parse_mirror",
]

SNAP_DEG = 10.0
"""How far (degrees) the hands' plane may be off a mirror plane of the object."""

_FLIP_Y = np.diag([1.0, -1.0, 1.0])


def parse_mirror(text: str, hands: list[str]) -> tuple[str, str]:
    """``FROM:TO`` as two distinct hands of the scene; SceneError naming the known ones."""
    source, sep, target = text.partition(":")
    known = ", ".join(sorted(hands))
    if not sep or not source or not target:
        raise SceneError(f"--mirror {text!r} must be FROM:TO, two hands (known: {known})")
    for hand in (source, target):
        if hand not in hands:
            raise SceneError(f"--mirror {text!r}: {hand!r} is no hand of the scene; known: {known}")
    if source == target:
        raise SceneError(f"--mirror {text!r}: FROM and TO must be two different hands")
    return source, target


def mirror_normal(scene: Scene, source: str, target: str) -> np.ndarray:
    """World-frame unit normal of the plane bisecting the two hands' sites at home."""
    data = scene.make_data()
    model = scene.model
    a = data.site_xpos[model.site(scene.hand(source).site).id]
    b = data.site_xpos[model.site(scene.hand(target).site).id]
    d = np.asarray(b, dtype=float) - np.asarray(a, dtype=float)
    norm = float(np.linalg.norm(d))
    if norm < 1e-6:
        raise SceneError(
            f"--mirror {source}:{target}: the two hands' sites coincide at home; "
            "no symmetry plane between them"
        )
    return d / norm


def object_plane_normal(
    obj: ObjectRecord, R_world_object: np.ndarray, n_world: np.ndarray
) -> np.ndarray:
    """The mirror plane's normal in the object frame, snapped to a mirror plane of its shape."""
    n = R_world_object.T @ n_world
    cos_snap, sin_snap = math.cos(math.radians(SNAP_DEG)), math.sin(math.radians(SNAP_DEG))
    shape = obj.shape
    if isinstance(shape, SphereShape):
        return n
    if isinstance(shape, BoxShape):
        axis = int(np.argmax(np.abs(n)))
        if abs(n[axis]) >= cos_snap:
            return np.sign(n[axis]) * np.eye(3)[axis]
    elif isinstance(shape, CylinderShape):
        if abs(n[2]) >= cos_snap:
            return np.array([0.0, 0.0, math.copysign(1.0, n[2])])
        if abs(n[2]) <= sin_snap:
            flat = np.array([n[0], n[1], 0.0])
            return flat / np.linalg.norm(flat)
    else:
        kind = "no shape" if shape is None else f"a {shape.type} shape"
        raise SceneError(
            f"--mirror: object {obj.id!r} has {kind}; mirroring needs box, cylinder, sphere"
        )
    raise SceneError(
        f"--mirror: the hands' symmetry plane (normal {np.round(n, 3).tolist()} in the frame "
        f"of {obj.id!r}) is more than {SNAP_DEG:g} degrees off every mirror plane of its "
        f"{shape.type} shape; the grasps cannot be mirrored onto the same object"
    )


def _mirror_T(T: np.ndarray, S: np.ndarray) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = S @ T[:3, :3] @ _FLIP_Y
    out[:3, 3] = S @ T[:3, 3]
    return out


def mirror_grasp(
    grasp: GraspRecord, normal: np.ndarray, end_effector: str, gid: str
) -> GraspRecord:
    """``grasp`` reflected about the plane through the object's origin with ``normal``
    (object frame), for ``end_effector`` under the id ``gid``."""
    S = np.eye(3) - 2.0 * np.outer(normal, normal)
    approach = None
    if grasp.approach is not None:
        approach = [to_pose(_mirror_T(from_pose(p), S)) for p in grasp.approach]
    in_hand = None
    if grasp.object_in_end_effector is not None:
        T_object_site = inverse(from_pose(grasp.object_in_end_effector))
        in_hand = to_pose(inverse(_mirror_T(T_object_site, S)))
    return grasp.model_copy(
        update={
            "id": gid,
            "name": gid,
            "end_effector": end_effector,
            "transitions": [],
            "approach": approach,
            "object_in_end_effector": in_hand,
        }
    )


def _mirrored_id(gid: str, obj: str, source: str, target: str) -> str:
    prefix = f"{obj}." if gid.startswith(f"{obj}.") else ""
    rest = gid[len(prefix) :]
    src, dst = hand_prefix(source), hand_prefix(target)
    kind = rest[len(src) + 1 :] if rest.startswith(f"{src}_") else rest
    return f"{prefix}{dst}_{kind}_m"


def mirror_hands(
    scene: Scene,
    objects: list[ObjectRecord],
    grasps: list[GraspRecord],
    source: str,
    target: str,
    report: Report,
) -> list[GraspRecord]:
    """``grasps`` with TO's replaced by FROM's, mirrored (transitions are derived later)."""
    n_world = mirror_normal(scene, source, target)
    data = scene.make_data()
    normals = {}
    for obj in objects:
        body = scene.index.object(obj.id).body
        R_world_object = np.asarray(data.xmat[body], dtype=float).reshape(3, 3)
        normals[obj.id] = object_plane_normal(obj, R_world_object, n_world)
    kept = [g for g in grasps if g.end_effector != target]
    for g in grasps:
        if g.end_effector == target:
            report.drop("grasps", f"{target}/{g.id}", f"replaced by the mirror of {source}'s")
    ids = {g.id for g in kept}
    mirrored = []
    for g in grasps:
        if g.end_effector != source:
            continue
        gid = _mirrored_id(g.id, g.object, source, target)
        if gid in ids:
            raise SceneError(
                f"--mirror {source}:{target}: the mirrored id {gid!r} of {g.id!r} is taken"
            )
        ids.add(gid)
        mirrored.append(
            mirror_grasp(g, normals[g.object], target, gid).model_copy(
                update={"name": f"mirror of {g.id}"}
            )
        )
        report.keep("grasps", f"{target}/{gid}", f"mirrored from {source}/{g.id}")
    if not mirrored:
        raise SceneError(f"--mirror {source}:{target}: {source!r} has no grasps to mirror")
    return kept + mirrored
