!!python/object/apply:collections.OrderedDict
- - - batch_size
    - 5376
  - - callback
    - - asmp_envs.estimation.training.EstimatorCallback:
          batch_size: 1024
          heldout_every: 8
          replay_rollouts: 4
          settle_steps: 30
          updates_per_rollout: 128
  - - clip_range
    - 0.2
  - - ent_coef
    - 0.01
  - - gae_lambda
    - 0.95
  - - gamma
    - 0.99
  - - learning_rate
    - lin_1e-3
  - - max_grad_norm
    - 1.0
  - - n_envs
    - 1
  - - n_epochs
    - 5
  - - n_steps
    - 21
  - - n_timesteps
    - 20000000.0
  - - normalize
    - '{''norm_obs'': True, ''norm_reward'': True, ''gamma'': 0.99}'
  - - policy
    - MlpPolicy
  - - policy_kwargs
    - dict(net_arch=dict(pi=[128, 128], vf=[128, 128]), activation_fn=nn.ELU, log_std_init=-0.69)
  - - vec_env_wrapper
    - - zoo.hooks.batched_env:
          eval_num_envs: 16
          num_envs: 1024
  - - vf_coef
    - 1.0
