// Start-up of plane Poiseuille flow (inputs/analytic/poiseuille_2d.toml, poiseuille_3d.toml): a
// periodic channel driven from rest by a body force, against the exact series at every frame.
// Mirrored wall velocities make the walls no-slip: the error is a few per cent at H/l0 = 10 and
// falls faster than l0; walls at rest slip by about 0.8 l0, a first-order error shown for contrast.
#include "regression/run_mpsk.hpp"

#include <cmath>
#include <string>

namespace {

using namespace mpsk;

constexpr double g = 0.8, nu = 1e-3, H = 0.01;

// u(y, t) = g y (H - y) / (2 nu) - sum_{n odd} 4 g H^2 / (nu pi^3 n^3) sin(n pi y/H) e^{-n^2 pi^2
// nu t/H^2}
double exact(double y, double t) {
  double u = g / (2.0 * nu) * y * (H - y);
  for (int n = 1; n < 400; n += 2)
    u -= 4.0 * g * H * H / (nu * M_PI * M_PI * M_PI * n * n * n) * std::sin(n * M_PI * y / H) *
         std::exp(-n * n * M_PI * M_PI * nu * t / (H * H));
  return u;
}

struct PoiseuilleFigures {
  double worst_error = 0.0;  // largest over frames of RMS(u - u_exact) / u_exact(H/2, t)
  double steady_error = 0.0; // the same in the last frame (t = 2 H^2 / nu: steady)
  double cross_flow = 0.0;   // largest |u_y| / u_exact(H/2, t)
  std::size_t frames = 0;
};

PoiseuilleFigures measure(const std::string& name, const std::string& extra, int dim = 2) {
  const auto run =
      test::runDeck("inputs/analytic/poiseuille_" + std::to_string(dim) + "d.toml", name, extra);
  EXPECT_EQ(run.exit_code, 0) << test::logOf(run);
  PoiseuilleFigures f;
  for (std::size_t k = 1; k < run.frames.size(); ++k) { // frame 0 is at rest
    const FrameData fr = readFrameHdf5(run.frames[k].string());
    const double centre = exact(0.5 * H, fr.time);
    double se = 0.0;
    int fluid = 0;
    for (std::size_t i = 0; i < fr.count(); ++i) {
      if (fr.type[i] != 0)
        continue;
      const double e = fr.velocity[dim * i] - exact(fr.position[dim * i + dim - 1], fr.time);
      se += e * e;
      ++fluid;
      for (int d = 1; d < dim; ++d)
        f.cross_flow = std::max(f.cross_flow, std::abs(fr.velocity[dim * i + d]) / centre);
    }
    const double err = std::sqrt(se / fluid) / centre;
    f.worst_error = std::max(f.worst_error, err);
    f.steady_error = err;
    ++f.frames;
  }
  std::printf("poiseuille %s: worst error %.4f, steady %.4f, cross flow %.2e (%zu frames)\n",
              name.c_str(), f.worst_error, f.steady_error, f.cross_flow, f.frames);
  return f;
}

TEST(Poiseuille, MirroredWallsConvergeToTheExactStartUp) {
  const auto coarse = measure("poiseuille_h10", "");
  const auto fine =
      measure("poiseuille_h20", "--set simulation.l0=0.0005 --set simulation.dt=5e-5");
  ASSERT_EQ(coarse.frames, 20u);
  ASSERT_EQ(fine.frames, 20u);
  // Measured 3.9 % and 1.4 % (steady: 3.7 %, 1.2 %; OpenMP): bounds leave room for backends.
  EXPECT_LT(coarse.worst_error, 0.06);
  EXPECT_LT(fine.worst_error, 0.02);
  EXPECT_GT(coarse.worst_error / fine.worst_error, 2.0); // better than first order in l0
  EXPECT_LT(coarse.cross_flow, 1e-3);
  EXPECT_LT(fine.cross_flow, 1e-3);
}

TEST(Poiseuille, MirroredWallsIn3D) {
  // Periodic along x and y, walls across z: measured 2.2 % (steady 1.9 %) at H/l0 = 10.
  const auto f = measure("poiseuille_3d_h10", "", 3);
  ASSERT_EQ(f.frames, 20u);
  EXPECT_LT(f.worst_error, 0.04);
  EXPECT_LT(f.cross_flow, 1e-3);
}

TEST(Poiseuille, WallsAtRestSlipByAFirstOrderError) {
  // The classic MPS wall (wall particles at rest inside the viscous sum): the centreline runs
  // about 36 % fast at H/l0 = 10, as if the channel were 1.7 l0 wider. A no-slip plane a depth
  // delta behind each face adds g delta (H + delta) / (2 nu) to the exact profile everywhere, so
  // the steady RMS error over u(H/2) is 4 delta (H + delta) / H^2. The plane lies between the
  // shallowest and the deepest particle at rest the first fluid layer reaches: the first wall
  // layer, l0/2 behind the face, and the dummy layer at 5 l0/2 (re = 4 l0 from y = l0/2 reaches
  // down to y = -3.5 l0, exclusive; wall layers at -l0/2, -3 l0/2, dummies at -5 l0/2, -7 l0/2).
  // The same at H/l0 = 20: the plane moves with l0, a first-order error.
  auto error = [](double delta) { return 4.0 * delta * (H + delta) / (H * H); };
  for (const double l0 : {1e-3, 5e-4}) {
    const auto f = measure(l0 == 1e-3 ? "poiseuille_fixed_h10" : "poiseuille_fixed_h20",
                           l0 == 1e-3 ? "--set effects.viscosity=true"
                                      : "--set effects.viscosity=true --set simulation.l0=0.0005 "
                                        "--set simulation.dt=5e-5");
    const double shallow = 0.5 * l0, deep = 2.5 * l0;
    const double delta = 0.5 * H * (std::sqrt(1.0 + f.steady_error) - 1.0);
    std::printf("walls at rest, H/l0 = %.0f: no-slip plane %.2f l0 behind the face (bounds "
                "%.1f-%.1f l0)\n",
                H / l0, delta / l0, shallow / l0, deep / l0);
    EXPECT_GT(f.steady_error, error(shallow)) << "H/l0 = " << H / l0; // 0.21 at H/l0 = 10
    EXPECT_LT(f.steady_error, error(deep)) << "H/l0 = " << H / l0;    // 1.25 at H/l0 = 10
  }
}

} // namespace
