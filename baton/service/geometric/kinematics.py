"""Inverse and forward kinematics of the scene's hands, with mink on the scene's own MJCF.

``IKSolver.solve({"right_hand": T_world_site}, rng)`` moves only the joints of the hands
named in the targets (one arm, or two arms at once for a handoff); every other degree of
freedom (the other arm, fingers, objects) keeps its value: each step is mink's QP (its frame
tasks, solved with daqp) posed over those arms' joints alone (``IKSolver._step``). Solutions
are checked for accuracy and joint limits, and optionally by a validity callback (the
collision checker); failures raise ``IKFailure`` after a bounded number of iterations.

A solver holds only read-only state (model, joint groups, limits), so one solver may serve
several threads; every call builds its own mink ``Configuration``.
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import daqp
import mink
import mujoco
import numpy as np

from baton.scenes.loader import Scene
from baton.schemas.errors import IKFailure
from baton.transforms import Transform

logger = logging.getLogger(__name__)

QposValidity = Callable[[np.ndarray], bool]

_LIMIT_GAIN = 0.95
"""How far towards a joint limit one step may go (mink's ``ConfigurationLimit`` default)."""


@dataclass(frozen=True)
class IKSolution:
    """Joint values that put the hands' sites on their targets."""

    joint_names: tuple[str, ...]
    positions: tuple[float, ...]
    qpos: np.ndarray = field(repr=False, compare=False)
    """The full MuJoCo ``qpos`` (frozen joints as given by the caller)."""
    position_error: float
    """Worst site position error over the targets, metres."""
    rotation_error: float
    """Worst site orientation error over the targets, radians."""
    iterations: int
    seeds_tried: int

    def joints(self) -> dict[str, float]:
        return dict(zip(self.joint_names, self.positions, strict=True))


@dataclass(frozen=True)
class IKSettings:
    position_tolerance: float = 1e-3
    """Accepted site position error, metres."""
    rotation_tolerance: float = 1e-2
    """Accepted site orientation error, radians."""
    convergence_factor: float = 0.1
    """Iterate until the error is below this fraction of the tolerances."""
    max_iterations: int = 60
    """Per seed."""
    seeds: int = 8
    """Attempts per solve: the given configuration first, then ``near_seeds`` random ones
    around it, then uniform random ones."""
    near_seeds: int = 3
    """Seeds drawn around the given configuration (normal, 0.4 rad more spread each) before
    uniform ones: a solution near the arm's configuration makes a short motion, where a
    uniform seed lands on any branch (an expert review found a 6.8 cm carry flipping the
    elbow, the hand travelling 4.2 m)."""
    max_step: float = 0.6
    """Largest joint change per iteration, radians."""
    damping: float = 1e-4
    lm_damping: float = 0.1
    stall_iterations: int = 8
    """Give a seed up when its error has not halved in this many iterations."""
    limit_margin: float = 0.02
    """Radians (metres for a slide) a solution keeps from a joint's limits (at most a tenth
    of its range): a joint commanded at its limit faults a real controller at its software
    limit, and tracking error takes it into the stop (an expert review found 12 of 118 plans
    holding a joint exactly at its limit)."""


@dataclass(frozen=True)
class _ArmGroup:
    joint_names: tuple[str, ...]
    qpos_indices: np.ndarray
    dof_indices: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    limit_lower: np.ndarray
    """Joint range of the step's position limit (-inf where a joint is unlimited)."""
    limit_upper: np.ndarray


class IKSolver:
    """mink IK for one or several hands of a scene."""

    def __init__(self, scene: Scene, settings: IKSettings | None = None) -> None:
        self.scene = scene
        self.model = scene.model
        self.index = scene.index
        self.settings = settings or IKSettings()
        self._sites = {hand: b.site for hand, b in scene.binding.hands.items()}
        self._site_ids = {hand: h.site for hand, h in self.index.hands.items()}
        self._arms = {hand: self._arm_group((hand,)) for hand in self._sites}
        self._local = threading.local()
        self._groups: dict[tuple[str, ...], _ArmGroup] = {}
        hands = sorted(self._sites)
        for i, a in enumerate(hands):
            self._groups[(a,)] = self._arms[a]
            for b in hands[i + 1 :]:
                self._groups[(a, b)] = self._arm_group((a, b))
        self._range_lower, self._range_upper = self.index.qpos_ranges()

    # ------------------------------------------------------------ set-up
    def _arm_group(self, hands: tuple[str, ...]) -> _ArmGroup:
        arms = [self.index.hand(hand) for hand in hands]
        names = tuple(j for arm in arms for j in arm.arm_joints)
        limited = np.array([bool(self.model.jnt_limited[self.model.joint(j).id]) for j in names])
        lower = np.concatenate([arm.lower for arm in arms])
        upper = np.concatenate([arm.upper for arm in arms])
        margin = np.minimum(self.settings.limit_margin, 0.1 * (upper - lower))
        return _ArmGroup(
            joint_names=names,
            qpos_indices=np.concatenate([arm.arm_qpos for arm in arms]),
            dof_indices=np.concatenate([arm.arm_dofs for arm in arms]),
            lower=lower,
            upper=upper,
            limit_lower=np.where(limited, lower + margin, -np.inf),
            limit_upper=np.where(limited, upper - margin, np.inf),
        )

    def arm_joints(self, hand: str) -> tuple[str, ...]:
        return self._group(hand).joint_names

    def _group(self, hand: str) -> _ArmGroup:
        if hand not in self._arms:
            raise IKFailure(
                f"scene {self.scene.name!r} has no hand {hand!r}; hands: {', '.join(sorted(self._arms))}"
            )
        return self._arms[hand]

    # ------------------------------------------------------------ forward kinematics
    def forward(self, qpos: np.ndarray) -> dict[str, Transform]:
        """World poses of every hand's site (T_world_site) at ``qpos``."""
        data = mujoco.MjData(self.model)
        data.qpos[:] = qpos
        mujoco.mj_kinematics(self.model, data)
        return {hand: self._site_transform(data, hand) for hand in self._sites}

    def _site_transform(self, data: mujoco.MjData, hand: str) -> Transform:
        sid = self._site_ids[hand]
        return Transform.from_matrix(data.site_xmat[sid].reshape(3, 3), data.site_xpos[sid])

    # ------------------------------------------------------------ inverse kinematics
    def solve(
        self,
        targets: Mapping[str, Transform],
        rng: np.random.Generator,
        *,
        qpos: np.ndarray | None = None,
        seeds: int | None = None,
        is_valid: QposValidity | None = None,
    ) -> IKSolution:
        """Joint values of the targets' hands putting each site at its ``T_world_site``.

        ``qpos`` (full MuJoCo qpos, default: home) fixes every other joint and is the first
        seed; then ``near_seeds`` around it, then seeds drawn uniformly within the joint
        limits (all from ``rng``).
        ``is_valid(qpos)`` (e.g. collision-free) must accept a solution. Raises IKFailure.
        """
        if not targets:
            raise IKFailure("IK needs at least one hand target")
        for hand in targets:
            self._group(hand)
        key = tuple(sorted(targets))
        group = self._groups.get(key) or self._arm_group(key)
        base = self.index.home_qpos.copy() if qpos is None else np.array(qpos, dtype=float)
        if base.shape != (self.model.nq,):
            raise IKFailure(f"qpos has shape {base.shape}, expected ({self.model.nq},)")
        base = np.clip(base, self._range_lower, self._range_upper)
        n_seeds = self.settings.seeds if seeds is None else seeds

        start = time.perf_counter()
        configuration = self._configuration()
        tasks = []
        for hand in key:
            task = mink.FrameTask(
                self._sites[hand],
                "site",
                position_cost=1.0,
                orientation_cost=1.0,
                lm_damping=self.settings.lm_damping,
            )
            t = targets[hand]
            task.set_target(
                mink.SE3.from_rotation_and_translation(mink.SO3(t.quaternion), t.position)
            )
            tasks.append(task)
        target_list = [targets[h] for h in key]

        best = (np.inf, np.inf)
        iterations = 0
        rejected = 0
        inner_lower = np.maximum(group.lower, group.limit_lower)
        inner_upper = np.minimum(group.upper, group.limit_upper)
        for seed_index in range(max(1, n_seeds)):
            q = base.copy()
            if 0 < seed_index <= self.settings.near_seeds:
                around = base[group.qpos_indices]
                spread = 0.4 * seed_index
                q[group.qpos_indices] = np.clip(
                    around + rng.normal(0.0, spread, around.shape), inner_lower, inner_upper
                )
            elif seed_index > 0:
                q[group.qpos_indices] = rng.uniform(inner_lower, inner_upper)
            else:  # a seed at a limit (a joint the robot holds there) starts the margin inside
                q[group.qpos_indices] = np.clip(q[group.qpos_indices], inner_lower, inner_upper)
            configuration.update(q)
            result = self._descend(configuration, tasks, group, key, target_list)
            iterations += result[2]
            pos_err, rot_err = result[0], result[1]
            if (pos_err, rot_err) < best:
                best = (pos_err, rot_err)
            if (
                pos_err > self.settings.position_tolerance
                or rot_err > self.settings.rotation_tolerance
            ):
                continue
            solved = configuration.q.copy()
            values = solved[group.qpos_indices]
            if np.any(values < inner_lower - 1e-9) or np.any(values > inner_upper + 1e-9):
                continue
            if is_valid is not None and not is_valid(solved):
                rejected += 1
                continue
            logger.debug(
                "IK %s solved: seed %d, %d iterations, %.2f ms",
                key,
                seed_index,
                iterations,
                1e3 * (time.perf_counter() - start),
            )
            return IKSolution(
                joint_names=group.joint_names,
                positions=tuple(float(v) for v in values),
                qpos=solved,
                position_error=pos_err,
                rotation_error=rot_err,
                iterations=iterations,
                seeds_tried=seed_index + 1,
            )
        reason = "collision" if rejected else "unreachable"
        raise IKFailure(
            f"no IK solution for {', '.join(key)} after {max(1, n_seeds)} seeds "
            f"({iterations} iterations): best error {best[0] * 1e3:.1f} mm / {best[1]:.3f} rad"
            + (f", {rejected} accurate solutions in collision" if rejected else ""),
            details={
                "end_effectors": list(key),
                "reason": reason,
                "position_error": best[0],
                "rotation_error": best[1],
                "rejected_invalid": rejected,
                "iterations": iterations,
                "seeds": max(1, n_seeds),
            },
        )

    def _configuration(self) -> mink.Configuration:
        """This thread's mink configuration (its MjData is scratch space)."""
        configuration: mink.Configuration | None = getattr(self._local, "configuration", None)
        if configuration is None:
            configuration = mink.Configuration(self.model)
            self._local.configuration = configuration
        return configuration

    def _step(
        self, configuration: mink.Configuration, tasks: list[mink.FrameTask], group: _ArmGroup
    ) -> np.ndarray | None:
        """One step of differential IK over the group's joints only, or None if the QP has
        no solution.

        The QP is mink's (``mink.solve_ik`` with the hands' frame tasks, damping, a
        configuration limit and a velocity limit of ``max_step`` on every arm joint, dt 1)
        with every other degree of freedom frozen, but posed over the free joints alone:
        the frozen ones are eliminated rather than held by equality constraints, and the
        limits, which bound one joint each, are the QP's bounds. Same minimiser; a QP of
        7 or 14 variables instead of the model's ``nv`` with ``nv`` minus that equalities
        (measured: about half of mink's time per step)."""
        s = self.settings
        dofs = group.dof_indices
        weighted, errors, mu = [], [], 0.0
        for task in tasks:
            jacobian, error, task_mu = task.compute_qp_residual(configuration)
            weighted.append(jacobian[:, dofs])
            errors.append(error)
            mu += task_mu
        w = weighted[0] if len(weighted) == 1 else np.vstack(weighted)
        e = errors[0] if len(errors) == 1 else np.concatenate(errors)
        n = len(dofs)
        hessian = w.T @ w
        hessian.flat[:: n + 1] += s.damping + mu
        gradient = -(e @ w)
        q = configuration.q[group.qpos_indices]
        gain = _LIMIT_GAIN
        upper = np.minimum(gain * (group.limit_upper - q), s.max_step)
        lower = np.maximum(gain * (group.limit_lower - q), -s.max_step)
        # daqp writes into its arguments (the sense array holds the active set): fresh ones
        x, _cost, exitflag, _info = daqp.solve(
            hessian, gradient, np.zeros((0, n)), upper, lower, np.zeros(n, dtype=np.intc)
        )
        if exitflag <= 0:
            return None
        velocity = np.zeros(self.model.nv)
        velocity[dofs] = x
        return velocity

    def _errors(
        self, data: mujoco.MjData, hands: tuple[str, ...], targets: list[Transform]
    ) -> tuple[float, float]:
        pos, rot = 0.0, 0.0
        quat = np.zeros(4)
        for hand, target in zip(hands, targets, strict=True):
            sid = self._site_ids[hand]
            pos = max(pos, float(np.linalg.norm(data.site_xpos[sid] - target.position)))
            mujoco.mju_mat2Quat(quat, data.site_xmat[sid])
            dot = min(1.0, abs(float(quat @ target.quaternion)))
            rot = max(rot, 2.0 * math.acos(dot))
        return pos, rot

    def _descend(
        self,
        configuration: mink.Configuration,
        tasks: list[mink.FrameTask],
        group: _ArmGroup,
        hands: tuple[str, ...],
        targets: list[Transform],
    ) -> tuple[float, float, int]:
        s = self.settings
        goal_pos = s.position_tolerance * s.convergence_factor
        goal_rot = s.rotation_tolerance * s.convergence_factor
        pos_err, rot_err = self._errors(configuration.data, hands, targets)
        history: list[float] = []
        for it in range(s.max_iterations):
            if pos_err <= goal_pos and rot_err <= goal_rot:
                return pos_err, rot_err, it
            score = pos_err / s.position_tolerance + rot_err / s.rotation_tolerance
            history.append(score)
            if len(history) > s.stall_iterations and score > 0.5 * history[-1 - s.stall_iterations]:
                return pos_err, rot_err, it
            velocity = self._step(configuration, tasks, group)
            if velocity is None:
                return pos_err, rot_err, it
            configuration.integrate_inplace(velocity, 1.0)
            pos_err, rot_err = self._errors(configuration.data, hands, targets)
        return pos_err, rot_err, s.max_iterations
