# Stage 1 of the shipped skill family (docs/TRAINING.md): the first CPU preset,
# with the reference reward. Stage 2 resumed its checkpoint with low_cpu_stage2.yaml.
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2}
schedule: {epochs: 60, steps_per_epoch: 2000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: false}
env: {envs: 8, scenario: training, reward_scale: 15}
eval: {every: 5, episodes: 20, skill: goal-oriented}
