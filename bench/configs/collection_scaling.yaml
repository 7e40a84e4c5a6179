# Distributed collection measured (docs/PERFORMANCE.md, "Distributed collection"):
# the paper's network on the wide SLAM-like worlds, epochs of many steps and few
# updates, one thread per process. Compare
#   hrlnav train low --config bench/configs/collection_scaling.yaml --out /tmp/c1 --seed 1
#   mpirun -n 2 hrlnav train low --config bench/configs/collection_scaling.yaml --out /tmp/c2 --seed 1
sac: {batch_size: 256, encoder_precision: bfloat16}
schedule: {epochs: 3, steps_per_epoch: 4000, updates_per_epoch: 100, warmup_steps: 4000}
replay: {capacity: 100000, save_with_checkpoint: false}
env: {envs: 8, scenario: training-slam-wide}
eval: {every: 0}
threads: 1
