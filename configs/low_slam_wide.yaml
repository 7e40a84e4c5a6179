# configs/low_slam.yaml on worlds/training-slam-wide: the same SLAM artefacts with the
# passages of the paper's generator and of the evaluation maps (3-4 m corridors,
# 2.2-3.0 m doors) instead of training-slam's 2 m corridors and 1.6 m doors, where the
# family learned to crash out of the discomfort zone
# (docs/experiments/2026-12-20-the-crash-weight-is-no-lever.md).
#   hrlnav train low --config configs/low_slam_wide.yaml --out runs/low_slam_wide --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 121, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
