#pragma once
// A hydrostatic tank's figures after a run: p against rho g (H - z) over the frames of the second
// half of the run (as a pressure gauge would average), the largest speed, escaped particles.
#include "regression/run_mpsk.hpp"

#include <algorithm>
#include <cmath>

namespace mpsk::test {

struct HydrostaticFigures {
  double bottom_ratio = 0.0; // mean pressure of the lowest fluid layer over rho g (H - z)
  double rms_error = 0.0;    // RMS of p - rho g (H - z) over all fluid, relative to rho g H
  double max_speed = 0.0;
  int escaped = 0;
};

inline HydrostaticFigures measureHydrostatic(const test::RunResult& run, int dim, double H,
                                             double width) {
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

} // namespace mpsk::test
