#include "mpsk/scene/lattice_field.hpp"

#include <algorithm>

namespace mpsk {

LatticeField makeLatticeField(double l0, int components,
                              const std::vector<std::array<long, 3>>& points,
                              const std::function<void(long, long, long, double*)>& value) {
  LatticeField f;
  f.l0 = l0;
  f.components = components;
  if (points.empty()) {
    f.index = Kokkos::View<int***, MemSpace>("mpsk::LatticeField::index", 1, 1, 1);
    f.values = Kokkos::View<double**, Kokkos::LayoutRight, MemSpace>("mpsk::LatticeField::values",
                                                                     1, components);
    Kokkos::deep_copy(f.index, -1);
    return f;
  }
  const int B = LatticeField::block;
  long hi[3];
  for (int d = 0; d < 3; ++d) {
    f.lo[d] = points.front()[d];
    hi[d] = points.front()[d];
    for (const auto& p : points) {
      f.lo[d] = std::min(f.lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
    f.blocks[d] = int((hi[d] - f.lo[d]) / B + 1);
  }
  std::vector<int> slot(std::size_t(f.blocks[0]) * f.blocks[1] * f.blocks[2], -1);
  auto blockOf = [&](const std::array<long, 3>& p) {
    return (std::size_t((p[2] - f.lo[2]) / B) * f.blocks[1] + std::size_t((p[1] - f.lo[1]) / B)) *
               f.blocks[0] +
           std::size_t((p[0] - f.lo[0]) / B);
  };
  int slots = 0;
  for (const auto& p : points)
    if (slot[blockOf(p)] < 0)
      slot[blockOf(p)] = slots++;
  f.index = Kokkos::View<int***, MemSpace>("mpsk::LatticeField::index", f.blocks[0], f.blocks[1],
                                           f.blocks[2]);
  f.values = Kokkos::View<double**, Kokkos::LayoutRight, MemSpace>("mpsk::LatticeField::values",
                                                                   slots, B * B * B * components);
  auto hindex = Kokkos::create_mirror_view(f.index);
  auto hvalues = Kokkos::create_mirror_view(f.values);
  for (int bz = 0; bz < f.blocks[2]; ++bz)
    for (int by = 0; by < f.blocks[1]; ++by)
      for (int bx = 0; bx < f.blocks[0]; ++bx) {
        const int s = slot[(std::size_t(bz) * f.blocks[1] + by) * f.blocks[0] + bx];
        hindex(bx, by, bz) = s;
        if (s < 0)
          continue;
        for (int c = 0; c < B; ++c)
          for (int b = 0; b < B; ++b)
            for (int a = 0; a < B; ++a)
              value(f.lo[0] + bx * B + a, f.lo[1] + by * B + b, f.lo[2] + bz * B + c,
                    &hvalues(s, ((c * B + b) * B + a) * components));
      }
  Kokkos::deep_copy(f.index, hindex);
  Kokkos::deep_copy(f.values, hvalues);
  return f;
}

} // namespace mpsk
