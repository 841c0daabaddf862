"""Bytes on the wire to and from schema models, with the contract's error codes.

Requests are decoded in pydantic's strict JSON mode: a wrong JSON type (``"execute": "yes"``,
``"timeout_s": "2"``) is an ``invalid_request``, as are malformed JSON, non-UTF-8 bytes,
unknown fields and payloads over the size limit. The request id of a rejected request is
echoed back whenever the payload was a JSON object carrying a usable ``request_id``.
"""

from __future__ import annotations

import json
from typing import TypeVar

from pydantic import BaseModel, ValidationError

from baton.schemas.errors import BatonError, ErrorCode, InvalidRequest
from baton.schemas.wire import MAX_REQUEST_ID, ErrorInfo, PlanReply

JSON_ENCODING = "application/json"
MAX_ERRORS_SHOWN = 5

M = TypeVar("M", bound=BaseModel)


class RejectedRequest(InvalidRequest):
    """A payload that is not a valid request; ``request_id`` is echoed if one was readable."""

    def __init__(self, message: str, *, request_id: str | None = None) -> None:
        super().__init__(message)
        self.request_id = request_id


def _recover_request_id(payload: bytes) -> str | None:
    try:
        data = json.loads(payload)
    except (ValueError, RecursionError):
        return None
    if isinstance(data, dict):
        rid = data.get("request_id")
        if isinstance(rid, str) and len(rid) <= MAX_REQUEST_ID:
            return rid
    return None


def _describe(exc: ValidationError, model: type[BaseModel]) -> str:
    parts: list[str] = []
    for err in exc.errors()[:MAX_ERRORS_SHOWN]:
        loc = ".".join(str(p) for p in err["loc"]) or "payload"
        if err["type"] == "extra_forbidden":
            if len(err["loc"]) == 1:
                known = ", ".join(model.model_fields)
                parts.append(f"unknown field {loc!r} (known: {known})")
            else:
                parts.append(f"unknown field {loc!r}")
        elif err["type"] == "json_invalid":
            parts.append(f"malformed JSON: {err['msg'].removeprefix('Invalid JSON: ')}")
        else:
            parts.append(f"{loc}: {err['msg']}")
    more = exc.error_count() - MAX_ERRORS_SHOWN
    if more > 0:
        parts.append(f"and {more} more problem(s)")
    return "; ".join(parts)


def decode(payload: bytes | None, model: type[M], *, max_bytes: int) -> M:
    """Validate ``payload`` as ``model`` or raise :class:`RejectedRequest`."""
    what = model.__name__
    if payload is None or len(payload) == 0:
        raise RejectedRequest(f"empty payload; send a {what} as UTF-8 JSON")
    if len(payload) > max_bytes:
        raise RejectedRequest(
            f"payload of {len(payload)} bytes exceeds the limit of {max_bytes} bytes"
        )
    try:
        return model.model_validate_json(payload, strict=True)
    except ValidationError as exc:
        raise RejectedRequest(
            f"invalid {what}: {_describe(exc, model)}",
            request_id=_recover_request_id(payload),
        ) from exc
    except (ValueError, RecursionError) as exc:  # e.g. nesting too deep for the parser
        raise RejectedRequest(
            f"invalid {what}: {exc}", request_id=_recover_request_id(payload)
        ) from exc


def error_reply(
    code: ErrorCode, message: str, *, request_id: str | None = None, planner_id: str | None = None
) -> PlanReply:
    return PlanReply(
        ok=False,
        request_id=request_id,
        error=ErrorInfo(code=code, message=message),
        planner_id=planner_id,
    )


def reply_for_error(
    exc: BatonError, *, request_id: str | None = None, planner_id: str | None = None
) -> PlanReply:
    rid = exc.request_id if isinstance(exc, RejectedRequest) else request_id
    return error_reply(exc.code, exc.message, request_id=rid, planner_id=planner_id)


def encode(model: BaseModel) -> bytes:
    return model.model_dump_json().encode()


def error_info_bytes(code: ErrorCode, message: str) -> bytes:
    """Payload of a Zenoh error reply (``query.reply_err``) for the info and graph services."""
    return encode(ErrorInfo(code=code, message=message))
