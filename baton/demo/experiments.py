"""The paper's two experiments (Sec. VI-B) on ``databases/vito_cylinder.yaml``.

Table top at z = 0.70 (baton/scenes/vito). Experiment 1: the cylinder stands upright in the
right workspace, the target is upright in the left one. Experiment 2: it lies on its side
on the right, the target lies on the left.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from baton.databases import shipped_database
from baton.schemas.common import Pose
from baton.schemas.database import WorkspaceRecord

DEFAULT_DATABASE_NAME = "vito_cylinder"
"""The shipped database of the paper's experiments (``baton/databases/vito_cylinder.yaml``)."""


def default_database() -> Path:
    """The path of the experiments' database inside the installed package."""
    return shipped_database(DEFAULT_DATABASE_NAME)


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
) -> Experiment:
    """A random start/target pair on the table: both upright or both lying, in two different
    workspaces (within one workspace start and target are the same semantic state, and the
    method, like the paper's, has nothing to plan)."""
    if len(workspaces) < 2:
        raise ValueError("random pairs need at least two workspaces with polygons")
    lying = bool(rng.integers(2))
    a, b = rng.choice(len(workspaces), size=2, replace=False)
    start = sample_table_pose(rng, workspaces[int(a)], lying=lying)
    target = sample_table_pose(rng, workspaces[int(b)], lying=lying)
    kind = "lying" if lying else "upright"
    return Experiment(
        name=f"trial-{index}",
        description=f"random {kind} pair, {workspaces[int(a)].id} -> {workspaces[int(b)].id}",
        object="cylinder",
        start_pose=start,
        target_pose=target,
    )
