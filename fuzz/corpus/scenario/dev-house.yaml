# A development world on a real map that the paper does not evaluate on: a house
# floor plan with rooms and doorways (house from the maps/ folder of
# https://github.com/leekwoon/hrl-nav, MIT licence, not shipped; point --map-path or
# HRLNAV_MAP_PATH at it), widened 1.5x. Random starts and goals 8-25 m apart and 2-5
# random people: choose settings here, not on the paper-* worlds you report.
name: dev-house
map:
  file: house.yaml
  origin: [0.0, 0.0]
  resolution_scale: 1.5
robot:
  random: true
  min_goal_distance: 8
  max_goal_distance: 25
  goal_tolerance: 1.0
humans: {count: [2, 5]}
max_steps: 1000
