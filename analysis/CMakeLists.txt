# analysis/ reads only CSV files (fast-cpp-csv-parser) and fits with Eigen; it does not link the
# engine, only the physics-free output helpers (CSV writer, gnuplot runner).
find_path(BOOST_MATH_INCLUDE_DIR boost/math/distributions/students_t.hpp REQUIRED)  # libboost-dev
add_library(gc_analysis power_law_fit.cpp regime_fit.cpp summary_table.cpp time_series.cpp reference.cpp column_means.cpp flank_angle.cpp
                        scaling_plots.cpp study_axes.cpp laws_of_mu.cpp shared_packings.cpp group_fit.cpp)
target_include_directories(gc_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gc_analysis SYSTEM PUBLIC ${FCCP_INCLUDE_DIR} ${BOOST_MATH_INCLUDE_DIR})
target_link_libraries(gc_analysis PUBLIC gc_output Eigen3::Eigen Threads::Threads)

add_executable(scaling scaling.cpp)
target_link_libraries(scaling PRIVATE gc_analysis CLI11::CLI11)
# The published values: the source tree's, or where cmake --install put them.
target_compile_definitions(scaling PRIVATE GC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           GC_INSTALLED_REFERENCE_DIR="${CMAKE_INSTALL_FULL_DATADIR}/granular_collapse/reference")

add_executable(swe_vs_dem swe_vs_dem.cpp)
target_link_libraries(swe_vs_dem PRIVATE gc_analysis CLI11::CLI11)
