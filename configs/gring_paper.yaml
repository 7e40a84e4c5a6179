# GRING (Guldenring et al. 2020, "Learning local planners for human-aware navigation
# in indoor environments"), the paper's second learned baseline, trained with PPO on
# our training distribution. Settings of their reference code (stable-baselines PPO2,
# start_scripts/training_params/ppo2_params.csv): gamma 0.99, lambda 0.95, 700 steps per
# environment and update, 8 minibatches, 4 epochs, clip 0.2, entropy 0.003, learning
# rate 1e-4, gradient norm 0.5; their dynamic-setup reward (reward function 2) and the
# raw-data input (scan and next waypoint, rounded to 5 cm). They share one network
# between policy and value; here each has its own, with the same learning rate.
# They train for 10 M steps; 1.2 M here (the CPU budget). The waypoint is the goal:
# the paper's protocol gives no method a global planner (docs/PAPER.md, "Baselines").
ppo: {gamma: 0.99, gae_lambda: 0.95, policy_lr: 1.0e-4, value_lr: 1.0e-4, policy_epochs: 4, value_epochs: 4,
      minibatch_size: 1400, clip: 0.2, entropy_coef: 0.003, max_grad_norm: 0.5}
reward: {goal: 10, approach: 4.5, withdrawal: 5.5, obstacle_margin: 0.2, collision: 15, pedestrian: 7,
         pedestrian_radius: 0.85, still_forgiveness_s: 0.8, standing: 0.001, turning_on_spot: 0.01}
inputs: {resolution: 0.05}
schedule: {iterations: 107, steps_per_iteration: 11200}
env: {envs: 16, scenario: training, goal_curriculum: {iterations: 14, start: [2, 6]}}
eval: {every: 10, episodes: 20}
