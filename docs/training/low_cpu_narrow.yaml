# Fine-tuning models/skills_long.pt for narrower passages (docs/TRAINING.md):
#   hrlnav train low --config docs/training/low_cpu_narrow.yaml --init models/skills_long.pt --out runs/low_narrow
# The CPU preset's hindsight relabelling on worlds/training-narrow (2.5-4.5 m corridors,
# 70 % indoor). The actor starts from the shipped family; 30,000 random warm-up steps
# (the critics must see actions the loaded actor never takes), then its fresh critics
# learn alone for 12,000 updates; then the actor learns at a tenth of the preset's rate,
# anchored to the loaded actor (anchor_weight: without it three runs collapsed to
# crashing within 1000 actor updates, docs/training/narrow_try*). The entropy
# coefficient starts where the family's run ended (0.04). No goal curriculum.
sac: {actor_lr: 3.0e-5, critic_lr: 3.0e-4, alpha_lr: 3.0e-5, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.04, anchor_weight: 1.0}
schedule: {epochs: 60, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 30000, critic_warmup_updates: 12000}
replay: {capacity: 1000000, save_with_checkpoint: false}
env: {envs: 8, scenario: training-narrow, reward_scale: 15, arrival_credit: true}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
