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
from scipy.sparse.csgraph import dijkstra

from baton.schemas.common import State
from baton.schemas.database import Database
from baton.schemas.errors import UnknownObject, UnknownState
from baton.schemas.graph import GraphArc, GraphInfo, GraphNode
from baton.schemas.known import did_you_mean, listed
from baton.schemas.wire import CostModel

MOVE: int = 0
TRANSITION: int = 1
ArcKind = Literal["move", "transition"]
_KIND_NAMES: tuple[ArcKind, ArcKind] = ("move", "transition")

IntArray = npt.NDArray[np.int32]
Int64Array = npt.NDArray[np.int64]
FloatArray = npt.NDArray[np.float64]

_CACHED_STATES = 65_536
"""Graphs with at most this many nodes keep a State object per node for :meth:`state`."""


def _known(ids: list[str], given: str | None = None) -> str:
    """``known: ...`` for an error, the names closest to ``given`` first."""
    hint = did_you_mean(given, ids) if given is not None else ""
    return hint + "known: " + (listed(ids) or "(none)")


@dataclass(frozen=True, eq=False)
class Weighted:
    """Arc weights under one cost model (in the graph's CSR arc order), with what search needs.

    ``class_arcs`` is the graph quotiented by (end-effector, workspace) under the same cost
    model (each quotient arc weighs the least of the arcs it stands for), transposed, so the
    distance from a quotient node to the target's is a lower bound of a state's remaining cost:
    the A* heuristic of :mod:`.search`.
    """

    weights: FloatArray
    indptr: npt.NDArray[np.int64]
    indices: IntArray
    class_arcs_transposed: sp.csr_matrix
    move_cost: float
    """The weight of every move arc."""
    min_transition: float
    """Least weight of a transition arc (0 when there is none): a lower bound of the cost of
    changing grasp."""
    grasp_arcs_transposed: sp.csr_matrix
    """The object's grasp transitions (grasp -> grasp, this cost model's weights), transposed."""
    _bounds: dict[int, FloatArray] = field(default_factory=dict, repr=False)
    _grasp_distances: dict[int, FloatArray] = field(default_factory=dict, repr=False)
    _workspace_bounds: dict[int, FloatArray] = field(default_factory=dict, repr=False)
    trees: dict[int, tuple[list[float], list[int], list[float]]] = field(
        default_factory=dict, repr=False
    )
    """Shortest-path trees by source (small graphs, no excluded arcs), kept by the search."""

    @cached_property
    def matrix(self) -> sp.csr_matrix:
        """The weighted adjacency matrix (shares the graph's arrays)."""
        n = self.indptr.size - 1
        return sp.csr_matrix((self.weights, self.indices, self.indptr), shape=(n, n), copy=False)

    @cached_property
    def adjacency(self) -> tuple[list[int], list[int], list[float]]:
        """CSR arrays as Python lists (indptr, targets, weights), for small-graph search."""
        return self.indptr.tolist(), self.indices.tolist(), self.weights.tolist()

    @cached_property
    def _class_table(self) -> FloatArray | None:
        """Every class's bound row at once, for quotients small enough (see _ALL_PAIRS_MAX)."""
        return _all_pairs(self.class_arcs_transposed)

    @cached_property
    def _grasp_table(self) -> FloatArray | None:
        """Every grasp's distance row at once, for grasp graphs small enough."""
        return _all_pairs(self.grasp_arcs_transposed)

    def class_bound(self, target_class: int) -> FloatArray:
        """Least cost from every (end-effector, workspace) class to ``target_class``."""
        table = self._class_table
        if table is not None:
            return table[target_class]
        bound = self._bounds.get(target_class)
        if bound is None:
            bound = np.asarray(
                dijkstra(self.class_arcs_transposed, directed=True, indices=target_class),
                dtype=np.float64,
            )
            if len(self._bounds) >= _MAX_CACHED_BOUNDS:
                self._bounds.clear()
            self._bounds[target_class] = bound
        return bound

    def workspace_bound(self, graph: SemanticGraph, target_workspace: int) -> FloatArray:
        """Least cost of the moves from every workspace to ``target_workspace`` (``graph``:
        the graph these weights are of): its adjacency hops times the move cost."""
        bound = self._workspace_bounds.get(target_workspace)
        if bound is None:
            hops = graph.workspace_hops(target_workspace)
            bound = hops * self.move_cost if self.move_cost else np.zeros_like(hops)
            bound.flags.writeable = False
            self._workspace_bounds[target_workspace] = bound
        return bound

    def grasp_distance(self, target_grasp: int) -> FloatArray:
        """Least total transition weight from every grasp to ``target_grasp``.

        A path's transition arcs take its grasp from the first to the last, so their weights
        add up to at least this (moves never change the grasp).
        """
        table = self._grasp_table
        if table is not None:
            return table[target_grasp]
        distance = self._grasp_distances.get(target_grasp)
        if distance is None:
            distance = np.asarray(
                dijkstra(self.grasp_arcs_transposed, directed=True, indices=target_grasp),
                dtype=np.float64,
            )
            if len(self._grasp_distances) >= _MAX_CACHED_BOUNDS:
                self._grasp_distances.clear()
            self._grasp_distances[target_grasp] = distance
        return distance


_MAX_CACHED_BOUNDS = 512

_ALL_PAIRS_MAX = 2048
"""Bound graphs with at most this many nodes get all their rows at once (<= 32 MB), the
first time a search needs one; larger ones compute rows on demand and keep the latest."""


def _all_pairs(transposed: sp.csr_matrix) -> FloatArray | None:
    if transposed.shape[0] > _ALL_PAIRS_MAX:
        return None
    return np.asarray(dijkstra(transposed, directed=True), dtype=np.float64)


@dataclass(frozen=True, eq=False)
class SemanticGraph:
    """The state graph of one object of a database.

    Arcs are stored once, in CSR order (sorted by source, then target): ``arc_indptr[v]`` to
    ``arc_indptr[v + 1]`` are the arcs leaving node v. A transition arc keeps the index of its
    database transition (``arc_transition``), whose cost and receiving grasp give its weight.
    """

    object_id: str
    grasp_ids: list[str]
    """Grasps of this object, in database order; ``state_grasp`` indexes this list."""
    workspace_ids: list[str]
    end_effector_ids: list[str]
    end_effector_movable: npt.NDArray[np.bool_]
    end_effector_reach: npt.NDArray[np.bool_]
    """``end_effector_reach[e, w]``: end-effector e reaches workspace w."""
    workspace_pairs: IntArray
    """Adjacent workspace pairs (both directions), shape (k, 2)."""
    grasp_end_effector: IntArray
    grasp_quality: FloatArray
    state_grasp: IntArray
    state_workspace: IntArray
    arc_indptr: npt.NDArray[np.int64]
    arc_source: IntArray
    arc_target: IntArray
    arc_kind: npt.NDArray[np.uint8]
    arc_transition: IntArray
    """Index into ``transition_*`` of a transition arc, -1 for a move."""
    transition_from: IntArray
    transition_to: IntArray
    transition_cost: FloatArray
    """A transition's own ``cost`` from the database."""
    _grasp_index: dict[str, int] = field(repr=False)
    _workspace_index: dict[str, int] = field(repr=False)
    _state_table: IntArray = field(repr=False)
    """``_state_table[grasp, workspace]`` is the node index, -1 where e does not reach w."""
    _weighted: dict[CostModel | None, Weighted] = field(default_factory=dict, repr=False)
    _hops: dict[int, FloatArray] = field(default_factory=dict, repr=False)
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    # ------------------------------------------------------------------ build
    @classmethod
    def build(cls, db: Database, object_id: str) -> SemanticGraph:
        """Build the graph of ``object_id``; raises :class:`UnknownObject`."""
        object_ids = [o.id for o in db.objects]
        if object_id not in object_ids:
            raise UnknownObject(
                f"object {object_id!r} is not in database {db.name!r}; "
                + _known(object_ids, object_id)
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
        n_states = int(state_grasp.size)
        table = np.full((len(grasps), n_ws), -1, dtype=np.int32)
        table[state_grasp, state_ws] = np.arange(n_states, dtype=np.int32)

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
        src_parts, dst_parts = [m_src[keep]], [m_dst[keep]]
        row_parts = [np.full(src_parts[0].size, -1, np.int32)]
        del m_src, m_dst, keep

        # Transition arcs: every allowed g_k -> g_l, in every workspace both reach. Grouped
        # by end-effector pair, so only real arcs are ever materialised.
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
        if tf.size:
            ee_pair = grasp_ee[tf].astype(np.int64) * len(ee_ids) + grasp_ee[tt]
            for code in np.unique(ee_pair).tolist():
                rows = np.nonzero(ee_pair == code)[0].astype(np.int32)
                common = np.nonzero(reach[code // len(ee_ids)] & reach[code % len(ee_ids)])[0]
                if not common.size:
                    continue
                src_parts.append(table[np.ix_(tf[rows], common)].ravel())
                dst_parts.append(table[np.ix_(tt[rows], common)].ravel())
                row_parts.append(np.repeat(rows, common.size))

        arc_source = np.concatenate(src_parts).astype(np.int32, copy=False)
        arc_target = np.concatenate(dst_parts).astype(np.int32, copy=False)
        arc_row = np.concatenate(row_parts).astype(np.int32, copy=False)
        del src_parts, dst_parts, row_parts
        # CSR order: by source, then target (the order scipy's CSR matrix has).
        order = np.argsort(arc_source.astype(np.int64) * max(n_states, 1) + arc_target)
        arc_source, arc_target, arc_row = arc_source[order], arc_target[order], arc_row[order]
        del order
        indptr = np.zeros(n_states + 1, dtype=np.int64)
        np.cumsum(np.bincount(arc_source, minlength=n_states), out=indptr[1:])
        arc_kind = np.where(arc_row < 0, MOVE, TRANSITION).astype(np.uint8)

        return cls(
            object_id=object_id,
            grasp_ids=grasp_ids,
            workspace_ids=ws_ids,
            end_effector_ids=ee_ids,
            end_effector_movable=movable,
            end_effector_reach=reach,
            workspace_pairs=adj,
            grasp_end_effector=grasp_ee,
            grasp_quality=quality,
            state_grasp=state_grasp.astype(np.int32),
            state_workspace=state_ws.astype(np.int32),
            arc_indptr=indptr,
            arc_source=arc_source,
            arc_target=arc_target,
            arc_kind=arc_kind,
            arc_transition=arc_row,
            transition_from=tf,
            transition_to=tt,
            transition_cost=tc,
            _grasp_index=grasp_index,
            _workspace_index=ws_index,
            _state_table=table,
        )

    # ------------------------------------------------------------------ nodes
    @property
    def num_states(self) -> int:
        return int(self.state_grasp.size)

    @property
    def num_arcs(self) -> int:
        return int(self.arc_target.size)

    def state(self, node: int) -> State:
        kept = self._kept_states
        if kept is not None:
            found = kept[node]
            if found is None:
                found = kept[node] = self._make_state(node)
            return found
        return self._make_state(node)

    def _make_state(self, node: int) -> State:
        g = int(self.state_grasp[node])
        return State.model_construct(
            end_effector=self.end_effector_ids[int(self.grasp_end_effector[g])],
            grasp=self.grasp_ids[g],
            workspace=self.workspace_ids[int(self.state_workspace[node])],
        )

    @cached_property
    def _kept_states(self) -> list[State | None] | None:
        """The states :meth:`state` made so far, for graphs small enough to keep them (each
        made on first use: a process that plans once makes a dozen, not every one), else
        None."""
        return [None] * self.num_states if self.num_states <= _CACHED_STATES else None

    @cached_property
    def _known_nodes(self) -> dict[tuple[str, str, str], int] | None:
        """(end-effector, grasp, workspace) -> node of the states :meth:`index_of` found so
        far (only states of the graph: at most one entry per node), for graphs small enough
        to keep them, else None: a dictionary look-up instead of two array reads."""
        return {} if self.num_states <= _CACHED_STATES else None

    @cached_property
    def states(self) -> list[State]:
        """Node index -> state, every node (built once on first use; states are immutable).

        Large graphs do not keep this list for :meth:`state` (it costs ~0.5 kB per node).
        """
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
        if self.num_states <= _CACHED_STATES:
            return self.movable[node]
        return bool(self.end_effector_movable[self.grasp_end_effector[self.state_grasp[node]]])

    @cached_property
    def movable(self) -> list[bool]:
        """Node index -> whether its end-effector is movable."""
        return self.end_effector_movable[self.grasp_end_effector[self.state_grasp]].tolist()

    @cached_property
    def node_class(self) -> IntArray:
        """Node index -> its (end-effector, workspace) class, ``e * n_workspaces + w``."""
        ee = self.grasp_end_effector[self.state_grasp].astype(np.int32)
        return ee * np.int32(len(self.workspace_ids)) + self.state_workspace

    def workspace_hops(self, target_workspace: int) -> FloatArray:
        """Least number of adjacency hops from every workspace to ``target_workspace``."""
        hops = self._hops.get(target_workspace)
        if hops is None:
            n = len(self.workspace_ids)
            a, b = self.workspace_pairs[:, 0], self.workspace_pairs[:, 1]
            adjacency = sp.csr_matrix((np.ones(a.size), (b, a)), shape=(n, n))
            hops = np.asarray(
                dijkstra(adjacency, directed=True, indices=target_workspace, unweighted=True),
                dtype=np.float64,
            )
            self._hops[target_workspace] = hops
        return hops

    @cached_property
    def in_degree(self) -> IntArray:
        """Node index -> number of arcs entering it."""
        return np.bincount(self.arc_target, minlength=self.num_states).astype(np.int32)

    def index_of(self, state: State) -> int:
        """Node index of ``state``; raises :class:`UnknownState` saying what is wrong."""
        known = self._known_nodes
        key = (state.end_effector, state.grasp, state.workspace)
        if known is not None:
            found = known.get(key)
            if found is not None:
                return found
        g = self._grasp_index.get(state.grasp)
        w = self._workspace_index.get(state.workspace)
        if g is not None and w is not None:
            node = int(self._state_table[g, w])
            owner = self.end_effector_ids[int(self.grasp_end_effector[g])]
            if node >= 0 and owner == state.end_effector:
                if known is not None:
                    known[key] = node
                return node
        if state.end_effector not in self.end_effector_ids:
            raise UnknownState(
                f"state {state}: end-effector {state.end_effector!r} is not in the database; "
                + _known(self.end_effector_ids, state.end_effector)
            )
        if g is None:
            e = self.end_effector_ids.index(state.end_effector)
            owners = self.grasp_end_effector.tolist()
            own = [gid for gid, o in zip(self.grasp_ids, owners, strict=True) if o == e]
            if own:
                theirs = f"grasps of {state.end_effector!r}: {listed(own)}"
            elif self.grasp_ids:
                theirs = f"{state.end_effector!r} has none; known: {listed(self.grasp_ids)}"
            else:
                theirs = f"the database has no grasps of object {self.object_id!r}"
            raise UnknownState(
                f"state {state}: grasp {state.grasp!r} is not a grasp of object "
                f"{self.object_id!r}; " + did_you_mean(state.grasp, self.grasp_ids) + theirs
            )
        if w is None:
            raise UnknownState(
                f"state {state}: workspace {state.workspace!r} is not in the database; "
                + _known(self.workspace_ids, state.workspace)
            )
        owner = self.end_effector_ids[int(self.grasp_end_effector[g])]
        if owner != state.end_effector:
            raise UnknownState(
                f"state {state}: grasp {state.grasp!r} belongs to end-effector {owner!r}, "
                f"not {state.end_effector!r}"
            )
        reached = [self.workspace_ids[w] for w in np.nonzero(self._state_table[g] >= 0)[0].tolist()]
        raise UnknownState(
            f"state {state}: end-effector {owner!r} does not reach workspace "
            f"{state.workspace!r}; it reaches: {listed(reached) or '(none)'}"
        )

    def node_for(self, grasp: str, workspace: str) -> int:
        """Node of (the grasp's end-effector, grasp, workspace), -1 if not a state."""
        g = self._grasp_index.get(grasp)
        w = self._workspace_index.get(workspace)
        if g is None or w is None:
            return -1
        return int(self._state_table[g, w])

    # ------------------------------------------------------------------ arcs
    def arcs(self, costs: CostModel | None = None) -> Iterator[tuple[int, int, ArcKind, float]]:
        """Every arc as (source, target, kind, cost under ``costs``: the contract's defaults
        when None), in CSR order."""
        weights = self.weights(costs)
        for s, t, k, w in zip(
            self.arc_source.tolist(),
            self.arc_target.tolist(),
            self.arc_kind.tolist(),
            weights.tolist(),
            strict=True,
        ):
            yield s, t, _KIND_NAMES[k], w

    def _transition_weights(self, c: CostModel) -> FloatArray:
        """The weight of each database transition of this object under ``c``."""
        weights = c.transition + self.transition_cost
        if c.quality_weight:
            weights = weights + c.quality_weight * (1.0 - self.grasp_quality[self.transition_to])
        return weights

    def weights(self, costs: CostModel | None) -> FloatArray:
        """Arc weights under ``costs`` (the contract's defaults when None)."""
        c = costs or CostModel()
        per_transition = np.append(self._transition_weights(c), 0.0)  # [-1] for moves
        return np.where(self.arc_kind == MOVE, c.move, per_transition[self.arc_transition])

    def weighted(self, costs: CostModel | None) -> Weighted:
        """Weights and search data under ``costs``, built once per cost model."""
        cached = self._weighted.get(costs)
        if cached is None:
            c = costs or CostModel()
            weights = self.weights(costs)
            transition = self._transition_weights(c)
            cached = Weighted(
                weights=weights,
                indptr=self.arc_indptr,
                indices=self.arc_target,
                class_arcs_transposed=self._class_arcs_transposed(c, transition),
                grasp_arcs_transposed=sp.csr_matrix(
                    (transition, (self.transition_to, self.transition_from)),
                    shape=(len(self.grasp_ids), len(self.grasp_ids)),
                ),
                min_transition=float(transition.min()) if transition.size else 0.0,
                move_cost=c.move,
            )
            with self._lock:
                if len(self._weighted) > 32:
                    self._weighted.clear()
                self._weighted[costs] = cached
        return cached

    def _class_arcs_transposed(self, c: CostModel, transition: FloatArray) -> sp.csr_matrix:
        """The (end-effector, workspace) quotient graph, transposed, least weight per arc.

        Moves: (e, w_i) -> (e, w_j) for a movable e with grasps of this object reaching both
        adjacent workspaces. Transitions: (e_i, w) -> (e_j, w) in every w both reach, weighing
        the least transition weight from a grasp of e_i to one of e_j.
        """
        n_ee, n_ws = len(self.end_effector_ids), len(self.workspace_ids)
        src: list[npt.NDArray[np.int64]] = []
        dst: list[npt.NDArray[np.int64]] = []
        wts: list[FloatArray] = []
        has_grasps = np.zeros(n_ee, dtype=bool)
        has_grasps[self.grasp_end_effector] = True
        a, b = self.workspace_pairs[:, 0], self.workspace_pairs[:, 1]
        for e in np.nonzero(self.end_effector_movable & has_grasps)[0].tolist():
            ok = self.end_effector_reach[e, a] & self.end_effector_reach[e, b]
            src.append(e * n_ws + a[ok].astype(np.int64))
            dst.append(e * n_ws + b[ok].astype(np.int64))
            wts.append(np.full(int(ok.sum()), c.move))
        if transition.size:
            pair = (
                self.grasp_end_effector[self.transition_from].astype(np.int64) * n_ee
                + self.grasp_end_effector[self.transition_to]
            )
            least = np.full(n_ee * n_ee, np.inf)
            np.minimum.at(least, pair, transition)
            for code in np.nonzero(np.isfinite(least))[0].tolist():
                ei, ej = divmod(code, n_ee)
                common = np.nonzero(self.end_effector_reach[ei] & self.end_effector_reach[ej])[0]
                src.append(ei * n_ws + common.astype(np.int64))
                dst.append(ej * n_ws + common.astype(np.int64))
                wts.append(np.full(common.size, least[code]))
        n = n_ee * n_ws
        if not src:
            return sp.csr_matrix((n, n))
        s, d, w = np.concatenate(src), np.concatenate(dst), np.concatenate(wts)
        # Least weight per quotient arc (a CSR built from duplicates would sum them).
        order = np.lexsort((w, d, s))
        s, d, w = s[order], d[order], w[order]
        first = np.ones(s.size, dtype=bool)
        first[1:] = (s[1:] != s[:-1]) | (d[1:] != d[:-1])
        # Transposed: the search asks for distances *to* the target's class (scipy's
        # csgraph keeps explicit zero weights as arcs).
        return sp.csr_matrix((w[first], (d[first], s[first])), shape=(n, n))

    def matrix(
        self, weights: FloatArray, keep: npt.NDArray[np.bool_] | None = None
    ) -> sp.csr_matrix:
        """The weighted adjacency matrix, optionally with only the arcs where ``keep``."""
        src, dst = self.arc_source, self.arc_target
        if keep is not None:
            src, dst, weights = src[keep], dst[keep], weights[keep]
        n = self.num_states
        return sp.csr_matrix((weights, (src, dst)), shape=(n, n))

    def arc_positions(
        self, excluded: set[tuple[int, int]] | frozenset[tuple[int, int]]
    ) -> Int64Array:
        """Sorted CSR positions of the (source, target) arcs in ``excluded`` that exist."""
        found: list[int] = []
        for s, t in excluded:
            lo, hi = int(self.arc_indptr[s]), int(self.arc_indptr[s + 1])
            found.extend((lo + np.nonzero(self.arc_target[lo:hi] == t)[0]).tolist())
        return np.array(sorted(found), dtype=np.int64)

    # ------------------------------------------------------------------ export
    def to_info(self, database_name: str, costs: CostModel | None = None) -> GraphInfo:
        """The graph as the wire has it, its arcs' costs under ``costs``."""
        nodes = [
            GraphNode(state=self.state(i), movable=self.is_movable(i))
            for i in range(self.num_states)
        ]
        arcs = [GraphArc(source=s, target=t, kind=k, cost=w) for s, t, k, w in self.arcs(costs)]
        return GraphInfo(database=database_name, object=self.object_id, nodes=nodes, arcs=arcs)
