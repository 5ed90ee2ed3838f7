# Output helpers with no physics in them (CSV written atomically, progress lines, gnuplot
# pictures): shared by the engine and analysis/, which must not link the engine.
add_library(gc_output output/csv_writer.cpp output/progress.cpp output/figures.cpp)
target_include_directories(gc_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gc_output SYSTEM PUBLIC ${FCCP_INCLUDE_DIR})

# The engine library: grains, walls, broadphase, contact law, integrator, scenes, columns.
# It knows nothing of scenarios/ or analysis/.
add_library(gc_engine
  material.cpp shapes.cpp grain_store.cpp pair_list.cpp broadphase.cpp walls.cpp
  integrator.cpp time_step.cpp world.cpp guard.cpp freezing.cpp
  contact/contact_model.cpp contact/capsule_contact.cpp
  scene/table_reader.cpp scene/engine_scene.cpp
  output/run_directory.cpp output/command_errors.cpp
  column/column_scene.cpp column/packing.cpp column/preparation.cpp column/column_world.cpp
  column/deposit.cpp column/collapse_run.cpp column/study.cpp
  accuracy/restitution_probe.cpp accuracy/energy_drift_probe.cpp
  shallow_water/shallow_water.cpp shallow_water/dam_break_solutions.cpp shallow_water/swe_scene.cpp
)
target_include_directories(gc_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(gc_engine SYSTEM PUBLIC ${FCCP_INCLUDE_DIR})
target_link_libraries(gc_engine PUBLIC gc_output box2d::box2d toml11::toml11 Threads::Threads)
target_compile_definitions(gc_engine PRIVATE GC_VERSION="${PROJECT_VERSION}")
