# hrlnav_library(NAME SOURCES ... DEPS ...): one library per concept, headers under
# src/hrlnav/<name>/, included as <hrlnav/<name>/header.hpp>.
function(hrlnav_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  # STATIC explicitly: catkin (found for the ROS nodes) switches BUILD_SHARED_LIBS on.
  add_library(hrlnav_${name} STATIC ${ARG_SOURCES})
  add_library(hrlnav::${name} ALIAS hrlnav_${name})
  target_include_directories(hrlnav_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(hrlnav_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  hrlnav_warnings(hrlnav_${name})
endfunction()
