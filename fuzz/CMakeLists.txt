# libFuzzer targets (clang only): cmake -DHRLNAV_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
# hrlnav_fuzz_target(NAME SOURCE LIBRARY...): fuzz_NAME from SOURCE, linked to the libraries.
function(hrlnav_fuzz_target name source)
  add_executable(fuzz_${name} ${source})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
endfunction()

hrlnav_fuzz_target(map_loader map_loader_fuzz.cpp hrlnav::map)
hrlnav_fuzz_target(ray_caster ray_caster_fuzz.cpp hrlnav::sensor)
target_include_directories(fuzz_ray_caster PRIVATE ${PROJECT_SOURCE_DIR}/tests)
hrlnav_fuzz_target(archive archive_fuzz.cpp hrlnav::core)
hrlnav_fuzz_target(scenario scenario_fuzz.cpp hrlnav::scenario)
# Map files named in a scenario are looked for beside it: the test data's small maps.
target_compile_definitions(fuzz_scenario PRIVATE HRLNAV_FUZZ_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
