"""rl-zoo3's ``record_video`` script, unchanged, with this package's ids registered.

    python -m zoo.record_video --algo ppo --env ASMP-Go1-Passive-v0 -f trained_agents -n 500

rl-zoo3's ``enjoy`` and ``train`` take ``--gym-packages asmp_envs`` to register the ids;
``record_video`` has no such flag (and Gymnasium 1.x loads no env plugins), so
``python -m rl_zoo3.record_video`` cannot find an id of any package it does not import itself.
This module imports ``asmp_envs`` and runs rl-zoo3's script as ``__main__`` with the same arguments.
"""

import runpy

import asmp_envs  # noqa: F401  (registers the ids)

if __name__ == "__main__":
    runpy.run_module("rl_zoo3.record_video", run_name="__main__", alter_sys=True)
