add_executable(hrlnav main.cpp map_command.cpp render_command.cpp bench_command.cpp sim_command.cpp eval_command.cpp report_command.cpp explain_command.cpp train_command.cpp world_spec.cpp)
target_link_libraries(hrlnav PRIVATE hrlnav::deploy hrlnav::hierarchy hrlnav::skills hrlnav::report hrlnav::render hrlnav::eval hrlnav::scenario hrlnav::sim hrlnav::map hrlnav_bench_sim hrlnav_bench_learn hrlnav_bench_skills
  CLI11::CLI11 fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json)
hrlnav_warnings(hrlnav)
target_link_libraries(hrlnav PRIVATE hrlnav::ros_bridge)
if(HRLNAV_HAVE_ROS)
  target_compile_definitions(hrlnav PRIVATE HRLNAV_HAVE_ROS)
  target_link_libraries(hrlnav PRIVATE hrlnav_rosbag_reader)
endif()
