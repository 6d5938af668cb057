"""The training zoo: rl-baselines3-zoo, extended for the batched ASMP envs.

``python -m zoo.train`` is ``rl_zoo3.train`` with this project's defaults (env
``ASMP-Go1-Active-v0``, ``zoo/hyperparams/<algo>.yml``, ``--gym-packages asmp_envs``, a progress bar)
and ``ASMPExperimentManager``, which counts timesteps of the batched env correctly, restores the
step count and the estimator with ``-i``, and adds ``--resume RUN_DIR``.
"""
