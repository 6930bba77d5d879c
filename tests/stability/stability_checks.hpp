#pragma once
// What every stability case checks of a run (tests/stability, tests/known_limits): a healthy end,
// and the mechanical energy from probes.csv.
#include "mpsk/core/particles.hpp"
#include "regression/run_mpsk.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mpsk::test {

struct Energies {
  double excess = 0.0;    // max_t E(t) - E(0), E = kinetic + potential (+ surface)
  double available = 0.0; // E(0) - min_t (potential + surface): what could become kinetic
  double max_kinetic = 0.0;
};

inline Energies energiesOf(const test::RunResult& run) {
  const Csv c = test::readCsv(run.directory / "probes.csv");
  const auto ke = c.column("kinetic_energy"), pe = c.column("potential_energy");
  std::vector<double> se(ke.size(), 0.0);
  if (c.has("surface_energy"))
    se = c.column("surface_energy");
  Energies e;
  if (ke.empty())
    return e;
  const double e0 = ke[0] + pe[0] + se[0];
  double min_stored = pe[0] + se[0];
  for (std::size_t k = 0; k < ke.size(); ++k) {
    e.excess = std::max(e.excess, ke[k] + pe[k] + se[k] - e0);
    min_stored = std::min(min_stored, pe[k] + se[k]);
    e.max_kinetic = std::max(e.max_kinetic, ke[k]);
  }
  e.available = e0 - min_stored;
  return e;
}

// Exit code 0, every PPE converged, the last frame finite; returns the per-step table.
inline Csv expectHealthy(const test::RunResult& run, double tolerance) {
  EXPECT_EQ(run.exit_code, 0) << test::logOf(run);
  const Csv steps = test::readCsv(run.directory / "timeseries.csv");
  EXPECT_FALSE(steps.rows.empty());
  const auto residual = steps.column("cg_relative_residual");
  for (std::size_t k = 0; k < residual.size(); ++k)
    if (!(residual[k] <= tolerance)) {
      ADD_FAILURE() << "step " << k << ": relative residual " << residual[k];
      break;
    }
  EXPECT_FALSE(run.frames.empty());
  if (!run.frames.empty()) {
    const FrameData last = readFrameHdf5(run.frames.back().string());
    bool finite = true;
    for (double v : last.position)
      finite = finite && std::isfinite(v);
    for (double v : last.velocity)
      finite = finite && std::isfinite(v);
    for (double v : last.pressure)
      finite = finite && std::isfinite(v);
    EXPECT_TRUE(finite);
  }
  return steps;
}

inline double minOf(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end());
}

// Cooker & Peregrine's pressure impulse (J. Fluid Mech. 297, 1995) at the foot of a wall hit at
// speed U by a block of height h and length L standing on a floor, free above and behind: the
// impulse P = rho U h c solves Laplace's equation with P = 0 on the free faces, dP/dn = rho U on
// the wall and 0 on the floor, c = (8 / pi^2) sum_{n odd} (-1)^((n-1)/2) tanh(n pi L / 2h) / n^2
// (0.7425, Catalan's constant x 8 / pi^2, for a long block). An incompressible step can stop the
// block at most once, so its largest pressure is at most P / dt.
inline double wallImpulseCoefficient(double length_over_height) {
  double c = 0.0;
  for (int n = 1; n < 2001; n += 2)
    c += (n % 4 == 1 ? 1.0 : -1.0) * std::tanh(n * M_PI * length_over_height / 2.0) / (n * n);
  return 8.0 / (M_PI * M_PI) * c;
}

// Wagner's contact line of a sphere of radius R entering a liquid at speed U: a = sqrt(3 R U t)
// on a rigid target (a liquid one yields, so a is at most this), its speed da/dt = (1/2) sqrt(3 R
// U / t) falling from infinity. A run resolves it from the earlier of one step (t = dt) and one
// lattice spacing (a = l0, t = l0^2 / (3 R U)): there the contact line is fastest, and with it
// the pressure it carries, 1/2 rho (da/dt)^2 = (3/8) rho U R / t, and the splash sheet it sheds at
// twice its speed (the jet of Wagner's theory), sqrt(3 R U / t).
struct WagnerImpact {
  double R, U, l0, dt; // dt: the run's shortest step
  double earliest() const { return std::min(dt, l0 * l0 / (3.0 * R * U)); }
  double pressure(double rho) const { return 3.0 / 8.0 * rho * U * R / earliest(); }
  double jetSpeed() const { return std::sqrt(3.0 * R * U / earliest()); }
};

// The energy the step may create. Viscosity, the pressure projection and inelastic collisions
// only remove mechanical energy; what the first-order (semi-implicit Euler) step adds is its
// truncation error, which for conservative forces stays bounded at O(dt / tau) of the energy in
// play (the scheme is symplectic: a modified energy within O(dt) of the true one is conserved),
// tau the fastest time scale of the flow. The allowance: the run's largest step over tau, of the
// energy available to the flow.
inline double integratorAllowance(double largest_dt, double tau) {
  return largest_dt / tau;
}

inline double maxOf(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

} // namespace mpsk::test
