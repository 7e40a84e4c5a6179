# high_slam_wide_full.yaml (the reference's phase-2 budget) with a longer horizon:
# sac.gamma 0.995 and the crash priced by the same rule, crash_cost = gamma / (1 - gamma)
# = 199. At 0.99 every choice made 12 m or more from the goal is followed by a return of
# -96 to -99, crash or not (skill_returns.py); at 0.995 an arrival 250 steps later is worth
# -143 against a crash's -200, and the critic settles sooner than at 0.998.
#   hrlnav train high --low models/skills_long.pt --config docs/experiments/2026-12-25-a-high-level-that-remembers/high_slam_wide_full_horizon.yaml --out runs/high_slam_wide_full_horizon --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.995, batch_size: 256, initial_alpha: 0.2, target_entropy: 0}
schedule: {epochs: 81, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, crash_cost: 199, crash_ends_episode: true}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
