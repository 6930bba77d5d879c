// [[probes.force]] at run time: the pressure force on a tank face, each wall particle of the face's
// first layer carrying its pressure over its share l0^(dim-1) of the face (2D: N per m of depth),
// or on an STL wall, each particle of its first layer carrying its pressure over the vector area
// of the facets it lies behind (a vector force).
#include "mpsk/probes/sensor_probe.hpp"
#include "mpsk/scene/lattice_field.hpp"
#include "mpsk/scene/stl_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace mpsk {

namespace detail {

template <int Dim> class FaceForce final : public SensorProbe<Dim> {
public:
  FaceForce(const Deck& d, const SensorSettings& s)
      : SensorProbe<Dim>(s), _layer{s.axis, s.face, (*s.normal)[s.axis], d.l0}, _l0(d.l0) {}
  std::vector<std::string> columns() const override { return {"force", "wall_particles"}; }
  // Along the face's normal out of the fluid: positive when the fluid pushes on the wall.
  std::vector<double> row(const Simulation<Dim>& sim) override {
    const Particles<Dim>& p = sim.particles();
    auto x = p.position;
    auto pressure = p.pressure;
    auto type = p.type;
    const FaceLayer layer = _layer;
    Vec<Dim> lo = Vec<Dim>::zero(), hi = Vec<Dim>::zero();
    for (int d = 0; d < Dim; ++d) {
      lo[d] = this->_s.region[0][d];
      hi[d] = this->_s.region[1][d];
    }
    const Sums<2> s = this->template reduce<2>(
        sim, "mpsk::ForceProbe::face", KOKKOS_LAMBDA(int i, Sums<2>& a) {
          if (!layer.holds(type(i), x(i, layer.axis)))
            return;
          for (int d = 0; d < Dim; ++d)
            if (d != layer.axis && (x(i, d) < lo[d] || x(i, d) > hi[d]))
              return;
          a.v[0] += pressure(i);
          a.v[1] += 1.0;
        });
    double area = 1.0;
    for (int d = 0; d + 1 < Dim; ++d)
      area *= _l0;
    return {s.v[0] * area, s.v[1]};
  }

private:
  FaceLayer _layer;
  double _l0;
};

// The area vectors of an STL wall's first layer: each lattice point on the solid's side within l0
// behind a facet, whose projection falls on the facet, takes the facet's normal into the fluid
// times l0^2 (a point behind two faces, along an edge, takes both: each face keeps its whole
// area). Only points inside the sensor's box.
LatticeField wallAreas(const Deck& d, const SensorSettings& s) {
  const WallMeshShape& w = d.wall_meshes[s.wall];
  const TriangleMesh mesh = readStl(w.mesh, w.name);
  const double l0 = d.l0;
  const MeshInterior side(mesh, l0, 2);
  std::map<std::array<long, 3>, Vec3> area;
  for (const auto& t : mesh.triangles) {
    const Vec3 e1{t[1][0] - t[0][0], t[1][1] - t[0][1], t[1][2] - t[0][2]},
        e2{t[2][0] - t[0][0], t[2][1] - t[0][1], t[2][2] - t[0][2]};
    Vec3 n{e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
           e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (len == 0.0)
      continue;
    const Vec3 c{(t[0][0] + t[1][0] + t[2][0]) / 3, (t[0][1] + t[1][1] + t[2][1]) / 3,
                 (t[0][2] + t[1][2] + t[2][2]) / 3};
    for (int k = 0; k < 3; ++k)
      n[k] /= len;
    const double probe = 1e-3 * l0; // which side of the facet is the fluid's
    if (insideMesh(mesh, {c[0] + probe * n[0], c[1] + probe * n[1], c[2] + probe * n[2]}) ==
        w.solid_inside)
      for (int k = 0; k < 3; ++k)
        n[k] = -n[k];
    long a[3], z[3];
    for (int k = 0; k < 3; ++k) {
      a[k] = long(std::floor((std::min({t[0][k], t[1][k], t[2][k]}) - l0) / l0 - 0.5));
      z[k] = long(std::ceil((std::max({t[0][k], t[1][k], t[2][k]}) + l0) / l0 - 0.5));
    }
    // Projections moved off the facets' edges by irrational fractions of l0 (a lattice point's
    // projection on a face's diagonal would belong to both of its triangles, or to neither).
    const double dy = 1.2345678e-7 * l0, dz = 2.7182818e-7 * l0, dx = 3.1415926e-7 * l0;
    for (long kk = a[2]; kk <= z[2]; ++kk)
      for (long j = a[1]; j <= z[1]; ++j)
        for (long i = a[0]; i <= z[0]; ++i) {
          const Vec3 x{(i + 0.5) * l0, (j + 0.5) * l0, (kk + 0.5) * l0};
          bool in_box = true;
          for (int k = 0; k < 3; ++k)
            in_box = in_box && x[k] >= s.region[0][k] && x[k] <= s.region[1][k];
          const double depth =
              -((x[0] - t[0][0]) * n[0] + (x[1] - t[0][1]) * n[1] + (x[2] - t[0][2]) * n[2]);
          if (!in_box || depth <= 0.0 || depth > l0 * (1.0 + 1e-9) ||
              side.inside(i, j, kk) != w.solid_inside)
            continue;
          const Vec3 q{x[0] + depth * n[0] + dx - t[0][0], x[1] + depth * n[1] + dy - t[0][1],
                       x[2] + depth * n[2] + dz - t[0][2]};
          // Barycentric coordinates of q in the facet (least squares in its plane).
          const double d11 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2],
                       d12 = e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2],
                       d22 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2],
                       q1 = q[0] * e1[0] + q[1] * e1[1] + q[2] * e1[2],
                       q2 = q[0] * e2[0] + q[1] * e2[1] + q[2] * e2[2];
          const double det = d11 * d22 - d12 * d12;
          const double u = (d22 * q1 - d12 * q2) / det, v = (d11 * q2 - d12 * q1) / det;
          if (u < 0.0 || v < 0.0 || u + v > 1.0)
            continue;
          Vec3& A = area[{i, j, kk}];
          for (int k = 0; k < 3; ++k)
            A[k] += n[k] * l0 * l0;
        }
  }
  std::vector<std::array<long, 3>> points;
  for (const auto& [p, A] : area)
    points.push_back(p);
  return makeLatticeField(l0, 3, points, [&](long i, long j, long k, double* out) {
    const auto it = area.find({i, j, k});
    for (int c = 0; c < 3; ++c)
      out[c] = it == area.end() ? 0.0 : it->second[c];
  });
}

// The force on an STL wall: minus the sum of its first layer's pressures times their area
// vectors (the normals point into the fluid, the fluid pushes the other way). Wall particles
// stay on their lattice points, so a particle's point is its position's lattice index.
class WallForce final : public SensorProbe<3> {
public:
  WallForce(const Deck& d, const SensorSettings& s) : SensorProbe<3>(s), _area(wallAreas(d, s)) {}
  std::vector<std::string> columns() const override {
    return {"force_x", "force_y", "force_z", "wall_particles"};
  }
  std::vector<double> row(const Simulation<3>& sim) override {
    const Particles<3>& p = sim.particles();
    auto x = p.position;
    auto pressure = p.pressure;
    auto type = p.type;
    const LatticeField area = _area;
    const double l0 = _area.l0;
    const Sums<4> s = this->template reduce<4>(
        sim, "mpsk::ForceProbe::wall", KOKKOS_LAMBDA(int i, Sums<4>& a) {
          if (type(i) != Wall)
            return;
          const double* A =
              area.at(long(math::floor(x(i, 0) / l0)), long(math::floor(x(i, 1) / l0)),
                      long(math::floor(x(i, 2) / l0)));
          if (!A || (A[0] == 0.0 && A[1] == 0.0 && A[2] == 0.0))
            return;
          for (int d = 0; d < 3; ++d)
            a.v[d] -= pressure(i) * A[d];
          a.v[3] += 1.0;
        });
    return {s.v[0], s.v[1], s.v[2], s.v[3]};
  }

private:
  LatticeField _area;
};

} // namespace detail

template <int Dim> std::vector<std::unique_ptr<Probe<Dim>>> makeForceProbes(const Deck& d) {
  std::vector<std::unique_ptr<Probe<Dim>>> made;
  for (const SensorSettings& s : d.sensors)
    if (s.kind == SensorSettings::Kind::Force) {
      if constexpr (Dim == 3)
        if (s.wall >= 0) {
          made.push_back(std::make_unique<detail::WallForce>(d, s));
          continue;
        }
      made.push_back(std::make_unique<detail::FaceForce<Dim>>(d, s));
    }
  return made;
}

template std::vector<std::unique_ptr<Probe<2>>> makeForceProbes<2>(const Deck&);
template std::vector<std::unique_ptr<Probe<3>>> makeForceProbes<3>(const Deck&);

} // namespace mpsk
