#include "mpsk/run/start.hpp"

#ifdef MPSK_ENABLE_MPI
#include "mpsk/parallel/halo.hpp"
#include "mpsk/scene/slab_start.hpp"
#endif

#include "mpsk/config/deck_error.hpp"
#include "mpsk/parallel/runtime.hpp"
#include "mpsk/run/settle.hpp"
#include "mpsk/run/state.hpp"
#include "mpsk/scene/geometry.hpp"

#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace mpsk {

namespace detail {

// A run's particles as a checkpoint holds them, and the deck with the checkpoint's domain.
ParticleSeed seedOf(const Checkpoint& c, Deck& d) {
  ParticleSeed seed;
  seed.dim = c.dim;
  seed.position = c.array("position");
  seed.velocity = c.array("velocity");
  for (double t : c.array("type"))
    seed.type.push_back(int(t));
  const auto& box = c.array("domain");
  d.domain = std::array<Vec3, 2>{Vec3{box[0], box[1], box[2]}, Vec3{box[3], box[4], box[5]}};
  return seed;
}

// A restarted run needs of its checkpoint only the scalars and the frame series from here on:
// the particle arrays (the whole scene, on every rank) go.
void keepRunState(Checkpoint& c) {
  for (auto it = c.arrays.begin(); it != c.arrays.end();)
    it = it->first == "frame_times" || it->first == "frame_counts" ? std::next(it)
                                                                   : c.arrays.erase(it);
}

#ifdef MPSK_ENABLE_MPI
// The slabs a checkpoint written a piece a rank was cut into, or none.
std::optional<SlabLayout> checkpointedSlabs(const Checkpoint& c) {
  if (!c.has("slab_cuts"))
    return std::nullopt;
  SlabLayout s;
  s.axis = int(c.scalar("slab_axis"));
  s.ring = c.scalar("slab_ring") != 0.0;
  s.cuts = c.array("slab_cuts");
  s.halo = c.scalar("slab_halo");
  s.lo = c.scalar("slab_lo");
  s.hi = c.scalar("slab_hi");
  s.tolerance = c.scalar("slab_tolerance");
  return s;
}

// A rank's start from `own`, a checkpoint of its particles only (with their seed indices).
template <int Dim>
std::unique_ptr<Simulation<Dim>> continueOwnParticles(const Deck& deck, const Checkpoint& own,
                                                      const SlabLayout& layout,
                                                      const RunOptions& options, const char* how) {
  Deck d = deck;
  ParticleSeed mine = seedOf(own, d);
  std::vector<int> ids;
  for (double i : own.array("seed_index"))
    ids.push_back(int(i));
  std::printf("mpsk: %s%s\n", describe(layout).c_str(), how);
  auto sim = std::make_unique<Simulation<Dim>>(
      d, mine,
      std::make_unique<SlabHalo<Dim>>(layout, Runtime::rank(), Runtime::ranks(),
                                      options.halo_transfer),
      ids);
  restoreState(*sim, own, true);
  return sim;
}

// A checkpoint in as many pieces as there are ranks, cut along the axis asked for: each rank
// continues from its own piece, in the slabs and the order the run had (the run goes on as if
// it had not stopped), reading nothing of the others'.
template <int Dim>
std::unique_ptr<Simulation<Dim>> continueOwnPiece(const Deck& deck, const Checkpoint& c,
                                                  const RunOptions& options) {
  const std::optional<SlabLayout> layout = checkpointedSlabs(c);
  if (!layout || int(c.scalar("pieces")) != Runtime::ranks() ||
      (options.slab_axis >= 0 && options.slab_axis != layout->axis))
    return nullptr;
  Checkpoint own = c; // the scalars and the frame series, then this rank's particles
  {
    Checkpoint piece = readCheckpointPiece(c, Runtime::rank());
    for (auto& [key, values] : piece.arrays)
      own.arrays[key] = std::move(values);
    own.scalars["particles"] = piece.scalar("particles");
  }
  return continueOwnParticles<Dim>(deck, own, *layout, options, " (as checkpointed)");
}

// A checkpoint in pieces continued on another number of ranks (or cut along another axis):
// each rank reads the pieces one at a time, first to count their particles along each axis for
// the cuts, then to keep those in its slab, in seed order; none holds the whole scene.
template <int Dim>
std::unique_ptr<Simulation<Dim>> continueFromPieces(const Deck& deck, const Checkpoint& c,
                                                    const RunOptions& options) {
  const SlabLayout layout = [&] {
    AxisCounts counts;
    counts.dim = c.dim;
    for (int k = 0; k < int(c.scalar("pieces")); ++k) {
      const Checkpoint piece = readCheckpointPiece(c, k, {"position", "type"}); // all the cuts need
      const std::vector<double>& x = piece.array("position");
      const std::vector<double>& type = piece.array("type");
      for (std::size_t i = 0; i < type.size(); ++i)
        counts.add(&x[i * c.dim], int(type[i]));
    }
    const auto& box = c.array("domain");
    const std::array<Vec3, 2> domain{Vec3{box[0], box[1], box[2]}, Vec3{box[3], box[4], box[5]}};
    return chooseSlabs(counts, Runtime::ranks(), domain, deck.periodic,
                       deck.largestRadius() * deck.l0, options.slab_axis);
  }();
  Checkpoint own = c;
  joinCheckpointPieces(own,
                       [&](const double* x) { return slabOwning(layout, x) == Runtime::rank(); });
  return continueOwnParticles<Dim>(deck, own, layout, options, "");
}
#endif

// One rank's part of a decomposed run, new or restarted from a checkpoint of the whole scene
// (written on any number of ranks).
template <int Dim>
RunSummary runDecomposed(const Deck& deck, Checkpoint* restart, RunOptions options) {
#ifdef MPSK_ENABLE_MPI
  if (deck.settle && !restart)
    throw DeckError("[settle]: a settled start is made on one rank: run the deck on one rank to "
                    "its first checkpoint, then continue it on several (mpsk run --restart)");
  Deck d = deck;
  std::unique_ptr<Simulation<Dim>> continued;
  if (restart && restart->has("pieces") && !restart->has("position")) {
    continued = continueOwnPiece<Dim>(deck, *restart, options);
    if (!continued) // another rank count or axis
      continued = continueFromPieces<Dim>(deck, *restart, options);
  }
  auto sim = continued ? std::move(continued) : [&] {
    const double halo = d.largestRadius() * d.l0;
    SlabStart start;
    if (restart) { // one file: the whole scene lives only while this rank takes its slab
      const ParticleSeed seed = seedOf(*restart, d);
      start.layout =
          chooseSlabs(seed, Runtime::ranks(), *d.domain, d.periodic, halo, options.slab_axis);
      start.seed = slabSeed(seed, start.layout, Runtime::rank(), start.ids);
    } else { // made twice, kept only where it lies in this rank's slab
      start = startSlab(deck, Runtime::rank(), Runtime::ranks(), halo, options.slab_axis);
      d.domain = start.domain; // every rank bins the whole scene's domain
    }
    std::printf("mpsk: %s\n", describe(start.layout).c_str()); // other ranks' stdout is closed
    return std::make_unique<Simulation<Dim>>(
        d, start.seed,
        std::make_unique<SlabHalo<Dim>>(start.layout, Runtime::rank(), Runtime::ranks(),
                                        options.halo_transfer),
        start.ids);
  }();
  if (restart) {
    if (restart->has("position")) // not yet restored from the piece of its own
      restoreState(*sim, *restart);
    keepRunState(*restart);
    options.restart = restart;
  }
  options.progress = options.progress && Runtime::rank() == 0;
  return runLoop(*sim, options);
#else
  (void)deck, (void)restart, (void)options;
  throw std::logic_error("a decomposed run needs an MPI build");
#endif
}

template <int Dim>
RunSummary runOneRank(const Deck& deck, Checkpoint* restart, RunOptions options) {
  Deck d = deck;
  auto sim = [&] { // the seed lives only while the simulation copies it
    const ParticleSeed seed = restart ? seedOf(*restart, d)
                                      : settledParticles(deck, options.output_directory.empty()
                                                                   ? deck.output_directory
                                                                   : options.output_directory);
    return std::make_unique<Simulation<Dim>>(d, seed);
  }();
  if (restart) {
    restoreState(*sim, *restart);
    keepRunState(*restart);
    options.restart = restart;
  }
  return runLoop(*sim, options);
}

} // namespace detail

RunSummary restartRun(const Deck& deck, Checkpoint c, const RunOptions& options) {
  if (Runtime::ranks() > 1)
    return c.dim == 2 ? detail::runDecomposed<2>(deck, &c, options)
                      : detail::runDecomposed<3>(deck, &c, options);
  return c.dim == 2 ? detail::runOneRank<2>(deck, &c, options)
                    : detail::runOneRank<3>(deck, &c, options);
}

RunSummary runDeck(const Deck& deck, const RunOptions& options) {
  if (Runtime::ranks() > 1)
    return deck.dim == 2 ? detail::runDecomposed<2>(deck, nullptr, options)
                         : detail::runDecomposed<3>(deck, nullptr, options);
  return deck.dim == 2 ? detail::runOneRank<2>(deck, nullptr, options)
                       : detail::runOneRank<3>(deck, nullptr, options);
}

} // namespace mpsk
