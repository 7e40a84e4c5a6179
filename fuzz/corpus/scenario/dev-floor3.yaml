# A development world on a real SLAM map that the paper does not evaluate on: an
# office floor's long corridors and rooms (floor_3_0607 from the maps/ folder of
# https://github.com/leekwoon/hrl-nav, MIT licence, not shipped; point --map-path or
# HRLNAV_MAP_PATH at it), passages widened 1.5x. Random starts and goals 15-40 m apart
# and 4-9 random people: choose settings here, not on the paper-* worlds you report.
name: dev-floor3
map:
  file: floor_3_0607.yaml
  origin: [0.0, 0.0]
  resolution_scale: 1.5
robot:
  random: true
  min_goal_distance: 15
  max_goal_distance: 40
  goal_tolerance: 1.0
humans: {count: [4, 9]}
max_steps: 1000
