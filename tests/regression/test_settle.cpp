// A settled start ([settle], run/settle.hpp) through the binary: the fluid at rest settles before
// t = 0 and the run starts from it at rest, the fluid given a velocity placed as the deck builds
// it; settled.h5 starts another run of the scene bit for bit; a file of another scene is refused.
#include "regression/run_mpsk.hpp"

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace mpsk;

constexpr const char* deck = "tests/decks/settle_pool_drop_2d.toml";

int fluidCount(const FrameData& f) {
  int n = 0;
  for (int t : f.type)
    n += t == 0;
  return n;
}

TEST(Settle, StartsAtRestWithTheMovingFluidAsBuilt) {
  const auto run = test::runDeck(deck, "settle_start");
  ASSERT_EQ(run.exit_code, 0) << test::fileText(run.log);
  ASSERT_GE(run.frames.size(), 2u);
  const FrameData settled = readFrameHdf5((run.directory / "settled.h5").string());
  const FrameData first = readFrameHdf5(run.frames.front().string());
  EXPECT_EQ(first.time, 0.0);
  EXPECT_NEAR(settled.time, 0.2, 1e-9); // the settling's own clock: settle.time
  // The disc of the deck: radius 10 mm about (50, 100) mm, 1 m/s downwards.
  const double cx = 0.05, cy = 0.1, R = 0.01;
  int moving = 0, outside_disc = 0, pool_in_motion = 0;
  for (std::size_t i = 0; i < first.count(); ++i) {
    const double* u = &first.velocity[2 * i];
    const double* x = &first.position[2 * i];
    if (first.type[i] != 0 || (u[0] == 0.0 && u[1] == 0.0))
      continue;
    if (u[0] == 0.0 && u[1] == -1.0) {
      ++moving;
      outside_disc += std::hypot(x[0] - cx, x[1] - cy) >= R;
    } else
      ++pool_in_motion;
  }
  // Every particle of the settled state is at rest, and the pool holds none of the disc's.
  for (double u : settled.velocity)
    ASSERT_EQ(u, 0.0);
  EXPECT_EQ(pool_in_motion, 0);
  EXPECT_GT(moving, 0);
  EXPECT_EQ(outside_disc, 0);
  EXPECT_EQ(fluidCount(first), fluidCount(settled) + moving);
  // The settled pool lies where the pool was built: below its top (50 mm) plus half a spacing.
  for (std::size_t i = 0; i < settled.count(); ++i)
    if (settled.type[i] == 0)
      ASSERT_LT(settled.position[2 * i + 1], 0.05 + 0.5 * settled.l0);
  std::printf("settled start: %d particles at rest, %d moving as built\n", fluidCount(settled),
              moving);
}

TEST(Settle, TheSettledFileStartsTheSameRunBitForBit) {
  const auto settling = test::runDeck(deck, "settle_once");
  ASSERT_EQ(settling.exit_code, 0) << test::fileText(settling.log);
  const std::string file = (settling.directory / "settled.h5").string();
  const auto reuse = test::runDeck(deck, "settle_reused", "--set 'settle={from=\"" + file + "\"}'");
  ASSERT_EQ(reuse.exit_code, 0) << test::fileText(reuse.log);
  ASSERT_EQ(reuse.frames.size(), settling.frames.size());
  const std::string log = test::fileText(reuse.log);
  EXPECT_NE(log.find("the particles at rest from"), std::string::npos) << log;
  EXPECT_EQ(log.find("mpsk: settled"), std::string::npos) << "settled again:\n" << log;
  for (std::size_t k = 0; k < reuse.frames.size(); ++k) {
    const FrameData a = readFrameHdf5(settling.frames[k].string());
    const FrameData b = readFrameHdf5(reuse.frames[k].string());
    ASSERT_EQ(a.type, b.type) << "frame " << k;
    EXPECT_EQ(a.position, b.position) << "frame " << k;
    EXPECT_EQ(a.velocity, b.velocity) << "frame " << k;
    EXPECT_EQ(a.pressure, b.pressure) << "frame " << k;
  }
}

TEST(Settle, ASettledFileOfAnotherSceneIsRefusedBeforeAnyWork) {
  const auto settling = test::runDeck(deck, "settle_other");
  ASSERT_EQ(settling.exit_code, 0) << test::fileText(settling.log);
  const std::string file = (settling.directory / "settled.h5").string();
  const auto wrong = test::runDeck(
      deck, "settle_wrong_l0", "--set simulation.l0=0.0025 --set 'settle={from=\"" + file + "\"}'");
  EXPECT_EQ(wrong.exit_code, 2) << test::fileText(wrong.log);
  const std::string log = test::fileText(wrong.log);
  EXPECT_NE(log.find("settle.from"), std::string::npos) << log;
  EXPECT_NE(log.find("l0 = 0.0025"), std::string::npos) << log;
  EXPECT_TRUE(wrong.frames.empty()) << "a frame was written";
}

// settle.moving = "settled": the oscillating drop (no gravity, u = (3x, -3y) about its centre)
// settles at rest with everything else and takes back, particle by particle, the velocity the
// deck built for it: the first frame's velocities are the unsettled run's bit for bit, its
// positions have moved off the lattice by less than a spacing, and the settled file is at rest.
TEST(Settle, ReleasesTheSettledMovingFluidWithItsBuiltVelocities) {
  const std::string drop = "inputs/analytic/oscillating_drop_2d.toml";
  const std::string quick = "--set simulation.end_time=0.0005 --set output.interval=0.0005";
  const auto built = test::runDeck(drop, "settle_release_built", quick);
  ASSERT_EQ(built.exit_code, 0) << test::fileText(built.log);
  const auto released =
      test::runDeck(drop, "settle_release",
                    quick + " --set 'settle={time=0.02, damping_time=0.005, moving=\"settled\"}'");
  ASSERT_EQ(released.exit_code, 0) << test::fileText(released.log);
  const FrameData a = readFrameHdf5(built.frames.front().string());
  const FrameData b = readFrameHdf5(released.frames.front().string());
  const FrameData settled = readFrameHdf5((released.directory / "settled.h5").string());
  ASSERT_EQ(a.type, b.type);
  EXPECT_EQ(a.velocity, b.velocity);
  for (double u : settled.velocity)
    ASSERT_EQ(u, 0.0);
  int moved = 0;
  for (std::size_t i = 0; i < a.count(); ++i) {
    const double d = std::hypot(a.position[2 * i] - b.position[2 * i],
                                a.position[2 * i + 1] - b.position[2 * i + 1]);
    ASSERT_LT(d, a.l0) << i;
    moved += d > 1e-6 * a.l0;
  }
  EXPECT_GT(moved, static_cast<int>(a.count()) / 2); // settled, not the lattice
}

} // namespace
