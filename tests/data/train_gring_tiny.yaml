# A few seconds of GRING training for the CLI tests (a small network).
ppo: {channels: 4, encoder_hidden: 16, hidden: 16, policy_epochs: 2, value_epochs: 2, minibatch_size: 32}
schedule: {iterations: 2, steps_per_iteration: 40}
env: {envs: 2, scenario: training}
eval: {every: 2, episodes: 1}
threads: 1
