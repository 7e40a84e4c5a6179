# configs/low_slam_wide.yaml with a crash that pays the per-step penalties it escapes
# (env.crash_pays_penalties): under the reference reward a crash costs at most 15 * 0.2
# while one step in the discomfort zone costs as much, so the penalty skills learned to
# crash out of narrow places (docs/experiments/2026-12-20-the-crash-weight-is-no-lever.md).
# Priced at the rate of the step before, (w_rotation w^2 + w_discomfort p) / (1 - gamma),
# a crash is never cheaper than staying, and costs the skills without penalties nothing more.
#   hrlnav train low --config configs/low_slam_priced.yaml --out runs/low_slam_priced --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 121, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, reward_scale: 15, arrival_credit: true, crash_pays_penalties: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
