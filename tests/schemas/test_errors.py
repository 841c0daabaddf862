"""Each wire code has exactly one error class, and the client's map is built from them."""

from __future__ import annotations

import pytest

from baton.client import error_from_info
from baton.schemas.errors import (
    BatonError,
    GeometricFailure,
    SceneError,
    SceneMismatch,
    error_class,
    wire_codes,
)
from baton.schemas.wire import ErrorInfo


@pytest.mark.parametrize("code", wire_codes())
def test_the_client_maps_every_error_code_to_its_class(code):
    error = error_from_info(ErrorInfo(code=code, message="m"))
    assert isinstance(error, BatonError)
    assert error.code == code
    assert type(error) is error_class(code)
    assert error.message == "m"


def test_no_two_classes_claim_a_code():
    with pytest.raises(TypeError, match="both claim wire code 'no_plan'"):

        class AnotherNoPlan(BatonError, wire_code="no_plan"):
            pass


def test_scene_mismatch_has_its_own_code_and_is_a_scene_error():
    assert SceneMismatch.code == "scene_mismatch" != SceneError.code
    assert issubclass(SceneMismatch, SceneError)
    assert error_class("scene_mismatch") is SceneMismatch
    assert error_class("geometric_failure") is GeometricFailure
    assert error_class("no_such_code") is BatonError
