// STL geometry through ADMesh (Debian's libadmesh): reading, the closed-surface check, and the
// lattice queries the scene builder asks. Host-only.
#include "mpsk/scene/stl_mesh.hpp"

#include "mpsk/config/deck_error.hpp"

#include <admesh/stl.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace mpsk {

TriangleMesh readStl(const MeshSource& m, const std::string& key) {
  const std::string where = key + ".file = \"" + m.path + "\": ";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(m.path, ec))
    throw DeckError(where + "no such file: expected an STL file (ASCII or binary)");
  stl_file stl{};
  std::string path = m.path;
  stl_open(&stl, path.data());
  if (stl_get_error(&stl) || stl.stats.number_of_facets <= 0) {
    stl_close(&stl);
    throw DeckError(where + "not a readable STL file with facets: expected an ASCII or binary STL");
  }
  stl_check_facets_exact(&stl); // neighbours by shared edges, exactly
  const int facets = stl.stats.number_of_facets, closed = stl.stats.connected_facets_3_edge;
  TriangleMesh mesh;
  mesh.path = m.path;
  mesh.lo = {1e300, 1e300, 1e300};
  mesh.hi = {-1e300, -1e300, -1e300};
  for (int f = 0; f < facets; ++f) {
    std::array<Vec3, 3> t;
    for (int v = 0; v < 3; ++v) {
      const stl_vertex& p = stl.facet_start[f].vertex[v];
      t[v] = {m.scale * p.x + m.translate[0], m.scale * p.y + m.translate[1],
              m.scale * p.z + m.translate[2]};
      for (int d = 0; d < 3; ++d) {
        mesh.lo[d] = std::min(mesh.lo[d], t[v][d]);
        mesh.hi[d] = std::max(mesh.hi[d], t[v][d]);
      }
    }
    mesh.triangles.push_back(t);
  }
  stl_close(&stl);
  if (closed != facets)
    throw DeckError(where + "the surface is open: " + std::to_string(facets - closed) + " of " +
                    std::to_string(facets) +
                    " facets have an edge no other facet shares: expected a closed (watertight) "
                    "surface, whose inside is defined");
  return mesh;
}

namespace {

// Irrational fractions of l0 that move the rays off the lattice planes a mesh's vertices and
// edges usually lie on, so that no ray grazes an edge (which would count a crossing twice).
constexpr double ray_dy = 1.2345678e-7, ray_dz = 2.7182818e-7;

// Where the ray along +x through (y, z) crosses triangle t (barycentric coordinates of (y, z) in
// its projection on the yz plane), or false where it misses it or runs along it (edge-on).
bool rayCrossing(const std::array<Vec3, 3>& t, double y, double z, double& x) {
  const double ay = t[0][1], az = t[0][2];
  const double by = t[1][1] - ay, bz = t[1][2] - az, cy = t[2][1] - ay, cz = t[2][2] - az;
  const double det = by * cz - bz * cy;
  if (det == 0.0)
    return false;
  const double u = ((y - ay) * cz - (z - az) * cy) / det;
  const double v = (by * (z - az) - bz * (y - ay)) / det;
  if (u < 0.0 || v < 0.0 || u + v > 1.0)
    return false;
  x = t[0][0] + u * (t[1][0] - t[0][0]) + v * (t[2][0] - t[0][0]);
  return true;
}

} // namespace

MeshInterior::MeshInterior(const TriangleMesh& mesh, double l0, int grow) : _l0(l0) {
  for (int d = 0; d < 3; ++d) {
    _lo[d] = long(std::floor(mesh.lo[d] / l0 - 0.5)) - grow;
    _hi[d] = long(std::ceil(mesh.hi[d] / l0 - 0.5)) + grow + 1;
  }
  const long ny = _hi[1] - _lo[1], nz = _hi[2] - _lo[2];
  _crossings.assign(std::size_t(ny * nz), {});
  for (const auto& t : mesh.triangles) {
    const double ylo = std::min({t[0][1], t[1][1], t[2][1]}),
                 yhi = std::max({t[0][1], t[1][1], t[2][1]});
    const double zlo = std::min({t[0][2], t[1][2], t[2][2]}),
                 zhi = std::max({t[0][2], t[1][2], t[2][2]});
    for (long k = std::max(_lo[2], long(std::floor(zlo / l0 - 0.5)));
         k <= std::min(_hi[2] - 1, long(std::ceil(zhi / l0 - 0.5))); ++k)
      for (long j = std::max(_lo[1], long(std::floor(ylo / l0 - 0.5)));
           j <= std::min(_hi[1] - 1, long(std::ceil(yhi / l0 - 0.5))); ++j) {
        double x;
        if (rayCrossing(t, (j + 0.5 + ray_dy) * l0, (k + 0.5 + ray_dz) * l0, x))
          _crossings[std::size_t((k - _lo[2]) * ny + (j - _lo[1]))].push_back(x);
      }
  }
  for (auto& c : _crossings)
    std::sort(c.begin(), c.end());
}

bool MeshInterior::inside(long i, long j, long k) const {
  if (j < _lo[1] || j >= _hi[1] || k < _lo[2] || k >= _hi[2])
    return false;
  const auto& c = _crossings[std::size_t((k - _lo[2]) * (_hi[1] - _lo[1]) + (j - _lo[1]))];
  const double x = (i + 0.5) * _l0;
  // Inside when an odd number of crossings lie before x along the ray.
  return (std::lower_bound(c.begin(), c.end(), x) - c.begin()) % 2 == 1;
}

bool insideMesh(const TriangleMesh& mesh, const Vec3& p) {
  for (int d = 0; d < 3; ++d)
    if (p[d] < mesh.lo[d] || p[d] > mesh.hi[d])
      return false;
  // A ray along +x, moved off p by irrational fractions of the mesh's size (off its edges).
  const double y = p[1] + ray_dy * (mesh.hi[1] - mesh.lo[1]),
               z = p[2] + ray_dz * (mesh.hi[2] - mesh.lo[2]);
  int crossings = 0;
  for (const auto& t : mesh.triangles) {
    double x;
    crossings += rayCrossing(t, y, z, x) && x > p[0];
  }
  return crossings % 2 == 1;
}

std::map<std::array<long, 3>, double> latticeDistances(const TriangleMesh& mesh, double l0,
                                                       double band) {
  std::map<std::array<long, 3>, double> near;
  for (const auto& t : mesh.triangles) {
    long a[3], z[3];
    for (int d = 0; d < 3; ++d) {
      a[d] = long(std::floor((std::min({t[0][d], t[1][d], t[2][d]}) - band) / l0 - 0.5));
      z[d] = long(std::ceil((std::max({t[0][d], t[1][d], t[2][d]}) + band) / l0 - 0.5));
    }
    for (long k = a[2]; k <= z[2]; ++k)
      for (long j = a[1]; j <= z[1]; ++j)
        for (long i = a[0]; i <= z[0]; ++i) {
          const double dist =
              distanceToTriangle({(i + 0.5) * l0, (j + 0.5) * l0, (k + 0.5) * l0}, t);
          if (dist > band)
            continue;
          auto [it, fresh] = near.emplace(std::array<long, 3>{k, j, i}, dist);
          if (!fresh)
            it->second = std::min(it->second, dist);
        }
  }
  return near;
}

// Ericson, Real-Time Collision Detection, 5.1.5: the closest point of a triangle.
double distanceToTriangle(const Vec3& p, const std::array<Vec3, 3>& t) {
  auto sub = [](const Vec3& a, const Vec3& b) {
    return Vec3{a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  };
  auto dot = [](const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  auto at = [&](const Vec3& o, const Vec3& e1, double s, const Vec3& e2, double r) {
    return Vec3{o[0] + s * e1[0] + r * e2[0], o[1] + s * e1[1] + r * e2[1],
                o[2] + s * e1[2] + r * e2[2]};
  };
  const Vec3 &a = t[0], &b = t[1], &c = t[2];
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  Vec3 q;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  const double vc = d1 * d4 - d3 * d2, vb = d5 * d2 - d1 * d6, va = d3 * d6 - d5 * d4;
  if (d1 <= 0 && d2 <= 0)
    q = a;
  else if (d3 >= 0 && d4 <= d3)
    q = b;
  else if (vc <= 0 && d1 >= 0 && d3 <= 0)
    q = at(a, ab, d1 / (d1 - d3), ac, 0.0);
  else if (d6 >= 0 && d5 <= d6)
    q = c;
  else if (vb <= 0 && d2 >= 0 && d6 <= 0)
    q = at(a, ab, 0.0, ac, d2 / (d2 - d6));
  else if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    q = at(b, sub(c, b), w, ab, 0.0);
  } else {
    const double den = 1.0 / (va + vb + vc);
    q = at(a, ab, vb * den, ac, vc * den);
  }
  const Vec3 r = sub(p, q);
  return std::sqrt(dot(r, r));
}

} // namespace mpsk
