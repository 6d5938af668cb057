"""A* on 512x512 cost maps against plain Dijkstra on the same edge costs, in one process.

    python benchmarks/planning_astar.py --out benchmarks/results/planning/astar.json

Three maps, start and goal in opposite corners: uniform random costs 0.5-3 s/m; the same with
20 % impassable cells; a structured map (a cheap road around an expensive field, like the
Figure 7 scene). Timed: the compiled A* (after its one-off compilation), the same search with
the heuristic off (Dijkstra), and scipy's compiled Dijkstra (graph construction excluded and
reported apart). Median of ``--repeats`` runs. All three must find the same cost.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np

from asmp_envs.planning.astar import astar, dijkstra_reference


def maps(n: int, seed: int = 0) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    uniform = rng.uniform(0.5, 3.0, size=(n, n))
    obstacles = uniform.copy()
    obstacles[rng.random((n, n)) < 0.2] = np.inf
    road = np.full((n, n), 2.5)
    road[: n // 10, :] = 0.8  # a cheap road along one edge and up the far side
    road[:, -n // 10 :] = 0.8
    road += rng.uniform(0, 0.1, size=(n, n))
    for m in (obstacles,):
        m[0, 0] = m[-1, -1] = 1.0
    return {"uniform": uniform, "obstacles_20pct": obstacles, "road_and_field": road}


def timed(fn, repeats: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return 1000 * float(np.median(times)), out


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--size", type=int, default=512)
    p.add_argument("--repeats", type=int, default=7)
    p.add_argument("--out", type=Path, default=Path("benchmarks/results/planning/astar.json"))
    args = p.parse_args()
    t = time.perf_counter()
    astar(np.ones((8, 8)), (0, 0), (7, 7))
    compile_s = time.perf_counter() - t  # once per machine: numba caches the compiled code
    n = args.size
    rows = {}
    for name, cost in maps(n).items():
        s, g = (0, 0), (n - 1, n - 1)
        a_ms, a = timed(lambda c=cost, s=s, g=g: astar(c, s, g, 0.05), args.repeats)
        d_ms, d = timed(lambda c=cost, s=s, g=g: astar(c, s, g, 0.05, heuristic=False), args.repeats)
        t = time.perf_counter()
        ref = dijkstra_reference(cost, s, g, 0.05)
        ref_total_ms = 1000 * (time.perf_counter() - t)
        rows[name] = {
            "astar_ms": a_ms, "astar_expanded": a.expanded, "dijkstra_ms": d_ms, "dijkstra_expanded": d.expanded,
            "scipy_dijkstra_with_graph_build_ms": ref_total_ms,
            "cost_astar": a.cost, "cost_dijkstra": d.cost, "cost_scipy": ref,
            "same_cost": bool(abs(a.cost - ref) <= 1e-9 * ref and abs(d.cost - ref) <= 1e-9 * ref),
        }  # fmt: skip
        print(f"{name}: A* {a_ms:.1f} ms ({a.expanded:,} expanded), Dijkstra {d_ms:.1f} ms, scipy {ref_total_ms:.0f}")
    result = {
        "command": "python benchmarks/planning_astar.py " + " ".join(f"--{k} {v}" for k, v in vars(args).items()),
        "machine": f"{platform.machine()}, 2 cores",
        "map": f"{n}x{n}, 8-connected, 0.05 m cells, corner to corner",
        "first_call_compile_s": compile_s,
        "maps": rows,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
