hrlnav_library(scenario SOURCES scenario.cpp
  DEPS hrlnav::crowd hrlnav::sim hrlnav::map
  PRIVATE_DEPS yaml-cpp)
target_compile_definitions(hrlnav_scenario PRIVATE HRLNAV_WORLDS_DIR="${PROJECT_SOURCE_DIR}/worlds")
