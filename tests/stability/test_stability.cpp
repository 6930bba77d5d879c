// The stability suite (ctest label `stability`): hard cases at small resolutions. Each asserts
// that the run ends normally (the guards stop a run on NaN/Inf, runaway speed, an unconverged
// PPE or a particle leaving the domain, with a non-zero exit code), that every step's PPE met its
// tolerance, that the last frame is finite, that the mechanical energy never exceeds the initial
// one by more than a stated fraction of the energy available to the flow, and the case's own
// physics check.
#include "regression/crater_band.hpp"
#include "stability/stability_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace {

using namespace mpsk;
using test::Csv;
using test::Energies;
using test::energiesOf;
using test::expectHealthy;
using test::maxOf;
using test::minOf;
using test::wallImpulseCoefficient;

} // namespace

namespace {

// Fragments of 1-5 particles thrown up over a pool (Iribe gradient with singular moment
// matrices, Kondo source, surface tension, collisions): in free flight each centre of mass
// follows the ballistic path of the time stepping, x0 + u0 t + g t (t + dt) / 2 (the velocity is
// updated before the position); the run ends normally after they fall back into the pool.
TEST(Stability, FragmentsOfOneToFiveParticlesFlyBallistic) {
  const auto run = test::runDeck("tests/decks/stability/fragments_2d.toml", "stability_fragments");
  const Csv steps = expectHealthy(run, 1e-8);
  EXPECT_GT(maxOf(steps.column("gradient_fallbacks")), 0.0); // singular matrices were met
  const double l0 = 1e-3, dt = 2e-4, g = -9.81;
  const FrameData f0 = readFrameHdf5(run.frames.front().string());
  std::vector<std::size_t> fluid;
  for (std::size_t i = 0; i < f0.count(); ++i)
    if (f0.type[i] == Fluid)
      fluid.push_back(i);
  ASSERT_EQ(fluid.size(), 615u); // the 60 x 10 pool, then the fragments in deck order
  const int sizes[] = {1, 2, 3, 4, 5};
  double worst = 0.0;
  int checked = 0;
  for (const auto& path : run.frames) {
    const FrameData f = readFrameHdf5(path.string());
    std::size_t first = 600;
    for (int size : sizes) {
      double c0[2] = {0, 0}, u0[2] = {0, 0}, c[2] = {0, 0};
      for (std::size_t k = first; k < first + size; ++k) {
        const std::size_t i = fluid[k];
        for (int d = 0; d < 2; ++d) {
          c0[d] += f0.position[2 * i + d] / size;
          u0[d] += f0.velocity[2 * i + d] / size;
          c[d] += f.position[2 * i + d] / size;
        }
      }
      // Skip a fragment within reach (4.5 l0, beyond every radius) of any other fluid.
      double gap2 = 1e9;
      for (std::size_t k = 0; k < fluid.size(); ++k) {
        if (k >= first && k < first + std::size_t(size))
          continue;
        for (std::size_t m = first; m < first + std::size_t(size); ++m) {
          const std::size_t a = fluid[k], b = fluid[m];
          gap2 = std::min(gap2, std::pow(f.position[2 * a] - f.position[2 * b], 2) +
                                    std::pow(f.position[2 * a + 1] - f.position[2 * b + 1], 2));
        }
      }
      first += size;
      if (gap2 < std::pow(4.5 * l0, 2))
        continue;
      const double t = f.time;
      const double ex = c0[0] + u0[0] * t, ey = c0[1] + u0[1] * t + 0.5 * g * t * (t + dt);
      worst = std::max(worst, std::hypot(c[0] - ex, c[1] - ey) / l0);
      ++checked;
    }
  }
  std::printf("fragments: %d centre-of-mass samples in free flight, worst distance from the "
              "ballistic path %.2e l0\n",
              checked, worst);
  EXPECT_GT(checked, 60); // 5 fragments x most of 20 frames
  EXPECT_LT(worst, 1e-9); // measured 4e-13: momentum-conserving forces, no pressure kick
}

// A block of water thrown at 3 m/s against a tank wall (Courant 0.2): the PPE and collisions turn
// it into a jet up the wall; no fluid particle may end up inside or behind the wall, and the
// pressure peak lies between the physical bounds of the slam (below).
TEST(Stability, BlockThrownAgainstAWallStaysOutOfIt) {
  const auto run = test::runDeck("tests/decks/stability/wall_push_2d.toml", "stability_wall");
  const Csv steps = expectHealthy(run, 1e-8);
  int inside = 0;
  for (const auto& path : run.frames) {
    const FrameData f = readFrameHdf5(path.string());
    for (std::size_t i = 0; i < f.count(); ++i)
      if (f.type[i] == Fluid) {
        const double x = f.position[2 * i], y = f.position[2 * i + 1];
        inside += x < 0.0 || x > 0.2 || y < 0.0;
      }
  }
  // The deck's block: 0.05 m x 0.05 m of water at U = 3 m/s.
  const double rho = 1000.0, U = 3.0, h = 0.05, L = 0.05, rho_u2 = rho * U * U;
  const double peak = maxOf(steps.column("max_pressure")), dt = minOf(steps.column("dt"));
  // Below: the jet the wall turns up has a stagnation point at its root, 1/2 rho U^2. Above: the
  // whole pressure impulse of the block in the run's shortest step, rho U h c / dt (c = 0.675).
  const double lowest = 0.5 * rho_u2, highest = rho * U * h * wallImpulseCoefficient(L / h) / dt;
  const Energies e = energiesOf(run);
  // The block stops over its own height at U: tau = h / U (16.7 ms).
  const double allowance = test::integratorAllowance(maxOf(steps.column("dt")), h / U);
  std::printf("wall slam: peak pressure %.0f Pa = %.1f rho U^2 (bounds %.1f-%.1f), energy excess "
              "%.2e of %.3g J (allowance %.3g), %d fluid particle positions inside a wall in %zu "
              "frames\n",
              peak, peak / rho_u2, lowest / rho_u2, highest / rho_u2, e.excess / e.available,
              e.available, allowance, inside, run.frames.size());
  EXPECT_EQ(inside, 0);
  EXPECT_GT(peak, lowest);
  EXPECT_LT(peak, highest);
  EXPECT_LT(e.excess, allowance * e.available);
}

// The same slam in 3D against an STL vessel (tank.stl at 0.2 x 0.05 x 0.1 m): the stl_walls
// guard, which knows the walls by their sampled distance, moves back every particle the jet
// pushes between the wall particles, so no fluid position lies beyond the vessel's faces in any
// frame; the peak and the energy are bounded as for the tank.
TEST(Stability, BlockThrownAgainstAnStlWallStaysOutOfIt) {
  const auto run =
      test::runDeck("tests/decks/stability/wall_push_stl_3d.toml", "stability_wall_stl");
  const Csv steps = expectHealthy(run, 1e-8);
  const double hi[3] = {0.2, 0.05, 0.1};
  double deepest = 0.0;
  for (const auto& path : run.frames) {
    const FrameData f = readFrameHdf5(path.string());
    for (std::size_t i = 0; i < f.count(); ++i)
      if (f.type[i] == Fluid)
        for (int d = 0; d < 3; ++d)
          deepest = std::max({deepest, -f.position[3 * i + d], f.position[3 * i + d] - hi[d]});
  }
  // The deck's block: 0.04 m cubed at U = 3 m/s.
  const double rho = 1000.0, U = 3.0, h = 0.04, rho_u2 = rho * U * U;
  const double peak = maxOf(steps.column("max_pressure")), dt = minOf(steps.column("dt"));
  const double lowest = 0.5 * rho_u2, highest = rho * U * h * wallImpulseCoefficient(1.0) / dt;
  const auto corrections = steps.column("wall_corrections");
  const double moved = std::accumulate(corrections.begin(), corrections.end(), 0.0);
  const Energies e = energiesOf(run);
  const double allowance = test::integratorAllowance(maxOf(steps.column("dt")), h / U);
  std::printf("STL wall slam: %.0f guard moves, deepest fluid beyond a face %.2e m in %zu frames, "
              "peak %.0f Pa = %.1f rho U^2 (bounds %.1f-%.1f), energy excess %.2e of %.3g J "
              "(allowance %.3g)\n",
              moved, deepest, run.frames.size(), peak, peak / rho_u2, lowest / rho_u2,
              highest / rho_u2, e.excess / e.available, e.available, allowance);
  EXPECT_GT(moved, 0.0);    // the jet did get between the wall particles
  EXPECT_LT(deepest, 1e-9); // and none of it stayed there (faces: the distance is exact)
  EXPECT_GT(peak, lowest);
  EXPECT_LT(peak, highest);
  EXPECT_LT(e.excess, allowance * e.available);
}

} // namespace

namespace {

double craterMaximum(const test::RunResult& run) {
  const Csv c = test::readCsv(run.directory / "crater.csv");
  return maxOf(c.column("crater_depth"));
}

// The coarse drop-impact deck at the study's Courant number: dt = 1.3e-4 s fixed gives
// 1.93 m/s x dt / l0 = 0.50 at impact (the study: 5e-5 s at l0 = 0.2 mm). Through contact
// (~4.6 ms) past the crater's deepest point (19 ms): the depth falls in the measurement's band at
// R/l0 = 2, whose convergence data carry the study's Courant number (crater_band.hpp).
TEST(Stability, CoarseDropImpactAtTheStudysCourantNumber) {
  const auto run = test::runDeck("inputs/droplet_impact_coarse.toml", "stability_drop_courant",
                                 "--set simulation.dt=1.3e-4 --set simulation.end_time=0.022 "
                                 "--set output.interval=0.0005");
  const Csv steps = expectHealthy(run, 1e-8);
  const Energies e = energiesOf(run);
  const double depth_mm = 1e3 * craterMaximum(run);
  const test::CraterBand band = test::craterBand(2.0);
  // The deck's drop: R = 1 mm at U = 1.93 m/s, l0 = 0.5 mm, run for T = 22 ms. The impact turns
  // the drop's energy over in tau = R / U (0.52 ms). No fluid outruns the fastest of the drop and
  // the impact's splash sheet, plus what gravity adds over the run.
  const double R = 1e-3, U = 1.93, l0 = 5e-4, T = 0.022, g = 9.81;
  const test::WagnerImpact wagner{R, U, l0, minOf(steps.column("dt"))};
  const double fastest = std::max(U, wagner.jetSpeed()) + g * T;
  const double allowance = test::integratorAllowance(maxOf(steps.column("dt")), R / U);
  const double speed = maxOf(steps.column("max_speed"));
  std::printf("drop impact at Courant 0.5: energy excess %.2e of %.3g J available (allowance "
              "%.3g), crater %.3f mm (band %.3f-%.3f), max speed %.2f m/s (bound %.2f)\n",
              e.excess / e.available, e.available, allowance, depth_mm, band.lower_mm,
              band.upper_mm, speed, fastest);
  EXPECT_LT(e.excess, allowance * e.available);
  EXPECT_GT(depth_mm, band.lower_mm);
  EXPECT_LT(depth_mm, band.upper_mm);
  EXPECT_LT(speed, fastest);
}

// A drop at 10 m/s (five times the study's) into a small pool, every drop model on, Courant
// 0.2: the impact pressure peak lies between the physical bounds of the impact (below), energy is
// not created.
TEST(Stability, FastDropImpactAt10MetresPerSecond) {
  const auto run = test::runDeck("tests/decks/stability/fast_impact_3d.toml", "stability_fast");
  const Csv steps = expectHealthy(run, 1e-8);
  const Energies e = energiesOf(run);
  // The deck's drop: R = 1 mm at U = 10 m/s, l0 = 0.5 mm.
  const double rho = 1032.0, U = 10.0, R = 1e-3, l0 = 5e-4, rho_u2 = rho * U * U;
  const double peak = maxOf(steps.column("max_pressure"));
  const test::WagnerImpact wagner{R, U, l0, minOf(steps.column("dt"))};
  // Below: two equal liquids meet at U / 2 each, so the interface's stagnation pressure is
  // 1/2 rho (U/2)^2. Above: the pressure of Wagner's contact line where the run first resolves it.
  const double lowest = rho * U * U / 8.0, highest = wagner.pressure(rho);
  // No fluid outruns the drop or the splash sheet, plus what gravity adds over T = 3 ms; the
  // impact turns the drop's energy over in tau = R / U (0.1 ms).
  const double fastest = std::max(U, wagner.jetSpeed()) + 9.81 * 0.003;
  const double allowance = test::integratorAllowance(maxOf(steps.column("dt")), R / U);
  const double speed = maxOf(steps.column("max_speed"));
  std::printf("10 m/s impact: peak pressure %.0f Pa = %.2f rho U^2 (bounds %.3f-%.2f), energy "
              "excess %.2e of %.3g J (allowance %.3g), max speed %.2f m/s (bound %.1f)\n",
              peak, peak / rho_u2, lowest / rho_u2, highest / rho_u2, e.excess / e.available,
              e.available, allowance, speed, fastest);
  EXPECT_GT(peak, lowest);
  EXPECT_LT(peak, highest);
  EXPECT_LT(e.excess, allowance * e.available);
  EXPECT_LT(speed, fastest);
}

// The 2D dam break (l0 = 10 mm) run on until the surge has hit the far wall, run up it and
// fallen back (0.8 s): the slamming pressure peak lies between the physical bounds (below), and
// energy is only lost. The measured bound is sharper: Lobovsky et al.'s per-run peaks, 2.56-4.46
// rho g H at the wall's foot, which MPS's raw particle pressure exceeds (the known limit
// KnownLimit.LobovskyImpactPeakWithinTheMeasuredScatter, docs/stability.md).
TEST(Stability, DamBreakSlamsIntoTheFarWall) {
  const auto run = test::runDeck("inputs/dam_break_2d.toml", "stability_dam_break",
                                 "--set simulation.l0=0.01 --set simulation.end_time=0.8");
  const Csv steps = expectHealthy(run, 1e-8);
  const Energies e = energiesOf(run);
  // The deck's column: a = 0.1 m wide, H = 2a high.
  const double rho = 1000.0, g = 9.81, a = 0.1, H = 0.2, rho_g_h = rho * g * H;
  const double peak = maxOf(steps.column("max_pressure")), dt = minOf(steps.column("dt"));
  // Below: the larger of the column's hydrostatic floor pressure, rho g H, and the surge's
  // stagnation pressure on the far wall, 1/2 rho u^2 with u = 1.43 sqrt(2 g a), Martin & Moyce's
  // front speed between their last two points (T 2.547-3.345, Z 2.995-4.134; test_dam_break.cpp).
  // Above: the pressure impulse of the whole column arriving at Ritter's tip speed 2 sqrt(g H),
  // the largest any front can have, in the run's shortest step (a long block, c = 0.7425).
  const double u_front = (4.134 - 2.995) / (3.345 - 2.547) * std::sqrt(2.0 * g * a);
  const double lowest = std::max(rho_g_h, 0.5 * rho * u_front * u_front);
  const double highest = rho * 2.0 * std::sqrt(g * H) * H * wallImpulseCoefficient(1e3) / dt;
  // The column collapses and its surge crosses the tank on the time scale tau = sqrt(H / g).
  const double allowance = test::integratorAllowance(maxOf(steps.column("dt")), std::sqrt(H / g));
  std::printf("dam break slam: peak pressure %.0f Pa = %.2f rho g H (bounds %.2f-%.0f), energy "
              "excess %.2e of %.3g J (allowance %.3g)\n",
              peak, peak / rho_g_h, lowest / rho_g_h, highest / rho_g_h, e.excess / e.available,
              e.available, allowance);
  EXPECT_GT(peak, lowest);
  EXPECT_LT(peak, highest);
  EXPECT_LT(e.excess, allowance * e.available);
}

// A static 2D drop at R/l0 = 4 and the study's larger sigma (0.02361 N/m), for 4.5 capillary
// times: it stays one compact drop (radius of gyration within 10 % of the disc's R/sqrt 2), its
// mean inner pressure stays positive and bounded (within 10 sigma/R), and it creates no energy:
// no gravity, a pair potential and viscosity, so E = kinetic + surface may only fall, up to the
// first-order integrator's error of the order dt / t_c of the energy held (t_c = sqrt(rho R^3 /
// sigma) = 6.6 ms, dt = 5e-5 s: 0.76 %). At dt = 1e-4 s, above the pair potential's limit, it
// made 15 % (a known limit until 2026-12-22, docs/stability.md).
TEST(Stability, SmallDropAtLargeSigmaStaysCompact) {
  const auto run =
      test::runDeck("tests/decks/stability/small_drop_2d.toml", "stability_small_drop");
  const Csv steps = expectHealthy(run, 1e-9);
  const double R = 1e-3, sigma = 0.02361;
  double worst = 0.0, p_late = 0.0;
  int late = 0;
  for (const auto& path : run.frames) {
    const FrameData f = readFrameHdf5(path.string());
    double cx = 0, cy = 0, n = 0;
    for (std::size_t i = 0; i < f.count(); ++i)
      if (f.type[i] == Fluid) {
        cx += f.position[2 * i];
        cy += f.position[2 * i + 1];
        ++n;
      }
    cx /= n;
    cy /= n;
    double r2 = 0, p = 0;
    for (std::size_t i = 0; i < f.count(); ++i)
      if (f.type[i] == Fluid) {
        r2 += std::pow(f.position[2 * i] - cx, 2) + std::pow(f.position[2 * i + 1] - cy, 2);
        p += f.pressure[i];
      }
    worst = std::max(worst, std::abs(std::sqrt(r2 / n) / (R / std::sqrt(2.0)) - 1.0));
    if (f.time > 0.015) {
      p_late += p / n;
      ++late;
    }
  }
  p_late /= std::max(late, 1);
  const Energies e = energiesOf(run);
  std::printf("small drop R/l0 = 4, sigma 0.02361: radius of gyration within %.1f %%, mean "
              "pressure %.2f Pa (sigma/R = %.2f Pa), max kinetic energy %.2e J\n",
              100 * worst, p_late, sigma / R, e.max_kinetic);
  EXPECT_LT(worst, 0.10);
  EXPECT_GT(p_late, 0.0);
  // Bounded, not accurate: measured 4.6 sigma/R at R/l0 = 4 (the Laplace-pressure accuracy
  // test at larger R/l0 belongs to the surface-tension model's tests).
  EXPECT_LT(p_late, 10.0 * sigma / R);
  const auto dts = steps.column("dt"); // the run's own step (the deck's 5e-5 s)
  const double rho = 1032.0, dt = *std::max_element(dts.begin(), dts.end());
  const double t_c = std::sqrt(rho * R * R * R / sigma);
  const double e0 = test::readCsv(run.directory / "probes.csv").column("surface_energy").front();
  std::printf("small drop: energy excess %.3g J/m = %.3g of the initial %.3g J/m (allowance "
              "dt / t_c = %.3g)\n",
              e.excess, e.excess / e0, e0, dt / t_c);
  EXPECT_LT(e.excess, dt / t_c * e0);
}

} // namespace

namespace {

// RMS over fluid particles of (p - rho g (H - z)) / (rho g H), and the particle positions.
struct HydrostaticFrame {
  double time = 0.0, rms = 0.0;
  std::vector<double> position;
};

HydrostaticFrame hydrostaticFrame(const test::fs::path& path, double H) {
  const FrameData f = readFrameHdf5(path.string());
  const double rho_g = 1000.0 * 9.81;
  HydrostaticFrame h;
  h.time = f.time;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < f.count(); ++i)
    if (f.type[i] == Fluid) {
      const double y = f.position[2 * i + 1];
      sum += std::pow((f.pressure[i] - rho_g * (H - y)) / (rho_g * H), 2);
      ++n;
      h.position.push_back(f.position[2 * i]);
      h.position.push_back(y);
    }
  h.rms = std::sqrt(sum / n);
  return h;
}

double meanDisplacement(const HydrostaticFrame& a, const HydrostaticFrame& b) {
  double sum = 0.0;
  const std::size_t n = a.position.size() / 2;
  for (std::size_t i = 0; i < n; ++i)
    sum += std::hypot(a.position[2 * i] - b.position[2 * i],
                      a.position[2 * i + 1] - b.position[2 * i + 1]);
  return sum / n;
}

// The mean of a window of samples and its standard error (frame-to-frame scatter / sqrt n).
struct WindowMean {
  double mean = 0.0, error = 0.0;
};

WindowMean windowMean(const std::vector<double>& t, const std::vector<double>& v, double t0,
                      double t1) {
  std::vector<double> in;
  for (std::size_t k = 0; k < t.size(); ++k)
    if (t[k] > t0 - 1e-9 && t[k] < t1 + 1e-9)
      in.push_back(v[k]);
  WindowMean w;
  const double n = static_cast<double>(in.size());
  w.mean = std::accumulate(in.begin(), in.end(), 0.0) / n;
  double var = 0.0;
  for (double x : in)
    var += (x - w.mean) * (x - w.mean) / (n - 1.0);
  w.error = std::sqrt(var / n);
  return w;
}

// Whether a quantity grew from one window to a later one by more than the frames' own scatter
// can explain: the difference of the means over three standard errors of that difference.
bool grew(const WindowMean& early, const WindowMean& late) {
  return late.mean - early.mean > 3.0 * std::hypot(early.error, late.error);
}

// A 2D water column at rest for 10 s with the quiet settings (mixed source with a 0.2 s density
// relaxation time, Iribe gradient, 0.9 l0 hard core, beta 0.95), at dt and at dt/2. Stable: the
// pressure noise and the speeds of 8-10 s are not above those of 2-4 s beyond the frames'
// scatter; particles stay in their lattice cells (mean displacement over 2-10 s below one l0) and
// settle rather than wander (a random walk's displacement grows as sqrt(t): over the last 2 of the
// 8 s it would be half that of the 8 s, a settling column's is less); energy is not created (at
// dt/2 the column's centre of mass rises: KnownLimit.RestingColumnAtHalfTheStepCreatesNoEnergy).
// How quiet it is, against issue 25's targets, is KnownLimit.LongRestingColumnMeetsTheTargets.
void longHydrostatic(const std::string& name, const std::string& extra, bool energy_bound) {
  const auto run = test::runDeck("tests/decks/stability/hydrostatic_long_2d.toml", name, extra);
  const Csv steps = expectHealthy(run, 1e-8);
  ASSERT_EQ(run.frames.size(), 21u);
  const double l0 = 0.02, H = 0.2, g = 9.81;
  std::vector<HydrostaticFrame> f;
  std::vector<double> times, rms;
  for (const auto& p : run.frames) {
    f.push_back(hydrostaticFrame(p, H));
    times.push_back(f.back().time);
    rms.push_back(f.back().rms);
  }
  const WindowMean early = windowMean(times, rms, 2.0, 4.0),
                   late = windowMean(times, rms, 8.0, 10.0);
  const Csv probes = test::readCsv(run.directory / "probes.csv");
  const auto t = probes.column("time"), u = probes.column("max_speed");
  const WindowMean u_early = windowMean(t, u, 2.0, 4.0), u_late = windowMean(t, u, 8.0, 10.0);
  const double drift = meanDisplacement(f[4], f[20]) / l0;   // 2 s -> 10 s
  const double recent = meanDisplacement(f[16], f[20]) / l0; // 8 s -> 10 s
  const Energies e = energiesOf(run);
  // At rest the only motion is a particle settling in its lattice cell: tau = sqrt(l0 / g). The
  // energy in play is what the settling column can release (E(0) less its lowest potential).
  const double allowance = test::integratorAllowance(maxOf(steps.column("dt")), std::sqrt(l0 / g));
  const double root = std::sqrt(g * l0);
  std::printf("hydrostatic 10 s (%s): pressure RMS %.4f +- %.4f (2-4 s) -> %.4f +- %.4f (8-10 s) "
              "rho g H, largest speed %.3f +- %.3f -> %.3f +- %.3f sqrt(g l0), mean displacement "
              "2-10 s %.2f l0, 8-10 s %.2f l0, energy excess %.3g of %.3g J (allowance %.3g)\n",
              name.c_str(), early.mean, early.error, late.mean, late.error, u_early.mean / root,
              u_early.error / root, u_late.mean / root, u_late.error / root, drift, recent,
              e.excess / e.available, e.available, allowance);
  EXPECT_FALSE(grew(early, late));
  EXPECT_FALSE(grew(u_early, u_late));
  EXPECT_LT(drift, 1.0);
  EXPECT_LT(recent, 0.5 * drift);
  if (energy_bound)
    EXPECT_LT(e.excess, allowance * e.available);
}

TEST(Stability, HydrostaticColumnStaysQuietFor10Seconds) {
  longHydrostatic("stability_hydrostatic", "", true);
}

TEST(Stability, HydrostaticColumnStaysQuietAtHalfTheTimeStep) {
  longHydrostatic("stability_hydrostatic_dt", "--set simulation.dt=5e-4", false);
}

} // namespace
