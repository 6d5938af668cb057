"""Wall-clock and env steps until Passive-SE walks, trained from scratch with the committed config.

    python benchmarks/time_to_walk.py                    # cap 60 min, check every 1M steps
    python benchmarks/time_to_walk.py --max-minutes 5 --check-every 200000 --out /tmp/ttw.json
    python benchmarks/time_to_walk.py --env ASMP-Go1-Active-v0 --total-steps 10000000   # walk, then on to 10M
    python benchmarks/time_to_walk.py ... --resume logs/time_to_walk/ppo/ASMP-Go1-Passive-v0_1  # go on, same --out

Trains ``ASMP-Go1-Passive-v0`` (or ``--env``) with ``python -m zoo.train``'s defaults (zoo/hyperparams/ppo.yml) and,
every ``--check-every`` steps, runs 64 held-out robots (held-out world and seeds, μ in
[0.5, 3.0], command vx = 1.0 m/s, 20 s episodes). "Walks" means a mean forward-speed error
under 0.2 m/s and no fall. Writes benchmarks/results/time_to_walk.json and time_to_walk.png;
the check's own time is excluded from the training wall-clock. A resumed run keeps the checks of
``--out`` up to its checkpoint and counts the wall-clock on from there. Not part of CI.
"""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from zoo import train
from zoo.exp_manager import ASMPExperimentManager
from zoo.walk_check import WalkCheck, plot_checks

ENV_ID = "ASMP-Go1-Passive-v0"
RESULTS = Path(__file__).parent / "results"


class TimeToWalkCheck(WalkCheck):
    """zoo.walk_check's callback, with this benchmark's figure written beside the JSON."""

    def write(self) -> None:
        super().write()
        plot_checks(self.rows, self.out.with_suffix(".png"), self.env_id)


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--max-minutes", type=float, default=60.0)
    p.add_argument("--check-every", type=int, default=1_000_000)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--log-folder", default="logs/time_to_walk")
    p.add_argument("--out", type=Path, default=RESULTS / "time_to_walk.json")
    p.add_argument("--save-freq", type=int, default=2_000_000)
    p.add_argument("--env", default=ENV_ID)
    p.add_argument(
        "--total-steps",
        type=int,
        default=None,
        help="train on after walking until this many steps (one run, both measures)",
    )
    args, extra = p.parse_known_args()
    command = shlex.join(["python", "benchmarks/time_to_walk.py", *sys.argv[1:]])
    check = TimeToWalkCheck(
        args.check_every, args.max_minutes, args.out, total_steps=args.total_steps, env_id=args.env, command=command
    )
    ASMPExperimentManager.extra_callbacks = [check]
    train.main(
        ["--algo", "ppo", "--env", args.env, "--seed", str(args.seed), "-n", str(10**9), "-f", args.log_folder,
         "--eval-freq", "-1", "--save-freq", str(args.save_freq), *extra]
    )  # fmt: skip
    check.write()
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
