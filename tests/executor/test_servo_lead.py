"""The executor's position targets lead a servo by its lag while they move (velocity
feed-forward): soft servos (kv/kp 0.1 s, as published Panda models have them) trailed a
1 rad/s motion by about 0.1 rad, 5 cm at the tool, off the planned collision-free path (an
outside tester's arm struck a box with 0.09 rad of lag)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from baton.executor.runner import run_step
from baton.executor.scene import load_simulation
from baton.executor.sim import _servo_lag
from baton.schemas.cartesian import CartesianStep, JointTrajectory

PANDA_PAIR = Path(__file__).resolve().parents[1] / "scenes" / "data" / "panda_pair"


def _sweep(names: list[str], start: np.ndarray, speed: float, duration: float) -> CartesianStep:
    """Every named joint from ``start`` at ``speed`` rad/s (eased in and out over 0.5 s)."""
    times = np.arange(0.0, duration + 1e-9, 0.02)
    ease = np.clip(times / 0.5, 0.0, 1.0) * np.clip((duration - times) / 0.5, 0.0, 1.0)
    travel = np.cumsum(ease) * 0.02 * speed
    positions = start[None, :] + travel[:, None] * np.ones(len(names))[None, :]
    return CartesianStep(
        kind="move",
        action_index=0,
        end_effectors=["left_hand"],
        trajectory=JointTrajectory(
            joint_names=names, times=times.tolist(), positions=positions.tolist()
        ),
        holder=None,
        expected_object_pose={"position": [0.5, 0.0, 0.8], "quaternion_wxyz": [1, 0, 0, 0]},
    )


def _worst_lag(feed_forward: bool) -> float:
    """The most a left arm joint trails its target during a 1 rad/s sweep (rad)."""
    sim = load_simulation(str(PANDA_PAIR))
    if not feed_forward:
        sim._lag[:] = 0.0
    hand = sim.index.hand("left_hand")
    names = list(hand.arm_joints)
    start = sim.data.qpos[hand.arm_qpos].copy()
    step = _sweep(names, start, speed=1.0, duration=1.2)
    trajectory = step.trajectory
    assert trajectory is not None
    times = np.asarray(trajectory.times)
    planned = np.asarray(trajectory.positions)
    worst = 0.0

    def between() -> bool:
        nonlocal worst
        t = sim.time - t0
        if t <= times[-1]:
            wanted = np.array([np.interp(t, times, planned[:, j]) for j in range(len(names))])
            worst = max(worst, float(np.max(np.abs(sim.data.qpos[hand.arm_qpos] - wanted))))
        return True

    t0 = sim.time
    assert run_step(sim, step, "can", between=between, settle_s=0.2)
    return worst


def test_the_servo_lag_is_read_off_the_actuators() -> None:
    sim = load_simulation(str(PANDA_PAIR))
    m = sim.model
    arm = sim.index.hand("left_hand").arm_actuators
    kp, kv = -m.actuator_biasprm[arm, 1], -m.actuator_biasprm[arm, 2]
    dofs = m.jnt_dofadr[m.actuator_trnid[arm, 0]]
    assert _servo_lag(m)[arm] == pytest.approx((kv + m.dof_damping[dofs]) / kp)
    assert 0.09 < float(np.min(_servo_lag(m)[arm])) < 0.11  # kv/kp 0.1 s
    assert not _servo_lag(m)[sim.index.hand("left_hand").actuators].any()  # the fingers


def test_a_moving_target_is_led_by_the_servo_lag() -> None:
    without, led = _worst_lag(False), _worst_lag(True)
    assert without > 0.08, without  # 0.1 s behind a 1 rad/s target
    assert led < without / 5, (led, without)
