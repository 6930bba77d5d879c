// Particles leaving the domain: with leave_domain = "remove" they are dropped and counted (the
// per-step counts add up to the summary's, the last frame holds the rest) and the run finishes;
// with "stop" the run ends with exit code 5 and a message naming the particle.
#include "regression/run_mpsk.hpp"

namespace {

using namespace mpsk;

const char* deck = "tests/decks/escape_2d.toml";

TEST(Escape, RemovedParticlesAreCountedAndTheRunFinishes) {
  const auto run = test::runDeck(deck, "escape_remove");
  ASSERT_EQ(run.exit_code, 0) << test::logOf(run);
  const std::string log = test::logOf(run);
  long removed = -1;
  const auto pos = log.find("mpsk: ");
  ASSERT_NE(pos, std::string::npos);
  const auto at = log.find(" fluid particles left the domain and were removed");
  ASSERT_NE(at, std::string::npos) << log;
  removed = std::stol(log.substr(log.rfind(' ', at - 1) + 1));
  const test::Csv steps = test::readCsv(run.directory / "timeseries.csv");
  ASSERT_EQ(steps.columns.back(), "removed_particles");
  long sum = 0;
  for (double r : steps.column("removed_particles"))
    sum += long(r);
  EXPECT_EQ(sum, removed);
  const FrameData first = readFrameHdf5(run.frames.front().string());
  const FrameData last = readFrameHdf5(run.frames.back().string());
  EXPECT_EQ(long(first.count()) - long(last.count()), removed);
  EXPECT_GT(removed, 0);                   // the block falls 49 mm past a 20 mm margin
  EXPECT_LT(removed, long(first.count())); // its top layers are still inside at 0.1 s
  for (std::size_t i = 0; i < last.count(); ++i)
    EXPECT_GE(last.position[2 * i + 1], -0.02); // nothing left outside
}

TEST(Escape, StopPolicyEndsTheRunWithExitCode5) {
  const auto run = test::runDeck(deck, "escape_stop", "--set 'simulation.leave_domain=\"stop\"'");
  EXPECT_EQ(run.exit_code, 5) << test::logOf(run);
  EXPECT_NE(test::logOf(run).find("left the domain"), std::string::npos);
  EXPECT_FALSE(run.frames.empty()); // the frames before the failure are kept
}

} // namespace
