# Phase 1 from scratch on the training worlds with doors (worlds/training-doors: 40 %
# office floors of rooms joined by 1.6-2.6 m doors, the rest narrow corridors of
# 2.5-4.5 m; the door check (docs/experiments/2026-12-17-doors-and-narrow-worlds.md) shows no agent passing a 1.8 m door),
# otherwise configs/low_cpu.yaml (the preset behind models/skills_long.pt) with its
# epochs raised to the 165 that family took:
#   hrlnav train low --config docs/training/low_cpu_doors_scratch.yaml --out runs/low_doors_scratch --seed 1
# The encoder runs its products on bfloat16 inputs (float32 weights; docs/PERFORMANCE.md,
# "A bfloat16 encoder"): 1.5x the float32 update rate on a CPU with AVX512-BF16 or AMX
# (the Xeon VM: 16.1 against 10.8 updates/s, `hrlnav bench learn`), emulated and ~10x
# slower on one without, so `auto` picks float32 there. In float32 an epoch took 75 s on that
# VM (3.4 h for 165); Ctrl-C saves, --resume continues with the replay buffer
# (docs/TRAINING.md).
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2, encoder_precision: auto}
schedule: {epochs: 165, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}  # ~1.1 GB beside the checkpoint: a resume keeps its data
env: {envs: 8, scenario: training-doors, reward_scale: 15, arrival_credit: true, goal_curriculum: {epochs: 30, start: [2, 6]}}
eval: {every: 5, episodes: 20, skill: goal-oriented}
her_ratio: 0.5
