"""What ``baton plan --execute --wait`` says about events it did not receive."""

from __future__ import annotations

from baton.cli.commands.plan import _missed_steps
from baton.schemas.execution import ExecutionEvent


def _step(kind: str, index: int, attempt: int = 0) -> ExecutionEvent:
    return ExecutionEvent(kind=kind, plan_id="p", step_index=index, attempt=attempt)  # type: ignore[arg-type]


def test_steps_never_heard_of_below_the_last_one_are_named() -> None:
    """A router restart cut the subscriber off: steps 4-6 left no event here."""
    events = [_step("step_started", i) for i in range(4)] + [_step("step_done", 7)]
    warning = _missed_steps([*events, ExecutionEvent(kind="plan_done", plan_id="p")])
    assert warning is not None and "step(s) 4, 5, 6 were received" in warning


def test_steps_started_out_of_order_and_a_new_attempt_are_no_gap() -> None:
    """Steps of different hands may start out of order; a replan's steps start again at 0."""
    assert _missed_steps([_step("step_started", i) for i in (0, 1, 3, 2)]) is None
    first = [_step("step_started", i) for i in range(6)]
    assert _missed_steps([*first, _step("step_started", 0, 1), _step("step_done", 1, 1)]) is None
    assert _missed_steps([ExecutionEvent(kind="plan_rejected", plan_id="p")]) is None
