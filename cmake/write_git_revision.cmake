# Writes the source tree's git revision into OUTPUT as a function sfrdem::app::git_revision(). Run at
# build time, not at configure time, so that a binary never names an older commit than its code
# (a tree with uncommitted changes, or uncommitted sources, says "-modified"). The file is rewritten only
# when the revision changes, so an unchanged tree recompiles nothing.
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR NOT revision)
  set(revision "unknown")
else()
  # Modified: a tracked file differs from the commit, or a source file the build globs for is not
  # committed at all. --no-optional-locks: a build must not take .git/index's lock from a git
  # command running beside it.
  execute_process(COMMAND git --no-optional-locks diff --quiet HEAD -- WORKING_DIRECTORY ${SOURCE_DIR}
                  RESULT_VARIABLE differs ERROR_QUIET)
  execute_process(COMMAND git --no-optional-locks ls-files --others --exclude-standard -- app engine io measure
                          scenarios sfr workflow cmake CMakeLists.txt
                  WORKING_DIRECTORY ${SOURCE_DIR} OUTPUT_VARIABLE untracked OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(differs EQUAL 1 OR untracked)
    string(APPEND revision "-modified")
  elseif(NOT differs EQUAL 0)
    string(APPEND revision "-unchecked")  # git could not compare the tree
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
