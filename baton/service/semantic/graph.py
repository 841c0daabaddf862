"""The semantic state graph of one object (paper Sec. IV-A), held as arrays.

A node is a state S(e, g, w) for every grasp g of the object on end-effector e and every
workspace w that e reaches. Arcs:

* ``move``: (e, g, w_i) -> (e, g, w_j) for adjacent w_i, w_j both reached by a movable e;
* ``transition``: (e_i, g_k, w) -> (e_j, g_l, w) for an allowed transition g_k -> g_l when
  both e_i and e_j reach w.

Nodes and arcs are numpy arrays (no Python object per arc), built with vectorised index
arithmetic, so a database of tens of thousands of states builds in milliseconds. Arc
weights depend on a :class:`~baton.schemas.wire.CostModel` and are computed on demand.
"""

from __future__ import annotations

import threading
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

import numpy as np
import numpy.typing as npt
import scipy.sparse as sp

from baton.schemas.common import State
from baton.schemas.database import Database
from baton.schemas.errors import UnknownObject, UnknownState
from baton.schemas.graph import GraphArc, GraphInfo, GraphNode
from baton.schemas.wire import CostModel

MOVE: int = 0
TRANSITION: int = 1
ArcKind = Literal["move", "transition"]
_KIND_NAMES: tuple[ArcKind, ArcKind] = ("move", "transition")

IntArray = npt.NDArray[np.int32]
FloatArray = npt.NDArray[np.float64]


def _known(ids: list[str]) -> str:
    shown = ", ".join(ids[:12]) + (", ..." if len(ids) > 12 else "")
    return shown or "(none)"


@dataclass(frozen=True, eq=False)
class Weighted:
    """Arc weights under one cost model, as an array and as a CSR adjacency matrix."""

    weights: FloatArray
    matrix: sp.csr_matrix

    @cached_property
    def adjacency(self) -> tuple[list[int], list[int], list[float]]:
        """CSR arrays as Python lists (indptr, targets, weights), for small-graph search."""
        m = self.matrix
        return m.indptr.tolist(), m.indices.tolist(), m.data.tolist()


@dataclass(frozen=True, eq=False)
class SemanticGraph:
    """The state graph of one object of a database."""

    object_id: str
    grasp_ids: list[str]
    """Grasps of this object, in database order; ``state_grasp`` indexes this list."""
    workspace_ids: list[str]
    end_effector_ids: list[str]
    end_effector_movable: npt.NDArray[np.bool_]
    grasp_end_effector: IntArray
    grasp_quality: FloatArray
    state_grasp: IntArray
    state_workspace: IntArray
    arc_source: IntArray
    arc_target: IntArray
    arc_kind: npt.NDArray[np.uint8]
    arc_extra_cost: FloatArray
    """A transition's own ``cost`` from the database (0 for moves)."""
    arc_target_quality: FloatArray
    """Quality of the receiving grasp (1 where not given, and for moves)."""
    _state_index: dict[tuple[str, str, str], int] = field(repr=False)
    _state_table: IntArray = field(repr=False)
    """``_state_table[grasp, workspace]`` is the node index, -1 where e does not reach w."""
    _weighted: dict[CostModel | None, Weighted] = field(default_factory=dict, repr=False)
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    # ------------------------------------------------------------------ build
    @classmethod
    def build(cls, db: Database, object_id: str) -> SemanticGraph:
        """Build the graph of ``object_id``; raises :class:`UnknownObject`."""
        object_ids = [o.id for o in db.objects]
        if object_id not in object_ids:
            raise UnknownObject(
                f"object {object_id!r} is not in database {db.name!r}; known: {_known(object_ids)}"
            )
        ee_ids = [e.id for e in db.end_effectors]
        ee_index = {eid: i for i, eid in enumerate(ee_ids)}
        ws_ids = [w.id for w in db.workspaces]
        ws_index = {wid: i for i, wid in enumerate(ws_ids)}
        n_ws = len(ws_ids)

        reach = np.zeros((len(ee_ids), n_ws), dtype=bool)
        for i, ee in enumerate(db.end_effectors):
            reach[i, [ws_index[w] for w in ee.workspaces]] = True
        movable = np.array([ee.movable for ee in db.end_effectors], dtype=bool)

        grasps = [g for g in db.grasps if g.object == object_id]
        grasp_ids = [g.id for g in grasps]
        grasp_index = {gid: i for i, gid in enumerate(grasp_ids)}
        grasp_ee = np.array([ee_index[g.end_effector] for g in grasps], dtype=np.int32)
        quality = np.array([1.0 if g.quality is None else g.quality for g in grasps])

        # Nodes: one per (grasp, reached workspace), grasp-major order.
        grasp_reach = reach[grasp_ee] if grasps else np.zeros((0, n_ws), dtype=bool)
        state_grasp, state_ws = np.nonzero(grasp_reach)
        table = np.full((len(grasps), n_ws), -1, dtype=np.int32)
        table[state_grasp, state_ws] = np.arange(state_grasp.size, dtype=np.int32)

        # Move arcs: every grasp of a movable end-effector, every adjacent pair, both ways.
        pairs: set[tuple[int, int]] = set()
        for ws in db.workspaces:
            for other in ws.adjacent:
                a, b = ws_index[ws.id], ws_index[other]
                pairs.add((a, b))
                pairs.add((b, a))
        adj = np.array(sorted(pairs), dtype=np.int32).reshape(-1, 2)
        movable_grasps = np.nonzero(movable[grasp_ee])[0] if grasps else np.zeros(0, np.int64)
        m_src = table[np.ix_(movable_grasps, adj[:, 0])].ravel()
        m_dst = table[np.ix_(movable_grasps, adj[:, 1])].ravel()
        keep = (m_src >= 0) & (m_dst >= 0)
        m_src, m_dst = m_src[keep], m_dst[keep]

        # Transition arcs: every allowed g_k -> g_l, in every workspace both reach.
        t_from, t_to, t_cost = [], [], []
        for g in grasps:
            for t in g.transitions:
                if t.to in grasp_index:
                    t_from.append(grasp_index[g.id])
                    t_to.append(grasp_index[t.to])
                    t_cost.append(t.cost)
        tf = np.array(t_from, dtype=np.int32)
        tt = np.array(t_to, dtype=np.int32)
        tc = np.array(t_cost, dtype=np.float64)
        s_src = table[tf] if tf.size else np.zeros((0, n_ws), np.int32)
        s_dst = table[tt] if tt.size else np.zeros((0, n_ws), np.int32)
        both = (s_src >= 0) & (s_dst >= 0)
        rows, _ = np.nonzero(both)
        x_src, x_dst = s_src[both], s_dst[both]

        arc_source = np.concatenate([m_src, x_src]).astype(np.int32)
        arc_target = np.concatenate([m_dst, x_dst]).astype(np.int32)
        arc_kind = np.concatenate(
            [np.full(m_src.size, MOVE, np.uint8), np.full(x_src.size, TRANSITION, np.uint8)]
        )
        arc_extra = np.concatenate([np.zeros(m_src.size), tc[rows]])
        arc_quality = np.concatenate([np.ones(m_src.size), quality[tt[rows]]])

        index = {
            (ee_ids[grasp_ee[g]], grasp_ids[g], ws_ids[w]): i
            for i, (g, w) in enumerate(zip(state_grasp.tolist(), state_ws.tolist(), strict=True))
        }
        return cls(
            object_id=object_id,
            grasp_ids=grasp_ids,
            workspace_ids=ws_ids,
            end_effector_ids=ee_ids,
            end_effector_movable=movable,
            grasp_end_effector=grasp_ee,
            grasp_quality=quality,
            state_grasp=state_grasp.astype(np.int32),
            state_workspace=state_ws.astype(np.int32),
            arc_source=arc_source,
            arc_target=arc_target,
            arc_kind=arc_kind,
            arc_extra_cost=arc_extra,
            arc_target_quality=arc_quality,
            _state_index=index,
            _state_table=table,
        )

    # ------------------------------------------------------------------ nodes
    @property
    def num_states(self) -> int:
        return int(self.state_grasp.size)

    @property
    def num_arcs(self) -> int:
        return int(self.arc_source.size)

    def state(self, node: int) -> State:
        return self.states[node]

    @cached_property
    def states(self) -> list[State]:
        """Node index -> state (built once; states are immutable)."""
        ee = self.grasp_end_effector[self.state_grasp].tolist()
        return [
            State.model_construct(
                end_effector=self.end_effector_ids[e],
                grasp=self.grasp_ids[g],
                workspace=self.workspace_ids[w],
            )
            for e, g, w in zip(
                ee, self.state_grasp.tolist(), self.state_workspace.tolist(), strict=True
            )
        ]

    def is_movable(self, node: int) -> bool:
        return self.movable[node]

    @cached_property
    def movable(self) -> list[bool]:
        """Node index -> whether its end-effector is movable."""
        return self.end_effector_movable[self.grasp_end_effector[self.state_grasp]].tolist()

    def index_of(self, state: State) -> int:
        """Node index of ``state``; raises :class:`UnknownState` saying what is wrong."""
        key = (state.end_effector, state.grasp, state.workspace)
        node = self._state_index.get(key)
        if node is not None:
            return node
        if state.end_effector not in self.end_effector_ids:
            raise UnknownState(
                f"state {state}: end-effector {state.end_effector!r} is not in the database; "
                f"known: {_known(self.end_effector_ids)}"
            )
        if state.grasp not in self.grasp_ids:
            raise UnknownState(
                f"state {state}: grasp {state.grasp!r} is not a grasp of object "
                f"{self.object_id!r}; known: {_known(self.grasp_ids)}"
            )
        if state.workspace not in self.workspace_ids:
            raise UnknownState(
                f"state {state}: workspace {state.workspace!r} is not in the database; "
                f"known: {_known(self.workspace_ids)}"
            )
        g = self.grasp_ids.index(state.grasp)
        owner = self.end_effector_ids[int(self.grasp_end_effector[g])]
        if owner != state.end_effector:
            raise UnknownState(
                f"state {state}: grasp {state.grasp!r} belongs to end-effector {owner!r}, "
                f"not {state.end_effector!r}"
            )
        reached = [self.workspace_ids[w] for w in np.nonzero(self._state_table[g] >= 0)[0].tolist()]
        raise UnknownState(
            f"state {state}: end-effector {owner!r} does not reach workspace "
            f"{state.workspace!r}; it reaches: {_known(reached)}"
        )

    def node_for(self, grasp: str, workspace: str) -> int:
        """Node of (the grasp's end-effector, grasp, workspace), -1 if not a state."""
        if grasp not in self.grasp_ids or workspace not in self.workspace_ids:
            return -1
        g = self.grasp_ids.index(grasp)
        return int(self._state_table[g, self.workspace_ids.index(workspace)])

    # ------------------------------------------------------------------ arcs
    def arcs(self) -> Iterator[tuple[int, int, ArcKind, float]]:
        """Every arc as (source, target, kind, default cost)."""
        weights = self.weights(None)
        for s, t, k, w in zip(
            self.arc_source.tolist(),
            self.arc_target.tolist(),
            self.arc_kind.tolist(),
            weights.tolist(),
            strict=True,
        ):
            yield s, t, _KIND_NAMES[k], w

    def weights(self, costs: CostModel | None) -> FloatArray:
        """Arc weights under ``costs`` (the contract's defaults when None)."""
        c = costs or CostModel()
        transition = c.transition + self.arc_extra_cost
        if c.quality_weight:
            transition = transition + c.quality_weight * (1.0 - self.arc_target_quality)
        return np.where(self.arc_kind == MOVE, c.move, transition)

    def weighted(self, costs: CostModel | None) -> Weighted:
        """Weights and adjacency under ``costs``, built once per cost model."""
        cached = self._weighted.get(costs)
        if cached is None:
            weights = self.weights(costs)
            cached = Weighted(weights=weights, matrix=self.matrix(weights))
            with self._lock:
                if len(self._weighted) > 32:
                    self._weighted.clear()
                self._weighted[costs] = cached
        return cached

    def matrix(
        self, weights: FloatArray, keep: npt.NDArray[np.bool_] | None = None
    ) -> sp.csr_matrix:
        """The weighted adjacency matrix, optionally with only the arcs where ``keep``."""
        src, dst = self.arc_source, self.arc_target
        if keep is not None:
            src, dst, weights = src[keep], dst[keep], weights[keep]
        n = self.num_states
        return sp.csr_matrix((weights, (src, dst)), shape=(n, n))

    def arc_mask(self, excluded: set[tuple[int, int]]) -> npt.NDArray[np.bool_] | None:
        """A keep-mask dropping the ``excluded`` (source, target) node pairs, or None."""
        if not excluded:
            return None
        n = np.int64(self.num_states)
        codes = self.arc_source.astype(np.int64) * n + self.arc_target
        drop = np.array([s * int(n) + t for s, t in excluded], dtype=np.int64)
        return ~np.isin(codes, drop)

    # ------------------------------------------------------------------ export
    def to_info(self, database_name: str) -> GraphInfo:
        nodes = [
            GraphNode(state=self.state(i), movable=self.is_movable(i))
            for i in range(self.num_states)
        ]
        arcs = [GraphArc(source=s, target=t, kind=k, cost=w) for s, t, k, w in self.arcs()]
        return GraphInfo(database=database_name, object=self.object_id, nodes=nodes, arcs=arcs)
