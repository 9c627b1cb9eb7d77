#pragma once
// The git revision this program was built from ("unknown" outside a git tree; "-modified" appended
// where tracked files differed from that commit), for --version and every manifest. Written at build
// time by cmake/write_git_revision.cmake.

namespace sfrdem::app {

const char* git_revision();

}  // namespace sfrdem::app
