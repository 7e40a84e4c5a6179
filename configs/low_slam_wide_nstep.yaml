# configs/low_slam_wide.yaml with five-step targets (sac.n_step): on the SLAM-like worlds
# the family's escapes from a crash pay off 6-15 steps later and one-step targets
# credit them to the policy that crashes anyway
# (docs/experiments/2026-12-21-a-crash-the-family-cannot-avoid.md).
#   hrlnav train low --config configs/low_slam_wide_nstep.yaml --out runs/low_slam_wide_nstep --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, initial_alpha: 0.2, encoder_precision: auto, n_step: 5}
schedule: {epochs: 121, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
