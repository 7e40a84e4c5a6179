# A small world for the ROS integration test: 10 m room, a wall to drive around,
# one pedestrian.
name: ros_room
map:
  file: ros_room.yaml
robot:
  start: [2.0, 5.0, 0.0]
  goal: [8.0, 6.0]
  goal_tolerance: 0.5
humans:
  - {start: [1.5, 1.2], goal: [3.5, 1.2], speed: 0.3}  # off the route: the test is about the plumbing
planning_inflation: 0.5
max_steps: 1000
