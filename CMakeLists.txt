cmake_minimum_required(VERSION 3.18)
project(granular_collapse VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  # DEM runs are long: an unoptimised build is never what a user wants by accident.
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# The git revision the build is made from, found at every build (src/git_revision.cmake): --version,
# manifest.txt and summary.csv name it.
find_package(Git QUIET)
set(GC_GENERATED_DIR "${PROJECT_BINARY_DIR}/generated")
add_custom_target(gc_git_revision
  COMMAND "${CMAKE_COMMAND}" "-DGIT_EXECUTABLE=${GIT_EXECUTABLE}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}"
          "-DOUT=${GC_GENERATED_DIR}/gc_git_revision.hpp" -P "${PROJECT_SOURCE_DIR}/src/git_revision.cmake"
  BYPRODUCTS "${GC_GENERATED_DIR}/gc_git_revision.hpp"
  COMMENT "git revision of the build")

# Every dependency is a Debian package (see README.md for why each is there).
find_package(box2d 2.4 REQUIRED)          # libbox2d-dev: shapes, AABBs, broadphase
find_package(Eigen3 3.3 REQUIRED NO_MODULE) # libeigen3-dev: least squares in analysis/
find_package(toml11 3 REQUIRED)           # libtoml11-dev: scene files
find_package(CLI11 2 REQUIRED)            # libcli11-dev: command lines
find_package(Threads REQUIRED)
# OpenMP (GCC's libgomp): the engine's force and integration loops on several threads.
find_package(OpenMP REQUIRED)
find_path(FCCP_INCLUDE_DIR libfccp/csv.h REQUIRED) # libfccp-dev: fast-cpp-csv-parser (header only)

include(GNUInstallDirs)
add_subdirectory(src)
add_subdirectory(scenarios)
add_subdirectory(analysis)

# cmake --install build --prefix P: the executables in P/bin, the shipped scenes, the starter
# examples and the published values (which scaling reads) in P/share/granular_collapse, the docs
# in P/share/doc/granular_collapse.
set(GC_TOOLS collapse dem swe gravity_study shape_study accuracy_cost liggghts_compare scaling swe_vs_dem)
install(TARGETS ${GC_TOOLS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Man pages made from each tool's --help and --version at build time (help2man), so that they say
# what the tool says; installed in P/share/man/man1 (man -M P/share/man collapse).
find_program(HELP2MAN help2man REQUIRED)  # help2man
set(GC_MAN_PAGES)
foreach(tool ${GC_TOOLS})
  set(page "${PROJECT_BINARY_DIR}/man/man1/${tool}.1")
  # The page is named for the tool, not for the project --version names first.
  add_custom_command(OUTPUT "${page}" VERBATIM
    COMMAND "${CMAKE_COMMAND}" -E make_directory "${PROJECT_BINARY_DIR}/man/man1"
    COMMAND "${HELP2MAN}" --no-info --no-discard-stderr --section=1 --source=granular_collapse
            "--version-string=${tool} ${PROJECT_VERSION}"
            "--name=a tool of granular_collapse, the 2D granular column collapse in DEM" --output=${page}
            $<TARGET_FILE:${tool}>
    DEPENDS ${tool}
    COMMENT "man page of ${tool}")
  list(APPEND GC_MAN_PAGES "${page}")
endforeach()
add_custom_target(gc_man_pages ALL DEPENDS ${GC_MAN_PAGES})
install(FILES ${GC_MAN_PAGES} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
install(DIRECTORY scenarios/scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granular_collapse/scenes)
install(FILES scenarios/paraview/frame_picture.py DESTINATION ${CMAKE_INSTALL_DATADIR}/granular_collapse/paraview)
install(DIRECTORY examples/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granular_collapse/examples)
install(DIRECTORY data/reference/ DESTINATION ${CMAKE_INSTALL_DATADIR}/granular_collapse/reference)
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md CHANGELOG.md LICENSE CITATION.cff DESTINATION ${CMAKE_INSTALL_DOCDIR})

option(GC_BUILD_TESTS "Build the GoogleTest suite and the benchmarks" ON)
if(GC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
