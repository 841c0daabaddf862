"""What every stage shares: the scene, its grippers, the parameters, the cell pool, the report."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from baton import package_version
from baton.derive.cells import PROBE_IK, CellPool, Progress
from baton.derive.grasps import GraspParams
from baton.derive.gripper import Gripper, gripper_of
from baton.derive.report import Report
from baton.scenes.loader import Scene
from baton.schemas.errors import SceneError
from baton.service.geometric.kinematics import IKSettings

DERIVE_IK = IKSettings(seeds=4, max_iterations=40, near_seeds=0)
"""Fewer seeds and iterations than planning: a survey wants many cheap answers, and explores
(uniform seeds: a motion wants a solution near the arm, a survey any)."""


@dataclass(frozen=True)
class WorkspaceParams:
    cell: float = 0.08
    """Grid cell size on each surface, metres."""
    height: float = 0.60
    """Height band of each workspace above its surface."""
    rotations: int = 4
    """Object rotations about the normal tried per cell."""
    min_cells: int = 3
    """Regions of fewer cells are dropped."""

    def __post_init__(self) -> None:
        if not 0.02 < self.cell <= 1.0:
            raise SceneError(f"--cell must be in (0.02, 1] m, got {self.cell}")
        if self.height <= 0 or self.rotations < 1 or self.min_cells < 1:
            raise SceneError("--height must be positive; --cell-rotations, --min-cells >= 1")


@dataclass(frozen=True)
class ReachParams:
    positions: int = 6
    rotations: int = 2
    threshold: float = 0.5
    """Keep a (hand, grasp, workspace) when at least this share of positions succeeds."""
    margin: float = 0.01
    """Smallest gripper clearance (to a surface or the other gripper) kept, metres."""

    def __post_init__(self) -> None:
        if self.positions < 1 or self.rotations < 1:
            raise SceneError("--positions and --rotations must be at least 1")
        if not 0.0 < self.threshold <= 1.0:
            raise SceneError(f"--threshold must be in (0, 1], got {self.threshold}")


@dataclass(frozen=True)
class HandoffParams:
    samples: int = 3
    rotations: int = 6


@dataclass
class Context:
    scene: Scene
    seed: int
    pool: CellPool
    report: Report
    grasp: GraspParams = field(default_factory=GraspParams)
    workspace: WorkspaceParams = field(default_factory=WorkspaceParams)
    reach: ReachParams = field(default_factory=ReachParams)
    handoff: HandoffParams = field(default_factory=HandoffParams)
    progress: Progress | None = None
    _grippers: dict[str, Gripper] | None = None

    @property
    def grippers(self) -> dict[str, Gripper]:
        if self._grippers is None:
            self._grippers = {
                h: gripper_of(self.scene, h) for h in sorted(self.scene.binding.hands)
            }
        return self._grippers

    def header(self, stage: str, previous: dict[str, Any] | None) -> dict[str, Any]:
        """The ``derived`` header after ``stage``: tool, version, scene, seed, parameters."""
        previous = previous or {}
        stages = [s for s in previous.get("stages", []) if s != stage] + [stage]
        return {
            "tool": "baton db derive",
            "version": package_version(),
            "scene": self.scene.name,
            "seed": self.seed,
            "stages": stages,
            "parameters": self.parameters(),
            "capability": previous.get("capability", []),
        }

    def parameters(self) -> dict[str, float | int | str | bool | list[float] | list[str]]:
        """Every parameter, flat, for the database's ``derived`` header."""
        out: dict[str, float | int | str | bool | list[float] | list[str]] = {}
        for prefix, params in (
            ("grasps", self.grasp),
            ("workspaces", self.workspace),
            ("reachability", self.reach),
            ("handoffs", self.handoff),
        ):
            for key, value in vars(params).items():
                if value is not None:  # an option not given (e.g. no --mirror)
                    out[f"{prefix}.{key}"] = value
        out["ik.probe_seeds"] = PROBE_IK.seeds
        out["ik.seeds"] = DERIVE_IK.seeds
        out["ik.max_iterations"] = DERIVE_IK.max_iterations
        return out
