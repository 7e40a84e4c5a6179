# Phase 2 on the family trained from scratch on the worlds with doors
# (docs/training/low_cpu_doors_scratch.yaml, docs/TRAINING.md), on the same worlds:
#   hrlnav train high --low runs/low_doors_scratch/policy.pt --config docs/training/high_cpu_doors_scratch.yaml --out runs/high_doors_scratch
# Otherwise docs/training/high_cpu_doors.yaml (configs/high_cpu.yaml's rates and
# relabelling, batch 128, a crash cost of 10, 20 epochs on training-doors), with the
# bfloat16 encoder of its phase 1 where the CPU has AVX512-BF16 or AMX (`auto`;
# float32 elsewhere).
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 20, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: false}
env: {envs: 8, scenario: training-doors, crash_cost: 10}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
