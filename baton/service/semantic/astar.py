"""The A* search of large semantic graphs over a CSR adjacency, in plain Python.

Written in the subset of Python that numba compiles: :mod:`.kernels` compiles this very
function for services, and :mod:`.search` runs it as it is, interpreted, for a process that
makes a few plans and would spend longer compiling (or loading numba's cache of) the kernel
than searching. One source, so both give the same answers. The heap is a binary heap on
flat arrays ordered by ``(f, node)``, so equal-priority entries pop in node order and the
answer is deterministic. Scratch arrays are reused between calls through a generation
stamp (no O(states) reset per search).
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt

Int32Array = npt.NDArray[np.int32]
Int64Array = npt.NDArray[np.int64]
FloatArray = npt.NDArray[np.float64]


def astar(
    indptr: Int64Array,
    indices: Int32Array,
    weights: FloatArray,
    source: int,
    target: int,
    node_class: Int32Array,
    class_bound: FloatArray,
    node_grasp: Int32Array,
    grasp_bound: float,
    excluded: Int64Array,
    node_workspace: Int32Array,
    workspace_bound: FloatArray,
    grasp_distance: FloatArray,
    dist: FloatArray,
    pred: Int32Array,
    via: Int64Array,
    stamp: Int32Array,
    generation: int,
    pop_budget: int,
) -> tuple[float, Int32Array]:
    """Minimum cost and node path ``source`` -> ``target``; ``(inf, empty)`` if unreachable.

    The heuristic of node v is the largest of ``class_bound[node_class[v]]``,
    ``grasp_bound`` if v's grasp is not the target's, and
    ``workspace_bound[node_workspace[v]] + grasp_distance[node_grasp[v]]``. Each must be a
    lower bound of the cost from v to the target that changes by at most an arc's weight
    along it (consistent), which keeps A* exact: the first time the target is taken from the
    heap its cost is the least. ``excluded`` is a sorted array of arc positions not to use.
    ``dist``/``pred``/``via`` entries are valid only where ``stamp == generation``; ``via`` is
    the arc position each node was reached by (its weight is that arc's, exact).

    ``pop_budget``: the most heap entries to take (negative: no limit); when they run out
    before the search ends, ``(nan, empty)``.
    """
    inf = np.inf
    target_grasp = node_grasp[target]
    n_excluded = excluded.size
    cap = 1024
    heap_f = np.empty(cap, np.float64)
    heap_n = np.empty(cap, np.int32)
    size = 0

    h0 = class_bound[node_class[source]]
    if node_grasp[source] != target_grasp and grasp_bound > h0:
        h0 = grasp_bound
    hs = workspace_bound[node_workspace[source]] + grasp_distance[node_grasp[source]]
    if hs > h0:
        h0 = hs
    if h0 == inf:
        return inf, np.empty(0, np.int32)  # nothing from the source reaches the target
    stamp[source] = generation
    dist[source] = 0.0
    pred[source] = -1
    heap_f[0] = h0
    heap_n[0] = source
    size = 1
    found = False
    pops = 0
    while size > 0:
        if pops == pop_budget:
            return np.nan, np.empty(0, np.int32)  # the budget ran out
        pops += 1
        f = heap_f[0]
        u = heap_n[0]
        # pop: move the last entry to the root and sift it down
        size -= 1
        if size > 0:
            lf = heap_f[size]
            ln = heap_n[size]
            i = 0
            while True:
                c = 2 * i + 1
                if c >= size:
                    break
                if c + 1 < size and (
                    heap_f[c + 1] < heap_f[c]
                    or (heap_f[c + 1] == heap_f[c] and heap_n[c + 1] < heap_n[c])
                ):
                    c += 1
                if heap_f[c] < lf or (heap_f[c] == lf and heap_n[c] < ln):
                    heap_f[i] = heap_f[c]
                    heap_n[i] = heap_n[c]
                    i = c
                else:
                    break
            heap_f[i] = lf
            heap_n[i] = ln
        du = dist[u]
        hu = class_bound[node_class[u]]
        if node_grasp[u] != target_grasp and grasp_bound > hu:
            hu = grasp_bound
        hs = workspace_bound[node_workspace[u]] + grasp_distance[node_grasp[u]]
        if hs > hu:
            hu = hs
        if f > du + hu:
            continue  # a stale entry
        if u == target:
            found = True
            break
        for k in range(indptr[u], indptr[u + 1]):
            v = indices[k]
            nd = du + weights[k]
            if stamp[v] == generation and nd >= dist[v]:
                continue
            hv = class_bound[node_class[v]]
            if hv == inf:
                continue  # v's class cannot reach the target's: never on a path
            if node_grasp[v] != target_grasp and grasp_bound > hv:
                hv = grasp_bound
            hs = workspace_bound[node_workspace[v]] + grasp_distance[node_grasp[v]]
            if hs == inf:
                continue
            if hs > hv:
                hv = hs
            if n_excluded > 0:
                j = np.searchsorted(excluded, k)
                if j < n_excluded and excluded[j] == k:
                    continue
            stamp[v] = generation
            dist[v] = nd
            pred[v] = u
            via[v] = k
            fv = nd + hv
            if size == cap:
                cap *= 2
                grown_f = np.empty(cap, np.float64)
                grown_n = np.empty(cap, np.int32)
                grown_f[:size] = heap_f[:size]
                grown_n[:size] = heap_n[:size]
                heap_f = grown_f
                heap_n = grown_n
            # push: sift the new entry up
            i = size
            size += 1
            while i > 0:
                p = (i - 1) // 2
                if fv < heap_f[p] or (fv == heap_f[p] and v < heap_n[p]):
                    heap_f[i] = heap_f[p]
                    heap_n[i] = heap_n[p]
                    i = p
                else:
                    break
            heap_f[i] = fv
            heap_n[i] = v
    if not found:
        return inf, np.empty(0, np.int32)
    length = 1
    n = target
    while n != source:
        n = pred[n]
        length += 1
    path = np.empty(length, np.int32)
    n = target
    for i in range(length - 1, -1, -1):
        path[i] = n
        n = pred[n]
    return dist[target], path
