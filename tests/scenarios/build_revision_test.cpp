// The binary names the commit its code came from: the revision is written at build time, so a commit
// made after configuring is not hidden behind the revision cmake saw then.
#include "program_support.hpp"

#include <gtest/gtest.h>

namespace sfrdem::testing {
namespace {

TEST(BuildRevision, VersionNamesTheCommitTheSourceTreeIsAt) {
  const auto head = run_program("/usr/bin/git", {"-C", SFRDEM_SOURCE_DIR, "rev-parse", "--short=12", "HEAD"});
  if (head.exit_code != 0) GTEST_SKIP() << "the source tree is not a git checkout: " << head.output;
  const std::string revision = head.output.substr(0, 12);
  const auto version = run_sfrdem({"--version"});
  ASSERT_EQ(version.exit_code, 0) << version.output;
  EXPECT_NE(version.output.find(" (" + revision), std::string::npos)
      << version.output << "\n(a binary built before the last commit: rebuild it)";
}

}  // namespace
}  // namespace sfrdem::testing
