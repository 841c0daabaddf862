"""How far a joint's motion can carry geometry: bounds read off the kinematic tree.

For a hinge, a point at distance ``r`` from its anchor moves at most ``r * |dq|`` when the
joint turns by ``dq``; the motion checks of a plan space their configurations by that
(``baton/service/geometric/motion.py``). The bounds hold in every configuration: a body's
reach is the largest, over its own geoms and the bodies below it, of the offset of each
plus the reach of what it carries (triangle inequality, so a chain bent back on itself is
over-estimated, never under). Every geom counts, visual ones too: an over-estimate only
spaces the checks more finely.
"""

from __future__ import annotations

from collections.abc import Iterable

import mujoco
import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


def body_reach(model: mujoco.MjModel, skip: Iterable[int] = ()) -> Vector:
    """For each body, a bound of the distance from its origin to any point of its geoms and
    of the bodies below it, the ``skip`` bodies (and what is below them) left out."""
    skipped = frozenset(skip)
    own = np.zeros(model.nbody)
    for g in range(model.ngeom):
        b = int(model.geom_bodyid[g])
        own[b] = max(own[b], float(np.linalg.norm(model.geom_pos[g]) + model.geom_rbound[g]))
    reach = own.copy()
    for b in range(model.nbody - 1, 0, -1):  # children come after their parents in MuJoCo
        parent = int(model.body_parentid[b])
        if b in skipped:
            reach[b] = 0.0
            continue
        reach[parent] = max(reach[parent], body_offset(model, b) + reach[b])
    return reach


def body_offset(model: mujoco.MjModel, body: int) -> float:
    """A bound of the distance between the body's origin and its parent's, in every
    configuration: its offset, plus twice each of its joints' anchor offsets (a hinge whose
    anchor is off the origin swings the origin round it)."""
    first, count = int(model.body_jntadr[body]), int(model.body_jntnum[body])
    swing = sum(float(np.linalg.norm(model.jnt_pos[j])) for j in range(first, first + count))
    return float(np.linalg.norm(model.body_pos[body])) + 2.0 * swing


def joint_reach(model: mujoco.MjModel, joint: int, reach: Vector) -> float:
    """A bound of the distance from the joint's anchor to any point it moves (``reach``:
    :func:`body_reach`)."""
    return float(np.linalg.norm(model.jnt_pos[joint])) + float(reach[model.jnt_bodyid[joint]])


def anchor_to_site(model: mujoco.MjModel, joint: int, site: int) -> float:
    """A bound of the distance from the joint's anchor to the site (the site's body must be
    the joint's body or below it): the offsets along the chain between them."""
    body = int(model.site_bodyid[site])
    top = int(model.jnt_bodyid[joint])
    total = float(np.linalg.norm(model.site_pos[site]))
    while body != top:
        if body == 0:
            raise ValueError(f"site {site} is not below joint {joint}")
        total += body_offset(model, body)
        body = int(model.body_parentid[body])
    return total + float(np.linalg.norm(model.jnt_pos[joint]))


def geoms_reach(model: mujoco.MjModel, geoms: Iterable[int]) -> float:
    """A bound of the distance from their body's origin to any point of the geoms."""
    return max(
        (float(np.linalg.norm(model.geom_pos[g]) + model.geom_rbound[g]) for g in geoms),
        default=0.0,
    )
