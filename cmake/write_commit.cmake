# Writes OUT (a header) with the commit SOURCE_DIR is checked out at and
# whether tracked files differ from it; rewritten only when that changes, so
# a build recompiles its one includer only after a commit or an edit.
execute_process(COMMAND git -C "${SOURCE_DIR}" rev-parse HEAD OUTPUT_VARIABLE commit
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR NOT commit)
  set(commit "unknown")
endif()
execute_process(COMMAND git -C "${SOURCE_DIR}" status --porcelain --untracked-files=no OUTPUT_VARIABLE status
                ERROR_QUIET)
if(status)
  set(dirty 1)
else()
  set(dirty 0)
endif()
set(text "#define TENSEGRITY_COMMIT \"${commit}\"\n#define TENSEGRITY_COMMIT_DIRTY ${dirty}\n")
set(old "")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
