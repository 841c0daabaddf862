"""Running experiments through Zenoh, as any client would: reset the simulated world,
ask the planner for a cartesian plan with ``execute: true``, follow the executor's events
until the plan is done or has failed, and measure the result from the simulated object.

``success`` means the executor finished the plan (``plan_done``) AND the object ended
within ``SUCCESS_POSITION_M`` and ``SUCCESS_ORIENTATION_RAD`` (modulo the object's symmetry)
of the target pose. ``planned`` means the planner returned a plan; every other outcome (a
reset failure, a client error, a planner error code) is a failure with its reason in
``outcome`` and ``message``. Only a pair with no semantic path between its states is
``skipped`` (decided before the pair is run, by the caller: see ``baton.demo.summary``).
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass, field
from typing import Any

import zenoh

from baton.client import PlannerClient
from baton.demo.experiment import Experiment
from baton.executions import TERMINAL, ExecutionEvents
from baton.scenes.symmetry import Symmetry, pose_error
from baton.schemas.common import Pose
from baton.schemas.errors import BatonError
from baton.schemas.execution import ExecutionEvent, ExecutorAck, ResetRequest
from baton.schemas.keys import Keys
from baton.schemas.wire import Endpoint, PlanReply, PlanRequest

log = logging.getLogger(__name__)

SUCCESS_POSITION_M = 0.01
SUCCESS_ORIENTATION_RAD = math.radians(5.0)


@dataclass
class ExperimentResult:
    name: str
    description: str
    object: str
    start_pose: Pose
    target_pose: Pose
    success: bool = False
    planned: bool = False
    """The planner returned a plan (execution success is counted over planned pairs)."""
    skipped: bool = False
    """No semantic path exists between the pair's states: not run, not counted."""
    outcome: str = ""
    """The terminal event kind (plan_done, plan_failed, ...) or the planner's error code."""
    message: str = ""
    final_pose: Pose | None = None
    position_error_m: float | None = None
    orientation_error_rad: float | None = None
    planning_s: float = 0.0
    execution_sim_s: float = 0.0
    execution_wall_s: float = 0.0
    replans: int = 0
    reply: PlanReply | None = None
    events: list[ExecutionEvent] = field(default_factory=list)

    @property
    def planned_target_pose(self) -> Pose | None:
        """Where the plan puts the object at the end: the target pose at the height the
        object rests at (a pose a little inside a surface's top is planned there), which the
        run is judged against; None without a cartesian plan."""
        plan = self.reply.plan if self.reply is not None else None
        if plan is None or plan.cartesian is None or not plan.cartesian.object_poses:
            return None
        return plan.cartesian.object_poses[-1]

    @property
    def real_time_factor(self) -> float | None:
        if self.execution_wall_s <= 0:
            return None
        return self.execution_sim_s / self.execution_wall_s

    def to_json(self) -> dict[str, Any]:
        plan = self.reply.plan if self.reply is not None else None
        steps = []
        cart = plan.cartesian if plan is not None else None
        for e in self.events:
            if e.kind in ("step_done", "step_failed") and e.step_index is not None:
                ees = list(e.end_effectors)  # the step of the plan run (a replan's too)
                if (
                    not ees
                    and cart is not None
                    and e.attempt == 0
                    and e.step_index < len(cart.steps)
                ):
                    ees = list(cart.steps[e.step_index].end_effectors)  # an executor not saying
                steps.append(
                    {
                        "index": e.step_index,
                        "kind": e.step_kind,
                        "attempt": e.attempt,
                        "status": "done" if e.kind == "step_done" else "failed",
                        "end_effectors": ees,
                        "reason": e.reason,
                        "message": e.message if e.kind == "step_failed" else "",
                        "sim_time": e.sim_time,
                    }
                )
            elif e.kind == "replanned":
                steps.append(
                    {
                        "index": None,
                        "kind": "replanned",
                        "attempt": e.attempt,
                        "status": "replanned",
                        "end_effectors": [],
                        "reason": None,
                        "message": e.message,
                        "sim_time": e.sim_time,
                    }
                )
        return {
            "name": self.name,
            "description": self.description,
            "object": self.object,
            "start_pose": self.start_pose.model_dump(mode="json"),
            "target_pose": self.target_pose.model_dump(mode="json"),
            "planned_target_pose": (
                self.planned_target_pose.model_dump(mode="json")
                if self.planned_target_pose is not None
                else None
            ),
            "success": self.success,
            "planned": self.planned,
            "skipped": self.skipped,
            "outcome": self.outcome,
            "message": self.message,
            "final_pose": self.final_pose.model_dump(mode="json") if self.final_pose else None,
            "position_error_m": self.position_error_m,
            "orientation_error_rad": self.orientation_error_rad,
            "planning_s": self.planning_s,
            "execution_sim_s": self.execution_sim_s,
            "execution_wall_s": self.execution_wall_s,
            "real_time_factor": self.real_time_factor,
            "replans": self.replans,
            "semantic_plan": (
                [
                    {
                        "kind": a.kind,
                        "start": str(a.start),
                        "end": str(a.end),
                        "via": list(a.via),
                    }
                    for a in plan.actions
                ]
                if plan is not None
                else None
            ),
            "cost": plan.cost if plan is not None else None,
            "steps": steps,
        }


def judge_end(
    result: ExperimentResult, event: ExecutionEvent, target: Pose, symmetry: Symmetry
) -> None:
    """Fill ``result`` from the execution's terminal ``event``: the final pose, its error
    from ``target`` (the target as planned: :attr:`ExperimentResult.planned_target_pose`),
    success (``plan_done`` within the demo's tolerance) and, for a ``plan_done`` outside it,
    a message saying so beside the executor's own."""
    result.outcome, result.message = event.kind, event.message
    if event.object_pose is None:
        return
    result.final_pose = event.object_pose
    err = pose_error(event.object_pose, target, symmetry)
    result.position_error_m = err.position_m
    result.orientation_error_rad = err.orientation_rad
    result.success = event.kind == "plan_done" and err.within(
        SUCCESS_POSITION_M, SUCCESS_ORIENTATION_RAD
    )
    if event.kind == "plan_done" and not result.success:
        result.message = (
            f"the executor finished, but the object ended {err.position_m * 1e3:.1f} mm / "
            f"{math.degrees(err.orientation_rad):.1f} deg from the target, beyond the demo's "
            f"success tolerance ({SUCCESS_POSITION_M * 1e3:.0f} mm / "
            f"{math.degrees(SUCCESS_ORIENTATION_RAD):.0f} deg); the executor said: {event.message}"
        )


class ExperimentClient:
    """Runs experiments on one prefix through a Zenoh session (planner and executor remote)."""

    def __init__(
        self,
        session: zenoh.Session,
        *,
        prefix: str = "baton",
        plan_timeout_s: float = 120.0,
        execution_timeout_s: float = 900.0,
        symmetry: Symmetry | None = None,
        symmetries: dict[str, Symmetry] | None = None,
    ) -> None:
        self.session = session
        self.keys = Keys(prefix)
        self.client = PlannerClient(session, prefix=prefix)
        self.plan_timeout_s = plan_timeout_s
        self.execution_timeout_s = execution_timeout_s
        self.symmetry = symmetry if symmetry is not None else Symmetry("cylinder")
        """The symmetry of an object missing from ``symmetries`` (the final error is taken
        modulo the object's symmetry)."""
        self.symmetries = dict(symmetries or {})
        self._events = ExecutionEvents(session, self.keys)

    def close(self) -> None:
        self._events.close()
        self.client.close()

    def __enter__(self) -> ExperimentClient:
        return self

    def __exit__(self, *_exc: object) -> None:
        self.close()

    def wait_ready(self, timeout: float = 30.0) -> None:
        """Until a planner and an executor are alive on the prefix."""
        self.client.wait_for_planner(timeout)
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            replies = self.session.liveliness().get(self.keys.alive_executors, timeout=1.0)
            if any(r.ok is not None for r in replies):
                return
            time.sleep(0.05)
        raise BatonError(f"no executor alive under {self.keys.alive_executors} after {timeout:g} s")

    def reset(self, objects: dict[str, Pose]) -> ExecutorAck:
        body = ResetRequest(objects=objects).model_dump_json()
        for reply in self.session.get(self.keys.execution_reset, payload=body, timeout=30.0):
            if reply.ok is not None:
                return ExecutorAck.model_validate_json(reply.ok.payload.to_bytes())
        raise BatonError(f"no executor answered on {self.keys.execution_reset}")

    def run(self, spec: Experiment, *, seed: int | None = None) -> ExperimentResult:
        result = ExperimentResult(
            spec.name, spec.description, spec.object, spec.start_pose, spec.target_pose
        )
        try:
            ack = self.reset({spec.object: spec.start_pose})
        except BatonError as exc:
            result.outcome, result.message = "reset_failed", exc.message
            return result
        if not ack.ok:
            result.outcome, result.message = "reset_failed", ack.message
            return result
        self._events.clear()  # events of earlier experiments
        request = PlanRequest(
            request_id=spec.name,
            object=spec.object,
            start=Endpoint(pose=spec.start_pose),
            target=Endpoint(pose=spec.target_pose),
            level="cartesian",
            execute=True,
            seed=seed,
        )
        t0 = time.perf_counter()
        try:
            reply = self.client.plan(request, timeout=self.plan_timeout_s)
        except BatonError as exc:
            result.planning_s = time.perf_counter() - t0
            result.outcome, result.message = exc.code, exc.message
            return result
        result.planning_s = time.perf_counter() - t0
        result.reply = reply
        if not reply.ok:
            assert reply.error is not None
            result.outcome, result.message = reply.error.code, reply.error.message
            return result
        result.planned = True
        self._follow(spec, result)
        return result

    def _follow(self, spec: Experiment, result: ExperimentResult) -> None:
        accepted: ExecutionEvent | None = None
        for event in self._events.follow(spec.name, self.execution_timeout_s):
            result.events.append(event)
            if event.kind == "plan_accepted":
                accepted = event
            elif event.kind == "replanned":
                result.replans += 1
        if not result.events or result.events[-1].kind not in TERMINAL:
            result.outcome = "timeout"
            result.message = self._events.lost or (
                f"no end of execution within {self.execution_timeout_s:g} s"
            )
            return
        event = result.events[-1]
        result.outcome, result.message = event.kind, event.message
        if accepted is not None:
            result.execution_sim_s = event.sim_time - accepted.sim_time
            result.execution_wall_s = event.wall_time - accepted.wall_time
        symmetry = self.symmetries.get(spec.object, self.symmetry)
        judge_end(result, event, result.planned_target_pose or spec.target_pose, symmetry)
