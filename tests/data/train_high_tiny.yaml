# A few seconds of phase-2 training for the CLI tests (a small network).
sac: {batch_size: 16, channels: 4, encoder_hidden: 16, hidden: 16}
schedule: {epochs: 2, steps_per_epoch: 40, updates_per_epoch: 5, warmup_steps: 20}
replay: {capacity: 2000}
env: {envs: 2, scenario: training}
eval: {every: 2, episodes: 1}
her_ratio: 0.8
threads: 1
