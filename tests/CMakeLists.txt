# GoogleTest suite: unit/ (one part each), physics/ (analytic benchmarks), column/ (the experiment),
# analysis/ (fits and CSV reading).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB GC_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/engine/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/column/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/analysis/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/shallow_water/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/elongated/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hard_cases/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/hostile/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/liggghts/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/polygons/*.cpp)
add_executable(gc_tests ${GC_TEST_SOURCES})
target_include_directories(gc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_tests PRIVATE gc_experiments gc_analysis GTest::gtest_main)
target_compile_definitions(gc_tests PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" GC_BINARY_DIR="${PROJECT_BINARY_DIR}")
# The executables the hostile-input and end-to-end tests run.
add_dependencies(gc_tests collapse dem swe gravity_study shape_study scaling swe_vs_dem liggghts_compare accuracy_cost)
# Passive OpenMP waiting: ctest runs two tests at once on two cores, and spinning threads of a
# multi-threaded test would then wait for a core the other test holds.
gtest_discover_tests(gc_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT "OMP_WAIT_POLICY=passive")

# cmake --install into a temporary prefix (tests/install_test.cmake).
add_test(NAME Install.IntoATemporaryPrefix
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)

# Google Benchmark programs (not tests: run by hand, figures quoted in README.md).
find_package(benchmark REQUIRED)
file(GLOB GC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*_bench.cpp)
foreach(src ${GC_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gc_experiments benchmark::benchmark)
endforeach()
