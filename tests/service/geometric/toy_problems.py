"""Joint-space toy problems with box obstacles (numpy validity functions) for motion tests."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class ToyProblem:
    """Start, goal and joint limits; obstacles are open boxes ``lows[i] < q < highs[i]``."""

    name: str
    start: Vector
    goal: Vector
    lower: Vector
    upper: Vector
    lows: Vector = field(repr=False)
    highs: Vector = field(repr=False)
    shell: tuple[float, float] | None = None
    """Also invalid: ``shell[0] < max_j |q_j - goal_j| < shell[1]`` (a hollow box round the goal)."""

    def is_valid(self, q: Vector) -> bool:
        if self.lows.size and np.any(np.all((q > self.lows) & (q < self.highs), axis=1)):
            return False
        if self.shell is not None:
            distance = float(np.max(np.abs(q - self.goal)))
            return not self.shell[0] < distance < self.shell[1]
        return True


def _box(dof: int, **ranges: tuple[float, float]) -> tuple[Vector, Vector]:
    low = np.full(dof, -np.inf)
    high = np.full(dof, np.inf)
    for name, (lo, hi) in ranges.items():
        j = int(name[1:])
        low[j], high[j] = lo, hi
    return low, high


def _problem(
    name: str,
    dof: int,
    boxes: list[tuple[Vector, Vector]],
    start0: float,
    goal0: float,
    shell: tuple[float, float] | None = None,
) -> ToyProblem:
    start = np.zeros(dof)
    goal = np.zeros(dof)
    start[0], goal[0] = start0, goal0
    lows = np.array([b[0] for b in boxes]).reshape(len(boxes), dof)
    highs = np.array([b[1] for b in boxes]).reshape(len(boxes), dof)
    limit = np.full(dof, np.pi)
    return ToyProblem(name, start, goal, -limit, limit, lows, highs, shell)


def wall(dof: int) -> ToyProblem:
    """A wall across q0 with a gap where q1 > 1.5; start and goal on either side."""
    return _problem(f"wall-{dof}d", dof, [_box(dof, q0=(-0.3, 0.3), q1=(-np.inf, 1.5))], -1.5, 1.5)


def zigzag(dof: int) -> ToyProblem:
    """Two walls across q0, gaps at opposite ends of q1: the path must weave."""
    boxes = [
        _box(dof, q0=(-1.2, -0.9), q1=(-np.inf, 1.5)),
        _box(dof, q0=(0.9, 1.2), q1=(-1.5, np.inf)),
    ]
    return _problem(f"zigzag-{dof}d", dof, boxes, -2.5, 2.5)


def free(dof: int) -> ToyProblem:
    """No obstacle in the way: the straight line is valid."""
    return _problem(f"free-{dof}d", dof, [_box(dof, q0=(2.8, 3.0), q1=(2.8, 3.0))], -1.5, 1.5)


def enclosed_goal(dof: int) -> ToyProblem:
    """The goal sits inside a closed hollow box: no path exists."""
    return _problem(f"enclosed-{dof}d", dof, [], -1.5, 1.5, shell=(0.3, 0.5))
