# Thin executables over the engine library: parse a scene, build, run, write.
function(gc_scenario name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gc_experiments CLI11::CLI11)
endfunction()

gc_scenario(dem)
gc_scenario(collapse)
gc_scenario(gravity_study)
gc_scenario(swe)
gc_scenario(shape_study)
gc_scenario(accuracy_cost)
gc_scenario(liggghts_compare)
