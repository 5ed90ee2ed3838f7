# Five libraries, one per layer; the arrows point one way:
#   gc_experiments -> gc_column -> gc_scene -> gc_engine,  gc_column -> gc_output,  analysis/ -> gc_output only.

# The DEM engine: grains, shapes, broadphase, contact laws, walls, integrator, time step, freezing,
# guard, world. It knows nothing of columns, studies, scene files or output files.
# Every family of shapes is a unit in engine/families/ (registry.hpp), built from that folder: a new
# family's files need no line here.
file(GLOB GC_FAMILY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/families/*.cpp)
add_library(gc_engine ${GC_FAMILY_SOURCES}
  engine/material.cpp engine/shapes.cpp engine/grain_store.cpp engine/pair_list.cpp engine/broadphase.cpp
  engine/walls.cpp engine/integrator.cpp engine/time_step.cpp engine/world.cpp engine/world_measures.cpp engine/guard.cpp
  engine/freezing.cpp engine/motion_bound.cpp engine/world_state.cpp engine/grain_kind.cpp engine/contact/contact_model.cpp engine/contact/normal_hertz.cpp engine/contact/capsule_contact.cpp
)
target_include_directories(gc_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gc_engine PUBLIC box2d::box2d OpenMP::OpenMP_CXX)

# Output with no physics in it (CSV written atomically and read back, number format, progress lines,
# gnuplot pictures, the output schema): shared by the experiments and analysis/, which must not
# link the engine.
add_library(gc_output output/csv_writer.cpp output/progress.cpp output/figures.cpp output/grain_frame.cpp
  output/paraview_writer.cpp output/child_process.cpp output/new_file.cpp output/output_folder.cpp output/version.cpp
  output/whole_file.cpp)
target_include_directories(gc_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gc_output SYSTEM PUBLIC ${FCCP_INCLUDE_DIR})

# Scene files (TOML, validated key by key) into engine settings and worlds.
add_library(gc_scene scene/table_reader.cpp scene/engine_scene.cpp)
target_link_libraries(gc_scene PUBLIC gc_engine toml11::toml11)

# What a user runs, built on the engine and tested as a library. Two layers, so that building
# `collapse` alone (the README's main command) compiles only what a column collapse needs:
# gc_column, the column experiment (preparation, release, measurement, observers, its output
# folder), and gc_experiments over it: studies, the accuracy probes, the shallow-water model of
# chapter 5 and the LIGGGHTS cross-check.
add_library(gc_column
  experiments/run_directory.cpp experiments/command_errors.cpp experiments/step_loop.cpp
  experiments/column/column_scene.cpp experiments/column/packing.cpp experiments/column/preparation.cpp experiments/column/random_pour.cpp experiments/column/packing_structure.cpp
  experiments/column/column_world.cpp experiments/column/deposit.cpp experiments/column/surface_profile.cpp
  experiments/column/rest_test.cpp experiments/column/collapse_meter.cpp experiments/column/collapse_run.cpp
  experiments/column/collapse_summary.cpp experiments/column/observers/timeseries_csv.cpp
  experiments/column/observers/snapshot_files.cpp experiments/column/observers/paraview_frames.cpp
  experiments/column/observers/grain_outlines.cpp experiments/column/observers/shape_boundary.cpp
  experiments/column/observers/movie_frames.cpp
  experiments/column/observers/progress_report.cpp experiments/column/observers/guard_check.cpp
  experiments/column/observers/summary_files.cpp experiments/column/scene_fingerprint.cpp experiments/column/collapse_checkpoint.cpp experiments/column/stop_request.cpp experiments/column/memory_estimate.cpp
)
target_link_libraries(gc_column PUBLIC gc_scene gc_output Threads::Threads)

add_library(gc_experiments
  experiments/study/study.cpp experiments/study/study_grid.cpp
  experiments/study/study_tasks.cpp experiments/study/file_lock.cpp
  experiments/accuracy/restitution_probe.cpp experiments/accuracy/energy_drift_probe.cpp experiments/accuracy/accuracy_study.cpp
  experiments/shallow_water/shallow_water.cpp experiments/shallow_water/dam_break_solutions.cpp
  experiments/shallow_water/swe_scene.cpp experiments/shallow_water/swe_run.cpp
  experiments/liggghts/liggghts_deck.cpp experiments/liggghts/liggghts_dump.cpp experiments/liggghts/liggghts_replay.cpp
  experiments/liggghts/liggghts_process.cpp experiments/liggghts/code_comparison.cpp experiments/liggghts/liggghts_probes.cpp
)
target_link_libraries(gc_experiments PUBLIC gc_column)
target_compile_definitions(gc_output PRIVATE GC_VERSION="${PROJECT_VERSION}")
target_include_directories(gc_output PRIVATE "${GC_GENERATED_DIR}")  # gc_git_revision.hpp
add_dependencies(gc_output gc_git_revision)
