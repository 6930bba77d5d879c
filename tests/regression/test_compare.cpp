// `mpsk compare A.h5 B.h5`: the largest particle-by-particle differences of two frames of one
// scene (how CUDA is held against OpenMP and N ranks against one on a machine without Python's
// h5py), checked against the same differences computed here from the frames.
#include "regression/run_mpsk.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace mpsk;
namespace fs = std::filesystem;

struct Compared {
  int exit_code = -1;
  std::string text;
};

Compared compare(const fs::path& a, const fs::path& b, const fs::path& dir) {
  const fs::path log = dir / "compare.txt";
  const std::string cmd = "\"" + test::setting("MPSK_BINARY", MPSK_BINARY) + "\" compare \"" +
                          a.string() + "\" \"" + b.string() + "\" > \"" + log.string() + "\" 2>&1";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, test::fileText(log)};
}

// The number printed after `label` ("max |dp| = "), or NaN.
double after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  return at == std::string::npos ? std::nan("") : std::stod(text.substr(at + label.size()));
}

TEST(Compare, PrintsTheLargestDifferencesOfTwoFrames) {
  const test::RunResult run =
      test::runDeck("inputs/hydrostatic_2d.toml", "compare",
                    "--set simulation.end_time=0.1 --set output.interval=0.05");
  ASSERT_EQ(run.exit_code, 0) << test::fileText(run.log);
  ASSERT_GE(run.frames.size(), 3u);
  const fs::path first = run.frames.front(), last = run.frames.back();

  const Compared same = compare(last, last, run.directory);
  EXPECT_EQ(same.exit_code, 0) << same.text;
  EXPECT_EQ(after(same.text, "max |dx| = "), 0.0) << same.text;
  EXPECT_EQ(after(same.text, "max |dp| = "), 0.0) << same.text;

  const FrameData a = readFrameHdf5(first.string()), b = readFrameHdf5(last.string());
  double dx = 0.0, dp = 0.0, pmax = 0.0;
  for (std::size_t i = 0; i < a.position.size(); ++i)
    dx = std::max(dx, std::abs(a.position[i] - b.position[i]));
  for (std::size_t i = 0; i < a.count(); ++i) {
    dp = std::max(dp, std::abs(a.pressure[i] - b.pressure[i]));
    pmax = std::max(pmax, std::abs(a.pressure[i]));
  }
  ASSERT_GT(dp, 0.0); // the column settles: its pressure changes between the frames
  const Compared moved = compare(first, last, run.directory);
  EXPECT_EQ(moved.exit_code, 0) << moved.text;
  // Printed to 3 significant digits.
  EXPECT_NEAR(after(moved.text, "max |dx| = "), dx / a.l0, 5e-3 * dx / a.l0) << moved.text;
  EXPECT_NEAR(after(moved.text, "max |dp| = "), dp, 5e-3 * dp) << moved.text;
  EXPECT_NEAR(after(moved.text, "(of "), 0.0, 1e-12) << moved.text; // the first frame is at rest
  std::printf("%s", moved.text.c_str());

  // Frames of another scene: refused, naming both.
  const test::RunResult other =
      test::runDeck("inputs/dam_break_2d.toml", "compare_other", "--set simulation.end_time=0.002");
  ASSERT_EQ(other.exit_code, 0) << test::fileText(other.log);
  const Compared refused = compare(last, other.frames.front(), run.directory);
  EXPECT_EQ(refused.exit_code, 1) << refused.text;
  EXPECT_NE(refused.text.find("hold different particles"), std::string::npos) << refused.text;
}

} // namespace
