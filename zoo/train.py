"""Train an agent: rl-zoo3's ``train`` CLI with this project's defaults.

    python -m zoo.train --algo ppo                          # ASMP-Go1-Active-v0, zoo/hyperparams/ppo.yml
    python -m zoo.train --algo ppo --env ASMP-Go1-Passive-v0 -n 2000000 --seed 1 -tb runs/
    python -m zoo.train --algo ppo --env ASMP-Go1-Active-v0 -i logs/ppo/ASMP-Go1-Active-v0_1/rl_model_1000000_steps.zip
    python -m zoo.train --resume logs/ppo/ASMP-Go1-Active-v0_1    # continue from the last checkpoint
    python -m zoo.train --env ASMP-Go1-Active-v0 --warm-start logs/ppo/ASMP-Go1-Passive-v0_1  # from Passive
    python -m zoo.train --env ASMP-Go1-Passive-v0 --walk-checks 1000000   # training curves in walk_checks.json

Every rl-zoo3 flag works (``-f``, ``-P``, ``--env-kwargs``, ``-params``, ``-optimize``,
``--storage``...). The run folder is rl-zoo3's: ``logs/<algo>/<env>_<N>/`` with the model,
``estimator.pt``, ``<env>/vecnormalize.pkl`` and ``<env>/config.yml``.

``-i`` / ``--resume`` continue a run of the same env id; continuing another variant's run is
refused. ``--warm-start RUN`` is the deliberate way: a new run (step 0, its own schedule) that
starts from RUN's final model (else its newest complete checkpoint), normalisation and
estimator, and writes what it took to ``warm_start.json`` in the new run folder.
``--stage estimator`` / ``--stage policy`` make a run one stage of RMA's and A-RMA's staged
schedule (Kumar et al. 2021, 2022), after a joint stage that trained both: ``estimator`` freezes
the policy (PPO's learning rate 0, the observation and return normalisation fixed) while the
concurrent estimator goes on learning from rollouts it acts in itself; ``policy`` freezes the
estimator (no estimator updates) while the policy fine-tunes, rewarded for making *that*
estimator right. Both need ``--warm-start`` (or ``-i``) and an ASMP id; the stage is written to
``stage.json`` in the run folder. ``--deterministic-rollouts`` (with ``--stage estimator`` only)
makes the frozen policy act with its mean action, as every evaluation does, so that the estimator
learns from the histories it will be scored and used on. ``--estimator-lr-schedule linear`` decays
the estimator's Adam step size to 0 over the run (``constant``, the default, keeps the config's),
so that the estimator a run ends with is not the last step of a noisy walk.
A warm start to a longer estimator history (``--env-kwargs history_length:60`` from a run of 30)
widens the source's estimator: its weights on the last 30 observations, 0 on the older ones, so
that it starts computing what the source's did. ``--fresh-estimator`` (with ``--warm-start``) takes
the source's policy and normalisation but not its estimator: the run's own starts from
initialisation (any history length).
``--walk-checks N`` runs ``zoo.walk_check`` every N env steps (64 held-out robots at 1 m/s: speed
error, falls, estimate error) into ``<run>/walk_checks.json``, carried over by ``-i``.
"""

from __future__ import annotations

import sys
from importlib import resources
from pathlib import Path

import gymnasium as gym
import rl_zoo3.train

import asmp_envs  # noqa: F401  (registers the ids)
from asmp_envs.agents import run_env_id
from asmp_envs.checkpoints import latest_checkpoint
from asmp_envs.estimation.training import ESTIMATOR_LR_SCHEDULES
from zoo.exp_manager import STAGES, ASMPExperimentManager

DEFAULT_ENV = "ASMP-Go1-Active-v0"
DEFAULT_EVAL_FREQ = 2_000_000  # env steps (all robots)
DEFAULT_SAVE_FREQ = 1_000_000


def hyperparams_file(algo: str) -> Path:
    """The packaged ``zoo/hyperparams/<algo>.yml`` (inside the installed package, so that
    ``python -m zoo.train`` works from any folder)."""
    folder = resources.files("zoo") / "hyperparams"
    conf = folder / f"{algo}.yml"
    if not conf.is_file():
        known = sorted(p.name.removesuffix(".yml") for p in folder.iterdir() if p.name.endswith(".yml"))
        raise SystemExit(f"no hyperparameters for --algo {algo}: {conf} does not exist (known: {', '.join(known)})")
    return Path(str(conf))  # a regular file on disk: setuptools installs the package unzipped


def _has(argv: list[str], *flags: str) -> bool:
    return any(a in flags or any(a.startswith(f + "=") for f in flags) for a in argv)


def _value(argv: list[str], *flags: str) -> str | None:
    for i, a in enumerate(argv):
        if a in flags and i + 1 < len(argv):
            return argv[i + 1]
        for f in flags:
            if a.startswith(f + "="):
                return a.split("=", 1)[1]
    return None


def _remove(argv: list[str], flag: str) -> None:
    """Take ``flag`` and its value (``flag value`` or ``flag=value``) out of ``argv``: ours, not rl-zoo3's."""
    i = next(i for i, a in enumerate(argv) if a == flag or a.startswith(flag + "="))
    del argv[i : i + (1 if "=" in argv[i] else 2)]


def registered_run_env_id(run_dir: Path) -> str | None:
    """The env id of an rl-zoo3 run folder ``<env>_<N>``, or None if it is not a registered id."""
    name = run_env_id(run_dir)
    return name if name in gym.registry else None


def build_argv(argv: list[str]) -> list[str]:
    """rl-zoo3 arguments with our defaults filled in (explicit flags always win)."""
    argv = list(argv)
    if _has(argv, "--resume"):
        i = argv.index("--resume")
        run_dir = Path(argv[i + 1])
        del argv[i : i + 2]
        ckpt = latest_checkpoint(run_dir)
        if ckpt is None:
            raise SystemExit(f"--resume: no rl_model_<N>_steps.zip in {run_dir}")
        argv += ["-i", str(ckpt)]
        if not _has(argv, "--env"):
            argv += ["--env", run_env_id(run_dir)]
        if not _has(argv, "--algo"):
            argv += ["--algo", run_dir.parent.name]
        print(f"Resuming from {ckpt}")
    ASMPExperimentManager.warm_start = None
    if _has(argv, "--warm-start"):
        source = _value(argv, "--warm-start")
        if source is None or _has(argv, "-i", "--trained-agent"):
            raise SystemExit("--warm-start takes one run folder and does not combine with -i / --resume")
        if not Path(source).is_dir():
            raise SystemExit(f"--warm-start: run folder {source} does not exist")
        _remove(argv, "--warm-start")
        ASMPExperimentManager.warm_start = source
    ASMPExperimentManager.fresh_estimator = "--fresh-estimator" in argv
    if ASMPExperimentManager.fresh_estimator:
        if ASMPExperimentManager.warm_start is None:
            raise SystemExit("--fresh-estimator needs --warm-start: it leaves the source's estimator out of the start")
        argv.remove("--fresh-estimator")
    ASMPExperimentManager.stage = None
    if _has(argv, "--stage"):
        stage = _value(argv, "--stage")
        if stage not in STAGES:
            raise SystemExit(f"--stage takes one of {', '.join(STAGES)}, got {stage!r}")
        if ASMPExperimentManager.warm_start is None and not _has(argv, "-i", "--trained-agent"):
            raise SystemExit(f"--stage {stage} continues a trained run: pass --warm-start RUN (or -i / --resume)")
        _remove(argv, "--stage")
        ASMPExperimentManager.stage = stage
    ASMPExperimentManager.deterministic_rollouts = "--deterministic-rollouts" in argv
    if ASMPExperimentManager.deterministic_rollouts:
        if ASMPExperimentManager.stage != "estimator":
            raise SystemExit("--deterministic-rollouts needs --stage estimator: a policy that learns must explore")
        argv.remove("--deterministic-rollouts")
    ASMPExperimentManager.estimator_lr_schedule = None
    if _has(argv, "--estimator-lr-schedule"):
        schedule = _value(argv, "--estimator-lr-schedule")
        if schedule not in ESTIMATOR_LR_SCHEDULES:
            known = ", ".join(ESTIMATOR_LR_SCHEDULES)
            raise SystemExit(f"--estimator-lr-schedule takes one of {known}, got {schedule!r}")
        _remove(argv, "--estimator-lr-schedule")
        ASMPExperimentManager.estimator_lr_schedule = schedule
    ASMPExperimentManager.walk_check_every = None
    if _has(argv, "--walk-checks"):
        value = _value(argv, "--walk-checks")
        if value is None or not value.isdigit() or int(value) <= 0:
            raise SystemExit(f"--walk-checks takes a positive number of env steps, got {value!r}")
        _remove(argv, "--walk-checks")
        ASMPExperimentManager.walk_check_every = int(value)
    algo = _value(argv, "--algo") or "ppo"
    if not _has(argv, "--algo"):
        argv += ["--algo", algo]
    if not _has(argv, "--env"):
        argv += ["--env", DEFAULT_ENV]
    trained = _value(argv, "-i", "--trained-agent")
    if trained is not None:
        source_env = registered_run_env_id(Path(trained).parent)
        env = _value(argv, "--env")
        if source_env is not None and source_env != env:
            raise SystemExit(
                f"{trained} is a run of {source_env}; this run trains {env}. Continuing another variant's run "
                f"is refused: pass --warm-start {Path(trained).parent} to start a new {env} run from its weights"
            )
    if not _has(argv, "--gym-packages"):
        argv += ["--gym-packages", "asmp_envs"]
    if not _has(argv, "-conf", "--conf-file"):
        conf = hyperparams_file(algo)
        if conf.is_relative_to(Path.cwd()):  # recorded in args.yml: keep it valid in another checkout
            conf = conf.relative_to(Path.cwd())
        argv += ["-conf", str(conf)]
    if not _has(argv, "-P", "--progress"):
        argv += ["-P"]
    # rl-zoo3's defaults (evaluate 5 episodes every 25k steps, no checkpoints) cost half the
    # throughput on the batched env: evaluate every 2M steps, checkpoint every 1M for --resume
    # (benchmarks/results/train_defaults_cost.json measures what they cost).
    if not _has(argv, "--eval-freq"):
        argv += ["--eval-freq", str(DEFAULT_EVAL_FREQ)]
    if not _has(argv, "--save-freq"):
        argv += ["--save-freq", str(DEFAULT_SAVE_FREQ)]
    return argv


def main(argv: list[str] | None = None) -> None:
    args = build_argv(sys.argv[1:] if argv is None else argv)
    rl_zoo3.train.ExperimentManager = ASMPExperimentManager  # type: ignore[misc]  # rl-zoo3's CLI, our manager
    sys.argv = [sys.argv[0], *args]
    rl_zoo3.train.train()


if __name__ == "__main__":
    main()
