# The worlds alone: high_slam_wide.yaml with configs/high_cpu.yaml's crash (a cost of 10,
# the robot put back where it was and the episode going on), to tell which of that
# config's two changes does what.
#   hrlnav train high --low models/skills_long.pt --config docs/experiments/2026-12-22-phase-2-where-the-family-crashes/high_slam_wide_put_back.yaml --out runs/high_slam_wide_put_back --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2, target_entropy: 0}
schedule: {epochs: 20, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, crash_cost: 10}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
