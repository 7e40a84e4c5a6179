# high_slam_wide.yaml at the reference's phase-2 budget: 81 epochs x (5000 steps, 1000
# updates) at batch 256 (20.7 M sample-gradients, eight times the 20-epoch runs), one run,
# resumable with its buffer (--resume).
#   hrlnav train high --low models/skills_long.pt --config docs/experiments/2026-12-22-phase-2-where-the-family-crashes/high_slam_wide_full.yaml --out runs/high_slam_wide_full --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, initial_alpha: 0.2, target_entropy: 0}
schedule: {epochs: 81, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, crash_cost: 99, crash_ends_episode: true}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
