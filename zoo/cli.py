"""Command-line helpers shared by the zoo's drivers (sweep, benchmark)."""

from __future__ import annotations

import sys


def split_passthrough(argv: list[str] | None) -> tuple[list[str], list[str]]:
    """(own arguments, arguments after ``--`` that go to every ``zoo.train``)."""
    argv = list(sys.argv[1:] if argv is None else argv)
    if "--" not in argv:
        return argv, []
    i = argv.index("--")
    return argv[:i], argv[i + 1 :]
