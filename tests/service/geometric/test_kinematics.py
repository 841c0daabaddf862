"""mink IK on the Vito scene: reaches what forward kinematics produced, fails fast otherwise."""

from __future__ import annotations

import numpy as np
import pytest

from baton.scenes.loader import Scene, load_scene
from baton.schemas.errors import IKFailure
from baton.service.geometric.kinematics import IKSettings, IKSolver
from baton.transforms import Transform

POSITION_TOL = 1e-3
ROTATION_TOL = 1e-2


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene("vito")


@pytest.fixture(scope="module")
def ik(scene: Scene) -> IKSolver:
    return IKSolver(scene)


def _random_arm(ik: IKSolver, scene: Scene, hand: str, rng: np.random.Generator) -> np.ndarray:
    """A configuration whose joints keep the solver's margin from their limits (its poses
    are the ones it promises to reach)."""
    q = scene.home_qpos()
    group = ik._group(hand)
    q[group.qpos_indices] = rng.uniform(
        np.maximum(group.lower, group.limit_lower), np.minimum(group.upper, group.limit_upper)
    )
    return q


@pytest.mark.parametrize(("hand", "count"), [("right_hand", 60), ("left_hand", 30)])
def test_ik_reaches_poses_of_random_configurations(
    ik: IKSolver, scene: Scene, hand: str, count: int
) -> None:
    """FK of a random configuration, then IK back from home (a different seed)."""
    rng = np.random.default_rng(42)
    solved = 0
    for _ in range(count):
        target = ik.forward(_random_arm(ik, scene, hand, rng))[hand]
        try:
            solution = ik.solve({hand: target}, rng)
        except IKFailure:
            continue
        solved += 1
        reached = ik.forward(solution.qpos)[hand]
        assert reached.distance(target) <= POSITION_TOL
        assert reached.angle_to(target) <= ROTATION_TOL
        assert solution.position_error <= POSITION_TOL and solution.rotation_error <= ROTATION_TOL
        group = ik._group(hand)
        values = np.array(solution.positions)
        assert np.all(values >= group.lower) and np.all(values <= group.upper)
        assert solution.joint_names == tuple(scene.hand(hand).arm_joints)
    assert solved >= 0.95 * count, f"IK solved {solved}/{count} reachable poses"


def test_ik_moves_only_the_target_arm(ik: IKSolver, scene: Scene) -> None:
    rng = np.random.default_rng(1)
    start = scene.home_qpos()
    target = ik.forward(_random_arm(ik, scene, "right_hand", rng))["right_hand"]
    solution = ik.solve({"right_hand": target}, rng, qpos=start)
    moved = np.flatnonzero(np.abs(solution.qpos - start) > 1e-12)
    right = set(ik._group("right_hand").qpos_indices.tolist())
    assert set(moved.tolist()) <= right
    assert solution.joint_names == tuple(scene.hand("right_hand").arm_joints)


def test_dual_arm_ik_reaches_both_targets(ik: IKSolver, scene: Scene) -> None:
    rng = np.random.default_rng(7)
    for _ in range(15):
        q = _random_arm(ik, scene, "right_hand", rng)
        group = ik._group("left_hand")
        q[group.qpos_indices] = rng.uniform(group.lower, group.upper)
        targets = ik.forward(q)
        solution = ik.solve(targets, rng)
        reached = ik.forward(solution.qpos)
        for hand in ("left_hand", "right_hand"):
            assert reached[hand].distance(targets[hand]) <= POSITION_TOL
            assert reached[hand].angle_to(targets[hand]) <= ROTATION_TOL
        assert len(solution.joint_names) == 14


def test_unreachable_pose_fails_within_bounded_iterations(ik: IKSolver) -> None:
    rng = np.random.default_rng(0)
    settings = ik.settings
    with pytest.raises(IKFailure) as info:
        ik.solve({"right_hand": Transform((2.0, -0.5, 1.0))}, rng)
    details = info.value.details or {}
    assert details["reason"] == "unreachable"
    assert details["position_error"] > 0.5
    assert "right_hand" in info.value.message
    # each seed stops at its stall limit, far below seeds * max_iterations
    assert details["seeds"] == settings.seeds
    assert details["iterations"] < settings.seeds * settings.max_iterations / 2


def test_validity_callback_rejects_solutions(ik: IKSolver, scene: Scene) -> None:
    rng = np.random.default_rng(3)
    target = ik.forward(_random_arm(ik, scene, "right_hand", rng))["right_hand"]
    with pytest.raises(IKFailure) as info:
        ik.solve({"right_hand": target}, rng, is_valid=lambda q: False)
    assert (info.value.details or {})["reason"] == "collision"


def test_unknown_hand_lists_the_hands(ik: IKSolver) -> None:
    with pytest.raises(IKFailure, match="hands: left_hand, right_hand"):
        ik.solve({"third_hand": Transform()}, np.random.default_rng(0))


def test_tighter_tolerance_setting_is_honoured(scene: Scene) -> None:
    strict = IKSolver(scene, IKSettings(position_tolerance=1e-5, rotation_tolerance=1e-4))
    rng = np.random.default_rng(5)
    target = strict.forward(_random_arm(strict, scene, "left_hand", rng))["left_hand"]
    solution = strict.solve({"left_hand": target}, rng)
    assert solution.position_error <= 1e-5 and solution.rotation_error <= 1e-4


def test_one_solver_serves_several_threads(ik: IKSolver, scene: Scene) -> None:
    from concurrent.futures import ThreadPoolExecutor

    rng = np.random.default_rng(11)
    targets = [
        ik.forward(_random_arm(ik, scene, "right_hand", rng))["right_hand"] for _ in range(24)
    ]

    def solve(k: int) -> float:
        solution = ik.solve({"right_hand": targets[k]}, np.random.default_rng(k))
        return ik.forward(solution.qpos)["right_hand"].distance(targets[k])

    with ThreadPoolExecutor(max_workers=4) as pool:
        errors = list(pool.map(solve, range(len(targets))))
    assert max(errors) <= POSITION_TOL


@pytest.mark.parametrize("hands", [("left_hand",), ("right_hand",), ("left_hand", "right_hand")])
def test_a_step_is_minks_qp_with_the_other_joints_frozen(
    ik: IKSolver, scene: Scene, hands: tuple[str, ...]
) -> None:
    """The reduced QP of ``IKSolver._step`` has mink's minimiser: ``mink.solve_ik`` with its
    configuration and velocity limits and every other degree of freedom frozen by equality."""
    import mink

    group = ik._arm_group(hands)
    model = scene.model.__copy__()  # mink's limits are the model's: the solver's margin in
    for name, lo, hi in zip(group.joint_names, group.limit_lower, group.limit_upper, strict=True):
        model.jnt_range[model.joint(name).id] = (lo, hi)
    free = set(group.dof_indices.tolist())
    freeze = mink.DofFreezingTask(model, [i for i in range(model.nv) if i not in free])
    limits = [
        mink.ConfigurationLimit(model),
        mink.VelocityLimit(model, {j: ik.settings.max_step for j in scene.index.arm_joint_names}),
    ]
    rng = np.random.default_rng(21)
    home = scene.home_qpos()
    compared = 0
    for _ in range(15):
        q, goal = home.copy(), home.copy()
        q[group.qpos_indices] = rng.uniform(group.limit_lower, group.limit_upper)
        goal[group.qpos_indices] = rng.uniform(group.limit_lower, group.limit_upper)
        targets = ik.forward(goal)
        configuration = mink.Configuration(model)
        configuration.update(q)
        tasks = []
        for hand in hands:
            task = mink.FrameTask(
                scene.binding.hands[hand].site,
                "site",
                position_cost=1.0,
                orientation_cost=1.0,
                lm_damping=ik.settings.lm_damping,
            )
            t = targets[hand]
            task.set_target(
                mink.SE3.from_rotation_and_translation(mink.SO3(t.quaternion), t.position)
            )
            tasks.append(task)
        expected = mink.solve_ik(
            configuration,
            tasks,
            dt=1.0,
            solver="daqp",
            damping=ik.settings.damping,
            limits=limits,
            constraints=[freeze],
        )
        step = ik._step(configuration, tasks, group)
        assert step is not None
        np.testing.assert_allclose(step, expected, atol=1e-9)
        compared += float(np.abs(expected).max()) > 1e-3
    assert compared >= 10  # real steps, not zeros


def test_solutions_keep_their_joints_off_the_limits(ik: IKSolver, scene: Scene) -> None:
    """Poses of configurations with a joint at its limit: IK reaches them (or a pose of the
    same site) with every joint at least ``limit_margin`` inside its range (an expert review
    found 12 of 118 plans holding a joint exactly at its limit); without the margin, IK
    lands on the limit."""
    hand = "right_hand"
    group = ik._group(hand)
    margin = ik.settings.limit_margin
    bare = IKSolver(scene, IKSettings(limit_margin=0.0))
    rng = np.random.default_rng(5)
    kept = at_limit = 0
    for k in range(20):
        q = _random_arm(ik, scene, hand, rng)
        j = k % len(group.qpos_indices)
        q[group.qpos_indices[j]] = group.upper[j]
        target = ik.forward(q)[hand]
        for solver in (ik, bare):
            try:
                values = np.array(
                    solver.solve({hand: target}, np.random.default_rng(k), qpos=q).positions
                )
            except IKFailure:
                continue
            inside = float(np.min(np.minimum(values - group.lower, group.upper - values)))
            if solver is ik:
                assert inside >= margin - 1e-9, (k, inside)
                kept += 1
            else:
                at_limit += inside < 1e-6
    assert kept >= 10 and at_limit >= 10, (kept, at_limit)


def test_solutions_come_near_the_configuration_given(scene: Scene) -> None:
    """When the given configuration's own solution is refused (by the validity check: a
    collision, say), seeds drawn around the configuration come before uniform ones, so the
    pose is reached near the arm (a uniform seed lands on any branch: an expert review found
    a 6.8 cm carry flipping the elbow). Side by side with uniform seeds alone."""
    hand = "right_hand"
    near, uniform = IKSolver(scene), IKSolver(scene, IKSettings(near_seeds=0))
    group = near._group(hand)
    idx = group.qpos_indices
    rng = np.random.default_rng(8)
    moved: dict[str, list[float]] = {"near": [], "uniform": []}
    for k in range(30):
        q0 = _random_arm(near, scene, hand, rng)
        q1 = q0.copy()
        q1[idx] = np.clip(
            q1[idx] + rng.normal(0.0, 0.6, len(idx)), group.limit_lower, group.limit_upper
        )
        target = near.forward(q1)[hand]
        try:
            first = near.solve({hand: target}, np.random.default_rng(k), qpos=q0, seeds=1).qpos
        except IKFailure:
            continue

        def refuse_first(qpos: np.ndarray, first: np.ndarray = first) -> bool:
            return float(np.abs(qpos[idx] - first[idx]).sum()) > 0.2

        for name, solver in (("near", near), ("uniform", uniform)):
            try:
                found = solver.solve(
                    {hand: target}, np.random.default_rng(k), qpos=q0, is_valid=refuse_first
                )
            except IKFailure:
                continue
            moved[name].append(float(np.abs(found.qpos[idx] - q0[idx]).sum()))
    assert len(moved["near"]) >= 15
    assert np.median(moved["near"]) < 0.7 * np.median(moved["uniform"]), moved
