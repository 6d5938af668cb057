"""A* on 8-connected cost grids: the optimal path for a cost map in seconds per metre.

The grid is a ``(rows, cols)`` array of seconds per metre (``inf``: impassable). Moving from a
cell to one of its 8 neighbours costs the step length (``resolution`` or ``resolution·√2`` m)
times the mean of the two cells' costs, so a path's cost is the time it takes (s). A diagonal
step may not cut the corner of an impassable cell (a robot has a width). The heuristic is the
Euclidean distance times the smallest cell cost: admissible and consistent, so the first time
the goal is taken from the queue its cost is optimal.

Compiled with numba (a 512×512 map in a few tens of ms here; see
``benchmarks/planning_astar.py``). Libraries checked and not used, because none computes
exactly this cost: ``pyastar2d`` charges a diagonal step the entered cell's weight without √2
and needs weights >= 1, ``tcod`` takes integer costs of the entered cell, scikit-image's
``MCP_Geometric`` has this cost but is Dijkstra (no heuristic).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from asmp_envs.extras import require

numba: Any
try:
    import numba
except ImportError:  # pragma: no cover - the error names the extra
    numba = None

SQRT2 = math.sqrt(2.0)
# neighbour offsets (drow, dcol): 4 straight, then 4 diagonal
_OFFSETS = np.array([(-1, 0), (1, 0), (0, -1), (0, 1), (-1, -1), (-1, 1), (1, -1), (1, 1)], dtype=np.int64)


def _search_py(cost, start, goal, resolution, h_scale, offsets):  # pragma: no cover - compiled below
    """Best-first search over the grid; h_scale 0 makes it Dijkstra. Returns (g of goal, parents, expanded)."""
    rows, cols = cost.shape
    n = rows * cols
    g = np.full(n, np.inf)
    parent = np.full(n, -1, np.int64)
    closed = np.zeros(n, np.bool_)
    cap = 1024
    heap_f = np.empty(cap)
    heap_i = np.empty(cap, np.int64)
    size = 0
    s = start[0] * cols + start[1]
    t = goal[0] * cols + goal[1]
    gr, gc = goal[0], goal[1]
    g[s] = 0.0
    heap_f[0] = h_scale * resolution * math.hypot(start[0] - gr, start[1] - gc)
    heap_i[0] = s
    size = 1
    expanded = 0
    while size > 0:
        # pop the smallest f
        u = heap_i[0]
        size -= 1
        if size > 0:
            lf, li = heap_f[size], heap_i[size]
            k = 0
            while True:
                c = 2 * k + 1
                if c >= size:
                    break
                if c + 1 < size and heap_f[c + 1] < heap_f[c]:
                    c += 1
                if heap_f[c] < lf:
                    heap_f[k], heap_i[k] = heap_f[c], heap_i[c]
                    k = c
                else:
                    break
            heap_f[k], heap_i[k] = lf, li
        if closed[u]:
            continue
        closed[u] = True
        expanded += 1
        if u == t:
            break
        ur, uc = u // cols, u % cols
        cu = cost[ur, uc]
        gu = g[u]
        for m in range(8):
            vr, vc = ur + offsets[m, 0], uc + offsets[m, 1]
            if vr < 0 or vr >= rows or vc < 0 or vc >= cols:
                continue
            v = vr * cols + vc
            if closed[v]:
                continue
            cv = cost[vr, vc]
            if not cv < math.inf:
                continue
            if m >= 4:  # no corner cutting past an impassable cell
                if not (cost[ur, vc] < math.inf and cost[vr, uc] < math.inf):
                    continue
                step = resolution * SQRT2
            else:
                step = resolution
            ng = gu + step * 0.5 * (cu + cv)
            if ng < g[v]:
                g[v] = ng
                parent[v] = u
                f = ng
                if h_scale > 0.0:
                    f += h_scale * resolution * math.sqrt((vr - gr) * (vr - gr) + (vc - gc) * (vc - gc))
                if size == cap:  # grow the heap
                    cap *= 2
                    nf = np.empty(cap)
                    ni = np.empty(cap, np.int64)
                    nf[:size] = heap_f[:size]
                    ni[:size] = heap_i[:size]
                    heap_f, heap_i = nf, ni
                k = size
                size += 1
                while k > 0:
                    p = (k - 1) // 2
                    if heap_f[p] <= f:
                        break
                    heap_f[k], heap_i[k] = heap_f[p], heap_i[p]
                    k = p
                heap_f[k], heap_i[k] = f, v
    return g[t], parent, expanded


_search: Any = numba.njit(cache=True, nogil=True)(_search_py) if numba is not None else None


@dataclass
class GridPath:
    """A planned path: cells (K, 2) as (row, col), its cost (s) and the nodes the search expanded."""

    cells: np.ndarray
    cost: float
    expanded: int

    @property
    def length_cells(self) -> float:
        """Length in cells (multiply by the resolution for metres)."""
        d = np.diff(self.cells, axis=0)
        return float(np.hypot(d[:, 0], d[:, 1]).sum())


def check_cost_grid(cost: np.ndarray) -> np.ndarray:
    """The grid as float64, or a ValueError for a bad one (NaN, negative, not 2-D, all impassable)."""
    cost = np.asarray(cost, dtype=np.float64)
    if cost.ndim != 2 or min(cost.shape) < 1:
        raise ValueError(f"the cost grid must be a non-empty 2-D array, got shape {cost.shape}")
    if np.isnan(cost).any():
        raise ValueError(f"the cost grid has {int(np.isnan(cost).sum())} NaN cell(s); use inf for impassable")
    if (cost < 0).any():
        raise ValueError(
            f"the cost grid has {int((cost < 0).sum())} negative cell(s); costs are seconds per metre >= 0"
        )
    if not np.isfinite(cost).any():
        raise ValueError("every cell of the cost grid is impassable (inf)")
    return cost


def _check_cell(name: str, cell, cost: np.ndarray) -> tuple[int, int]:
    r, c = (int(x) for x in cell)
    rows, cols = cost.shape
    if not (0 <= r < rows and 0 <= c < cols):
        raise ValueError(f"{name} cell ({r}, {c}) is off the map (rows 0..{rows - 1}, cols 0..{cols - 1})")
    if not np.isfinite(cost[r, c]):
        raise ValueError(f"{name} cell ({r}, {c}) is impassable (cost inf)")
    return r, c


def astar(cost: np.ndarray, start, goal, resolution: float = 1.0, heuristic: bool = True) -> GridPath:
    """The cheapest path from ``start`` to ``goal`` (row, col cells) on a seconds-per-metre grid.

    ``heuristic=False`` runs the same search as plain Dijkstra (the benchmark's baseline).
    Raises ValueError for a bad grid, a start or goal off the map or impassable, or no path.
    """
    if numba is None:
        raise ImportError("asmp_envs.planning needs numba: pip install 'asmp-gym[planning]'")
    cost = check_cost_grid(cost)
    if not resolution > 0:
        raise ValueError(f"resolution must be > 0 m per cell, got {resolution}")
    s, t = _check_cell("start", start, cost), _check_cell("goal", goal, cost)
    h_scale = float(cost[np.isfinite(cost)].min()) if heuristic else 0.0
    total, parent, expanded = _search(
        cost, np.array(s, np.int64), np.array(t, np.int64), float(resolution), h_scale, _OFFSETS
    )
    if not math.isfinite(total):
        raise ValueError(f"the goal {t} cannot be reached from the start {s}: impassable cells separate them")
    cols = cost.shape[1]
    node, visited = t[0] * cols + t[1], []
    while node != -1:
        visited.append(node)
        node = parent[node]
    nodes = np.array(visited[::-1])
    return GridPath(np.stack([nodes // cols, nodes % cols], axis=1), float(total), int(expanded))


def path_cost(cost: np.ndarray, cells: np.ndarray, resolution: float = 1.0) -> float:
    """The cost of a given cell path under the same edge rule (checks each step is to a neighbour)."""
    cost = np.asarray(cost, dtype=np.float64)
    cells = np.asarray(cells)
    d = np.diff(cells, axis=0)
    if (np.abs(d) > 1).any() or (np.abs(d).sum(axis=1) == 0).any():
        raise ValueError("consecutive path cells must be 8-neighbours")
    c = cost[cells[:, 0], cells[:, 1]]
    step = np.where(np.abs(d).sum(axis=1) == 2, SQRT2, 1.0) * resolution
    return float((step * 0.5 * (c[:-1] + c[1:])).sum())


def dijkstra_reference(cost: np.ndarray, start, goal, resolution: float = 1.0) -> float:
    """The optimal cost by scipy's Dijkstra over the same graph (an independent check; slow)."""
    coo_matrix = require("scipy.sparse", "planning", "the Dijkstra reference").coo_matrix
    from scipy.sparse.csgraph import dijkstra

    cost = check_cost_grid(cost)
    rows, cols = cost.shape
    idx = np.arange(rows * cols).reshape(rows, cols)
    src, dst, w = [], [], []
    finite = np.isfinite(cost)
    for m, (dr, dc) in enumerate(_OFFSETS):
        r0, r1 = max(0, -dr), rows - max(0, dr)
        c0, c1 = max(0, -dc), cols - max(0, dc)
        a = (slice(r0, r1), slice(c0, c1))
        b = (slice(r0 + dr, r1 + dr), slice(c0 + dc, c1 + dc))
        ok = finite[a] & finite[b]
        step = resolution
        if m >= 4:  # the two cells the diagonal passes between
            ok &= finite[(slice(r0, r1), slice(c0 + dc, c1 + dc))] & finite[(slice(r0 + dr, r1 + dr), slice(c0, c1))]
            step = resolution * SQRT2
        src.append(idx[a][ok])
        dst.append(idx[b][ok])
        w.append(step * 0.5 * (cost[a][ok] + cost[b][ok]))
    sources, targets, weights = np.concatenate(src), np.concatenate(dst), np.concatenate(w)
    weights = np.where(weights == 0, 1e-300, weights)  # csgraph drops explicit zeros; a zero-cost edge stays
    graph = coo_matrix((weights, (sources, targets)), shape=(rows * cols, rows * cols)).tocsr()
    s, t = _check_cell("start", start, cost), _check_cell("goal", goal, cost)
    dist = dijkstra(graph, indices=idx[s], min_only=True)
    return float(dist[idx[t]])
