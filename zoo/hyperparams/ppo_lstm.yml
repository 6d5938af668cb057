# RecurrentPPO (sb3-contrib, rl-zoo3's "ppo_lstm") on the batched Go1 (keys are env ids).
#
# The recurrent policy is the natural alternative to the estimator's fixed 30-step history: an
# LSTM (128 units, shared by actor and critic) carries what the robot felt. PPO's settings
# (gamma 0.99, lambda 0.95, clip 0.2, 5 epochs, 4 minibatches, entropy 0.01, value coefficient 1,
# lr 1e-3 decayed linearly) with 256 robots: the LSTM's backpropagation through each rollout costs
# about 4x the MLP's per transition on 2 cores, so a quarter of the robots keeps an iteration's
# time near PPO's. A rollout is 32 steps (BPTT over 0.64 s, the estimator's 0.6 s window), 8,192
# transitions, minibatches of 2,048 (SB3 keeps each robot's sequence whole within a minibatch).
default: &go1
  n_envs: 1
  n_timesteps: !!float 2e7
  policy: 'MlpLstmPolicy'
  n_steps: 32
  batch_size: 2048
  n_epochs: 5
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.01
  vf_coef: 1.0
  learning_rate: lin_1e-3
  max_grad_norm: 1.0
  normalize: "{'norm_obs': True, 'norm_reward': True, 'gamma': 0.99}"
  policy_kwargs: "dict(net_arch=dict(pi=[128], vf=[128]), activation_fn=nn.ELU, log_std_init=-0.69, lstm_hidden_size=128, shared_lstm=True, enable_critic_lstm=False)"
  vec_env_wrapper:
    - zoo.hooks.batched_env:
        num_envs: 256
        eval_num_envs: 16

Go1Friction-v0: *go1
Go1Roughness-v0: *go1
Go1Terrain-v0: *go1

# With an ASMP id the estimator is still trained alongside (its ê in the observation for Passive /
# Active): 12 Adam steps of 1024 per 8,192-pair rollout (PPO's rate per pair) from a replay of 10.
asmp: &asmp
  <<: *go1
  callback:
    - asmp_envs.estimation.training.EstimatorCallback:
        updates_per_rollout: 12
        batch_size: 1024
        replay_rollouts: 10
        heldout_every: 8

ASMP-Go1-NoSE-v0: *asmp
ASMP-Go1-Passive-v0: *asmp
ASMP-Go1-Active-v0: *asmp
ASMP-Go1-ActiveRoughness-v0: *asmp
ASMP-Go1-ActiveJoint-v0: *asmp
