"""The one wire codec: size limit before copying, strict decoding, error replies."""

from __future__ import annotations

import pytest

from baton.schemas import codec
from baton.schemas.errors import NoPlan
from baton.schemas.graph import GraphQuery
from baton.schemas.wire import PlanRequest


class TransportBuffer:
    """A payload still in the transport (as a Zenoh ZBytes): copying it is observable."""

    def __init__(self, data: bytes) -> None:
        self.data = data
        self.copied = 0

    def __len__(self) -> int:
        return len(self.data)

    def to_bytes(self) -> bytes:
        self.copied += 1
        return self.data


def test_oversize_payload_is_refused_before_it_is_copied():
    big = TransportBuffer(b'{"object": "' + b"x" * 5000 + b'"}')
    with pytest.raises(codec.RejectedRequest, match="exceeds the limit of 4096 bytes") as caught:
        codec.decode(big, GraphQuery, max_bytes=4096)
    assert big.copied == 0
    assert caught.value.code == "invalid_request"


def test_payload_at_the_limit_is_decoded():
    body = b'{"object": "cylinder"}'
    buffer = TransportBuffer(body)
    assert codec.decode(buffer, GraphQuery, max_bytes=len(body)).object == "cylinder"
    assert buffer.copied == 1
    with pytest.raises(codec.RejectedRequest, match="exceeds"):
        codec.decode(body, GraphQuery, max_bytes=len(body) - 1)


@pytest.mark.parametrize(
    ("payload", "problem"),
    [
        (None, "empty payload"),
        (b"", "empty payload"),
        (b"{", "malformed JSON"),
        (b'{"object": 3}', "object: Input should be a valid string"),
        (b'{"object": "c", "colour": 1}', "unknown field 'colour' (known: object)"),
    ],
)
def test_invalid_payloads_are_rejected_with_a_reason(payload, problem):
    with pytest.raises(
        codec.RejectedRequest, match=problem.replace("(", r"\(").replace(")", r"\)")
    ):
        codec.decode(payload, GraphQuery, max_bytes=1024)


@pytest.mark.parametrize(
    ("body", "problem"),
    [
        (  # a nested unknown field lists the fields known there (trial: only top level did)
            '{"object": "c", "target": {"state": {"end_effector": "e", "grasp": "g", '
            '"workspace": "w", "x": 1}}}',
            "unknown field 'target.state.x' (known: end_effector, grasp, workspace)",
        ),
        (
            '{"object": "c", "target": {"pose": {"position": [0, 0, 0]}}, "costs": {"mov": 1}}',
            "unknown field 'costs.mov' (known: move, transition, quality_weight)",
        ),
        (  # a rule of the whole request reads as itself, not as 'payload: Value error, ...'
            '{"object": "c", "target": {"pose": {"position": [0, 0, 0]}}, '
            '"obstacles": {"c": {"position": [0, 0, 0]}}}',
            "invalid PlanRequest: obstacles name the planned object 'c'",
        ),
    ],
)
def test_nested_problems_are_named_where_they_are(body, problem):
    with pytest.raises(codec.RejectedRequest) as caught:
        codec.decode(body.encode(), PlanRequest, max_bytes=4096)
    assert problem in caught.value.message


def test_a_rejected_request_keeps_its_readable_request_id():
    payload = b'{"request_id": "r-7", "object": "cylinder", "level": "fast"}'
    with pytest.raises(codec.RejectedRequest) as caught:
        codec.decode(payload, PlanRequest, max_bytes=1024)
    reply = codec.reply_for_exception(caught.value, request_id="ignored")
    assert reply.request_id == "r-7"
    assert reply.error is not None and reply.error.code == "invalid_request"


def test_a_request_with_a_number_of_5000_digits_keeps_its_request_id():
    """JSON, though past the digits Python converts (4,300): the id was read as null beside
    it (outside trial)."""
    payload = b'{"request_id": "bigint", "object": "cylinder", "seed": ' + b"9" * 5000 + b"}"
    with pytest.raises(codec.RejectedRequest) as caught:
        codec.decode(payload, PlanRequest, max_bytes=8192)
    assert caught.value.request_id == "bigint"
    reply = codec.reply_for_exception(caught.value, request_id=caught.value.request_id)
    assert reply.request_id == "bigint"
    assert reply.error is not None and reply.error.code == "invalid_request"


def test_a_lone_surrogate_request_id_is_invalid_request_and_not_echoed():
    """``"\\ud800"`` is refused by the JSON parser of the models but read by Python's: it
    was echoed, and the reply, which UTF-8 cannot hold, failed as 'internal' (trial)."""
    payload = b'{"request_id": "\\ud800", "object": "cylinder"}'
    with pytest.raises(codec.RejectedRequest) as caught:
        codec.decode(payload, PlanRequest, max_bytes=1024)
    assert caught.value.request_id is None
    reply = codec.reply_for_exception(caught.value, request_id=caught.value.request_id)
    assert reply.error is not None and reply.error.code == "invalid_request"
    assert "malformed JSON" in reply.error.message
    assert codec.encode(reply)  # it can be sent


@pytest.mark.parametrize(
    "payload",
    [
        b'\xef\xbb\xbf{"request_id": "bom", "object": "cylinder"}',  # UTF-8 byte order mark
        '{"request_id": "utf16", "object": "cylinder"}'.encode("utf-16"),
    ],
)
def test_a_payload_that_is_not_utf8_json_does_not_echo_its_id(payload: bytes) -> None:
    """Python's JSON reader of bytes skips a byte order mark and reads UTF-16: a payload
    the models refuse as malformed had its id echoed, where the contract says null
    (operations trial)."""
    with pytest.raises(codec.RejectedRequest) as caught:
        codec.decode(payload, PlanRequest, max_bytes=1024)
    assert caught.value.request_id is None
    assert "malformed JSON" in caught.value.message


def test_error_replies_carry_the_code_and_hide_unexpected_text():
    assert codec.reply_for_exception(NoPlan("no path"), request_id="a").error.code == "no_plan"
    internal = codec.reply_for_exception(KeyError("/etc/secret"), request_id="a")
    assert internal.error is not None and internal.error.code == "internal"
    assert "secret" not in internal.error.message
    assert codec.error_info_bytes("timeout", "late").startswith(b'{"code":"timeout"')
