#include "mpsk/boundary/wall_guard.hpp"

namespace mpsk {

template <int Dim>
WallGuard<Dim>::WallGuard(const std::vector<TankShape>& tanks, double l0, double restitution,
                          const std::array<bool, 3>& periodic)
    : _tanks("mpsk::WallGuard::tanks", tanks.size()), _count(static_cast<int>(tanks.size())),
      _restitution(restitution) {
  auto h = Kokkos::create_mirror_view(_tanks);
  for (int t = 0; t < _count; ++t) {
    const double thick = (tanks[t].wall_layers + tanks[t].dummy_layers) * l0;
    for (int d = 0; d < Dim; ++d) {
      h(t).inner_lo[d] = tanks[t].min[d];
      h(t).inner_hi[d] = tanks[t].max[d];
      h(t).outer_lo[d] = tanks[t].min[d] - thick;
      h(t).outer_hi[d] = tanks[t].max[d] + thick;
    }
    h(t).open_top = tanks[t].open_top;
    if (tanks[t].open_top)
      h(t).outer_hi[Dim - 1] = tanks[t].max[Dim - 1];
    for (int d = 0; d < Dim; ++d)
      if (periodic[d]) { // no wall across a periodic axis: every position is inside along it
        h(t).inner_lo[d] = h(t).outer_lo[d] = -1e300;
        h(t).inner_hi[d] = h(t).outer_hi[d] = 1e300;
      }
  }
  Kokkos::deep_copy(_tanks, h);
}

template <int Dim> int WallGuard<Dim>::apply(Particles<Dim>& p) {
  auto x = p.position;
  auto u = p.velocity;
  auto type = p.type;
  auto tanks = _tanks;
  const int ntanks = _count;
  const double e = _restitution;
  const int owned = p.owned;
  int moved = 0;
  Kokkos::parallel_reduce(
      "mpsk::WallGuard::apply", Kokkos::RangePolicy<ExecSpace>(0, p.count),
      KOKKOS_LAMBDA(int i, int& acc) {
        if (type(i) != Fluid)
          return;
        for (int t = 0; t < ntanks; ++t) {
          const TankBox<Dim>& b = tanks(t);
          bool in_outer = true, in_inner = true;
          for (int d = 0; d < Dim; ++d) {
            const double xi = x(i, d);
            in_outer = in_outer && xi > b.outer_lo[d] && xi < b.outer_hi[d];
            const bool open = b.open_top && d == Dim - 1;
            in_inner = in_inner && xi >= b.inner_lo[d] && (open || xi <= b.inner_hi[d]);
          }
          if (!in_outer || in_inner)
            continue;
          // Shortest way out: into the tank (every outside axis onto its inner face) or through
          // one outer face of the wall.
          double inward2 = 0.0;
          for (int d = 0; d < Dim; ++d) {
            const double lo = b.inner_lo[d] - x(i, d), hi = x(i, d) - b.inner_hi[d];
            const bool open = b.open_top && d == Dim - 1;
            if (lo > 0.0)
              inward2 += lo * lo;
            else if (!open && hi > 0.0)
              inward2 += hi * hi;
          }
          int best_axis = -1;
          double best_target = 0.0, best = math::sqrt(inward2);
          for (int d = 0; d < Dim; ++d) {
            const double to_lo = x(i, d) - b.outer_lo[d], to_hi = b.outer_hi[d] - x(i, d);
            if (to_lo < best) {
              best = to_lo;
              best_axis = d;
              best_target = b.outer_lo[d];
            }
            if (to_hi < best) {
              best = to_hi;
              best_axis = d;
              best_target = b.outer_hi[d];
            }
          }
          if (best_axis >= 0) {
            const double n = best_target > x(i, best_axis) ? 1.0 : -1.0; // way out
            x(i, best_axis) = best_target;
            if (u(i, best_axis) * n < 0.0)
              u(i, best_axis) *= -e;
          } else {
            for (int d = 0; d < Dim; ++d) {
              const bool open = b.open_top && d == Dim - 1;
              if (x(i, d) < b.inner_lo[d]) {
                x(i, d) = b.inner_lo[d];
                if (u(i, d) < 0.0)
                  u(i, d) *= -e;
              } else if (!open && x(i, d) > b.inner_hi[d]) {
                x(i, d) = b.inner_hi[d];
                if (u(i, d) > 0.0)
                  u(i, d) *= -e;
              }
            }
          }
          acc += i < owned ? 1 : 0;
        }
      },
      moved);
  return moved;
}

template <int Dim> void WallGuard<Dim>::faceDistance(const Particles<Dim>& p, Scalars out) const {
  auto x = p.position;
  auto type = p.type;
  auto tanks = _tanks;
  const int ntanks = _count;
  Kokkos::parallel_for(
      "mpsk::WallGuard::faceDistance", Kokkos::RangePolicy<ExecSpace>(0, p.count),
      KOKKOS_LAMBDA(int i) {
        double best = 1e300; // no tank face near: the viscous term keeps the wall at rest
        for (int t = 0; t < ntanks; ++t) {
          const TankBox<Dim>& b = tanks(t);
          bool in_inner = true, in_outer = true;
          double inside = best, outside2 = 0.0;
          for (int d = 0; d < Dim; ++d) {
            const bool open = b.open_top && d == Dim - 1;
            const double xi = x(i, d);
            in_inner = in_inner && xi >= b.inner_lo[d] && (open || xi <= b.inner_hi[d]);
            in_outer = in_outer && xi > b.outer_lo[d] && xi < b.outer_hi[d];
            inside = math::min(inside, xi - b.inner_lo[d]);
            if (!open)
              inside = math::min(inside, b.inner_hi[d] - xi);
            const double below = b.inner_lo[d] - xi, above = open ? 0.0 : xi - b.inner_hi[d];
            const double gap = math::max(0.0, math::max(below, above));
            outside2 += gap * gap;
          }
          if (type(i) == Fluid && in_inner)
            best = math::min(best, inside);
          else if (type(i) != Fluid && in_outer && !in_inner)
            best = math::min(best, math::sqrt(outside2));
        }
        out(i) = best;
      });
}

template class WallGuard<2>;
template class WallGuard<3>;

} // namespace mpsk
