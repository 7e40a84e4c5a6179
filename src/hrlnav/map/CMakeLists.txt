hrlnav_library(map
  SOURCES occupancy_grid.cpp gray_image.cpp ros_map.cpp distance_transform.cpp cost_map.cpp
          grid_planner.cpp procedural_worlds.cpp rooms_world.cpp slam_artifacts.cpp
  DEPS hrlnav::core hrlnav::geometry
  PRIVATE_DEPS yaml-cpp PNG::PNG)
