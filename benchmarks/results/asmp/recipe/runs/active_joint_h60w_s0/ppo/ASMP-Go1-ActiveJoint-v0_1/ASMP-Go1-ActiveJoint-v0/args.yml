!!python/object/apply:collections.OrderedDict
- - - algo
    - ppo
  - - conf_file
    - zoo/hyperparams/ppo.yml
  - - device
    - auto
  - - env
    - ASMP-Go1-ActiveJoint-v0
  - - env_kwargs
    - command_vx_range:
      - 1.0
      - 1.0
      command_vy_range:
      - 0.0
      - 0.0
      command_yaw_range:
      - 0.0
      - 0.0
      friction_redraw_s: 2.0
      friction_source: robot
      history_length: 60
      privileged_critic: true
      reward_scale: -3.0
      tile_cols: 4
      tile_rows: 4
      tile_size: 8.0
  - - eval_env_kwargs
    - null
  - - eval_episodes
    - 5
  - - eval_freq
    - -1
  - - gym_packages
    - - asmp_envs
  - - hyperparams
    - callback:
      - asmp_envs.estimation.training.EstimatorCallback:
          batch_size: 1024
          heldout_every: 8
          replay_rollouts: 4
          settle_steps: 30
          updates_per_rollout: 128
  - - log_folder
    - logs/recipe/active_joint_h60w_s0
  - - log_interval
    - -1
  - - max_total_trials
    - null
  - - n_eval_envs
    - 1
  - - n_evaluations
    - null
  - - n_jobs
    - 1
  - - n_startup_trials
    - 10
  - - n_timesteps
    - 2000000
  - - n_trials
    - 500
  - - no_optim_plots
    - false
  - - num_threads
    - -1
  - - optimization_log_path
    - null
  - - optimize_hyperparameters
    - false
  - - progress
    - true
  - - pruner
    - median
  - - sampler
    - tpe
  - - save_freq
    - 1000000
  - - save_replay_buffer
    - false
  - - seed
    - 0
  - - storage
    - null
  - - study_name
    - null
  - - tensorboard_log
    - ''
  - - track
    - false
  - - trained_agent
    - ''
  - - trial_id
    - null
  - - truncate_last_trajectory
    - true
  - - uuid
    - false
  - - vec_env
    - dummy
  - - verbose
    - 1
  - - wandb_entity
    - null
  - - wandb_group
    - null
  - - wandb_project_name
    - sb3
  - - wandb_tags
    - []
