#include "mpsk/scene/geometry.hpp"

#include "mpsk/config/deck_error.hpp"
#include "mpsk/scene/stl_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <unordered_map>

namespace mpsk {

Vec3 FluidShape::shapeCentre() const {
  if (kind == Kind::Sphere)
    return centre;
  return {0.5 * (min[0] + max[0]), 0.5 * (min[1] + max[1]), 0.5 * (min[2] + max[2])};
}

namespace {

// The shape's initial velocity at x: uniform part plus the optional linear field.
Vec3 initialVelocity(const FluidShape& s, const double* x, int dim) {
  Vec3 u = s.velocity;
  if (s.velocity_gradient) {
    const Vec3 c = s.shapeCentre();
    for (int r = 0; r < dim; ++r)
      for (int k = 0; k < dim; ++k)
        u[r] += (*s.velocity_gradient)[r][k] * (x[k] - c[k]);
  }
  return u;
}

constexpr long max_particles = 400'000'000; // beyond any single device we target

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

int cellsAlong(double extent, double l0, const std::string& what) {
  const double n = extent / l0;
  const long rounded = std::lround(n);
  if (std::abs(n - rounded) > 1e-3)
    throw DeckError(what + ": extent " + num(extent) +
                    " m is not a whole number of particle spacings l0 = " + num(l0) + " m (" +
                    num(n) + "): expected max - min to be a multiple of l0");
  return static_cast<int>(rounded);
}

struct SeedBuilder {
  int dim;
  const SeedSink& sink;
  long added = 0;
  void add(const double* x, const Vec3& u, int type, int shape) {
    sink(x, u, type, shape);
    ++added;
  }
};

void addBox(SeedBuilder& b, const FluidShape& s, double l0, int shape, const std::string& source) {
  const int dim = b.dim;
  int n[3] = {1, 1, 1};
  for (int d = 0; d < dim; ++d)
    n[d] = cellsAlong(s.max[d] - s.min[d], l0, source + ": " + s.name);
  double x[3];
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int idx[3] = {i, j, k};
        for (int d = 0; d < dim; ++d)
          x[d] = s.min[d] + (idx[d] + 0.5) * l0;
        b.add(x, initialVelocity(s, x, dim), Fluid, shape);
      }
}

// Lattice points c + l0*(i,j,k) inside the sphere (disc in 2D): the centre is a particle. With
// fill = "volume", the whole shells |idx|^2 <= m (m an integer) whose count is nearest to the
// sphere's volume in lattice cells, so that the drop carries its true mass within half a shell.
void addSphere(SeedBuilder& b, const FluidShape& s, double l0, int shape) {
  const int dim = b.dim;
  const int reach = static_cast<int>(std::ceil(s.radius / l0)) + (s.fill_volume ? 1 : 0);
  const int kr = dim == 3 ? reach : 0;
  long shells_up_to = -1; // fill = "volume": the largest |idx|^2 taken
  if (s.fill_volume) {
    std::map<long, long> shell; // |idx|^2 -> points on it
    for (int k = -kr; k <= kr; ++k)
      for (int j = -reach; j <= reach; ++j)
        for (int i = -reach; i <= reach; ++i)
          ++shell[long(i) * i + long(j) * j + long(k) * k];
    const double r = s.radius / l0;
    const double target = dim == 3 ? 4.0 / 3.0 * M_PI * r * r * r : M_PI * r * r;
    long count = 0;
    double best = 1e300;
    for (const auto& [m, n] : shell) {
      if (double(m) > double(reach) * reach) // beyond the box: incomplete shells
        break;
      count += n;
      if (std::abs(count - target) < best) {
        best = std::abs(count - target);
        shells_up_to = m;
      }
    }
  }
  double x[3];
  for (int k = -kr; k <= kr; ++k)
    for (int j = -reach; j <= reach; ++j)
      for (int i = -reach; i <= reach; ++i) {
        const int idx[3] = {i, j, k};
        double r2 = 0.0;
        for (int d = 0; d < dim; ++d) {
          x[d] = s.centre[d] + idx[d] * l0;
          r2 += double(idx[d]) * idx[d] * l0 * l0;
        }
        const bool take =
            s.fill_volume
                ? long(i) * i + long(j) * j + long(k) * k <= shells_up_to
                // Strictly inside: points on the circle would make counts depend on round-off.
                : r2 < (s.radius - 1e-6 * l0) * (s.radius - 1e-6 * l0);
        if (take)
          b.add(x, initialVelocity(s, x, dim), Fluid, shape);
      }
}

// The lattice points (i + 1/2) l0 inside a closed STL surface.
void addMeshFluid(SeedBuilder& b, const FluidShape& s, const TriangleMesh& mesh, double l0,
                  int shape) {
  const MeshInterior in(mesh, l0, 0);
  double x[3];
  for (long k = in.lo()[2]; k < in.hi()[2]; ++k)
    for (long j = in.lo()[1]; j < in.hi()[1]; ++j)
      for (long i = in.lo()[0]; i < in.hi()[0]; ++i)
        if (in.inside(i, j, k)) {
          x[0] = (i + 0.5) * l0;
          x[1] = (j + 0.5) * l0;
          x[2] = (k + 0.5) * l0;
          b.add(x, initialVelocity(s, x, 3), Fluid, shape);
        }
}

// Wall then dummy layers on the solid's side of a closed STL surface: the lattice points whose
// distance to it is at most wall_layers l0 (walls), then (wall + dummy layers) l0 (dummies).
void addMeshWall(SeedBuilder& b, const WallMeshShape& w, const TriangleMesh& mesh, double l0,
                 int shape) {
  const int layers = w.wall_layers + w.dummy_layers;
  const double band = layers * l0;
  const MeshInterior in(mesh, l0, layers + 1);
  const Vec3 still{0, 0, 0};
  double x[3];
  for (const auto& [key, dist] : latticeDistances(mesh, l0, band)) { // in lattice order
    const long k = key[0], j = key[1], i = key[2];
    if (in.inside(i, j, k) != w.solid_inside)
      continue; // the fluid's side
    x[0] = (i + 0.5) * l0;
    x[1] = (j + 0.5) * l0;
    x[2] = (k + 0.5) * l0;
    b.add(x, still, dist <= w.wall_layers * l0 + 1e-9 * l0 ? Wall : Dummy, shape);
  }
}

void addTank(SeedBuilder& b, const TankShape& t, double l0, int shape, const std::string& source,
             const std::array<bool, 3>& periodic) {
  const int dim = b.dim;
  const int layers = t.wall_layers + t.dummy_layers;
  int n[3] = {1, 1, 1}, lo[3] = {0, 0, 0}, hi[3] = {1, 1, 1};
  for (int d = 0; d < dim; ++d) {
    n[d] = cellsAlong(t.max[d] - t.min[d], l0, source + ": " + t.name);
    lo[d] = periodic[d] ? 0 : -layers; // a periodic axis has no walls across it
    hi[d] = periodic[d] ? n[d] : n[d] + layers;
  }
  if (t.open_top)
    hi[dim - 1] = n[dim - 1];
  double x[3];
  const Vec3 still{0, 0, 0};
  for (int k = lo[2]; k < hi[2]; ++k)
    for (int j = lo[1]; j < hi[1]; ++j)
      for (int i = lo[0]; i < hi[0]; ++i) {
        const int idx[3] = {i, j, k};
        int depth = 0; // Chebyshev distance in layers from the inside
        for (int d = 0; d < dim; ++d) {
          depth = std::max(depth, idx[d] < 0 ? -idx[d] : idx[d] >= n[d] ? idx[d] - n[d] + 1 : 0);
          x[d] = t.min[d] + (idx[d] + 0.5) * l0;
        }
        if (depth == 0)
          continue;
        b.add(x, still, depth <= t.wall_layers ? Wall : Dummy, shape);
      }
}

} // namespace

std::optional<SeedFault> firstOverlap(const std::vector<double>& x, int dim,
                                      const std::vector<int>& shape, const std::vector<long>& index,
                                      const Deck& deck, const std::vector<std::string>& names) {
  const double h = 0.5 * deck.l0;
  auto key = [&](const long* c) {
    return (c[0] * 73856093L) ^ (c[1] * 19349663L) ^ (dim == 3 ? c[2] * 83492791L : 0L);
  };
  std::unordered_multimap<long, int> grid;
  const std::size_t n = shape.size();
  grid.reserve(n * 2);
  for (std::size_t p = 0; p < n; ++p) {
    long c[3] = {0, 0, 0};
    for (int d = 0; d < dim; ++d)
      c[d] = static_cast<long>(std::floor(x[p * dim + d] / h));
    long nb[3];
    for (int dk = (dim == 3 ? -1 : 0); dk <= (dim == 3 ? 1 : 0); ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          nb[0] = c[0] + di;
          nb[1] = c[1] + dj;
          nb[2] = c[2] + dk;
          auto range = grid.equal_range(key(nb));
          for (auto it = range.first; it != range.second; ++it) {
            const int q = it->second;
            double r2 = 0.0;
            for (int d = 0; d < dim; ++d)
              r2 += (x[p * dim + d] - x[q * dim + d]) * (x[p * dim + d] - x[q * dim + d]);
            if (r2 < h * h) {
              const std::string& a = names[shape[q]];
              const std::string& bname = names[shape[p]];
              return SeedFault{
                  index.empty() ? long(p) : index[p],
                  deck.source + ": " + bname +
                      (a == bname ? " contains coincident particles" : " overlaps " + a) +
                      ": expected shapes that do not share space (particles closer "
                      "than l0/2 at " +
                      num(x[p * dim]) + ", " + num(x[p * dim + 1]) +
                      (dim == 3 ? ", " + num(x[p * dim + 2]) : "") + ")"};
            }
          }
        }
    grid.emplace(key(c), static_cast<int>(p));
  }
  return std::nullopt;
}

namespace {

// The deck's STL surfaces, each file read once: the fluids' by fluid index (none where the shape
// is not STL), then the walls'.
struct SceneMeshes {
  std::vector<std::optional<TriangleMesh>> fluids;
  std::vector<TriangleMesh> walls;
};

SceneMeshes readMeshes(const Deck& deck) {
  SceneMeshes m;
  for (const auto& s : deck.fluids)
    m.fluids.push_back(s.kind == FluidShape::Kind::Mesh
                           ? std::optional<TriangleMesh>(readStl(s.mesh, s.name))
                           : std::nullopt);
  for (const auto& w : deck.wall_meshes)
    m.walls.push_back(readStl(w.mesh, w.name));
  return m;
}

long estimateWith(const Deck& deck, const SceneMeshes& meshes) {
  const double cell = std::pow(deck.l0, deck.dim);
  double total = 0.0;
  for (std::size_t f = 0; f < deck.fluids.size(); ++f) {
    const FluidShape& s = deck.fluids[f];
    double v = 1.0;
    if (s.kind == FluidShape::Kind::Box)
      for (int d = 0; d < deck.dim; ++d)
        v *= (s.max[d] - s.min[d]) + deck.l0;
    else if (s.kind == FluidShape::Kind::Mesh) {
      const TriangleMesh& m = *meshes.fluids[f];
      for (int d = 0; d < 3; ++d)
        v *= m.hi[d] - m.lo[d] + deck.l0;
    } else
      v = std::pow(2.0 * s.radius + deck.l0, deck.dim);
    total += v / cell;
  }
  for (const auto& t : deck.tanks) {
    double v = 1.0;
    const double grow = 2.0 * (t.wall_layers + t.dummy_layers + 1) * deck.l0;
    for (int d = 0; d < deck.dim; ++d)
      v *= (t.max[d] - t.min[d]) + grow;
    total += v / cell;
  }
  for (std::size_t k = 0; k < deck.wall_meshes.size(); ++k) { // the band about its box, at most
    const WallMeshShape& w = deck.wall_meshes[k];
    const TriangleMesh& m = meshes.walls[k];
    double v = 1.0;
    for (int d = 0; d < 3; ++d)
      v *= m.hi[d] - m.lo[d] + 2.0 * (w.wall_layers + w.dummy_layers + 1) * deck.l0;
    total += v / cell;
  }
  return total > 1e18 ? static_cast<long>(1e18) : static_cast<long>(total);
}

} // namespace

// What the parser cannot check of a sensor's place when the scene comes from STL files (its
// extent and its solids): a sensor outside every particle of the scene, or a point in the solid of
// an STL wall (inside an obstacle, outside a vessel), reads no fluid: refused, naming it.
void requireSensorsInMeshScene(const Deck& deck, const SceneMeshes& meshes,
                               const std::array<Vec3, 2>& bounds) {
  for (const SensorSettings& s : deck.sensors) {
    if (s.kind == SensorSettings::Kind::Force || s.normal)
      continue; // on a tank face, placed by the parser
    const bool line = s.kind == SensorSettings::Kind::Height;
    const int coords = line ? deck.dim - 1 : deck.dim;
    std::string where = deck.source + ": " + s.key + ".point = (";
    for (int k = 0; k < coords; ++k)
      where += (k ? ", " : "") + num(s.point[k]);
    where += "): ";
    for (int k = 0; k < coords; ++k)
      if (s.point[k] < bounds[0][k] || s.point[k] > bounds[1][k])
        throw DeckError(where + "outside the scene (its particles span " +
                        vectorText(bounds[0], deck.dim) + " to " + vectorText(bounds[1], deck.dim) +
                        "): expected a point inside it, or a simulation.domain_min/domain_max "
                        "that holds it");
    if (line)
      continue; // a gauge's line may pass over an obstacle
    for (std::size_t k = 0; k < deck.wall_meshes.size(); ++k) {
      const WallMeshShape& w = deck.wall_meshes[k];
      if (insideMesh(meshes.walls[k], s.point) == w.solid_inside)
        throw DeckError(where + "in the solid of " + w.name + " (\"" + w.mesh.path + "\", solid " +
                        (w.solid_inside ? "inside" : "outside") +
                        " its surface): expected a point in the fluid's space");
    }
  }
}

long estimateParticles(const Deck& deck) {
  return estimateWith(deck, readMeshes(deck));
}

std::vector<std::string> generateParticles(const Deck& deck, const SeedSink& sink) {
  const SceneMeshes meshes = readMeshes(deck);
  const long estimate = estimateWith(deck, meshes);
  if (estimate > max_particles)
    throw DeckError(deck.source + ": the scene would hold about " + std::to_string(estimate) +
                    " particles at l0 = " + num(deck.l0) + " m: expected at most " +
                    std::to_string(max_particles) +
                    " (increase simulation.l0 or shrink the geometry)");
  const bool from_stl = !deck.wall_meshes.empty() ||
                        std::any_of(deck.fluids.begin(), deck.fluids.end(),
                                    [](auto& f) { return f.kind == FluidShape::Kind::Mesh; });
  std::array<Vec3, 2> bounds{Vec3{1e300, 1e300, 1e300}, Vec3{-1e300, -1e300, -1e300}};
  const SeedSink bounded = [&](const double* x, const Vec3& u, int type, int shape) {
    for (int d = 0; d < deck.dim; ++d) {
      bounds[0][d] = std::min(bounds[0][d], x[d]);
      bounds[1][d] = std::max(bounds[1][d], x[d]);
    }
    sink(x, u, type, shape);
  };
  SeedBuilder b{deck.dim, from_stl && !deck.sensors.empty() ? bounded : sink};
  std::vector<std::string> names;
  for (const auto& s : deck.fluids) {
    const long before = b.added;
    names.push_back(s.name);
    if (s.kind == FluidShape::Kind::Box)
      addBox(b, s, deck.l0, static_cast<int>(names.size() - 1), deck.source);
    else if (s.kind == FluidShape::Kind::Mesh)
      addMeshFluid(b, s, *meshes.fluids[names.size() - 1], deck.l0,
                   static_cast<int>(names.size() - 1));
    else
      addSphere(b, s, deck.l0, static_cast<int>(names.size() - 1));
    if (b.added == before)
      throw DeckError(deck.source + ": " + s.name + " holds no particle at l0 = " + num(deck.l0) +
                      " m: expected a shape larger than l0");
  }
  for (const auto& t : deck.tanks) {
    names.push_back(t.name);
    addTank(b, t, deck.l0, static_cast<int>(names.size() - 1), deck.source, deck.periodic);
  }
  for (std::size_t k = 0; k < deck.wall_meshes.size(); ++k) {
    const WallMeshShape& w = deck.wall_meshes[k];
    const long before = b.added;
    names.push_back(w.name);
    addMeshWall(b, w, meshes.walls[k], deck.l0, static_cast<int>(names.size() - 1));
    if (b.added == before)
      throw DeckError(deck.source + ": " + w.name + " (" + w.mesh.path +
                      ") holds no wall particle at l0 = " + num(deck.l0) +
                      " m: expected `solid` on the side the walls are (\"outside\" a vessel, "
                      "\"inside\" an obstacle)");
  }
  if (from_stl && !deck.sensors.empty()) {
    if (deck.domain)
      bounds = *deck.domain; // the parser checked the sensors against it
    requireSensorsInMeshScene(deck, meshes, bounds);
  }
  return names;
}

std::optional<std::string> outsideDomain(const Deck& deck, const double* x,
                                         const std::string& shape) {
  if (!deck.domain)
    return std::nullopt;
  const auto& dom = *deck.domain;
  for (int d = 0; d < deck.dim; ++d)
    if (x[d] < dom[0][d] || x[d] >= dom[1][d])
      return deck.source + ": " + shape + " has particles outside " +
             "simulation.domain_min/domain_max (coordinate " + num(x[d]) + " on axis " +
             std::to_string(d) + "): expected the domain to hold the geometry";
  return std::nullopt;
}

ParticleSeed buildParticles(const Deck& deck) {
  ParticleSeed seed;
  seed.dim = deck.dim;
  std::vector<int> shape; // of each particle, for the messages
  const auto names = generateParticles(deck, [&](const double* x, const Vec3& u, int type, int s) {
    for (int d = 0; d < seed.dim; ++d) {
      seed.position.push_back(x[d]);
      seed.velocity.push_back(u[d]);
    }
    seed.type.push_back(type);
    shape.push_back(s);
  });
  if (auto overlap = firstOverlap(seed.position, deck.dim, shape, {}, deck, names))
    throw DeckError(overlap->message);
  for (std::size_t p = 0; p < seed.count(); ++p)
    if (auto outside = outsideDomain(deck, &seed.position[p * deck.dim], names[shape[p]]))
      throw DeckError(*outside);
  return seed;
}

std::array<Vec3, 2> sceneDomain(const Deck& deck, const ParticleSeed& seed) {
  if (deck.domain)
    return *deck.domain;
  std::array<Vec3, 2> bounds{Vec3{1e300, 1e300, 1e300}, Vec3{-1e300, -1e300, -1e300}};
  for (std::size_t p = 0; p < seed.count(); ++p)
    for (int d = 0; d < deck.dim; ++d) {
      bounds[0][d] = std::min(bounds[0][d], seed.position[p * deck.dim + d]);
      bounds[1][d] = std::max(bounds[1][d], seed.position[p * deck.dim + d]);
    }
  return sceneDomain(deck, bounds);
}

std::array<Vec3, 2> sceneDomain(const Deck& deck, const std::array<Vec3, 2>& bounds) {
  if (deck.domain)
    return *deck.domain;
  std::array<Vec3, 2> box{Vec3{0, 0, 0}, Vec3{0, 0, 0}};
  for (int d = 0; d < deck.dim; ++d) {
    const double lo = bounds[0][d], hi = bounds[1][d];
    // Room for splashes: a quarter of the extent on each side, the full extent above.
    const double margin = 0.25 * (hi - lo) + 4.0 * deck.l0;
    box[0][d] = lo - margin;
    box[1][d] = hi + (d == deck.dim - 1 ? 4.0 * margin : margin);
  }
  return box;
}

} // namespace mpsk
