"""The learning-setup measurements as one markdown table, from the committed result files.

    python benchmarks/asmp_setup_table.py        # prints the table of benchmarks/results/asmp/setup/

Reads each ``<name>_ttw.json`` (a ``time_to_walk.py --total-steps`` run: steps to walk, the
concurrent estimator's held-out R² at the last check) and ``estimation/summary.json``
(``zoo.evaluate_estimation``: friction and roughness losses as ratios to Passive-SE, torque,
slip, tracking, falls).
"""

from __future__ import annotations

import json
from pathlib import Path

ROOT = Path(__file__).parent / "results"
SETUP = ROOT / "asmp" / "setup"
RUNS = {  # label in estimation/summary.json -> time-to-walk file
    "passive": ROOT / "time_to_walk.json",
    "active": SETUP / "active_base_ttw.json",
    "passive_critic": SETUP / "passive_critic_ttw.json",
    "active_critic": SETUP / "active_critic_ttw.json",
    "passive_history": SETUP / "passive_history_ttw.json",
    "active_history": SETUP / "active_history_ttw.json",
}


def _f(x, fmt: str = ".2f") -> str:
    return "–" if x is None else format(x, fmt)


def main() -> None:
    summary_path = SETUP / "estimation" / "summary.json"
    table = json.loads(summary_path.read_text())["table"] if summary_path.is_file() else {}
    print(
        "| run | walked at (M steps) | R² μ / rough / vx (concurrent, last check) | friction loss on-policy "
        "(grid / tiled) | friction loss refit (grid / tiled) | roughness loss on-policy | ρ(μ̂, μ) on-policy "
        "| torque penalty (ratio) | foot slip (m/s) | speed error at 1 m/s | falls μ ≥ 0.5 |"
    )
    print("|" + "---|" * 11)
    for label, ttw_path in RUNS.items():
        if not ttw_path.is_file():
            continue
        ttw = json.loads(ttw_path.read_text())
        walked = ttw["walked_at"]["timesteps"] / 1e6 if ttw.get("walked_at") else None
        last = ttw["checks"][-1]
        r2 = " / ".join(_f(last.get(f"heldout_r2_{k}")) for k in ("friction", "roughness", "lin_vel_x"))
        row = table.get(label, {})

        def pair(measure: str, key: str, row=row) -> str:
            return f"{_f(row.get(f'{measure}_grid_{key}'))} / {_f(row.get(f'{measure}_tiled_{key}'))}"

        cells = [
            f"{label} ({last['timesteps'] / 1e6:.1f}M)",
            _f(walked),
            r2,
            pair("on_policy", "friction_loss_ratio"),
            pair("refit", "friction_loss_ratio"),
            _f(row.get("on_policy_grid_roughness_loss_ratio")),
            _f(row.get("on_policy_grid_spearman_mu")),
            f"{_f(row.get('torque_penalty'))} ({_f(row.get('torque_ratio'))})",
            _f(row.get("foot_slip_speed"), ".3f"),
            _f(row.get("mean_speed_error"), ".3f"),
            f"{row.get('falls_at_mu_ge_0_5', '–')} of {row.get('robots', '–')}",
        ]
        print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
