"""The layout's promise: what lies below the zoo imports without it."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent

BLOCKED = "import sys\nfor name in ('zoo', 'rl_zoo3'):\n    sys.modules[name] = None  # importing it now fails\n"


def test_agent_loading_needs_neither_the_zoo_nor_rl_zoo3():
    code = BLOCKED + "import asmp_envs.agents\nprint(asmp_envs.agents.algorithm_class('ppo').__name__)"
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "PPO"
