hrlnav_library(sensor SOURCES grid_ray_caster.cpp lidar.cpp scan_noise.cpp scan_change.cpp DEPS hrlnav::map hrlnav::geometry hrlnav::core)
