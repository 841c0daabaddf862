"""Grasp quality and transition cost from geometry and reachability (paper: future work).

A grasp's shape quality mixes how well the gripper's opening fits the part it closes on
(1 in the middle of the range, 0 at either end) and how close the closing line passes to
the centre of mass (1 through it, 0 at the object's end). The reachability stage scales
it by the grasp's mean IK success over the workspaces its hand keeps. A transition's extra
cost grows as the clearance between the hands (or hand and surface) shrinks below a
reference and as the two grasps' qualities fall.
"""

from __future__ import annotations

import math

MIN_QUALITY = 0.05
CLEARANCE_REFERENCE = 0.05
"""Clearance (m) from which a transition carries no clearance cost."""


def shape_quality(width_margin: float, com_offset: float) -> float:
    """In [MIN_QUALITY, 1]: ``width_margin`` in [0, 1], ``com_offset`` the closing line's
    distance from the centre of mass as a fraction of the object's half-extent."""
    com = max(0.0, 1.0 - com_offset)
    return _clip(0.5 * width_margin + 0.5 * com)


def reach_quality(shape: float, reach_fraction: float) -> float:
    return _clip(shape * reach_fraction)


def transition_cost(clearance: float, quality_a: float, quality_b: float) -> float:
    """Extra cost (>= 0, at most 1) of a transition, added to the default cost model's 2."""
    tight = 1.0 - min(1.0, max(0.0, clearance) / CLEARANCE_REFERENCE)
    weak = 1.0 - math.sqrt(max(0.0, quality_a) * max(0.0, quality_b))
    return round(0.5 * tight + 0.5 * weak, 3)


def _clip(value: float) -> float:
    return round(min(1.0, max(MIN_QUALITY, value)), 3)
