# Phase 1 exactly as the reference (PAPER.md §4): 121 epochs x (5000 steps,
# 1000 updates), 5000 warm-up steps, 5M transitions, lr 1e-4, tau 5e-4.
sac: {actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, tau: 5.0e-4, gamma: 0.99, batch_size: 256}
schedule: {epochs: 121, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 5000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training, reward_scale: 15}
eval: {every: 5, episodes: 20, skill: goal-oriented}
