# configs/low_cpu.yaml as the goal-curriculum run used it (before her_ratio); the
# first stage of models/skills_hindsight.pt. See docs/TRAINING.md.
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2}
schedule: {epochs: 80, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: false}
env: {envs: 8, scenario: training, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
