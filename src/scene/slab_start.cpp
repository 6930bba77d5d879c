#include "mpsk/scene/slab_start.hpp"

#include "mpsk/config/deck_error.hpp"
#include "mpsk/scene/geometry.hpp"

#include <mpi.h>

#include <limits>
#include <optional>
#include <string>

namespace mpsk {

SlabStart startSlab(const Deck& deck, int rank, int ranks, double halo, int axis) {
  const int dim = deck.dim;
  SlabStart start;
  std::vector<std::string> names;
  std::optional<std::pair<int, Vec3>> outside; // the first particle outside the deck's domain
  {                                            // the counts live only while the cuts are chosen
    AxisCounts counts;
    counts.dim = dim;
    names = generateParticles(deck, [&](const double* x, const Vec3&, int type, int shape) {
      counts.add(x, type);
      if (!outside && outsideDomain(deck, x, ""))
        outside = {shape, Vec3{x[0], x[1], dim == 3 ? x[2] : 0.0}};
    });
    start.domain = sceneDomain(deck, counts.bounds());
    try {
      start.layout = chooseSlabs(counts, ranks, start.domain, deck.periodic, halo, axis);
    } catch (const DeckError&) {
      if (outside) // what buildParticles would have said first
        throw DeckError(*outsideDomain(deck, outside->second.data(), names[outside->first]));
      throw;
    }
  }
  // This slab's particles, and those within l0/2 of it that may overlap them.
  const std::vector<double>& cuts = start.layout.cuts;
  const int a = start.layout.axis;
  const double reach = 0.5 * deck.l0, lo = cuts[rank] - reach, hi = cuts[rank + 1] + reach;
  std::vector<double> near;
  std::vector<int> near_shape;
  std::vector<long> near_index;
  long index = 0;
  ParticleSeed& mine = start.seed;
  mine.dim = dim;
  generateParticles(deck, [&](const double* x, const Vec3& u, int type, int shape) {
    if (x[a] >= lo && x[a] < hi) {
      near.insert(near.end(), x, x + dim);
      near_shape.push_back(shape);
      near_index.push_back(index);
    }
    if (slabOwning(start.layout, x) == rank) {
      mine.position.insert(mine.position.end(), x, x + dim);
      mine.velocity.insert(mine.velocity.end(), u.begin(), u.begin() + dim);
      mine.type.push_back(type);
      start.ids.push_back(static_cast<int>(index));
    }
    ++index;
  });
  // The overlap first in seed order, found by the rank that holds it: every rank says the same.
  const auto overlap = firstOverlap(near, dim, near_shape, near_index, deck, names);
  struct {
    long index;
    int rank;
  } first{overlap ? overlap->index : std::numeric_limits<long>::max(), rank}, found{};
  MPI_Allreduce(&first, &found, 1, MPI_LONG_INT, MPI_MINLOC, MPI_COMM_WORLD);
  if (found.index != std::numeric_limits<long>::max()) {
    std::string message = overlap ? overlap->message : std::string();
    int length = int(message.size());
    MPI_Bcast(&length, 1, MPI_INT, found.rank, MPI_COMM_WORLD);
    message.resize(length);
    MPI_Bcast(message.data(), length, MPI_CHAR, found.rank, MPI_COMM_WORLD);
    throw DeckError(message);
  }
  if (outside)
    throw DeckError(*outsideDomain(deck, outside->second.data(), names[outside->first]));
  return start;
}

} // namespace mpsk
