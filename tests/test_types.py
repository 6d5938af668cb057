"""The package ships py.typed: its annotations are a promise to users' type checkers, so mypy
checks them (the settings are pyproject.toml's [tool.mypy])."""

import subprocess
import sys

import pytest

from tests.conftest import ROOT

pytest.importorskip("mypy")


@pytest.mark.slow
def test_mypy_finds_no_errors_in_the_package():
    proc = subprocess.run([sys.executable, "-m", "mypy", "--no-incremental"], cwd=ROOT, capture_output=True,
                          text=True, timeout=900)  # fmt: skip
    assert proc.returncode == 0, proc.stdout[-5000:] + proc.stderr[-2000:]
