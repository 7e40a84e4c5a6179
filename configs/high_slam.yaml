# Phase 2 for the paper's protocol on real maps: the reference's schedule and budget
# (81 epochs x (5000 steps, 1000 updates) at batch 256: 20.7 M sample-gradients, 80 %
# of goals relabelled) on the SLAM-like training worlds that configs/low_slam.yaml
# trains its skill family on, the replay buffer kept with every checkpoint.
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, encoder_precision: bfloat16}
schedule: {epochs: 81, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
