// What the binary says of itself: `mpsk --version` names the commit it was built from, so that a
// result (or a GPU machine's log) can name its code.
#include "regression/run_mpsk.hpp"

#include <cstdlib>

namespace {

using namespace mpsk;

TEST(Cli, VersionNamesTheCommitItWasBuiltFrom) {
  const auto dir = test::workDir("cli_version");
  const auto run = test::runMpsk("--version", dir);
  ASSERT_EQ(run.exit_code, 0) << test::logOf(run);
  const std::string text = test::logOf(run);
  const auto at = text.find("(commit ");
  ASSERT_NE(at, std::string::npos) << text;
  const std::string commit = text.substr(at + 8, text.find_first_of(",-", at + 8) - (at + 8));
  EXPECT_FALSE(commit.empty()) << text;
  // The checkout's HEAD (the build may since have gained uncommitted edits: "-dirty" is not
  // compared). A build carried to another machine (MPSK_BINARY set) cannot be checked: the copy
  // of the tree there may hold another history (a GPU machine's did).
  if (std::getenv("MPSK_BINARY"))
    GTEST_SKIP() << "a carried build; the binary says " << text;
  const auto head_file = dir / "head.txt";
  const int git =
      std::system(("git -C \"" + test::sourcePath(".") + "\" rev-parse --short=7 HEAD > \"" +
                   head_file.string() + "\" 2>/dev/null")
                      .c_str());
  std::string head = test::fileText(head_file);
  head = head.substr(0, head.find('\n'));
  if (git != 0 || head.empty())
    GTEST_SKIP() << "no git checkout at " << test::sourcePath(".") << "; the binary says " << text;
  EXPECT_EQ(commit, head) << text;
}

} // namespace
