cmake_minimum_required(VERSION 3.18)
project(granular_collapse VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  # DEM runs are long: an unoptimised build is never what a user wants by accident.
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# Every dependency is a Debian package (see README.md for why each is there).
find_package(box2d 2.4 REQUIRED)          # libbox2d-dev: shapes, AABBs, broadphase
find_package(Eigen3 3.3 REQUIRED NO_MODULE) # libeigen3-dev: least squares in analysis/
find_package(toml11 3 REQUIRED)           # libtoml11-dev: scene files
find_package(CLI11 2 REQUIRED)            # libcli11-dev: command lines
find_package(Threads REQUIRED)
# OpenMP (GCC's libgomp): the engine's force and integration loops on several threads.
find_package(OpenMP REQUIRED)
find_path(FCCP_INCLUDE_DIR libfccp/csv.h REQUIRED) # libfccp-dev: fast-cpp-csv-parser (header only)

add_subdirectory(src)
add_subdirectory(scenarios)
add_subdirectory(analysis)

option(GC_BUILD_TESTS "Build the GoogleTest suite and the benchmarks" ON)
if(GC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
