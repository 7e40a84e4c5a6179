# The CPU recipe of models/skills_long.pt (docs/training/low_cpu_hindsight.yaml: faster
# rates, goal curriculum, arrival credit, hindsight 0.5) at the reference's budget and
# batch, in one piece, on worlds/training-oncoming: the training distribution with half of
# its people walking at the robot as it sets out. skills_long turns away from such people
# in the paper's mall and never comes back for its goal
# (docs/experiments/2026-12-25-a-high-level-that-remembers.md).
#   hrlnav train low --config configs/low_oncoming.yaml --out runs/low_oncoming --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 121, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-oncoming, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
