"""The demo's composition: a planner in this process, the paper's experiments through it."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path
from typing import Any

from clients.cli.render import render_reply
from clients.demo.experiments import DEFAULT_DATABASE, paper_experiments
from schemas.wire import Endpoint, PlanRequest
from service.planner import Planner


def run_demo(args: argparse.Namespace) -> int:
    db_path = Path(args.db) if args.db else DEFAULT_DATABASE
    planner = Planner.from_path(db_path)
    results: list[dict[str, Any]] = []
    for exp in paper_experiments():
        request = PlanRequest(
            request_id=exp.name,
            object=exp.object,
            start=Endpoint(pose=exp.start_pose),
            target=Endpoint(pose=exp.target_pose),
            level="semantic",
        )
        t0 = time.perf_counter()
        reply = planner.plan(request)
        planning_s = time.perf_counter() - t0
        results.append(
            {
                "name": exp.name,
                "description": exp.description,
                "object": exp.object,
                "start_pose": exp.start_pose.model_dump(mode="json"),
                "target_pose": exp.target_pose.model_dump(mode="json"),
                "success": reply.ok,
                "planning_s": planning_s,
                "reply": reply.model_dump(mode="json"),
            }
        )
        if not args.json:
            print(f"== {exp.name}: {exp.description}")
            print(render_reply(reply))
            print()
    if args.json:
        sys.stdout.write(
            json.dumps({"database": planner.database.name, "experiments": results}) + "\n"
        )
    return 0 if all(r["success"] for r in results) else 1
