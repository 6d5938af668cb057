"""Gymnasium and SB3 views of the batched task."""

from asmp_envs.envs.go1_env import Go1Env
from asmp_envs.envs.vector import Go1SB3VecEnv, Go1VectorEnv

__all__ = ["Go1Env", "Go1SB3VecEnv", "Go1VectorEnv"]
