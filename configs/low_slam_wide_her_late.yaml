# configs/low_slam_wide.yaml with hindsight relabelling only from epoch 61, after 60
# epochs on the family's own goals: the schedule models/skills_long.pt had (67 epochs
# without relabelling, then with it). With relabelling from the first epoch the SLAM-wide
# families crash 5-10x more per metre driven than without it, which in turn hardly goes
# to its goals (docs/experiments/2026-12-21-phase-1-without-relabelling.md).
#   hrlnav train low --config configs/low_slam_wide_her_late.yaml --out runs/low_slam_wide_her_late --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 121, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
her_from_epoch: 61
