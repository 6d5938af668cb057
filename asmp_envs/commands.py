"""The command line that a result file records, so that anyone can re-run it."""

from __future__ import annotations

import shlex
import sys


def recorded_command(module: str, argv: list[str] | None = None) -> str:
    """``python -m <module> <argv>``, quoted for a shell; ``argv`` defaults to this process's arguments."""
    return shlex.join(["python", "-m", module, *(sys.argv[1:] if argv is None else argv)])
