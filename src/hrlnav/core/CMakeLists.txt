hrlnav_library(core SOURCES random.cpp error.cpp atomic_file.cpp)
