# Fine-tuning models/skills_long.pt on the training worlds with doors (docs/TRAINING.md,
# "Fine-tuning for doors"):
#   hrlnav train low --config docs/training/low_cpu_doors_finetune.yaml --init models/skills_long.pt --out runs/low_doors_ft --seed 11
# As docs/training/low_cpu_narrow.yaml (30,000 random warm-up steps, 12,000 updates of
# the fresh critics alone, anchored actor), on worlds/training-doors (40 % office floors
# with 1.6-2.6 m doors), but the actor learns at the preset's rate and the anchor lets
# go: its weight falls from 1 to 0 over the first 20,000 actor updates
# (sac.anchor_decay_updates). The fixed anchor of the narrow run held the actor where it
# started. About 50 min on a 2-core CPU alone (3013 s measured, docs/TRAINING.md).
sac: {actor_lr: 1.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-5, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.04, anchor_weight: 1.0, anchor_decay_updates: 20000}
schedule: {epochs: 50, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 30000, critic_warmup_updates: 12000}
replay: {capacity: 1000000, save_with_checkpoint: false}
env: {envs: 8, scenario: training-doors, reward_scale: 15, arrival_credit: true}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
