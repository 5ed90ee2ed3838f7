# cmake --install into a temporary prefix: the executables, scenes, examples, published values and
# docs land there, and an installed executable answers --version with the git revision.
# Run by ctest with -DBUILD=<build dir> -DPREFIX=<empty folder>.
file(REMOVE_RECURSE "${PREFIX}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${PREFIX}" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
foreach(f bin/collapse bin/gravity_study bin/scaling bin/dem bin/swe bin/shape_study bin/liggghts_compare
          share/granular_collapse/scenes/default_column.toml share/granular_collapse/examples/first_column.toml
          share/granular_collapse/reference/published_scaling.csv
          share/granular_collapse/paraview/frame_picture.py share/man/man1/collapse.1 share/man/man1/scaling.1 share/doc/granular_collapse/validation.md
          share/doc/granular_collapse/README.md share/doc/granular_collapse/LICENSE)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
execute_process(COMMAND "${PREFIX}/bin/collapse" --version OUTPUT_VARIABLE version RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT version MATCHES "^granular_collapse [0-9]+\\.[0-9]+\\.[0-9]+ \\(git [^)]+\\)")
  message(FATAL_ERROR "collapse --version printed '${version}' (exit ${rc})")
endif()
file(REMOVE_RECURSE "${PREFIX}")
message(STATUS "installed and ran: ${version}")
