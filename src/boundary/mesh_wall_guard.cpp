#include "mpsk/boundary/mesh_wall_guard.hpp"

#include "mpsk/scene/stl_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

namespace mpsk {

LatticeField meshDistance(const Deck& deck) {
  const double l0 = deck.l0;
  std::vector<TriangleMesh> meshes;
  int layers = 0;
  for (const WallMeshShape& w : deck.wall_meshes) {
    meshes.push_back(readStl(w.mesh, w.name));
    layers = std::max(layers, w.wall_layers + w.dummy_layers);
  }
  const double band = (layers + 2) * l0; // the walls' reach and a layer each side to interpolate
  // Each wall's nearest-facet distance at the lattice points within the band, keyed (k, j, i),
  // and the side each point lies on.
  std::vector<std::map<std::array<long, 3>, double>> near;
  std::vector<MeshInterior> sides;
  std::vector<std::array<long, 3>> points;
  for (const TriangleMesh& m : meshes) {
    sides.emplace_back(m, l0, layers + 3);
    near.push_back(latticeDistances(m, l0, band));
    for (const auto& [key, dist] : near.back())
      points.push_back({key[2], key[1], key[0]});
  }
  // Every point of a block takes the smallest of the walls' distances (the union of their
  // solids), a wall farther than the band counting as the band.
  return makeLatticeField(l0, 1, points, [&](long i, long j, long k, double* out) {
    double phi = band;
    for (std::size_t w = 0; w < meshes.size(); ++w) {
      const auto it = near[w].find({k, j, i});
      const double dist = it == near[w].end() ? band : it->second;
      const bool solid = sides[w].inside(i, j, k) == deck.wall_meshes[w].solid_inside;
      phi = std::min(phi, solid ? -dist : dist);
    }
    out[0] = phi;
  });
}

template <int Dim>
MeshWallGuard<Dim>::MeshWallGuard(const Deck& deck, double restitution)
    : _phi(meshDistance(deck)), _restitution(restitution) {}

template <int Dim> int MeshWallGuard<Dim>::apply(Particles<Dim>& p) {
  if constexpr (Dim != 3) {
    return 0; // STL walls are 3D
  } else {
    auto x = p.position;
    auto u = p.velocity;
    auto type = p.type;
    const LatticeField phi = _phi;
    const double e = _restitution, l0 = _phi.l0;
    const int owned = p.owned;
    int moved = 0;
    Kokkos::parallel_reduce(
        "mpsk::MeshWallGuard::apply", Kokkos::RangePolicy<ExecSpace>(0, p.count),
        KOKKOS_LAMBDA(int i, int& acc) {
          if (type(i) != Fluid)
            return;
          // Up to two Newton steps onto the surface: the distance is linear on a face.
          bool inside = false;
          double n[3] = {0.0, 0.0, 0.0};
          for (int iter = 0; iter < 2; ++iter) {
            double s[3], f[3];
            long c[3];
            for (int d = 0; d < 3; ++d) {
              s[d] = x(i, d) / l0 - 0.5;
              c[d] = long(math::floor(s[d]));
              f[d] = s[d] - c[d];
            }
            double v[8];
            for (int q = 0; q < 8; ++q) {
              const double* at =
                  phi.at(c[0] + (q & 1), c[1] + ((q >> 1) & 1), c[2] + ((q >> 2) & 1));
              if (!at)
                return; // far from every wall
              v[q] = *at;
            }
            double value = 0.0, g[3] = {0.0, 0.0, 0.0};
            for (int q = 0; q < 8; ++q) {
              double w = 1.0, dw[3] = {1.0, 1.0, 1.0};
              for (int d = 0; d < 3; ++d) {
                const bool up = (q >> d) & 1;
                const double wd = up ? f[d] : 1.0 - f[d], dd = (up ? 1.0 : -1.0) / l0;
                w *= wd;
                for (int e2 = 0; e2 < 3; ++e2)
                  dw[e2] *= e2 == d ? dd : wd;
              }
              value += w * v[q];
              for (int d = 0; d < 3; ++d)
                g[d] += dw[d] * v[q];
            }
            if (value >= 0.0)
              break;
            const double g2 = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
            if (g2 < 0.25)
              break; // deeper than the band: no way out known here
            for (int d = 0; d < 3; ++d) {
              x(i, d) -= value * g[d] / g2;
              n[d] = g[d] / math::sqrt(g2);
            }
            inside = true;
          }
          if (!inside)
            return;
          const double un = u(i, 0) * n[0] + u(i, 1) * n[1] + u(i, 2) * n[2];
          if (un < 0.0)
            for (int d = 0; d < 3; ++d)
              u(i, d) -= (1.0 + e) * un * n[d];
          acc += i < owned ? 1 : 0;
        },
        moved);
    return moved;
  }
}

template class MeshWallGuard<2>;
template class MeshWallGuard<3>;

} // namespace mpsk
