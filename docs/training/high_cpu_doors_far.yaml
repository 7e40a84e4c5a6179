# Phase 2 on the doors family with goals 10-50 m away (worlds/training-doors-far; the
# mall's is 52 m, the paper's training goals 10-20 m), episodes of 1500 steps:
#   hrlnav train high --low models/skills_doors.pt --config docs/training/high_cpu_doors_far.yaml --out runs/high_doors_far
# Otherwise docs/training/high_cpu_doors_scratch.yaml (batch 128, a crash cost of 10,
# 20 epochs; `encoder_precision: auto`: the bfloat16 encoder of its phase 1 where the CPU
# has AVX512-BF16 or AMX, float32 elsewhere).
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 20, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: false}
env: {envs: 8, scenario: training-doors-far, crash_cost: 10}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
