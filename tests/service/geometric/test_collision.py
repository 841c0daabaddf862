"""FCL collision checking on the Vito scene, cross-checked against MuJoCo's own contacts."""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from baton.scenes.loader import Scene, load_scene
from baton.schemas.errors import SceneError
from baton.service.geometric.collision import CollisionWorld, ObjectState
from baton.service.geometric.kinematics import IKSolver
from baton.transforms import Transform
from tests.vito_posts import left_hand_geoms, vito_with_post_near_left_hand

TABLE_TOP = 0.70
UPRIGHT_ON_TABLE = Transform((0.55, -0.25, TABLE_TOP + 0.10))
TOP_GRASP = Transform(
    (0.0, 0.0, 0.065), (0.0, 1.0, 0.0, 0.0)
)  # object_in_end_effector of right_top


@pytest.fixture(scope="module")
def scene() -> Scene:
    return load_scene("vito")


@pytest.fixture(scope="module")
def world(scene: Scene) -> CollisionWorld:
    return CollisionWorld(scene, margin=0.01)


@pytest.fixture(scope="module")
def exact(scene: Scene) -> CollisionWorld:
    return CollisionWorld(scene, margin=0.0)


@pytest.fixture(scope="module")
def ik(scene: Scene) -> IKSolver:
    return IKSolver(scene)


def _on_table(pose: Transform = UPRIGHT_ON_TABLE) -> ObjectState:
    return ObjectState.free("cylinder", pose, on_surfaces=["table"])


def _arm_indices(scene: Scene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    m = scene.model
    names = [*scene.hand("left_hand").arm_joints, *scene.hand("right_hand").arm_joints]
    ids = [m.joint(n).id for n in names]
    return np.array([m.jnt_qposadr[j] for j in ids]), m.jnt_range[ids, 0], m.jnt_range[ids, 1]


def test_home_is_collision_free(world: CollisionWorld, scene: Scene) -> None:
    report = world.check(scene.home_qpos(), [_on_table()])
    assert report.valid, report.colliding
    assert report.min_distance > world.margin
    assert world.is_valid(scene.home_qpos(), [_on_table()])


def test_allowed_collision_matrix(world: CollisionWorld) -> None:
    allowed = world.allowed_pairs
    assert ("left_link1", "left_link2") in allowed  # parent-child
    assert ("left_base", "left_link1") in allowed  # <exclude> (the base is welded to the world)
    assert ("left_finger_a", "left_link7") in allowed  # welded parent (hand) of the finger's parent
    assert ("chest", "table_top") in allowed  # static-static
    assert ("left_link1", "left_link3") not in allowed
    assert ("left_finger_a", "left_finger_b") not in allowed
    assert ("left_palm", "right_palm") not in allowed


def test_hand_in_the_table_collides(world: CollisionWorld, ik: IKSolver, scene: Scene) -> None:
    rng = np.random.default_rng(0)
    down = Transform((0.5, -0.2, TABLE_TOP + 0.005), (0.0, 1.0, 0.0, 0.0))  # fingertips 10 mm deep
    solution = ik.solve({"right_hand": down}, rng)
    report = world.check(solution.qpos)
    assert not report.valid and report.min_distance < 0
    assert any(
        "table_top" in pair and any(g.startswith("right_finger") for g in pair)
        for pair in report.colliding
    )
    assert not world.is_valid(solution.qpos)


def test_arms_colliding_with_each_other(world: CollisionWorld, ik: IKSolver) -> None:
    rng = np.random.default_rng(1)
    point = (0.50, 0.0, 1.0)
    solution = ik.solve(
        {
            "right_hand": Transform(point, (0.0, 1.0, 0.0, 0.0)),
            "left_hand": Transform(point, (0.0, 0.0, 1.0, 0.0)),
        },
        rng,
    )
    report = world.check(solution.qpos)
    assert any(a.startswith("left") and b.startswith("right") for a, b in report.colliding)
    assert not world.is_valid(solution.qpos)


def test_held_object_moves_with_the_hand(world: CollisionWorld, ik: IKSolver, scene: Scene) -> None:
    rng = np.random.default_rng(2)
    T_world_site = UPRIGHT_ON_TABLE @ TOP_GRASP.inverse()
    at_grasp = ik.solve({"right_hand": T_world_site}, rng)
    # the object where the hand would grasp it: fingers may touch, the palm clears it
    held = ObjectState.held("cylinder", "right_hand", TOP_GRASP, on_surfaces=["table"])
    right = list(scene.hand("right_hand").arm_joints)
    query = world.query(at_grasp.qpos, right, [held])
    assert query.is_valid(at_grasp.qpos)
    # not allowed to touch the table: the resting object is 0 mm from it
    in_air = ObjectState.held("cylinder", "right_hand", TOP_GRASP)
    assert not world.query(at_grasp.qpos, right, [in_air]).is_valid(at_grasp.qpos)
    # lifted 10 cm the object is clear of everything
    lifted = ik.solve(
        {"right_hand": Transform((0, 0, 0.10)) @ T_world_site}, rng, qpos=at_grasp.qpos
    )
    assert world.query(at_grasp.qpos, right, [in_air]).is_valid(lifted.qpos)
    # pushed 5 cm down the held object goes through the table
    pushed = ik.solve(
        {"right_hand": Transform((0, 0, -0.05)) @ T_world_site}, rng, qpos=at_grasp.qpos
    )
    report = world.query(at_grasp.qpos, right, [held]).check(pushed.qpos)
    assert report.valid  # the table is allowed for this placement ...
    report = world.query(at_grasp.qpos, right, [in_air]).check(pushed.qpos)
    assert ("cylinder", "table_top") in report.colliding  # ... and not for this one


def test_free_object_in_the_open_hand_collides(
    world: CollisionWorld, scene: Scene, ik: IKSolver
) -> None:
    rng = np.random.default_rng(3)
    T_world_site = UPRIGHT_ON_TABLE @ TOP_GRASP.inverse()
    q = ik.solve(
        {"right_hand": T_world_site @ Transform((0.0, 0.0, 0.03))}, rng
    ).qpos  # 3 cm too deep
    report = world.check(q, [_on_table()])
    assert ("cylinder", "right_palm") in report.colliding


def test_margin_is_a_distance_threshold(scene: Scene) -> None:
    hovering = ObjectState.free("cylinder", Transform((0.55, -0.25, TABLE_TOP + 0.105)))  # 5 mm up
    q = scene.home_qpos()
    wide, narrow = CollisionWorld(scene, margin=0.01), CollisionWorld(scene, margin=0.002)
    assert not wide.is_valid(q, [hovering])
    assert narrow.is_valid(q, [hovering])
    report = narrow.check(q, [hovering])
    assert report.closest == ("cylinder", "table_top")
    assert report.min_distance == pytest.approx(0.005, abs=1e-6)
    assert ("cylinder", "table_top") in wide.check(q, [hovering]).colliding


def test_subset_and_full_configurations_agree(world: CollisionWorld, scene: Scene) -> None:
    rng = np.random.default_rng(4)
    right = list(scene.hand("right_hand").arm_joints)
    query = world.query(scene.home_qpos(), right, [_on_table()])
    idx = [scene.model.jnt_qposadr[scene.model.joint(n).id] for n in right]
    lo, hi = scene.model.jnt_range[[scene.model.joint(n).id for n in right]].T
    full = world.query(scene.home_qpos(), None, [_on_table()])
    for _ in range(50):
        values = rng.uniform(lo, hi)
        q = scene.home_qpos()
        q[idx] = values
        assert query.is_valid(values) == query.is_valid(q) == full.is_valid(q)


def test_fixed_part_in_collision_makes_every_check_fail(
    world: CollisionWorld, ik: IKSolver, scene: Scene
) -> None:
    rng = np.random.default_rng(5)
    down = Transform((0.5, 0.2, TABLE_TOP - 0.02), (0.0, 1.0, 0.0, 0.0))
    q = ik.solve({"left_hand": down}, rng).qpos  # the left hand in the table
    query = world.query(q, list(scene.hand("right_hand").arm_joints))
    assert not query.is_valid(q)
    assert not query.is_valid(scene.home_qpos())


def test_unknown_names_are_reported(world: CollisionWorld, scene: Scene) -> None:
    with pytest.raises(SceneError, match="objects: cylinder"):
        world.query(None, None, [ObjectState.free("cube", Transform())])
    with pytest.raises(SceneError, match="surfaces: table"):
        world.query(None, None, [ObjectState.free("cylinder", Transform(), on_surfaces=["shelf"])])
    with pytest.raises(ValueError, match="either T_world_object or held_by"):
        ObjectState("cylinder")


def _mujoco_colliding(scene: Scene, data: mujoco.MjData, q: np.ndarray) -> set[tuple[str, str]]:
    m = scene.model
    data.qpos[:] = q
    mujoco.mj_forward(m, data)
    table, cylinder = m.geom("table_top").id, m.geom("cylinder").id
    pairs = set()
    for c in data.contact[: data.ncon]:
        if {c.geom1, c.geom2} == {table, cylinder} or c.dist >= 0:
            continue
        pairs.add(tuple(sorted((m.geom(c.geom1).name, m.geom(c.geom2).name))))
    return pairs


def test_cross_check_against_mujoco_contacts(
    scene: Scene, exact: CollisionWorld, world: CollisionWorld
) -> None:
    """200 random configurations of both arms, the cylinder standing on the table.

    With no margin FCL must agree with MuJoCo (penetration = contact with dist < 0) on at
    least 99% of them; with the 10 mm margin FCL must flag every configuration MuJoCo does
    (it is conservative: it also rejects near misses).
    """
    rng = np.random.default_rng(2024)
    idx, lo, hi = _arm_indices(scene)
    data = mujoco.MjData(scene.model)
    home = scene.home_qpos()
    cylinder_qpos = scene.model.jnt_qposadr[scene.model.body("cylinder").jntadr[0]]
    home[cylinder_qpos : cylinder_qpos + 7] = [*UPRIGHT_ON_TABLE.translation, 1, 0, 0, 0]
    on_table = [_on_table()]
    exact_query = exact.query(home, None, on_table)
    margin_query = world.query(home, None, on_table)
    agree = colliding = missed = 0
    n = 200
    for _ in range(n):
        q = home.copy()
        q[idx] = rng.uniform(lo, hi)
        in_mujoco = bool(_mujoco_colliding(scene, data, q))
        colliding += in_mujoco
        agree += in_mujoco == (not exact_query.is_valid(q))
        missed += in_mujoco and margin_query.is_valid(q)
    assert 0.2 * n < colliding < 0.8 * n  # both kinds are sampled
    assert agree >= 0.99 * n, f"FCL and MuJoCo agree on {agree}/{n}"
    assert missed == 0


def test_collision_pairs_match_mujoco_pairs(scene: Scene, exact: CollisionWorld) -> None:
    """Pair by pair, on configurations where MuJoCo sees contacts."""
    rng = np.random.default_rng(7)
    idx, lo, hi = _arm_indices(scene)
    data = mujoco.MjData(scene.model)
    query = exact.query(scene.home_qpos(), None, [])
    matched = total = 0
    for _ in range(40):
        q = scene.home_qpos()
        q[idx] = rng.uniform(lo, hi)
        mj = {p for p in _mujoco_colliding(scene, data, q) if "cylinder" not in p}
        if not mj:
            continue
        fc = set(query.check(q).colliding)
        total += len(mj | fc)
        matched += len(mj & fc)
    assert total > 0 and matched >= 0.95 * total, f"{matched}/{total} pairs agree"


@pytest.mark.parametrize("angle", [0.0, math.pi / 2])
def test_lying_object_on_the_table_is_valid(
    world: CollisionWorld, scene: Scene, angle: float
) -> None:
    lying = Transform(
        (0.5, 0.25, TABLE_TOP + 0.035), (math.cos(math.pi / 4), 0.0, math.sin(math.pi / 4), 0.0)
    )
    spin = Transform(quaternion_wxyz=(math.cos(angle / 2), 0.0, 0.0, math.sin(angle / 2)))
    pose = Transform(lying.translation) @ spin @ Transform(quaternion_wxyz=lying.quaternion_wxyz)
    assert world.is_valid(scene.home_qpos(), [_on_table(pose)])
    assert not world.is_valid(scene.home_qpos(), [ObjectState.free("cylinder", pose)])


@pytest.mark.parametrize("backend", ["mujoco", "fcl"])
def test_a_pair_within_the_margin_at_home_is_checked_for_contact(tmp_path, backend: str) -> None:
    """A post 5 mm from the hand at home (a user's scene: an arm folded near a fixture) cannot
    be checked at the 10 mm margin (the home itself would be refused) and was left unchecked:
    the hand could be planned through it. It is checked for contact only: the home and
    configurations that keep it clear are valid, those that push the hand into it are not,
    and the report names the pair (MuJoCo's own distance is the judge here)."""
    folder = vito_with_post_near_left_hand(tmp_path, gap=0.005)
    scene = load_scene(folder)
    hand, post = left_hand_geoms(scene), scene.model.geom("post").id
    world = CollisionWorld(scene, margin=0.01, backend=backend)  # type: ignore[arg-type]
    contacts = {frozenset((a, b)): dist for a, b, dist in world.home_contacts}
    near = [k for k in contacts if post in k]
    assert near and min(contacts[k] for k in near) == pytest.approx(0.005, abs=5e-4)
    home = scene.home_qpos()
    assert world.is_valid(home) and world.check(home).valid

    m = scene.model
    names = {shape.geom_id: shape.name for shape in world.shapes}
    contact_only = {g for g in hand if contacts.get(frozenset((g, post)), -1.0) > 0.0}
    assert contact_only
    arm = scene.hand("left_hand").arm_joints
    adr = np.array([m.jnt_qposadr[m.joint(n).id] for n in arm])
    rng = np.random.default_rng(3)
    data = mujoco.MjData(m)
    fromto = np.zeros(6)
    pushed_in = judged = 0
    for _ in range(300):
        q = home.copy()
        q[adr] += rng.uniform(-0.15, 0.15, size=len(adr))
        data.qpos[:] = q
        mujoco.mj_forward(m, data)
        colliding = set(world.check(q).colliding)
        for g in hand:
            gap = mujoco.mj_geomDistance(m, data, g, post, 1.0, fromto)
            threshold = 0.0 if g in contact_only else world.margin
            if abs(gap - threshold) < 0.001:
                continue  # too close to call between two distance computations
            judged += 1
            pair = tuple(sorted((names[g], "post")))
            assert (pair in colliding) == (gap < threshold), (pair, gap, threshold)
            if g in contact_only and gap < 0.0:
                pushed_in += 1
                assert not world.is_valid(q)
    assert pushed_in >= 5 and judged >= 300, (pushed_in, judged)
