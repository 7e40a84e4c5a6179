hrlnav_library(sensor SOURCES grid_ray_caster.cpp lidar.cpp DEPS hrlnav::map hrlnav::geometry hrlnav::core)
