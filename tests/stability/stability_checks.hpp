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

inline double maxOf(const std::vector<double>& v) {
  return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end());
}

} // namespace mpsk::test
