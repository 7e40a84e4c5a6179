# The training distribution (random worlds, robot and 5-15 pedestrians, as
# `training`) with narrower passages: 70 % indoor worlds whose corridors are
# 2.5-4.5 m wide (corridor_radius 2-4 coarse cells of 0.5 m; the paper's are
# 3.5-4.5 m). For fine-tuning a skill family for 3 m corridors and doors
# (docs/TRAINING.md).
name: training-narrow
map:
  generate: {type: mixed, indoor_probability: 0.7, corridor_radius: [2, 4]}
robot: random
humans: {count: [5, 15]}
