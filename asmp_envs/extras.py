"""Optional dependencies: import them through ``require`` so that a missing one names its extra."""

from __future__ import annotations

import importlib
from types import ModuleType


def require(module: str, extra: str, what: str = "") -> ModuleType:
    """``import module``, or an ImportError that says which ``asmp-gym[extra]`` to install."""
    try:
        return importlib.import_module(module)
    except ImportError as e:
        needed = f" for {what}" if what else ""
        raise ImportError(f"{module} is needed{needed} and is not installed: pip install 'asmp-gym[{extra}]'") from e
