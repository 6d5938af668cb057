"""Active-SE recipe trials: train each trial with ``zoo.train``, score it with ``zoo.evaluate_estimation``.

    python benchmarks/asmp_recipe.py run passive_robot active_robot   # train + evaluate, in order
    python benchmarks/asmp_recipe.py table                            # the markdown trial table
    python benchmarks/asmp_recipe.py list                             # the trials and their commands

Every trial is one seed (0), a fixed number of env steps, and names the Passive-SE trial it is
compared with (the same recipe without the estimation reward): the loss ratios are Active-SE's
over that partner's, on the on-policy measure (the policy's own concurrent estimator) and the
data-informativeness measure (a fresh estimator refitted on the frozen policy's data), both on the
constant-μ grid of ``asmp_envs.estimation.evaluation``. The ``setup_*`` rows are the from-scratch
10M-step runs of ``benchmarks/results/asmp/setup/`` (their evaluation files are read from there).

Resumable: a trial whose final model exists is not trained again, one whose evaluation file exists
is not evaluated again, and an interrupted training resumes from its newest checkpoint. Training
minutes and steps go to ``benchmarks/results/asmp/recipe/trials.json``.
"""

from __future__ import annotations

import argparse
import json
import shlex
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from asmp_envs.checkpoints import latest_checkpoint

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "benchmarks" / "results" / "asmp" / "recipe"
SETUP = ROOT / "benchmarks" / "results" / "asmp" / "setup" / "estimation"
LOGS = Path("logs/recipe")
PASSIVE_10M = "logs/asmp/ppo/ASMP-Go1-Passive-v0_1"  # walked at 4.02M, trained to 10M (setup README)
PASSIVE_CRITIC_10M = "logs/asmp_critic/ppo/ASMP-Go1-Passive-v0_1"
PAPER_RUNS = Path("benchmarks/results/asmp/paper/runs")  # kept runs of benchmarks/asmp_paper.py
PAPER_LOGS = Path("logs/paper")  # its log folders, with the bases (not kept: trained again if gone)
CRITIC = (
    "vec_env_wrapper:[{'zoo.hooks.batched_env': {'num_envs': 1024, 'eval_num_envs': 16, 'privileged_critic': True}}]"
)
ROBOT_MU = "friction_source:'robot'"
ROUGHER = "roughness_levels:[0.03,0.04]"  # with flat tiles: a third each
FROZEN_POLICY = "learning_rate:0.0"  # PPO's updates move nothing; the estimator has its own optimiser
FEET_CLEARANCE = "reward_scales:{'feet_clearance':-30.0}"  # walk-these-ways' swing-height term
FORWARD = "command_vx_range:[0.5,1.5]"  # the default is U(−1, 1.5): backwards and standing too
MU_TO_2 = "friction_range:[0.25,2.0]"  # the default is U(0.25, 3.0), the evaluation grid's range
# The concurrent estimator with 4x the Adam steps per rollout of zoo/hyperparams/ppo.yml (128 against 32).
ESTIMATOR_4X = (
    "callback:[{'asmp_envs.estimation.training.EstimatorCallback': "
    "{'updates_per_rollout': 128, 'batch_size': 1024, 'replay_rollouts': 4, 'heldout_every': 8}}]"
)


@dataclass(frozen=True)
class Trial:
    name: str
    env: str
    partner: str  # the Passive-SE trial this one is compared with (itself for a Passive trial)
    steps: int = 5_000_000
    warm_start: str | None = PASSIVE_10M
    env_kwargs: tuple[str, ...] = ()
    params: tuple[str, ...] = ()
    what: str = ""
    before: str = "+10M warm start"  # what the warm-start run had been trained for, for the table
    seed: int = 0
    logs: Path = LOGS  # the trial trains in <logs>/<name>/
    out: Path = OUT  # trials.json and estimation/<name>.json go here
    walk_checks: int | None = None  # zoo.train --walk-checks (training curves)
    stage: str | None = None  # zoo.train --stage: estimator (policy frozen) or policy (estimator frozen)
    scored: bool = True  # scored by zoo.evaluate_estimation once trained

    @property
    def log_folder(self) -> Path:
        return self.logs / self.name

    @property
    def run_dir(self) -> Path:
        """The newest run folder (a resumed trial goes on in ``<env>_2``, ...)."""
        runs = sorted((self.log_folder / "ppo").glob(f"{self.env}_*"), key=lambda p: int(p.name.rsplit("_", 1)[1]))
        return runs[-1] if runs else self.log_folder / "ppo" / f"{self.env}_1"

    def command(self) -> list[str]:
        cmd = ["-m", "zoo.train", "--algo", "ppo", "--env", self.env, "--seed", str(self.seed), "-n", str(self.steps)]
        cmd += ["-f", str(self.log_folder), "--eval-freq", "-1", "--save-freq", "1000000"]
        if self.walk_checks:
            cmd += ["--walk-checks", str(self.walk_checks)]
        if self.warm_start:
            cmd += ["--warm-start", self.warm_start]
        if self.stage:
            cmd += ["--stage", self.stage]
        if self.env_kwargs:
            cmd += ["--env-kwargs", *self.env_kwargs]
        if self.params:
            cmd += ["-params", *self.params]
        return cmd


P, A = "ASMP-Go1-Passive-v0", "ASMP-Go1-Active-v0"
# The recipe of the seeded runs of benchmarks/asmp_paper.py: the critic, one μ per robot, weight −3.
PAPER_PASSIVE = ("privileged_critic:True", ROBOT_MU)
PAPER_ACTIVE = (*PAPER_PASSIVE, "reward_scale:-3.0")
# The same with the estimation reward's log form; −6: on the Passive-SE branches' estimates the mean log
# error is half the mean squared one (0.27 against 0.54), so −6 starts at the squared form's −3 penalty.
LOG_ACTIVE = (*PAPER_PASSIVE, "reward_scale:-6.0", "reward_form:'log'")


def run_of(folder: Path, env: str) -> str:
    """The first PPO run folder of ``env`` under a trial's log folder (or a kept run)."""
    return str(folder / "ppo" / f"{env}_1")


ROUGH_BASE = run_of(LOGS / "passive_rough_base_s0", P)  # trial passive_rough_base_s0's run
BASE_S0 = run_of(PAPER_LOGS / "passive_base_s0", P)  # the paper queue's seed-0 Passive-SE base


def seeded_pairs(tag: str, extra: tuple[str, ...], what: str) -> list[Trial]:
    """``passive_<tag>_s<k>`` and ``active_log_<tag>_s<k>`` for seeds 0, 1, 2: each seed's branches from its
    own paper-queue base with ``extra`` env kwargs, the Active-SE one with the log form."""
    trials = []
    for s in (0, 1, 2):
        base = dict(warm_start=run_of(PAPER_LOGS / f"passive_base_s{s}", P), seed=s, walk_checks=1_000_000,
                    before=f"+10M passive_base_s{s}")  # fmt: skip
        trials += [
            Trial(f"passive_{tag}_s{s}", P, f"passive_{tag}_s{s}", env_kwargs=(*PAPER_PASSIVE, *extra),
                  what=f"as paper/passive_s{s}, {what}", **base),
            Trial(f"active_log_{tag}_s{s}", A, f"passive_{tag}_s{s}", env_kwargs=(*LOG_ACTIVE, *extra),
                  what=f"as active_log_s{s}, {what}", **base),
        ]  # fmt: skip
    return trials


TRIALS = {
    t.name: t
    for t in [
        Trial("passive_robot", P, "passive_robot", env_kwargs=(ROBOT_MU,),
              what="Passive-SE 10M + 5M with one μ per robot"),
        Trial("active_robot", A, "passive_robot", env_kwargs=(ROBOT_MU,),
              what="Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −0.3"),
        Trial("active_robot_w1", A, "passive_robot", env_kwargs=(ROBOT_MU, "reward_scale:-1.0"),
              what="as active_robot, weight −1"),
        Trial("passive_tiles", P, "passive_tiles", what="Passive-SE 10M + 5M on tiles"),
        Trial("active_tiles", A, "passive_tiles", what="Active-SE from Passive-SE 10M, 5M, tiles, weight −0.3"),
        Trial("active_robot_w3", A, "passive_robot", env_kwargs=(ROBOT_MU, "reward_scale:-3.0"),
              what="as active_robot, weight −3"),
        Trial("passive_critic_robot", P, "passive_critic_robot", warm_start=PASSIVE_CRITIC_10M,
              env_kwargs=(ROBOT_MU,), params=(CRITIC,), what="privileged critic: Passive-SE 10M + 5M, one μ per robot"),
        Trial("active_critic_robot", A, "passive_critic_robot", warm_start=PASSIVE_CRITIC_10M,
              env_kwargs=(ROBOT_MU,), params=(CRITIC,),
              what="privileged critic: Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −0.3"),
        Trial("active_critic_robot_w1", A, "passive_critic_robot", warm_start=PASSIVE_CRITIC_10M,
              env_kwargs=(ROBOT_MU, "reward_scale:-1.0"), params=(CRITIC,),
              what="privileged critic: Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −1"),
        Trial("active_critic_robot_w3", A, "passive_critic_robot", warm_start=PASSIVE_CRITIC_10M,
              env_kwargs=(ROBOT_MU, "reward_scale:-3.0"), params=(CRITIC,),
              what="privileged critic: Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −3"),
        Trial("active_robot_w10", A, "passive_robot", env_kwargs=(ROBOT_MU, "reward_scale:-10.0"),
              what="as active_robot, weight −10"),
        # Longer runs: the 5M trials go on for 10M more from their final models (a new run, step 0).
        Trial("active_robot_w3_15m", A, "passive_robot_15m", steps=10_000_000,
              warm_start=str(LOGS / "active_robot_w3" / "ppo" / f"{A}_1"), env_kwargs=(ROBOT_MU, "reward_scale:-3.0"),
              before="+10M Passive-SE, +5M active_robot_w3", what="active_robot_w3 trained 10M more"),
        Trial("active_critic_robot_w10", A, "passive_critic_robot", warm_start=PASSIVE_CRITIC_10M,
              env_kwargs=(ROBOT_MU, "reward_scale:-10.0"), params=(CRITIC,),
              what="privileged critic: Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −10"),
        Trial("active_critic_robot_w3_15m", A, "passive_critic_robot_15m", steps=10_000_000,
              warm_start=str(LOGS / "active_critic_robot_w3" / "ppo" / f"{A}_2"),
              env_kwargs=(ROBOT_MU, "reward_scale:-3.0"), params=(CRITIC,),
              before="+10M Passive-SE, +5M active_critic_robot_w3", what="active_critic_robot_w3 trained 10M more"),
        Trial("passive_critic_robot_15m", P, "passive_critic_robot_15m", steps=10_000_000,
              warm_start=str(LOGS / "passive_critic_robot" / "ppo" / f"{P}_1"), env_kwargs=(ROBOT_MU,),
              params=(CRITIC,), before="+10M Passive-SE, +5M passive_critic_robot",
              what="passive_critic_robot trained 10M more"),
        # The estimator catches up: 2M steps more with the policy frozen (PPO's learning rate 0; the
        # concurrent estimator goes on learning from the rollouts), the same for the partner.
        Trial("active_critic_robot_w10_estfit", A, "passive_critic_robot_estfit", steps=2_000_000,
              warm_start=str(LOGS / "active_critic_robot_w10" / "ppo" / f"{A}_1"),
              env_kwargs=(ROBOT_MU, "reward_scale:-10.0"), params=(CRITIC, FROZEN_POLICY),
              before="+10M Passive-SE, +5M active_critic_robot_w10",
              what="active_critic_robot_w10, then 2M steps with the policy frozen: only the estimator learns"),
        Trial("passive_critic_robot_estfit", P, "passive_critic_robot_estfit", steps=2_000_000,
              warm_start=str(LOGS / "passive_critic_robot" / "ppo" / f"{P}_1"), env_kwargs=(ROBOT_MU,),
              params=(CRITIC, FROZEN_POLICY), before="+10M Passive-SE, +5M passive_critic_robot",
              what="passive_critic_robot, then 2M steps with the policy frozen: only the estimator learns"),
        Trial("passive_robot_15m", P, "passive_robot_15m", steps=10_000_000,
              warm_start=str(LOGS / "passive_robot" / "ppo" / f"{P}_1"), env_kwargs=(ROBOT_MU,),
              before="+10M Passive-SE, +5M passive_robot", what="passive_robot trained 10M more"),
        # The longer pair again, from the seed-0 branches of benchmarks/asmp_paper.py (kept, committed):
        # the same recipe as active_critic_robot_w3 on a base trained from scratch with the critic.
        Trial("active_paper_s0_15m", A, "passive_paper_s0_15m", steps=10_000_000,
              warm_start=run_of(PAPER_RUNS / "active_s0", A),
              env_kwargs=PAPER_ACTIVE,
              before="+10M passive_base_s0, +5M active_s0", what="the paper queue's active_s0 trained 10M more"),
        Trial("passive_paper_s0_15m", P, "passive_paper_s0_15m", steps=10_000_000,
              warm_start=run_of(PAPER_RUNS / "passive_s0", P),
              env_kwargs=PAPER_PASSIVE,
              before="+10M passive_base_s0, +5M passive_s0", what="the paper queue's passive_s0 trained 10M more"),
        Trial("active_paper_s0_estfit", A, "passive_paper_s0_estfit", steps=2_000_000,
              warm_start=run_of(PAPER_RUNS / "active_s0", A),
              env_kwargs=PAPER_ACTIVE, params=(FROZEN_POLICY,),
              before="+10M passive_base_s0, +5M active_s0",
              what="the paper queue's active_s0, then 2M steps with the policy frozen: only the estimator learns"),
        Trial("passive_paper_s0_estfit", P, "passive_paper_s0_estfit", steps=2_000_000,
              warm_start=run_of(PAPER_RUNS / "passive_s0", P),
              env_kwargs=PAPER_PASSIVE, params=(FROZEN_POLICY,),
              before="+10M passive_base_s0, +5M passive_s0",
              what="the paper queue's passive_s0, then 2M steps with the policy frozen: only the estimator learns"),
        # Against the falls, which are all on the evaluation's 4 cm world (the README's falls bullet):
        # 4M steps more on rougher tiles (flat, 3 cm, 4 cm: 2/3 of the tiles at ≥ 3 cm against 2/5 over
        # the default flat + 1–4 cm), then the estimator's catch-up with the policy frozen on the default tiles.
        Trial("active_paper_s0_rough", A, "passive_paper_s0_rough", steps=4_000_000,
              warm_start=run_of(PAPER_RUNS / "active_s0", A),
              env_kwargs=(*PAPER_ACTIVE, ROUGHER),
              before="+10M passive_base_s0, +5M active_s0",
              what="the paper queue's active_s0 trained 4M more on rougher tiles (flat, 3 and 4 cm)"),
        Trial("passive_paper_s0_rough", P, "passive_paper_s0_rough", steps=4_000_000,
              warm_start=run_of(PAPER_RUNS / "passive_s0", P),
              env_kwargs=(*PAPER_PASSIVE, ROUGHER),
              before="+10M passive_base_s0, +5M passive_s0",
              what="the paper queue's passive_s0 trained 4M more on rougher tiles (flat, 3 and 4 cm)"),
        Trial("active_paper_s0_rough_estfit", A, "passive_paper_s0_rough_estfit", steps=2_000_000,
              warm_start=run_of(LOGS / "active_paper_s0_rough", A),
              env_kwargs=PAPER_ACTIVE, params=(FROZEN_POLICY,),
              before="+10M passive_base_s0, +5M active_s0, +4M active_paper_s0_rough",
              what="active_paper_s0_rough, then 2M steps on the default tiles with the policy frozen"),
        Trial("passive_paper_s0_rough_estfit", P, "passive_paper_s0_rough_estfit", steps=2_000_000,
              warm_start=run_of(LOGS / "passive_paper_s0_rough", P),
              env_kwargs=PAPER_PASSIVE, params=(FROZEN_POLICY,),
              before="+10M passive_base_s0, +5M passive_s0, +4M passive_paper_s0_rough",
              what="passive_paper_s0_rough, then 2M steps on the default tiles with the policy frozen"),
        # The reward's form, on three seeds: the paper queue's Active-SE branches again from the same bases
        # (logs/paper/, the same 5M steps and walk checks), with the log-ratio error in place of the
        # squared one (asmp_envs.estimation.concurrent); compared with the queue's Passive-SE branches.
        *[Trial(f"active_log_s{s}", A, f"paper/passive_s{s}", warm_start=run_of(PAPER_LOGS / f"passive_base_s{s}", P),
                env_kwargs=LOG_ACTIVE, seed=s, walk_checks=1_000_000,
                before=f"+10M passive_base_s{s}", what=f"as paper/active_s{s}, the reward's log form, weight −6")
          for s in (0, 1, 2)],
        # Rougher tiles from the start: the paper queue's schedule (10M base with the critic, then 5M branches)
        # with two thirds of the tiles at >= 3 cm in every stage, against the falls on the 4 cm world.
        Trial("passive_rough_base_s0", P, "passive_rough_base_s0", steps=10_000_000, warm_start=None,
              env_kwargs=("privileged_critic:True", ROUGHER), walk_checks=1_000_000,
              what="Passive-SE from scratch with the critic on rougher tiles (flat, 3 and 4 cm)"),
        Trial("passive_roughbase_s0", P, "passive_roughbase_s0", warm_start=ROUGH_BASE,
              env_kwargs=(*PAPER_PASSIVE, ROUGHER), walk_checks=1_000_000, before="+10M passive_rough_base_s0",
              what="the recipe's Passive-SE branch, rougher tiles in base and branch"),
        Trial("active_roughbase_s0", A, "passive_roughbase_s0", warm_start=ROUGH_BASE,
              env_kwargs=(*PAPER_ACTIVE, ROUGHER), walk_checks=1_000_000, before="+10M passive_rough_base_s0",
              what="the recipe's Active-SE branch, rougher tiles in base and branch"),
        Trial("active_roughbase_log_s0", A, "passive_roughbase_s0", warm_start=ROUGH_BASE,
              env_kwargs=(*LOG_ACTIVE, ROUGHER), walk_checks=1_000_000,
              before="+10M passive_rough_base_s0", what="as active_roughbase_s0 with the reward's log form, weight −6"),
        # The concurrent estimator's lag (its own loss well above a refit's on the same behaviour): the pair
        # of seed 0 again with 4x the estimator's Adam steps per rollout, for both policies.
        Trial("passive_est4x_s0", P, "passive_est4x_s0", warm_start=BASE_S0,
              env_kwargs=PAPER_PASSIVE, params=(ESTIMATOR_4X,), walk_checks=1_000_000, before="+10M passive_base_s0",
              what="as paper/passive_s0, the estimator 128 Adam steps per rollout (not 32)"),
        Trial("active_log_est4x_s0", A, "passive_est4x_s0", warm_start=BASE_S0,
              env_kwargs=LOG_ACTIVE, params=(ESTIMATOR_4X,),
              walk_checks=1_000_000, before="+10M passive_base_s0",
              what="as active_log_s0, the estimator 128 Adam steps per rollout (not 32)"),
        # Against the trips on 4 cm bumps at high μ: walk-these-ways' swing-height term (feet_clearance,
        # its scale −30; the paper's reward has none), switched on for both branches, on three seeds.
        *seeded_pairs("clear", (FEET_CLEARANCE,), "with the feet_clearance term (−30)"),
        # Both levers against the falls at once: the rough base's branches with the swing-height term.
        Trial("passive_roughbase_clear_s0", P, "passive_roughbase_clear_s0", warm_start=ROUGH_BASE,
              env_kwargs=(*PAPER_PASSIVE, ROUGHER, FEET_CLEARANCE), walk_checks=1_000_000,
              before="+10M passive_rough_base_s0", what="as passive_roughbase_s0, with the feet_clearance term (−30)"),
        Trial("active_roughbase_log_clear_s0", A, "passive_roughbase_clear_s0", warm_start=ROUGH_BASE,
              env_kwargs=(*LOG_ACTIVE, ROUGHER, FEET_CLEARANCE), walk_checks=1_000_000,
              before="+10M passive_rough_base_s0",
              what="as active_roughbase_log_s0, with the feet_clearance term (−30)"),
        # The friction range: μ up to 2 in the branches (the base and the evaluation grid: up to 3), so that
        # neither the estimator nor the estimation reward is spent on the high μ where a foot hardly slips.
        Trial("passive_mu2_s0", P, "passive_mu2_s0", warm_start=BASE_S0,
              env_kwargs=(*PAPER_PASSIVE, MU_TO_2), walk_checks=1_000_000, before="+10M passive_base_s0",
              what="as paper/passive_s0, μ from U(0.25, 2.0) in the branch"),
        Trial("active_log_mu2_s0", A, "passive_mu2_s0", warm_start=BASE_S0,
              env_kwargs=(*LOG_ACTIVE, MU_TO_2), walk_checks=1_000_000, before="+10M passive_base_s0",
              what="as active_log_s0, μ from U(0.25, 2.0) in the branch"),
        # The commands: forward walks only in the branches (vx from U(0.5, 1.5), the default U(−1, 1.5)), so
        # that the concurrent estimator learns from walks like the evaluation's 1 m/s ones (under sampled
        # commands its loss is 1.4x a refit's, at 1 m/s 5x: estimation_sampled/).
        *seeded_pairs("fwd", (FORWARD,), "forward commands vx ∈ [0.5, 1.5] in the branch"),
    ]
}  # fmt: skip
# The from-scratch runs of the setup issue, 10M steps each, tiles, weight −0.3 (label -> partner).
SETUP_ROWS = {
    "active": ("passive", "Active-SE from scratch, 10M, tiles, weight −0.3"),
    "active_critic": ("passive_critic", "privileged critic, Active-SE from scratch, 10M, tiles"),
    "active_history": ("passive_history", "policy sees 30 observations, Active-SE from scratch, 10M, tiles"),
}


def _trials_log(out: Path = OUT) -> dict:
    path = out / "trials.json"
    return json.loads(path.read_text()) if path.is_file() else {}


def train(trial: Trial) -> None:
    final = trial.run_dir / f"{trial.env}.zip"
    if final.is_file():
        print(f"{trial.name}: trained ({final})")
        return
    cmd = trial.command()
    ckpt = latest_checkpoint(trial.run_dir) if trial.run_dir.is_dir() else None
    if ckpt is not None:  # go on from the checkpoint in a new run folder; the lr schedule restarts
        done = int(ckpt.stem.split("_")[2])
        cmd = [c for c in cmd if c not in ("--warm-start", trial.warm_start)]
        cmd[cmd.index("-n") + 1] = str(trial.steps - done)
        cmd += ["-i", str(ckpt)]
        print(f"{trial.name}: resuming from {ckpt}")
    print(f"{trial.name}: {' '.join(['python', *cmd])}", flush=True)
    t0 = time.time()
    subprocess.run([sys.executable, *cmd], cwd=ROOT, check=True)
    log = _trials_log(trial.out)
    entry = log.get(trial.name, {"train_minutes": 0.0})
    entry.update(
        command="python " + shlex.join(trial.command()), steps=trial.steps, run=str(trial.run_dir), what=trial.what
    )
    entry["train_minutes"] = entry.get("train_minutes", 0.0) + (time.time() - t0) / 60
    log[trial.name] = entry
    trial.out.mkdir(parents=True, exist_ok=True)
    (trial.out / "trials.json").write_text(json.dumps(log, indent=1) + "\n")


def evaluate(trial: Trial, extra: tuple[str, ...] = ()) -> None:
    cmd = ["-m", "zoo.evaluate_estimation", str(trial.run_dir), "--labels", trial.name]
    cmd += ["--out", str(trial.out / "estimation"), "--no-summary", *extra]  # the tables come from the run JSONs
    subprocess.run([sys.executable, *cmd], cwd=ROOT, check=True)


def _row(name: str, label: str, partner: str, what: str, folder: Path, steps: str, minutes: str) -> str | None:
    path, ref_path = folder / f"{label}.json", folder / f"{partner}.json"
    if partner.startswith("paper/"):  # a run of benchmarks/asmp_paper.py
        ref_path = ROOT / PAPER_RUNS.parent / "estimation" / f"{partner.removeprefix('paper/')}.json"
    if not path.is_file() or not ref_path.is_file():
        return None
    r, ref = json.loads(path.read_text()), json.loads(ref_path.read_text())
    g, rg = r["on_policy"]["grid"], ref["on_policy"]["grid"]
    on = g["friction_loss"] / rg["friction_loss"]
    refit = r["refit"]["grid"]["friction_loss"] / ref["refit"]["grid"]["friction_loss"]
    cells = [
        f"`{name}`", what, partner, steps, minutes,
        f"{on:.2f} ({g['friction_loss']:.3f})", f"{refit:.2f} ({r['refit']['grid']['friction_loss']:.3f})",
        f"{g['spearman_mu']:.2f} / {r['refit']['grid']['spearman_mu']:.2f}",
        f"{g['mean_speed_error']:.3f}", f"{g['falls_at_mu_ge_0.5']} of {g['robots']}",
        f"{g['torque_penalty'] / rg['torque_penalty']:.2f}",
        f"{g['foot_slip_speed']:.3f} ({rg['foot_slip_speed']:.3f})",
    ]  # fmt: skip
    return "| " + " | ".join(cells) + " |"


def table() -> str:
    lines = [
        "| trial | what | compared with | env steps | train min | friction loss on-policy, ratio (abs.) "
        "| friction loss refit, ratio (abs.) | ρ(μ̂, μ) on-policy / refit | \\|vx − 1\\| (m/s) | falls μ ≥ 0.5 "
        "| torque ratio | foot slip m/s (partner) |",
        "|" + "---|" * 12,
    ]
    log = _trials_log()
    for label, (partner, what) in SETUP_ROWS.items():
        row = _row(f"setup/{label}", label, partner, what, SETUP, "10M", "see setup")
        if row:
            lines.append(row)
    # The seeded runs of benchmarks/asmp_paper.py use the recipe on a base trained from scratch with the critic.
    paper = ROOT / PAPER_RUNS.parent
    paper_log = _trials_log(paper)
    for path in sorted((paper / "estimation").glob("*_s[0-9]*.json")):
        label, seed = path.stem, path.stem.rsplit("_s", 1)[1]
        e = paper_log.get(label, {})
        minutes = f"{e['train_minutes']:.0f}" if "train_minutes" in e else "–"
        what = f"the paper queue, seed {seed}: {e.get('what', '')}"
        row = _row(f"paper/{label}", label, f"passive_s{seed}", what, path.parent, f"5M (+10M base_s{seed})", minutes)
        if row and not label.startswith("nose"):  # No-SE has no estimator of its own to compare
            lines.append(row)
    for t in TRIALS.values():
        e = log.get(t.name, {})
        steps = f"{t.steps / 1e6:g}M" + (f" ({t.before})" if t.warm_start else "")
        minutes = f"{e['train_minutes']:.0f}" if "train_minutes" in e else "–"
        row = _row(t.name, t.name, t.partner, t.what, OUT / "estimation", steps, minutes)
        if row:
            lines.append(row)
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("action", choices=["run", "table", "list"])
    p.add_argument("trials", nargs="*")
    args = p.parse_args(argv)
    unknown = [t for t in args.trials if t not in TRIALS]
    if unknown:
        p.error(f"unknown trials {unknown}; known: {', '.join(TRIALS)}")
    if args.action == "list":
        for t in TRIALS.values():
            print(f"{t.name}: {t.what}\n    python {shlex.join(t.command())}")
    elif args.action == "table":
        print(table())
    else:
        for name in args.trials:
            train(TRIALS[name])
            evaluate(TRIALS[name])
        print(table())


if __name__ == "__main__":
    main()
