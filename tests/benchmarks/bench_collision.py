"""Collision checking for motion validation, three ways side by side (issue 12).

For random configurations of every arm joint of a scene (seeded, uniform in the joint
ranges, cold: no configuration repeats), per configuration:

- ``baton``: the planner's checker, ``CollisionWorld.query(...).is_valid(q)`` with its
  default backend (MuJoCo's ``mj_collision``, ``baton/service/geometric/mj_validity.py``);
- ``baton-fcl``: the same query with the ``fcl`` backend (python-fcl primitives inflated by
  half the margin, a vectorised AABB broad phase, ``fcl.collide`` per candidate pair): the
  checker before issue 12;
- ``mujoco``: bare ``mj_kinematics`` + ``mj_collision`` on a per-thread ``MjData`` of a copy of
  the scene's model whose geom margins are the checker's margin, the contacts filtered by the
  same allowed-collision matrix (the floor of what the planner's wrapper can cost);
- ``fcl-bp``: python-fcl with one dynamic-AABB-tree broad-phase manager of every robot and
  static shape, geometry placed from MuJoCo's forward kinematics, one ``collide`` call.

It also prints how often each agrees with ``baton`` (valid / invalid), since a faster check
is only a replacement if it gives the same answers. Run:
``python -m tests.benchmarks.bench_collision [--scene vito] [--n 2000] [--rounds 20] [--check]``.
The checkers take the configurations in turn, ``--rounds`` slices each, so that the VM's
speed drifting during a run does not favour whichever ran first.
With ``--check`` the exit code is 1 when the planner's checker misses the floor (<= 25 us
per configuration, issue 12).
"""

from __future__ import annotations

import argparse
import logging
import sys
import time
from collections.abc import Callable

import fcl
import mujoco
import numpy as np

from baton.scenes.loader import Scene, load_scene
from baton.service.geometric.collision import CollisionWorld

FLOOR_US = 25.0

log = logging.getLogger("bench_collision")


def arm_joints(scene: Scene) -> list[str]:
    return [j for hand in scene.binding.hands.values() for j in hand.arm_joints]


def random_configurations(scene: Scene, joints: list[str], n: int, seed: int) -> np.ndarray:
    """``n`` full qpos vectors: home, with every arm joint uniform in its range."""
    model = scene.model
    rng = np.random.default_rng(seed)
    adr = np.array([model.jnt_qposadr[model.joint(j).id] for j in joints])
    low = np.array([model.jnt_range[model.joint(j).id][0] for j in joints])
    high = np.array([model.jnt_range[model.joint(j).id][1] for j in joints])
    out = np.tile(scene.home_qpos(), (n, 1))
    out[:, adr] = rng.uniform(low, high, size=(n, len(joints)))
    return out


def checked_pairs(world: CollisionWorld) -> set[frozenset[int]]:
    """Geom-id pairs the planner's checker looks at (all pairs minus the allowed ones)."""
    allowed = {frozenset(p) for p in world.allowed_pairs}
    out = set()
    for i, a in enumerate(world.shapes):
        for b in world.shapes[i + 1 :]:
            if frozenset((a.name, b.name)) not in allowed:
                out.add(frozenset((a.geom_id, b.geom_id)))
    return out


def mujoco_checker(world: CollisionWorld) -> Callable[[np.ndarray], bool]:
    model = world.model.__copy__()
    model.geom_margin[:] = world.margin
    data = mujoco.MjData(model)
    pairs = checked_pairs(world)

    def valid(qpos: np.ndarray) -> bool:
        data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        mujoco.mj_collision(model, data)
        geom1, geom2, dist = data.contact.geom1, data.contact.geom2, data.contact.dist
        for k in range(data.ncon):
            if dist[k] < world.margin and frozenset((int(geom1[k]), int(geom2[k]))) in pairs:
                return False
        return True

    return valid


def fcl_broadphase_checker(world: CollisionWorld) -> Callable[[np.ndarray], bool]:
    model = world.model
    data = mujoco.MjData(model)
    shapes = world.shapes
    geometries = [s.fcl_geometry(world.margin / 2) for s in shapes]
    objects = [fcl.CollisionObject(g, fcl.Transform()) for g in geometries]
    # the callback gets new wrappers of the objects; contacts name the geometries
    by_geometry = {id(g): s.geom_id for g, s in zip(geometries, shapes, strict=True)}
    request = fcl.CollisionRequest(num_max_contacts=1, enable_contact=True)
    pairs = checked_pairs(world)
    manager = fcl.DynamicAABBTreeCollisionManager()
    manager.registerObjects(objects)
    manager.setup()
    planes = [s.kind == "plane" for s in shapes]

    def valid(qpos: np.ndarray) -> bool:
        data.qpos[:] = qpos
        mujoco.mj_kinematics(model, data)
        for obj, shape, plane in zip(objects, shapes, planes, strict=True):
            rotation = data.geom_xmat[shape.geom_id].reshape(3, 3)
            position = data.geom_xpos[shape.geom_id]
            if plane:
                position = position + rotation @ shape.local_offset()
            obj.setTransform(fcl.Transform(rotation, position))
        manager.update()
        found = [False]

        def callback(o1: fcl.CollisionObject, o2: fcl.CollisionObject, _cdata: object) -> bool:
            result = fcl.CollisionResult()
            if not fcl.collide(o1, o2, request, result):
                return False
            contact = result.contacts[0]
            pair = frozenset((by_geometry[id(contact.o1)], by_geometry[id(contact.o2)]))
            if pair in pairs:
                found[0] = True
                return True
            return False

        manager.collide(fcl.CollisionData(), callback)
        return not found[0]

    return valid


def measure(
    check: Callable[[np.ndarray], bool], configs: np.ndarray
) -> tuple[np.ndarray, list[bool]]:
    times = np.empty(len(configs))
    answers = []
    for k, q in enumerate(configs):
        t0 = time.perf_counter()
        answers.append(check(q))
        times[k] = time.perf_counter() - t0
    return times, answers


def measure_interleaved(
    checkers: dict[str, Callable[[np.ndarray], bool]], configs: np.ndarray, rounds: int
) -> dict[str, tuple[np.ndarray, list[bool]]]:
    """Every checker on every configuration, in ``rounds`` slices taken in turn, so that a
    change of the machine's speed during the run reaches every checker alike."""
    out: dict[str, tuple[list[np.ndarray], list[bool]]] = {n: ([], []) for n in checkers}
    for chunk in np.array_split(configs, max(1, rounds)):
        for name, check in checkers.items():
            times, answers = measure(check, chunk)
            out[name][0].append(times)
            out[name][1].extend(answers)
    return {n: (np.concatenate(t), a) for n, (t, a) in out.items()}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scene", default="vito")
    parser.add_argument("--n", type=int, default=2000, help="configurations (default 2000)")
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--margin", type=float, default=0.01, help="checker margin, m")
    parser.add_argument(
        "--rounds", type=int, default=20, help="slices the checkers take in turn (default 20)"
    )
    parser.add_argument("--check", action="store_true", help="exit 1 when a floor is missed")
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.WARNING)

    scene = load_scene(args.scene)
    world = CollisionWorld(scene, margin=args.margin)
    joints = arm_joints(scene)
    configs = random_configurations(scene, joints, args.n, args.seed)
    query = world.query(scene.home_qpos(), joints)
    fcl_world = CollisionWorld(scene, margin=args.margin, backend="fcl")
    fcl_query = fcl_world.query(scene.home_qpos(), joints)
    checkers: dict[str, Callable[[np.ndarray], bool]] = {
        "baton": lambda q: query.is_valid(q),
        "baton-fcl": lambda q: fcl_query.is_valid(q),
        "mujoco": mujoco_checker(world),
        "fcl-bp": fcl_broadphase_checker(world),
    }
    print(
        f"scene {scene.name}: {len(world.shapes)} shapes, {len(checked_pairs(world))} checked "
        f"pairs, {len(joints)} moving joints, {args.n} random configurations (cold), "
        f"margin {args.margin} m"
    )
    print(f"{'checker':9} {'mean us':>9} {'p50 us':>9} {'p90 us':>9} {'valid':>7} {'agree':>7}")
    for check in checkers.values():
        measure(check, configs[: min(50, len(configs))])  # warm the code paths, not the poses
    measured = measure_interleaved(checkers, configs, args.rounds)
    reference: list[bool] | None = None
    baton_p50 = float("nan")
    for name, (times, answers) in measured.items():
        if reference is None:
            reference, baton_p50 = answers, float(np.median(times) * 1e6)
        agree = np.mean(np.array(answers) == np.array(reference))
        print(
            f"{name:9} {times.mean() * 1e6:9.1f} {np.median(times) * 1e6:9.1f} "
            f"{np.percentile(times, 90) * 1e6:9.1f} {np.mean(answers):7.1%} {agree:7.1%}"
        )
    met = baton_p50 <= FLOOR_US
    print(
        f"floor: the planner's check <= {FLOOR_US:g} us per configuration: "
        f"{baton_p50:.1f} us, {'met' if met else 'NOT met'}"
    )
    return 0 if met or not args.check else 1


if __name__ == "__main__":
    sys.exit(main())
