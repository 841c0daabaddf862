"""Small databases for one IK cell: what the planner's Reachability needs to survey it."""

from __future__ import annotations

from baton.schemas.database import Database, GraspRecord, WorkspaceRecord


def table_cell_db(
    db: Database, hand: str, grasp: GraspRecord, placement: GraspRecord, ws: WorkspaceRecord
) -> str:
    """JSON of a database with the object, ``hand`` and the placement's surface reaching
    ``ws``, and ``grasp`` placing to ``placement``."""
    obj = next(o for o in db.objects if o.id == grasp.object)
    return Database.model_validate(
        {
            "format": "baton-db/1",
            "name": "cell",
            "objects": [obj.model_dump()],
            "end_effectors": [
                {"id": hand, "movable": True, "workspaces": [ws.id]},
                {"id": placement.end_effector, "movable": False, "workspaces": [ws.id]},
            ],
            "workspaces": [ws.model_dump(exclude={"adjacent"})],
            "grasps": [
                {**grasp.model_dump(), "transitions": [{"to": placement.id}]},
                {**placement.model_dump(), "transitions": []},
            ],
        }
    ).model_dump_json()


def handoff_cell_db(
    db: Database, giver: GraspRecord, receiver: GraspRecord, ws: WorkspaceRecord
) -> str:
    obj = next(o for o in db.objects if o.id == giver.object)
    return Database.model_validate(
        {
            "format": "baton-db/1",
            "name": "cell",
            "objects": [obj.model_dump()],
            "end_effectors": [
                {"id": giver.end_effector, "movable": True, "workspaces": [ws.id]},
                {"id": receiver.end_effector, "movable": True, "workspaces": [ws.id]},
            ],
            "workspaces": [ws.model_dump(exclude={"adjacent"})],
            "grasps": [
                {**giver.model_dump(), "transitions": [{"to": receiver.id}]},
                {**receiver.model_dump(), "transitions": []},
            ],
        }
    ).model_dump_json()
