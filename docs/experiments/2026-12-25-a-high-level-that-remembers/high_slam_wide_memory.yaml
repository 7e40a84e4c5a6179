# docs/experiments/2026-12-22-phase-2-where-the-family-crashes/high_slam_wide.yaml (target
# entropy 0, batch 128, 20 epochs, training-slam-wide, a crash ends the episode at cost 99)
# with one change: the high level also sees where the robot was 50 and 200 steps ago
# (10 s and 40 s), dead-reckoned from its velocities (travel_memory). The encoders run
# in float32, as the runs it is compared with did (an AVX2 machine's auto).
#   hrlnav train high --low models/skills_long.pt --config docs/experiments/2026-12-25-a-high-level-that-remembers/high_slam_wide_memory.yaml --out runs/high_slam_wide_memory --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2, target_entropy: 0, encoder_precision: float32}
schedule: {epochs: 20, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, crash_cost: 99, crash_ends_episode: true}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
travel_memory: [50, 200]
