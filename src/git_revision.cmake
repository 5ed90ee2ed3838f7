# Writes OUT, a header defining GC_GIT_REVISION as `git describe` of SOURCE_DIR says now, and only
# when that changed, so that a build names the revision it is made from (not the one its folder was
# configured at) and recompiles version.cpp alone when the revision moves. Run at every build by the
# gc_git_revision target; outside a git checkout (a source archive) the revision is "unknown".
set(revision "unknown")
if(GIT_EXECUTABLE AND EXISTS "${SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --tags
                  WORKING_DIRECTORY "${SOURCE_DIR}" OUTPUT_VARIABLE revision
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE result)
  if(NOT result EQUAL 0 OR revision STREQUAL "")
    set(revision "unknown")
  endif()
endif()
string(REGEX REPLACE "[^A-Za-z0-9._+-]" "_" revision "${revision}")  # nothing that could end the string
set(text "#define GC_GIT_REVISION \"${revision}\"\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
