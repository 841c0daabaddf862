"""MuJoCo's validity check against the exact FCL distances, on random configurations."""

from __future__ import annotations

import shutil
from pathlib import Path

import mujoco
import numpy as np
import pytest

from baton.scenes.loader import load_scene
from baton.service.geometric import mj_validity
from baton.service.geometric.collision import CollisionWorld, ObjectState
from baton.transforms import Transform

MARGIN = 0.01
TOLERANCE = 1e-3  # MuJoCo's convex collision and FCL's distance agree to well under 1 mm


@pytest.fixture(scope="module")
def scene():
    return load_scene("vito")


def _configurations(scene, n: int, seed: int) -> np.ndarray:
    index = scene.index
    rng = np.random.default_rng(seed)
    joints = [j for hand in scene.binding.hands.values() for j in hand.arm_joints]
    out = np.tile(index.home_qpos, (n, 1))
    for name in joints:
        lo, hi = scene.model.joint(name).range
        out[:, index.qpos_address(name)] = rng.uniform(lo, hi, size=n)
    return out


def _situations():
    upright = Transform((0.55, -0.25, 0.80), (1.0, 0.0, 0.0, 0.0))
    held = Transform((0.0, 0.0, 0.065), (0.0, 1.0, 0.0, 0.0))
    return {
        "robot only": [],
        "cylinder on the table": [ObjectState.free("cylinder", upright, on_surfaces=["table"])],
        "cylinder in the right hand": [ObjectState.held("cylinder", "right_hand", held)],
    }


@pytest.mark.parametrize("all_joints", [False, True], ids=["arm joints", "whole qpos"])
@pytest.mark.parametrize("situation", list(_situations()))
def test_mujoco_answers_as_the_exact_distances_say(scene, situation: str, all_joints) -> None:
    """With the whole qpos moving, the objects still go where the query puts them."""
    objects = _situations()[situation]
    arms = [j for hand in scene.binding.hands.values() for j in hand.arm_joints]
    joints = None if all_joints else arms
    fast = CollisionWorld(scene, margin=MARGIN, backend="mujoco").query(None, joints, objects)
    fcl = CollisionWorld(scene, margin=MARGIN, backend="fcl").query(None, joints, objects)
    configs = _configurations(scene, 300, seed=11)
    answers = {True: 0, False: 0}
    agree = 0
    for q in configs:
        valid = fast.is_valid(q)
        answers[valid] += 1
        agree += valid == fcl.is_valid(q)
        closest = fcl.check(q).min_distance
        if valid:
            assert closest >= MARGIN - TOLERANCE, (situation, closest)
        else:
            assert closest < MARGIN + TOLERANCE, (situation, closest)
    assert answers[True] > 30 and answers[False] > 30  # both answers are exercised
    # FCL's fast check inflates primitives, so it rejects a few configurations whose true
    # clearance is just above the margin; otherwise the two agree
    assert agree >= 0.95 * len(configs)


PANDA_PAIR = Path(__file__).resolve().parents[2] / "scenes" / "data" / "panda_pair"


def test_bodies_of_several_geoms_are_checked_at_the_margin_too() -> None:
    """MuJoCo's midphase prunes the geom pairs of two bodies of several geoms by the
    compile-time body_margin: with only geom_margin set, every pair of such bodies closer
    than the margin but not touching was culled, and the planner's check accepted a finger
    3 mm above a table of a top and four legs (an outside trial's picks closed on the table)."""
    legs = "".join(
        f'<geom type="box" size="0.02 0.02 0.19" pos="{x} {y} 0.19"/>'
        for x, y in ((0.3, 0.4), (-0.3, 0.4), (0.3, -0.4), (-0.3, -0.4))
    )
    model = mujoco.MjModel.from_xml_string(
        f"""<mujoco><worldbody>
        <body name="table"><geom type="box" pos="0 0 0.4" size="0.35 0.45 0.02"/>{legs}</body>
        <body name="finger" pos="0.1 0.05 0.443"><joint type="slide" axis="0 0 1"/>
          <geom type="box" size="0.01 0.01 0.02"/>
          <geom type="box" size="0.005 0.005 0.01" pos="0 0 0.03"/></body>
        </worldbody></mujoco>"""
    )
    checked = mj_validity.margin_model(model, MARGIN)
    data = mujoco.MjData(checked)
    mujoco.mj_kinematics(checked, data)
    mujoco.mj_collision(checked, data)
    assert data.ncon > 0 and min(c.dist for c in data.contact[: data.ncon]) == pytest.approx(0.003)


def test_on_bodies_of_several_geoms_mujoco_answers_as_the_exact_distances_say() -> None:
    """The cross-check above on an outside tester's cell (a table of five boxes, fingers of
    a box and a pad): the fast check accepted 58 of 3000 random configurations that FCL's
    exact distances put inside the margin, one 0.57 mm from contact."""
    cell = load_scene(PANDA_PAIR)
    fast = CollisionWorld(cell, margin=MARGIN, backend="mujoco").query(None, None, [])
    fcl = CollisionWorld(cell, margin=MARGIN, backend="fcl").query(None, None, [])
    accepted = 0
    for q in _configurations(cell, 600, seed=0):
        if fast.is_valid(q):
            accepted += 1
            closest = fcl.check(q).min_distance
            assert closest >= MARGIN - TOLERANCE, closest
    assert accepted > 100


def test_an_unknown_backend_lists_the_known_ones(scene) -> None:
    with pytest.raises(ValueError, match="known: mujoco, fcl"):
        CollisionWorld(scene, backend="bullet")  # type: ignore[arg-type]


def test_queries_sharing_the_scratch_data_answer_as_alone(scene, monkeypatch) -> None:
    """Every query of a thread checks on one scratch MjData: interleaved checks of queries
    with different fixed joints and objects answer as checks on a fresh MjData each do."""
    world = CollisionWorld(scene, margin=MARGIN, backend="mujoco")
    arms = {h: list(b.arm_joints) for h, b in scene.binding.hands.items()}
    situations = list(_situations().values())
    bases = _configurations(scene, 3, seed=5)
    queries = [
        world.query(base, arms[hand], objects)
        for base, objects in zip(bases, situations, strict=True)
        for hand in sorted(arms)
    ]
    configs = _configurations(scene, 60, seed=6)
    with monkeypatch.context() as m:
        m.setattr(mj_validity, "scratch", mj_validity.new_scratch)  # a fresh one per check
        alone = [[q.is_valid(c) for c in configs] for q in queries]
    interleaved = [[False] * len(configs) for _ in queries]
    for k, c in enumerate(configs):
        for i, q in enumerate(queries):
            interleaved[i][k] = q.is_valid(c)
    assert interleaved == alone
    assert any(any(row) for row in alone) and not all(all(row) for row in alone)


@pytest.mark.parametrize("situation", list(_situations()))
def test_the_query_contact_masks_change_no_answer(scene, situation: str) -> None:
    """Each query gives MuJoCo contact masks that pass only its checked pairs (exactly, up
    to 31 geoms): the answers are those of the scene's own masks filtered afterwards."""
    objects = _situations()[situation]
    arms = [j for hand in scene.binding.hands.values() for j in hand.arm_joints]
    world = CollisionWorld(scene, margin=MARGIN, backend="mujoco")
    masked = world.query(None, arms, objects)
    own = world.query(None, arms, objects)
    fast = own._fast
    model = world.margin_model
    fast._masks = mj_validity.ContactMasks.of(
        model, model.geom_contype, model.geom_conaffinity, exact=False
    )
    fast._token = next(mj_validity._TOKENS)  # its own masks on the scratch model, not shared
    assert masked._fast._masks.exact
    configs = _configurations(scene, 300, seed=12)
    answers = [masked.is_valid(q) for q in configs]
    assert answers == [own.is_valid(q) for q in configs]
    assert 30 < sum(answers) < 270


def _passes(masks: mj_validity.ContactMasks, a: int, b: int) -> bool:
    t, f = masks.contype, masks.conaffinity
    return bool(t[a] & f[b]) or bool(t[b] & f[a])


def test_contact_masks_pass_the_checked_pairs_exactly_up_to_31_geoms() -> None:
    model = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody>"
        + "".join(f'<geom name="g{k}" size="0.1" pos="{k} 0 0"/>' for k in range(40))
        + "</worldbody></mujoco>"
    )
    rng = np.random.default_rng(3)
    for n in (5, 31, 40):
        checked = np.zeros((40, 40), dtype=bool)
        upper = np.triu(rng.random((n, n)) < 0.3, 1)
        checked[:n, :n] = upper | upper.T
        masks = mj_validity.contact_masks(model, checked)
        assert masks.exact == (len(np.flatnonzero(checked.any(axis=1))) <= 31)
        for a in range(40):
            for b in range(a + 1, 40):
                if checked[a, b]:
                    assert _passes(masks, a, b), (n, a, b)
                elif masks.exact or a >= n or b >= n:
                    assert not _passes(masks, a, b), (n, a, b)


def test_contact_masks_keep_what_the_scene_masks_out() -> None:
    model = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody>"
        '<geom name="a" size="0.1"/><geom name="b" size="0.1"/>'
        '<geom name="ghost" size="0.1" contype="0" conaffinity="0"/>'
        "</worldbody></mujoco>"
    )
    checked = np.ones((3, 3), dtype=bool)
    masks = mj_validity.contact_masks(model, checked)
    assert _passes(masks, 0, 1)
    assert not _passes(masks, 0, 2) and not _passes(masks, 1, 2)


def test_a_pair_exactly_at_the_margin_is_not_too_close() -> None:
    """Rounding must not decide: within TOUCH_TOLERANCE of the margin is clear, any closer
    is too close (a robot can keep a pair at exactly the margin by design)."""
    model = mj_validity.margin_model(
        mujoco.MjModel.from_xml_string(
            "<mujoco><worldbody>"
            '<geom name="fixed" type="sphere" size="0.1"/>'
            '<body name="slider"><joint name="x" type="slide" axis="1 0 0"/>'
            '<geom name="moving" type="sphere" size="0.1"/></body>'
            "</worldbody></mujoco>"
        ),
        MARGIN,
    )
    validity = mj_validity.MujocoValidity(model, np.zeros(1), np.array([0]), [(0, 1)], MARGIN)
    at = 0.2 + MARGIN  # the spheres' centres when their gap is the margin
    for noise in (-1e-12, 0.0, 1e-12, -0.5 * mj_validity.TOUCH_TOLERANCE):
        assert validity.is_valid(np.array([at + noise])), noise
    assert not validity.is_valid(np.array([at - 2 * mj_validity.TOUCH_TOLERANCE]))
    assert not validity.is_valid(np.array([0.15]))


def _two_geom_box_cell(tmp_path: Path) -> Path:
    """vito_objects with a handle on the box: an object of two geoms beside objects of one."""
    cell = tmp_path / "cell"
    shutil.copytree(
        Path(mj_validity.__file__).resolve().parents[2] / "scenes" / "vito_objects", cell
    )
    xml = (cell / "scene.xml").read_text()
    box = '<geom name="box" type="box"'
    assert xml.count(box) == 1
    handle = (
        '<geom name="box_handle" type="box" size="0.05 0.006 0.01" pos="0.075 0 0" mass="0.02"/>'
    )
    (cell / "scene.xml").write_text(xml.replace(box, handle + box))
    binding = (cell / "binding.yaml").read_text()
    assert binding.count("geoms: [box]") == 1
    (cell / "binding.yaml").write_text(binding.replace("geoms: [box]", "geoms: [box, box_handle]"))
    return cell


@pytest.mark.parametrize("held", ["cylinder", "box"])
def test_objects_of_one_and_of_several_geoms_in_one_query(tmp_path: Path, held: str) -> None:
    """An object of two geoms placed beside one of one geom (outside trial: a mug of a body
    and a handle as an obstacle crashed every cartesian plan of its scene while packing the
    query's layout), every geom of each checked as the exact distances say."""
    cell = load_scene(_two_geom_box_cell(tmp_path))
    free = "box" if held == "cylinder" else "cylinder"
    where = {"cylinder": (0.62, 0.0, 0.80), "box": (0.62, 0.0, 0.775)}[free]
    objects = [
        ObjectState.held(held, "right_hand", Transform((0.0, 0.0, 0.065), (0.0, 1.0, 0.0, 0.0))),
        ObjectState.free(free, Transform(where, (1.0, 0.0, 0.0, 0.0)), on_surfaces=["table"]),
    ]
    fast = CollisionWorld(cell, margin=MARGIN, backend="mujoco").query(None, None, objects)
    fcl = CollisionWorld(cell, margin=MARGIN, backend="fcl").query(None, None, objects)
    answers = {True: 0, False: 0}
    handle = 0
    for q in _configurations(cell, 300, seed=5):
        valid = fast.is_valid(q)
        answers[valid] += 1
        report = fcl.check(q)
        if valid:
            assert report.min_distance >= MARGIN - TOLERANCE
        else:
            assert report.min_distance < MARGIN + TOLERANCE
            handle += any("box_handle" in pair for pair in report.colliding)
    assert answers[True] > 30 and answers[False] > 30
    if held == "box":
        assert handle > 0  # the second geom is among the colliding ones
    else:  # random arms seldom reach a box on the table: its handle alone on a finger
        data = mujoco.MjData(cell.model)
        data.qpos[:] = home = cell.index.home_qpos
        mujoco.mj_kinematics(cell.model, data)
        palm = data.geom("left_palm").xpos
        at = Transform(tuple(palm - (0.14, 0.0, 0.05)), (1.0, 0.0, 0.0, 0.0))
        objects[1] = ObjectState.free("box", at)
        fast = CollisionWorld(cell, margin=MARGIN, backend="mujoco").query(None, None, objects)
        fcl = CollisionWorld(cell, margin=MARGIN, backend="fcl").query(None, None, objects)
        assert fcl.check(home).colliding == (("box_handle", "left_finger_b"),)
        assert not fast.is_valid(home)
