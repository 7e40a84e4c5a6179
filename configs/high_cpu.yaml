# Phase 2 for a 2-core CPU: the reference's rates and relabelling, batch 128, and
# the reference's 5000 environment steps per 1000 updates (collection is cheap
# next to updates), with fewer epochs (the evaluation curve is flat after ~10).
# crash_cost (our extension; the reference prices a crash only by the time it
# loses): a crash step costs 10 more than a step, so the high level learns to
# avoid what ends an evaluation episode. With it the mall went from 81 % / 4 %
# collisions to 92 % / 1 % (docs/experiments/2026-12-18-built-in-worlds-with-and-without-layers.md).
# target_entropy 0 (SAC's default: -5, one nat below zero per weight): alpha falls at
# Adam's fixed rate until the entropy reaches the target, and at -5 it falls to 0.004
# and the pre-tanh means run off until a weight sits at its bound in 41-83 % of the
# steps of the development worlds; at 0 alpha stops at ~0.016 and no weight sits
# there in more than 20 %
# (docs/experiments/2026-12-21-phase-2-target-entropy.md).
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, tau: 5.0e-3, gamma: 0.99, batch_size: 128, initial_alpha: 0.2, target_entropy: 0}
schedule: {epochs: 20, steps_per_epoch: 5000, updates_per_epoch: 1000, warmup_steps: 5000}
replay: {capacity: 1000000, save_with_checkpoint: true}
env: {envs: 8, scenario: training, crash_cost: 10}
eval: {every: 5, episodes: 20}
her_ratio: 0.8
