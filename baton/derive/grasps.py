"""Stage ``grasps``: each hand's grasps of each object, from the shape and the gripper.

Site frame (the binding's end-effector site): z along the approach, x along the closing
axis, origin between the pads. Every grasp is the site pose in the object frame plus a
pre-grasp ``pregrasp`` metres back along the approach:

- cylinder: ``top`` and ``base`` (closing across the diameter, from either end), and
  ``side_k`` at ``side_heights`` heights over the middle ``side_band`` of the height,
  from ``angles`` directions about the axis (``side_k_aM``);
- box: every pair of opposite faces the opening spans, from each of the four directions
  across the closing axis (``x_from_py`` closes along x approaching from +y), at the faces'
  centres, or with ``box_positions`` N > 1 at N positions along the third axis, the pads
  kept on the faces (``x_from_py_z0`` .. ``_z{N-1}``: room beside one hand for another's,
  so a box can be handed over);
- sphere: ``top``, ``base`` and ``side`` at ``angles`` directions.

``symmetric N`` adds copies rotated by 360/N degrees about the object's z axis. A grasp
the gripper cannot span, or whose palm would hit the object, is dropped with a reason; an
object no hand can grasp at all is an error before anything else runs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from baton.derive.gripper import Gripper
from baton.derive.poses import frame, inverse, rot_z, to_pose, transform
from baton.derive.quality import shape_quality
from baton.derive.report import Report
from baton.derive.shapes import Shape
from baton.schemas.database import (
    BoxShape,
    CylinderShape,
    GraspRecord,
    ObjectRecord,
    SphereShape,
)
from baton.schemas.errors import SceneError

DEPTH_SLACK = 0.01
"""How much of the pads stays off the object (and between palm and object), metres."""


@dataclass(frozen=True)
class GraspParams:
    side_heights: int = 3
    side_band: float = 0.3
    box_positions: int | None = None
    """Grasps of a box face at this many positions along it (None or 1: its centre; None
    leaves it out of the database's header, as before the option was made)."""
    angles: int = 1
    symmetric: int = 1
    pregrasp: float = 0.12
    width_margin: float = 0.005
    mirror: str | None = None
    """``FROM:TO``: TO's grasps are FROM's mirrored (``baton.derive.mirror``)."""

    def __post_init__(self) -> None:
        if min(self.side_heights, self.angles, self.symmetric, self.box_positions or 1) < 1:
            raise SceneError(
                "--side-heights, --box-positions, --angles and --symmetric must be at least 1"
            )
        if not 0.0 <= self.side_band < 1.0:
            raise SceneError(f"--side-band must be in [0, 1), got {self.side_band}")
        if self.pregrasp <= 0.0:
            raise SceneError(f"--pregrasp must be positive, got {self.pregrasp}")


@dataclass(frozen=True)
class _Candidate:
    kind: str
    T_object_site: np.ndarray
    width: float
    com_offset: float


def hand_prefix(hand: str) -> str:
    return hand.removesuffix("_hand") or hand


def derive_grasps(
    obj: ObjectRecord, grippers: dict[str, Gripper], params: GraspParams, report: Report
) -> list[GraspRecord]:
    """Every hand's grasps of ``obj``; raises SceneError when no hand can grasp it."""
    if not isinstance(obj.shape, CylinderShape | BoxShape | SphereShape):
        kind = "no shape" if obj.shape is None else f"a {obj.shape.type} shape"
        raise SceneError(
            f"object {obj.id!r} has {kind}; grasps are derived for box, cylinder, sphere"
        )
    out: list[GraspRecord] = []
    for hand in sorted(grippers):
        gripper = grippers[hand]
        for c in _candidates(obj.shape, gripper, params):
            gid = f"{hand_prefix(hand)}_{c.kind}"
            if not gripper.spans(c.width, params.width_margin):
                report.drop(
                    "grasps",
                    f"{hand}/{gid}",
                    f"width {1000 * c.width:.0f} mm outside the gripper's "
                    f"{1000 * gripper.closed_width:.0f}-{1000 * gripper.open_width:.0f} mm",
                )
                continue
            quality = shape_quality(gripper.width_margin(c.width), c.com_offset)
            T_pre = c.T_object_site @ transform(position=(0.0, 0.0, -params.pregrasp))
            out.append(
                GraspRecord(
                    id=gid,
                    object=obj.id,
                    end_effector=hand,
                    name=gid,
                    quality=quality,
                    approach=[to_pose(T_pre), to_pose(c.T_object_site)],
                    object_in_end_effector=to_pose(inverse(c.T_object_site)),
                    hand=[0.0, 1.0],
                )
            )
            report.keep("grasps", f"{hand}/{gid}", f"quality {quality:.2f}")
    if not out:
        raise SceneError(
            f"object {obj.id!r}: no hand can grasp it (every face is outside the grippers' "
            f"opening: {', '.join(f'{h} {1000 * g.closed_width:.0f}-{1000 * g.open_width:.0f} mm' for h, g in sorted(grippers.items()))})"
        )
    return out


def object_grasp_ids(records: list[GraspRecord], multi: bool) -> list[GraspRecord]:
    """Ids prefixed by the object when a database holds several objects."""
    if not multi:
        return records
    return [r.model_copy(update={"id": f"{r.object}.{r.id}"}) for r in records]


# ------------------------------------------------------------------ candidates
def _candidates(shape: Shape, gripper: Gripper, params: GraspParams) -> list[_Candidate]:
    if isinstance(shape, CylinderShape):
        base = _cylinder(shape, gripper, params)
    elif isinstance(shape, BoxShape):
        base = _box(shape, gripper, params.box_positions or 1)
    elif isinstance(shape, SphereShape):
        base = _sphere(shape, gripper, params)
    else:  # pragma: no cover - shapes.py refuses other shapes
        raise SceneError(f"unsupported shape {shape!r}")
    if params.symmetric == 1:
        return base
    out = list(base)
    for k in range(1, params.symmetric):
        R = transform(rot_z(2 * math.pi * k / params.symmetric))
        out.extend(
            _Candidate(f"{c.kind}_s{k}", R @ c.T_object_site, c.width, c.com_offset) for c in base
        )
    return out


def _end_depth(gripper: Gripper, extent: float) -> float:
    """How far the fingertips go past an end face: the pads minus slack, no deeper than
    the palm allows, and not through the object."""
    reach = min(gripper.pad_length, gripper.palm_gap + gripper.tip_depth) - DEPTH_SLACK
    return max(0.0, min(reach, extent - 2 * DEPTH_SLACK))


def _stand_off(gripper: Gripper, half_depth: float) -> float:
    """Site distance back from the object's centre so the palm clears the object."""
    return max(0.0, half_depth + DEPTH_SLACK - gripper.palm_gap)


def _cylinder(shape: CylinderShape, gripper: Gripper, params: GraspParams) -> list[_Candidate]:
    h2, width = shape.height / 2, 2 * shape.radius
    d = _end_depth(gripper, shape.height)
    site_z = h2 - d + gripper.tip_depth
    com = (h2 - d / 2) / h2
    ex = np.array([1.0, 0.0, 0.0])
    out = [
        _Candidate("top", transform(frame([0, 0, -1], ex), (0, 0, site_z)), width, com),
        _Candidate("base", transform(frame([0, 0, 1], ex), (0, 0, -site_z)), width, com),
    ]
    n = params.side_heights
    heights = [0.0] if n == 1 else list(np.linspace(-1.0, 1.0, n) * params.side_band * h2)
    back = _stand_off(gripper, shape.radius)
    for k, h in enumerate(heights):
        for m in range(params.angles):
            theta = 2 * math.pi * m / params.angles
            approach = np.array([math.cos(theta), math.sin(theta), 0.0])
            closing = np.cross([0.0, 0.0, 1.0], approach)
            position = -back * approach + np.array([0.0, 0.0, float(h)])
            kind = f"side_{k}" if params.angles == 1 else f"side_{k}_a{m}"
            out.append(
                _Candidate(kind, transform(frame(approach, closing), position), width, abs(h) / h2)
            )
    return out


_AXES = "xyz"


def _box(shape: BoxShape, gripper: Gripper, positions: int = 1) -> list[_Candidate]:
    half = np.array(shape.size) / 2
    out = []
    for a in range(3):
        closing = np.eye(3)[a]
        for b in range(3):
            if b == a:
                continue
            c = 3 - a - b  # along the faces, across the pads
            for sign in (1.0, -1.0):
                approach = -sign * np.eye(3)[b]  # from the +b (or -b) face inwards
                d = _end_depth(gripper, 2 * half[b])
                site = sign * (half[b] - d + gripper.tip_depth) * np.eye(3)[b]
                kind = f"{_AXES[a]}_from_{'p' if sign > 0 else 'm'}{_AXES[b]}"
                depth = (half[b] - d / 2) / half[b]
                for k, s in enumerate(_along(half[c], gripper, positions)):
                    name = kind if positions == 1 else f"{kind}_{_AXES[c]}{k}"
                    T = transform(frame(approach, closing), site + s * np.eye(3)[c])
                    com = min(1.0, math.hypot(depth, s / half[c]))
                    out.append(_Candidate(name, T, 2 * half[a], com))
    return out


def _along(half: float, gripper: Gripper, positions: int) -> list[float]:
    """Offsets of ``positions`` grasps along a face of half-length ``half``, the pads kept
    ``DEPTH_SLACK`` inside its ends (all at the centre when the face has no room)."""
    if positions == 1:
        return [0.0]
    reach = max(0.0, half - gripper.pad_half_height - DEPTH_SLACK)
    return [float(v) for v in np.linspace(-reach, reach, positions)]


def _sphere(shape: SphereShape, gripper: Gripper, params: GraspParams) -> list[_Candidate]:
    r, width = shape.radius, 2 * shape.radius
    back = _stand_off(gripper, r)
    ex = np.array([1.0, 0.0, 0.0])
    out = [
        _Candidate("top", transform(frame([0, 0, -1], ex), (0, 0, back)), width, 0.0),
        _Candidate("base", transform(frame([0, 0, 1], ex), (0, 0, -back)), width, 0.0),
    ]
    for m in range(params.angles):
        theta = 2 * math.pi * m / params.angles
        approach = np.array([math.cos(theta), math.sin(theta), 0.0])
        closing = np.cross([0.0, 0.0, 1.0], approach)
        kind = "side" if params.angles == 1 else f"side_a{m}"
        out.append(
            _Candidate(kind, transform(frame(approach, closing), -back * approach), width, 0.0)
        )
    return out
