# Writes the source tree's git revision into OUTPUT as a function sfrdem::app::git_revision(). Run at
# build time, not at configure time, so that a binary never names an older commit than its code
# (a tree with uncommitted changes to tracked files says "-modified"). The file is rewritten only
# when the revision changes, so an unchanged tree recompiles nothing.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR NOT revision)
  set(revision "unknown")
else()
  execute_process(COMMAND git diff --quiet HEAD -- WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE modified
                  ERROR_QUIET)
  if(modified)
    string(APPEND revision "-modified")
  endif()
endif()
set(text "// Written by cmake/write_git_revision.cmake at build time.\n#include \"app/git_revision.hpp\"\n\nconst char* sfrdem::app::git_revision() { return \"${revision}\"; }\n")
set(previous "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} previous)
endif()
if(NOT previous STREQUAL text)
  file(WRITE ${OUTPUT} "${text}")
endif()
