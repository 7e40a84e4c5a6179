# The preset the second stage of models/skills_hindsight.pt ran with: it resumed
# the goal-curriculum run (today's configs/low_cpu.yaml without her_ratio) at its
# epoch-67 checkpoint and added hindsight relabelling (her_ratio 0.5); stopped with
# Ctrl-C after epoch 130. See docs/TRAINING.md.
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2}
schedule: {epochs: 140, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: false}
env: {envs: 8, scenario: training, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
