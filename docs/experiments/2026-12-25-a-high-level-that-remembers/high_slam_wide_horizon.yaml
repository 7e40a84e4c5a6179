# docs/experiments/2026-12-22-phase-2-where-the-family-crashes/high_slam_wide.yaml with a
# longer horizon: sac.gamma 0.998 instead of the reference's 0.99, and the crash priced by
# the same rule as there, crash_cost = gamma / (1 - gamma) = 499 (what never arriving is
# worth). At 0.99 a step costs -1 and a goal 300 steps away is worth -95 against a crash's
# -100: far from the goal the high level has almost nothing to lose by crashing, and these
# worlds' episodes run 200-600 steps on average. At 0.998: -226 against -500.
# Float32 encoders, as the runs it is compared with.
#   hrlnav train high --low models/skills_long.pt --config docs/experiments/2026-12-25-a-high-level-that-remembers/high_slam_wide_horizon.yaml --out runs/high_slam_wide_horizon --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.998, batch_size: 128, initial_alpha: 0.2, target_entropy: 0, encoder_precision: float32}
schedule: {epochs: 20, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, crash_cost: 499, crash_ends_episode: true}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
