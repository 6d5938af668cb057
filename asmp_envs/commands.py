"""The command line and the paths that a result file records, so that anyone can re-run it."""

from __future__ import annotations

import os
import shlex
import sys
from pathlib import Path

# The checkout this package lives in; result files record paths relative to it.
REPOSITORY = Path(__file__).resolve().parents[1]


def shown_path(path: str | os.PathLike) -> str:
    """An absolute ``path`` relative to the repository (``../data/x`` for a folder beside it), so
    that a result file names no folder of the machine that made it; a relative one as given."""
    text = os.fspath(path)
    if not os.path.isabs(text):
        return text
    return os.path.relpath(text, REPOSITORY)


def _shown_arg(arg: str) -> str:
    if "=" in arg and not arg.startswith("-"):  # name=/abs/path arguments (vision's --train)
        name, value = arg.split("=", 1)
        return f"{name}={shown_path(value)}" if os.path.isabs(value) else arg
    return shown_path(arg) if os.path.isabs(arg) else arg


def recorded_command(module: str, argv: list[str] | None = None, explicit: dict[str, object] | None = None) -> str:
    """``python -m <module> <argv>``, quoted for a shell, absolute paths shown relative to the
    repository; ``argv`` defaults to this process's arguments. ``explicit`` maps options to the values
    they took: each one the command line left to its default is written out, for defaults that
    change over time (the shipped agent), so that the command still names what ran."""
    args = list(sys.argv[1:] if argv is None else argv)
    for flag, value in (explicit or {}).items():
        if not any(a == flag or a.startswith(f"{flag}=") for a in args):
            args += [flag, os.fspath(value) if isinstance(value, os.PathLike) else str(value)]
    return shlex.join(["python", "-m", module, *(_shown_arg(a) for a in args)])
