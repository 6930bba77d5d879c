#include "mpsk/run/settle.hpp"

#include "mpsk/config/deck_error.hpp"
#include "mpsk/core/errors.hpp"
#include "mpsk/io/output.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/stepping/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace mpsk {

namespace detail {

// Fluid velocities times `factor`: the settling's damping, after each step.
template <int Dim> void damp(Particles<Dim>& p, double factor) {
  const auto u = p.velocity;
  const auto type = p.type;
  Kokkos::parallel_for(
      "mpsk::settle::damp", Kokkos::RangePolicy<ExecSpace>(0, p.owned), KOKKOS_LAMBDA(int i) {
        if (type(i) == Fluid)
          for (int d = 0; d < Dim; ++d)
            u(i, d) *= factor;
      });
}

} // namespace detail

namespace {

bool atRest(const ParticleSeed& s, std::size_t i) {
  if (s.type[i] != Fluid)
    return true;
  for (int d = 0; d < s.dim; ++d)
    if (s.velocity[i * s.dim + d] != 0.0)
      return false;
  return true;
}

void append(ParticleSeed& to, const ParticleSeed& from, std::size_t i) {
  for (int d = 0; d < from.dim; ++d) {
    to.position.push_back(from.position[i * from.dim + d]);
    to.velocity.push_back(from.velocity[i * from.dim + d]);
  }
  to.type.push_back(from.type[i]);
}

// Steps the particles at rest for settle.time with damped velocities; returns them at rest (their
// settled positions, zero velocities) and writes them to `path` as a frame with their pressures.
template <int Dim>
ParticleSeed settle(const Deck& deck, const ParticleSeed& at_rest,
                    const std::array<Vec3, 2>& domain, const std::string& path) {
  const SettleSettings& s = *deck.settle;
  Deck d = deck; // binned in the whole scene's domain, as the run will be
  d.domain = domain;
  // settle.moving = "settled": kept in the built order, so velocities go back by index.
  if (s.release_moving)
    d.reorder_interval = 0;
  Simulation<Dim> sim(d, at_rest);
  double fastest = 0.0; // over the last tenth of the settling
  try {
    while (sim.time() < s.time * (1.0 - 1e-12)) {
      const StepReport r = sim.step();
      detail::damp(sim.particles(), std::exp(-r.dt / s.damping_time));
      if (sim.time() > 0.9 * s.time)
        fastest = std::max(fastest, r.max_speed);
    }
  } catch (const RunError& e) {
    throw RunError(e.code(), "while settling (before t = 0; settle.time = " +
                                 std::to_string(s.time) + " s): " + e.what());
  }
  Particles<Dim>& p = sim.particles();
  const int n = p.owned;
  FrameData f;
  f.dim = Dim;
  f.step = sim.stepIndex();
  f.time = sim.time();
  f.l0 = deck.l0;
  f.position = hostCopy(p.position, n);
  f.velocity.assign(std::size_t(n) * Dim, 0.0);
  f.pressure = hostCopy(p.pressure, n);
  f.number_density = hostCopy(p.number_density, n);
  for (double t : hostCopy(p.type, n))
    f.type.push_back(int(t));
  ensureDirectory(std::filesystem::path(path).parent_path().string());
  writeFrameHdf5(path, f);
  const double g = deck.gravityMagnitude();
  std::printf("mpsk: settled %ld particles at rest for %g s (%d steps, damping time %g s): "
              "largest speed over its last tenth %.3g m/s%s; written to %s\n",
              countParticles(at_rest).fluid, s.time, sim.stepIndex(), s.damping_time, fastest,
              g > 0 ? (" (" + std::to_string(fastest / std::sqrt(g * deck.l0)).substr(0, 6) +
                       " sqrt(g l0))")
                          .c_str()
                    : "",
              path.c_str());
  ParticleSeed out;
  out.dim = Dim;
  out.position = std::move(f.position);
  out.velocity = std::move(f.velocity);
  out.type = std::move(f.type);
  return out;
}

// The particles of a settled.h5 (settle.from), checked against the deck's scene.
ParticleSeed readSettled(const Deck& deck) {
  const std::string& path = deck.settle->from;
  FrameData f;
  try {
    f = readFrameHdf5(path);
  } catch (const OutputError& e) {
    throw DeckError("settle.from = \"" + path + "\": " + e.what() +
                    ": expected a settled.h5 written by a run with [settle] time");
  }
  if (f.dim != deck.dim || std::abs(f.l0 - deck.l0) > 1e-12 * deck.l0) {
    char what[256];
    std::snprintf(what, sizeof what,
                  "its particles are %dD at l0 = %g m: expected a settled state of this %dD scene "
                  "at l0 = %g m",
                  f.dim, f.l0, deck.dim, deck.l0);
    throw DeckError("settle.from = \"" + path + "\": " + what);
  }
  ParticleSeed out;
  out.dim = f.dim;
  out.position = std::move(f.position);
  out.velocity.assign(out.position.size(), 0.0);
  out.type = std::move(f.type);
  std::printf("mpsk: the particles at rest from %s (settled for %g s)\n", path.c_str(), f.time);
  return out;
}

} // namespace

SeedParts splitAtRest(const ParticleSeed& seed) {
  SeedParts parts;
  parts.at_rest.dim = parts.moving.dim = seed.dim;
  for (std::size_t i = 0; i < seed.count(); ++i)
    append(atRest(seed, i) ? parts.at_rest : parts.moving, seed, i);
  return parts;
}

ParticleSeed settledParticles(const Deck& deck, const std::string& directory) {
  ParticleSeed seed = buildParticles(deck);
  if (!deck.settle)
    return seed;
  const std::array<Vec3, 2> domain = sceneDomain(deck, seed);
  const bool release = deck.settle->release_moving;
  SeedParts parts;
  if (release) { // everything settles at rest; the moving fluid is released at t = 0
    parts.at_rest = seed;
    std::fill(parts.at_rest.velocity.begin(), parts.at_rest.velocity.end(), 0.0);
  } else {
    parts = splitAtRest(seed);
    seed = ParticleSeed{};
  }
  const std::string path = (std::filesystem::path(directory) / "settled.h5").string();
  ParticleSeed settled = !deck.settle->from.empty() ? readSettled(deck)
                         : deck.dim == 2            ? settle<2>(deck, parts.at_rest, domain, path)
                                                    : settle<3>(deck, parts.at_rest, domain, path);
  if (!release) {
    for (std::size_t i = 0; i < parts.moving.count(); ++i)
      append(settled, parts.moving, i);
    return settled;
  }
  if (settled.count() != seed.count() || settled.type != seed.type)
    throw DeckError("settle.moving = \"settled\": " + std::to_string(settled.count()) +
                    " settled particles for the scene's " + std::to_string(seed.count()) +
                    ": expected every particle of this scene settled in its built order "
                    "(none removed while settling, or a settled.h5 written with this key)");
  settled.velocity = seed.velocity;
  return settled;
}

} // namespace mpsk
