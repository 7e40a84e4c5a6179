# Phase 1 tuned for a 2-core CPU: the reference network, skill distribution and
# reward terms, with a faster schedule: higher learning rates and target
# smoothing, a smaller initial entropy coefficient, batch 128. Updates are what
# costs here (collection is ~70x cheaper per step), so each epoch collects the
# reference's 5000 steps for its 1000 updates: more varied data for free.
# arrival_credit: success also pays the forward bonus that ending the episode
# forgoes; without it the first CPU run learned to circle instead of arriving
# (docs/TRAINING.md). goal_curriculum: the first epochs get goals 2-6 m away,
# widening linearly to the training distribution's 10-20 m by epoch 30 (measured:
# fewer collisions, as many arrivals as without it; docs/TRAINING.md).
# her_ratio: half the sampled transitions get a goal the robot reached later in
# the episode (hindsight), with the progress and arrival terms recomputed: 4-10x
# more arrivals than without it (docs/TRAINING.md; models/skills.pt is that run).
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2}
schedule: {epochs: 130, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
