"""Whether two poses of a free object are the same place, up to the localisation tolerances.

Two poses can map to one semantic state (same resting grasp, same workspace) and still be
different places: a request from one to the other must move the object (issue 14), while a
request between poses within the tolerances has nothing to do.
"""

from __future__ import annotations

import math

from baton.scenes.symmetry import Symmetry
from baton.schemas.common import Pose
from baton.service.semantic.localize import Tolerances


def rotation_angle(a: tuple[float, ...], b: tuple[float, ...]) -> float:
    """Radians of the rotation taking unit quaternion ``a`` (w, x, y, z) to ``b``."""
    na = math.sqrt(sum(x * x for x in a))
    nb = math.sqrt(sum(x * x for x in b))
    dot = abs(sum(x * y for x, y in zip(a, b, strict=True))) / (na * nb)
    return 2.0 * math.acos(min(1.0, dot))


def same_place(a: Pose, b: Pose, tol: Tolerances, symmetry: Symmetry | None = None) -> bool:
    """True when ``b`` is within ``tol.height`` metres and ``tol.angle`` radians of ``a``.

    The position tolerance is the localisation's height tolerance, applied to the distance
    in all three axes; the orientation tolerance is its angle tolerance, applied to the
    whole rotation between the two orientations (a rotation about the surface normal keeps
    the state but is a different pose), less the object's ``symmetry``: the smallest
    rotation to a frame that is the same physical pose, as the executor's monitor measures
    it (a cylinder turned about its axis is where it was; it was picked and put back, at a
    turn the monitor never looks at: outside trial).
    """
    distance = math.dist(a.position, b.position)
    if distance > tol.height:
        return False
    if symmetry is None:
        return rotation_angle(a.quaternion_wxyz, b.quaternion_wxyz) <= tol.angle
    return symmetry.orientation_error(b.quaternion_wxyz, a.quaternion_wxyz) <= tol.angle
