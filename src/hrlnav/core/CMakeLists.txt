find_package(Threads REQUIRED)
hrlnav_library(core SOURCES random.cpp error.cpp atomic_file.cpp thread_pool.cpp progress.cpp DEPS Threads::Threads)
