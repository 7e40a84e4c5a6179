# The training distribution (random worlds, robot and 5-15 pedestrians, as
# `training`) with the passages of the built-in evaluation worlds: 40 % office
# floors of rooms joined by 1.6-2.6 m doors (map.generate rooms, our extension; the
# building's doors are 1.8 m), the rest the narrow mix of `training-narrow` (70 %
# indoor, corridors 2.5-4.5 m wide). Routes and start/goal sampling inflate walls by
# 0.5 m, as the built-in worlds do, so that the doors stay open to them.
name: training-doors
map:
  generate: {type: mixed, rooms_probability: 0.4, indoor_probability: 0.7, corridor_radius: [2, 4], door_width: [1.6, 2.6]}
robot: random
humans: {count: [5, 15]}
planning_inflation: 0.5  # kRoomsPlanningInflation (src/hrlnav/map/rooms_world.hpp)
