hrlnav_library(scenario SOURCES scenario.cpp
  DEPS hrlnav::crowd yaml-cpp hrlnav::sim hrlnav::map
  PRIVATE_DEPS)
target_compile_definitions(hrlnav_scenario PRIVATE HRLNAV_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
