# A development world on a real map that the paper does not evaluate on: a coarse
# (0.25 m) indoor map of blocky rooms and passages (indoor from the maps/ folder of
# https://github.com/leekwoon/hrl-nav, MIT licence, not shipped; point --map-path or
# HRLNAV_MAP_PATH at it). Random starts and goals 8-20 m apart and 2-6 random people:
# choose settings here, not on the paper-* worlds you report.
name: dev-indoor
map:
  file: indoor.yaml
  origin: [0.0, 0.0]
robot:
  random: true
  min_goal_distance: 8
  max_goal_distance: 20
  goal_tolerance: 1.0
humans: {count: [2, 6]}
max_steps: 1000
