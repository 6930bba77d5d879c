// Hydrostatic tanks through the binary, after 1 s of physical time: p = rho g (H - z).
// Pressures are averaged over the frames of the second half second, as a pressure gauge would.
#include "regression/run_mpsk.hpp"

#include <cmath>
#include <string>

namespace {

using namespace mpsk;

struct HydrostaticFigures {
  double bottom_ratio = 0.0; // mean pressure of the lowest fluid layer over rho g (H - z)
  double rms_error = 0.0;    // RMS of p - rho g (H - z) over all fluid, relative to rho g H
  double max_speed = 0.0;
  int escaped = 0;
};

HydrostaticFigures measure(const test::RunResult& run, int dim, double H, double width) {
  const double rho = 1000.0, g = 9.81;
  HydrostaticFigures f;
  int used = 0;
  for (std::size_t k = run.frames.size() / 2; k < run.frames.size(); ++k) {
    const FrameData fr = readFrameHdf5(run.frames[k].string());
    double bottom_p = 0.0, bottom_ref = 0.0, se = 0.0;
    int fluid = 0;
    for (std::size_t i = 0; i < fr.count(); ++i) {
      if (fr.type[i] != 0)
        continue;
      const double* x = &fr.position[i * dim];
      const double z = x[dim - 1];
      const double ref = rho * g * (H - z);
      se += (fr.pressure[i] - ref) * (fr.pressure[i] - ref);
      ++fluid;
      if (z < fr.l0) {
        bottom_p += fr.pressure[i];
        bottom_ref += ref;
      }
      double u2 = 0.0;
      for (int d = 0; d < dim; ++d) {
        u2 += fr.velocity[i * dim + d] * fr.velocity[i * dim + d];
        if (x[d] < 0.0 || (d < dim - 1 && x[d] > width))
          ++f.escaped;
      }
      f.max_speed = std::max(f.max_speed, std::sqrt(u2));
    }
    f.bottom_ratio += bottom_p / bottom_ref;
    f.rms_error += std::sqrt(se / fluid) / (rho * g * H);
    ++used;
  }
  f.bottom_ratio /= used;
  f.rms_error /= used;
  return f;
}

void checkHydrostatic(const char* deck, int dim, double rms_bound,
                      const std::string& solver = "cg") {
  const std::string name = std::string("hydrostatic_") + std::to_string(dim) + "d_" + solver;
  const auto run = test::runDeck(deck, name, "--set 'pressure.solver=\"" + solver + "\"'");
  ASSERT_EQ(run.exit_code, 0) << test::logOf(run);
  ASSERT_GE(run.frames.size(), 11u);
  const FrameData last = readFrameHdf5(run.frames.back().string());
  EXPECT_GE(last.time, 1.0 - 1e-9);
  const double H = 0.2, l0 = last.l0;
  const auto f = measure(run, dim, H, 0.2);
  std::printf(
      "hydrostatic %dD (%s): bottom p / rho g (H - z) = %.4f, RMS error %.4f rho g H, max speed "
      "%.3f m/s (sqrt(g l0) = %.3f)\n",
      dim, solver.c_str(), f.bottom_ratio, f.rms_error, f.max_speed, std::sqrt(9.81 * l0));
  EXPECT_NEAR(f.bottom_ratio, 1.0, 0.05);             // bottom pressure within 5 % of rho g H
  EXPECT_LT(f.rms_error, rms_bound);                  // measured 0.033 (2D), 0.106 (3D)
  EXPECT_LT(f.max_speed, 1.5 * std::sqrt(9.81 * l0)); // lattice relaxation, not flow
  EXPECT_EQ(f.escaped, 0);
}

TEST(Hydrostatic, Column2DMatchesRhoGH) {
  checkHydrostatic("inputs/hydrostatic_2d.toml", 2, 0.08);
}
TEST(Hydrostatic, Column3DMatchesRhoGH) {
  checkHydrostatic("inputs/hydrostatic_3d.toml", 3, 0.15);
}
#ifdef MPSK_ENABLE_MPI
// The same tank with HYPRE's PCG + BoomerAMG: the same physics to the same bounds.
TEST(Hydrostatic, Column2DWithHypreAmgMatchesRhoGH) {
  checkHydrostatic("inputs/hydrostatic_2d.toml", 2, 0.08, "hypre-amg");
}
#endif

} // namespace

namespace {

// Kondo & Koshizuka's higher-order source with mpsk's defaults (beta 0.9, gamma 0.1) against the
// standard source (gamma 0.2) on hydrostatic_2d, 1 s to 3 s: measured spatial RMS error 0.039
// against 0.057 and temporal std of the bottom pressure 0.042 against 0.050 (docs/models.md).
TEST(Hydrostatic, HigherOrderSourceLowersPressureNoise) {
  const std::string common = "--set simulation.end_time=3.0 --set output.interval=0.02";
  const auto standard = test::runDeck("inputs/hydrostatic_2d.toml", "noise_standard", common);
  const auto kondo = test::runDeck("inputs/hydrostatic_2d.toml", "noise_kondo",
                                   common + " --set pressure.source=\"kondo2011\"");
  ASSERT_EQ(standard.exit_code, 0) << test::logOf(standard);
  ASSERT_EQ(kondo.exit_code, 0) << test::logOf(kondo);
  auto noise = [](const test::RunResult& run) {
    const double rho = 1000.0, g = 9.81, H = 0.2;
    double rms = 0.0;
    int frames = 0;
    for (const auto& path : run.frames) {
      const FrameData f = readFrameHdf5(path.string());
      if (f.time < 1.0)
        continue;
      double se = 0.0;
      int n = 0;
      for (std::size_t i = 0; i < f.count(); ++i)
        if (f.type[i] == 0) {
          const double ref = rho * g * (H - f.position[2 * i + 1]);
          se += (f.pressure[i] - ref) * (f.pressure[i] - ref);
          ++n;
        }
      rms += std::sqrt(se / n) / (rho * g * H);
      ++frames;
    }
    return rms / frames;
  };
  const double rs = noise(standard), rk = noise(kondo);
  std::printf("pressure noise 1-3 s (RMS / rho g H): standard %.4f, kondo2011 %.4f (%.0f %%)\n", rs,
              rk, 100.0 * (rk / rs - 1.0));
  EXPECT_LT(rk, 0.9 * rs);
}

} // namespace
