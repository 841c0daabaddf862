"""The other objects of a cell: the obstacles of a plan, and a check that it left them be."""

from __future__ import annotations

from typing import Any


def others_at(sim: Any, obj: str) -> dict[str, Any]:
    """The other objects where the simulation has them: the obstacles of a plan for ``obj``
    (what the planner node sends by default, from the executor's published poses)."""
    return {o: sim.object_pose(o) for o in sim.index.objects if o != obj}


def assert_left_in_place(sim: Any, before: dict[str, Any], tolerance_m: float = 0.01) -> None:
    """The objects of ``before`` are still where they were (none knocked over or pushed)."""
    import numpy as np

    moved = {
        o: float(np.linalg.norm(np.subtract(sim.object_pose(o).position, p.position)))
        for o, p in before.items()
    }
    assert all(d < tolerance_m for d in moved.values()), moved
