"""JSON Schemas of every model other programs exchange with Baton, for clients in other
languages. ``baton schemas export`` writes them into ``baton/schemas/json/``; a test fails when
the committed files are stale."""

from __future__ import annotations

import json
from pathlib import Path

from pydantic import BaseModel

from baton.schemas.cartesian import CartesianPlan
from baton.schemas.database import Database
from baton.schemas.execution import (
    ExecuteRequest,
    ExecutionEvent,
    ExecutionState,
    ExecutorAck,
    FailureInjection,
    ResetRequest,
)
from baton.schemas.graph import GraphInfo, GraphQuery
from baton.schemas.viewer import ViewerStatus
from baton.schemas.wire import PlanPublication, PlanReply, PlanRequest, ServiceInfo

EXPORTED: dict[str, type[BaseModel]] = {
    "database": Database,
    "plan_request": PlanRequest,
    "plan_reply": PlanReply,
    "service_info": ServiceInfo,
    "plan_publication": PlanPublication,
    "cartesian_plan": CartesianPlan,
    "graph_query": GraphQuery,
    "graph_info": GraphInfo,
    "execute_request": ExecuteRequest,
    "execution_state": ExecutionState,
    "execution_event": ExecutionEvent,
    "executor_ack": ExecutorAck,
    "reset_request": ResetRequest,
    "failure_injection": FailureInjection,
    "viewer_status": ViewerStatus,
}

DEFAULT_DIR = Path(__file__).resolve().parent / "json"


def rendered() -> dict[str, str]:
    """File name -> JSON text of every exported schema."""
    return {
        f"{name}.schema.json": json.dumps(model.model_json_schema(), indent=2, sort_keys=True)
        + "\n"
        for name, model in EXPORTED.items()
    }


def export(directory: Path = DEFAULT_DIR) -> list[Path]:
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    for name, text in rendered().items():
        path = directory / name
        path.write_text(text, encoding="utf-8")
        written.append(path)
    for stale in directory.glob("*.schema.json"):
        if stale.name not in rendered():
            stale.unlink()
    return written
