# configs/low_slam_wide.yaml on worlds/training-mix: half the worlds as the paper's
# generator draws them, half with SLAM-like artefacts. Trained on the SLAM-like worlds
# alone the family crashes in 40-60 % of its episodes, its policy stuck where no single
# change of command helps (docs/experiments/2026-12-21-a-crash-the-family-cannot-avoid.md);
# trained on the paper's worlds alone it has safe skills that stay safe on them.
#   hrlnav train low --config configs/low_mix.yaml --out runs/low_mix --seed 1
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 256, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 121, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training-mix, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
