"""benchmarks/falls_true_estimate.py: the same robots counted with the policy reading ê, then the truth."""

import importlib.util
import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
spec = importlib.util.spec_from_file_location("falls_true_estimate", ROOT / "benchmarks" / "falls_true_estimate.py")
falls_true_estimate = importlib.util.module_from_spec(spec)
spec.loader.exec_module(falls_true_estimate)
AGENTS = ROOT / "trained_agents" / "ppo"


def test_both_counts_cover_the_same_robots_and_a_policy_without_an_estimate_is_refused(tmp_path, monkeypatch):
    seen = []
    real = falls_true_estimate.rollout

    def spy(agent, *args, **kwargs):
        seen.append(agent.estimation.variant)
        return real(agent, *args, **kwargs)

    monkeypatch.setattr(falls_true_estimate, "rollout", spy)
    out = tmp_path / "falls.json"
    args = ["--labels", "active", "--frictions", "0.5", "2", "--robots", "2", "--seconds", "1", "--out", str(out)]
    res = falls_true_estimate.main([str(AGENTS / "ASMP-Go1-Active-v0_1"), *args])
    assert seen == ["active", "oracle"]  # the second count's policy reads the true parameters
    assert json.loads(out.read_text())["agents"].keys() == {"active"}
    for part in ("own_estimate", "true_parameters"):
        r = res["agents"]["active"][part]
        assert r["robots"] == 4 and set(r["falls_by_mu"]) == {"0.5", "2"}
        assert sum(r["falls_by_mu"].values()) == r["falls"]
    with pytest.raises(SystemExit):
        falls_true_estimate.main([str(AGENTS / "ASMP-Go1-NoSE-v0_1"), "--robots", "1", "--seconds", "1"])
