# libFuzzer targets (clang only): cmake -DHRLNAV_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
add_executable(fuzz_map_loader map_loader_fuzz.cpp)
target_compile_options(fuzz_map_loader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_map_loader PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_map_loader PRIVATE hrlnav::map)

add_executable(fuzz_ray_caster ray_caster_fuzz.cpp)
target_compile_options(fuzz_ray_caster PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_ray_caster PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_ray_caster PRIVATE hrlnav::sensor)
target_include_directories(fuzz_ray_caster PRIVATE ${PROJECT_SOURCE_DIR}/tests)
