"""Run-folder checkpoints: which files belong together, which are complete, and loading them
without running anyone's code.

Shared by the zoo (``--resume``), the sweeps and the benchmark queues. A checkpoint is
``rl_model_<N>_steps.zip`` (SB3) with, beside it, ``rl_model_vecnormalize_<N>_steps.pkl`` and, in a
run that trains an estimator, ``estimator_<N>_steps.pt``. The estimator and vision files hold
tensors and plain data only and are read with ``torch.load(weights_only=True)``; SB3's model zip
and ``vecnormalize.pkl`` are pickles, as in SB3 itself, so a run folder from someone else is
trusted like code.
"""

from __future__ import annotations

import glob
import os
import pickle
import re
import zipfile
from pathlib import Path
from typing import Any

import torch

ESTIMATOR_FILE = "estimator.pt"


def safe_torch_load(path: str | Path) -> Any:
    """``torch.load`` of tensors and plain data only (``weights_only=True``): a file that holds
    any other object is refused with a clear error instead of being unpickled (which could run
    its code)."""
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as e:
        raise ValueError(
            f"{path} holds objects other than tensors and plain data; refusing to unpickle it "
            f"(torch.load weights_only=True): {str(e).splitlines()[0]}"
        ) from e


def estimator_checkpoint_for(agent_path: str | Path) -> Path:
    """The estimator file that belongs to a model zip (final or ``rl_model_<N>_steps``)."""
    agent_path = Path(agent_path)
    m = re.match(r"rl_model_(\d+)_steps\.zip$", agent_path.name)
    if m:
        return agent_path.parent / f"estimator_{m.group(1)}_steps.pt"
    return agent_path.parent / ESTIMATOR_FILE


def checkpoint_complete(zip_path: str | Path) -> bool:
    """Whether a checkpoint can be resumed from: a readable model zip, its normalisation
    statistics and, in a run that trains an estimator, its estimator (a run killed while it
    wrote them has only some)."""
    zip_path = Path(zip_path)
    m = re.match(r"rl_model_(\d+)_steps\.zip$", zip_path.name)
    if m is None or not zipfile.is_zipfile(zip_path):
        return False
    try:
        with zipfile.ZipFile(zip_path) as z:
            if z.testzip() is not None:
                return False
    except (zipfile.BadZipFile, OSError):
        return False
    steps = m.group(1)
    run_dir = zip_path.parent
    if any(run_dir.glob("rl_model_vecnormalize_*_steps.pkl")):
        if not (run_dir / f"rl_model_vecnormalize_{steps}_steps.pkl").is_file():
            return False
    if any(run_dir.glob("estimator_*_steps.pt")):
        est = run_dir / f"estimator_{steps}_steps.pt"
        try:
            safe_torch_load(est)
        except Exception:  # missing or half-written
            return False
    return True


def _checkpoint_steps(path: str) -> int:
    m = re.search(r"_(\d+)_steps", path)
    return int(m.group(1)) if m else -1


def latest_checkpoint(run_dir: str | Path) -> Path | None:
    """The newest complete ``rl_model_<N>_steps.zip`` of a run folder (see
    ``checkpoint_complete``), or None."""
    zips = glob.glob(os.path.join(run_dir, "rl_model_*_steps.zip"))
    for path in sorted(zips, key=_checkpoint_steps, reverse=True):
        if checkpoint_complete(path):
            return Path(path)
    return None
