# Phase 2 for the paper's protocol on real maps: the reference's schedule and budget
# (81 epochs x (5000 steps, 1000 updates) at batch 256: 20.7 M sample-gradients, 80 %
# of goals relabelled) on the SLAM-like training worlds that configs/low_slam.yaml
# trains its skill family on, the replay buffer kept with every checkpoint.
# One deviation from the reference's reward (docs/PAPER.md): a crash ends the episode
# and costs gamma / (1 - gamma) = 99 on top of its -1, so that it is worth exactly
# what never arriving is, as in evaluation, where a crash is a failure. With the
# reference's reward (a crash puts the robot back and costs one step) driving as fast
# as the progress weight allows is optimal, and the high level learns just that.
# target_entropy 0, as configs/high_cpu.yaml (SAC's default -5 lets the skill weights run
# to their bounds; docs/experiments/2026-12-21-phase-2-target-entropy.md, measured there
# on 20 epochs: this schedule's 81 would only give alpha longer to fall at -5).
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, encoder_precision: auto, target_entropy: 0}
schedule: {epochs: 81, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam, crash_cost: 99, crash_ends_episode: true}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
