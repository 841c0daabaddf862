"""Forward kinematics of an MJCF scene for drawing it: geometry, body poses, frame paths.

The viewer never simulates; it opens the same MJCF the planner and the executor use, sets
joint positions it was told about and reads the world poses of bodies and frames back.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Literal

import mujoco
import numpy as np
from numpy.typing import NDArray

from baton.scenes.index import SceneIndex
from baton.schemas.errors import SceneError
from baton.schemas.scene import HandBinding

if TYPE_CHECKING:
    from baton.scenes.loader import Scene

log = logging.getLogger(__name__)

GeomKind = Literal["plane", "sphere", "capsule", "ellipsoid", "cylinder", "box", "mesh"]

_GEOM_KINDS: dict[int, GeomKind] = {
    int(mujoco.mjtGeom.mjGEOM_PLANE): "plane",
    int(mujoco.mjtGeom.mjGEOM_SPHERE): "sphere",
    int(mujoco.mjtGeom.mjGEOM_CAPSULE): "capsule",
    int(mujoco.mjtGeom.mjGEOM_ELLIPSOID): "ellipsoid",
    int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder",
    int(mujoco.mjtGeom.mjGEOM_BOX): "box",
    int(mujoco.mjtGeom.mjGEOM_MESH): "mesh",
}


@dataclass(frozen=True)
class GeomSpec:
    """One drawable geom, in the frame of the body it belongs to.

    ``size`` is MuJoCo's: half-extents for a box, (radius, half-length) for a capsule or a
    cylinder, the radius for a sphere, half-extents of a plane in x and y.
    """

    name: str
    body: str
    kind: GeomKind
    size: tuple[float, float, float]
    pos_in_body: tuple[float, float, float]
    quat_wxyz_in_body: tuple[float, float, float, float]
    rgba: tuple[float, float, float, float]
    mesh_vertices: NDArray[np.float32] | None = field(default=None, compare=False)
    mesh_faces: NDArray[np.int32] | None = field(default=None, compare=False)


@dataclass(frozen=True)
class BodyPoses:
    """World poses of bodies over ``n`` configurations: ``positions[k, b]``, ``quats_wxyz[k, b]``."""

    bodies: tuple[str, ...]
    positions: NDArray[np.float64]
    quats_wxyz: NDArray[np.float64]


@dataclass(frozen=True)
class FrameRef:
    """A named MJCF frame: a site or a body."""

    kind: Literal["site", "body"]
    name: str


def _name(model: mujoco.MjModel, obj: mujoco.mjtObj, index: int, fallback: str) -> str:
    name = mujoco.mj_id2name(model, obj, index)
    return name if name else f"{fallback}{index}"


class SceneModel:
    """An MJCF model opened for forward kinematics.

    ``object_bodies`` maps database object ids to MJCF body names; an object id without an
    entry is looked up as a body of that name. Bodies moved by a free joint are objects, not
    robot links; every other body whose pose depends on a joint is a moving robot link.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        *,
        name: str,
        object_bodies: Mapping[str, str] | None = None,
        end_effector_frames: Mapping[str, FrameRef] | None = None,
        index: SceneIndex | None = None,
    ) -> None:
        self.model = model
        self.data = mujoco.MjData(model)
        self.name = name
        self.index = index if index is not None else SceneIndex(model, name=name)
        """Every address into the model; a bound scene's home keyframe is the reference pose."""
        self._object_bodies = dict(object_bodies or {})
        self._end_effector_frames = dict(end_effector_frames or {})
        self.body_names: tuple[str, ...] = self.index.body_names
        self._body_index = {n: i for i, n in enumerate(self.body_names)}
        self.free_bodies: tuple[str, ...] = tuple(
            self.body_names[b] for b in self.index.free_bodies()
        )
        self.moving_bodies: tuple[str, ...] = tuple(
            self.body_names[b] for b in self.index.robot_bodies()
        )
        carried = self.index.free_subtrees()
        self.fixed_bodies: tuple[str, ...] = tuple(
            n
            for i, n in enumerate(self.body_names)
            if i > 0 and n not in self.moving_bodies and i not in carried
        )
        mujoco.mj_kinematics(self.model, self.data)

    @classmethod
    def from_path(
        cls,
        path: Path,
        *,
        object_bodies: Mapping[str, str] | None = None,
        end_effector_frames: Mapping[str, FrameRef] | None = None,
    ) -> SceneModel:
        from baton.scenes.resolve import parse_mjcf  # included files' assets resolved as a scene's

        try:
            model = parse_mjcf(path).compile()
        except (ValueError, FileNotFoundError) as exc:
            raise SceneError(f"cannot load MJCF scene {str(path)!r}: {exc}") from exc
        except SceneError as exc:
            raise SceneError(f"cannot load MJCF scene {str(path)!r}: {exc.message}") from exc
        return cls(
            model,
            name=path.parent.name if path.name == "scene.xml" else path.stem,
            object_bodies=object_bodies,
            end_effector_frames=end_effector_frames,
        )

    @classmethod
    def from_scene(cls, scene: Scene) -> SceneModel:
        """A loaded scene with its binding: end-effectors at their sites, objects at their
        bodies, the home keyframe as the reference pose."""
        frames: dict[str, FrameRef] = {}
        for ee, binding in scene.binding.end_effectors.items():
            if isinstance(binding, HandBinding):
                frames[ee] = FrameRef("site", binding.site)
            else:
                frames[ee] = FrameRef("site", binding.frame_site)
        return cls(
            scene.model,
            name=scene.name,
            object_bodies={o: b.body for o, b in scene.binding.objects.items()},
            end_effector_frames=frames,
            index=scene.index,
        )

    # ------------------------------------------------------------------ structure
    @property
    def joint_names(self) -> tuple[str, ...]:
        """The one-degree-of-freedom joints (hinge, slide), the ones plans and states name."""
        return self.index.joint_names

    def object_body(self, object_id: str) -> str | None:
        """The MJCF body of a database object, or None when the scene does not have it."""
        body = self._object_bodies.get(object_id, object_id)
        return body if body in self._body_index else None

    def end_effector_frame(self, end_effector: str) -> FrameRef | None:
        """The MJCF frame of an end-effector: from the binding, else a site or body of that name."""
        ref = self._end_effector_frames.get(end_effector)
        if ref is not None:
            return ref
        if mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, end_effector) >= 0:
            return FrameRef("site", end_effector)
        if end_effector in self._body_index:
            return FrameRef("body", end_effector)
        return None

    def geoms(self, bodies: Iterable[str] | None = None) -> list[GeomSpec]:
        """Drawable geoms (fully transparent ones are skipped), optionally of some bodies only."""
        wanted = None if bodies is None else {self._body_index[b] for b in bodies}
        model = self.model
        out: list[GeomSpec] = []
        for g in range(model.ngeom):
            body = int(model.geom_bodyid[g])
            if wanted is not None and body not in wanted:
                continue
            kind = _GEOM_KINDS.get(int(model.geom_type[g]))
            if kind is None:
                log.debug("geom %d of type %d is not drawn", g, int(model.geom_type[g]))
                continue
            rgba = model.geom_rgba[g]
            mat = int(model.geom_matid[g])
            if mat >= 0:
                rgba = model.mat_rgba[mat]
            if float(rgba[3]) <= 0.0:
                continue
            vertices = faces = None
            if kind == "mesh":
                mesh = int(model.geom_dataid[g])
                v0, nv = int(model.mesh_vertadr[mesh]), int(model.mesh_vertnum[mesh])
                f0, nf = int(model.mesh_faceadr[mesh]), int(model.mesh_facenum[mesh])
                vertices = np.asarray(model.mesh_vert[v0 : v0 + nv], dtype=np.float32)
                faces = np.asarray(model.mesh_face[f0 : f0 + nf], dtype=np.int32)
            out.append(
                GeomSpec(
                    name=_name(model, mujoco.mjtObj.mjOBJ_GEOM, g, "geom"),
                    body=self.body_names[body],
                    kind=kind,
                    size=(
                        float(model.geom_size[g][0]),
                        float(model.geom_size[g][1]),
                        float(model.geom_size[g][2]),
                    ),
                    pos_in_body=tuple(float(x) for x in model.geom_pos[g]),  # type: ignore[arg-type]
                    quat_wxyz_in_body=tuple(float(x) for x in model.geom_quat[g]),  # type: ignore[arg-type]
                    rgba=tuple(float(x) for x in rgba),  # type: ignore[arg-type]
                    mesh_vertices=vertices,
                    mesh_faces=faces,
                )
            )
        return out

    # ------------------------------------------------------------------ kinematics
    def default_qpos(self) -> NDArray[np.float64]:
        """The reference pose (a copy): the home keyframe of a bound scene, else ``qpos0``."""
        return self.index.home_qpos.copy()

    def qpos_with(
        self, joints: Mapping[str, float], base: NDArray[np.float64] | None = None
    ) -> NDArray[np.float64]:
        """``base`` (default: the model's reference pose) with the named joints set; joints
        the model does not have are left out (drawn as far as known)."""
        return self.index.qpos_with(joints, base, ignore_unknown=True)

    def qpos_columns(self, joint_names: Sequence[str]) -> tuple[list[int], list[int]]:
        """For ``joint_names``: (indices of those the model has, their qpos addresses)."""
        cols = [i for i, name in enumerate(joint_names) if self.index.has_joint(name)]
        return cols, [self.index.qpos_address(joint_names[i]) for i in cols]

    def unknown_joints(self, joint_names: Iterable[str]) -> list[str]:
        return self.index.unknown_joints(joint_names)

    def trajectory_qpos(
        self,
        joint_names: Sequence[str],
        positions: NDArray[np.float64] | Sequence[Sequence[float]],
        base: NDArray[np.float64] | None = None,
    ) -> NDArray[np.float64]:
        """One qpos row per waypoint: ``base`` with the trajectory's joints set."""
        values = np.asarray(positions, dtype=np.float64).reshape(len(positions), len(joint_names))
        qpos = np.tile(self.default_qpos() if base is None else base, (len(values), 1))
        cols, adrs = self.qpos_columns(joint_names)
        if cols:
            qpos[:, adrs] = values[:, cols]
        return qpos

    def body_poses(self, qpos_rows: NDArray[np.float64], bodies: Sequence[str]) -> BodyPoses:
        """World poses of ``bodies`` for each qpos row."""
        index = [self._body_index[b] for b in bodies]
        n = len(qpos_rows)
        positions = np.empty((n, len(index), 3))
        quats = np.empty((n, len(index), 4))
        for k in range(n):
            self.data.qpos[:] = qpos_rows[k]
            mujoco.mj_kinematics(self.model, self.data)
            positions[k] = self.data.xpos[index]
            quats[k] = self.data.xquat[index]
        return BodyPoses(tuple(bodies), positions, quats)

    def frame_positions(
        self, qpos_rows: NDArray[np.float64], frame: FrameRef
    ) -> NDArray[np.float64]:
        """World positions of one frame for each qpos row, shape (n, 3)."""
        if frame.kind == "site":
            i = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_SITE, frame.name)
        else:
            i = mujoco.mj_name2id(self.model, mujoco.mjtObj.mjOBJ_BODY, frame.name)
        if i < 0:
            raise SceneError(f"scene {self.name!r} has no {frame.kind} {frame.name!r}")
        out = np.empty((len(qpos_rows), 3))
        for k in range(len(qpos_rows)):
            self.data.qpos[:] = qpos_rows[k]
            mujoco.mj_kinematics(self.model, self.data)
            out[k] = self.data.site_xpos[i] if frame.kind == "site" else self.data.xpos[i]
        return out
