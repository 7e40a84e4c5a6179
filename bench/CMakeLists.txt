add_library(hrlnav_bench_sim STATIC sim_benchmarks.cpp)
target_include_directories(hrlnav_bench_sim PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hrlnav_bench_sim PUBLIC benchmark::benchmark PRIVATE hrlnav::crowd hrlnav::sim)
hrlnav_warnings(hrlnav_bench_sim)

add_library(hrlnav_bench_agents STATIC agent_benchmarks.cpp)
target_include_directories(hrlnav_bench_agents PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hrlnav_bench_agents PUBLIC benchmark::benchmark PRIVATE hrlnav::agents hrlnav::planning hrlnav::scenario)
hrlnav_warnings(hrlnav_bench_agents)

add_executable(hrlnav_benchmarks benchmarks_main.cpp)
target_link_libraries(hrlnav_benchmarks PRIVATE hrlnav_bench_sim hrlnav_bench_agents)

add_library(hrlnav_bench_learn STATIC learn_benchmarks.cpp)
target_include_directories(hrlnav_bench_learn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hrlnav_bench_learn PUBLIC benchmark::benchmark hrlnav::learn)
hrlnav_warnings(hrlnav_bench_learn)
target_link_libraries(hrlnav_benchmarks PRIVATE hrlnav_bench_learn)

add_library(hrlnav_bench_skills STATIC skills_benchmarks.cpp)
target_include_directories(hrlnav_bench_skills PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hrlnav_bench_skills PUBLIC benchmark::benchmark PRIVATE hrlnav_bench_learn hrlnav::skills)
hrlnav_warnings(hrlnav_bench_skills)
target_link_libraries(hrlnav_benchmarks PRIVATE hrlnav_bench_skills)
