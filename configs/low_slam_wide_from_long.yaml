# models/skills_long.pt fine-tuned on worlds/training-slam-wide with the doors fine-tuning
# preset (docs/training/low_cpu_doors_finetune.yaml: 30,000 random warm-up steps, 12,000
# updates of the fresh critics alone, an actor anchor that lets go over 20,000 updates),
# now that relabelled crashes are no longer paid as arrivals. The doors fine-tuning
# collapsed once the anchor let go (training crashes 0.93 at epoch 40, docs/TRAINING.md);
# this run tests whether that collapse was the relabelling defect.
#   hrlnav train low --config configs/low_slam_wide_from_long.yaml --init models/skills_long.pt --out runs/low_slam_wide_from_long --seed 11
sac: {actor_lr: 1.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-5, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.04, anchor_weight: 1.0, anchor_decay_updates: 20000, encoder_precision: auto}
schedule: {epochs: 50, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 30000, critic_warmup_updates: 12000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam-wide, reward_scale: 15, arrival_credit: true}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
