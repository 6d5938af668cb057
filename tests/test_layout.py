"""The layout's promise: what lies below the zoo imports without it."""

import configparser
import re
import subprocess
import sys
from pathlib import Path

import pytest

from asmp_envs.extras import require

ROOT = Path(__file__).resolve().parent.parent

BLOCKED = "import sys\nfor name in ('zoo', 'rl_zoo3'):\n    sys.modules[name] = None  # importing it now fails\n"


def test_agent_loading_needs_neither_the_zoo_nor_rl_zoo3():
    code = BLOCKED + "import asmp_envs.agents\nprint(asmp_envs.agents.algorithm_class('ppo').__name__)"
    proc = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.strip() == "PPO"


def _setup_cfg() -> configparser.ConfigParser:
    cfg = configparser.ConfigParser()
    cfg.read(ROOT / "setup.cfg")
    return cfg


def test_plain_install_has_the_project_package_list_and_what_zoo_train_imports():
    cfg = _setup_cfg()
    lines = [s.strip() for s in cfg["options"]["install_requires"].splitlines()]
    names = {re.split(r"[<>=\[ ]", s)[0].lower().replace("_", "-") for s in lines if s and not s.startswith("#")}
    project = {"gymnasium", "stable-baselines3", "mujoco", "dm-control", "torch", "numpy", "opencv-python-headless",
               "tensorboard"}  # fmt: skip
    assert project <= names, project - names
    assert {"rl-zoo3", "sb3-contrib", "pyyaml", "matplotlib"} <= names  # zoo.train and its figures


def test_a_missing_optional_part_names_its_extra():
    assert require("json", "planning").dumps([1]) == "[1]"
    with pytest.raises(ImportError, match=r"pip install 'asmp-gym\[planning\]'"):
        require("no_such_module_for_asmp", "planning", "cost curves")
    # and every extra named in the code exists in setup.cfg
    extras = set(_setup_cfg()["options.extras_require"])
    used = set()
    for path in [*ROOT.glob("asmp_envs/**/*.py"), *ROOT.glob("zoo/*.py")]:
        used |= set(re.findall(r"require\(\s*\"[\w.]+\",\s*\"(\w+)\"", path.read_text()))
    assert used and used <= extras, used - extras


def test_the_result_files_the_drivers_keep_are_not_ignored_by_git():
    """The drivers keep runs in ``runs/`` folders under ``benchmarks/results`` (what the figures
    and agents are made from, and what resumes a queue in a later session): git must track them."""
    if not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    kept = [
        "benchmarks/results/asmp/paper/runs/active_s0/ppo/ASMP-Go1-Active-v0_1/ASMP-Go1-Active-v0.zip",
        "benchmarks/results/asmp/paper/runs/active_s0/ppo/ASMP-Go1-Active-v0_1/estimator.pt",
        "benchmarks/results/algorithms/runs/ppo_seed0.json",
        "trained_agents/ppo/ASMP-Go1-Active-v0_1/ASMP-Go1-Active-v0.zip",
    ]
    proc = subprocess.run(["git", "check-ignore", "--no-index", *kept], cwd=ROOT, capture_output=True, text=True)
    assert proc.stdout.strip() == "", f"ignored by git: {proc.stdout}"


def _imports(path: Path) -> set[str]:
    import ast

    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
    return names


def test_imports_point_one_way():
    """sim <- tasks <- envs <- estimation <- (vision <- planning); the zoo is above all of them."""
    forbidden = {
        "asmp_envs/sim": ("asmp_envs.tasks", "asmp_envs.envs", "asmp_envs.estimation", "asmp_envs.vision",
                          "asmp_envs.planning", "zoo"),
        "asmp_envs/tasks": ("asmp_envs.envs", "asmp_envs.estimation", "asmp_envs.vision", "asmp_envs.planning", "zoo"),
        "asmp_envs/estimation": ("asmp_envs.vision", "asmp_envs.planning", "zoo"),
        "asmp_envs/vision": ("asmp_envs.planning", "zoo"),
        "asmp_envs/planning": ("zoo",),
    }  # fmt: skip
    bad = []
    for folder, names in forbidden.items():
        for path in sorted((ROOT / folder).glob("*.py")):
            bad += [f"{path.relative_to(ROOT)} imports {m}" for m in _imports(path) if m.startswith(names)]
    assert not bad, bad


def test_result_files_name_no_folder_of_the_machine_that_made_them():
    import re

    pattern = re.compile(r'"(/(?:work|home|root|tmp|Users|mnt)/[^"]*)"|(?:^|\s)(/(?:work|home|root|tmp|Users)/\S+)')
    bad = []
    for top in ("benchmarks/results", "trained_agents"):
        for path in (ROOT / top).rglob("*"):
            if path.suffix in {".json", ".yml", ".md", ".txt"} and path.is_file():
                for m in pattern.finditer(path.read_text(errors="replace")):
                    bad.append(f"{path.relative_to(ROOT)}: {m.group(0).strip()[:80]}")
    assert not bad, bad[:10]


def test_recorded_paths_are_relative_to_the_repository():
    from asmp_envs.commands import REPOSITORY, recorded_command, shown_path

    assert shown_path(REPOSITORY / "trained_agents" / "x") == "trained_agents/x"
    assert shown_path(REPOSITORY.parent / "data" / "x") == "../data/x"
    assert shown_path("data/x") == "data/x"
    cmd = recorded_command("m", ["--train", f"a={REPOSITORY.parent / 'data'}", str(REPOSITORY / "c.yml")])
    assert cmd == "python -m m --train a=../data c.yml"


def test_no_file_is_committed_twice_in_the_runs_and_the_shipped_agents():
    import hashlib

    def digests(top: str, pattern: str) -> dict[str, str]:
        out = {}
        for path in (ROOT / top).glob(pattern):
            if path.is_file() and not path.is_symlink():
                out[hashlib.sha256(path.read_bytes()).hexdigest()] = str(path.relative_to(ROOT))
        return out

    shipped = digests("trained_agents", "**/*")
    runs = digests("benchmarks/results", "**/runs/**/*")
    twice = sorted(f"{shipped[h]} = {runs[h]}" for h in set(shipped) & set(runs))
    assert not twice, twice  # the shipped agent links to its kept run instead
