"""The collision geometry of an MJCF model, as python-fcl shapes plus vectorised bounds.

Every colliding geom of the model (``contype | conaffinity`` non-zero) becomes a
``GeomShape``: its primitive and sizes, read from ``mj_model.geom_type/geom_size``, so
FCL checks exactly what MuJoCo simulates. A plane (the floor) becomes a large thin box
under it; a mesh becomes the convex hull of its vertices (what MuJoCo collides too). ``mujoco_never_collides`` reproduces MuJoCo's own pair filter (same body,
contype/conaffinity, welded parent-child, explicit ``<exclude>``) so FCL skips the same pairs.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

import fcl
import mujoco
import numpy as np

ShapeKind = Literal["box", "capsule", "cylinder", "sphere", "plane", "mesh"]

_KINDS: dict[int, ShapeKind] = {
    int(mujoco.mjtGeom.mjGEOM_BOX): "box",
    int(mujoco.mjtGeom.mjGEOM_CAPSULE): "capsule",
    int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder",
    int(mujoco.mjtGeom.mjGEOM_SPHERE): "sphere",
    int(mujoco.mjtGeom.mjGEOM_PLANE): "plane",
    int(mujoco.mjtGeom.mjGEOM_MESH): "mesh",
}

PLANE_HALF_EXTENT = 50.0
PLANE_HALF_THICKNESS = 0.5


@dataclass(frozen=True)
class GeomShape:
    """One colliding geom: its MuJoCo ids and primitive sizes (MuJoCo conventions)."""

    geom_id: int
    name: str
    body_id: int
    kind: ShapeKind
    size: tuple[float, float, float]
    """MuJoCo ``geom_size``: box half-sizes; capsule/cylinder (radius, half-length); sphere radius."""
    hull: np.ndarray | None = field(default=None, repr=False, compare=False)
    """A mesh's convex hull vertices in the geom frame (n, 3), else None."""

    def _hull(self, inflation: float) -> np.ndarray:
        """The hull scaled about its centroid so that every face moves out by >= inflation
        (each face plane at distance d from the centroid moves to d * (1 + inflation / d_min))."""
        assert self.hull is not None
        if inflation <= 0.0:
            return self.hull
        from scipy.spatial import ConvexHull

        centre = self.hull.mean(axis=0)
        planes = ConvexHull(self.hull).equations  # unit normal n, offset b: n.x + b <= 0 inside
        d_min = max(float(np.min(-(planes[:, :3] @ centre + planes[:, 3]))), 1e-6)
        return centre + (self.hull - centre) * (1.0 + inflation / d_min)

    def fcl_geometry(self, inflation: float = 0.0) -> fcl.CollisionGeometry:
        """The FCL primitive, every surface pushed out by ``inflation`` metres."""
        s, e = self.size, inflation
        if self.kind == "box":
            return fcl.Box(2 * (s[0] + e), 2 * (s[1] + e), 2 * (s[2] + e))
        if self.kind == "capsule":
            return fcl.Capsule(s[0] + e, 2 * s[1])
        if self.kind == "cylinder":
            return fcl.Cylinder(s[0] + e, 2 * (s[1] + e))
        if self.kind == "sphere":
            return fcl.Sphere(s[0] + e)
        if self.kind == "mesh":
            return _convex(self._hull(e))
        half = PLANE_HALF_EXTENT
        return fcl.Box(2 * half, 2 * half, 2 * (PLANE_HALF_THICKNESS + e))

    def local_offset(self) -> np.ndarray:
        """Centre of the FCL primitive in the geom frame (a plane's box lies under it)."""
        if self.kind == "plane":
            return np.array([0.0, 0.0, -PLANE_HALF_THICKNESS])
        return np.zeros(3)

    def bound_terms(self, inflation: float = 0.0) -> tuple[np.ndarray, float, float, bool]:
        """(box half-sizes, axis half-length, radius, radial-is-disc) of the AABB formula.

        World AABB half extent = |R| @ box + |R_z| * axis + radius * w, with w = 1 for
        capsules and spheres and w = sqrt(1 - R_z**2) for a cylinder's disc.
        """
        s, e = self.size, inflation
        if self.kind == "box":
            return np.array(s) + e, 0.0, 0.0, False
        if self.kind == "capsule":
            return np.zeros(3), s[1], s[0] + e, False
        if self.kind == "cylinder":
            return np.zeros(3), s[1] + e, s[0] + e, True
        if self.kind == "sphere":
            return np.zeros(3), 0.0, s[0] + e, False
        if self.kind == "mesh":  # a box about the geom origin holding the hull
            return np.abs(self._hull(e)).max(axis=0), 0.0, 0.0, False
        half = PLANE_HALF_EXTENT
        return np.array([half, half, PLANE_HALF_THICKNESS + e]), 0.0, 0.0, False


def colliding_geoms(model: mujoco.MjModel) -> list[GeomShape]:
    """Every geom that takes part in collisions, with a supported primitive type."""
    shapes = []
    for g in range(model.ngeom):
        if model.geom_contype[g] == 0 and model.geom_conaffinity[g] == 0:
            continue
        kind = _KINDS.get(int(model.geom_type[g]))
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, g) or f"geom{g}"
        if kind is None:
            raise ValueError(
                f"geom {name!r} has type {mujoco.mjtGeom(model.geom_type[g]).name}; the collision "
                f"model supports {', '.join(sorted(set(_KINDS.values())))}"
            )
        size = model.geom_size[g]
        shapes.append(
            GeomShape(
                g,
                name,
                int(model.geom_bodyid[g]),
                kind,
                (float(size[0]), float(size[1]), float(size[2])),
                hull=_mesh_hull(model, g) if kind == "mesh" else None,
            )
        )
    return shapes


def _mesh_hull(model: mujoco.MjModel, g: int) -> np.ndarray:
    """The vertices of a mesh geom's convex hull, in the geom frame."""
    from scipy.spatial import ConvexHull

    mesh = int(model.geom_dataid[g])
    start, count = int(model.mesh_vertadr[mesh]), int(model.mesh_vertnum[mesh])
    vertices = np.asarray(model.mesh_vert[start : start + count], dtype=np.float64)
    return np.ascontiguousarray(vertices[ConvexHull(vertices).vertices])


def _convex(vertices: np.ndarray) -> fcl.Convex:
    """An FCL convex polytope of points (their hull, faces outward)."""
    from scipy.spatial import ConvexHull

    hull = ConvexHull(vertices)
    points = np.ascontiguousarray(vertices[hull.vertices])
    renumber = {int(v): k for k, v in enumerate(hull.vertices)}
    centre = points.mean(axis=0)
    faces = []
    for tri in hull.simplices:
        a, b, c = (renumber[int(v)] for v in tri)
        normal = np.cross(points[b] - points[a], points[c] - points[a])
        if np.dot(normal, points[a] - centre) < 0:
            b, c = c, b
        faces += [3, a, b, c]
    return fcl.Convex(points, len(hull.simplices), np.array(faces, dtype=np.int32))


def mujoco_never_collides(model: mujoco.MjModel, g1: int, g2: int) -> bool:
    """True when MuJoCo's collision filter excludes the pair (mirrors mj_collision)."""
    b1, b2 = int(model.geom_bodyid[g1]), int(model.geom_bodyid[g2])
    if b1 == b2:
        return True
    ct1, ca1 = int(model.geom_contype[g1]), int(model.geom_conaffinity[g1])
    ct2, ca2 = int(model.geom_contype[g2]), int(model.geom_conaffinity[g2])
    if not (ct1 & ca2 or ct2 & ca1):
        return True
    w1, w2 = int(model.body_weldid[b1]), int(model.body_weldid[b2])
    if w1 == w2:
        return True
    filter_parent = not model.opt.disableflags & int(mujoco.mjtDisableBit.mjDSBL_FILTERPARENT)
    p1 = int(model.body_weldid[model.body_parentid[w1]])
    p2 = int(model.body_weldid[model.body_parentid[w2]])
    if filter_parent and w1 != 0 and w2 != 0 and (w1 == p2 or w2 == p1):
        return True
    lo, hi = min(b1, b2), max(b1, b2)
    signatures = set(int(s) for s in model.exclude_signature)
    return (lo << 16) + hi in signatures or (hi << 16) + lo in signatures


def aabb_extents(
    rotations: np.ndarray, box: np.ndarray, axis: np.ndarray, radius: np.ndarray, disc: np.ndarray
) -> np.ndarray:
    """World AABB half extents of n shapes (rotations (n, 3, 3); terms from bound_terms)."""
    abs_r = np.abs(rotations)
    z = abs_r[:, :, 2]
    radial = np.where(disc[:, None], np.sqrt(np.clip(1.0 - z * z, 0.0, 1.0)), 1.0)
    return np.einsum("nij,nj->ni", abs_r, box) + z * axis[:, None] + radial * radius[:, None]
