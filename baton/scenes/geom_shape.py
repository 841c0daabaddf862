"""A MuJoCo geom as a database shape (``baton.schemas.database``): full lengths, metres.

One reading for the derivation (``baton.derive.shapes``, which writes a database's shapes)
and for the scene's check of a database against its geoms (``Scene.shape_mismatches``).
"""

from __future__ import annotations

import mujoco

from baton.schemas.database import BoxShape, CylinderShape, SphereShape

GeomShape = BoxShape | CylinderShape | SphereShape


def geom_type_name(model: mujoco.MjModel, g: int) -> str:
    """``box``, ``cylinder``, ``capsule``, ``mesh``, ... of geom ``g``."""
    return mujoco.mjtGeom(int(model.geom_type[g])).name.removeprefix("mjGEOM_").lower()


def geom_shape(model: mujoco.MjModel, g: int) -> GeomShape | None:
    """Geom ``g``'s shape in its own frame, or None for a type no database shape has."""
    size = [float(v) for v in model.geom_size[g]]
    kind = geom_type_name(model, g)
    if kind == "cylinder":
        return CylinderShape(type="cylinder", radius=size[0], height=2 * size[1])
    if kind == "box":
        return BoxShape(type="box", size=(2 * size[0], 2 * size[1], 2 * size[2]))
    if kind == "sphere":
        return SphereShape(type="sphere", radius=size[0])
    return None


def shape_sizes(shape: GeomShape) -> list[float]:
    """A shape's sizes, in one order per type (radius and height; the box's three sides)."""
    if isinstance(shape, CylinderShape):
        return [shape.radius, shape.height]
    if isinstance(shape, BoxShape):
        return list(shape.size)
    return [shape.radius]
