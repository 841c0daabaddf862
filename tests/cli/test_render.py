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


def test_a_localised_pose_is_said() -> None:
    """A pose just outside every workspace, planned from the nearest, was said only in the
    JSON (outside trial): the text says which endpoint, where and by how much."""
    from baton.schemas.wire import LocalizedPose

    a = State(end_effector="h1", grasp="g1", workspace="w1")
    b = State(end_effector="h1", grasp="g1", workspace="w2")
    plan = Plan(
        cost=1.0,
        states=[a, b],
        actions=[Action(kind="move", start=a, end=b, cost=1.0, via=["w1", "w2"])],
        localized=[LocalizedPose(endpoint="target", state=b, outside_m=0.012, tolerance_m=0.02)],
    )
    text = render_reply(PlanReply(ok=True, plan=plan))
    assert (
        "target pose localised to h1:g1:w2: it lies 12 mm outside workspace 'w2' "
        "(tolerance 20 mm)" in text
    )
