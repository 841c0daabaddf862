"""The paper's two experiments (Sec. VI-B) on ``databases/vito_cylinder.yaml``.

Table top at z = 0.70 (scenes/vito). Experiment 1: the cylinder stands upright in the
right workspace, the target is upright in the left one. Experiment 2: it lies on its side
on the right, the target lies on the left.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from schemas.common import Pose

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
