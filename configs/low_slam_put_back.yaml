# Phase 1 for the paper's protocol on real maps: the reference's budget (121 epochs x
# (5000 steps, 1000 updates) at batch 256: 31 M sample-gradients) on the SLAM-like
# training worlds (worlds/training-slam: the doors mix with ragged walls, stray
# returns and clutter), with the CPU preset's learning rates, arrival credit, goal
# curriculum and hindsight relabelling (configs/low_cpu.yaml says why each), the
# goal distance clipped at 20 m (docs/TRAINING.md), the bfloat16 encoder where the
# CPU has it (`auto`; as the doors family was trained; 1.7x the float32 update rate on
# the AMX Xeon) and the replay buffer kept with every checkpoint, so that the run
# resumes in one piece. A crash puts the
# robot back where it was and the episode goes on (env.crash_ends_episode: false).
# Tried, not adopted: the robot, unable to reverse, is trapped facing walls
# (docs/experiments/2026-12-20-the-crash-weight-is-no-lever.md).
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 121, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-slam, reward_scale: 15, arrival_credit: true, crash_ends_episode: false, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: mild}
her_ratio: 0.5
