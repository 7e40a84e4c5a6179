hrlnav_library(sim SOURCES robot.cpp nav_env.cpp vec_env.cpp
  DEPS hrlnav::sensor hrlnav::map hrlnav::geometry hrlnav::core
  PRIVATE_DEPS fmt::fmt)
