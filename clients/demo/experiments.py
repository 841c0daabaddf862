"""The paper's two experiments (Sec. VI-B) on ``databases/vito_cylinder.yaml``.

Table top at z = 0.70 (scenes/vito). Experiment 1: the cylinder stands upright in the
right workspace, the target is upright in the left one. Experiment 2: it lies on its side
on the right, the target lies on the left.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from schemas.common import Pose
from schemas.database import WorkspaceRecord

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_DATABASE = REPO_ROOT / "databases" / "vito_cylinder.yaml"

TABLE_TOP_Z = 0.70
UPRIGHT_Z = TABLE_TOP_Z + 0.10
LYING_Z = TABLE_TOP_Z + 0.035
_H = math.sqrt(0.5)
LYING = (_H, 0.0, _H, 0.0)  # axis along world x
UPRIGHT = (1.0, 0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Experiment:
    name: str
    description: str
    object: str
    start_pose: Pose
    target_pose: Pose


def paper_experiments() -> list[Experiment]:
    return [
        Experiment(
            name="experiment-1",
            description="upright cylinder right -> upright left (aerial handoff)",
            object="cylinder",
            start_pose=Pose(position=(0.52, -0.27, UPRIGHT_Z), quaternion_wxyz=UPRIGHT),
            target_pose=Pose(position=(0.52, 0.27, UPRIGHT_Z), quaternion_wxyz=UPRIGHT),
        ),
        Experiment(
            name="experiment-2",
            description="lying cylinder right -> lying left (table as temporary support)",
            object="cylinder",
            start_pose=Pose(position=(0.52, -0.27, LYING_Z), quaternion_wxyz=LYING),
            target_pose=Pose(position=(0.52, 0.27, LYING_Z), quaternion_wxyz=LYING),
        ),
    ]


def _inside(x: float, y: float, polygon: list[tuple[float, float]]) -> bool:
    inside = False
    n = len(polygon)
    for i in range(n):
        (x1, y1), (x2, y2) = polygon[i], polygon[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def _distance_to_edges(x: float, y: float, polygon: list[tuple[float, float]]) -> float:
    best = math.inf
    n = len(polygon)
    for i in range(n):
        (x1, y1), (x2, y2) = polygon[i], polygon[(i + 1) % n]
        dx, dy = x2 - x1, y2 - y1
        t = max(0.0, min(1.0, ((x - x1) * dx + (y - y1) * dy) / (dx * dx + dy * dy or 1.0)))
        best = min(best, math.hypot(x - (x1 + t * dx), y - (y1 + t * dy)))
    return best


def _yawed(q_wxyz: tuple[float, float, float, float], yaw: float) -> tuple[float, ...]:
    """``q_yaw * q``: the resting orientation turned about the table normal."""
    c, s = math.cos(yaw / 2), math.sin(yaw / 2)
    w, x, y, z = q_wxyz
    return (c * w - s * z, c * x - s * y, c * y + s * x, c * z + s * w)


def sample_table_pose(
    rng: np.random.Generator,
    workspace: WorkspaceRecord,
    *,
    lying: bool,
    margin: float = 0.04,
) -> Pose:
    """A resting pose of the cylinder on the table inside ``workspace`` (``margin`` from its
    edges), upright or lying, turned about the table normal by a random angle."""
    polygon = [(float(x), float(y)) for x, y in workspace.polygon or []]
    if len(polygon) < 3:
        raise ValueError(f"workspace {workspace.id!r} has no polygon")
    xs, ys = [p[0] for p in polygon], [p[1] for p in polygon]
    for _ in range(1000):
        x, y = rng.uniform(min(xs), max(xs)), rng.uniform(min(ys), max(ys))
        if _inside(x, y, polygon) and _distance_to_edges(x, y, polygon) >= margin:
            break
    else:
        raise ValueError(f"workspace {workspace.id!r} is too small for a margin of {margin} m")
    yaw = float(rng.uniform(-math.pi, math.pi))
    z, q = (LYING_Z, LYING) if lying else (UPRIGHT_Z, UPRIGHT)
    w, qx, qy, qz = _yawed(q, yaw)
    return Pose(position=(x, y, z), quaternion_wxyz=(w, qx, qy, qz))


def random_pair(
    rng: np.random.Generator,
    workspaces: list[WorkspaceRecord],
    *,
    index: int,
    min_distance: float = 0.10,
) -> Experiment:
    """A random start/target pair on the table: both upright or both lying, each in a random
    workspace, at least ``min_distance`` apart."""
    lying = bool(rng.integers(2))
    for _ in range(100):
        start = sample_table_pose(rng, workspaces[int(rng.integers(len(workspaces)))], lying=lying)
        target = sample_table_pose(rng, workspaces[int(rng.integers(len(workspaces)))], lying=lying)
        if math.dist(start.position, target.position) >= min_distance:
            break
    kind = "lying" if lying else "upright"
    return Experiment(
        name=f"trial-{index}",
        description=f"random {kind} pair",
        object="cylinder",
        start_pose=start,
        target_pose=target,
    )
