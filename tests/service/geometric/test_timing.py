"""Time parametrisation: limits hold on the samples, the samples stay on the path."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from baton.schemas.cartesian import JointTrajectory
from baton.service.geometric.motion import JointPath
from baton.service.geometric.ompl_motion import OmplRRTConnect
from baton.service.geometric.timing import TimedTrajectory, time_parametrize
from tests.service.geometric.toy_problems import zigzag

DT = 0.02


def assert_within_limits(
    trajectory: TimedTrajectory, vmax: np.ndarray, amax: np.ndarray, dt: float = DT
) -> None:
    q = trajectory.positions
    velocity = np.diff(q, axis=0) / dt
    acceleration = np.diff(q, n=2, axis=0) / dt**2
    assert np.all(np.abs(velocity) <= vmax * (1 + 1e-9) + 1e-12)
    assert np.all(np.abs(acceleration) <= amax * (1 + 1e-6) + 1e-9)
    assert np.all(np.abs(trajectory.velocities) <= vmax * (1 + 1e-9))


def distance_to_polyline(q: np.ndarray, waypoints: np.ndarray) -> float:
    best = math.inf
    for a, b in itertools.pairwise(waypoints):
        d = b - a
        u = 0.0 if not d.any() else float(np.clip((q - a) @ d / (d @ d), 0.0, 1.0))
        best = min(best, float(np.linalg.norm(a + u * d - q)))
    return best


@pytest.mark.parametrize("seed", range(12))
def test_random_paths_keep_limits_and_endpoints(seed: int) -> None:
    rng = np.random.default_rng(seed)
    dof = int(rng.integers(1, 15))
    waypoints = rng.uniform(-2.0, 2.0, size=(int(rng.integers(2, 7)), dof))
    vmax = rng.uniform(0.3, 2.0, size=dof)
    amax = rng.uniform(0.5, 5.0, size=dof)
    trajectory = time_parametrize(JointPath(waypoints), vmax, amax, DT)
    assert_within_limits(trajectory, vmax, amax)
    np.testing.assert_array_equal(trajectory.positions[0], waypoints[0])
    np.testing.assert_array_equal(trajectory.positions[-1], waypoints[-1])
    np.testing.assert_allclose(trajectory.times, np.arange(trajectory.times.size) * DT)
    np.testing.assert_array_equal(trajectory.velocities[[0, -1]], 0.0)
    for waypoint in waypoints:  # it stops on every corner, exactly
        assert np.any(np.all(trajectory.positions == waypoint, axis=1))
    for q in trajectory.positions:
        assert distance_to_polyline(q, waypoints) < 1e-9


def test_single_segment_is_close_to_time_optimal() -> None:
    # one joint, 2 rad, vmax 1, amax 2: 0.5 s ramps and 1.5 s cruise -> 2.5 s minimum
    trajectory = time_parametrize(np.array([[0.0], [2.0]]), 1.0, 2.0, DT)
    assert 2.5 - 1e-9 <= trajectory.duration <= 2.5 + DT + 1e-9
    assert_within_limits(trajectory, np.array([1.0]), np.array([2.0]))
    # short move: triangle profile, 0.1 rad with amax 2 -> 2 * sqrt(0.1 / 2) s
    short = time_parametrize(np.array([[0.0], [0.1]]), 1.0, 2.0, DT)
    assert 2 * math.sqrt(0.05) - 1e-9 <= short.duration <= 2 * math.sqrt(0.05) + DT + 1e-9


def test_slowest_joint_sets_the_pace() -> None:
    vmax = np.array([1.0, 0.1])
    trajectory = time_parametrize(np.array([[0.0, 0.0], [1.0, 1.0]]), vmax, 10.0, DT)
    assert trajectory.duration >= 10.0
    assert np.max(np.abs(np.diff(trajectory.positions[:, 1]))) / DT <= 0.1 + 1e-12
    assert_within_limits(trajectory, vmax, np.array([10.0, 10.0]))


def test_collinear_waypoints_do_not_stop() -> None:
    straight = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]])
    through = time_parametrize(straight, 1.0, 1.0, DT)
    direct = time_parametrize(straight[[0, 2]], 1.0, 1.0, DT)
    assert through.duration == direct.duration
    bent = time_parametrize(np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]), 1.0, 1.0, DT)
    middle = int(np.flatnonzero(np.all(bent.positions == [1.0, 1.0], axis=1))[0])
    np.testing.assert_array_equal(bent.velocities[middle], 0.0)


def test_repeated_and_single_waypoints() -> None:
    single = time_parametrize(np.array([[0.5, -0.5]]), 1.0, 1.0, DT)
    assert single.times.tolist() == [0.0]
    repeated = time_parametrize(np.array([[0.0, 0.0], [0.0, 0.0], [1.0, 0.0]]), 1.0, 1.0, DT)
    assert_within_limits(repeated, np.ones(2), np.ones(2))
    np.testing.assert_array_equal(repeated.positions[-1], [1.0, 0.0])


def test_planned_path_to_wire_trajectory() -> None:
    problem = zigzag(7)
    path = OmplRRTConnect().plan(
        problem.start,
        problem.goal,
        lower=problem.lower,
        upper=problem.upper,
        is_valid=problem.is_valid,
        seed=2,
        time_budget_s=10.0,
    )
    vmax, amax = np.full(7, 1.5), np.full(7, 3.0)
    trajectory = time_parametrize(path, vmax, amax, DT)
    assert_within_limits(trajectory, vmax, amax)
    assert all(problem.is_valid(q) for q in trajectory.positions)
    wire = trajectory.to_joint_trajectory([f"j{k}" for k in range(7)])
    assert isinstance(wire, JointTrajectory)
    assert wire.positions[-1] == problem.goal.tolist()
    assert wire.duration == pytest.approx(trajectory.duration)
    with pytest.raises(ValueError, match="6 joint names"):
        trajectory.to_joint_trajectory([f"j{k}" for k in range(6)])


@pytest.mark.parametrize(
    ("vmax", "amax", "dt"),
    [(0.0, 1.0, DT), (1.0, -1.0, DT), (np.ones(3), 1.0, DT), (1.0, 1.0, 0.0), (math.inf, 1, DT)],
)
def test_bad_limits_are_rejected(vmax: object, amax: object, dt: float) -> None:
    with pytest.raises(ValueError):
        time_parametrize(np.array([[0.0, 0.0], [1.0, 1.0]]), vmax, amax, dt)  # type: ignore[arg-type]
