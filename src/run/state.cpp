#include "mpsk/run/state.hpp"

#include "mpsk/parallel/runtime.hpp"

#include <type_traits>

namespace mpsk {

template <int Dim>
std::vector<std::pair<std::string, int>> checkpointedArrays(const Simulation<Dim>& sim) {
  std::vector<std::pair<std::string, int>> keys;
  sim.particles().forEachField([&](const char* name, const auto& v, unsigned roles) {
    if (roles & Checkpointed)
      keys.push_back({name, Particles<Dim>::template components<std::decay_t<decltype(v)>>()});
  });
  for (const auto& k : sim.pressureSource().particleArrays())
    keys.push_back({k, 1});
  return keys;
}

template <int Dim> void saveState(const Simulation<Dim>& sim, Checkpoint& c) {
  const int n = sim.particles().owned;
  c.dim = Dim;
  c.deck_text = sim.deck().text;
  c.deck_source = sim.deck().source;
  c.overrides = sim.deck().overrides;
  sim.particles().forEachField([&](const char* name, const auto& v, unsigned roles) {
    if (roles & Checkpointed)
      c.arrays[name] = hostCopy(v, n);
  });
  // The binning domain, so that a restart bins (and sums neighbours) in the same order.
  std::vector<double> domain(6, 0.0);
  for (int d = 0; d < Dim; ++d) {
    domain[d] = sim.neighbours().domain().lo[d];
    domain[3 + d] = sim.neighbours().domain().hi[d];
  }
  c.arrays["domain"] = domain;
  c.scalars["particles"] = n;
  const auto k = sim.counters();
  c.scalars["step"] = k.step;
  c.scalars["time"] = k.time;
  c.scalars["max_speed"] = k.max_speed;
  c.scalars["speed_limit"] = k.speed_limit;
  c.scalars["solver_failures"] = k.solver_failures;
  c.scalars["removed"] = double(sim.globalSum(k.removed)); // every rank's count
  sim.pressureSource().save(c, n);
  if (sim.halo() &&
      sim.deck().per_rank_checkpoints) { // this rank's piece, with what orders the pieces
    c.arrays["seed_index"] = hostCopy(sim.particles().id, n);
    c.scalars["particles"] = double(sim.globalSum(long(n)));
  } else if (sim.halo()) { // one checkpoint of the whole scene, in seed order (rank 0 writes it)
    for (const auto& [key, width] : checkpointedArrays(sim))
      if (c.arrays.count(key))
        c.arrays[key] = sim.halo()->gatherInSeedOrder(c.arrays[key], width, sim.particles().id);
    c.scalars["particles"] = double(sim.globalSum(long(n)));
  }
}

template <int Dim> void restoreState(Simulation<Dim>& sim, const Checkpoint& whole, bool own) {
  const int n = sim.particles().owned;
  Checkpoint mine;
  // This rank's particles of the whole scene's checkpoint, by their seed indices.
  if (sim.halo() && !own) {
    mine = whole;
    const std::vector<double> ids = hostCopy(sim.particles().id, n);
    for (const auto& [key, width] : checkpointedArrays(sim)) {
      if (!whole.arrays.count(key))
        continue;
      const std::vector<double>& all = whole.arrays.at(key);
      std::vector<double>& part = mine.arrays[key];
      part.resize(std::size_t(n) * width);
      for (int i = 0; i < n; ++i)
        for (int d = 0; d < width; ++d)
          part[std::size_t(i) * width + d] = all[std::size_t(ids[i]) * width + d];
    }
    mine.scalars["particles"] = n;
  }
  const Checkpoint& c = sim.halo() && !own ? mine : whole;
  if (c.dim != Dim || int(c.scalar("particles")) != n)
    throw OutputError("checkpoint holds " + std::to_string(int(c.scalar("particles"))) +
                      " particles in " + std::to_string(c.dim) + "D, the scene " +
                      std::to_string(n) + " in " + std::to_string(Dim) + "D");
  sim.particles().forEachField([&](const char* name, const auto& v, unsigned roles) {
    if (roles & Checkpointed)
      deviceCopy(c.array(name), v);
  });
  typename Simulation<Dim>::Counters k;
  k.step = int(c.scalar("step"));
  k.time = c.scalar("time");
  k.max_speed = c.scalar("max_speed");
  k.speed_limit = c.scalar("speed_limit");
  k.solver_failures = int(c.scalar("solver_failures"));
  k.removed = !sim.halo() || Runtime::rank() == 0 ? long(c.scalar("removed")) : 0; // counted once
  sim.setCounters(k);
  sim.pressureSource().restore(c, n);
  sim.rebuildGhosts(); // of the restored state (none on one rank)
}

template std::vector<std::pair<std::string, int>> checkpointedArrays(const Simulation<2>&);
template std::vector<std::pair<std::string, int>> checkpointedArrays(const Simulation<3>&);
template void saveState(const Simulation<2>&, Checkpoint&);
template void saveState(const Simulation<3>&, Checkpoint&);
template void restoreState(Simulation<2>&, const Checkpoint&, bool);
template void restoreState(Simulation<3>&, const Checkpoint&, bool);

} // namespace mpsk
