"""Candidate object poses for transitions (paper Sec. IV-D).

* On a surface (pick/place in workspace w): positions in w's polygon (its centroid first,
  then samples by distance from it, kept a margin inside the border) combined with
  rotations about the surface normal, each put at the resting height of the table grasp.
* In the air (handoff in w): orientations for which the giver's and the receiver's approach
  directions line up best with a preferred direction (from the giver towards the receiver,
  and back), at a few heights above w; the caller then searches locally around them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from baton.schemas.common import Pose, Vector2
from baton.schemas.database import WorkspaceRecord
from baton.schemas.errors import GeometricFailure
from baton.service.semantic.localize import signed_depth
from baton.transforms import Matrix, make, quat_to_matrix, rot_axis, rot_z


@dataclass(frozen=True)
class CandidateSettings:
    surface_positions: int = 10
    surface_angles: int = 8
    border_margin: float = 0.04
    handoff_heights: tuple[float, ...] = (0.20, 0.25, 0.15)
    """Heights of the object above the workspace's z_min for an aerial handoff (m)."""
    handoff_orientations: int = 24
    """Best-scored orientations kept per height."""


def polygon_centroid(polygon: list[tuple[float, float]]) -> tuple[float, float]:
    n = len(polygon)
    a = cx = cy = 0.0
    for i in range(n):
        x1, y1 = polygon[i]
        x2, y2 = polygon[(i + 1) % n]
        cross = x1 * y2 - x2 * y1
        a += cross
        cx += (x1 + x2) * cross
        cy += (y1 + y2) * cross
    if abs(a) < 1e-12:
        xs, ys = zip(*polygon, strict=True)
        return (sum(xs) / n, sum(ys) / n)
    return (cx / (3 * a), cy / (3 * a))


def geometry_of(ws: WorkspaceRecord) -> tuple[list[Vector2], tuple[float, float]]:
    """The workspace's polygon and z range; GeometricFailure if the database gives none
    (a workspace without geometry can be planned semantically, not geometrically)."""
    if ws.polygon is None or ws.z is None:
        raise GeometricFailure(
            f"workspace {ws.id!r} has no {'polygon' if ws.polygon is None else 'z range'}: "
            "cartesian planning needs both"
        )
    return ws.polygon, ws.z


def surface_positions(
    ws: WorkspaceRecord, rng: np.random.Generator, count: int, margin: float
) -> list[tuple[float, float]]:
    """Points of the workspace polygon, centroid first, then by distance from it."""
    poly, _z = geometry_of(ws)
    centroid = polygon_centroid(poly)
    xs = [p[0] for p in poly]
    ys = [p[1] for p in poly]
    found: list[tuple[float, float]] = []
    for _ in range(count * 40):
        if len(found) >= count - 1:
            break
        x, y = rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys))
        if signed_depth(poly, x, y) >= margin:
            found.append((float(x), float(y)))
    found.sort(key=lambda p: math.hypot(p[0] - centroid[0], p[1] - centroid[1]))
    return [centroid, *found]


def surface_poses(
    ws: WorkspaceRecord, rest: Pose, rng: np.random.Generator, settings: CandidateSettings
) -> list[Matrix]:
    """Object poses resting on the surface in ``ws``, best first."""
    _poly, (z_low, _z_high) = geometry_of(ws)
    r_rest = quat_to_matrix(rest.quaternion_wxyz)
    z = z_low + rest.position[2]
    angles = sorted(
        (2 * math.pi * k / settings.surface_angles for k in range(settings.surface_angles)),
        key=lambda a: abs(math.remainder(a, 2 * math.pi)),
    )
    poses = []
    for x, y in surface_positions(ws, rng, settings.surface_positions, settings.border_margin):
        for theta in angles:
            poses.append(make(rot_z(theta) @ r_rest, np.array([x, y, z])))
    return poses


def on_surface(ws: WorkspaceRecord, rest: Pose, x: float, y: float, theta: float) -> Matrix:
    """The object resting on ``ws``'s surface at (x, y), rotated by theta about the normal."""
    _poly, (z_low, _z_high) = geometry_of(ws)
    r = rot_z(theta) @ quat_to_matrix(rest.quaternion_wxyz)
    return make(r, np.array([x, y, z_low + rest.position[2]]))


def _approach_axis(T_object_site: Matrix) -> np.ndarray:
    """The site's z axis (its approach direction) in the object frame."""
    return T_object_site[:3, 2]


def handoff_poses(
    ws: WorkspaceRecord,
    T_object_giver_site: Matrix,
    T_object_receiver_site: Matrix,
    preferred: np.ndarray,
    rng: np.random.Generator,
    settings: CandidateSettings,
) -> list[Matrix]:
    """Aerial handoff poses in ``ws``, best aligned with ``preferred`` first.

    ``preferred`` is a unit world direction from the giver towards the receiver: the
    giver's approach should point along it, the receiver's against it.
    """
    polygon, (z_low, z_high) = geometry_of(ws)
    cx, cy = polygon_centroid(polygon)
    a_giver = _approach_axis(T_object_giver_site)
    a_receiver = _approach_axis(T_object_receiver_site)
    rotations = []
    for k in range(24):
        for axis, angle in [
            ((1.0, 0.0, 0.0), 0.0),
            ((1.0, 0.0, 0.0), math.pi / 2),
            ((1.0, 0.0, 0.0), -math.pi / 2),
            ((0.0, 1.0, 0.0), math.pi / 2),
            ((0.0, 1.0, 0.0), -math.pi / 2),
            ((1.0, 0.0, 0.0), math.pi),
        ]:
            rotations.append(rot_z(2 * math.pi * k / 24) @ rot_axis(np.array(axis), angle))
    for _ in range(200):
        q = rng.normal(size=4)
        rotations.append(quat_to_matrix(tuple(q / np.linalg.norm(q))))
    scored = []
    for r in rotations:
        giver_dir = r @ a_giver
        receiver_dir = r @ a_receiver
        score = float(giver_dir @ preferred - receiver_dir @ preferred)
        # hands pointing up (from below) are awkward for arms mounted above the table
        score -= 0.5 * max(0.0, float(giver_dir[2])) + 0.5 * max(0.0, float(receiver_dir[2]))
        scored.append((score, r))
    scored.sort(key=lambda item: -item[0])
    best = [r for _, r in scored[: settings.handoff_orientations]]
    poses = []
    for h in settings.handoff_heights:
        height = min(z_low + h, z_high)
        for r in best:
            poses.append(make(r, np.array([cx, cy, height])))
    return poses


def jitter(T: Matrix, rng: np.random.Generator, position: float, angle: float) -> Matrix:
    """A small random perturbation of a pose (local search around a candidate)."""
    axis = rng.normal(size=3)
    r = rot_axis(axis, float(rng.normal(scale=angle))) @ T[:3, :3]
    return make(r, T[:3, 3] + rng.normal(scale=position, size=3))


__all__ = [
    "CandidateSettings",
    "handoff_poses",
    "jitter",
    "on_surface",
    "polygon_centroid",
    "surface_poses",
]
