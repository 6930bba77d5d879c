// Nothing lost: a run restarted from its checkpoint reproduces the uninterrupted run bit for bit
// (same backend and threads); a run stopped by SIGTERM writes a checkpoint and exits 8, and one
// killed by SIGKILL once its first checkpoint is on disk leaves only complete frames and
// checkpoints, from which it continues to the uninterrupted run's end, bit for bit.
#include "mpsk/io/checkpoint.hpp"
#include "regression/run_mpsk.hpp"

#include <Kokkos_Macros.hpp> // KOKKOS_ENABLE_CUDA: the backend the tested mpsk was built for

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace {

using namespace mpsk;
namespace fs = std::filesystem;

// A small 2D drop into a pool with the models whose state a restart must carry (Kondo source,
// Iribe gradient, collision, surface tension, air drag, crater probe).
const char* deck = "tests/decks/restart_2d.toml";
// Its time series: the step's, the frame probes' and the sensors' at their own intervals.
const char* restart_csvs[] = {"timeseries.csv",   "probes.csv", "crater.csv",
                              "floor_sensor.csv", "gauge.csv",  "floor_force.csv"};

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
  for (const char* csv : restart_csvs)
    EXPECT_EQ(test::fileText(whole.directory / csv), test::fileText(second.directory / csv)) << csv;
}

// With the multigrid preconditioner, which keeps its hierarchy from step to step and follows its
// particles through locality sorts (every 70 steps here, off the checkpoints' 100): a checkpoint
// makes the next step set it up afresh, as the restarted run does, so the two still agree bit for
// bit.
TEST(Restart, RestartedRunWithMultigridMatchesUninterruptedBitwise) {
  const std::string amg =
      "--set pressure.preconditioner=\"amg\" --set simulation.reorder_interval=70";
  const auto whole = test::runDeck(deck, "restart_amg_whole", amg);
  ASSERT_EQ(whole.exit_code, 0) << test::logOf(whole);
  EXPECT_NE(test::logOf(whole).find("followed the particles through 8 locality sorts"),
            std::string::npos)
      << test::logOf(whole);
  const auto first =
      test::runDeck(deck, "restart_amg_parts", amg + " --set simulation.end_time=0.03");
  ASSERT_EQ(first.exit_code, 0) << test::logOf(first);
  const auto ck = first.directory / "checkpoint.h5";
  ASSERT_TRUE(fs::exists(ck));
  const auto second =
      test::runMpsk("run --restart \"" + ck.string() + "\" --set simulation.end_time=0.06 " + amg,
                    first.directory);
  ASSERT_EQ(second.exit_code, 0) << test::logOf(second);
  ASSERT_EQ(whole.frames.size(), second.frames.size());
  for (std::size_t k = 0; k < whole.frames.size(); ++k)
    expectSameFrame(whole.frames[k], second.frames[k]);
  EXPECT_EQ(test::fileText(whole.directory / "timeseries.csv"),
            test::fileText(second.directory / "timeseries.csv"));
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

// Killed once its first checkpoint is on disk (a checkpoint is renamed into place, so it is
// complete when it appears; the run is then mid-step or mid-frame): every frame left is complete,
// and the run restarted from the checkpoint ends with the uninterrupted run's last frame and CSV
// series, bit for bit. Deterministic: the kill waits for the checkpoint, not for a random delay.
TEST(Restart, SigkillLeavesOnlyCompleteFilesAndTheRunContinues) {
  const std::string every = "--set output.interval=0.002";
  const auto whole = test::runDeck(deck, "restart_sigkill_whole", every);
  ASSERT_EQ(whole.exit_code, 0) << test::logOf(whole);
  const auto dir = test::workDir("restart_sigkill");
  const auto run = test::startMpsk(deck, dir, every);
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(dir / "checkpoint.h5") &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(300))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  kill(run.pid, SIGKILL);
  test::waitFor(run);
  ASSERT_TRUE(fs::exists(dir / "checkpoint.h5")) << "no checkpoint within 300 s";
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const auto name = e.path().filename().string();
    if (e.path().extension() == ".h5" && name.rfind("frame_", 0) == 0) {
      EXPECT_NO_THROW(readFrameHdf5(e.path().string())) << name << " is not a complete frame";
      ++frames;
    }
  }
  EXPECT_GT(frames, 0);
  const Checkpoint c = readCheckpoint((dir / "checkpoint.h5").string());
  std::printf("killed at step %g or later (checkpoint at t = %g s), %d frames on disk\n",
              c.scalar("step"), c.scalar("time"), frames);
  const auto more =
      test::runMpsk("run --restart \"" + (dir / "checkpoint.h5").string() + "\"", dir);
  ASSERT_EQ(more.exit_code, 0) << test::logOf(more);
  ASSERT_FALSE(whole.frames.empty());
  expectSameFrame(whole.frames.back(), dir / whole.frames.back().filename());
  for (const char* csv : restart_csvs)
    EXPECT_EQ(test::fileText(whole.directory / csv), test::fileText(dir / csv)) << csv;
}

} // namespace
