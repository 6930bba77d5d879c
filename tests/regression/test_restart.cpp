// Nothing lost: a run restarted from its checkpoint reproduces the uninterrupted run bit for bit
// (same backend and threads); a run stopped by SIGTERM writes a checkpoint and exits 8, and one
// killed by SIGKILL at a random moment leaves only complete frames and checkpoints, from which it
// continues to the end.
#include "mpsk/io/checkpoint.hpp"
#include "regression/run_mpsk.hpp"

#include <chrono>
#include <csignal>
#include <fstream>
#include <random>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace {

using namespace mpsk;
namespace fs = std::filesystem;

// A small 2D drop into a pool with the models whose state a restart must carry (Kondo source,
// Iribe gradient, collision, surface tension, air drag, crater probe).
const char* deck = "tests/decks/restart_2d.toml";

void expectSameFrame(const fs::path& a, const fs::path& b) {
  const FrameData fa = readFrameHdf5(a.string()), fb = readFrameHdf5(b.string());
  ASSERT_EQ(fa.count(), fb.count());
  EXPECT_EQ(fa.step, fb.step);
  EXPECT_EQ(fa.time, fb.time);
  EXPECT_EQ(fa.position, fb.position) << a << " vs " << b; // bitwise: exact comparison
  EXPECT_EQ(fa.velocity, fb.velocity);
  EXPECT_EQ(fa.pressure, fb.pressure);
  EXPECT_EQ(fa.number_density, fb.number_density);
}

TEST(Restart, RestartedRunMatchesUninterruptedBitwise) {
  const auto whole = test::runDeck(deck, "restart_whole");
  ASSERT_EQ(whole.exit_code, 0) << test::logOf(whole);
  const auto first = test::runDeck(deck, "restart_parts", "--set simulation.end_time=0.03");
  ASSERT_EQ(first.exit_code, 0) << test::logOf(first);
  const auto ck = first.directory / "checkpoint.h5";
  ASSERT_TRUE(fs::exists(ck));
  // The first part asked for 0.03 s; the restart extends it to the whole run's end.
  const auto second = test::runMpsk(
      "run --restart \"" + ck.string() + "\" --set simulation.end_time=0.06", first.directory);
  ASSERT_EQ(second.exit_code, 0) << test::logOf(second);
  ASSERT_EQ(whole.frames.size(), second.frames.size());
  for (std::size_t k = 0; k < whole.frames.size(); ++k)
    expectSameFrame(whole.frames[k], second.frames[k]);
  for (const char* csv : {"timeseries.csv", "probes.csv", "crater.csv"})
    EXPECT_EQ(test::fileText(whole.directory / csv), test::fileText(second.directory / csv)) << csv;
}

// A restart refuses, before any work, what the checkpoint's particles depend on (here l0 and the
// geometry: a dam break at l0 = 5 mm continued at 10 mm blew up at once), and its output is left
// as it was; what may change (the end time, the solver's tolerance) it applies.
TEST(Restart, RefusesOverridesTheParticlesDependOnAndAppliesTheRest) {
  const auto first = test::runDeck(deck, "restart_refuse", "--set simulation.end_time=0.03");
  ASSERT_EQ(first.exit_code, 0) << test::logOf(first);
  const auto ck = first.directory / "checkpoint.h5";
  const std::string before = test::fileText(first.directory / "timeseries.csv");
  for (const char* bad :
       {"simulation.l0=0.01", "geometry.fluid.0.max=[0.3, 0.2]", "fluid.density=900.0"}) {
    const auto refused = test::runMpsk("run --restart \"" + ck.string() +
                                           "\" --set simulation.end_time=0.06 --set " + bad,
                                       first.directory);
    EXPECT_EQ(refused.exit_code, 2) << bad << "\n" << test::logOf(refused);
    const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
    const std::string log = test::logOf(refused);
    EXPECT_NE(log.find(key.rfind("geometry", 0) == 0 ? "geometry" : key), std::string::npos) << log;
    EXPECT_NE(log.find("cannot change on a restart"), std::string::npos) << log;
    EXPECT_EQ(test::fileText(first.directory / "timeseries.csv"), before) << bad;
  }
  const auto applied =
      test::runMpsk("run --restart \"" + ck.string() +
                        "\" --set simulation.end_time=0.04 --set pressure.tolerance=1e-9",
                    first.directory);
  ASSERT_EQ(applied.exit_code, 0) << test::logOf(applied);
  const std::string log = test::logOf(applied);
  EXPECT_NE(log.find("to t = 0.04 s"), std::string::npos) << log;
}

TEST(Restart, SigtermWritesCheckpointAndExits8) {
  const auto dir = test::workDir("restart_sigterm");
  const auto run = test::startMpsk(deck, dir, "--set simulation.end_time=10");
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  kill(run.pid, SIGTERM);
  const int code = test::waitFor(run);
  ASSERT_EQ(code, 8) << test::fileText(dir / "log.txt");
  EXPECT_NE(test::fileText(dir / "log.txt").find("stopped by signal"), std::string::npos);
  const Checkpoint c = readCheckpoint((dir / "checkpoint.h5").string());
  EXPECT_GT(c.scalar("step"), 0);
  const auto more =
      test::runMpsk("run --restart \"" + (dir / "checkpoint.h5").string() +
                        "\" --set simulation.end_time=" + std::to_string(c.scalar("time") + 0.01),
                    dir);
  EXPECT_EQ(more.exit_code, 0) << test::logOf(more);
}

TEST(Restart, SigkillLeavesOnlyCompleteFilesAndTheRunContinues) {
  std::mt19937 rng(std::random_device{}());
  const int delay_ms = std::uniform_int_distribution<int>(300, 2500)(rng);
  const auto dir = test::workDir("restart_sigkill");
  const auto run = test::startMpsk(deck, dir, "--set output.interval=0.002");
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  kill(run.pid, SIGKILL);
  test::waitFor(run);
  std::printf("killed after %d ms\n", delay_ms);
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (e.path().extension() == ".h5" && name.rfind("frame_", 0) == 0) {
      EXPECT_NO_THROW(readFrameHdf5(e.path().string())) << name << " is not a complete frame";
      ++frames;
    }
  }
  EXPECT_GT(frames, 0);
  if (!fs::exists(dir / "checkpoint.h5"))
    GTEST_SKIP() << "killed before the first checkpoint (" << delay_ms << " ms)";
  const Checkpoint c = readCheckpoint((dir / "checkpoint.h5").string());
  const auto more =
      test::runMpsk("run --restart \"" + (dir / "checkpoint.h5").string() + "\"", dir);
  ASSERT_EQ(more.exit_code, 0) << test::logOf(more);
  EXPECT_NE(test::logOf(more).find("done:"), std::string::npos);
}

} // namespace
