"""``baton plan``'s text output prints costs in full: a 2e+09 hid the difference between two
plans whose JSON costs differ by 6."""

from __future__ import annotations

from baton.cli.render import render_reply
from baton.schemas.common import State
from baton.schemas.wire import Action, Plan, PlanReply


def test_large_costs_print_every_digit() -> None:
    a = State(end_effector="h1", grasp="g1", workspace="w1")
    b = State(end_effector="h1", grasp="g1", workspace="w2")
    plan = Plan(
        cost=2000000006.0,
        states=[a, b],
        actions=[Action(kind="move", start=a, end=b, cost=2000000006.0, via=["w1", "w2"])],
    )
    text = render_reply(PlanReply(ok=True, plan=plan))
    assert "plan: cost 2000000006," in text
    assert "2000000006" in text.splitlines()[-1]
    assert "e+09" not in text
