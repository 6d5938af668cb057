"""The estimation evaluation: exact history reconstruction, the measures, bad input."""

import dataclasses

import numpy as np
import pytest
import torch

from asmp_envs.envs.vector import Go1SB3VecEnv
from asmp_envs.estimation.concurrent import EstimationConfig
from asmp_envs.estimation.estimator import Estimator
from asmp_envs.estimation.evaluation import compare, continuous_rollouts, evaluate_agent, fit_roughness
from asmp_envs.estimation.metrics import falls_by_condition, on_policy_metrics, spearman, stumble_scores
from asmp_envs.estimation.refit import Histories
from asmp_envs.estimation.rollouts import EvaluationGrid, Rollout, contact_slip, foot_slip_speeds, rollout
from asmp_envs.estimation.wrappers import EstimatorVecEnv


class StandingAgent:
    """The agent interface the evaluation needs, with a zero-action policy."""

    def __init__(self, variant: str = "passive") -> None:
        self.estimation = EstimationConfig(variant, ("friction", "roughness"), history_length=5)
        torch.manual_seed(0)
        self.estimator = Estimator(5, (32, 16))

        class Model:
            @staticmethod
            def predict(obs, deterministic=True):
                return np.zeros((len(obs), 12)), None

        self.model = Model()

    def make_env(self, num_envs, seed, **overrides):
        env = Go1SB3VecEnv(num_envs, seed=seed, info_keys=(), **overrides)
        return EstimatorVecEnv(env, self.estimation, self.estimator)


GRID = EvaluationGrid(frictions=(0.5, 2.0), roughness=(0.0, 0.02), robots=5, seconds=0.4, tiled=True)


def test_histories_rebuilt_from_stored_observations_are_the_concurrent_ones():
    agent = StandingAgent()
    r = rollout(agent, GRID, 0.02, show_progress=False)
    assert r.obs.shape == (20, 10, 47) and r.valid[:4].sum() == 0 and r.valid[4:].all()
    np.testing.assert_allclose(r.robot_mu, np.repeat([0.5, 2.0], 5))
    np.testing.assert_allclose(r.target[4:, :, 0], np.broadcast_to(r.robot_mu, (16, 10)))  # constant μ
    d = Histories([r], 5, np.arange(10), stride=1)
    assert len(d) == 16 * 10
    hist, target = d.batch(torch.arange(len(d)))
    idx = d.index.numpy()
    with torch.no_grad():
        pred = (agent.estimator(hist) * agent.estimator.target_scale).numpy()
    np.testing.assert_allclose(pred, r.estimate[idx[:, 1], idx[:, 2]], rtol=1e-4, atol=1e-5)
    np.testing.assert_array_equal(target.numpy(), r.target[idx[:, 1], idx[:, 2]])


def test_evaluate_agent_reports_both_measures_and_compare_gives_ratios():
    res = evaluate_agent(StandingAgent(), GRID, {"max_epochs": 2, "stride": 1}, show_progress=False)
    for measure in ("on_policy", "refit"):
        for subset in ("grid", "tiled"):
            part = res[measure][subset]
            assert part["friction_loss"] >= 0 and "r2_friction" in part and part["samples"] > 0
        assert [x["mu"] for x in res[measure]["grid"]["friction_by_mu"]] == [0.5, 2.0]
    g = res["on_policy"]["grid"]
    assert g["torque_penalty"] < 0 and g["foot_slip_speed"] >= 0 and g["robots"] == 20
    assert set(g["by_roughness"]) == {"0", "0.02"}
    assert sum(c["falls"] for c in g["falls_by_condition"]) == g["falls_at_mu_ge_0.5"]  # all of GRID's μ ≥ 0.5
    shares = [w["share_of_squared_error"] for w in res["refit"]["grid_worst_robots"]]  # scored once, read here
    assert shares == sorted(shares, reverse=True) and 0 < sum(shares) <= 1 + 1e-9
    other = dict(res, variant="active")
    other["on_policy"] = {k: dict(v) for k, v in res["on_policy"].items()}
    other["on_policy"]["grid"]["friction_loss"] = res["on_policy"]["grid"]["friction_loss"] / 2
    table = compare({"passive": res, "active": other}, "passive")["table"]
    assert table["passive"]["on_policy_grid_friction_loss_ratio"] == 1.0
    assert table["active"]["on_policy_grid_friction_loss_ratio"] == pytest.approx(0.5)
    with pytest.raises(ValueError, match="reference"):
        compare({"passive": res}, "nope")


def test_worst_robots_ranks_held_out_robots_by_their_share_of_the_squared_error():
    from types import SimpleNamespace

    from asmp_envs.estimation.refit import worst_robots

    rolls = [SimpleNamespace(name=f"w{c}", robot_mu=np.array([0.5, 1.0, 2.0]), robot_roughness=np.full(3, 0.01 * c),
                             fell=np.array([False, True, False])) for c in range(2)]  # fmt: skip
    # (rollout, step, robot) per scored pair: rollout 1's robot 1 errs by 3 on two steps, the rest by 1
    index = np.array([[0, 5, 0], [0, 6, 0], [1, 5, 1], [1, 6, 1], [1, 5, 2]])
    error = np.array([1.0, -1.0, 3.0, -3.0, 1.0])
    worst = worst_robots(rolls, index, error, k=2)
    assert [(w["world"], w["robot"]) for w in worst] == [("w1", 1), ("w0", 0)]
    assert worst[0]["share_of_squared_error"] == pytest.approx(18 / 21) and worst[0]["steps"] == 2
    assert worst[0]["mean_squared_error"] == pytest.approx(9.0) and worst[0]["fell"] and worst[0]["mu"] == 1.0
    assert worst[1]["share_of_squared_error"] == pytest.approx(2 / 21) and worst[1]["roughness"] == 0.0


def test_continuous_refit_fits_on_drawn_mu_and_scores_the_same_held_out_robots():
    res = evaluate_agent(StandingAgent(), GRID, {"max_epochs": 1, "stride": 1}, show_progress=False,
                         continuous_refit=True)  # fmt: skip
    grid_fit, cont = res["refit"], res["refit_continuous"]
    assert cont["grid"]["samples"] == grid_fit["grid"]["samples"]  # the same held-out robots and steps
    assert [x["mu"] for x in cont["grid"]["friction_by_mu"]] == [0.5, 2.0]
    assert cont["fitted_on"] == ["roughness 0 m", "roughness 0.01 m", "roughness 0.02 m", "tiled"]
    assert grid_fit["fitted_on"] == "the scored rollouts' other robots"
    assert fit_roughness(EvaluationGrid()) == [0.0, 0.01, 0.02, 0.03, 0.04]
    rolls = continuous_rollouts(StandingAgent(), GRID, show_progress=False)
    np.testing.assert_allclose([r.robot_roughness[0] for r in rolls], [0.0, 0.01, 0.02])
    for r in rolls:  # μ drawn per robot from the grid's range, not its two values
        assert r.robot_mu.shape == (10,) and len(np.unique(r.robot_mu)) == 10
        assert 0.5 <= r.robot_mu.min() and r.robot_mu.max() <= 2.0
        np.testing.assert_allclose(r.target[4:, :, 0], np.broadcast_to(r.robot_mu, (16, 10)), rtol=1e-6)
    with pytest.raises(ValueError, match="tiled world"):
        rollout(StandingAgent(), GRID, None, show_progress=False, mus=np.ones(10))
    with pytest.raises(ValueError, match="mus must"):
        rollout(StandingAgent(), GRID, 0.0, show_progress=False, mus=np.array([0.5, -1.0]))


def test_sampled_commands_score_the_speed_error_against_each_robots_own_command():
    grid = EvaluationGrid(frictions=(0.5,), roughness=(0.0,), robots=8, seconds=0.4, tiled=False, command_vx=None)
    r = rollout(StandingAgent(), grid, 0.0, show_progress=False)
    lo, hi = Go1SB3VecEnv(1, seed=0, info_keys=()).task.cfg.command_vx_range
    assert np.all((r.command_vx >= lo) & (r.command_vx <= hi)) and np.ptp(r.command_vx[0]) > 0  # one per robot
    g = on_policy_metrics([r], grid)["grid"]
    assert g["mean_speed_error"] == pytest.approx(float(np.mean(np.abs(r.vx - r.command_vx))), rel=1e-5)
    fixed = rollout(StandingAgent(), dataclasses.replace(grid, command_vx=1.0), 0.0, show_progress=False)
    np.testing.assert_array_equal(fixed.command_vx, 1.0)


def test_falls_are_located_by_condition_and_time():
    t, n = 10, 4  # 0.1 s per step; robots 0, 1 at μ = 0.5, robots 2, 3 at μ = 2
    alive = np.ones((t, n), bool)
    alive[3:, 1] = False  # fell during step 3: alive for 3 steps
    alive[7:, 2] = False  # its episode ended without a fall (a timeout is not a fall)
    z = np.zeros((t, n))
    r = Rollout("roughness 0.02 m", np.array([0.5, 0.5, 2.0, 2.0]), np.full(n, 0.02), z, z, z, alive, alive,
                z, z, z, z, fell=np.array([False, True, False, False]))  # fmt: skip
    grid = EvaluationGrid(frictions=(0.5, 2.0), roughness=(0.02,), robots=2, seconds=1.0)
    assert falls_by_condition([r], grid) == [{"mu": 0.5, "roughness": 0.02, "falls": 1, "fall_times_s": [0.3]}]
    r.fell[:] = False
    assert falls_by_condition([r], grid) == []


def test_stumbles_are_counted_per_step_and_in_the_second_before_each_fall():
    t, n = 10, 2  # 0.1 s per step
    alive = np.ones((t, n), bool)
    alive[6:, 1] = False  # robot 1 fell in step 5 (alive for 6 steps)
    stumbles = np.zeros((t, n), np.int8)
    stumbles[9, 0] = 2  # robot 0 stumbles with two feet once
    stumbles[4, 1] = stumbles[5, 1] = 1  # robot 1 trips before its fall
    stumbles[8, 1] = 3  # after its episode ended: not counted
    z = np.zeros((t, n))
    r = Rollout("roughness 0.04 m", np.array([2.0, 2.0]), np.full(n, 0.04), z, z, z, alive, alive,
                z, z, z, z, fell=np.array([False, True]), stumbles=stumbles)  # fmt: skip
    s = stumble_scores([r], dt=0.1, window_s=0.5)
    assert s["stumbles_per_step"] == pytest.approx(4 / 16)  # 16 alive robot-steps
    assert s["stumbling_step_share"] == pytest.approx(3 / 16)
    assert s["stumbles_per_step_last_0.5s_before_a_fall"] == pytest.approx(2 / 5)  # steps 1-5
    r.fell[:] = False
    assert s.keys() == stumble_scores([r], dt=0.1, window_s=0.5).keys()
    assert stumble_scores([r], dt=0.1, window_s=0.5)["stumbles_per_step_last_0.5s_before_a_fall"] is None
    r.stumbles = None  # a rollout that did not record them: no stumble scores
    assert stumble_scores([r], dt=0.1) == {}


def test_a_friction_or_roughness_the_env_cannot_make_is_refused_with_the_range():
    with pytest.raises(ValueError, match=r"\(0, 10.0\]"):
        EvaluationGrid(frictions=(0.5, 12.0))
    with pytest.raises(ValueError, match=r"\(0, 10.0\]"):
        EvaluationGrid(frictions=(0.0,))
    with pytest.raises(ValueError, match=r"\[0, 0.2\] m"):
        EvaluationGrid(roughness=(-0.01,))


def test_spearman_handles_ties_and_order():
    assert spearman(np.array([1.0, 2, 3, 4]), np.array([10.0, 20, 30, 40])) == pytest.approx(1.0)
    assert spearman(np.array([1.0, 2, 3, 4]), np.array([4.0, 3, 2, 1])) == pytest.approx(-1.0)
    assert spearman(np.array([1.0, 1, 2, 2]), np.array([0.5, 0.5, 3, 3])) == pytest.approx(1.0)


def test_foot_slip_counts_only_feet_in_contact():
    nan = np.nan
    np.testing.assert_allclose(contact_slip(np.array([[nan, 1.0, 3.0, nan], [nan] * 4])), [2.0, nan])

    class Task:
        @staticmethod
        def _kinematics():
            vel = np.zeros((1, 4, 3))
            vel[0, :, 0], vel[0, :, 2] = [0.3, 0.0, 4.0, 0.0], 9.0  # vertical speed is not slip
            return {"foot_vel": vel}

    out = foot_slip_speeds(Task(), {"foot_contact": np.array([[True, True, False, False]])})
    np.testing.assert_allclose(out, [[0.3, 0.0, nan, nan]])


def test_history_ablation_refits_every_length_on_the_same_steps_even_beyond_the_agents_own():
    from asmp_envs.estimation.evaluation import history_ablation

    agent = StandingAgent()  # its own estimator sees 5 observations
    grid = EvaluationGrid(frictions=(0.5, 2.0), roughness=(0.0,), robots=10, seconds=0.4, tiled=False)
    result = history_ablation(agent, grid, (1, 3, 8), show_progress=False, max_epochs=2, stride=1)
    assert list(result["lengths"]) == ["1", "3", "8"] and result["agent_history_length"] == 5
    assert result["scored_from_step"] == 7
    samples = {r["samples"] for r in result["lengths"].values()}
    # every length scored on the same steps 7..19 of the 4 held-out robots (of 2 cells x 10)
    assert samples == {4 * 13}
    assert all(np.isfinite(r["friction_loss"]) for r in result["lengths"].values())
    with pytest.raises(ValueError, match="longer than the grid's 20-step episode"):
        history_ablation(agent, grid, (3, 21), show_progress=False)
    with pytest.raises(ValueError, match=">= 1"):
        history_ablation(agent, grid, (0, 3), show_progress=False)


def test_resensing_metrics_time_entries_and_convergence():
    from asmp_envs.estimation.resensing import ResensingWorld, resensing_metrics

    world = ResensingWorld(types=("ice", "grass"), rows=1, robots_per_row=1, seconds=0.4, horizon_s=0.1)
    dt = 0.02
    mu = np.array([0.25] * 5 + [3.0] * 10 + [0.25] * 5, np.float32)[:, None]  # two entries
    est = mu.copy()
    est[5:9] = 1.0  # grass read late: within 0.3 from step 9, 4 steps after the entry
    data = {"mu": mu, "estimate": est, "alive": np.ones_like(mu, bool), "fell": np.zeros(1, bool), "dt": dt}
    r = resensing_metrics(data, world)
    assert r["entries"] == 2  # the first tile is not an entry
    assert r["time_to_converge_s"]["median"] == pytest.approx((4 * dt + 0.0) / 2)
    assert r["at_1s"]["entries"] == 1 and r["at_1s"]["mean_abs_error"] == 0.0  # 5 steps after entering grass
    first = r["by_time_since_entry"][0]  # 0-0.5 s after an entry: grass steps 5..14, ice steps 15..19
    assert first["mean_estimate_by_type"]["grass"] == pytest.approx((4 * 1.0 + 6 * 3.0) / 10)
    assert r["mean_estimate_by_type"]["ice"]["mean_estimate"] == pytest.approx(0.25)


def test_resensing_world_layout_changes_type_at_every_border_and_refuses_bad_input():
    from asmp_envs.estimation.resensing import ResensingWorld

    layout = ResensingWorld(rows=4, cols=8).layout()
    for row in layout:
        assert all(a != b for a, b in zip(row, row[1:], strict=False))
    assert len({tuple(r) for r in layout}) > 1
    with pytest.raises(ValueError, match="types"):
        ResensingWorld(types=("ice", "lava"))


def test_refit_learning_rate_schedules_cosine_by_default_constant_on_request_and_refuses_others(monkeypatch):
    import asmp_envs.estimation.refit as refit_module

    r = rollout(StandingAgent(), GRID, 0.02, show_progress=False)
    seen: dict[str, list[float]] = {}
    adam = torch.optim.Adam

    class RecordingAdam(adam):  # the learning rate of every step, per fit
        def step(self, closure=None):
            seen[current].append(self.param_groups[0]["lr"])
            return super().step(closure)

    monkeypatch.setattr(refit_module.torch.optim, "Adam", RecordingAdam)
    results = {}
    for current in ("cosine", "constant"):
        seen[current] = []
        kwargs = {"lr_schedule": current} if current == "constant" else {}  # cosine is the default
        results[current] = refit_module.refit([r], 5, (32, 16), stride=1, max_epochs=3, show_progress=False, **kwargs)
    assert seen["constant"] == [1e-3] * len(seen["constant"]) and len(seen["constant"]) >= 3
    lrs = seen["cosine"]
    assert len(lrs) == len(seen["constant"]) and lrs[0] == 1e-3 and lrs[-1] < 0.5e-3  # annealed towards 0
    assert all(b < a for a, b in zip(lrs, lrs[1:], strict=False))
    assert "constant" in results["constant"]["schedule"] and "cosine" in results["cosine"]["schedule"]
    with pytest.raises(ValueError, match="lr_schedule"):
        refit_module.refit([r], 5, (32, 16), lr_schedule="linear", show_progress=False)


class _WorldOnly:
    """An agent stand-in that records the task overrides an evaluation asks its env for, then stops."""

    def __init__(self) -> None:
        self.overrides: dict = {}

    def make_env(self, num_envs, seed, **overrides):
        self.overrides = overrides
        raise StopIteration


def test_the_grid_and_the_cost_functions_lay_out_their_own_world_whatever_the_agent_trained_on():
    # an agent's task kwargs (tile_size 8 for a stage on 8 m tiles) carry into make_env unless overridden
    from asmp_envs.estimation.rollouts import EvaluationGrid, rollout
    from asmp_envs.planning.costs import measure_speeds

    for call in (lambda a: rollout(a, EvaluationGrid(robots=1, tiled=False), 0.02, show_progress=False),
                 lambda a: measure_speeds(a, 0.0, frictions=(1.0,), robots=1)):  # fmt: skip
        agent = _WorldOnly()
        with pytest.raises(StopIteration):
            call(agent)
        tiles = (agent.overrides["tile_size"], agent.overrides["tile_rows"], agent.overrides["tile_cols"])
        assert tiles == (2.0, 16, 16)
