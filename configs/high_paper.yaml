# Phase 2 exactly as the reference (PAPER.md §5): 81 epochs x (5000 steps, 1000
# updates), lr 3e-4, tau 5e-3, batch 256, 80 % of goals relabelled (future).
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256}
schedule: {epochs: 81, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
