#include "mpsk/stepping/failure_report.hpp"

#include <Kokkos_Core.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>
#include <vector>

namespace mpsk {

std::string describePoint(double x, double y, double z, int dim) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << x << ", " << y;
  if (dim == 3)
    s << ", " << z;
  s << ")";
  return s.str();
}

template <int Dim>
std::string describeNeighbourhood(const Particles<Dim>& p, const NeighbourList& nl, int i,
                                  double l0, double n0) {
  const auto hx = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.position);
  const auto hu = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.velocity);
  const auto hp = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.pressure);
  const auto hn = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.number_density);
  const auto ht = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.type);
  const auto hs = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), p.free_surface);
  const auto off = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nl.offsets);
  const auto nb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), nl.indices);
  static const char* const kind[] = {"fluid", "wall", "dummy"};
  auto distance2 = [&](int j) { return separation<Dim>(hx, i, j, p.periodic).norm2(); };
  auto line = [&](std::ostringstream& s, int j) {
    const double r2 = distance2(j);
    double u2 = 0.0;
    for (int d = 0; d < Dim; ++d)
      u2 += hu(j, d) * hu(j, d);
    s << "  " << j << " " << kind[ht(j) % 3] << " at "
      << describePoint(hx(j, 0), hx(j, 1), Dim == 3 ? hx(j, Dim - 1) : 0.0, Dim)
      << ", r = " << std::sqrt(r2) / l0 << " l0, speed " << std::sqrt(u2) << " m/s, p " << hp(j)
      << " Pa, n/n0 " << hn(j) / n0 << (hs(j) ? ", free surface" : "") << "\n";
  };
  std::ostringstream s;
  s.precision(6);
  s << "particle:\n";
  line(s, i);
  const bool listed = i < nl.particles;
  std::vector<std::pair<double, int>> near;
  if (listed)
    for (int k = off(i); k < off(i + 1); ++k) {
      const int j = nb(k);
      if (j >= p.count)
        continue;
      const double r2 = distance2(j);
      near.push_back({std::isfinite(r2) ? r2 : std::numeric_limits<double>::max(), j});
    }
  std::sort(near.begin(), near.end());
  int fluid = 0, wall = 0, non_finite = 0;
  for (const auto& [r2, j] : near) {
    fluid += ht(j) == Fluid;
    wall += ht(j) != Fluid;
    bool ok = std::isfinite(hp(j));
    for (int d = 0; d < Dim; ++d)
      ok = ok && std::isfinite(hx(j, d)) && std::isfinite(hu(j, d));
    non_finite += !ok;
  }
  s << near.size() << " neighbours at the start of the step (" << fluid << " fluid, " << wall
    << " wall or dummy, " << non_finite << " non-finite); the nearest:\n";
  for (std::size_t k = 0; k < std::min<std::size_t>(near.size(), 8); ++k)
    line(s, near[k].second);
  return s.str();
}

template std::string describeNeighbourhood<2>(const Particles<2>&, const NeighbourList&, int,
                                              double, double);
template std::string describeNeighbourhood<3>(const Particles<3>&, const NeighbourList&, int,
                                              double, double);

} // namespace mpsk
