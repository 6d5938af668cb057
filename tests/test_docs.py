"""Every command the READMEs show still exists: each module or script they run answers --help."""

import re
import subprocess
import sys

import pytest

from tests.conftest import ROOT, subprocess_env

READMES = [ROOT / "README.md", ROOT / "trained_agents" / "README.md", *sorted((ROOT / "benchmarks").rglob("README.md"))]
COMMAND = re.compile(r"(?:^|\s|`)(?:\.venv/bin/)?python (-m [\w.]+|benchmarks/[\w/]+\.py)")


def readme_commands() -> list[str]:
    """The distinct ``-m module`` / ``benchmarks/script.py`` targets of the READMEs' commands."""
    found = set()
    for path in READMES:
        for match in COMMAND.finditer(path.read_text()):
            found.add(match.group(1))
    return sorted(found)


def test_the_readmes_show_commands():
    commands = readme_commands()
    assert "-m zoo.train" in commands and "-m zoo.evaluate_estimation" in commands
    assert any(c.startswith("benchmarks/") for c in commands)


@pytest.mark.slow
@pytest.mark.parametrize("target", readme_commands())
def test_readme_command_answers_help(target, tmp_path):
    args = target.split() if target.startswith("-m") else [str(ROOT / target)]
    proc = subprocess.run([sys.executable, *args, "--help"], cwd=ROOT, env=subprocess_env(),
                          capture_output=True, text=True, timeout=300)  # fmt: skip
    assert proc.returncode == 0, f"python {target} --help\n" + proc.stdout[-2000:] + proc.stderr[-2000:]
