# The paper's seeded schedule (benchmarks/asmp_paper.py; zoo.experiments runs it). Per seed: a Passive-SE
# base trained from scratch on tiles (μ and roughness per tile), then every variant branched from its base
# with one μ per robot and episode, the Active variants with the estimation-reward weight; No-SE, whose
# policy does not see the estimate, has its own base. Then the staged schedule of RMA / A-RMA for the
# staged variants (zoo.train --stage), both partners alike: (i) the policy frozen while the estimator catches
# up with itself in the loop (1M steps: on the shipped Active-SE the logged held-out friction R² rose from
# 0.03 to about 0.66 within about 1M steps with the policy frozen), (ii) the estimator frozen while the policy
# fine-tunes against it (3M steps). Then the same pair again with μ redrawn every 2 s within the episode
# (friction_redraw_s), so that μ changes under the estimator as it does at tile borders: trained with one μ
# per robot and episode, the staged Active-SE's estimate took many seconds to follow a change of μ (its error
# 1 s after entering a tile 1.00, after the redraw pair 0.45: benchmarks/results/asmp/resensing/). Last, an
# estimator stage whose frozen policy acts deterministically (as every evaluation does) at 1 m/s straight on
# 8 m tiles: on the training distribution (sampled actions and commands, 2 m tiles) the histories carry no
# roughness a fresh fit finds (held-out R² −0.05, benchmarks/results/asmp/roughness_offline_fit*.json), in
# these conditions R² 0.56; on seed 1 this stage took the grid roughness loss of Passive-SE 1.048 → 0.132 and
# of Active-SE 0.690 → 0.445, friction 0.672 → 0.295 and 0.280 → 0.103 (recipe trials *_detfit_s1; with
# turning commands, *_detwalk_s1, Active-SE's roughness reading was lost again: 1.041). Last, 1M steps more
# of that stage with the estimator's Adam step size decayed linearly to 0 (zoo.train --estimator-lr-schedule
# linear): with a constant step size the estimator a stage ends with is one step of a noisy walk (seed 2:
# its own friction loss 4.4x a fresh fit's, the estimate's spread at one mu twice the fit's); the recipe
# trial active_detfit_anneal_s2, the same stage from the run before detfit, took seed 2's loss 0.087 -> 0.061.
# Then, against the falls (Active-SE fell 8 / 5 / 4 of 1152 robots on mu >= 0.5 after anneal, Passive-SE
# 5 / 2 / 0): 3M steps of the policy stage on the terrain curriculum of legged_gym (terrain_curriculum, with the
# training's sampled commands and 2 m tiles again), then the annealed estimator stage once more, for the
# estimator the fine-tuned policy has lost. On seed 0 (recipe trials active_anneal_curriculum_s0 and
# active_anneal_policy_s0) the curriculum took Active-SE's falls 8 -> 2, the same 3M steps without it 8 -> 10;
# its own friction loss went 0.087 -> 0.332, and the annealed stage after it 0.069. Seed 0's curriculum runs of
# both partners are the first of those recipe trials, linked in runs/ (the same zoo.train commands but for the log
# folder).
# The last stage takes 128 estimator Adam steps per rollout, not the config's 32 (a stage's params, for that
# stage only): recipe trials *_curriculum_anneal_est4x_s{0,1,2} from the queue's curriculum runs took
# Active-SE's own roughness loss 0.159 -> 0.114 / 0.181 -> 0.149 / 0.203 -> 0.115 (friction 0.069 -> 0.069 /
# 0.060 -> 0.057 / 0.052 -> 0.049); a 1M-step stage at 32 takes ~1500 steps of 1024 samples where the refit
# that scores it takes ~9750 (those trials were the queue's last stage until the settled one below).
# The last stage fits the estimator only on settled histories (settle_steps 30: a pair whose μ or roughness
# changed within its 30-step history is left out; about 30 % of the pairs at a 2 s redraw period, labelled
# with the new μ while they look like the old one, pull every estimate towards the mean) and runs 2M env
# steps, not 1M: recipe trials *_curriculum_anneal_settle_s{0,1,2} (1M) took Active-SE's own friction loss
# ÷ its refit's 2.37 / 2.32 / 3.13 -> 1.66 / 1.63 / 1.59, and *_curriculum_anneal_settle2m_s{0,2} (2M)
# took seed 0's on-policy ratio to its partner 0.54x -> 0.45x. Active-SE's and Passive-SE's curriculum_anneal
# runs of every seed are the settle2m trials, linked in runs/ (the same zoo.train commands but for the log
# folder); Active-Roughness's and Active-Joint's were trained by this queue.
# Last, that stage for 1M env steps more under the vision collection's commands (0.6-1.2 m/s, turning up to
# 0.6 rad/s, drawn every 4 s) with half of the draws straight ahead (command_straight_prob 0.5), on its 8 m tiles:
# fitted only at 1 m/s straight, the shipped Active-SE's per-step friction error in the vision collection grew
# with the yaw rate (RMSE 0.59 below 0.15 rad/s, 1.30 above 0.5), and its head told ice from gravel less well
# than Passive-SE's. Recipe trials *_curriculum_anneal_mixed8_s{0,1,2}, every staged variant's run of this stage,
# linked in runs/ (the same zoo.train commands but for the log folder): the shipped pair's vision labels 0.494 ->
# 0.396 RMSE (Passive-SE's 0.698 -> 0.499), every pair of the paper's types further apart than in Passive-SE's
# head; Active-SE's own friction ratio 0.45x / 0.13x / 0.27x -> 0.51x / 0.12x / 0.27x; Active-Roughness's roughness
# ratio 1.12x -> 1.44x on the mean (benchmarks/results/asmp/paper/README.md). On 2 m tiles (*_mixed_s{seed})
# the same stage cost every own roughness reading 41-100 %.
logs: logs/paper
out: benchmarks/results/asmp/paper
agents: trained_agents
seeds: [0, 1, 2]
base_steps: 10000000
branch_steps: 5000000
check_every: 1000000
env_kwargs: ["privileged_critic:True"]          # every run: the critic sees the privileged terrain
branch_env_kwargs: ["friction_source:'robot'"]  # every branch: one μ per robot and episode
estimation_weight: -3.0                         # the recipe's best trial: active_critic_robot_w3
variants:                                       # label: env id
  nose: ASMP-Go1-NoSE-v0
  passive: ASMP-Go1-Passive-v0
  active: ASMP-Go1-Active-v0
  active_roughness: ASMP-Go1-ActiveRoughness-v0
  active_joint: ASMP-Go1-ActiveJoint-v0
stages:                                         # tag, zoo.train --stage, env steps
  - {tag: estfit, stage: estimator, steps: 1000000}
  - {tag: staged, stage: policy, steps: 3000000}
  - {tag: redraw, stage: estimator, steps: 1000000, env_kwargs: ["friction_redraw_s:2.0"]}
  - {tag: redraw_staged, stage: policy, steps: 3000000}   # (the redraw carries on from the stage before)
  - {tag: detfit, stage: estimator, steps: 1000000, deterministic_rollouts: true,
     env_kwargs: &straight_8m ["command_vx_range:[1.0,1.0]", "command_vy_range:[0.0,0.0]", "command_yaw_range:[0.0,0.0]",
                               "tile_size:8.0", "tile_rows:4", "tile_cols:4"]}
  - {tag: anneal, stage: estimator, steps: 1000000, deterministic_rollouts: true, estimator_lr_schedule: linear}
  # against the falls: the policy on the terrain curriculum (sampled commands and 2 m tiles again), then the
  # annealed estimator stage once more for the estimator the fine-tuned policy lost (not scored in between)
  - {tag: curriculum, stage: policy, steps: 3000000, scored: false, env_kwargs: ["terrain_curriculum:True"],
     drop_env_kwargs: [command_vx_range, command_vy_range, command_yaw_range, tile_size, tile_rows, tile_cols]}
  # (128 estimator steps per rollout, not the config's 32: see the comment at the top; scored, as the stage
  # before the last one, for the tables' comparison)
  - {tag: curriculum_anneal, stage: estimator, steps: 2000000, deterministic_rollouts: true, scored: true,
     estimator_lr_schedule: linear, env_kwargs: *straight_8m, drop_env_kwargs: [terrain_curriculum],
     params: &est128_settle ["callback:[{'asmp_envs.estimation.training.EstimatorCallback': {'updates_per_rollout': 128, 'batch_size': 1024, 'replay_rollouts': 4, 'heldout_every': 8, 'settle_steps': 30}}]"]}
  # (the same stage under the vision collection's commands, half of the draws straight ahead, on its 8 m tiles:
  # see the comment at the top)
  - {tag: mixed, stage: estimator, steps: 1000000, deterministic_rollouts: true, estimator_lr_schedule: linear,
     env_kwargs: ["command_vx_range:[0.6,1.2]", "command_vy_range:[0.0,0.0]", "command_yaw_range:[-0.6,0.6]",
                  "command_resample_s:4.0", "command_straight_prob:0.5"],
     drop_env_kwargs: [command_vx_range, command_vy_range, command_yaw_range], params: *est128_settle}
staged: [passive, active, active_roughness, active_joint]
stage_scored_seeds: []     # seeds whose intermediate stage is scored too; walk checks measure it on every seed
main_loss: {active_roughness: roughness_loss}  # the loss a variant is meant to improve (the median seed's)
paper_figure8:             # the paper's Figure 8 table: Passive, Friction, Roughness, Joint
  passive: {friction_loss: 1.00, roughness_loss: 1.00, torque_penalty: -0.34}
  active: {friction_loss: 0.47, roughness_loss: 1.06, torque_penalty: -0.87}
  active_roughness: {friction_loss: 0.99, roughness_loss: 0.72, torque_penalty: -0.84}
  active_joint: {friction_loss: 0.49, roughness_loss: 0.80, torque_penalty: -1.18}
