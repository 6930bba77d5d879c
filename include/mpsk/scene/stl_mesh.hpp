#pragma once
// Geometry from STL files (ASCII or binary, read by Debian's ADMesh): a closed triangle surface
// in metres, which lattice points lie inside it, and how far lattice points lie from it. Host
// side, once at start.
#include "mpsk/config/deck.hpp"

#include <array>
#include <map>
#include <string>
#include <vector>

namespace mpsk {

struct TriangleMesh {
  std::string path;
  std::vector<std::array<Vec3, 3>> triangles; // in metres, after the deck's scale and translate
  Vec3 lo{}, hi{};                            // bounding box
};

// Reads `m.path`, scales then translates it; throws DeckError naming `key` and the file for an
// unreadable file, no facets, or an open surface (an edge not shared by exactly two facets).
TriangleMesh readStl(const MeshSource& m, const std::string& key);

// The lattice points x = (i + 1/2) l0 (i integer, every axis) inside a closed mesh, found along
// x-directed rays through the lattice's columns (crossing parity).
class MeshInterior {
public:
  MeshInterior(const TriangleMesh& mesh, double l0, int grow);
  // Lattice index range covered: the mesh's box grown by `grow` points each way.
  const std::array<long, 3>& lo() const { return _lo; }
  const std::array<long, 3>& hi() const { return _hi; } // exclusive
  bool inside(long i, long j, long k) const;

private:
  double _l0;
  std::array<long, 3> _lo, _hi;
  std::vector<std::vector<double>> _crossings; // per (j, k) column: sorted x of the crossings
};

// Whether the point p lies inside the closed mesh (crossing parity along a ray).
bool insideMesh(const TriangleMesh& mesh, const Vec3& p);

// The distance to the nearest facet of every lattice point x = (i + 1/2) l0 (i integer, every
// axis) within `band` of the mesh, keyed (k, j, i): in lattice order, x fastest.
std::map<std::array<long, 3>, double> latticeDistances(const TriangleMesh& mesh, double l0,
                                                       double band);

// The distance from p to the triangle t (its nearest point: a vertex, an edge or the inside).
double distanceToTriangle(const Vec3& p, const std::array<Vec3, 3>& t);

} // namespace mpsk
