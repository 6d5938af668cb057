# The Active-SE recipe trials of benchmarks/asmp_recipe.py (one seed each; each names the Passive-SE
# trial it is compared with, its partner). Read by zoo.experiments.load_trials: every key is a field of
# zoo.experiments.Trial; warm_start names a run folder (relative to the repository) or null. A block with
# seeds: [...] is one trial per seed, in that order, with {seed} in its strings replaced by the seed.
logs: logs/recipe
out: benchmarks/results/asmp/recipe
trials:
- name: passive_robot
  env: ASMP-Go1-Passive-v0
  warm_start: logs/asmp/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  what: Passive-SE 10M + 5M with one μ per robot
- name: active_robot
  env: ASMP-Go1-Active-v0
  partner: passive_robot
  warm_start: logs/asmp/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  what: Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −0.3
- name: active_robot_w1
  env: ASMP-Go1-Active-v0
  partner: passive_robot
  warm_start: logs/asmp/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  - reward_scale:-1.0
  what: as active_robot, weight −1
- name: passive_tiles
  env: ASMP-Go1-Passive-v0
  warm_start: logs/asmp/ppo/ASMP-Go1-Passive-v0_1
  what: Passive-SE 10M + 5M on tiles
- name: active_tiles
  env: ASMP-Go1-Active-v0
  partner: passive_tiles
  warm_start: logs/asmp/ppo/ASMP-Go1-Passive-v0_1
  what: Active-SE from Passive-SE 10M, 5M, tiles, weight −0.3
- name: active_robot_w3
  env: ASMP-Go1-Active-v0
  partner: passive_robot
  warm_start: logs/asmp/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  - reward_scale:-3.0
  what: as active_robot, weight −3
- name: passive_critic_robot
  env: ASMP-Go1-Passive-v0
  warm_start: logs/asmp_critic/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  params:
  - 'vec_env_wrapper:[{''zoo.hooks.batched_env'': {''num_envs'': 1024, ''eval_num_envs'': 16, ''privileged_critic'': True}}]'
  what: 'privileged critic: Passive-SE 10M + 5M, one μ per robot'
- name: active_critic_robot
  env: ASMP-Go1-Active-v0
  partner: passive_critic_robot
  warm_start: logs/asmp_critic/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  params:
  - 'vec_env_wrapper:[{''zoo.hooks.batched_env'': {''num_envs'': 1024, ''eval_num_envs'': 16, ''privileged_critic'': True}}]'
  what: 'privileged critic: Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −0.3'
- name: active_critic_robot_w1
  env: ASMP-Go1-Active-v0
  partner: passive_critic_robot
  warm_start: logs/asmp_critic/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  - reward_scale:-1.0
  params:
  - 'vec_env_wrapper:[{''zoo.hooks.batched_env'': {''num_envs'': 1024, ''eval_num_envs'': 16, ''privileged_critic'': True}}]'
  what: 'privileged critic: Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −1'
- name: active_critic_robot_w3
  env: ASMP-Go1-Active-v0
  partner: passive_critic_robot
  warm_start: logs/asmp_critic/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  - reward_scale:-3.0
  params:
  - 'vec_env_wrapper:[{''zoo.hooks.batched_env'': {''num_envs'': 1024, ''eval_num_envs'': 16, ''privileged_critic'': True}}]'
  what: 'privileged critic: Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −3'
- name: active_robot_w10
  env: ASMP-Go1-Active-v0
  partner: passive_robot
  warm_start: logs/asmp/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  - reward_scale:-10.0
  what: as active_robot, weight −10
- name: active_robot_w3_15m
  env: ASMP-Go1-Active-v0
  partner: passive_robot_15m
  steps: 10000000
  warm_start: logs/recipe/active_robot_w3/ppo/ASMP-Go1-Active-v0_1
  env_kwargs:
  - friction_source:'robot'
  - reward_scale:-3.0
  what: active_robot_w3 trained 10M more
  before: +10M Passive-SE, +5M active_robot_w3
- name: active_critic_robot_w10
  env: ASMP-Go1-Active-v0
  partner: passive_critic_robot
  warm_start: logs/asmp_critic/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  - reward_scale:-10.0
  params:
  - 'vec_env_wrapper:[{''zoo.hooks.batched_env'': {''num_envs'': 1024, ''eval_num_envs'': 16, ''privileged_critic'': True}}]'
  what: 'privileged critic: Active-SE from Passive-SE 10M, 5M, one μ per robot, weight −10'
- name: active_critic_robot_w3_15m
  env: ASMP-Go1-Active-v0
  partner: passive_critic_robot_15m
  steps: 10000000
  warm_start: logs/recipe/active_critic_robot_w3/ppo/ASMP-Go1-Active-v0_2
  env_kwargs:
  - friction_source:'robot'
  - reward_scale:-3.0
  params:
  - 'vec_env_wrapper:[{''zoo.hooks.batched_env'': {''num_envs'': 1024, ''eval_num_envs'': 16, ''privileged_critic'': True}}]'
  what: active_critic_robot_w3 trained 10M more
  before: +10M Passive-SE, +5M active_critic_robot_w3
- name: passive_critic_robot_15m
  env: ASMP-Go1-Passive-v0
  steps: 10000000
  warm_start: logs/recipe/passive_critic_robot/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  params:
  - 'vec_env_wrapper:[{''zoo.hooks.batched_env'': {''num_envs'': 1024, ''eval_num_envs'': 16, ''privileged_critic'': True}}]'
  what: passive_critic_robot trained 10M more
  before: +10M Passive-SE, +5M passive_critic_robot
- name: active_critic_robot_w10_estfit
  env: ASMP-Go1-Active-v0
  partner: passive_critic_robot_estfit
  steps: 2000000
  warm_start: logs/recipe/active_critic_robot_w10/ppo/ASMP-Go1-Active-v0_1
  env_kwargs:
  - friction_source:'robot'
  - reward_scale:-10.0
  params:
  - 'vec_env_wrapper:[{''zoo.hooks.batched_env'': {''num_envs'': 1024, ''eval_num_envs'': 16, ''privileged_critic'': True}}]'
  - learning_rate:0.0
  what: 'active_critic_robot_w10, then 2M steps with the policy frozen: only the estimator learns'
  before: +10M Passive-SE, +5M active_critic_robot_w10
- name: passive_critic_robot_estfit
  env: ASMP-Go1-Passive-v0
  steps: 2000000
  warm_start: logs/recipe/passive_critic_robot/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  params:
  - 'vec_env_wrapper:[{''zoo.hooks.batched_env'': {''num_envs'': 1024, ''eval_num_envs'': 16, ''privileged_critic'': True}}]'
  - learning_rate:0.0
  what: 'passive_critic_robot, then 2M steps with the policy frozen: only the estimator learns'
  before: +10M Passive-SE, +5M passive_critic_robot
- name: passive_robot_15m
  env: ASMP-Go1-Passive-v0
  steps: 10000000
  warm_start: logs/recipe/passive_robot/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - friction_source:'robot'
  what: passive_robot trained 10M more
  before: +10M Passive-SE, +5M passive_robot
- name: active_paper_s0_15m
  env: ASMP-Go1-Active-v0
  partner: passive_paper_s0_15m
  steps: 10000000
  warm_start: benchmarks/results/asmp/paper/runs/active_s0/ppo/ASMP-Go1-Active-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  what: the paper queue's active_s0 trained 10M more
  before: +10M passive_base_s0, +5M active_s0
- name: passive_paper_s0_15m
  env: ASMP-Go1-Passive-v0
  steps: 10000000
  warm_start: benchmarks/results/asmp/paper/runs/passive_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  what: the paper queue's passive_s0 trained 10M more
  before: +10M passive_base_s0, +5M passive_s0
- name: active_paper_s0_estfit
  env: ASMP-Go1-Active-v0
  partner: passive_paper_s0_estfit
  steps: 2000000
  warm_start: benchmarks/results/asmp/paper/runs/active_s0/ppo/ASMP-Go1-Active-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  params:
  - learning_rate:0.0
  what: 'the paper queue''s active_s0, then 2M steps with the policy frozen: only the estimator learns'
  before: +10M passive_base_s0, +5M active_s0
- name: passive_paper_s0_estfit
  env: ASMP-Go1-Passive-v0
  steps: 2000000
  warm_start: benchmarks/results/asmp/paper/runs/passive_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  params:
  - learning_rate:0.0
  what: 'the paper queue''s passive_s0, then 2M steps with the policy frozen: only the estimator learns'
  before: +10M passive_base_s0, +5M passive_s0
- name: active_paper_s0_rough
  env: ASMP-Go1-Active-v0
  partner: passive_paper_s0_rough
  steps: 4000000
  warm_start: benchmarks/results/asmp/paper/runs/active_s0/ppo/ASMP-Go1-Active-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - roughness_levels:[0.03,0.04]
  what: the paper queue's active_s0 trained 4M more on rougher tiles (flat, 3 and 4 cm)
  before: +10M passive_base_s0, +5M active_s0
- name: passive_paper_s0_rough
  env: ASMP-Go1-Passive-v0
  steps: 4000000
  warm_start: benchmarks/results/asmp/paper/runs/passive_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - roughness_levels:[0.03,0.04]
  what: the paper queue's passive_s0 trained 4M more on rougher tiles (flat, 3 and 4 cm)
  before: +10M passive_base_s0, +5M passive_s0
- name: active_paper_s0_rough_estfit
  env: ASMP-Go1-Active-v0
  partner: passive_paper_s0_rough_estfit
  steps: 2000000
  warm_start: logs/recipe/active_paper_s0_rough/ppo/ASMP-Go1-Active-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  params:
  - learning_rate:0.0
  what: active_paper_s0_rough, then 2M steps on the default tiles with the policy frozen
  before: +10M passive_base_s0, +5M active_s0, +4M active_paper_s0_rough
- name: passive_paper_s0_rough_estfit
  env: ASMP-Go1-Passive-v0
  steps: 2000000
  warm_start: logs/recipe/passive_paper_s0_rough/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  params:
  - learning_rate:0.0
  what: passive_paper_s0_rough, then 2M steps on the default tiles with the policy frozen
  before: +10M passive_base_s0, +5M passive_s0, +4M passive_paper_s0_rough
- name: active_log_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: paper/passive_s{seed}
  warm_start: logs/paper/passive_base_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-6.0
  - reward_form:'log'
  what: as paper/active_s{seed}, the reward's log form, weight −6
  before: +10M passive_base_s{seed}
  walk_checks: 1000000
- name: passive_rough_base_s0
  env: ASMP-Go1-Passive-v0
  steps: 10000000
  warm_start: null
  env_kwargs:
  - privileged_critic:True
  - roughness_levels:[0.03,0.04]
  what: Passive-SE from scratch with the critic on rougher tiles (flat, 3 and 4 cm)
  walk_checks: 1000000
- name: passive_roughbase_s0
  env: ASMP-Go1-Passive-v0
  warm_start: logs/recipe/passive_rough_base_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - roughness_levels:[0.03,0.04]
  what: the recipe's Passive-SE branch, rougher tiles in base and branch
  before: +10M passive_rough_base_s0
  walk_checks: 1000000
- name: active_roughbase_s0
  env: ASMP-Go1-Active-v0
  partner: passive_roughbase_s0
  warm_start: logs/recipe/passive_rough_base_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - roughness_levels:[0.03,0.04]
  what: the recipe's Active-SE branch, rougher tiles in base and branch
  before: +10M passive_rough_base_s0
  walk_checks: 1000000
- name: active_roughbase_log_s0
  env: ASMP-Go1-Active-v0
  partner: passive_roughbase_s0
  warm_start: logs/recipe/passive_rough_base_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-6.0
  - reward_form:'log'
  - roughness_levels:[0.03,0.04]
  what: as active_roughbase_s0 with the reward's log form, weight −6
  before: +10M passive_rough_base_s0
  walk_checks: 1000000
- name: passive_est4x_s0
  env: ASMP-Go1-Passive-v0
  warm_start: logs/paper/passive_base_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: as paper/passive_s0, the estimator 128 Adam steps per rollout (not 32)
  before: +10M passive_base_s0
  walk_checks: 1000000
- name: active_log_est4x_s0
  env: ASMP-Go1-Active-v0
  partner: passive_est4x_s0
  warm_start: logs/paper/passive_base_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-6.0
  - reward_form:'log'
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: as active_log_s0, the estimator 128 Adam steps per rollout (not 32)
  before: +10M passive_base_s0
  walk_checks: 1000000
- name: passive_clear_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: logs/paper/passive_base_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scales:{'feet_clearance':-30.0}
  what: as paper/passive_s{seed}, with the feet_clearance term (−30)
  before: +10M passive_base_s{seed}
  walk_checks: 1000000
- name: active_log_clear_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_clear_s{seed}
  warm_start: logs/paper/passive_base_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-6.0
  - reward_form:'log'
  - reward_scales:{'feet_clearance':-30.0}
  what: as active_log_s{seed}, with the feet_clearance term (−30)
  before: +10M passive_base_s{seed}
  walk_checks: 1000000
- name: passive_roughbase_clear_s0
  env: ASMP-Go1-Passive-v0
  warm_start: logs/recipe/passive_rough_base_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - roughness_levels:[0.03,0.04]
  - reward_scales:{'feet_clearance':-30.0}
  what: as passive_roughbase_s0, with the feet_clearance term (−30)
  before: +10M passive_rough_base_s0
  walk_checks: 1000000
- name: active_roughbase_log_clear_s0
  env: ASMP-Go1-Active-v0
  partner: passive_roughbase_clear_s0
  warm_start: logs/recipe/passive_rough_base_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-6.0
  - reward_form:'log'
  - roughness_levels:[0.03,0.04]
  - reward_scales:{'feet_clearance':-30.0}
  what: as active_roughbase_log_s0, with the feet_clearance term (−30)
  before: +10M passive_rough_base_s0
  walk_checks: 1000000
- name: passive_mu2_s0
  env: ASMP-Go1-Passive-v0
  warm_start: logs/paper/passive_base_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_range:[0.25,2.0]
  what: as paper/passive_s0, μ from U(0.25, 2.0) in the branch
  before: +10M passive_base_s0
  walk_checks: 1000000
- name: active_log_mu2_s0
  env: ASMP-Go1-Active-v0
  partner: passive_mu2_s0
  warm_start: logs/paper/passive_base_s0/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-6.0
  - reward_form:'log'
  - friction_range:[0.25,2.0]
  what: as active_log_s0, μ from U(0.25, 2.0) in the branch
  before: +10M passive_base_s0
  walk_checks: 1000000
- name: passive_fwd_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: logs/paper/passive_base_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - command_vx_range:[0.5,1.5]
  what: as paper/passive_s{seed}, forward commands vx ∈ [0.5, 1.5] in the branch
  before: +10M passive_base_s{seed}
  walk_checks: 1000000
- name: active_log_fwd_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_fwd_s{seed}
  warm_start: logs/paper/passive_base_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-6.0
  - reward_form:'log'
  - command_vx_range:[0.5,1.5]
  what: as active_log_s{seed}, forward commands vx ∈ [0.5, 1.5] in the branch
  before: +10M passive_base_s{seed}
  walk_checks: 1000000
# Re-sensing (issue "Active-SE on every seed", goal 4): the staged pair of seed 1, then one more
# estimator stage (policy frozen) with μ redrawn every 2 s within the episode, so that μ changes under
# the estimator as it does at tile borders; scored on the grid and by zoo.evaluate_resensing.
- name: passive_redraw_s1
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_staged_s1/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  what: paper/passive_staged_s1, then 1M steps of estimator stage with μ redrawn every 2 s
  before: +10M passive_base_s1, +5M passive_s1, +1M passive_estfit_s1, +3M passive_staged_s1
  seed: 1
  walk_checks: 1000000
- name: active_redraw_s1
  env: ASMP-Go1-Active-v0
  partner: passive_redraw_s1
  warm_start: benchmarks/results/asmp/paper/runs/active_staged_s1/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  what: paper/active_staged_s1, then 1M steps of estimator stage with μ redrawn every 2 s
  before: +10M passive_base_s1, +5M active_s1, +1M active_estfit_s1, +3M active_staged_s1
  seed: 1
  walk_checks: 1000000
# then the policy stage with μ still redrawn every 2 s: the estimator frozen (as trained above), the
# policy fine-tuned 3M steps, rewarded for making that estimator right after every change of μ.
- name: passive_redraw_staged_s1
  env: ASMP-Go1-Passive-v0
  warm_start: logs/recipe/passive_redraw_s1/ppo/ASMP-Go1-Passive-v0_1
  steps: 3000000
  stage: policy
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  what: passive_redraw_s1, then 3M steps of policy stage with μ redrawn every 2 s
  before: +10M passive_base_s1, +5M passive_s1, +1M passive_estfit_s1, +3M passive_staged_s1, +1M passive_redraw_s1
  seed: 1
  walk_checks: 1000000
- name: active_redraw_staged_s1
  env: ASMP-Go1-Active-v0
  partner: passive_redraw_staged_s1
  warm_start: logs/recipe/active_redraw_s1/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  what: active_redraw_s1, then 3M steps of policy stage with μ redrawn every 2 s
  before: +10M passive_base_s1, +5M active_s1, +1M active_estfit_s1, +3M active_staged_s1, +1M active_redraw_s1
  seed: 1
  walk_checks: 1000000
# The falls lever (issue goal 2) on seed 2, where the redraw pair fell most (Active-SE 17 of 1152 robots
# on μ >= 0.5 against Passive-SE's 1, all on the 4 cm world): legged_gym's terrain curriculum
# (terrain_curriculum: bands of rising roughness, a robot promoted when it walked more than 4 m, demoted
# when it walked less than half its commanded distance) in 3M more steps of the policy stage, both partners
# alike, from the committed redraw_staged runs of benchmarks/asmp_paper.py.
- name: passive_curriculum_s2
  env: ASMP-Go1-Passive-v0
  warm_start: logs/paper/passive_redraw_staged_s2/ppo/ASMP-Go1-Passive-v0_1
  steps: 3000000
  stage: policy
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  what: passive_redraw_staged_s2, then 3M steps of policy stage on the terrain curriculum
  before: +10M passive_base_s2, +5M passive_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged
  seed: 2
  walk_checks: 1000000
- name: active_curriculum_s2
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_s2
  warm_start: logs/paper/active_redraw_staged_s2/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  what: active_redraw_staged_s2, then 3M steps of policy stage on the terrain curriculum
  before: +10M passive_base_s2, +5M active_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged
  seed: 2
  walk_checks: 1000000
# The roughness lever the offline fits point to (benchmarks/results/asmp/roughness_offline_fit*.json: on the
# training distribution a fresh fit finds no roughness in the histories, R² −0.05; with forward commands,
# deterministic actions and 8 m tiles it finds R² 0.56): an estimator stage (policy frozen) whose rollouts
# have the grid's forward command and 8 m tiles (actions still sampled), from the shipped Active-SE.
- name: active_roughfit_s1
  env: ASMP-Go1-Active-v0
  partner: passive_redraw_staged_s1
  warm_start: benchmarks/results/asmp/recipe/runs/active_redraw_staged_s1/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  what: active_redraw_staged_s1 (the shipped Active-SE), then 1M steps of estimator stage at 1 m/s forward on 8 m tiles
  before: +10M passive_base_s1, +5M active_s1, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged
  seed: 1
  walk_checks: 1000000
# The same lever with deterministic rollouts (zoo.train --deterministic-rollouts): the frozen policy acts
# with its mean action, as on the grid, where the offline fit found roughness at R² 0.56 against 0.13 with
# sampled actions. Both partners alike, from the shipped pair's seed 1 (the kept redraw_staged runs).
- name: passive_detfit_s1
  env: ASMP-Go1-Passive-v0
  partner: passive_detfit_s1
  warm_start: benchmarks/results/asmp/recipe/runs/passive_redraw_staged_s1/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  env_kwargs: &detfit_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  what: passive_redraw_staged_s1, then 1M steps of estimator stage acting deterministically at 1 m/s forward on 8 m tiles
  before: +10M passive_base_s1, +5M passive_s1, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged
  seed: 1
  walk_checks: 1000000
- name: active_detfit_s1
  env: ASMP-Go1-Active-v0
  partner: passive_detfit_s1
  warm_start: benchmarks/results/asmp/recipe/runs/active_redraw_staged_s1/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  env_kwargs: &detfit_active_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  what: active_redraw_staged_s1 (the shipped Active-SE), then 1M steps of estimator stage acting deterministically at 1 m/s forward on 8 m tiles
  before: +10M passive_base_s1, +5M active_s1, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged
  seed: 1
  walk_checks: 1000000
# The deterministic estimator stage under the commands a vision labeller walks with
# (asmp_envs.vision.collect: forward 0.6–1.2 m/s, turning ±0.6 rad/s), not the grid's 1 m/s straight only.
- name: passive_detwalk_s1
  env: ASMP-Go1-Passive-v0
  partner: passive_detwalk_s1
  warm_start: benchmarks/results/asmp/recipe/runs/passive_redraw_staged_s1/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  what: passive_redraw_staged_s1, then 1M steps of estimator stage acting deterministically at 0.6–1.2 m/s, ±0.6 rad/s on 8 m tiles
  before: +10M passive_base_s1, +5M passive_s1, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged
  seed: 1
  walk_checks: 1000000
- name: active_detwalk_s1
  env: ASMP-Go1-Active-v0
  partner: passive_detwalk_s1
  warm_start: benchmarks/results/asmp/recipe/runs/active_redraw_staged_s1/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  what: active_redraw_staged_s1 (the shipped Active-SE), then 1M steps of estimator stage acting deterministically at 0.6–1.2 m/s, ±0.6 rad/s on 8 m tiles
  before: +10M passive_base_s1, +5M active_s1, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged
  seed: 1
  walk_checks: 1000000
# The roughness-rewarded variants were never staged: the deterministic estimator stage straight from their
# branches (seeds 0, 1, 2), against the Passive-SE branch given the same stage.
- name: passive_branch_detfit_s{seed}
  seeds: [1, 0, 2]
  env: ASMP-Go1-Passive-v0
  partner: passive_branch_detfit_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/passive_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  env_kwargs: *detfit_kwargs
  what: passive_s{seed} (the branch), then 1M steps of estimator stage acting deterministically at 1 m/s forward on 8 m tiles
  before: +10M passive_base_s{seed}, +5M passive_s{seed}
  walk_checks: 1000000
- name: active_roughness_detfit_s{seed}
  seeds: [1, 0, 2]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_branch_detfit_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  env_kwargs: *detfit_active_kwargs
  what: active_roughness_s{seed} (the branch), then 1M steps of estimator stage acting deterministically at 1 m/s forward on 8 m tiles
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}
  walk_checks: 1000000
- name: active_joint_detfit_s{seed}
  seeds: [1, 0, 2]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_branch_detfit_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_joint_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  env_kwargs: *detfit_active_kwargs
  what: active_joint_s{seed} (the branch), then 1M steps of estimator stage acting deterministically at 1 m/s forward on 8 m tiles
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}
  walk_checks: 1000000
# The estimator's Adam step size annealed linearly to 0 over the deterministic stage (EstimatorCallback's
# learning_rate_schedule: linear), from the paper queue's seed-2 pair before its detfit stage: seed 2's
# ratio was 0.51x, and on the grid its own estimator's friction loss was 4.4x a fresh fit's (0.087 against
# 0.020; the estimate's spread at mu 0.25 0.15 against 0.08).
- name: passive_detfit_anneal_s2
  env: ASMP-Go1-Passive-v0
  partner: passive_detfit_anneal_s2
  warm_start: benchmarks/results/asmp/paper/runs/passive_redraw_staged_s2/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  env_kwargs: *detfit_kwargs
  params: &anneal_params
  - "callback:[{'asmp_envs.estimation.training.EstimatorCallback': {'updates_per_rollout': 32, 'batch_size': 1024, 'replay_rollouts': 4, 'heldout_every': 8, 'learning_rate_schedule': 'linear'}}]"
  what: passive_redraw_staged_s2, then 1M steps of the detfit stage with the estimator's step size annealed to 0
  before: +10M passive_base_s2, +5M passive_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged
  seed: 2
  walk_checks: 1000000
- name: active_detfit_anneal_s2
  env: ASMP-Go1-Active-v0
  partner: passive_detfit_anneal_s2
  warm_start: benchmarks/results/asmp/paper/runs/active_redraw_staged_s2/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  env_kwargs: *detfit_active_kwargs
  params: *anneal_params
  what: active_redraw_staged_s2, then 1M steps of the detfit stage with the estimator's step size annealed to 0
  before: +10M passive_base_s2, +5M active_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged
  seed: 2
  walk_checks: 1000000
# The roughness-rewarded variants given the annealed estimator stage (goal 3): from their branches, 1M steps
# of the deterministic stage with the estimator's step size decayed to 0 (one stage, as the trial
# active_detfit_anneal_s2: detfit and anneal in one), against the Passive-SE branch given the same stage.
# With a constant step size the branch+detfit partners' own roughness R² went 0.82 / 0.14 / 0.39 over seeds
# 0 / 1 / 2: the reading a stage ends with was erratic until the anneal.
- name: passive_branch_detanneal_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_kwargs
  what: passive_s{seed} (the branch), then 1M steps of the deterministic estimator stage at 1 m/s on 8 m tiles, the step size annealed to 0
  before: +10M passive_base_s{seed}, +5M passive_s{seed}
  walk_checks: 1000000
- name: active_roughness_detanneal_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_branch_detanneal_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  what: active_roughness_s{seed} (the branch), then 1M steps of the deterministic estimator stage at 1 m/s on 8 m tiles, the step size annealed to 0
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}
  walk_checks: 1000000
- name: active_joint_detanneal_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_branch_detanneal_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_joint_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  what: active_joint_s{seed} (the branch), then 1M steps of the deterministic estimator stage at 1 m/s on 8 m tiles, the step size annealed to 0
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}
  walk_checks: 1000000
# The falls lever (goal 2) after the last stage: the paper queue's annealed Active-SE of seed 0 (8 falls on
# mu >= 0.5 of 1152; its partner passive_anneal_s0 5) given 3M more steps of the policy stage (estimator
# frozen: the policy fine-tunes against the annealed estimator it reads), on the terrain curriculum and, as
# its control, without it (the seed-2 curriculum trial above had no such control). Only Active-SE: the
# partner is the paper queue's unchanged passive_anneal_s0 (the time of one session).
- name: active_anneal_policy_s0
  env: ASMP-Go1-Active-v0
  partner: paper/passive_anneal_s0
  warm_start: benchmarks/results/asmp/paper/runs/active_anneal_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  what: active_anneal_s0, then 3M steps of policy stage (the control of the curriculum trial)
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  seed: 0
  walk_checks: 1000000
- name: active_anneal_curriculum_s0
  env: ASMP-Go1-Active-v0
  partner: paper/passive_anneal_s0
  warm_start: benchmarks/results/asmp/paper/runs/active_anneal_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  what: active_anneal_s0, then 3M steps of policy stage on the terrain curriculum
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  seed: 0
  walk_checks: 1000000
# Active-SE's own friction reading against its refit (goal 3: within 2x; the anneal stage leaves 2.5-2.9x):
# the concurrent estimator learns with mu redrawn every 2 s, the refit on the grid's constant worlds. The
# anneal stage of seed 1 again, from the paper queue's detfit run, with one mu per robot and episode (no
# redraw); re-sensing (zoo.evaluate_resensing) says what that costs on a path of tiles.
- name: active_anneal_noredraw_s1
  env: ASMP-Go1-Active-v0
  partner: paper/passive_anneal_s1
  warm_start: benchmarks/results/asmp/paper/runs/active_detfit_s1/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  what: active_detfit_s1, then the anneal stage with one mu per robot and episode (no redraw)
  before: +10M passive_base_s1, +5M active_s1, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit
  seed: 1
  walk_checks: 1000000
# The curriculum trial's policy moved away from its frozen estimator (own friction loss 0.087 -> 0.332, its
# behaviour still informative: refit 0.037): the estimator caught up again with the annealed deterministic
# stage in one (detfit and anneal in one, as active_detfit_anneal_s2).
- name: active_anneal_curriculum_detanneal_s0
  env: ASMP-Go1-Active-v0
  partner: passive_anneal_curriculum_detanneal_s0
  warm_start: benchmarks/results/asmp/recipe/runs/active_anneal_curriculum_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  what: active_anneal_curriculum_s0, then 1M steps of the deterministic estimator stage, the step size annealed to 0
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  seed: 0
  walk_checks: 1000000
# The partner through the same two stages (seed 0): passive_anneal_s0 on the terrain curriculum, then the
# annealed estimator stage, so that the falls and losses of active_anneal_curriculum_detanneal_s0 are
# compared with a Passive-SE staged alike.
- name: passive_anneal_curriculum_s0
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_anneal_s0/ppo/ASMP-Go1-Passive-v0_1
  steps: 3000000
  stage: policy
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  what: passive_anneal_s0, then 3M steps of policy stage on the terrain curriculum
  before: +10M passive_base_s0, +5M passive_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  seed: 0
  walk_checks: 1000000
- name: passive_anneal_curriculum_detanneal_s0
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_anneal_curriculum_s0/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_kwargs
  what: passive_anneal_curriculum_s0, then 1M steps of the deterministic estimator stage, the step size annealed to 0
  before: +10M passive_base_s0, +5M passive_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  seed: 0
  walk_checks: 1000000
# A longer curriculum against the falls (seed 2, where the paper queue's 3M-step curriculum stage left
# Active-SE's falls at 4 of 1152, its partner 1): 3M steps more of the policy stage on the terrain
# curriculum from the queue's curriculum run, then the annealed estimator stage; compared with the queue's
# passive_curriculum_anneal_s2 (not staged alike: this is a lever at one seed).
- name: active_curriculum_long_s2
  env: ASMP-Go1-Active-v0
  partner: paper/passive_curriculum_anneal_s2
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s2/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  what: the paper queue's active_curriculum_s2, then 3M steps more of the policy stage on the terrain curriculum
  before: +10M passive_base_s2, +5M active_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  seed: 2
  walk_checks: 1000000
- name: active_curriculum_long_detanneal_s2
  env: ASMP-Go1-Active-v0
  partner: paper/passive_curriculum_anneal_s2
  warm_start: benchmarks/results/asmp/recipe/runs/active_curriculum_long_s2/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  what: active_curriculum_long_s2, then 1M steps of the deterministic estimator stage, the step size annealed to 0
  before: +10M passive_base_s2, +5M active_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +6M curriculum
  seed: 2
  walk_checks: 1000000
# A lower estimation-reward weight in the curriculum's policy stage against the falls (seed 2: the paper
# queue's curriculum pair left Active-SE at 4 falls of 1152 on mu >= 0.5, its partner at 1; all of them on
# the 4 cm world, at mu 1.5-2.75, where the weight -3 reward pays most for probing): the paper queue's
# active_curriculum_s2 with weight -1 in place of -3, then the annealed estimator stage (whose reward the
# frozen policy does not see).
- name: active_curriculum_w1_s2
  env: ASMP-Go1-Active-v0
  partner: paper/passive_curriculum_anneal_s2
  warm_start: benchmarks/results/asmp/paper/runs/active_anneal_s2/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-1.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  what: the paper queue's active_anneal_s2, then 3M steps of the policy stage on the terrain curriculum, estimation weight −1 (not −3)
  before: +10M passive_base_s2, +5M active_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  seed: 2
  walk_checks: 1000000
- name: active_curriculum_w1_detanneal_s2
  env: ASMP-Go1-Active-v0
  partner: paper/passive_curriculum_anneal_s2
  warm_start: benchmarks/results/asmp/recipe/runs/active_curriculum_w1_s2/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  what: active_curriculum_w1_s2, then 1M steps of the deterministic estimator stage, the step size annealed to 0
  before: +10M passive_base_s2, +5M active_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (w −1)
  seed: 2
  walk_checks: 1000000
# The swing-height term in the curriculum's policy stage against the falls (seed 0, both partners alike):
# the falls on mu >= 0.5 are trips on the grid's 4 cm world at high mu (seed 0 after the curriculum pair:
# Active-SE 4, Passive-SE 3, against the goal's 2); the feet_clearance term (-30) took the branches' falls
# to 2 / 2 / 5 (passive_clear_s*, active_log_clear_s*). The queue's curriculum stage with it, from the
# queue's anneal runs, then the annealed estimator stage.
- name: active_curriculum_clear_s0
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_clear_detanneal_s0
  warm_start: benchmarks/results/asmp/paper/runs/active_anneal_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - reward_scales:{'feet_clearance':-30.0}
  what: active_anneal_s0, then 3M steps of policy stage on the terrain curriculum with the feet_clearance term (−30)
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  seed: 0
  walk_checks: 1000000
- name: active_curriculum_clear_detanneal_s0
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_clear_detanneal_s0
  warm_start: benchmarks/results/asmp/recipe/runs/active_curriculum_clear_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  what: active_curriculum_clear_s0, then 1M steps of the deterministic estimator stage, the step size annealed to 0
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (feet_clearance)
  seed: 0
  walk_checks: 1000000
- name: passive_curriculum_clear_s0
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_anneal_s0/ppo/ASMP-Go1-Passive-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - reward_scales:{'feet_clearance':-30.0}
  what: passive_anneal_s0, then 3M steps of policy stage on the terrain curriculum with the feet_clearance term (−30)
  before: +10M passive_base_s0, +5M passive_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  seed: 0
  walk_checks: 1000000
- name: passive_curriculum_clear_detanneal_s0
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_curriculum_clear_s0/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_kwargs
  what: passive_curriculum_clear_s0, then 1M steps of the deterministic estimator stage, the step size annealed to 0
  before: +10M passive_base_s0, +5M passive_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (feet_clearance)
  seed: 0
  walk_checks: 1000000
# More estimator steps in the last annealed stage, for the own estimator against its refit (goal 3: within
# 2x; the queue's curriculum_anneal leaves Active-SE 2.0-2.9x, its partner 1.4-2.5x). A refit fitted on
# rollouts with mu drawn per robot from U(0.25, 3) (zoo.evaluate_estimation --continuous-refit) scored as
# well as the grid's refit on seed 0's partner (0.082 against 0.084), so the gap is not the grid's 12 mu
# values; the refit takes ~9750 Adam steps of 1024 on its frozen data, the 1M-step estimator stage 46
# rollouts x 32 = ~1500. The queue's curriculum_anneal stage again from its curriculum runs, with 128 steps
# per rollout (est4x of the branches, where the policy still moved, was tried at 5M steps: 0.81x on-policy).
- name: active_curriculum_anneal_est4x_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_est4x_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: the queue's active_curriculum_s{seed}, then its curriculum_anneal stage with 128 estimator steps per rollout (not 32)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: passive_curriculum_anneal_est4x_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_kwargs
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: the queue's passive_curriculum_s{seed}, then its curriculum_anneal stage with 128 estimator steps per rollout (not 32)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
# A fall penalty against the falls (goal 2; seed 2, where the 4 cm count of the queue's last runs is
# Active-SE 15 of 1056 against its partner's 8): with the policy reading the true parameters in place of
# its estimate, Active-SE still fell 16 and its partner 6 (benchmarks/falls_true_estimate.py,
# ../paper/falls_true_estimate/), so its gait trips, not its estimate. Under the positive-only
# combination a fall costs only the reward the robot would have earned after it, and the estimation term
# scales that reward down; legged_gym and walk-these-ways add a termination term after their clipping. The
# queue's curriculum stage again from its last runs with fall_penalty -3 (about twice a standing robot's
# discounted reward), both partners alike.
- name: active_curriculum_fallpen_s2
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_fallpen_s2
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s2/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - fall_penalty:-3.0
  what: the queue's active_curriculum_anneal_s2, then 3M steps of the policy stage on the terrain curriculum with fall_penalty −3
  before: +10M passive_base_s2, +5M active_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal
  seed: 2
  walk_checks: 1000000
- name: passive_curriculum_fallpen_s2
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_anneal_s2/ppo/ASMP-Go1-Passive-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - fall_penalty:-3.0
  what: the queue's passive_curriculum_anneal_s2, then 3M steps of the policy stage on the terrain curriculum with fall_penalty −3
  before: +10M passive_base_s2, +5M passive_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal
  seed: 2
  walk_checks: 1000000
# The estimation weight −1 in the curriculum's policy stage, on every seed, against the falls (goal 2).
# Counted on the 4 cm world with 1056 robots (recipe/falls_4cm/), seed 2's trial above fell 4 where the
# queue's Active-SE (weight −3) fell 15 and its partner 8; 3M steps more at −3 (active_curriculum_long_s2)
# fell 32, the swing-height term at seed 0 13 against its partner's 7. The partner is the queue's
# Passive-SE (its curriculum stage has no estimation reward, so the pair is staged alike); the last stage
# is the queue's curriculum_anneal (128 estimator steps per rollout).
- name: active_curriculum_w1_s0
  env: ASMP-Go1-Active-v0
  partner: paper/passive_curriculum_anneal_s0
  warm_start: benchmarks/results/asmp/paper/runs/active_anneal_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-1.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  what: the paper queue's active_anneal_s0, then 3M steps of the policy stage on the terrain curriculum, estimation weight −1 (not −3)
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  seed: 0
  walk_checks: 1000000
- name: active_curriculum_w1_s1
  env: ASMP-Go1-Active-v0
  partner: paper/passive_curriculum_anneal_s1
  warm_start: benchmarks/results/asmp/paper/runs/active_anneal_s1/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-1.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  what: the paper queue's active_anneal_s1, then 3M steps of the policy stage on the terrain curriculum, estimation weight −1 (not −3)
  before: +10M passive_base_s1, +5M active_s1, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  seed: 1
  walk_checks: 1000000
- name: active_curriculum_w1_anneal_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: paper/passive_curriculum_anneal_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_curriculum_w1_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-1.0
  - friction_redraw_s:2.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: active_curriculum_w1_s{seed}, then the queue's curriculum_anneal stage (128 estimator steps per rollout)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (w −1)
  walk_checks: 1000000
# The fall-penalty pair's estimator, as the queue follows every policy stage: the frozen estimator of
# passive_curriculum_fallpen_s2 read every mu about twice too high after its policy changed (its falls
# 8 -> 14 may be the policy acting on that reading), so the pair is judged after the queue's last stage.
- name: active_curriculum_fallpen_anneal_s2
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_fallpen_anneal_s2
  warm_start: benchmarks/results/asmp/recipe/runs/active_curriculum_fallpen_s2/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - fall_penalty:-3.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: active_curriculum_fallpen_s2, then the queue's curriculum_anneal stage (128 estimator steps per rollout)
  before: +10M passive_base_s2, +5M active_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal, +3M curriculum (fall_penalty −3)
  seed: 2
  walk_checks: 1000000
- name: passive_curriculum_fallpen_anneal_s2
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_curriculum_fallpen_s2/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - fall_penalty:-3.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: passive_curriculum_fallpen_s2, then the queue's curriculum_anneal stage (128 estimator steps per rollout)
  before: +10M passive_base_s2, +5M passive_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal, +3M curriculum (fall_penalty −3)
  seed: 2
  walk_checks: 1000000
# The fall-penalty pair on seed 0 (seed 2's Active-SE fell 4 of 1056 after both stages, its partner 11).
- name: active_curriculum_fallpen_s0
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_fallpen_s0
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - fall_penalty:-3.0
  what: the queue's active_curriculum_anneal_s0, then 3M steps of the policy stage on the terrain curriculum with fall_penalty −3
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal
  seed: 0
  walk_checks: 1000000
- name: passive_curriculum_fallpen_s0
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_anneal_s0/ppo/ASMP-Go1-Passive-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - fall_penalty:-3.0
  what: the queue's passive_curriculum_anneal_s0, then 3M steps of the policy stage on the terrain curriculum with fall_penalty −3
  before: +10M passive_base_s0, +5M passive_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal
  seed: 0
  walk_checks: 1000000
- name: active_curriculum_fallpen_anneal_s0
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_fallpen_anneal_s0
  warm_start: benchmarks/results/asmp/recipe/runs/active_curriculum_fallpen_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - fall_penalty:-3.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: active_curriculum_fallpen_s0, then the queue's curriculum_anneal stage (128 estimator steps per rollout)
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal, +3M curriculum (fall_penalty −3)
  seed: 0
  walk_checks: 1000000
- name: passive_curriculum_fallpen_anneal_s0
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_curriculum_fallpen_s0/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - fall_penalty:-3.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: passive_curriculum_fallpen_s0, then the queue's curriculum_anneal stage (128 estimator steps per rollout)
  before: +10M passive_base_s0, +5M passive_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal, +3M curriculum (fall_penalty −3)
  seed: 0
  walk_checks: 1000000
# The fall penalty for Active-SE alone, on seed 1 (its partner the queue's Passive-SE, as the weight −1
# trials have it). On seeds 0 and 2 the penalty cut Active-SE's 4 cm falls (12 -> 6, 15 -> 4 of 1056) and
# raised its penalised partner's (5 -> 26, 8 -> 11) while slowing it. The penalty answers a cost of the
# estimation reward: under the positive-only combination the estimation term scales every step's reward
# down, so a fall (the loss of the reward after it) costs Active-SE less than it costs Passive-SE.
- name: active_curriculum_fallpen_s1
  env: ASMP-Go1-Active-v0
  partner: paper/passive_curriculum_anneal_s1
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s1/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - fall_penalty:-3.0
  what: the queue's active_curriculum_anneal_s1, then 3M steps of the policy stage on the terrain curriculum with fall_penalty −3
  before: +10M passive_base_s1, +5M active_s1, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal
  seed: 1
  walk_checks: 1000000
- name: active_curriculum_fallpen_anneal_s1
  env: ASMP-Go1-Active-v0
  partner: paper/passive_curriculum_anneal_s1
  warm_start: benchmarks/results/asmp/recipe/runs/active_curriculum_fallpen_s1/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - fall_penalty:-3.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params:
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: active_curriculum_fallpen_s1, then the queue's curriculum_anneal stage (128 estimator steps per rollout)
  before: +10M passive_base_s1, +5M active_s1, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +1M curriculum_anneal, +3M curriculum (fall_penalty −3)
  seed: 1
  walk_checks: 1000000
# Goal 3's friction gap: Active-SE's own friction loss is 2.3-3.1x its refit's after the queue's last stage,
# about 70 % of it the mu redraws every 2 s that the stage trains on (../paper/README.md, "What the own
# estimator's gap to its refit is made of"). The redraws change mu under all four feet at once, in mid-tile;
# the not-tried alternative there: mu changing at tile borders only, as on a labeller's path. The queue's
# last stage again from its curriculum runs, both partners, with mu per tile and robot (friction_source
# 'uniform', no redraws) on 4 m tiles (a border every 4 s at 1 m/s), the world the same 32 m.
- name: active_curriculum_anneal_tiles4_s0
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_tiles4_s0
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &tiles4_active_kwargs
  - privileged_critic:True
  - friction_source:'uniform'
  - reward_scale:-3.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:4.0
  - tile_rows:8
  - tile_cols:8
  params: &est128
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8}}]'
  what: the queue's active_curriculum_s0, then its curriculum_anneal stage (128 estimator steps) with mu per 4 m tile, no redraws
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  seed: 0
  walk_checks: 1000000
- name: passive_curriculum_anneal_tiles4_s0
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_s0/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'uniform'
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:4.0
  - tile_rows:8
  - tile_cols:8
  params: *est128
  what: the queue's passive_curriculum_s0, then its curriculum_anneal stage (128 estimator steps) with mu per 4 m tile, no redraws
  before: +10M passive_base_s0, +5M passive_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  seed: 0
  walk_checks: 1000000
# A longer redraw period in the last annealed stage (goal 3 against re-sensing): the 128-step stage of the
# queue (*_curriculum_anneal_est4x_s0) redraws mu every 2 s, which a refit in that world shows costs most of
# the own estimator's gap to the grid refit; mu per 4 m tile without redraws narrowed the gap (2.37x ->
# 2.05x) and widened the re-sensing error (0.259 -> 0.299). The same stage with mu redrawn every 4 s.
- name: active_curriculum_anneal_redraw4_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_redraw4_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:4.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128
  what: the queue's active_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps) with mu redrawn every 4 s (not 2 s)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: passive_curriculum_anneal_redraw4_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:4.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128
  what: the queue's passive_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps) with mu redrawn every 4 s (not 2 s)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
# Redraw intervals drawn per robot from U(2, 8) s in the last annealed stage: the 2 s redraws serve
# re-sensing, longer ones the grid (4 s: own / refit 1.57x, re-sensing 0.283 on seed 0; 2 s: 2.37x, 0.259).
# Seed 0 only: it scored as the 4 s stage did (own / refit 1.55x, re-sensing 0.281), so seeds 1 and 2 were not run.
- name: active_curriculum_anneal_redrawmix_s0
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_redrawmix_s0
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:[2.0,8.0]
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128
  what: the queue's active_curriculum_s0, then its curriculum_anneal stage (128 estimator steps) with each interval to the next redraw of mu drawn from U(2, 8) s (not 2 s)
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  seed: 0
  walk_checks: 1000000
- name: passive_curriculum_anneal_redrawmix_s0
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_s0/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:[2.0,8.0]
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128
  what: the queue's passive_curriculum_s0, then its curriculum_anneal stage (128 estimator steps) with each interval to the next redraw of mu drawn from U(2, 8) s (not 2 s)
  before: +10M passive_base_s0, +5M passive_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  seed: 0
  walk_checks: 1000000
# Between the 2 s and the 4 s stage on seed 0 (on-policy ratio 0.34x / 0.55x, own / refit 2.37x / 1.57x): 3 s.
- name: active_curriculum_anneal_redraw3_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_redraw3_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &redraw3_active_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:3.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128
  what: the queue's active_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps) with mu redrawn every 3 s (not 2 s)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: passive_curriculum_anneal_redraw3_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &redraw3_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:3.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128
  what: the queue's passive_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps) with mu redrawn every 3 s (not 2 s)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
# The queue's last stage (mu redrawn every 2 s) with the estimator trained only on pairs whose 30-step
# history felt one mu and one roughness (settle_steps 30): a refit on that stage's world lost 0.046 -> 0.074
# on the grid by the redraws, the straddling histories' labels shrinking every estimate to the mean.
- name: active_curriculum_anneal_settle_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_settle_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  params: &est128_settle
  - 'callback:[{''asmp_envs.estimation.training.EstimatorCallback'': {''updates_per_rollout'': 128, ''batch_size'': 1024, ''replay_rollouts'': 4, ''heldout_every'': 8, ''settle_steps'': 30}}]'
  what: the queue's active_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps) trained only on settled histories (settle_steps 30)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: passive_curriculum_anneal_settle_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_kwargs
  params: *est128_settle
  what: the queue's passive_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps) trained only on settled histories (settle_steps 30)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
# The roughness-rewarded variants through the settled-history stage, against the same seed's settled Passive-SE.
- name: active_roughness_curriculum_anneal_settle_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_curriculum_anneal_settle_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_curriculum_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  params: *est128_settle
  what: the queue's active_roughness_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps) trained only on settled histories (settle_steps 30)
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: active_joint_curriculum_anneal_settle_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_curriculum_anneal_settle_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_joint_curriculum_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  params: *est128_settle
  what: the queue's active_joint_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps) trained only on settled histories (settle_steps 30)
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
# A rougher terrain curriculum against the falls (goal 2). Active-SE's falls on μ ≥ 0.5 are trips on the 4 cm
# world at μ ≥ 1.75, and reading the true parameters in place of its estimate does not save them
# (paper/falls_true_estimate/): they are its gait's. The queue's curriculum stage tops out at 4 cm, the
# roughest world scored, so a promoted robot past it goes back to a random level; legged_gym trains on
# terrain harder than it deploys on. The queue's curriculum stage (3M steps, both partners, from the queue's
# anneal runs) with levels up to 6 cm (1-6 cm and flat: seven bands), then the queue's curriculum_anneal
# stage (128 estimator steps per rollout, the 0-4 cm levels of the 8 m tiles as before).
- name: passive_curriculum_rough6_s{seed}
  seeds: [0, 2, 1]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_anneal_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - roughness_levels:[0.01,0.02,0.03,0.04,0.05,0.06]
  what: the paper queue's passive_anneal_s{seed}, then its curriculum stage (3M steps) with roughness levels up to 6 cm (not 4)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  walk_checks: 1000000
- name: passive_curriculum_rough6_anneal_s{seed}
  seeds: [0, 2, 1]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_curriculum_rough6_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_kwargs
  params: *est128
  what: passive_curriculum_rough6_s{seed}, then the queue's curriculum_anneal stage (128 estimator steps per rollout)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (roughness to 6 cm)
  walk_checks: 1000000
- name: active_curriculum_rough6_s{seed}
  seeds: [0, 2, 1]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_rough6_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_anneal_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - roughness_levels:[0.01,0.02,0.03,0.04,0.05,0.06]
  what: the paper queue's active_anneal_s{seed}, then its curriculum stage (3M steps) with roughness levels up to 6 cm (not 4)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  walk_checks: 1000000
- name: active_curriculum_rough6_anneal_s{seed}
  seeds: [0, 2, 1]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_rough6_anneal_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_curriculum_rough6_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  params: *est128
  what: active_curriculum_rough6_s{seed}, then the queue's curriculum_anneal stage (128 estimator steps per rollout)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (roughness to 6 cm)
  walk_checks: 1000000
# The settled-history stage for 2M steps (goal 1 on seed 0, goal 3): at 1M steps Active-SE's own friction loss
# is 1.66x its refit (Passive-SE's 1.28x) and seed 0's ratio 0.54x; whether twice the steps, the step size
# annealed over all of them, bring Active-SE nearer its refit than its partner gains.
- name: active_curriculum_anneal_settle2m_s{seed}
  seeds: [0, 2, 1]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_settle2m_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  params: *est128_settle
  what: the queue's active_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps, settle_steps 30) for 2M steps (not 1M)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: passive_curriculum_anneal_settle2m_s{seed}
  seeds: [0, 2, 1]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_kwargs
  params: *est128_settle
  what: the queue's passive_curriculum_s{seed}, then its curriculum_anneal stage (128 estimator steps, settle_steps 30) for 2M steps (not 1M)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
# A stronger roughness reward for Active-Roughness (goal 3: its own roughness loss <= 0.8x Passive-SE's on the
# mean of three seeds; the queue's last stage gives 0.99x / 1.82x / 0.98x, its refits 0.75-1.03x: the
# behaviour carries no more roughness than Passive-SE's). The queue's curriculum stage at estimation weight
# -10 (not -3) from its active_roughness_anneal runs, then its curriculum_anneal stage (128 estimator steps).
# Seed 0 only: its own roughness loss rose 0.088 -> 0.110 (1.23x the partner), so seeds 1 and 2 were not run.
- name: active_roughness_curriculum_w10_s0
  env: ASMP-Go1-ActiveRoughness-v0
  partner: paper/passive_curriculum_anneal_s0
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_anneal_s0/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs: &roughness_w10_curriculum_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-10.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  what: the paper queue's active_roughness_anneal_s0, then 3M steps of the policy stage on the terrain curriculum, estimation weight −10 (not −3)
  before: +10M passive_base_s0, +5M active_roughness_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  seed: 0
  walk_checks: 1000000
- name: active_roughness_curriculum_w10_anneal_s0
  env: ASMP-Go1-ActiveRoughness-v0
  partner: paper/passive_curriculum_anneal_s0
  warm_start: benchmarks/results/asmp/recipe/runs/active_roughness_curriculum_w10_s0/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &roughness_w10_anneal_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-10.0
  - friction_redraw_s:2.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128
  what: active_roughness_curriculum_w10_s0, then the queue's curriculum_anneal stage (128 estimator steps per rollout)
  before: +10M passive_base_s0, +5M active_roughness_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (weight −10)
  seed: 0
  walk_checks: 1000000
# Goal 3 (Active-Roughness's own roughness loss <= 0.8x Passive-SE's, mean of three seeds): in the queue's
# last stage Active-Roughness's own roughness loss is 1.83x / 1.28x / 1.16x its refit's while Passive-SE's is
# 0.94x / 0.92x / 1.08x, and going from 1M to 2M steps of that stage took it 0.138 -> 0.061 / 0.112 -> 0.081
# / 0.136 -> 0.052 (Passive-SE 0.067 -> 0.053 / 0.085 -> 0.058 / 0.074 -> 0.066): its estimator may still be
# catching up. 2M steps more of the same stage from the queue's last runs, the step size annealed again,
# both partners alike.
- name: passive_curriculum_anneal_more2m_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_kwargs
  params: *est128_settle
  what: the queue's passive_curriculum_anneal_s{seed} (2M settled), then the same stage for 2M steps more, its step size annealed again
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_roughness_curriculum_anneal_more2m_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_curriculum_anneal_more2m_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_curriculum_anneal_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  params: *est128_settle
  what: the queue's active_roughness_curriculum_anneal_s{seed} (2M settled), then the same stage for 2M steps more, its step size annealed again
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
# The same 2M steps more for Active-SE and Active-Joint (their partner the Passive-SE above), so that all four
# staged variants are staged alike.
- name: active_curriculum_anneal_more2m_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_more2m_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  params: *est128_settle
  what: the queue's active_curriculum_anneal_s{seed} (2M settled), then the same stage for 2M steps more, its step size annealed again
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_joint_curriculum_anneal_more2m_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_curriculum_anneal_more2m_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_joint_curriculum_anneal_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *detfit_active_kwargs
  params: *est128_settle
  what: the queue's active_joint_curriculum_anneal_s{seed} (2M settled), then the same stage for 2M steps more, its step size annealed again
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
# The vision labels come from walks the last stage never fits on: the collection commands 0.6-1.2 m/s with
# turns of up to +-0.6 rad/s drawn every 4 s on 2 m tiles, where the last stage fits at 1 m/s straight on
# 8 m tiles. There the shipped estimators' per-step friction RMSE was 0.59 / 1.35 (Active-SE / Passive-SE)
# with the yaw rate below 0.15 rad/s and 1.30 / 2.15 above 0.5. The queue's last runs, then 1M steps of
# the same stage under the collection's commands, for the shipped pair (Active-SE seed 1, Passive-SE seed 2)
# and Active-SE's partner (Passive-SE seed 1).
- name: passive_curriculum_anneal_turning_s{seed}
  seeds: [1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &turning_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  params: *est128_settle
  what: the queue's passive_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands (0.6-1.2 m/s, turning up to 0.6 rad/s, drawn every 4 s, 2 m tiles)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_curriculum_anneal_turning_s{seed}
  seeds: [1]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_turning_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  params: *est128_settle
  what: the queue's active_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands (0.6-1.2 m/s, turning up to 0.6 rad/s, drawn every 4 s, 2 m tiles)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
# The turning stage above read the straight grid worse (every own estimator: friction +17-56 %, roughness
# +30-47 %; Active-SE seed 1's friction 1.97x its refit), the grid-only stage reads the vision collection
# worse: fit on a mix of both. The same 1M steps from the queue's last runs under the collection's commands,
# half of the command draws straight ahead (command_straight_prob 0.5: vy = yaw rate = 0, vx from
# 0.6-1.2 m/s), all four staged variants on three seeds, so that it can be the queue's last stage.
- name: passive_curriculum_anneal_mixed_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &mixed_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: the queue's passive_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands with half the draws straight ahead (2 m tiles)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_curriculum_anneal_mixed_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_mixed_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &mixed_active_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: the queue's active_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands with half the draws straight ahead (2 m tiles)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_roughness_curriculum_anneal_mixed_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_curriculum_anneal_mixed_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_curriculum_anneal_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *mixed_active_kwargs
  params: *est128_settle
  what: the queue's active_roughness_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands with half the draws straight ahead (2 m tiles)
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_joint_curriculum_anneal_mixed_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_curriculum_anneal_mixed_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_joint_curriculum_anneal_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *mixed_active_kwargs
  params: *est128_settle
  what: the queue's active_joint_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands with half the draws straight ahead (2 m tiles)
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
# The mix above on 2 m tiles read roughness worse than the turning stage (Passive-SE seed 1 0.058 -> 0.115,
# turning 0.077): walking straight crosses more tile borders, where the feet stand on another roughness than
# the trunk. The same mix on the grid-only stage's 8 m tiles (μ still redrawn every 2 s): first the shipped pair
# (Active-SE seed 1, Passive-SE seed 2) and Active-SE's partner, then, its labels as good as the 2 m mix's,
# all four staged variants on three seeds (the paper queue's `mixed` stage, benchmarks/trials/paper.yml).
- name: passive_curriculum_anneal_mixed8_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: the queue's passive_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands with half the draws straight ahead, on 8 m tiles
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_curriculum_anneal_mixed8_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_curriculum_anneal_mixed8_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &mixed8_active_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: the queue's active_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands with half the draws straight ahead, on 8 m tiles
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_roughness_curriculum_anneal_mixed8_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_curriculum_anneal_mixed8_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_curriculum_anneal_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *mixed8_active_kwargs
  params: *est128_settle
  what: the queue's active_roughness_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands with half the draws straight ahead, on 8 m tiles
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_joint_curriculum_anneal_mixed8_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_curriculum_anneal_mixed8_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_joint_curriculum_anneal_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *mixed8_active_kwargs
  params: *est128_settle
  what: the queue's active_joint_curriculum_anneal_s{seed}, then 1M steps of its last stage under the vision collection's commands with half the draws straight ahead, on 8 m tiles
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
# Against the falls: legged_gym's stumble penalty (feet_stumble, a foot pushed sideways more than 5x as hard
# as it is held up). On the 4 cm world (1056 robots, --seed 777) the queue's mixed-stage runs of seed 2 stumbled
# 0.016-0.017 times per robot and step and 0.12 in the second before a fall (benchmarks/results/asmp/recipe/
# falls_4cm/*_curriculum_anneal_mixed8_s2.json): the falls are trips. The queue's
# curriculum stage with the term at -1 in place of the queue's own, from the same run (anneal), then the queue's
# curriculum_anneal and mixed stages unchanged, both partners alike; compared with the queue's mixed runs.
- name: passive_stumble_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_anneal_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs: &stumble_passive_policy
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - reward_scales:{'feet_stumble':-1.0}
  what: the queue's passive_anneal_s{seed}, then its curriculum stage (3M, policy, terrain curriculum) with the stumble penalty at -1
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  walk_checks: 1000000
- name: active_stumble_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_stumble_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_anneal_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 3000000
  stage: policy
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - terrain_curriculum:True
  - reward_scales:{'feet_stumble':-1.0}
  what: the queue's active_anneal_s{seed}, then its curriculum stage (3M, policy, terrain curriculum) with the stumble penalty at -1
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal
  walk_checks: 1000000
- name: passive_stumble_anneal_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_stumble_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 2000000
  stage: estimator
  scored: false
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - reward_scales:{'feet_stumble':-1.0}
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128_settle
  what: passive_stumble_s{seed}, then the queue's curriculum_anneal stage (2M, settled fit, 128 steps)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (stumble -1)
  walk_checks: 1000000
- name: active_stumble_anneal_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_stumble_anneal_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_stumble_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 2000000
  stage: estimator
  scored: false
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - reward_scales:{'feet_stumble':-1.0}
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128_settle
  what: active_stumble_s{seed}, then the queue's curriculum_anneal stage (2M, settled fit, 128 steps)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (stumble -1)
  walk_checks: 1000000
- name: passive_stumble_mixed_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_stumble_anneal_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - reward_scales:{'feet_stumble':-1.0}
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: passive_stumble_anneal_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half straight, 8 m tiles)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (stumble -1), +2M curriculum_anneal
  walk_checks: 1000000
- name: active_stumble_mixed_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_stumble_mixed_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_stumble_anneal_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - reward_scales:{'feet_stumble':-1.0}
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: active_stumble_anneal_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half straight, 8 m tiles)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum (stumble -1), +2M curriculum_anneal
  walk_checks: 1000000
# For goal 3 (Active-Roughness's own roughness loss at most 0.8x Passive-SE's): its policy stages freeze an
# estimator that reads no roughness where they train (sampled commands on 2 m tiles: the offline fits found
# R^2 -0.05 there, 0.13 at 1 m/s straight on 8 m tiles with sampled actions), so the roughness error it is
# rewarded on carries little that its behaviour could change. A joint stage (policy and estimator learning
# together, as the paper trains) at 1 m/s straight on 8 m tiles, from the queue's mixed runs, then the queue's
# mixed stage again for the estimator under the vision commands; both partners alike.
- name: passive_rjoint_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_curriculum_anneal_mixed8_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 3000000
  scored: false
  env_kwargs: &rjoint_passive
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128_settle
  what: the queue's passive_curriculum_anneal_mixed8_s{seed}, then 3M steps of a joint stage (policy and estimator) at 1 m/s straight on 8 m tiles
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal, +1M mixed
  walk_checks: 1000000
- name: active_roughness_rjoint_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_rjoint_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_roughness_curriculum_anneal_mixed8_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 3000000
  scored: false
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  params: *est128_settle
  what: the queue's active_roughness_curriculum_anneal_mixed8_s{seed}, then 3M steps of a joint stage (policy and estimator) at 1 m/s straight on 8 m tiles
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal, +1M mixed
  walk_checks: 1000000
- name: passive_rjoint_mixed_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_rjoint_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: passive_rjoint_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half straight, 8 m tiles)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal, +1M mixed, +3M joint (1 m/s straight, 8 m)
  walk_checks: 1000000
- name: active_roughness_rjoint_mixed_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_rjoint_mixed_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_roughness_rjoint_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: active_roughness_rjoint_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half straight, 8 m tiles)
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal, +1M mixed, +3M joint (1 m/s straight, 8 m)
  walk_checks: 1000000
# Goal 1 on seed 0: the queue's curriculum_anneal stage (1 m/s straight) gave Active-SE 0.45x its partner's
# friction loss on seed 0, the mixed stage after it (half the command draws straight) 0.51x. The mixed stage
# with three quarters of the draws straight ahead, Active-SE and its partner alike.
- name: passive_mixed8s75_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.75
  params: *est128_settle
  what: the queue's passive_curriculum_anneal_s{seed}, then its mixed stage (1M, 8 m tiles) with three quarters of the command draws straight ahead (not half)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_mixed8s75_s{seed}
  seeds: [0, 1, 2]
  env: ASMP-Go1-Active-v0
  partner: passive_mixed8s75_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.75
  params: *est128_settle
  what: the queue's active_curriculum_anneal_s{seed}, then its mixed stage (1M, 8 m tiles) with three quarters of the command draws straight ahead (not half)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
# The spread of a stage run: the queue's mixed stage of seed 0 again, both partners, the same commands but the
# training seed (100), so that a change of a ratio by a lever can be set against a rerun's.
- name: passive_mixed8_s0_stageseed100
  seed: 100
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_anneal_s0/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: passive_curriculum_anneal_mixed8_s0 trained again with training seed 100 (the spread of a stage run)
  before: +10M passive_base_s0, +5M passive_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_mixed8_s0_stageseed100
  seed: 100
  env: ASMP-Go1-Active-v0
  partner: passive_mixed8_s0_stageseed100
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s0/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *mixed8_active_kwargs
  params: *est128_settle
  what: active_curriculum_anneal_mixed8_s0 trained again with training seed 100 (the spread of a stage run)
  before: +10M passive_base_s0, +5M active_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_roughness_mixed8_s0_stageseed100
  seed: 100
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_mixed8_s0_stageseed100
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_curriculum_anneal_s0/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *mixed8_active_kwargs
  params: *est128_settle
  what: active_roughness_curriculum_anneal_mixed8_s0 trained again with training seed 100 (the spread of a stage run)
  before: +10M passive_base_s0, +5M active_roughness_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_joint_mixed8_s0_stageseed100
  seed: 100
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_mixed8_s0_stageseed100
  warm_start: benchmarks/results/asmp/paper/runs/active_joint_curriculum_anneal_s0/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *mixed8_active_kwargs
  params: *est128_settle
  what: active_joint_curriculum_anneal_mixed8_s0 trained again with training seed 100 (the spread of a stage run)
  before: +10M passive_base_s0, +5M active_joint_s0, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: passive_mixed8_s2_stageseed100
  seed: 100
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_anneal_s2/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs:
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  params: *est128_settle
  what: passive_curriculum_anneal_mixed8_s2 trained again with training seed 100 (the spread of a stage run)
  before: +10M passive_base_s2, +5M passive_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
- name: active_mixed8_s2_stageseed100
  seed: 100
  env: ASMP-Go1-Active-v0
  partner: passive_mixed8_s2_stageseed100
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_anneal_s2/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *mixed8_active_kwargs
  params: *est128_settle
  what: active_curriculum_anneal_mixed8_s2 trained again with training seed 100 (the spread of a stage run)
  before: +10M passive_base_s2, +5M active_s2, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M curriculum_anneal
  walk_checks: 1000000
# An estimator of 60 observations (1.2 s) in place of 30 in the last two stages (goals 1 and 3). On the grid's
# frozen behaviours of the queue's mixed-stage runs of seed 0, a fresh estimator fitted on the grid's worlds
# (benchmarks/estimator_history.py, into benchmarks/results/asmp/estimator_history_long/) reads both parameters
# better the more of the past it sees, for every variant: H 30 -> 60 -> 120, friction refit Passive-SE 0.045 ->
# 0.036 -> 0.026, Active-SE 0.020 -> 0.015 -> 0.010; roughness Passive-SE 0.035 -> 0.029 -> 0.024,
# Active-Roughness 0.024 -> 0.019 -> 0.015. 60, not 120: with μ redrawn every 2 s (100 steps) a 120-step history
# always straddles a redraw, and re-sensing asks for the tile's μ 1 s after entering it. The queue's
# curriculum_anneal stage from its curriculum runs, with the estimator started afresh (zoo.train
# --fresh-estimator; the policy frozen, as in every estimator stage), then its mixed stage, both with
# history_length 60, every staged variant alike; settle_steps stays 30.
- name: passive_h60_s{seed}
  seeds: [0]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  fresh_estimator: true
  scored: false
  env_kwargs: &h60_straight_passive_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - history_length:60
  params: *est128_settle
  what: the queue's passive_curriculum_s{seed}, then its curriculum_anneal stage (2M, settled 128-step fit) with a fresh estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: passive_h60_mixed_s{seed}
  seeds: [0]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_h60_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &h60_mixed_passive_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  - history_length:60
  params: *est128_settle
  what: passive_h60_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half the draws straight, 8 m tiles) with the estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M h60
  walk_checks: 1000000
- name: active_h60_s{seed}
  seeds: [0]
  env: ASMP-Go1-Active-v0
  partner: passive_h60_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  fresh_estimator: true
  scored: false
  env_kwargs: &h60_straight_active_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - command_vx_range:[1.0,1.0]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[0.0,0.0]
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - history_length:60
  params: *est128_settle
  what: the queue's active_curriculum_s{seed}, then its curriculum_anneal stage (2M, settled 128-step fit) with a fresh estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: active_h60_mixed_s{seed}
  seeds: [0]
  env: ASMP-Go1-Active-v0
  partner: passive_h60_mixed_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_h60_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: &h60_mixed_active_kwargs
  - privileged_critic:True
  - friction_source:'robot'
  - reward_scale:-3.0
  - friction_redraw_s:2.0
  - tile_size:8.0
  - tile_rows:4
  - tile_cols:4
  - command_vx_range:[0.6,1.2]
  - command_vy_range:[0.0,0.0]
  - command_yaw_range:[-0.6,0.6]
  - command_resample_s:4.0
  - command_straight_prob:0.5
  - history_length:60
  params: *est128_settle
  what: active_h60_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half the draws straight, 8 m tiles) with the estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M h60
  walk_checks: 1000000
- name: active_roughness_h60_s{seed}
  seeds: [0]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_h60_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_curriculum_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  fresh_estimator: true
  scored: false
  env_kwargs: *h60_straight_active_kwargs
  params: *est128_settle
  what: the queue's active_roughness_curriculum_s{seed}, then its curriculum_anneal stage (2M, settled 128-step fit) with a fresh estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: active_roughness_h60_mixed_s{seed}
  seeds: [0]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_h60_mixed_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_roughness_h60_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *h60_mixed_active_kwargs
  params: *est128_settle
  what: active_roughness_h60_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half the draws straight, 8 m tiles) with the estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M h60
  walk_checks: 1000000
- name: active_joint_h60_s{seed}
  seeds: [0]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_h60_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_joint_curriculum_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  fresh_estimator: true
  scored: false
  env_kwargs: *h60_straight_active_kwargs
  params: *est128_settle
  what: the queue's active_joint_curriculum_s{seed}, then its curriculum_anneal stage (2M, settled 128-step fit) with a fresh estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: active_joint_h60_mixed_s{seed}
  seeds: [0]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_h60_mixed_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_joint_h60_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *h60_mixed_active_kwargs
  params: *est128_settle
  what: active_joint_h60_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half the draws straight, 8 m tiles) with the estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M h60
  walk_checks: 1000000
# The same two stages with the queue's estimator widened to 60 observations instead of started afresh (the
# fresh one, trained for 3M steps where the queue's had 24M, read μ worse on seed 0 than the queue's although
# its refit did better: own ÷ refit friction 1.81x / 2.35x for Passive-SE / Active-SE). A warm start to a
# longer history keeps the source's weights on the last 30 observations and weighs the older 30 by 0, so the
# stage starts from the queue's estimates and learns what the older observations add.
- name: passive_h60w_s{seed}
  seeds: [0]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/paper/runs/passive_curriculum_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  scored: false
  env_kwargs: *h60_straight_passive_kwargs
  params: *est128_settle
  what: the queue's passive_curriculum_s{seed}, then its curriculum_anneal stage (2M, settled 128-step fit) with the estimator widened to 60 observations (its weights on the last 30, 0 on the older ones, to start)
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: passive_h60w_mixed_s{seed}
  seeds: [0]
  env: ASMP-Go1-Passive-v0
  warm_start: benchmarks/results/asmp/recipe/runs/passive_h60w_s{seed}/ppo/ASMP-Go1-Passive-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *h60_mixed_passive_kwargs
  params: *est128_settle
  what: passive_h60w_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half the draws straight, 8 m tiles) with the estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M passive_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M h60w
  walk_checks: 1000000
- name: active_h60w_s{seed}
  seeds: [0]
  env: ASMP-Go1-Active-v0
  partner: passive_h60w_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_curriculum_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  scored: false
  env_kwargs: *h60_straight_active_kwargs
  params: *est128_settle
  what: the queue's active_curriculum_s{seed}, then its curriculum_anneal stage (2M, settled 128-step fit) with the estimator widened to 60 observations (its weights on the last 30, 0 on the older ones, to start)
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: active_h60w_mixed_s{seed}
  seeds: [0]
  env: ASMP-Go1-Active-v0
  partner: passive_h60w_mixed_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_h60w_s{seed}/ppo/ASMP-Go1-Active-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *h60_mixed_active_kwargs
  params: *est128_settle
  what: active_h60w_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half the draws straight, 8 m tiles) with the estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M active_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M h60w
  walk_checks: 1000000
- name: active_roughness_h60w_s{seed}
  seeds: [0]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_h60w_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_roughness_curriculum_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  scored: false
  env_kwargs: *h60_straight_active_kwargs
  params: *est128_settle
  what: the queue's active_roughness_curriculum_s{seed}, then its curriculum_anneal stage (2M, settled 128-step fit) with the estimator widened to 60 observations (its weights on the last 30, 0 on the older ones, to start)
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: active_roughness_h60w_mixed_s{seed}
  seeds: [0]
  env: ASMP-Go1-ActiveRoughness-v0
  partner: passive_h60w_mixed_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_roughness_h60w_s{seed}/ppo/ASMP-Go1-ActiveRoughness-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *h60_mixed_active_kwargs
  params: *est128_settle
  what: active_roughness_h60w_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half the draws straight, 8 m tiles) with the estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M active_roughness_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M h60w
  walk_checks: 1000000
- name: active_joint_h60w_s{seed}
  seeds: [0]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_h60w_s{seed}
  warm_start: benchmarks/results/asmp/paper/runs/active_joint_curriculum_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 2000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  scored: false
  env_kwargs: *h60_straight_active_kwargs
  params: *est128_settle
  what: the queue's active_joint_curriculum_s{seed}, then its curriculum_anneal stage (2M, settled 128-step fit) with the estimator widened to 60 observations (its weights on the last 30, 0 on the older ones, to start)
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum
  walk_checks: 1000000
- name: active_joint_h60w_mixed_s{seed}
  seeds: [0]
  env: ASMP-Go1-ActiveJoint-v0
  partner: passive_h60w_mixed_s{seed}
  warm_start: benchmarks/results/asmp/recipe/runs/active_joint_h60w_s{seed}/ppo/ASMP-Go1-ActiveJoint-v0_1
  steps: 1000000
  stage: estimator
  deterministic_rollouts: true
  estimator_lr_schedule: linear
  env_kwargs: *h60_mixed_active_kwargs
  params: *est128_settle
  what: active_joint_h60w_s{seed}, then the queue's mixed stage (1M, the vision collection's commands, half the draws straight, 8 m tiles) with the estimator of 60 observations
  before: +10M passive_base_s{seed}, +5M active_joint_s{seed}, +1M estfit, +3M staged, +1M redraw, +3M redraw_staged, +1M detfit, +1M anneal, +3M curriculum, +2M h60w
  walk_checks: 1000000
