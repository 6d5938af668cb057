# PPO for the batched Go1 (rl-baselines3-zoo format, keys are env ids).
#
# From the paper's Appendix: gamma 0.99, lambda 0.95, clip 0.2, 21 steps per rollout, 5 epochs,
# 4 minibatches, entropy 0.01, value coefficient 1.0, lr 1e-3, Adam, reward normalisation.
# Adapted for 2 CPU cores: 1024 robots in one batched env (n_envs: 1 is rl-zoo3's placeholder
# env, replaced by zoo.hooks.batched_env), so a rollout is 21 x 1024 = 21504 steps and a
# minibatch 5376; the networks are 128-128 ELU (with SB3's PPO on 2 cores, 1024 envs, a free
# environment, 128-128 trains at about 40k steps/s and legged_gym's 512-256-128 at about 9k);
# lr decays linearly 1e-3 -> 0; initial action std 0.5.
#
# The reward is the env's default, the paper's: walk-these-ways' total = positive * exp(negative / 0.02)
# (its only_positive_rewards_ji22_style), each scaled term grouped by the sign of its value, with the
# gait terms as walk-these-ways' go1_gym/envs/rewards/corl_rewards.py writes them: penalties, scale +4.
#
# The estimator (EstimatorCallback) takes 32 Adam steps of 1024 pairs per rollout from a replay of
# the last 4 rollouts (~86k pairs): about 7x the gradient steps of one epoch of 4096-batches, at
# the measured cost in benchmarks/results/train_throughput.json.
default: &go1
  n_envs: 1
  n_timesteps: !!float 2e7
  policy: 'MlpPolicy'
  n_steps: 21
  batch_size: 5376
  n_epochs: 5
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.01
  vf_coef: 1.0
  learning_rate: lin_1e-3
  max_grad_norm: 1.0
  normalize: "{'norm_obs': True, 'norm_reward': True, 'gamma': 0.99}"
  policy_kwargs: "dict(net_arch=dict(pi=[128, 128], vf=[128, 128]), activation_fn=nn.ELU, log_std_init=-0.69)"
  vec_env_wrapper:
    - zoo.hooks.batched_env:
        num_envs: 1024
        eval_num_envs: 16

Go1Friction-v0: *go1
Go1Roughness-v0: *go1
Go1Terrain-v0: *go1

asmp: &asmp
  <<: *go1
  callback:
    - asmp_envs.estimation.training.EstimatorCallback:
        updates_per_rollout: 32
        batch_size: 1024
        replay_rollouts: 4
        heldout_every: 8

ASMP-Go1-NoSE-v0: *asmp
ASMP-Go1-Passive-v0: *asmp
ASMP-Go1-Active-v0: *asmp
ASMP-Go1-ActiveRoughness-v0: *asmp
ASMP-Go1-ActiveJoint-v0: *asmp
