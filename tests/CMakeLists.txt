# GoogleTest suite: unit/ (one part each), physics/ (analytic benchmarks), column/ (the experiment).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB GC_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/physics/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/column/*.cpp)
add_executable(gc_tests ${GC_TEST_SOURCES})
target_include_directories(gc_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_tests PRIVATE gc_engine GTest::gtest_main)
target_compile_definitions(gc_tests PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(gc_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
