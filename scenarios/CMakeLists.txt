# Thin executables over the experiment libraries: parse a scene, build, run, write. `collapse`
# needs the column experiment only, so built alone it compiles no study or cross-check code.
function(gc_scenario name library)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${library} CLI11::CLI11)
endfunction()

gc_scenario(collapse gc_column)
gc_scenario(dem gc_experiments)
gc_scenario(gravity_study gc_experiments)
gc_scenario(swe gc_experiments)
gc_scenario(shape_study gc_experiments)
gc_scenario(accuracy_cost gc_experiments)
gc_scenario(liggghts_compare gc_experiments)
