// Deck validation: every error names the key, the value and what was expected.
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/pressure/solvers/solver_registry.hpp"
#include "mpsk/scene/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <string>

namespace {

using namespace mpsk;

const std::string base = R"(
[simulation]
dim = 2
l0 = 0.01
dt = 1e-3
end_time = 0.1
[[geometry.fluid]]
shape = "box"
min = [0.0, 0.0]
max = [0.1, 0.1]
)";

std::string deckError(const std::string& text, const std::vector<std::string>& set = {}) {
  try {
    const Deck d = parseDeck(text, "deck.toml", set);
    buildParticles(d);
  } catch (const DeckError& e) {
    return e.what();
  }
  return "";
}

TEST(Deck, MinimalDeckParsesWithDefaults) {
  const Deck d = parseDeck(base, "deck.toml");
  EXPECT_EQ(d.dim, 2);
  EXPECT_DOUBLE_EQ(d.l0, 0.01);
  EXPECT_DOUBLE_EQ(d.re_laplacian, 4.0);
  EXPECT_FALSE(d.gravity.has_value());
  EXPECT_FALSE(d.viscosity_enabled);
  EXPECT_FALSE(d.collision.has_value());
  EXPECT_EQ(buildParticles(d).count(), 100u);
}

// Checkpoints come at frames: every frame, or every few where frames are under 100 steps apart
// (each sets the multigrid up afresh); an explicit interval is kept as written.
TEST(Deck, CheckpointsDefaultToFramesAtLeast100StepsApart) {
  auto interval = [](const std::vector<std::string>& set) {
    return parseDeck(base, "deck.toml", set).checkpoint_interval;
  };
  // base: dt = 1 ms, frames every end_time / 20 = 5 ms (5 steps): 20 frames span 100 steps.
  EXPECT_NEAR(interval({}), 0.1, 1e-12);
  EXPECT_NEAR(interval({"output.interval=0.1"}), 0.1, 1e-12); // 100 steps: every frame
  EXPECT_NEAR(interval({"output.interval=0.15"}), 0.15, 1e-12);
  // R/l0 = 8's study: 1 ms frames of 32 steps of 31.25 us, so every 4th frame (128 steps).
  EXPECT_NEAR(interval({"simulation.dt=3.125e-5", "output.interval=0.001"}), 0.004, 1e-12);
  EXPECT_NEAR(interval({"output.checkpoint_interval=0.005"}), 0.005, 1e-12);
  EXPECT_EQ(interval({"output.checkpoint_interval=0"}), 0.0);
}

TEST(Deck, ErrorsNameKeyValueAndExpectation) {
  struct Case {
    std::string text;
    std::vector<std::string> set;
    std::string expect;
  } cases[] = {
      {base,
       {"simulation.l0=-0.01"},
       "simulation.l0 = -0.01: expected the initial particle spacing"},
      {base, {"simulation.l0=\"small\""}, "simulation.l0 = \"small\": expected a number"},
      {base, {"simulation.dim=4"}, "simulation.dim = 4: expected 2 or 3"},
      {base, {"simulation.dt=0"}, "simulation.dt = 0: expected the time step"},
      {base, {"simulation.tolerance=1e-6"}, "unknown key simulation.tolerance"},
      {base, {"fluid.density=0"}, "fluid.density = 0: expected the density"},
      {base,
       {"pressure.source=\"magic\""},
       "pressure.source = \"magic\": expected one of \"standard\""},
      {base,
       {"pressure.on_failure=\"ignore\""},
       "pressure.on_failure = \"ignore\": expected one of \"stop\" \"warn\""},
      {base,
       {"effects.gravity=[0.0, -9.81, 0.0]"},
       "effects.gravity = \\[0, -9.81, 0\\]: expected an array of 2 numbers"},
      {base, {"effects.viscosity=true"}, "effects.viscosity = true needs fluid.viscosity > 0"},
      {base, {"effects.collision=3"}, "effects.collision = 3: expected true, false or a table"},
      {base,
       {"output.fields=[\"vorticity\"]"},
       "output.fields = \\[\"vorticity\"\\]: expected an array of extra fields"},
      {base,
       {"geometry.fluid.0.shape=\"sphere\""},
       "geometry.fluid\\[0\\].shape = \"sphere\": expected \"disc\" or \"box\" in 2D"},
      {base,
       {"geometry.fluid.0.max=[0.1, 0.0]"},
       "geometry.fluid\\[0\\].max = \\[0.1, 0\\]: expected each component at least l0 above min's"},
      {base,
       {"geometry.fluid.0.max=[0.105, 0.1]"},
       "deck.toml: geometry.fluid\\[0\\]: extent 0.105 m is not a whole number of particle "
       "spacings l0 = 0.01 m"},
      {base,
       {"operators.radius_laplacian=9"},
       "operators.radius_laplacian = 9: expected a radius in units of l0 in \\[1.5, 5\\]"},
      {base, {"simulation.domain_min=[0.0, 0.0]"}, "missing key simulation.domain_max"},
      {base,
       {"simulation.domain_min=[0.02, 0.0]", "simulation.domain_max=[1.0, 1.0]"},
       "has particles outside simulation.domain_min/domain_max"},
      {base, {"simulation.l0=1e-6"}, "the scene would hold about"},
      {base + "[[geometry.fluid]]\nshape = \"box\"\nmin = [0.05, 0.05]\nmax = [0.15, 0.15]\n",
       {},
       "geometry.fluid\\[1\\] overlaps geometry.fluid\\[0\\]"},
      {base + "[[geometry.tank]]\nmin = [0.0, 0.0]\nmax = [0.1, 0.2]\nwall_layers = "
              "1\ndummy_layers = 1\n",
       {},
       "geometry.tank\\[0\\].dummy_layers = 1: expected wall_layers \\+ dummy_layers >= 3"},
      {"[simulation\ndim = 2", {}, "deck.toml:1:.*TOML syntax error"},
      {"[fluid]\ndensity = 1.0\n", {}, "missing section \\[simulation\\]"},
      {"[simulation]\ndim = 2\nl0 = 0.01\ndt = 1e-3\nend_time = 1.0\n",
       {},
       "missing section \\[geometry\\]"},
      {std::string("a = 1\0\0", 7), {}, "not a text file"},
      {base, {"nonsense"}, "--set nonsense: expected key=value"},
  };
  for (const auto& c : cases) {
    const std::string msg = deckError(c.text, c.set);
    EXPECT_TRUE(std::regex_search(msg, std::regex(c.expect)))
        << "expected /" << c.expect << "/ got: " << (msg.empty() ? "(no error)" : msg);
  }
}

// The HYPRE solver exists only in MPI builds; its options only with it.
// Kondo's coefficients are taken exactly where the density error decays. With the explicit
// step leaving the density as it was (n* = n^k), the source (spec section 3) makes the implied
// n^{k+1} = n* - n0 dt^2 S give e' = (2 - 2b) e + (2b - g - 1) e_prev for e = n - n0: a linear
// recurrence that decays iff both roots of l^2 - (2 - 2b) l - (2b - g - 1) lie inside the unit
// circle. The parser must accept a (beta, gamma) pair within its ranges iff the larger root's
// modulus is below 1 (pairs within 1e-3 of the boundary are skipped: either answer is right).
TEST(Deck, KondoCoefficientsAreTakenExactlyWhereTheDensityErrorDecays) {
  int accepted = 0, refused = 0;
  for (double b = 0.05; b < 2.0; b += 0.1)
    for (double g = 0.05; g < 4.0; g += 0.1) {
      const double a = 2.0 - 2.0 * b, c = 2.0 * b - g - 1.0, disc = a * a + 4.0 * c;
      const double radius = disc >= 0.0 ? std::max(std::abs(0.5 * (a + std::sqrt(disc))),
                                                   std::abs(0.5 * (a - std::sqrt(disc))))
                                        : std::sqrt(-c); // complex pair: |l|^2 = -c
      if (std::abs(radius - 1.0) < 1e-3)
        continue;
      bool parsed = true;
      try {
        parseDeck(base, "deck.toml",
                  {"pressure.source=\"kondo2011\"", "pressure.kondo_beta=" + std::to_string(b),
                   "pressure.kondo_gamma=" + std::to_string(g)});
      } catch (const DeckError&) {
        parsed = false;
      }
      EXPECT_EQ(parsed, radius < 1.0) << "beta " << b << ", gamma " << g << ": root " << radius;
      (parsed ? accepted : refused)++;
    }
  EXPECT_GT(accepted, 50);
  EXPECT_GT(refused, 50);
}

TEST(Deck, PressureSolverChoice) {
  const auto expectError = [](const std::vector<std::string>& set, const std::string& expect) {
    const std::string msg = deckError(base, set);
    EXPECT_TRUE(std::regex_search(msg, std::regex(expect)))
        << "expected /" << expect << "/ got: " << (msg.empty() ? "(no error)" : msg);
  };
  EXPECT_EQ(parseDeck(base, "deck.toml").solver, "cg");
  expectError({"pressure.solver=\"gmres\""},
              "pressure.solver = \"gmres\": expected one of \"cg\" \"hypre-amg\"");
  expectError({"pressure.amg_strong_threshold=0.5"},
              "pressure.amg_strong_threshold = 0.5: expected solver = \"hypre-amg\"");
  // The multigrid's finest level in single precision by default on a GPU, in double on a CPU.
  EXPECT_EQ(multigridSingleValues(parseDeck(base, "deck.toml")), single_values_by_default);
  EXPECT_FALSE(multigridSingleValues(
      parseDeck(base, "deck.toml", {"pressure.multigrid_values=\"double\""})));
  EXPECT_TRUE(multigridSingleValues(
      parseDeck(base, "deck.toml", {"pressure.multigrid_values=\"single\""})));
  expectError({"pressure.multigrid_values=\"half\""},
              "pressure.multigrid_values = \"half\": expected one of \"single\" \"double\"");
#ifdef MPSK_ENABLE_MPI
  const Deck d = parseDeck(base, "deck.toml", {"pressure.solver=\"hypre-amg\""});
  EXPECT_EQ(d.solver, "hypre-amg");
  EXPECT_DOUBLE_EQ(d.amg_strong_threshold, 0.25); // 2D default; 3D takes 0.5
  expectError({"pressure.solver=\"hypre-amg\"", "pressure.preconditioner=\"sgs\""},
              "pressure.preconditioner = \"sgs\": expected solver = \"cg\"");
#else
  expectError({"pressure.solver=\"hypre-amg\""},
              "pressure.solver = \"hypre-amg\": expected \"cg\" \\(this mpsk was built without "
              "MPSK_ENABLE_MPI");
#endif
}

TEST(Deck, ErrorsCarryLineAndColumn) {
  const std::string text = base + "[fluid]\ndensity = -5.0\n";
  EXPECT_NE(deckError(text).find("deck.toml:12:11: fluid.density = -5.0"), std::string::npos)
      << deckError(text);
}

TEST(Deck, OverridesApplyBeforeValidation) {
  const Deck d = parseDeck(base, "deck.toml",
                           {"simulation.l0=0.005", "effects.gravity=[0, -1.62]",
                            "output.directory=moon", "geometry.fluid.0.velocity=[1.0, 0.0]"});
  EXPECT_DOUBLE_EQ(d.l0, 0.005);
  ASSERT_TRUE(d.gravity.has_value());
  EXPECT_DOUBLE_EQ((*d.gravity)[1], -1.62);
  EXPECT_EQ(d.output_directory, "moon");
  EXPECT_DOUBLE_EQ(d.fluids[0].velocity[0], 1.0);
}

TEST(Deck, ShapesBuildExpectedCounts) {
  const Deck d = parseDeck(base + "[[geometry.tank]]\nmin = [0.0, 0.0]\nmax = [0.1, 0.2]\n"
                                  "wall_layers = 2\ndummy_layers = 2\n",
                           "deck.toml");
  const SceneCounts c = countParticles(buildParticles(d));
  EXPECT_EQ(c.fluid, 100);
  // Open tank 10 x 20 inside, 4 layers: (10 + 8) x (20 + 4) - 10 x 20 particles, half walls.
  EXPECT_EQ(c.wall + c.dummy, 18 * 24 - 200);
  EXPECT_EQ(c.wall, 14 * 22 - 200);
  const Deck disc = parseDeck(
      base, "deck.toml", {"geometry.fluid.0={shape=\"disc\", centre=[0.0, 0.0], radius=0.05}"});
  // Lattice points strictly inside r = 5 l0: the Gauss circle count N(r < 5) = 69.
  EXPECT_EQ(buildParticles(disc).count(), 69u);
}

// fill = "volume": the whole shells about the centre whose count is nearest to the volume. The
// counts with |idx| <= r are the Gauss circle and sphere numbers (OEIS A000328: 81 at r = 5;
// A000605: 33, 123, 515 at r = 2, 3, 5); each is nearer to pi r^2 or 4/3 pi r^3 than the count
// one shell in or out (r = 3 in 3D: 123 against 113.1, where 93 points lie strictly inside).
TEST(Deck, VolumeFillGivesTheSpheresMassWithinHalfAShell) {
  const std::string ball = "[simulation]\ndim = 3\nl0 = 0.001\ndt = 1e-4\nend_time = 0.1\n"
                           "[[geometry.fluid]]\nshape = \"sphere\"\ncentre = [0.0, 0.0, 0.0]\n"
                           "fill = \"volume\"\nradius = ";
  for (const auto& [r, expected] : {std::pair{2, 33u}, {3, 123u}, {5, 515u}}) {
    const Deck d = parseDeck(ball + std::to_string(r * 0.001) + "\n", "ball.toml");
    EXPECT_EQ(buildParticles(d).count(), expected) << "R/l0 = " << r;
  }
  const Deck disc = parseDeck(
      base, "deck.toml",
      {"geometry.fluid.0={shape=\"disc\", centre=[0.0, 0.0], radius=0.05, fill=\"volume\"}"});
  EXPECT_EQ(buildParticles(disc).count(), 81u); // pi 25 = 78.5; 69 strictly inside
  try {
    parseDeck(base, "deck.toml", {"geometry.fluid.0.fill=\"volume\""});
    ADD_FAILURE() << "fill accepted for a box";
  } catch (const DeckError& e) {
    EXPECT_NE(std::string(e.what()).find("no fill with shape = \"box\""), std::string::npos)
        << e.what();
  }
}

} // namespace

namespace {

// A restart takes the overrides that can change mid-run and refuses, naming the key, those the
// checkpoint's particles depend on, whether set alone, inside, or as a whole table.
TEST(Deck, RestartOverridesThatTheParticlesDependOnAreRefused) {
  using mpsk::checkRestartOverrides;
  using mpsk::DeckError;
  for (const char* ok : {"simulation.end_time=2.0", "simulation.dt=1e-4", "output.interval=0.1",
                         "pressure.tolerance=1e-9", "pressure.preconditioner=\"jacobi\"",
                         "effects.gravity=[0.0, -9.8]", "simulation.courant=0.2"})
    EXPECT_NO_THROW(checkRestartOverrides({ok})) << ok;
  for (const char* bad :
       {"simulation.l0=0.01", "simulation.dim=3", "geometry.fluid.0.max=[1, 1]", "geometry={}",
        "simulation={l0 = 0.01}", "fluid.density=900", "operators.radius_laplacian=4.0",
        "pressure.source=\"kondo2011\"", "simulation.domain_max=[1, 1]"}) {
    try {
      checkRestartOverrides({"simulation.end_time=2.0", bad});
      ADD_FAILURE() << bad << " accepted";
    } catch (const DeckError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(std::string("--set ") + bad), std::string::npos) << m;
      EXPECT_NE(m.find("cannot change on a restart"), std::string::npos) << m;
    }
  }
}

} // namespace
