# Generator of the built-in evaluation worlds (its output is shipped in worlds/).
add_executable(hrlnav_make_worlds make_worlds.cpp)
target_link_libraries(hrlnav_make_worlds PRIVATE hrlnav::map PNG::PNG)
hrlnav_warnings(hrlnav_make_worlds)
