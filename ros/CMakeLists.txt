# ROS 1 integration (optional): the nodes and the bag reader. ROS 1 message headers
# do not compile as C++20, so these targets are C++17 and talk to hrlnav only through
# the C++17-clean headers of hrlnav::ros_bridge.
set(_ros_python /usr/bin/python3)  # catkin/ament helpers need Debian's python modules
if(EXISTS ${_ros_python})
  set(Python3_EXECUTABLE ${_ros_python} CACHE FILEPATH "Python for ROS cmake helpers")
  set(PYTHON_EXECUTABLE ${_ros_python} CACHE FILEPATH "Python for ROS cmake helpers")
endif()
find_package(roscpp QUIET)
if(NOT roscpp_FOUND)
  message(STATUS "hrlnav: ROS 1 (roscpp) not found: ROS nodes are skipped")
  set(HRLNAV_HAVE_ROS OFF PARENT_SCOPE)
  return()
endif()
find_package(sensor_msgs REQUIRED)
find_package(nav_msgs REQUIRED)
find_package(geometry_msgs REQUIRED)
find_package(std_msgs REQUIRED)
find_package(visualization_msgs REQUIRED)
find_package(rosgraph_msgs REQUIRED)
find_package(tf2 REQUIRED)
find_package(tf2_ros REQUIRED)
find_package(tf2_geometry_msgs REQUIRED)
find_package(rosbag REQUIRED)
set(HRLNAV_HAVE_ROS ON PARENT_SCOPE)
message(STATUS "hrlnav: ROS 1 found: building hrlnav_controller, hrlnav_sim and `hrlnav explain`")

add_library(hrlnav_ros_deps INTERFACE)
target_include_directories(hrlnav_ros_deps SYSTEM INTERFACE ${roscpp_INCLUDE_DIRS} ${sensor_msgs_INCLUDE_DIRS}
  ${nav_msgs_INCLUDE_DIRS} ${geometry_msgs_INCLUDE_DIRS} ${std_msgs_INCLUDE_DIRS} ${visualization_msgs_INCLUDE_DIRS}
  ${rosgraph_msgs_INCLUDE_DIRS} ${tf2_INCLUDE_DIRS} ${tf2_ros_INCLUDE_DIRS} ${tf2_geometry_msgs_INCLUDE_DIRS} ${rosbag_INCLUDE_DIRS})
target_link_libraries(hrlnav_ros_deps INTERFACE ${roscpp_LIBRARIES} ${tf2_LIBRARIES} ${tf2_ros_LIBRARIES} ${rosbag_LIBRARIES})

function(hrlnav_ros_target target)
  set_target_properties(${target} PROPERTIES CXX_STANDARD 17)
  target_link_libraries(${target} PRIVATE hrlnav_ros_deps)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# Targets are *_node (hrlnav_sim is the simulator library); the programs keep the ROS names.
add_executable(hrlnav_controller_node controller_node.cpp)
set_target_properties(hrlnav_controller_node PROPERTIES OUTPUT_NAME hrlnav_controller)
target_link_libraries(hrlnav_controller_node PRIVATE hrlnav::ros_bridge)
hrlnav_ros_target(hrlnav_controller_node)

add_executable(hrlnav_sim_node sim_node.cpp)
set_target_properties(hrlnav_sim_node PROPERTIES OUTPUT_NAME hrlnav_sim)
target_link_libraries(hrlnav_sim_node PRIVATE hrlnav::ros_bridge)
hrlnav_ros_target(hrlnav_sim_node)

add_library(hrlnav_rosbag_reader STATIC bag_reader.cpp)
target_include_directories(hrlnav_rosbag_reader PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hrlnav_rosbag_reader PUBLIC hrlnav::ros_bridge)
hrlnav_ros_target(hrlnav_rosbag_reader)

add_executable(hrlnav_ros_check test/ros_check.cpp)
hrlnav_ros_target(hrlnav_ros_check)

# A package.xml beside the binaries lets roslaunch find them (ROS_PACKAGE_PATH=build/ros).
configure_file(package.xml ${CMAKE_CURRENT_BINARY_DIR}/package.xml COPYONLY)

if(HRLNAV_BUILD_TESTS)
  add_test(NAME ros.integration COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test/integration_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(ros.integration PROPERTIES TIMEOUT 240 RUN_SERIAL TRUE LABELS ros)
endif()

# roslaunch finds the package (and its launch files and RViz config) in build/ros.
foreach(f launch/sim.launch launch/controller.launch rviz/hrlnav.rviz)
  configure_file(${f} ${CMAKE_CURRENT_BINARY_DIR}/${f} COPYONLY)
endforeach()
if(HRLNAV_BUILD_TESTS)
  add_test(NAME ros.launch_files COMMAND ${CMAKE_COMMAND} -E env ROS_PACKAGE_PATH=${CMAKE_CURRENT_BINARY_DIR}
    roslaunch --nodes hrlnav sim.launch rviz:=false)
  set_tests_properties(ros.launch_files PROPERTIES PASS_REGULAR_EXPRESSION "/hrlnav_sim.*/hrlnav_controller|/hrlnav_controller.*/hrlnav_sim" LABELS ros)
endif()
if(HRLNAV_BUILD_TESTS)
  add_test(NAME cli.explain_missing_bag COMMAND hrlnav explain --agent dwa --bag ${CMAKE_CURRENT_BINARY_DIR}/no_such.bag)
  set_tests_properties(cli.explain_missing_bag PROPERTIES PASS_REGULAR_EXPRESSION "no_such.bag: cannot read the bag" LABELS ros)
endif()
