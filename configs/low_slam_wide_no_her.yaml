# configs/low_slam_wide.yaml without phase-1 hindsight relabelling (her_ratio 0), as the
# paper trains phase 1. Tests whether relabelling from the first epoch is what keeps the
# SLAM-wide families crashing where skills_long (67 epochs without it) learned safe skills
# (docs/experiments/2026-12-21-relabelled-crashes-paid-as-arrivals.md).
#   hrlnav train low --config configs/low_slam_wide_no_her.yaml --out runs/low_slam_wide_no_her --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 121, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
