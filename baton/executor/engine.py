"""The executor's core: takes plans, runs them in the simulation, watches, recovers, replans.

One plan at a time, on a worker thread; the caller's thread only validates and answers.
The flow of a plan (every transition is an :class:`~baton.schemas.execution.ExecutionEvent`):

1. ``submit``: rejected at once (``plan_rejected`` and a refusing ack) when the executor is
   busy, the plan is malformed for the scene (``invalid``) or its start does not match the
   current robot joints / object pose (``mismatch``, ``baton/executor/validate.py``); the
   robot does not move. Otherwise ``plan_accepted``.
2. Each step: ``step_started``, run (``runner.py``), check (``monitor.py``), then
   ``step_done`` or ``step_failed`` with its reason.
3. On a failure (a monitor check, or a :class:`~baton.schemas.errors.PhysicsError`, after which
   the last good physics state is restored): the arms hold where they are, every hand opens
   so the object comes to rest on the table, the arms retrace the way they came back to the
   plan's start configuration (the reverse of what they executed, which was collision-free),
   the object's pose is observed, and ``replan_requested`` asks the planner for a cartesian
   plan from that observed pose to the original target (the request's ``target_pose``, or
   the plan's last object pose). ``replanned`` and the new plan runs; its message says when
   the planner localised the observed pose to a workspace it lies just outside (a dropped
   object at rest past a border, ``Plan.localized``). After ``max_replans``
   attempts: ``plan_failed`` with reason ``gave_up``; a failed replan request: ``plan_failed``
   with reason ``planner``.
4. ``plan_done`` with the final observed object pose, or ``stopped`` after a stop request
   (the arms hold where they are; no replanning).
"""

from __future__ import annotations

import logging
import math
import threading
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import mujoco
import numpy as np

from baton.executor.clock import Meter, Pacer
from baton.executor.monitor import StepCheck, Tolerances, check_step
from baton.executor.runner import HAND_TIME_S, Later, run_step
from baton.executor.servo import CORRECTING, Correction, Servo, ServoLimits
from baton.executor.sim import Simulation, Snapshot
from baton.executor.trajectory import SampledTrajectory
from baton.executor.validate import JOINT_TOLERANCE_RAD, problems_of, start_mismatch
from baton.scenes.symmetry import Symmetry, pose_error
from baton.schemas.cartesian import CartesianStep, JointTrajectory
from baton.schemas.common import Pose
from baton.schemas.errors import BatonError, PhysicsError
from baton.schemas.execution import (
    EventKind,
    ExecuteRequest,
    ExecutionEvent,
    ExecutorAck,
    FailureInjection,
    FailureKind,
)
from baton.schemas.wire import ArcRef, Endpoint, Plan, PlanReply, PlanRequest

log = logging.getLogger(__name__)

_EVENT_LEVELS = {
    "step_failed": logging.WARNING,
    "plan_rejected": logging.WARNING,
    "plan_failed": logging.ERROR,
    "error": logging.ERROR,
}
"""Log levels of the events that say something went wrong (the rest: INFO): an operator's
grep for WARNING or ERROR found no failed execution (outside trial)."""

EventSink = Callable[[ExecutionEvent], None]
StateSink = Callable[[Snapshot, "str | None", "int | None"], None]
Replanner = Callable[[PlanRequest], PlanReply]
FrameHook = Callable[[Simulation], None]

REST_SPEED = (0.01, 0.1)
"""Linear (m/s) and angular (rad/s) speed under which an object is at rest."""
RETRACE_SAMPLE_S = 0.02


@dataclass(frozen=True)
class ExecutorConfig:
    scene: str
    executor_id: str = "executor"
    max_replans: int = 3
    state_rate_hz: float = 30.0
    """ExecutionState publications per second of simulated time while a plan runs."""
    speed: float | None = None
    """None: as fast as possible; 1.0: real time (``--realtime``)."""
    tolerances: Tolerances = field(default_factory=Tolerances)
    joint_tolerance_rad: float = JOINT_TOLERANCE_RAD
    settle_s: float = 0.25
    max_rest_wait_s: float = 3.0
    servo: ServoLimits | None = field(default_factory=ServoLimits)
    """Shift placements and grasps to the object's measured pose (``servo.py``); None: run
    the plan's trajectories as they are."""


@dataclass
class _Run:
    plan_id: str
    object_id: str
    target: Pose
    started_sim: float
    started_wall: float
    trail: list[tuple[float, np.ndarray]] = field(default_factory=list)
    step_index: int | None = None
    terminal: tuple[EventKind, dict[str, Any]] | None = None
    failures: dict[tuple[str, str], int] = field(default_factory=dict)
    """Failures of each grasp transition (source state, target state) in this run."""
    excluded: list[ArcRef] = field(default_factory=list)
    """Transitions failed ``EXCLUDE_AFTER`` times: replans must not use them."""


EXCLUDE_AFTER = 2
"""A grasp transition (a pick, handoff or place) that failed this many times in one run is
left out of the replans: a grasp that dropped a heavy object twice will drop it again, while
one failure may be a knock the next attempt does not meet."""
STOP_POLL_S = 0.02
"""How often a wait for the replanner looks whether a stop came."""


class _Stopped(Exception):
    pass


class Executor:
    """Runs plans in one :class:`Simulation`; thread-safe public methods."""

    def __init__(
        self,
        sim: Simulation,
        config: ExecutorConfig,
        *,
        events: EventSink,
        state: StateSink | None = None,
        replanner: Replanner | None = None,
        on_frame: FrameHook | None = None,
    ) -> None:
        self.sim = sim
        self.config = config
        self._events = events
        self._state = state
        self._replanner = replanner
        self._on_frame = on_frame
        self._lock = threading.RLock()
        self._busy = False
        self._idle = threading.Event()
        self._idle.set()
        self._stop = threading.Event()
        self._injection: FailureInjection | None = None
        self._thread: threading.Thread | None = None
        self._pacer = Pacer(config.speed)
        self.meter = Meter()
        self._run: _Run | None = None
        self._next_state_at = 0.0
        self._good_state = np.zeros(mujoco.mj_stateSize(sim.model, self._state_spec()))
        self._servo = Servo(sim, config.servo) if config.servo is not None else None

    # ------------------------------------------------------------ public
    @property
    def busy(self) -> bool:
        return self._busy

    def wait_idle(self, timeout: float | None = None) -> bool:
        return self._idle.wait(timeout)

    def submit(self, request: ExecuteRequest) -> ExecutorAck:
        """Validate and start a plan (returns at once with the verdict)."""
        plan_id = request.plan_id or uuid.uuid4().hex[:12]
        with self._lock:
            if self._busy:
                running = self._run.plan_id if self._run else "?"
                return self._reject(plan_id, "busy", f"executor is running plan {running}")
            problems = problems_of(request.plan, self.sim.index, self.config.scene, request.object)
            if problems:
                return self._reject(plan_id, "invalid", "; ".join(problems))
            mismatch = start_mismatch(
                request.plan,
                self.sim.index,
                self.sim.snapshot(),
                request.object,
                joint_tolerance_rad=self.config.joint_tolerance_rad,
                tolerances=self.config.tolerances,
            )
            if mismatch:
                return self._reject(plan_id, "mismatch", mismatch)
            cart = request.plan.cartesian
            assert cart is not None
            target = request.target_pose or cart.object_poses[-1]
            self._busy = True
            self._idle.clear()
            self._stop.clear()
            run = _Run(plan_id, request.object, target, self.sim.time, time.monotonic())
            self._run = run
            self._emit("plan_accepted", message=f"{len(cart.steps)} steps", attempt=0)
            self._thread = threading.Thread(
                target=self._work, args=(run, request.plan), name="baton-executor", daemon=True
            )
            self._thread.start()
            return self._ack(True, plan_id, f"accepted: {len(cart.steps)} steps")

    def stop(self) -> ExecutorAck:
        with self._lock:
            if not self._busy:
                return self._ack(True, None, "idle: nothing to stop")
            self._stop.set()
            plan_id = self._run.plan_id if self._run else None
        return self._ack(True, plan_id, "stopping: the arms hold where they are")

    def inject(self, injection: FailureInjection) -> ExecutorAck:
        with self._lock:
            replaced = self._injection
            self._injection = injection
        kind = injection.step_kind
        if injection.step_index is not None:
            where = f"step {injection.step_index + 1} (step_index {injection.step_index})"
            where += f" if it is a {kind} step" if kind else ""
        else:
            where = f"first {kind or 'any'} step"
        # what it said left out: a push armed before is replaced, and one armed for a step
        # both named by index and kind fires only where both match (outside trial)
        note = "; it replaces the push armed before, not yet fired" if replaced else ""
        return self._ack(True, None, f"push of {injection.force} N armed for the {where}{note}")

    def reset(self, objects: dict[str, Pose]) -> ExecutorAck:
        """Put the world in its initial state (simulation set-up, refused while running)."""
        with self._lock:
            if self._busy:
                return self._ack(False, None, "cannot reset while a plan runs", "busy")
            unknown = sorted(set(objects) - set(self.sim.index.objects))
            if unknown:
                return self._ack(
                    False,
                    None,
                    f"unknown object(s) {', '.join(unknown)}; objects: "
                    f"{', '.join(sorted(self.sim.index.objects))}",
                    "invalid",
                )
            overlaps = self.sim.reset_overlaps(objects)
            if overlaps:  # refused before anything moves: the world stays as it was
                return self._ack(
                    False,
                    None,
                    "the objects would start inside something: "
                    + "; ".join(overlaps)
                    + "; give poses clear of the robot, the surfaces and each other",
                    "invalid",
                )
            self.sim.reset(objects)
            try:
                self.sim.settle_objects_on_surfaces()
            except PhysicsError as exc:
                self.sim.reset()
                return self._ack(False, None, f"placing the objects: {exc.message}", "physics")
            self._next_state_at = self.sim.time  # publish the new state now, before the ack
            self._frame()
            placed = {o: self.sim.object_pose(o) for o in objects}
        where = ", ".join(
            f"{o} ({p.position[0]:.3f}, {p.position[1]:.3f}, {p.position[2]:.3f})"
            for o, p in placed.items()
        )
        return self._ack(
            True, None, f"reset; objects at {where}" if where else "reset to the scene's home"
        )

    def close(self, timeout: float = 10.0) -> None:
        self._stop.set()
        thread = self._thread
        if thread is not None:
            thread.join(timeout)

    # ------------------------------------------------------------ events
    def _ack(
        self, ok: bool, plan_id: str | None, message: str, reason: FailureKind | None = None
    ) -> ExecutorAck:
        return ExecutorAck(
            ok=ok,
            plan_id=plan_id,
            message=message,
            reason=reason,
            executor_id=self.config.executor_id,
        )

    def _reject(self, plan_id: str, reason: FailureKind, message: str) -> ExecutorAck:
        log.info("plan_id=%s rejected (%s): %s", plan_id, reason, message)
        self._emit("plan_rejected", plan_id=plan_id, reason=reason, message=message)
        return self._ack(False, plan_id, message, reason)

    def _emit(
        self,
        kind: EventKind,
        *,
        plan_id: str | None = None,
        step: tuple[int, CartesianStep] | None = None,
        message: str = "",
        reason: FailureKind | None = None,
        attempt: int = 0,
        object_pose: Pose | None = None,
        contacts: tuple[str, ...] = (),
    ) -> None:
        run = self._run
        if plan_id is None and run is not None:
            plan_id = run.plan_id
        if object_pose is None and run is not None:
            object_pose = self.sim.snapshot().objects.get(run.object_id)
        event = ExecutionEvent(
            kind=kind,
            plan_id=plan_id,
            step_index=step[0] if step else None,
            step_kind=step[1].kind if step else None,
            sim_time=self.sim.time,
            wall_time=time.time(),
            message=message,
            object_pose=object_pose,
            attempt=attempt,
            reason=reason,
            executor_id=self.config.executor_id,
            object_contacts=list(contacts),
            end_effectors=list(step[1].end_effectors) if step else [],
        )
        log.log(
            _EVENT_LEVELS.get(kind, logging.INFO),
            "event %s plan_id=%s step=%s %s %s",
            kind,
            plan_id,
            event.step_index,
            reason or "",
            message[:300],
        )
        try:
            self._events(event)
        except Exception:
            log.exception("event sink failed on %s", kind)

    # ------------------------------------------------------------ worker
    def _work(self, run: _Run, plan: Plan) -> None:
        try:
            self._execute(run, plan)
        except Exception as exc:  # never die silently: report, hold, go idle
            log.exception("executor failed on plan %s", run.plan_id)
            # Only a domain error's own message goes on the wire; anything else may carry
            # host data (paths, sizes, memory): the log has it.
            text = exc.message if isinstance(exc, BatonError) else type(exc).__name__
            self._emit("error", message=text, reason="physics")
            self._finish("plan_failed", message=f"internal error: {text}", reason="physics")
            try:
                self.sim.hold_current()
            except Exception:
                log.exception("holding the arms failed")
        finally:
            wall = time.monotonic() - run.started_wall
            self.meter.add(self.sim.time - run.started_sim, wall)
            with self._lock:  # the last event and going idle are one step for submit()
                if run.terminal is not None:
                    kind, kwargs = run.terminal
                    self._emit(kind, **kwargs)
                self._busy = False
                self._run = None
                self._idle.set()

    def _finish(self, kind: EventKind, **kwargs: Any) -> None:
        """Record the plan's last event; it is published as the executor goes idle."""
        run = self._run
        assert run is not None
        if kwargs.get("object_pose") is None:
            kwargs["object_pose"] = self.sim.object_pose(run.object_id)
        run.terminal = (kind, kwargs)

    def _execute(self, run: _Run, plan: Plan) -> None:
        self._pacer.restart(self.sim.time)
        self._next_state_at = self.sim.time
        attempt = 0
        while True:
            failure = self._run_plan(run, plan, attempt)
            if failure is None:
                final = self.sim.object_pose(run.object_id)
                symmetry = self.sim.symmetry(run.object_id)
                assert plan.cartesian is not None
                planned = plan.cartesian.object_poses[-1]
                err = pose_error(final, planned, symmetry)
                self._finish(
                    "plan_done",
                    attempt=attempt,
                    object_pose=final,
                    message=(
                        f"object {run.object_id} {err.position_m * 1000:.1f} mm, "
                        f"{np.degrees(err.orientation_rad):.2f} deg from the target"
                        f"{_as_planned(planned, run.target, symmetry)}; "
                        f"{self.sim.time - run.started_sim:.2f} s simulated in "
                        f"{time.monotonic() - run.started_wall:.2f} s"
                    ),
                )
                return
            reason, message = failure
            if reason != "stopped":
                self._count_failure(run, plan)
            if reason == "stopped":
                self.sim.hold_current()
                k, cart = run.step_index, plan.cartesian
                at = (k, cart.steps[k]) if cart is not None and k is not None else None
                # the step it stopped in, as its message says (it was null: outside trial)
                self._finish("stopped", reason="stopped", message=message, attempt=attempt, step=at)
                return
            if attempt >= self.config.max_replans:
                self._recover_quietly(run)
                self._finish(
                    "plan_failed",
                    reason="gave_up",
                    attempt=attempt,
                    message=f"gave up after {attempt} replan(s); last failure ({reason}): {message}",
                )
                return
            if self._replanner is None:
                self._recover_quietly(run)
                self._finish(
                    "plan_failed",
                    reason="planner",
                    attempt=attempt,
                    message=f"no planner to replan with; failure ({reason}): {message}",
                )
                return
            attempt += 1
            try:
                self._recover(run)
            except _Stopped:
                self._finish("stopped", reason="stopped", message="stopped during recovery")
                return
            except PhysicsError as exc:
                self._finish("plan_failed", reason="physics", attempt=attempt, message=exc.message)
                return
            new_plan = self._replan(run, attempt)
            if new_plan is None:
                return
            plan = new_plan

    def _count_failure(self, run: _Run, plan: Plan) -> None:
        """Count the failure against the grasp transition of the step that failed."""
        cart = plan.cartesian
        k = run.step_index
        if cart is None or k is None or not 0 <= k < len(cart.steps):
            return
        index = cart.steps[k].action_index
        if not 0 <= index < len(plan.actions) or plan.actions[index].kind == "move":
            return  # a failure in a move is the motion's, not a grasp's
        action = plan.actions[index]
        arc = (str(action.start), str(action.end))
        run.failures[arc] = run.failures.get(arc, 0) + 1
        if run.failures[arc] == EXCLUDE_AFTER:
            run.excluded.append(ArcRef(source=action.start, target=action.end))

    def _replan(self, run: _Run, attempt: int) -> Plan | None:
        assert self._replanner is not None
        observed = self.sim.object_pose(run.object_id)
        joints = dict(
            zip(self.sim.index.arm_joint_names, self.sim.arm_positions().tolist(), strict=True)
        )
        request = PlanRequest(
            request_id=f"{run.plan_id}-replan-{attempt}",
            object=run.object_id,
            start=Endpoint(pose=observed),
            start_joints=joints,
            target=Endpoint(pose=run.target),
            level="cartesian",
            seed=attempt,
            exclude_arcs=list(run.excluded),
        )
        avoided = "".join(
            f"; not using {a.source} -> {a.target}, which failed {EXCLUDE_AFTER} times"
            for a in run.excluded
        )
        self._emit(
            "replan_requested",
            attempt=attempt,
            object_pose=observed,
            message=f"replanning from the observed pose of {run.object_id}{avoided}",
        )
        try:
            reply = self._await_replan(request)
        except _Stopped:
            self.sim.hold_current()
            self._finish(
                "stopped",
                reason="stopped",
                attempt=attempt,
                message="stopped while waiting for the replan (its plan, if one comes, is not run)",
            )
            return None
        except BatonError as exc:
            self._finish("plan_failed", reason="planner", attempt=attempt, message=exc.message)
            return None
        if not reply.ok or reply.plan is None:
            err = reply.error
            text = f"{err.code}: {err.message}" if err else "no plan"
            self._finish(
                "plan_failed", reason="planner", attempt=attempt, message=f"replan failed: {text}"
            )
            return None
        problems = problems_of(reply.plan, self.sim.index, self.config.scene, run.object_id)
        if not problems:
            mismatch = start_mismatch(
                reply.plan,
                self.sim.index,
                self.sim.snapshot(),
                run.object_id,
                joint_tolerance_rad=self.config.joint_tolerance_rad,
                tolerances=self.config.tolerances,
            )
            problems = [mismatch] if mismatch else []
        if problems:
            self._finish(
                "plan_failed",
                reason="invalid",
                attempt=attempt,
                message="the new plan cannot run: " + "; ".join(problems),
            )
            return None
        cart = reply.plan.cartesian
        assert cart is not None
        self._emit(
            "replanned",
            attempt=attempt,
            message=f"{len(cart.steps)} steps ({_actions(reply.plan)})"
            + _localized_note(reply.plan),
        )
        return reply.plan

    def _await_replan(self, request: PlanRequest) -> PlanReply:
        """The replanner's reply, asked on a thread of its own so that a stop ends the wait
        at once (raises :class:`_Stopped`; the reply, when it comes, is dropped). A stop was
        acknowledged and then ignored until the planner answered, up to the replan timeout,
        and the robot then ran the new plan's first step (outside trial)."""
        replanner = self._replanner
        assert replanner is not None
        box: dict[str, Any] = {}
        done = threading.Event()

        def ask() -> None:
            try:
                box["reply"] = replanner(request)
            except BaseException as exc:  # handed to the waiting thread, raised there
                box["error"] = exc
            finally:
                done.set()

        threading.Thread(target=ask, name="baton-executor-replan", daemon=True).start()
        while not done.wait(STOP_POLL_S):
            if self._stop.is_set():
                raise _Stopped
        if self._stop.is_set():
            raise _Stopped
        if "error" in box:
            raise box["error"]
        reply: PlanReply = box["reply"]
        return reply

    def _run_plan(self, run: _Run, plan: Plan, attempt: int) -> tuple[FailureKind, str] | None:
        cart = plan.cartesian
        assert cart is not None
        run.trail = [(self.sim.time, self.sim.arm_targets())]
        if self._servo is not None:
            self._servo.clear()  # the plan starts from the joints as they are
        for k, step in enumerate(cart.steps):
            run.step_index = k
            self._save_good_state()
            correction, later = self._correction(step, run.object_id)
            self._emit(
                "step_started",
                step=(k, step),
                attempt=attempt,
                message=correction.note if correction is not None else "",
            )
            injection = self._take_injection(k, step)
            try:
                completed = run_step(
                    self.sim,
                    step,
                    run.object_id,
                    between=self._between,
                    injection=injection,
                    settle_s=self.config.settle_s,
                    correction=correction,
                    later=later,
                )
            except PhysicsError as exc:
                self._restore_good_state()
                self._emit(
                    "error", step=(k, step), reason="physics", message=exc.message, attempt=attempt
                )
                self._emit(
                    "step_failed",
                    step=(k, step),
                    reason="physics",
                    message=exc.message,
                    attempt=attempt,
                )
                return "physics", exc.message
            if not completed:
                return "stopped", f"stopped during step {k + 1} ({step.kind})"
            expected = self._servo.expected_object_pose(step) if self._servo else None
            check: StepCheck = check_step(
                self.sim, step, run.object_id, self.config.tolerances, expected
            )
            if not check.ok:
                assert check.reason is not None
                self._emit(
                    "step_failed",
                    step=(k, step),
                    reason=check.reason,
                    message=check.message,
                    attempt=attempt,
                    object_pose=check.observed,
                    contacts=check.contacts,
                )
                return check.reason, check.message
            self._emit(
                "step_done",
                step=(k, step),
                attempt=attempt,
                message=later.made.note if later is not None and later.made is not None else "",
                object_pose=check.observed,
                contacts=check.contacts,
            )
        run.step_index = None
        return None

    def _correction(
        self, step: CartesianStep, object_id: str
    ) -> tuple[Correction | None, Later | None]:
        """The servo's offsets of ``step``; of a merged step whose lower or approach starts
        after other motions of its hands (its carry), those of the motions before it, and
        the correction measured when it starts (``Later``): measured at the step's start,
        the object's place in the hand would be the one before the carry."""
        servo = self._servo
        if servo is None or step.trajectory is None:
            return None, None
        traj = SampledTrajectory.from_wire(step.trajectory)
        at = step.kind_start_s
        if step.kind not in CORRECTING or not 0.0 < at < traj.duration:
            return servo.correct(step, traj, object_id), None
        before = "carry" if step.kind == "lower" else "move"  # the transfer before it
        lead = servo.correct(step.model_copy(update={"kind": before}), traj, object_id)
        return lead, Later(at, lambda: servo.correct(step, traj, object_id))

    def _take_injection(self, k: int, step: CartesianStep) -> FailureInjection | None:
        with self._lock:
            inj = self._injection
            if inj is None:
                return None
            if inj.step_index is not None and inj.step_index != k:
                return None
            if inj.step_kind is not None and inj.step_kind != step.kind:
                return None
            self._injection = None
        log.info("injecting a push of %s N during step %d (%s)", inj.force, k, step.kind)
        return inj

    # ------------------------------------------------------------ between chunks
    def _between(self) -> bool:
        sim = self.sim
        self._save_good_state()  # the chunk just passed Simulation.check
        run = self._run
        if run is not None and (not run.trail or sim.time - run.trail[-1][0] >= RETRACE_SAMPLE_S):
            run.trail.append((sim.time, sim.arm_targets()))
        self._frame()
        self._pacer.wait(sim.time)
        return not self._stop.is_set()

    def _frame(self) -> None:
        sim = self.sim
        if self._state is not None and sim.time >= self._next_state_at - 1e-9:
            self._next_state_at = sim.time + 1.0 / self.config.state_rate_hz
            run = self._run
            try:
                self._state(
                    sim.snapshot(), run.plan_id if run else None, run.step_index if run else None
                )
            except Exception:
                log.exception("state sink failed")
        if self._on_frame is not None:
            self._on_frame(sim)

    def _state_spec(self) -> int:
        return int(mujoco.mjtState.mjSTATE_INTEGRATION)

    def _save_good_state(self) -> None:
        mujoco.mj_getState(self.sim.model, self.sim.data, self._good_state, self._state_spec())

    def _restore_good_state(self) -> None:
        """The positions after the last chunk that passed ``Simulation.check``, at rest,
        arms held there, without a push. Its speeds were on their way to the blow-up (an
        object spun up by a push ran away again from them), and MuJoCo's integration state
        holds the applied forces: a push that ran the physics away would come back."""
        d = self.sim.data
        mujoco.mj_setState(self.sim.model, d, self._good_state, self._state_spec())
        self.sim.clear_pushes()
        d.qvel[:] = 0.0
        d.qacc_warmstart[:] = 0.0
        mujoco.mj_forward(self.sim.model, d)
        self.sim.hold_current()

    # ------------------------------------------------------------ recovery
    def _recover_quietly(self, run: _Run) -> None:
        try:
            self._recover(run)
        except (_Stopped, PhysicsError) as exc:
            log.warning("recovery after the final failure did not finish: %s", exc)
            self.sim.hold_current()

    def _recover(self, run: _Run) -> None:
        """Hold, open every hand, let the object come to rest, retrace to the plan's start."""
        sim = self.sim
        sim.hold_current()
        self._advance(0.2)
        hands = list(sim.index.hands)
        starts = {h: sim.hand_closure(h) for h in hands}

        def open_hands(t: float) -> None:
            a = min(1.0, t / HAND_TIME_S)
            for h in hands:
                sim.set_hand(h, starts[h] * (1.0 - a))

        self._advance(HAND_TIME_S, open_hands)
        self._wait_for_rest(run.object_id)
        trail = run.trail
        if len(trail) > 1:
            names = sim.index.arm_joint_names
            rows = [trail[-1][1]] + [q for _, q in reversed(trail)]
            path = _compress(np.array(rows))
            if len(path) > 1:
                times = np.arange(len(path)) * RETRACE_SAMPLE_S
                traj = SampledTrajectory.from_wire(
                    JointTrajectory(
                        joint_names=list(names), times=times.tolist(), positions=path.tolist()
                    )
                )
                actuators = sim.index.joint_actuators(names)

                def follow(t: float) -> None:
                    sim.set_arm_targets(actuators, traj.at(t))

                self._advance(traj.duration + 0.3, follow)
        self._wait_for_rest(run.object_id)
        run.trail = [(sim.time, sim.arm_targets())]

    def _wait_for_rest(self, object_id: str) -> None:
        waited = 0.0
        while waited < self.config.max_rest_wait_s:
            self._advance(0.1)
            waited += 0.1
            lin, ang = self.sim.object_speed(object_id)
            if lin < REST_SPEED[0] and ang < REST_SPEED[1]:
                return
        log.warning("object %s still moving after %.1f s", object_id, waited)

    def _advance(self, duration: float, control: Callable[[float], None] | None = None) -> None:
        if not self.sim.run(duration, control, between=self._between):
            raise _Stopped()


def _compress(rows: np.ndarray, eps: float = 1e-4) -> np.ndarray:
    """Drop samples where no joint moved (holds), keeping the first and last."""
    keep = [0]
    for i in range(1, len(rows)):
        if np.max(np.abs(rows[i] - rows[keep[-1]])) > eps:
            keep.append(i)
    if keep[-1] != len(rows) - 1:
        keep.append(len(rows) - 1)
    return rows[keep]


def _actions(plan: Plan) -> str:
    """The new plan's actions, each by the state it ends in (what a replan chose: the
    grasps, hands and workspaces), e.g. ``pick left_hand:cylinder.left_side_1:left, ...``."""
    return ", ".join(
        f"{a.kind} {'-> ' + a.end.workspace if a.kind == 'move' else a.end}" for a in plan.actions
    )


AS_ASKED_M = 0.001
"""A target planned this close to the pose asked for is the pose asked for."""


def _as_planned(planned: Pose, asked: Pose, symmetry: Symmetry) -> str:
    """What a plan_done says of a target the planner placed off the pose asked for (a pose a
    little inside a surface's top is planned at the object's resting height there), or
    nothing."""
    off = pose_error(planned, asked, symmetry)
    if off.position_m <= AS_ASKED_M and off.orientation_rad <= math.radians(0.5):
        return ""
    return (
        f" as planned ({off.position_m * 1000:.1f} mm, {np.degrees(off.orientation_rad):.2f} deg "
        "from the pose asked for, where the object rests)"
    )


def _localized_note(plan: Plan) -> str:
    """What the replan event says about poses the planner localised to a workspace they lie
    just outside (the observed pose of a dropped object, typically), or nothing."""
    notes = [
        f"; the observed {p.endpoint} pose lies {p.outside_m * 1e3:.1f} mm outside every "
        f"workspace and was localised to the nearest, {p.state.workspace} (tolerance "
        f"{p.tolerance_m * 1e3:.1f} mm), as {p.state}"
        for p in plan.localized
    ]
    return "".join(notes)
