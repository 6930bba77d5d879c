// Static drop (inputs/analytic/static_drop_2d.toml, static_drop_3d.toml): a lattice disc or
// sphere held by surface tension alone relaxes into a drop whose inner pressure is the Laplace
// pressure sigma/R (2D) or 2 sigma/R (3D), with the curvature surface-tension model; and
// the oscillating drops (oscillating_drop_2d.toml, _3d.toml): mode 2 at Rayleigh's frequency.
#include "regression/run_mpsk.hpp"

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace mpsk;

constexpr double sigma = 0.0728;

struct DropFigures {
  double pressure = 0.0;   // mean over frames after 0.1 s of the mean pressure inside R/2
  double scatter = 0.0;    // frame-to-frame standard deviation of that pressure
  double rms_speed = 0.0;  // largest RMS fluid speed after 0.1 s
  double max_radius = 0.0; // largest distance of a fluid particle from the centre of mass
};

// Centre of mass of the fluid particles of a frame (dim components used) and their number.
std::size_t fluidCentre(const FrameData& fr, int dim, double centre[3]) {
  std::size_t n = 0;
  centre[0] = centre[1] = centre[2] = 0.0;
  for (std::size_t i = 0; i < fr.count(); ++i)
    if (fr.type[i] == 0) {
      for (int d = 0; d < dim; ++d)
        centre[d] += fr.position[dim * i + d];
      ++n;
    }
  for (int d = 0; d < dim; ++d)
    centre[d] /= n;
  return n;
}

DropFigures measure(const std::string& deck, const std::string& name, int dim, double radius,
                    const std::string& extra = "") {
  const auto run = test::runDeck(deck, name, extra);
  EXPECT_EQ(run.exit_code, 0) << test::logOf(run);
  DropFigures f;
  double sum = 0.0, sum2 = 0.0;
  int frames = 0;
  for (const auto& path : run.frames) {
    const FrameData fr = readFrameHdf5(path.string());
    if (fr.time < 0.1) // the lattice relaxes first
      continue;
    double centre[3];
    const std::size_t fluid = fluidCentre(fr, dim, centre);
    double p = 0.0, u2 = 0.0;
    int inner = 0;
    for (std::size_t i = 0; i < fr.count(); ++i) {
      if (fr.type[i] != 0)
        continue;
      double r2 = 0.0, v2 = 0.0;
      for (int d = 0; d < dim; ++d) {
        const double x = fr.position[dim * i + d] - centre[d];
        r2 += x * x;
        v2 += fr.velocity[dim * i + d] * fr.velocity[dim * i + d];
      }
      u2 += v2;
      f.max_radius = std::max(f.max_radius, std::sqrt(r2));
      if (r2 < 0.25 * radius * radius) {
        p += fr.pressure[i];
        ++inner;
      }
    }
    p /= inner;
    sum += p;
    sum2 += p * p;
    f.rms_speed = std::max(f.rms_speed, std::sqrt(u2 / fluid));
    ++frames;
  }
  EXPECT_GT(frames, 10);
  f.pressure = sum / frames;
  f.scatter = std::sqrt(std::max(0.0, sum2 / frames - f.pressure * f.pressure));
  const double laplace = (dim - 1) * sigma / radius;
  std::printf("static drop %s: inner pressure %.3f Pa (Laplace %.3f Pa, error %+.1f %%), frame "
              "scatter %.3f Pa, RMS speed <= %.2e m/s, max radius %.2f R\n",
              name.c_str(), f.pressure, laplace, 100.0 * (f.pressure / laplace - 1.0), f.scatter,
              f.rms_speed, f.max_radius / radius);
  return f;
}

// R/l0 = 20: the Laplace pressure within 10 %, the drop at rest and whole.
TEST(StaticDrop, LaplacePressure2D) {
  const double R = 0.01;
  const auto f = measure("inputs/analytic/static_drop_2d.toml", "static_drop_2d", 2, R);
  EXPECT_NEAR(f.pressure, sigma / R, 0.10 * sigma / R);
  EXPECT_LT(f.rms_speed,
            0.03); // the Laplace pressure's capillary speed sqrt(sigma/(rho R)) is 0.085
  EXPECT_LT(f.max_radius, 1.1 * R);
}

// R/l0 = 10: the same model at half the resolution, within 15 % (measured +8.8 % on 2026-12-22;
// the -10.3 % once written here was the CSF force's figure).
TEST(StaticDrop, LaplacePressure2DCoarse) {
  const double R = 0.01;
  const auto f = measure("inputs/analytic/static_drop_2d.toml", "static_drop_2d_coarse", 2, R,
                         "--set simulation.l0=0.001");
  EXPECT_NEAR(f.pressure, sigma / R, 0.15 * sigma / R);
  EXPECT_LT(f.max_radius, 1.1 * R);
}

// 3D, R/l0 = 8: the Laplace pressure 2 sigma/R within 10 % (the balanced force; CSF spread over
// the band held 22 % more, docs/models.md).
TEST(StaticDrop, LaplacePressure3D) {
  const double R = 0.008;
  const auto f = measure("inputs/analytic/static_drop_3d.toml", "static_drop_3d", 3, R);
  EXPECT_NEAR(f.pressure, 2.0 * sigma / R, 0.10 * 2.0 * sigma / R);
  EXPECT_LT(f.rms_speed, 0.03);
  EXPECT_LT(f.max_radius, 1.1 * R);
}

// The balanced force against CSF on the same disc: the spurious currents of a drop at rest.
TEST(StaticDrop, BalancedForceStillerThanCsf2D) {
  const double R = 0.01;
  const auto balanced = measure("inputs/analytic/static_drop_2d.toml", "static_drop_2d_b", 2, R);
  const auto csf = measure("inputs/analytic/static_drop_2d.toml", "static_drop_2d_csf", 2, R,
                           "--set 'effects.surface_tension.force=\"csf\"'");
  std::printf("RMS speed after 0.1 s: balanced %.2e m/s, csf %.2e m/s\n", balanced.rms_speed,
              csf.rms_speed);
  EXPECT_LT(balanced.rms_speed, 0.5 * csf.rms_speed);
  EXPECT_LT(balanced.scatter, csf.scatter);
}

struct Oscillation {
  double period = 0.0;
  std::size_t half_periods = 0, first_fluid = 0, last_fluid = 0;
};

// The mode-2 period from the zero crossings of the deformation <x^2> - <y^2> (2D) or
// <x^2> - (<y^2> + <z^2>)/2 (3D, axisymmetric about x), taken about its mean after 0.3 s.
Oscillation modeTwoPeriod(const std::string& deck, const std::string& name, int dim) {
  Oscillation o;
  const auto run = test::runDeck(deck, name);
  EXPECT_EQ(run.exit_code, 0) << test::logOf(run);
  std::vector<double> t, D;
  for (const auto& path : run.frames) {
    const FrameData fr = readFrameHdf5(path.string());
    double centre[3];
    const std::size_t n = fluidCentre(fr, dim, centre);
    double d = 0.0;
    for (std::size_t i = 0; i < fr.count(); ++i)
      if (fr.type[i] == 0) {
        double r[3] = {0.0, 0.0, 0.0};
        for (int k = 0; k < dim; ++k)
          r[k] = fr.position[dim * i + k] - centre[k];
        d += r[0] * r[0] - (dim == 2 ? r[1] * r[1] : 0.5 * (r[1] * r[1] + r[2] * r[2]));
      }
    t.push_back(fr.time);
    D.push_back(d / n);
    if (o.first_fluid == 0)
      o.first_fluid = n;
    o.last_fluid = n;
  }
  EXPECT_GT(t.size(), 100u);
  double mean = 0.0;
  int late = 0;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] > 0.3) {
      mean += D[k];
      ++late;
    }
  mean /= std::max(late, 1);
  std::vector<double> zeros;
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    const double a = D[k] - mean, b = D[k + 1] - mean;
    if (a * b < 0.0)
      zeros.push_back(t[k] + (t[k + 1] - t[k]) * a / (a - b));
  }
  EXPECT_GE(zeros.size(), 5u) << "too few oscillations";
  if (zeros.size() < 2)
    return o;
  o.half_periods = zeros.size() - 1;
  o.period = 2.0 * (zeros.back() - zeros.front()) / o.half_periods;
  return o;
}

// The run's mode-2 period within 10 % of Rayleigh's omega^2 = c sigma / (rho R^3), less the
// viscous damping rate gamma (omega_d^2 = omega^2 - gamma^2); a few particles shed at the tips.
void expectRayleighPeriod(const std::string& deck, const std::string& name, int dim, double R,
                          double mu, double c, double gamma) {
  const double rho = 1000.0; // the decks'
  const auto o = modeTwoPeriod(deck, name, dim);
  const double omega2 = c * sigma / (rho * R * R * R);
  const double expected = 2.0 * M_PI / std::sqrt(omega2 - gamma * gamma);
  std::printf("oscillating drop %dD: period %.4f s over %zu half-periods (Rayleigh, damped %.4f "
              "s, mu %.2f Pa s, error %+.1f %%), %zu of %zu particles left\n",
              dim, o.period, o.half_periods, expected, mu, 100.0 * (o.period / expected - 1.0),
              o.last_fluid, o.first_fluid);
  EXPECT_NEAR(o.period, expected, 0.10 * expected);
  EXPECT_GE(o.last_fluid, 0.99 * o.first_fluid);
}

// A disc, R/l0 = 20, mu = 0.1 Pa s: omega^2 = n (n^2 - 1) sigma/(rho R^3), gamma = 2 n (n - 1)
// nu/R^2.
TEST(OscillatingDrop, Mode2PeriodIsRayleighs2D) {
  const double R = 0.01, mu = 0.1;
  expectRayleighPeriod("inputs/analytic/oscillating_drop_2d.toml", "oscillating_drop_2d", 2, R, mu,
                       6.0, 4.0 * mu / 1000.0 / (R * R));
}

// A sphere, R/l0 = 10, mu = 0.05 Pa s: omega^2 = n (n - 1)(n + 2) sigma/(rho R^3), with Lamb's
// damping rate (n - 1)(2n + 1) nu/R^2.
TEST(OscillatingDrop, Mode2PeriodIsRayleighs3D) {
  const double R = 0.008, mu = 0.05;
  expectRayleighPeriod("inputs/analytic/oscillating_drop_3d.toml", "oscillating_drop_3d", 3, R, mu,
                       8.0, 5.0 * mu / 1000.0 / (R * R));
}

} // namespace
