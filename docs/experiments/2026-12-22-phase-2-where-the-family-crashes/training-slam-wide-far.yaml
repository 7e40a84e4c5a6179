# worlds/training-slam-wide with goals 10-50 m away and 1500 steps to reach them, as
# worlds/training-doors-far does for the doors mix: the paper's maps put their goals
# 36-73 m from the start.
name: training-slam-wide-far
map:
  generate:
    type: mixed
    rooms_probability: 0.4
    indoor_probability: 0.7
    corridor_radius: [3, 4]
    door_width: [2.2, 3.0]
    slam: {ragged: 0.3, speckle: 0.01, speckle_band: 0.3, clutter_per_100m2: 1.0}
robot: {random: true, min_goal_distance: 10, max_goal_distance: 50}
humans: {count: [5, 15]}
planning_inflation: 0.5  # kRoomsPlanningInflation (src/hrlnav/map/rooms_world.hpp)
max_steps: 1500
