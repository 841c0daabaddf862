"""How far an object at a pose is from the other objects (the obstacles) at theirs: exact
shapes, FCL signed distance, no robot. A cartesian target inside another object, or closer
to it than the collision margin, can only fail, after every round of the search, as a
collision of something (robot trial); the stage refuses it at once (``OVERLAP_M``: sunk
deeper than this is inside it)."""

from __future__ import annotations

from collections.abc import Mapping
from math import inf

import fcl

from baton.service.geometric.collision import CollisionWorld, _fcl_object, _place, pair_distance
from baton.transforms import Transform

OVERLAP_M = 0.002
"""Shapes sunk into each other deeper than this (m) overlap; less is resting contact."""


def _placed(
    world: CollisionWorld, object_id: str, T_world_object: Transform
) -> list[fcl.CollisionObject]:
    """The object's exact collision shapes at ``T_world_object``, as the world's queries
    place them."""
    model, T = world.model, T_world_object.homogeneous()
    out = []
    for shape in world.object_shapes(object_id):
        T_body_geom = Transform(
            tuple(model.geom_pos[shape.geom_id]),  # type: ignore[arg-type]
            tuple(model.geom_quat[shape.geom_id]),  # type: ignore[arg-type]
        ).homogeneous()
        obj = _fcl_object(shape, 0.0)
        _place(
            obj, shape, T[:3, :3] @ T_body_geom[:3, :3], T[:3, :3] @ T_body_geom[:3, 3] + T[:3, 3]
        )
        out.append(obj)
    return out


def clearances(
    world: CollisionWorld,
    object_id: str,
    T_world_object: Transform,
    obstacles: Mapping[str, Transform],
) -> list[tuple[str, float]]:
    """(obstacle id, signed distance in m: negative, sunk in) from ``object_id`` at
    ``T_world_object`` to each obstacle, nearest first."""
    mine = _placed(world, object_id, T_world_object)
    found = []
    for other, T in sorted(obstacles.items()):
        theirs = _placed(world, other, T)
        found.append((other, min((pair_distance(a, b) for a in mine for b in theirs), default=inf)))
    return sorted(found, key=lambda f: f[1])
