"""An asymmetric actor-critic policy for SB3: the value network also sees privileged state.

walk-these-ways and legged_gym give the critic the true terrain and body state while the actor
sees only what the robot can sense; SB3 has no such policy. Here the env's observation is the
policy's part followed by ``privileged_dim`` privileged numbers
(``asmp_envs.estimation.concurrent.PRIVILEGED_NAMES``, switched on by the env kwarg
``privileged_critic=True``). The actor's MLP reads only the first ``actor_obs_dim`` entries; the
critic's reads all of them. Nothing else changes: PPO's rollout, update, ``save`` and ``load``
are SB3's own.

``predict`` also takes the policy's observation alone (``actor_obs_dim`` wide): the privileged
part is padded with zeros, which the actor never reads, so a trained policy runs on a robot or an
env that has no privileged state.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch as th
from stable_baselines3.common.policies import ActorCriticPolicy
from torch import nn


def _mlp(in_dim: int, sizes: list[int], activation_fn: type[nn.Module]) -> tuple[nn.Sequential, int]:
    layers: list[nn.Module] = []
    for size in sizes:
        layers += [nn.Linear(in_dim, size), activation_fn()]
        in_dim = size
    return nn.Sequential(*layers), in_dim


class AsymmetricMlpExtractor(nn.Module):
    """SB3's ``MlpExtractor`` with the actor's input cut to the first ``actor_obs_dim`` features."""

    def __init__(
        self,
        feature_dim: int,
        net_arch: list[int] | dict[str, list[int]],
        activation_fn: type[nn.Module],
        actor_obs_dim: int,
    ) -> None:
        super().__init__()
        if not 0 < actor_obs_dim < feature_dim:
            raise ValueError(f"actor_obs_dim must be in (0, {feature_dim}), got {actor_obs_dim}")
        pi = net_arch.get("pi", []) if isinstance(net_arch, dict) else net_arch
        vf = net_arch.get("vf", []) if isinstance(net_arch, dict) else net_arch
        self.actor_obs_dim = actor_obs_dim
        self.policy_net, self.latent_dim_pi = _mlp(actor_obs_dim, list(pi), activation_fn)
        self.value_net, self.latent_dim_vf = _mlp(feature_dim, list(vf), activation_fn)

    def forward(self, features: th.Tensor) -> tuple[th.Tensor, th.Tensor]:
        return self.forward_actor(features), self.forward_critic(features)

    def forward_actor(self, features: th.Tensor) -> th.Tensor:
        return self.policy_net(features[:, : self.actor_obs_dim])

    def forward_critic(self, features: th.Tensor) -> th.Tensor:
        return self.value_net(features)


class AsymmetricActorCriticPolicy(ActorCriticPolicy):
    """``MlpPolicy`` whose critic also sees the last ``privileged_dim`` observation entries."""

    def __init__(
        self, observation_space, action_space, lr_schedule, *args: Any, privileged_dim: int = 16, **kwargs: Any
    ):
        self.privileged_dim = int(privileged_dim)
        self.actor_obs_dim = int(observation_space.shape[0]) - self.privileged_dim
        if kwargs.get("share_features_extractor") is False:
            raise ValueError(
                "AsymmetricActorCriticPolicy splits the flattened observation: keep share_features_extractor"
            )
        super().__init__(observation_space, action_space, lr_schedule, *args, **kwargs)

    def _get_constructor_parameters(self) -> dict[str, Any]:
        data = super()._get_constructor_parameters()
        data["privileged_dim"] = self.privileged_dim
        return data

    def _build_mlp_extractor(self) -> None:
        self.mlp_extractor = AsymmetricMlpExtractor(  # type: ignore[assignment]  # SB3 types it as its base
            self.features_dim, self.net_arch, self.activation_fn, self.actor_obs_dim
        )

    def pad_observation(self, observation: np.ndarray) -> np.ndarray:
        """A policy-only observation (..., actor_obs_dim) padded to the env's width with zeros."""
        observation = np.asarray(observation)
        if observation.shape[-1] != self.actor_obs_dim:
            return observation
        pad = np.zeros((*observation.shape[:-1], self.privileged_dim), dtype=observation.dtype)
        return np.concatenate([observation, pad], axis=-1)

    def predict(self, observation, state=None, episode_start=None, deterministic: bool = False):
        return super().predict(self.pad_observation(observation), state, episode_start, deterministic)
