# A2C on the batched Go1 (rl-baselines3-zoo format, keys are env ids).
#
# On-policy like PPO, with PPO's 1024 robots in one batched env: a rollout of 16 steps is 16,384
# transitions and one gradient step (A2C takes one per rollout; SB3's default of 5 steps per env
# was chosen for 16 envs, and with 1024 robots 16 steps keep the advantage estimates from being
# all bootstrap). gae_lambda 0.95, gamma 0.99, entropy 0.01, value coefficient 0.5, RMSprop with
# lr 7e-4 decayed linearly (SB3's A2C defaults), observation and reward normalisation. Networks
# 128-128 ELU and initial action std 0.5, as PPO's.
default: &go1
  n_envs: 1
  n_timesteps: !!float 2e7
  policy: 'MlpPolicy'
  n_steps: 16
  gamma: 0.99
  gae_lambda: 0.95
  ent_coef: 0.01
  vf_coef: 0.5
  learning_rate: lin_7e-4
  max_grad_norm: 0.5
  normalize: "{'norm_obs': True, 'norm_reward': True, 'gamma': 0.99}"
  policy_kwargs: "dict(net_arch=dict(pi=[128, 128], vf=[128, 128]), activation_fn=nn.ELU, log_std_init=-0.69)"
  vec_env_wrapper:
    - zoo.hooks.batched_env:
        num_envs: 1024
        eval_num_envs: 16

Go1Friction-v0: *go1
Go1Roughness-v0: *go1
Go1Terrain-v0: *go1

# The estimator as with PPO: its recipe is per transition collected (32 Adam steps of 1024 per
# 21.5k pairs), here 24 per 16-step rollout, from a replay of the last 5 rollouts (82k pairs).
asmp: &asmp
  <<: *go1
  callback:
    - asmp_envs.estimation.training.EstimatorCallback:
        updates_per_rollout: 24
        batch_size: 1024
        replay_rollouts: 5
        heldout_every: 8

ASMP-Go1-NoSE-v0: *asmp
ASMP-Go1-Passive-v0: *asmp
ASMP-Go1-Active-v0: *asmp
ASMP-Go1-ActiveRoughness-v0: *asmp
ASMP-Go1-ActiveJoint-v0: *asmp
