"""Figures of estimation results: error histograms (Figure 5b), estimate against true μ."""

from __future__ import annotations

from typing import Any

import numpy as np

from asmp_envs.estimation.metrics import HIST_EDGES


def plot(results: dict[str, dict[str, Any]], out_dir) -> list:
    """Error histograms per variant (Figure 5b), estimate vs true μ, and the loss ratios."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    paths = []
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for row, measure in enumerate(("on_policy", "refit")):
        for col, name in enumerate(("friction", "roughness")):
            ax = axes[row, col]
            edges = HIST_EDGES[name]
            mids = (edges[:-1] + edges[1:]) / 2
            for label, r in results.items():
                counts = np.asarray(r[measure]["grid"]["error_histogram"][name], float)
                ax.plot(mids, counts / max(counts.sum(), 1), label=label)
            unit = "" if name == "friction" else " (m)"
            ax.set(
                xlabel=f"estimate − true {name}{unit}", ylabel="fraction", title=f"{measure.replace('_', '-')}: {name}"
            )
            ax.legend(fontsize=7)
    fig.tight_layout()
    paths.append(out_dir / "error_histograms.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    for ax, measure in zip(axes, ("on_policy", "refit"), strict=True):
        for label, r in results.items():
            rows = r[measure]["grid"]["friction_by_mu"]
            mu = [x["mu"] for x in rows]
            ax.errorbar(mu, [x["mean_estimate"] for x in rows], yerr=[x["std_estimate"] for x in rows],
                        fmt="o-", capsize=2, label=label)  # fmt: skip
        ax.plot([0, 3], [0, 3], "k--", lw=0.8)
        ax.set(xlabel="true μ", ylabel="estimated μ (mean ± std)", title=f"{measure.replace('_', '-')} estimate vs μ")
        ax.legend(fontsize=7)
    fig.tight_layout()
    paths.append(out_dir / "friction_estimate_vs_mu.png")
    fig.savefig(paths[-1], dpi=100)
    plt.close(fig)
    return paths
