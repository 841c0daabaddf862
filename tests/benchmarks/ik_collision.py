"""IK and collision-check speed on the Vito scene: ``python -m tests.benchmarks.ik_collision``.

IK: targets from forward kinematics of uniformly random arm configurations, solved from the
home configuration (mink + daqp, 8 seeds at most). Collision: random configurations of the
right arm (the rest fixed at home, the cylinder on the table), and of both arms; and the
agreement of FCL (no margin) with MuJoCo's own contacts. Every figure is over all samples.

Floor (issue 12) sets the exit code: a motion validity check (both arms moving) <= 25 us per
configuration. ``--check``: 20 IK targets, 300 configurations.
"""

from __future__ import annotations

import argparse
import sys
import time

import mujoco
import numpy as np

from baton.cli.progress import progress
from baton.scenes.loader import load_scene
from baton.schemas.errors import IKFailure
from baton.service.geometric.collision import CollisionWorld, ObjectState
from baton.service.geometric.kinematics import IKSolver
from baton.transforms import Transform
from tests.benchmarks.floors import Floor, report_floors

CYLINDER = Transform((0.55, -0.25, 0.80))


def _ik(n: int) -> None:
    scene = load_scene("vito")
    ik = IKSolver(scene)
    rng = np.random.default_rng(0)
    home = scene.home_qpos()
    for hands in (("right_hand",), ("left_hand", "right_hand")):
        times, iterations, solved = [], [], 0
        for _ in range(n):
            q = home.copy()
            for hand in hands:
                g = ik._group(hand)
                q[g.qpos_indices] = rng.uniform(g.lower, g.upper)
            fk = ik.forward(q)
            start = time.perf_counter()
            try:
                solution = ik.solve({h: fk[h] for h in hands}, rng)
                solved += 1
                iterations.append(solution.iterations)
            except IKFailure:
                pass
            times.append(time.perf_counter() - start)
        t = np.array(times) * 1e3
        print(
            f"IK {'+'.join(hands)}: success {solved}/{n} ({100 * solved / n:.1f}%), "
            f"median {np.median(t):.2f} ms, mean {t.mean():.2f} ms, p95 {np.percentile(t, 95):.2f} ms, "
            f"median iterations {np.median(iterations):.0f}"
        )
    start = time.perf_counter()
    fails = 0
    for k in range(20):
        try:
            ik.solve({"right_hand": Transform((1.6 + 0.02 * k, -0.4, 1.0))}, rng)
        except IKFailure:
            fails += 1
    print(
        f"IK unreachable target: {fails}/20 failed, {(time.perf_counter() - start) / 20 * 1e3:.1f} ms per failure"
    )


def _collision(n: int) -> float:
    """Prints the collision figures; returns the us per validity check with both arms moving."""
    scene = load_scene("vito")
    m = scene.model
    world = CollisionWorld(scene, margin=0.01)
    exact = CollisionWorld(scene, margin=0.0)
    home = scene.home_qpos()
    on_table = [ObjectState.free("cylinder", CYLINDER, on_surfaces=["table"])]
    rng = np.random.default_rng(1)
    right = list(scene.hand("right_hand").arm_joints)
    both = [*scene.hand("left_hand").arm_joints, *right]
    for label, joints in (("right arm", right), ("both arms", both)):
        ids = [m.joint(j).id for j in joints]
        lo, hi = m.jnt_range[ids].T
        query = world.query(home, joints, on_table)
        samples = [rng.uniform(lo, hi) for _ in range(n)]
        start = time.perf_counter()
        valid = sum(query.is_valid(s) for s in samples)
        per = (time.perf_counter() - start) / n
        both_arms_us = per * 1e6
        print(
            f"is_valid ({label} moving, margin 10 mm): {per * 1e6:.0f} us per check, {100 * valid / n:.0f}% valid"
        )
    query = world.query(home, None, on_table)
    start = time.perf_counter()
    for s in samples[:200]:
        q = home.copy()
        q[[m.jnt_qposadr[m.joint(j).id] for j in both]] = s
        query.check(q)
    print(
        f"check() report (all pairs, distances): {(time.perf_counter() - start) / 200 * 1e3:.2f} ms"
    )
    print(
        f"pairs checked: {len(world._pairs)} robot/static pairs; allowed (ACM): {len(world.allowed_pairs)}"
    )

    # agreement with MuJoCo contacts
    data = mujoco.MjData(m)
    cyl_adr = m.jnt_qposadr[m.body("cylinder").jntadr[0]]
    base = home.copy()
    base[cyl_adr : cyl_adr + 7] = [*CYLINDER.translation, 1, 0, 0, 0]
    exact_query = exact.query(base, None, on_table)
    margin_query = world.query(base, None, on_table)
    idx = [m.jnt_qposadr[m.joint(j).id] for j in both]
    lo, hi = m.jnt_range[[m.joint(j).id for j in both]].T
    table, cylinder = m.geom("table_top").id, m.geom("cylinder").id
    agree = hits = missed = extra = 0
    trials = 1000
    for _ in range(trials):
        q = base.copy()
        q[idx] = rng.uniform(lo, hi)
        data.qpos[:] = q
        mujoco.mj_forward(m, data)
        in_mujoco = any(
            c.dist < 0 and {c.geom1, c.geom2} != {table, cylinder}
            for c in data.contact[: data.ncon]
        )
        hits += in_mujoco
        agree += in_mujoco == (not exact_query.is_valid(q))
        flagged = not margin_query.is_valid(q)
        missed += in_mujoco and not flagged
        extra += flagged and not in_mujoco
    print(
        f"FCL vs MuJoCo contacts on {trials} random configurations ({hits} colliding in MuJoCo): "
        f"agreement {100 * agree / trials:.1f}% with no margin; with 10 mm margin "
        f"{missed} missed, {extra} extra (near misses rejected)"
    )
    return both_arms_us


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="small sizes; floor")
    args = parser.parse_args(argv)
    ik_n, collision_n = (20, 300) if args.check else (200, 3000)
    with progress("ik_collision phases", 2) as bar:
        _ik(ik_n)
        bar.advance(1, "IK done")
        per_check_us = _collision(collision_n)
        bar.advance(1, "collision done")
    floor = Floor("validity check us, both arms (issue 12)", per_check_us, "<=", 25.0, "{:.0f}")
    return report_floors([floor])


if __name__ == "__main__":
    sys.exit(main())
