# Writes OUTPUT with the commit the build is made from (`+dirty` when tracked files differ from it), rewriting the file
# only when that changes, so that an unchanged tree rebuilds nothing. Run at every build by bench/CMakeLists.txt.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse HEAD OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE failed ERROR_QUIET)
if(failed)
  set(commit "")
else()
  execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain --untracked-files=no OUTPUT_VARIABLE status
                  ERROR_QUIET)
  if(NOT status STREQUAL "")
    set(commit "${commit}+dirty")
  endif()
endif()
set(text "// Generated at build time by cmake/build_commit.cmake.\n#define LOCOBENCH_GIT_COMMIT \"${commit}\"\n")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUTPUT}" "${text}")
endif()
