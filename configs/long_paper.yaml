# LONG (Long et al. 2018, "Towards optimally decentralized multi-robot collision
# avoidance via deep RL"), the paper's learned baseline, trained with PPO on our
# training distribution. Table I of Long et al.: lambda 0.95, gamma 0.99,
# T_max 8000 steps per update, E_phi 20 policy epochs, E_V 10 value epochs,
# lr_theta 5e-5, lr_phi 1e-3; their reward (+15 arrival, -15 collision,
# 2.5 x progress, -0.1 |w| above 0.7 of the turn limit) and 3 stacked scans.
# Long et al. adapt a KL penalty where this uses the clipped surrogate (0.2), and
# train in two stages on multi-robot scenarios where this uses our worlds with
# phase 1's goal curriculum (goals 2-6 m widening to 10-20 m), for a comparison
# on the same data as the skill family (docs/PAPER.md, "Baselines").
ppo: {gamma: 0.99, gae_lambda: 0.95, policy_lr: 5.0e-5, value_lr: 1.0e-3, policy_epochs: 20, value_epochs: 10,
      minibatch_size: 1024, clip: 0.2, entropy_coef: 0.0}
reward: {arrival: 15, collision: 15, progress: 2.5, rotation: 0.1, rotation_threshold_share: 0.7}
inputs: {frames: 3}
schedule: {iterations: 150, steps_per_iteration: 8000}
env: {envs: 16, scenario: training, goal_curriculum: {iterations: 20, start: [2, 6]}}
eval: {every: 10, episodes: 20}
