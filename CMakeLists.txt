cmake_minimum_required(VERSION 3.25)
project(hrlnav VERSION 0.1.0 LANGUAGES CXX)

# Architecture: one library per concept, dependencies point one way:
#   core -> geometry -> map -> sensor -> sim -> render -> apps
# Nothing below `learn` knows about learning; `learn` knows nothing of navigation;
# `skills` (phase 1) and `hierarchy` (phase 2) glue them.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HRLNAV_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(HRLNAV_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(HRLNAV_BUILD_TESTS "Build the tests" ON)
option(HRLNAV_ROS "Build the ROS 1 nodes when ROS is installed" ON)
option(HRLNAV_PYTHON "Build the Python package when pybind11 and Python's headers are installed" ON)

include(cmake/Warnings.cmake)
include(cmake/Sanitizers.cmake)

find_package(PkgConfig REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(benchmark REQUIRED)
# LibTorch's CMake helpers look for a Python; Debian's is the one with its modules.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Torch REQUIRED)

# The Python package (python/): not in sanitizer builds, whose runtime a Python process
# does not load. It links the static libraries into a shared module, so they are built
# position-independent.
set(HRLNAV_HAVE_PYTHON OFF)
if(HRLNAV_PYTHON AND NOT HRLNAV_SANITIZE)
  if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG)
  endif()
  if(pybind11_FOUND)
    set(HRLNAV_HAVE_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    set(HRLNAV_PYTHON_DIR "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages" CACHE STRING
        "where cmake --install puts the Python package, relative to the prefix")
  else()
    message(STATUS "hrlnav: no Python package (needs pybind11-dev and python3-dev)")
  endif()
endif()

# Evaluation over MPI ranks (src/hrlnav/distributed): with Debian's OpenMPI, not in
# sanitizer builds (OpenMPI's own allocations read as leaks there).
option(HRLNAV_MPI "build the MPI parts (mpirun -n N hrlnav eval ...) when OpenMPI is found" ON)
set(HRLNAV_HAVE_MPI OFF)
if(HRLNAV_MPI AND NOT HRLNAV_SANITIZE)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API; no deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(HRLNAV_HAVE_MPI ON)
  else()
    message(STATUS "hrlnav: no MPI evaluation (needs libopenmpi-dev)")
  endif()
endif()

# Reproducible floating point: the determinism test pins a trajectory hash, so the
# compiler must not fuse multiply-adds differently between builds.
add_compile_options(-ffp-contract=off)

include(cmake/HrlnavLibrary.cmake)
include(cmake/TorchPch.cmake)

add_subdirectory(src/hrlnav/core)
add_subdirectory(src/hrlnav/geometry)
add_subdirectory(src/hrlnav/map)
add_subdirectory(src/hrlnav/planning)
add_subdirectory(src/hrlnav/sensor)
add_subdirectory(src/hrlnav/sim)
add_subdirectory(src/hrlnav/crowd)
add_subdirectory(src/hrlnav/scenario)
add_subdirectory(src/hrlnav/learn)
add_subdirectory(src/hrlnav/agents)
add_subdirectory(src/hrlnav/deploy)
add_subdirectory(src/hrlnav/eval)
add_subdirectory(src/hrlnav/render)
add_subdirectory(src/hrlnav/report)
add_subdirectory(src/hrlnav/skills)
add_subdirectory(src/hrlnav/baselines)
if(HRLNAV_HAVE_MPI)
  add_subdirectory(src/hrlnav/distributed)
endif()
add_subdirectory(src/hrlnav/hierarchy)
add_subdirectory(src/hrlnav/ros_bridge)
add_subdirectory(bench)
add_subdirectory(tools)
set(HRLNAV_HAVE_ROS OFF)
if(HRLNAV_ROS)
  add_subdirectory(ros)
endif()
add_subdirectory(apps/hrlnav)
# The binary looks for its data in ../share/hrlnav beside it (hrlnav/core/install_paths.hpp).
install(DIRECTORY configs worlds models DESTINATION share/hrlnav)

if(HRLNAV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(HRLNAV_HAVE_PYTHON)
  add_subdirectory(python)
endif()
if(HRLNAV_FUZZ)
  add_subdirectory(fuzz)
endif()
