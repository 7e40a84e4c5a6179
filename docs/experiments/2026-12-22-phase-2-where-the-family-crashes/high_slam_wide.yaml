# configs/high_cpu.yaml (target entropy 0, batch 128, 20 epochs) with two changes, so
# that phase 2 meets what the evaluation meets: the SLAM-like worlds with the paper's
# passage widths (worlds/training-slam-wide), where skills_long's skills crash in 17-43 %
# of the episodes, and a crash that ends the episode at the price of never arriving
# (crash_cost 99 = gamma / (1 - gamma)), as in configs/high_slam.yaml.
#   hrlnav train high --low models/skills_long.pt --config docs/experiments/2026-12-22-phase-2-where-the-family-crashes/high_slam_wide.yaml --out runs/high_slam_wide --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2, target_entropy: 0}
schedule: {epochs: 20, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, crash_cost: 99, crash_ends_episode: true}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
