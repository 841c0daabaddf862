"""Benchmark: simultaneous motions (``geometric.simultaneous``) on the paper's two Vito
experiments, off and on, side by side in one run.

Run: ``python -m tests.benchmarks.bench_schedule [--seeds 1] [--pairs 0] [--check]``
(``--pairs N``: also N random start/target pairs drawn as ``baton demo --trials`` does). For every
experiment and seed, the planner (the real one: mink IK, OMPL, MuJoCo collision checks) plans
it twice, with the scheduler off and on, and the executor (the real MuJoCo executor, in
process, replanning through the same planner) runs each plan from a fresh simulation. Printed
per run: the outcome, the final error, the plan's steps and motion time, the simulated
execution time (``plan_accepted`` -> ``plan_done``, settling included) and the planning time;
then the scheduler's own time (its joint collision checks) over all plans. Floors: >= 90 % of
the runs with simultaneous motions succeed (<= 1 cm / 5 deg, issue 10's floor), no fewer than
without, and simultaneous motions do not lengthen execution (sum over the runs that succeeded
both ways, on <= off). ``--check``: the two experiments, seed 1.
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import dataclass

import numpy as np

from baton.cli.progress import progress
from baton.demo.experiments import Experiment, default_database, paper_experiments, random_pair
from baton.executor.engine import Executor, ExecutorConfig
from baton.executor.scene import load_simulation
from baton.scenes.symmetry import pose_error
from baton.schemas.execution import ExecuteRequest, ExecutionEvent
from baton.schemas.wire import Endpoint, Plan, PlanRequest
from baton.service.database import load_database
from baton.service.factory import build_planner
from baton.service.geometric.schedule import schedule_plan
from baton.service.geometric.settings import GeometricSettings
from baton.service.geometric.stage import GeometricStage
from baton.service.planner import Planner
from tests.benchmarks.floors import Floor, report_floors

SCENE = "vito"
SUCCESS_POSITION_M = 0.01
SUCCESS_ORIENTATION_RAD = math.radians(5.0)


@dataclass(frozen=True)
class Run:
    experiment: str
    seed: int
    simultaneous: bool
    outcome: str
    success: bool
    position_error_m: float
    orientation_error_deg: float
    steps: int
    motion_s: float
    execution_sim_s: float
    planning_s: float
    replans: int


def _random_pairs(n: int) -> list[Experiment]:
    """``n`` random pairs as ``baton demo --trials`` draws them (generator seeded 0)."""
    workspaces = [w for w in load_database(default_database()).db.workspaces if w.polygon]
    rng = np.random.default_rng(0)
    return [random_pair(rng, workspaces, index=k) for k in range(n)]


def _scheduler_time(planner: Planner, plan: Plan, object_id: str) -> float:
    """Wall seconds the scheduler takes on a sequential plan (its planning overhead)."""
    stage = planner.cartesian
    assert isinstance(stage, GeometricStage) and plan.cartesian is not None
    t0 = time.perf_counter()
    schedule_plan(
        plan.cartesian,
        stage.robot,
        holder=plan.states[0].end_effector,
        object_id=object_id,
        resolution=stage.settings.resolution,
    )
    return time.perf_counter() - t0


def _failed(exp: Experiment, seed: int, simultaneous: bool, outcome: str, planning_s: float) -> Run:
    nan = math.nan
    return Run(exp.name, seed, simultaneous, outcome, False, nan, nan, 0, 0.0, 0.0, planning_s, 0)


def _run(
    planner: Planner, exp: Experiment, seed: int, simultaneous: bool
) -> tuple[Run, Plan | None]:
    request = PlanRequest(
        request_id=f"{exp.name}-{seed}-{'on' if simultaneous else 'off'}",
        object=exp.object,
        start=Endpoint(pose=exp.start_pose),
        target=Endpoint(pose=exp.target_pose),
        level="cartesian",
        seed=seed,
    )
    t0 = time.perf_counter()
    reply = planner.plan(request)
    planning_s = time.perf_counter() - t0
    if not reply.ok or reply.plan is None or reply.plan.cartesian is None:
        message = reply.error.message if reply.error else "no plan"
        return _failed(exp, seed, simultaneous, f"plan failed: {message}", planning_s), None
    sim = load_simulation(SCENE)
    events: list[ExecutionEvent] = []
    executor = Executor(
        sim,
        ExecutorConfig(scene=SCENE, max_replans=3),
        events=events.append,
        replanner=planner.plan,
    )
    try:
        assert executor.reset({exp.object: exp.start_pose}).ok
        ack = executor.submit(
            ExecuteRequest(object=exp.object, plan=reply.plan, target_pose=exp.target_pose)
        )
        if not ack.ok:
            failed = _failed(exp, seed, simultaneous, f"rejected: {ack.message}", planning_s)
            return failed, reply.plan
        executor.wait_idle(600.0)
    finally:
        executor.close()
    accepted = next(e for e in events if e.kind == "plan_accepted")
    last = events[-1]
    observed = sim.object_pose(exp.object)
    err = pose_error(observed, exp.target_pose, sim.symmetry(exp.object))
    success = last.kind == "plan_done" and err.within(SUCCESS_POSITION_M, SUCCESS_ORIENTATION_RAD)
    cart = reply.plan.cartesian
    run = Run(
        exp.name,
        seed,
        simultaneous,
        last.kind,
        success,
        err.position_m,
        math.degrees(err.orientation_rad),
        len(cart.steps),
        cart.duration,
        last.sim_time - accepted.sim_time,
        planning_s,
        sum(1 for e in events if e.kind == "replanned"),
    )
    return run, reply.plan


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=1, help="plan seeds 1..N per experiment")
    parser.add_argument(
        "--pairs", type=int, default=0, help="also N random start/target pairs (seed 1 each)"
    )
    parser.add_argument("--check", action="store_true", help="seed 1 only; the same floors")
    args = parser.parse_args(argv)
    seeds = [1] if args.check else list(range(1, args.seeds + 1))
    planners = {
        on: build_planner(default_database(), SCENE, GeometricSettings(simultaneous=on))
        for on in (False, True)
    }
    runs: list[Run] = []
    experiments = paper_experiments() + _random_pairs(0 if args.check else args.pairs)
    scheduler_s: list[float] = []
    with progress("bench_schedule runs", 2 * len(seeds) * len(experiments)) as bar:
        for exp in experiments:
            for seed in seeds:
                for on in (False, True):
                    run, plan = _run(planners[on], exp, seed, on)
                    runs.append(run)
                    if not on and plan is not None:
                        scheduler_s.append(_scheduler_time(planners[on], plan, exp.object))
                    bar.advance(1)
    print(
        f"simultaneous motions on scene {SCENE!r}: {len(experiments)} experiment(s) (the "
        f"paper's 2 and {len(experiments) - 2} random pair(s)), {len(seeds)} seed(s) each"
    )
    print(
        f"{'experiment':<13} {'seed':>4} {'simult.':>7} {'outcome':<10} {'error':>14} "
        f"{'steps':>5} {'motion s':>8} {'exec sim s':>10} {'plan s':>6} {'replans':>7}"
    )
    for r in runs:
        print(
            f"{r.experiment:<13} {r.seed:>4} {'on' if r.simultaneous else 'off':>7} "
            f"{r.outcome[:10]:<10} {r.position_error_m * 100:>5.2f} cm "
            f"{r.orientation_error_deg:>4.1f}d "
            f"{r.steps:>5} {r.motion_s:>8.2f} {r.execution_sim_s:>10.2f} {r.planning_s:>6.2f} "
            f"{r.replans:>7}"
        )
    for exp in experiments:
        for seed in seeds:
            before, after = (
                next(
                    r
                    for r in runs
                    if r.experiment == exp.name and r.seed == seed and r.simultaneous is s
                )
                for s in (False, True)
            )
            saved = before.execution_sim_s - after.execution_sim_s
            share = saved / before.execution_sim_s if before.execution_sim_s else math.nan
            print(
                f"{exp.name} seed {seed}: execution {before.execution_sim_s:.2f} s simulated "
                f"sequential -> {after.execution_sim_s:.2f} s simultaneous ({saved:.2f} s, "
                f"{share * 100:.1f} % shorter)"
            )
    planning = {s: [r.planning_s for r in runs if r.simultaneous is s] for s in (False, True)}
    print(
        f"scheduler overhead: {len(scheduler_s)} sequential plan(s) scheduled in "
        f"{sum(scheduler_s) * 1e3:.1f} ms total ({max(scheduler_s, default=0.0) * 1e3:.1f} ms "
        f"the slowest); planning time over all requests {sum(planning[False]):.2f} s off, "
        f"{sum(planning[True]):.2f} s on (whole requests, each planner's first one cold)"
    )
    success = {s: [r for r in runs if r.simultaneous is s and r.success] for s in (False, True)}
    both = {(r.experiment, r.seed) for r in success[False]} & {
        (r.experiment, r.seed) for r in success[True]
    }
    total = {
        s: sum(r.execution_sim_s for r in success[s] if (r.experiment, r.seed) in both)
        for s in (False, True)
    }
    count = len(runs) // 2
    print(
        f"succeeded: {len(success[False])}/{count} sequential, {len(success[True])}/{count} "
        f"simultaneous; execution of the {len(both)} run(s) both succeeded: "
        f"{total[False]:.2f} s simulated sequential -> {total[True]:.2f} s simultaneous"
    )
    rate = {s: len(success[s]) / count for s in (False, True)}
    return report_floors(
        [
            Floor("success, simultaneous on (share)", rate[True], ">=", 0.9, "{:.2f}"),
            Floor("success, on minus off (share)", rate[True] - rate[False], ">=", 0.0, "{:+.2f}"),
            Floor(
                "simultaneous / sequential execution time",
                total[True] / total[False] if total[False] else math.inf,
                "<=",
                1.0,
                "{:.3f}",
            ),
        ]
    )


if __name__ == "__main__":
    sys.exit(main())
