// Known limits (ctest label `known_limit`, kept out of the default test preset and CI): physics
// bounds today's code does not meet, each written in docs/stability.md with what it measured.
// They fail by design until the limit is fixed; `ctest --preset known-limits` runs them.
#include "regression/drop_figures.hpp"
#include "regression/hydrostatic_figures.hpp"
#include "regression/lobovsky_figures.hpp"
#include "stability/stability_checks.hpp"

#include <cmath>
#include <cstdio>

namespace {

using namespace mpsk;
using test::Energies;
using test::energiesOf;
using test::expectHealthy;

// No energy enters these scenes (walls at rest, no inflow, viscosity only dissipates), so
// E = kinetic + potential + surface may only fall. The time stepping's own allowance: the
// velocity is updated before the position, so a particle in free fall for a time t books
// m g^2 t dt / 2 of energy (x = x0 + u0 t + g t (t + dt) / 2 against the exact g t^2 / 2); every
// fluid particle falling for the whole run bounds it, M g^2 T dt / 2. A pair potential integrated
// this way (the surface tension) keeps its energy error of the order dt / t_c of the energy it
// holds, t_c the capillary time sqrt(rho R^3 / sigma).

// Fragments over a 60 x 10 pool (tests/decks/stability/fragments_2d.toml): 615 particles of
// rho l0^2 = 1e-3 kg/m, T = 0.1 s, dt = 2e-4 s: allowance 5.9e-4 J/m.
TEST(KnownLimit, FragmentsOverAPoolCreateNoEnergy) {
  const auto run = test::runDeck("tests/decks/stability/fragments_2d.toml", "known_fragments");
  expectHealthy(run, 1e-8);
  const double mass = 615 * 1000.0 * 1e-3 * 1e-3, g = 9.81, end = 0.1, dt = 2e-4;
  const double allowance = mass * g * g * end * dt / 2.0;
  const Energies e = energiesOf(run);
  std::printf("fragments: energy excess %.3g J/m against the time stepping's %.3g J/m (%.3g of "
              "the available %.3g J/m)\n",
              e.excess, allowance, e.excess / e.available, e.available);
  EXPECT_LT(e.excess, allowance);
}

// The resting 2D column of the stability suite (tests/decks/stability/hydrostatic_long_2d.toml,
// mixed source) at dt = 5e-4 s, half its step: energy may only fall, up to the step's error
// dt / tau of the energy the settling column can release, tau = sqrt(l0 / g) (stability_checks.hpp;
// its stability test asserts it at dt = 1e-3 s, where energy only falls). Measured 2026-12-22 at
// dt/2: E rises 0.20 J/m above E(0) by 3 s, twice the 0.099 J/m available (allowance 1.1e-3
// J/m): the column's centre of mass rises 0.5 mm (0.025 l0) while the mixed source lets its
// volume grow, then sinks back.
TEST(KnownLimit, RestingColumnAtHalfTheStepCreatesNoEnergy) {
  const auto run = test::runDeck("tests/decks/stability/hydrostatic_long_2d.toml",
                                 "known_hydrostatic_half_step", "--set simulation.dt=5e-4");
  const test::Csv steps = expectHealthy(run, 1e-8);
  const double l0 = 0.02, g = 9.81;
  const double allowance =
      test::integratorAllowance(test::maxOf(steps.column("dt")), std::sqrt(l0 / g));
  const Energies e = energiesOf(run);
  std::printf("resting column at dt/2: energy excess %.3g J/m, %.3g of the available %.3g J/m "
              "(allowance %.3g)\n",
              e.excess, e.excess / e.available, e.available, allowance);
  EXPECT_LT(e.excess, allowance * e.available);
}

// A tank at rest (issue 25's targets): after 1 s the largest speed of the second half second is
// well below sqrt(g l0) (the spec asks << sqrt(g l0); one tenth here), the mean bottom pressure
// within 1 % of rho g (H - z) and the profile's RMS error below 3 % of rho g H. Measured
// 2026-12-22: 2D 0.45 sqrt(g l0), 1.5 %, 3.3 %; 3D 0.92 sqrt(g l0), 1.9 %, 10.6 %.
void expectAtRest(const char* deck, int dim, const std::string& name) {
  const auto run = test::runDeck(deck, name);
  ASSERT_EQ(run.exit_code, 0) << test::logOf(run);
  const double H = 0.2;
  const FrameData last = readFrameHdf5(run.frames.back().string());
  const auto f = test::measureHydrostatic(run, dim, H, 0.2);
  const double root = std::sqrt(9.81 * last.l0);
  std::printf("%s, %dD tank at rest: max speed %.3f sqrt(g l0), bottom %.4f, RMS %.4f rho g H\n",
              name.c_str(), dim, f.max_speed / root, f.bottom_ratio, f.rms_error);
  EXPECT_LT(f.max_speed, 0.1 * root);
  EXPECT_NEAR(f.bottom_ratio, 1.0, 0.01);
  EXPECT_LT(f.rms_error, 0.03);
}

TEST(KnownLimit, HydrostaticTank2DStaysAtRest) {
  expectAtRest("inputs/hydrostatic_2d.toml", 2, "known_at_rest_2d");
}
TEST(KnownLimit, HydrostaticTank3DStaysAtRest) {
  expectAtRest("inputs/hydrostatic_3d.toml", 3, "known_at_rest_3d");
}
// The same tank with the quiet settings (inputs/hydrostatic_3d_quiet.toml). Measured 2026-12-23
// over 0.5-1 s of a 2 s run (docs/validation-core.md): 0.199 sqrt(g l0), bottom -4.6 % (the free
// surface's P = 0 at the top layer puts l0/2 of head less on the bottom: (l0/2) / (H - l0/2) = 5.3
// %), RMS 6.3 %.
TEST(KnownLimit, HydrostaticTank3DWithTheQuietSettingsStaysAtRest) {
  expectAtRest("inputs/hydrostatic_3d_quiet.toml", 3, "known_at_rest_3d_quiet");
}
// The stability suite's quiet 10 s column (tests/decks/stability/hydrostatic_long_2d.toml; its
// stability test asserts only that the noise does not grow), over its last 5 s. Measured
// 2026-12-22: 0.12 sqrt(g l0) over 2-10 s, RMS 0.056-0.061 rho g H.
TEST(KnownLimit, LongRestingColumnMeetsTheTargets) {
  expectAtRest("tests/decks/stability/hydrostatic_long_2d.toml", 2, "known_at_rest_long_2d");
}

// The Lobovsky et al. (2014) impact peak at P1 (3 mm above the floor), H = 300 mm, 2D at the
// shipped l0 = 5 mm: the per-run peaks of the 100 repeated runs have their median at 3.12 rho g H
// and 95 % of them between 2.56 and 4.46 (91.44, 75.06 and 130.98 mbar, "Table 2", as two
// secondary sources quote it: docs/data/lobovsky2014_reference.md section 3, not yet checked
// against the paper). The weakly compressible wall pressure of MPS spikes far above it (6.9 at
// this resolution, docs/validation.md): a peak one of the experiment's runs could have is the
// target.
TEST(KnownLimit, LobovskyImpactPeakWithinTheMeasuredScatter) {
  const auto run = test::runDeck("inputs/lobovsky_2d_h300.toml", "known_lobovsky");
  ASSERT_EQ(run.exit_code, 0) << test::logOf(run);
  const auto p1 = test::lobovsky::simulated(run.directory / "P1.csv");
  double peak = 0.0;
  for (double p : p1.p)
    peak = std::max(peak, p);
  std::printf("lobovsky: P1 peak %.2f rho g H (measured per-run peaks 2.56 to 4.46)\n", peak);
  EXPECT_GE(peak, 2.56);
  EXPECT_LE(peak, 4.46);
}

// The Lobovsky figures the shipped 2D deck misses (docs/validation.md): P2's load after the impact
// (0.847 against 0.538-0.786), P4's impact (t* 2.850, measured 2.983-3.599) and load (0.409
// against 0.520-0.809), and the impacts at P2 and P3, inside the band with OpenMP (2.480, 2.546)
// but not on one H100 (P3 at 2.607 against 2.513-2.564; P2 2.491, just inside): the jet that
// hits them moves with round-off by the experiment's scatter. The bands:
// regression/lobovsky_figures.hpp.
TEST(KnownLimit, LobovskyUpperSensorsWithinTheMeasuredScatter) {
  using test::lobovsky::Figure;
  test::lobovsky::expectWithinScatter("known_lobovsky_sensors", {{2, Figure::Impact},
                                                                 {3, Figure::Impact},
                                                                 {2, Figure::LoadAfterImpact},
                                                                 {4, Figure::Impact},
                                                                 {4, Figure::LoadAfterImpact}});
}

// Kondo's pair potential on the mode-2 drop (inputs/analytic/oscillating_drop_3d.toml, R/l0 = 10,
// mu = 0.05 Pa s, dt capped at the potential's limit 3.2e-4 s): the period within issue 25's 5 %
// of Rayleigh's, damped (omega^2 = 8 sigma/(rho R^3), Lamb's gamma = 5 nu/R^2), over at least
// five half-periods. Measured 2026-12-22: +12.1 % over 3 half-periods of 0.066-0.128 s (the
// lattice's relaxation swamps the mode); with gradient_reference = "pair" it holds its
// deformation like a solid (docs/models.md).
TEST(KnownLimit, KondoOscillatingDropPeriod3D) {
  const double R = 0.008, mu = 0.05, sigma = 0.0728, rho = 1000.0;
  const auto o = test::modeTwoPeriod(
      "inputs/analytic/oscillating_drop_3d.toml", "known_kondo_oscillating_3d", 3,
      "--set 'effects.surface_tension={model=\"kondo2007\", sigma=0.0728, radius=3.1}'");
  const double gamma = 5.0 * mu / rho / (R * R);
  const double expected = 2.0 * M_PI / std::sqrt(8.0 * sigma / (rho * R * R * R) - gamma * gamma);
  std::printf("Kondo oscillating drop 3D: period %.4f s over %zu half-periods (Rayleigh, damped "
              "%.4f s, error %+.1f %%)\n",
              o.period, o.half_periods, expected, 100.0 * (o.period / expected - 1.0));
  EXPECT_GE(o.half_periods, 5u);
  EXPECT_NEAR(o.period, expected, 0.05 * expected);
}

} // namespace
