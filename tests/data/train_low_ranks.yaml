# Phase-1 training of a small network for long enough (40 short epochs) that a test
# can kill one of its MPI ranks midway (tests/distributed/mpi_train.sh).
sac: {batch_size: 16, channels: 4, encoder_hidden: 16, hidden: 16}
schedule: {epochs: 40, steps_per_epoch: 40, updates_per_epoch: 5, warmup_steps: 20}
replay: {capacity: 4000}
env: {envs: 2, scenario: training}
threads: 1
