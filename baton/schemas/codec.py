"""The one wire codec: bytes to and from schema models, the content type, the size limit,
and error replies with the contract's codes (``contracts/wire.md``).

Every node (planner, executor, viewer) and the client use it, so they agree on what a
valid payload is and on how a refusal looks. Requests are decoded in pydantic's strict JSON
mode: a wrong JSON type (``"execute": "yes"``, ``"timeout_s": "2"``) is an
``invalid_request``, as are malformed JSON, non-UTF-8 bytes, unknown fields and payloads over
the size limit. The size is checked before the payload is copied out of the transport
buffer. The request id of a rejected request is echoed back whenever the payload was a JSON
object carrying a usable ``request_id``. It needs no Zenoh import: a Zenoh ``ZBytes`` is a
:class:`Payload` as it is.
"""

from __future__ import annotations

import json
import logging
from typing import Protocol, TypeVar

from pydantic import BaseModel, ValidationError

from baton.schemas.errors import BatonError, ErrorCode, InvalidRequest
from baton.schemas.fields import fields_at
from baton.schemas.wire import MAX_REQUEST_ID, ErrorInfo, PlanReply

__all__ = [
    "DEFAULT_MAX_PAYLOAD",
    "JSON_ENCODING",
    "Payload",
    "RejectedRequest",
    "decode",
    "describe",
    "encode",
    "error_info",
    "error_info_bytes",
    "error_reply",
    "reply_for_exception",
]

log = logging.getLogger(__name__)

JSON_ENCODING = "application/json"
"""The content type of every payload Baton sends."""
DEFAULT_MAX_PAYLOAD = 256 * 1024
"""Bytes a request may have unless a node's settings say otherwise."""
MAX_ERRORS_SHOWN = 5
INTERNAL_MESSAGE = "internal error while serving the request (the service logged it)"
"""What a client is told of an unexpected exception: never its text (it may name hosts,
paths or data)."""

M = TypeVar("M", bound=BaseModel)


class Payload(Protocol):
    """Bytes still in the transport's buffer (a Zenoh ``ZBytes``)."""

    def __len__(self) -> int: ...

    def to_bytes(self) -> bytes: ...


class RejectedRequest(InvalidRequest):
    """A payload that is not a valid request; ``request_id`` is echoed if one was readable."""

    def __init__(self, message: str, *, request_id: str | None = None) -> None:
        super().__init__(message)
        self.request_id = request_id


def _recover_request_id(payload: bytes) -> str | None:
    """The id of a payload the model refused, read as the model reads it: strict UTF-8
    JSON (Python's reader of bytes would skip a byte order mark, or read UTF-16)."""
    try:
        # numbers are not read: an integer of 5,000 digits is JSON, past what Python converts
        # (its 4,300 digits), and the id beside it was lost (outside trial)
        data = json.loads(payload.decode("utf-8"), parse_int=_unread, parse_float=_unread)
    except (ValueError, RecursionError):  # UnicodeDecodeError is a ValueError
        return None
    if isinstance(data, dict):
        rid = data.get("request_id")
        if isinstance(rid, str) and len(rid) <= MAX_REQUEST_ID and _utf8(rid):
            return rid
    return None


def _unread(_number: str) -> int:
    return 0


def _utf8(text: str) -> bool:
    """Whether ``text`` can be sent back: Python's JSON reader takes an escaped lone
    surrogate (``"\\ud800"``) that no UTF-8 reply can hold (the reply failed as 'internal')."""
    try:
        text.encode("utf-8")
    except UnicodeEncodeError:
        return False
    return True


def describe(exc: ValidationError, model: type[BaseModel] | None = None) -> str:
    """The first problems of a validation error, one clause each (``loc: message``)."""
    parts: list[str] = []
    for err in exc.errors()[:MAX_ERRORS_SHOWN]:
        loc = ".".join(str(p) for p in err["loc"]) or "payload"
        if err["type"] == "extra_forbidden":
            known = fields_at(model, err["loc"][:-1]) if model is not None else []
            if known:
                parts.append(f"unknown field {loc!r} (known: {', '.join(known)})")
            else:
                parts.append(f"unknown field {loc!r}")
        elif err["type"] == "json_invalid":
            parts.append(f"malformed JSON: {err['msg'].removeprefix('Invalid JSON: ')}")
        else:
            msg = err["msg"].removeprefix("Value error, ")
            parts.append(f"{loc}: {msg}" if err["loc"] else msg)  # a whole-model rule's own
    more = exc.error_count() - MAX_ERRORS_SHOWN
    if more > 0:
        parts.append(f"and {more} more problem(s)")
    return "; ".join(parts)


def decode(payload: bytes | Payload | None, model: type[M], *, max_bytes: int) -> M:
    """Validate ``payload`` as ``model`` or raise :class:`RejectedRequest`.

    The size is checked first, so an oversize payload is never copied nor parsed."""
    what = model.__name__
    if payload is None or len(payload) == 0:
        raise RejectedRequest(f"empty payload; send a {what} as UTF-8 JSON")
    if len(payload) > max_bytes:
        raise RejectedRequest(
            f"payload of {len(payload)} bytes exceeds the limit of {max_bytes} bytes"
        )
    data = payload if isinstance(payload, bytes) else payload.to_bytes()
    try:
        return model.model_validate_json(data, strict=True)
    except ValidationError as exc:
        raise RejectedRequest(
            f"invalid {what}: {describe(exc, model)}", request_id=_recover_request_id(data)
        ) from exc
    except (ValueError, RecursionError) as exc:  # e.g. nesting too deep for the parser
        raise RejectedRequest(
            f"invalid {what}: {exc}", request_id=_recover_request_id(data)
        ) from exc


def encode(model: BaseModel, *, exclude_none: bool = False) -> bytes:
    return model.model_dump_json(exclude_none=exclude_none).encode()


def error_info(exc: BaseException) -> ErrorInfo:
    """The wire error of an exception: a BatonError's code and message; anything else is
    ``internal`` with a fixed message (the caller logs the exception)."""
    if isinstance(exc, BatonError):
        return ErrorInfo(code=exc.code, message=exc.message)
    return ErrorInfo(code="internal", message=INTERNAL_MESSAGE)


def error_info_bytes(code: ErrorCode, message: str) -> bytes:
    """Payload of a Zenoh error reply (``query.reply_err``) of the info and graph services."""
    return encode(ErrorInfo(code=code, message=message))


def error_reply(
    code: ErrorCode,
    message: str,
    *,
    request_id: str | None = None,
    timing_ms: dict[str, float] | None = None,
) -> PlanReply:
    """A PlanReply refusing or failing a request."""
    return PlanReply(
        ok=False,
        request_id=request_id,
        error=ErrorInfo(code=code, message=message),
        timing_ms=timing_ms or {},
    )


def reply_for_exception(
    exc: BaseException,
    *,
    request_id: str | None = None,
    timing_ms: dict[str, float] | None = None,
) -> PlanReply:
    """The PlanReply of a failed request: see :func:`error_info`. A rejected payload's own
    recovered request id wins."""
    if isinstance(exc, RejectedRequest):
        request_id = exc.request_id
    return PlanReply(
        ok=False, request_id=request_id, error=error_info(exc), timing_ms=timing_ms or {}
    )
