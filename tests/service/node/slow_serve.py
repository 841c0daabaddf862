"""A test-only planner service: ``baton serve``'s node and Zenoh threads, with every plan
made slower by a sleep (off the GIL), so that a test can send more requests than it serves.

    python -m tests.service.node.slow_serve DB ENDPOINT PLAN_S QUEUE_LIMIT
"""

from __future__ import annotations

import sys
import time
from pathlib import Path
from typing import Any

from baton.service.planner import Planner


class SlowPlanner(Planner):
    plan_s = 0.0

    def plan(self, request: Any, **kw: Any) -> Any:
        time.sleep(self.plan_s)
        return super().plan(request, **kw)


def main(argv: list[str]) -> int:
    from baton.cli.signals import stop_on_signals
    from baton.service.node import NodeSettings, PlannerNode, serve
    from baton.zenoh_config import loopback_config

    db, connect, plan_s, queue_limit = argv
    SlowPlanner.plan_s = float(plan_s)
    settings = NodeSettings(db=Path(db), queue_limit=int(queue_limit), reload=False)
    stop = stop_on_signals()

    def ready(node: PlannerNode) -> None:
        print(f"planner {node.planner_id} serving database {node.loaded.info.database}", flush=True)

    serve(
        loopback_config(connect=[connect], mode="client"),
        settings,
        stop,
        planner_factory=lambda path, _scene: SlowPlanner.from_path(path),
        on_ready=ready,
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
