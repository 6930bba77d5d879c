#include "mpsk/probes.hpp"

#include "mpsk/deck_parser.hpp"
#include "mpsk/weight.hpp"

#include <cmath>
#include <limits>

namespace mpsk {

double craterSurfaceLevel(const Deck& deck) {
  if (deck.crater && deck.crater->surface_level)
    return *deck.crater->surface_level;
  const int up = deck.dim - 1;
  double level = -std::numeric_limits<double>::infinity();
  for (const auto& s : deck.fluids) {
    if (s.kind != FluidShape::Kind::Box)
      continue;
    bool under = true;
    for (int d = 0; d < up; ++d)
      under = under && deck.crater->axis[d] >= s.min[d] && deck.crater->axis[d] <= s.max[d];
    if (under)
      level = std::max(level, s.max[up] - 0.5 * deck.l0);
  }
  if (!std::isfinite(level))
    throw DeckError(deck.source + ": probes.crater: no fluid box lies under the axis: expected "
                                  "probes.crater.surface_level or a pool under the axis");
  return level;
}

template <int Dim>
CraterProbe<Dim>::CraterProbe(const CraterProbeSettings& s, double level, double re_nd, double l0)
    : _s(s), _level(level), _re(re_nd * l0), _l0(l0) {}

template <int Dim>
CraterSample CraterProbe<Dim>::sample(const Particles<Dim>& p, const NeighbourList& nl) const {
  auto x = p.position;
  const Periodic<Dim> per = p.periodic;
  auto type = p.type;
  auto surface = p.free_surface;
  auto off = nl.offsets;
  auto nb = nl.indices;
  const Weight w(_re, _l0);
  const double r2max = _s.radius * _s.radius;
  Vec<Dim> axis = Vec<Dim>::zero();
  for (int d = 0; d < Dim - 1; ++d)
    axis[d] = _s.axis[d];
  double z_min = std::numeric_limits<double>::infinity();
  // Upward-facing surface only: a misflagged bulk particle or the underside of a falling drop
  // is not the crater floor.
  Kokkos::parallel_reduce(
      "mpsk::CraterProbe::lowestSurface", Kokkos::RangePolicy<ExecSpace>(0, p.count),
      KOKKOS_LAMBDA(int i, double& zmin) {
        if (type(i) != Fluid || !surface(i))
          return;
        double h2 = 0.0;
        for (int d = 0; d < Dim - 1; ++d)
          h2 += (x(i, d) - axis[d]) * (x(i, d) - axis[d]);
        if (h2 > r2max)
          return;
        Vec<Dim> normal = Vec<Dim>::zero();
        bool near_wall = false, covered = false;
        for (int k = off(i); k < off(i + 1); ++k) {
          const int j = nb(k);
          const Vec<Dim> r = separation<Dim>(x, i, j, per);
          const double dist = math::sqrt(r.norm2());
          const double wij = w(dist);
          near_wall = near_wall || (type(j) != Fluid && wij > 0.0);
          // Fluid within re and 30 degrees of the vertical above: i borders a void in the liquid
          // (a loose cluster of drop particles), not the air of the crater.
          covered = covered || (type(j) == Fluid && wij > 0.0 && r[Dim - 1] > 0.87 * dist);
          normal += r * (-wij / dist);
        }
        // Fluid squeezed against the tank floor reads as surface (low n), but is no crater floor.
        if (near_wall || covered)
          return;
        const double nn = math::sqrt(normal.norm2());
        if (!(nn > 0.0) || normal[Dim - 1] < 0.5 * nn)
          return;
        zmin = math::min(zmin, x(i, Dim - 1));
      },
      Kokkos::Min<double>(z_min));
  CraterSample s;
  s.found = std::isfinite(z_min);
  s.z_min = z_min;
  s.depth = s.found ? _level - z_min : std::numeric_limits<double>::quiet_NaN();
  return s;
}

template class CraterProbe<2>;
template class CraterProbe<3>;

} // namespace mpsk
