# high_slam_wide.yaml with far goals: training-slam-wide-far.yaml (goals 10-50 m,
# 1500 steps) instead of worlds/training-slam-wide (10-20 m, 1000 steps).
#   hrlnav train high --low models/skills_long.pt --config docs/experiments/2026-12-22-phase-2-where-the-family-crashes/high_slam_wide_far.yaml --out runs/high_slam_wide_far --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2, target_entropy: 0}
schedule: {epochs: 20, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: docs/experiments/2026-12-22-phase-2-where-the-family-crashes/training-slam-wide-far.yaml, crash_cost: 99, crash_ends_episode: true}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
