"""What the paper measures of an estimator: on-policy error, and how informative the behaviour is.

Two measures, both on a stated grid of constant-terrain worlds (every tile of a world has the
same μ and the same roughness; one μ per robot) and on tiled worlds like the training ones:

* **on-policy**: the agent's own concurrent estimator, scored only once its history holds
  ``history_length`` observations of the current episode (the first 0.6 s of an episode the
  history is copies of its first observation), until the robot's episode ends.
* **data informativeness**: the policy is frozen, its per-step observations are stored
  (histories are built from them on demand: stored histories would be gigabytes), a fresh
  estimator of the same architecture is fitted on the training robots on a fixed schedule, the
  epoch with the lowest validation loss is kept, and it is scored on held-out robots. A variant
  is then judged by what its behaviour reveals, not by how well its concurrent estimator trained.
  Optionally (``continuous_refit``) a second refit fitted on other rollouts of the same behaviour
  with μ drawn per robot from the grid's continuous range, scored on the same held-out robots.

The parts: ``rollouts`` (the grid and the frozen-policy rollouts), ``metrics`` (the scores,
both measures through one ``estimate_scores``), ``refit`` (the fresh estimator), ``plots``;
this module runs them for one agent (``evaluate_agent``) and compares agents (``compare``).

Units and conventions (written into every result):

* friction loss: mean squared error of the μ estimate; roughness loss: in (m / 0.02)², the
  estimator's normalised units. Ratios to a reference agent (Passive-SE) are the paper's
  Figure 8 units.
* torque penalty: Appendix Table 1's torque term over a 20 s episode, −1e-4 · Σ_t Σ_j τ_j² · dt
  = −1e-4 · 20 s · mean_t Σ_j τ_j², averaged over robots (the paper reports −0.34 for
  Passive-SE and −0.87 for Active-SE, 2.6×).
* foot slip: the mean horizontal speed (m/s) of the feet in contact.
* rank correlation: Spearman's ρ between estimated and true μ over the constant-μ grid.
"""

from __future__ import annotations

import dataclasses
import time
from typing import Any

import numpy as np

from asmp_envs.estimation.metrics import TORQUE_CONVENTION, on_policy_metrics
from asmp_envs.estimation.refit import refit
from asmp_envs.estimation.rollouts import EvaluationGrid, rollout

CONTINUOUS_SEED_OFFSET = 1  # the continuous-μ rollouts' env seed and μ draws: the grid's seed + this


def fit_roughness(grid: EvaluationGrid) -> list[float]:
    """The grid's roughness values and the midpoints between them (the default grid's 0 / 2 / 4 cm
    give 0–4 cm in 1 cm steps: the levels the estimator trains on, flat tiles included)."""
    r = sorted(grid.roughness)
    return sorted({*r, *(round((a + b) / 2, 6) for a, b in zip(r, r[1:], strict=False))})


def continuous_rollouts(agent, grid: EvaluationGrid, show_progress: bool = True) -> list:
    """Rollouts of constant worlds at ``fit_roughness(grid)``, as many robots as a grid world, each
    robot's μ drawn from U(min, max) of the grid's frictions (the concurrent estimator trains on a
    continuous range of μ too), with another env seed than the grid's."""
    seed = grid.seed + CONTINUOUS_SEED_OFFSET
    rng = np.random.default_rng(seed)
    n = len(grid.frictions) * grid.robots
    lo, hi = min(grid.frictions), max(grid.frictions)
    return [rollout(agent, grid, r, show_progress, mus=rng.uniform(lo, hi, n), seed=seed) for r in fit_roughness(grid)]


def evaluate_agent(
    agent,
    grid: EvaluationGrid,
    refit_kwargs: dict[str, Any] | None = None,
    show_progress: bool = True,
    continuous_refit: bool = False,
) -> dict[str, Any]:
    """On-policy and data-informativeness results of one agent on ``grid``.

    ``continuous_refit`` adds ``refit_continuous``: the same refit fitted on ``continuous_rollouts``
    (and the tiled world) in place of the grid's other robots, scored on the same held-out robots.
    The grid's held-out robots share their 12 μ values and 3 roughness values with the robots the
    refit trains on; this one cannot learn that support, so own ÷ it says how far the concurrent
    estimator is from what the behaviour holds for an estimator that, like it, trained on a
    continuous range of μ and the roughness levels in between.
    """
    if agent.estimation is None or agent.estimator is None:
        raise ValueError("estimation evaluation needs an ASMP-Go1-* agent with its estimator")
    t0 = time.time()
    worlds: list[float | None] = list(grid.roughness) + ([None] if grid.tiled else [])
    rollouts = [rollout(agent, grid, r, show_progress) for r in worlds]
    t_roll = time.time() - t0
    result: dict[str, Any] = {
        "variant": agent.estimation.variant,
        "targets": list(agent.estimation.targets),
        "grid": grid.to_dict(),
        "conventions": {
            "friction_loss": "mean squared error of the mu estimate",
            "roughness_loss": "mean squared error of the roughness estimate in (m / 0.02)^2",
            "torque_penalty": TORQUE_CONVENTION,
            "foot_slip_speed": "mean horizontal speed (m/s) of the feet in contact",
            "scored_steps": f"once the history holds {agent.estimation.history_length} observations of the "
            "episode, until the robot's first episode ends",
        },
        "on_policy": on_policy_metrics(rollouts, grid),
    }

    def scored_refit(fit_on=None) -> dict[str, Any]:  # scored on ``rollouts``' held-out robots
        h, hidden = agent.estimator.history_length, agent.estimator.hidden_sizes
        return refit(rollouts, h, hidden, show_progress=show_progress, fit_on=fit_on, **(refit_kwargs or {}))

    t1 = time.time()
    result["refit"] = scored_refit()
    result["wall_clock_s"] = {"rollouts": t_roll, "refit": time.time() - t1}
    if continuous_refit:
        t2 = time.time()
        fit_on = continuous_rollouts(agent, grid, show_progress) + [r for r in rollouts if r.name == "tiled"]
        result["refit_continuous"] = scored_refit(fit_on)
        result["refit_continuous"]["fit_worlds"] = (
            f"mu from U({min(grid.frictions):g}, {max(grid.frictions):g}) per robot, seed "
            f"{grid.seed + CONTINUOUS_SEED_OFFSET}, on roughness {fit_roughness(grid)} m and the tiled world"
        )
        result["wall_clock_s"]["refit_continuous"] = time.time() - t2
    return result


def history_ablation(
    agent, grid: EvaluationGrid, lengths: tuple[int, ...], show_progress: bool = True, **refit_kwargs: Any
) -> dict[str, Any]:
    """The estimator's history length, on one frozen behaviour: for every H in ``lengths`` a fresh
    estimator that sees the last H observations is fitted and scored as the refit measure is, on
    the same rollouts of ``agent`` on ``grid``. H may exceed the agent's own history length (the
    rollouts keep every observation); every H is scored on the same steps, those with the longest
    H's observations of the episode behind them, so the first ``max(lengths) - 1`` steps of each
    episode are left out of every score."""
    bad = [n for n in lengths if n < 1]
    if bad or not lengths:
        raise ValueError(f"history lengths {list(lengths)}: give at least one, each >= 1")
    longest = max(lengths)
    worlds: list[float | None] = list(grid.roughness) + ([None] if grid.tiled else [])
    rollouts = []
    for r in worlds:
        data = rollout(agent, grid, r, show_progress)
        if longest > len(data.valid):
            raise ValueError(f"history length {longest} is longer than the grid's {len(data.valid)}-step episode")
        late = (np.arange(len(data.valid)) >= longest - 1)[:, None]
        rollouts.append(dataclasses.replace(data, valid=data.valid & late))
    result: dict[str, Any] = {
        "grid": grid.to_dict(), "agent_history_length": agent.estimator.history_length,
        "scored_from_step": longest - 1, "lengths": {},
    }  # fmt: skip
    for n in lengths:
        fit = refit(rollouts, n, agent.estimator.hidden_sizes, show_progress=show_progress, **refit_kwargs)
        keys = ("friction_loss", "roughness_loss", "r2_friction", "r2_roughness", "spearman_mu", "samples")
        result["lengths"][str(n)] = {"epochs": fit["epochs"], **{k: fit["grid"][k] for k in keys}}
    return result


def compare(results: dict[str, dict[str, Any]], reference: str) -> dict[str, Any]:
    """Losses, torque and slip of every result as ratios to the ``reference`` result's."""
    if reference not in results:
        raise ValueError(f"reference {reference!r} is not among the results {sorted(results)}")
    ref = results[reference]
    table = {}
    for label, r in results.items():
        row: dict[str, Any] = {"variant": r["variant"]}
        for measure in ("on_policy", "refit"):
            for subset in ("grid", "tiled"):
                if subset not in r[measure] or subset not in ref[measure]:
                    continue
                for loss in ("friction_loss", "roughness_loss"):
                    row[f"{measure}_{subset}_{loss}_ratio"] = r[measure][subset][loss] / ref[measure][subset][loss]
                row[f"{measure}_{subset}_spearman_mu"] = r[measure][subset].get("spearman_mu")
        g, rg = r["on_policy"]["grid"], ref["on_policy"]["grid"]
        row.update(
            torque_penalty=g["torque_penalty"],
            torque_ratio=g["torque_penalty"] / rg["torque_penalty"],
            foot_slip_speed=g["foot_slip_speed"],
            mean_speed_error=g["mean_speed_error"],
            falls_at_mu_ge_0_5=g["falls_at_mu_ge_0.5"],
            robots=g["robots"],
        )
        table[label] = row
    return {"reference": reference, "table": table}
