# CrossQ (sb3-contrib) on the batched Go1 (rl-baselines3-zoo format, keys are env ids).
#
# Off-policy with many robots at once: one env step of the batched env collects 256 transitions
# (256 robots: a quarter of PPO's 1024, because every env step also pays for the gradient steps),
# so the replay ratio is set per env step, not per transition:
# * train_freq 1 (every env step) with gradient_steps 4 of batch 1024: 16 sampled transitions per
#   collected one. CrossQ's default of one 256-batch per transition would be 256 gradient steps per
#   env step, ~100x slower than the simulator on 2 cores.
# * buffer_size 1M transitions: about 4,000 env steps of 256 robots, ~80 s of every robot's
#   experience (SB3 splits it across the robots: ~3,900 per robot).
# * learning_starts 25,600 transitions (100 env steps) before the first update.
# CrossQ: SAC without target networks, batch renormalisation in the critic, its lr 1e-3 and
# Adam betas (0.5, 0.999) (sb3-contrib's defaults). Critic 1024-1024 as in the CrossQ paper is 16x
# the compute of 256-256 on 2 cores: 256-256 here (stated, not the paper's). gamma 0.99,
# observation normalisation, no reward normalisation.
default: &go1
  n_envs: 1
  n_timesteps: !!float 2e7
  policy: 'MlpPolicy'
  buffer_size: 1000000
  learning_starts: 25600
  batch_size: 1024
  train_freq: 1
  gradient_steps: 4
  learning_rate: !!float 1e-3
  gamma: 0.99
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  policy_kwargs: "dict(net_arch=dict(pi=[256, 256], qf=[256, 256]), activation_fn=nn.ELU)"
  vec_env_wrapper:
    - zoo.hooks.batched_env:
        num_envs: 256
        eval_num_envs: 16

Go1Friction-v0: *go1
Go1Roughness-v0: *go1
Go1Terrain-v0: *go1

# The estimator is fitted at every rollout end, which off-policy is every env step: one Adam step
# of 1024 pairs per env step (PPO's recipe: 32 per 21-step rollout, ~1.5 per step) from a replay
# of the last 336 env steps (86k pairs, as PPO's 4 rollouts of 21.5k).
asmp: &asmp
  <<: *go1
  callback:
    - asmp_envs.estimation.training.EstimatorCallback:
        updates_per_rollout: 1
        batch_size: 1024
        replay_rollouts: 336
        heldout_every: 8

ASMP-Go1-NoSE-v0: *asmp
ASMP-Go1-Passive-v0: *asmp
ASMP-Go1-Active-v0: *asmp
ASMP-Go1-ActiveRoughness-v0: *asmp
ASMP-Go1-ActiveJoint-v0: *asmp
