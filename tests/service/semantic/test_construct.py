"""construct() builds the same models as pydantic's model_construct (and validation)."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from baton.schemas.common import State
from baton.schemas.wire import Action, Plan, PlanReply
from baton.service.semantic.construct import construct

S1 = State(end_effector="e1", grasp="g1", workspace="w1")
S2 = State(end_effector="e2", grasp="g4", workspace="w1")
ACTION = {"kind": "pick", "start": S1, "end": S2, "cost": 2.0, "via": ["w1"]}
PLAN = {
    "cost": 2.0,
    "states": [S1, S2],
    "actions": [construct(Action, dict(ACTION))],
    "cartesian": None,
    "filtered_arcs": [],
    "localized": [],
}
REPLY = {
    "ok": True,
    "request_id": "r1",
    "plan": construct(Plan, dict(PLAN)),
    "error": None,
    "timing_ms": {"total": 0.1},
    "planner_id": None,
}


@pytest.mark.parametrize(("cls", "fields"), [(Action, ACTION), (Plan, PLAN), (PlanReply, REPLY)])
def test_construct_equals_model_construct_and_validation(cls, fields):
    assert set(fields) == set(cls.model_fields), "construct() needs every field"
    assert not cls.__private_attributes__ and cls.__pydantic_post_init__ is None
    ours = construct(cls, dict(fields))
    theirs = cls.model_construct(**fields)
    assert ours == theirs
    assert ours.model_fields_set == theirs.model_fields_set
    assert ours.model_dump() == theirs.model_dump()
    assert ours.model_dump_json() == theirs.model_dump_json()
    assert cls.model_validate_json(ours.model_dump_json()) == ours
    with pytest.raises(ValidationError, match="frozen"):
        setattr(ours, next(iter(fields)), None)
