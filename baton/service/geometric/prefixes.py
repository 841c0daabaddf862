"""Converted prefixes of one request's semantic plans, reused across backtracking rounds.

When a round fails at an action, the planner filters that arc and searches again (paper
Sec. IV-E); the next plan often begins with the same actions (the same pick, the same
placement on the table). Converting them again would redo the same IK, motions and checks
and, a conversion being deterministic for its seed, come to the same steps. So after each
action that closes a self-contained part of the plan (a pick or a place that is not the
plan's last action: no move waiting for its carry, no handoff a later place may make again)
the converter keeps a :class:`Checkpoint` (the robot's state, the steps so far, the object
poses, the random generators), and a later round whose plan starts with the same states and
actions resumes from the longest one instead of from the start: the same plan as a conversion
from scratch, in less time.

A memo serves ONE request (what it was made from, the start pose, the initial joints, the
seed, the obstacles, is the same for every round of it) and is never shared between threads.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from baton.schemas.common import State
from baton.schemas.wire import Action
from baton.service.geometric.steps import BuilderMark, World
from baton.transforms import Matrix

PrefixKey = tuple[tuple[State, ...], tuple[tuple[Any, ...], ...]]


@dataclass(frozen=True)
class Checkpoint:
    """Everything a conversion needs to carry on after the actions of its prefix."""

    world: World
    builder: BuilderMark
    poses: tuple[Matrix | None, ...]
    """The object pose at each state of the prefix."""
    state_at: int
    """Index of the prefix's last state."""
    learned: dict[tuple[str, ...], Matrix]
    handoff_pose: Matrix | None


def prefix_key(states: Sequence[State], actions: Sequence[Action]) -> PrefixKey:
    """What identifies a prefix: its states and its actions (kinds, ends and via)."""
    return (
        tuple(states),
        tuple((a.kind, a.start, a.end, tuple(a.via)) for a in actions),
    )


@dataclass
class PrefixMemo:
    """The checkpoints of the plans converted so far for one request."""

    checkpoints: dict[PrefixKey, Checkpoint] = field(default_factory=dict)

    def put(
        self, states: Sequence[State], actions: Sequence[Action], checkpoint: Checkpoint
    ) -> None:
        self.checkpoints[prefix_key(states, actions)] = checkpoint

    def longest(
        self, states: Sequence[State], actions: Sequence[Action]
    ) -> tuple[int, Checkpoint] | None:
        """The checkpoint of the longest prefix of (states, actions) that leaves at least one
        action to convert, as (number of actions it covers, checkpoint); None if none."""
        for n in range(len(actions) - 1, 0, -1):
            head = actions[:n]
            end = _end_state_index(head)
            found = self.checkpoints.get(prefix_key(states[: end + 1], head))
            if found is not None:
                return n, found
        return None


def _end_state_index(actions: Sequence[Action]) -> int:
    """Index, in the plan's states, of the state the given first actions end in."""
    return sum(len(a.via) - 1 if a.kind == "move" else 1 for a in actions)
