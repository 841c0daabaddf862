"""Cartesian -> semantic conversion of a free object's pose (paper Sec. IV-B).

1. the workspaces containing the pose (polygon, closed, and height band);
2. the non-movable end-effectors reaching those workspaces (a free object rests on one);
3. the grasp of that end-effector whose resting pose equals the pose up to a rotation
   about the surface normal and a translation in the surface plane.

Surface frame convention: the surface of a non-movable end-effector in workspace w is the
plane ``z = z_min`` of w's height band, normal +z (world up). A resting pose matches when
the world's up direction seen in the object frame agrees (``angle_tolerance``) and the
object's height above the surface agrees (``height_tolerance``); failing that, modulo the
object's symmetry (its database shape: a lying cylinder rolled about its axis, an upright one
on its other end, a box turned half over rest as before). Ties go to the workspace the point
lies deepest in, then a grasp matched as authored (not through the symmetry), then the
smallest orientation error, then database order. A pose in two overlapping workspaces is in
both: :func:`localize_candidates` gives one state per workspace, and the planner keeps the
cheapest plan from (or to) any of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from baton.scenes.symmetry import Symmetry
from baton.schemas.common import Pose, State
from baton.schemas.database import Database, WorkspaceRecord
from baton.schemas.errors import NoMatchingGrasp, PoseOutsideWorkspaces, UnknownObject
from baton.transforms import up_in_frame


@dataclass(frozen=True)
class Tolerances:
    angle: float = 0.15
    """Radians between the pose's and the resting pose's up directions."""
    height: float = 0.03
    """Metres between the pose's height above the surface and the resting height."""
    border: float = 1e-6
    """Metres: points this close outside a polygon count as on its border."""
    workspace: float = 0.02
    """Metres: a pose in no workspace but this close to one (a dropped object that came to
    rest just past a border) is localised to the nearest such workspace; the plan reports
    it (``Plan.localized``). 0 turns it off."""


def signed_depth(polygon: list[tuple[float, float]], x: float, y: float) -> float:
    """Distance from (x, y) to the polygon boundary, positive inside, negative outside."""
    inside = False
    best = math.inf
    n = len(polygon)
    for i in range(n):
        (x1, y1), (x2, y2) = polygon[i], polygon[(i + 1) % n]
        if (y1 > y) != (y2 > y):
            cross = x1 + (y - y1) / (y2 - y1) * (x2 - x1)  # the ratio first: in [0, 1]
            if x < cross:
                inside = not inside
        dx, dy = x2 - x1, y2 - y1
        length = math.hypot(dx, dy)  # along the unit direction: no square to overflow
        along = ((x - x1) * (dx / length) + (y - y1) * (dy / length)) / length if length else 0.0
        t = max(0.0, min(1.0, along))
        best = min(best, math.hypot(x - (x1 + t * dx), y - (y1 + t * dy)))
    return best if inside else -best


def containing_workspaces(
    db: Database, pose: Pose, tol: Tolerances = Tolerances()
) -> list[tuple[WorkspaceRecord, float]]:
    """Workspaces whose region contains the pose's position, deepest first."""
    x, y, z = pose.position
    found = []
    for ws in db.workspaces:
        if ws.polygon is None or ws.z is None:
            continue
        depth = signed_depth(ws.polygon, x, y)
        if depth >= -tol.border and ws.z[0] - tol.border <= z <= ws.z[1] + tol.border:
            found.append((ws, depth))
    found.sort(key=lambda item: -item[1])
    return found


def workspaces_by_distance(db: Database, pose: Pose) -> list[tuple[float, WorkspaceRecord]]:
    """Workspaces with geometry and the distance (m) of the pose's position from each region
    (0 inside), nearest first; ties in database order."""
    x, y, z = pose.position
    ranked = []
    for ws in db.workspaces:
        if ws.polygon is None or ws.z is None:
            continue
        depth = signed_depth(ws.polygon, x, y)
        dz = max(ws.z[0] - z, z - ws.z[1], 0.0)
        ranked.append((math.hypot(max(-depth, 0.0), dz), ws))
    ranked.sort(key=lambda item: item[0])
    return ranked


def _outside_message(db: Database, pose: Pose, tol: Tolerances) -> str:
    x, y, z = pose.position
    ranked = workspaces_by_distance(db, pose)
    if not ranked:
        return (
            f"pose at ({_m(x)}, {_m(y)}, {_m(z)}) cannot be localised: no workspace of database "
            f"{db.name!r} has geometry (polygon and z); give the state instead"
        )
    closest = ", ".join(
        f"{ws.id} ({_m(dist)} m away, z in [{ws.z[0]:.3f}, {ws.z[1]:.3f}])"  # type: ignore[index]
        for dist, ws in ranked[:3]
    )
    return (
        f"pose at ({_m(x)}, {_m(y)}, {_m(z)}) lies in no workspace (nor within the localisation "
        f"tolerance of {tol.workspace:.3f} m of one); closest: {closest}"
    )


def _m(value: float) -> str:
    """A length in metres to the millimetre, or (absurdly far) in 4 significant digits: a
    request's 1e300 is no reason for a 300-digit message."""
    return f"{value:.3f}" if abs(value) < 1e6 else f"{value:.4g}"


@dataclass(frozen=True)
class Localized:
    """A pose's semantic state, and how far outside its workspace the pose lies (0: inside;
    > 0: localised to the nearest workspace within ``Tolerances.workspace``)."""

    state: State
    outside_m: float = 0.0


def localize(db: Database, object_id: str, pose: Pose, tol: Tolerances = Tolerances()) -> State:
    """The semantic state of a free object at ``pose`` (world frame)."""
    return localize_pose(db, object_id, pose, tol).state


def localize_pose(
    db: Database, object_id: str, pose: Pose, tol: Tolerances = Tolerances()
) -> Localized:
    """The semantic state of a free object at ``pose`` (world frame), and whether the pose was
    outside every workspace but within ``tol.workspace`` of the nearest (then localised
    there: a surface extends a little past a workspace's border)."""
    return localize_candidates(db, object_id, pose, tol)[0]


def localize_candidates(
    db: Database, object_id: str, pose: Pose, tol: Tolerances = Tolerances()
) -> list[Localized]:
    """Every state the object at ``pose`` is in: one per workspace containing the pose
    (workspaces may overlap, and a pose in two is in both), each with the resting grasp that
    matches best there; in the order of the ties above, so the first is :func:`localize_pose`'s.
    A planner searches from each and keeps the cheapest plan."""
    obj = next((o for o in db.objects if o.id == object_id), None)
    if obj is None:
        known = ", ".join(o.id for o in db.objects)
        raise UnknownObject(f"object {object_id!r} is not in database {db.name!r}; known: {known}")
    outside_m = 0.0
    workspaces = containing_workspaces(db, pose, tol)
    if not workspaces and tol.workspace > 0:
        near = [(d, ws) for d, ws in workspaces_by_distance(db, pose) if d <= tol.workspace]
        if near:
            outside_m, nearest = near[0]
            workspaces = [(nearest, -outside_m)]
    if not workspaces:
        raise PoseOutsideWorkspaces(_outside_message(db, pose, tol))

    surfaces = {e.id: e for e in db.end_effectors if not e.movable}
    up = up_in_frame(pose.quaternion_wxyz)  # world +z in the object frame
    symmetry = Symmetry.of_shape(obj.shape.type if obj.shape is not None else None)
    candidates: list[tuple[float, float, float, float, int, State]] = []
    near_misses: list[tuple[float, float, str]] = []
    order = 0
    for ws, depth in workspaces:
        assert ws.z is not None
        height = pose.position[2] - ws.z[0]
        for g in db.grasps:
            ee = surfaces.get(g.end_effector)
            if g.object != object_id or ee is None or ws.id not in ee.workspaces:
                continue
            order += 1
            if g.object_in_end_effector is None:
                near_misses.append((math.inf, math.inf, f"{g.id} on {ee.id} (no resting pose)"))
                continue
            rest = g.object_in_end_effector
            rest_up = up_in_frame(rest.quaternion_wxyz)
            # A grasp matched as authored comes first; modulo the object's symmetry (a lying
            # cylinder that rolled rests as it did) only when it does not match so.
            plain = float(np.arccos(np.clip(up @ rest_up, -1.0, 1.0)))
            symmetric = plain > tol.angle
            angle = symmetry.up_error(up, rest_up) if symmetric else plain
            dh = abs(height - rest.position[2])
            state = State(end_effector=ee.id, grasp=g.id, workspace=ws.id)
            if angle <= tol.angle and dh <= tol.height:
                candidates.append((-depth, float(symmetric), angle, dh, order, state))
            else:
                near_misses.append((angle, dh, f"{g.id} on {ee.id} in {ws.id}"))
    if candidates:
        candidates.sort(key=lambda c: c[:5])
        best: dict[str, State] = {}  # per workspace, its best grasp; in candidates' order
        for *_key, state in candidates:
            best.setdefault(state.workspace, state)
        return [Localized(state=state, outside_m=outside_m) for state in best.values()]

    in_ws = ", ".join(ws.id for ws, _ in workspaces)
    if outside_m > 0:
        in_ws += f" ({outside_m:.3f} m outside it, within {tol.workspace:.3f} m)"
    if not near_misses:
        raise NoMatchingGrasp(
            f"pose of {object_id!r} lies in workspace(s) {in_ws}, but no non-movable end-effector "
            f"there has a grasp of {object_id!r} (a free object must rest on a surface)"
        )
    near_misses.sort()
    closest = "; ".join(
        f"{name}: up-direction error {a:.3f} rad, height error {h:.3f} m"
        if math.isfinite(a)
        else f"{name}: the grasp gives no object_in_end_effector to compare a pose with"
        for a, h, name in near_misses[:3]
    )
    raise NoMatchingGrasp(
        f"pose of {object_id!r} in workspace(s) {in_ws} matches no resting grasp within "
        f"{tol.angle:.3f} rad and {tol.height:.3f} m; closest: {closest}"
    )
