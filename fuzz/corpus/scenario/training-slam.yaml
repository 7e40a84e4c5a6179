# The training distribution of `training-doors` (random indoor, outdoor and rooms
# worlds, robot and 5-15 pedestrians) with what real SLAM maps have and drawn worlds
# lack (map.generate.slam, our extension): wall edges grown ragged by a cell in
# places (two passes at 30 %), stray single-cell returns within 0.3 m of walls (1 %),
# and small clutter (0.1-0.4 m squares, 1 per 100 m² of free space, 1.5 m or more from
# walls, so that it narrows the open and closes no corridor). Procedural, so
# training needs no outside data and never sees the evaluation maps.
name: training-slam
map:
  generate:
    type: mixed
    rooms_probability: 0.4
    indoor_probability: 0.7
    corridor_radius: [2, 4]
    door_width: [1.6, 2.6]
    slam: {ragged: 0.3, speckle: 0.01, speckle_band: 0.3, clutter_per_100m2: 1.0}
robot: random
humans: {count: [5, 15]}
planning_inflation: 0.5  # kRoomsPlanningInflation (src/hrlnav/map/rooms_world.hpp)
