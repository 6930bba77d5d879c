#pragma once
// Particle sets on a square/cubic lattice for operator and solver tests.
#include "mpsk/core/particles.hpp"

#include <cmath>

namespace mpsk::test {

// A block of side^dim fluid particles at spacing l0, centred on the origin.
inline ParticleSeed latticeBlock(int dim, int side, double l0) {
  ParticleSeed s;
  s.dim = dim;
  const int kz = dim == 3 ? side : 1;
  const double c = 0.5 * (side - 1);
  for (int k = 0; k < kz; ++k)
    for (int j = 0; j < side; ++j)
      for (int i = 0; i < side; ++i) {
        const int idx[3] = {i, j, k};
        for (int d = 0; d < dim; ++d) {
          s.position.push_back((idx[d] - c) * l0);
          s.velocity.push_back(0.0);
        }
        s.type.push_back(0);
      }
  return s;
}

// Index of the particle closest to the origin.
inline int centreIndex(const ParticleSeed& s) {
  int best = 0;
  double best_r2 = 1e300;
  for (std::size_t p = 0; p < s.count(); ++p) {
    double r2 = 0.0;
    for (int d = 0; d < s.dim; ++d)
      r2 += s.position[p * s.dim + d] * s.position[p * s.dim + d];
    if (r2 < best_r2) {
      best_r2 = r2;
      best = static_cast<int>(p);
    }
  }
  return best;
}

template <int Dim> Box<Dim> boundingBox(const ParticleSeed& s, double margin) {
  Box<Dim> b;
  for (int d = 0; d < Dim; ++d) {
    b.lo[d] = 1e300;
    b.hi[d] = -1e300;
  }
  for (std::size_t p = 0; p < s.count(); ++p)
    for (int d = 0; d < Dim; ++d) {
      b.lo[d] = std::min(b.lo[d], s.position[p * Dim + d] - margin);
      b.hi[d] = std::max(b.hi[d], s.position[p * Dim + d] + margin);
    }
  return b;
}

} // namespace mpsk::test
