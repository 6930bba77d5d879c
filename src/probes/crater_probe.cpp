#include "mpsk/probes/crater_probe.hpp"

#include "mpsk/probes/probe.hpp"

#include "mpsk/config/deck_error.hpp"
#include "mpsk/core/neighbour_loop.hpp"
#include "mpsk/core/weight.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>
#include <utility>

namespace mpsk {

double craterSurfaceLevel(const Deck& deck) {
  if (deck.crater && deck.crater->surface_level)
    return *deck.crater->surface_level;
  const int up = deck.dim - 1;
  double level = -std::numeric_limits<double>::infinity();
  for (const auto& s : deck.fluids) {
    if (s.kind != FluidShape::Kind::Box)
      continue;
    bool under = true;
    for (int d = 0; d < up; ++d)
      under = under && deck.crater->axis[d] >= s.min[d] && deck.crater->axis[d] <= s.max[d];
    if (under)
      level = std::max(level, s.max[up] - 0.5 * deck.l0);
  }
  if (!std::isfinite(level))
    throw DeckError(deck.source + ": probes.crater: no fluid box lies under the axis: expected "
                                  "probes.crater.surface_level or a pool under the axis");
  return level;
}

template <int Dim>
CraterProbe<Dim>::CraterProbe(const CraterProbeSettings& s, double level, double re_nd, double l0)
    : _s(s), _level(level), _re(re_nd * l0), _l0(l0),
      _candidates("mpsk::CraterProbe::candidates", 256),
      _covered("mpsk::CraterProbe::covered", 256), _count("mpsk::CraterProbe::count") {}

template <int Dim>
CraterSample CraterProbe<Dim>::sample(const Particles<Dim>& p, const NeighbourList& nl) const {
  int n = collectCandidates(p, nl);
  if (n > int(_candidates.extent(0))) { // rare: a ragged surface; grow and collect again
    Kokkos::realloc(_candidates, 2 * n);
    Kokkos::realloc(_covered, 2 * n);
    n = collectCandidates(p, nl);
  }
  coverCandidates(p, n);
  auto x = p.position;
  auto cand = _candidates;
  auto covered = _covered;
  double z_min = std::numeric_limits<double>::infinity();
  Kokkos::parallel_reduce(
      "mpsk::CraterProbe::lowestOpen", Kokkos::RangePolicy<ExecSpace>(0, n),
      KOKKOS_LAMBDA(int k, double& zmin) {
        if (!covered(k))
          zmin = math::min(zmin, x(cand(k), Dim - 1));
      },
      Kokkos::Min<double>(z_min));
  CraterSample s;
  // Kokkos::Min starts from the largest double: that value means no open candidate.
  s.found = z_min < std::numeric_limits<double>::max();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.z_min = s.found ? z_min : nan;
  s.depth = s.found ? _level - z_min : nan;
  return s;
}

template <int Dim>
int CraterProbe<Dim>::collectCandidates(const Particles<Dim>& p, const NeighbourList& nl) const {
  auto x = p.position;
  const NeighbourLoop<Dim> loop(p, nl);
  auto type = p.type;
  auto surface = p.free_surface;
  auto out = _candidates;
  auto found = _count;
  const int capacity = int(out.extent(0));
  const Weight w(_re, _l0);
  const double r2max = _s.radius * _s.radius;
  Vec<Dim> axis = Vec<Dim>::zero();
  for (int d = 0; d < Dim - 1; ++d)
    axis[d] = _s.axis[d];
  Kokkos::deep_copy(found, 0);
  // Upward-facing surface only: a misflagged bulk particle or the underside of a falling drop
  // is not the crater floor.
  Kokkos::parallel_for(
      "mpsk::CraterProbe::candidates", Kokkos::RangePolicy<ExecSpace>(0, p.owned),
      KOKKOS_LAMBDA(int i) {
        if (type(i) != Fluid || !surface(i))
          return;
        double h2 = 0.0;
        for (int d = 0; d < Dim - 1; ++d)
          h2 += (x(i, d) - axis[d]) * (x(i, d) - axis[d]);
        if (h2 > r2max)
          return;
        Vec<Dim> normal = Vec<Dim>::zero();
        bool near_wall = false, covered = false;
        loop.forEach(i, [&](int j, const Vec<Dim>& r, double r2) {
          const double dist = math::sqrt(r2);
          const double wij = w(dist);
          near_wall = near_wall || (type(j) != Fluid && wij > 0.0);
          // Fluid within re and 30 degrees of the vertical above: i is under the surface layer
          // or borders a small void, not the floor (the column test below starts 1.5 l0 up).
          covered = covered || (type(j) == Fluid && wij > 0.0 && r[Dim - 1] > 0.87 * dist);
          normal += r * (-wij / dist);
        });
        // Fluid squeezed against the tank floor reads as surface (low n), but is no crater floor.
        if (near_wall || covered)
          return;
        const double nn = math::sqrt(normal.norm2());
        if (!(nn > 0.0) || normal[Dim - 1] < 0.5 * nn)
          return;
        const int slot = Kokkos::atomic_fetch_add(&found(), 1);
        if (slot < capacity)
          out(slot) = i;
      });
  int n = 0;
  Kokkos::deep_copy(n, found);
  return n;
}

template <int Dim> void CraterProbe<Dim>::coverCandidates(const Particles<Dim>& p, int n) const {
  auto x = p.position;
  auto type = p.type;
  auto cand = _candidates;
  auto covered = _covered;
  Kokkos::deep_copy(covered, 0);
  Vec<Dim> axis = Vec<Dim>::zero();
  for (int d = 0; d < Dim - 1; ++d)
    axis[d] = _s.axis[d];
  // The narrowest cavity taken as crater is 2 l0 in radius: a tube or a crack one or two particles
  // wide (an under-resolved wake) holds no air pressure in MPS and is not what is measured.
  const double column = 2.0 * _l0, clearance = 1.5 * _l0, top = _level + 0.5 * _l0;
  const double reach = _s.radius + column;
  Kokkos::parallel_for(
      "mpsk::CraterProbe::openToAir", Kokkos::RangePolicy<ExecSpace>(0, p.count),
      KOKKOS_LAMBDA(int j) {
        if (type(j) != Fluid || x(j, Dim - 1) > top)
          return;
        double h2 = 0.0;
        for (int d = 0; d < Dim - 1; ++d)
          h2 += (x(j, d) - axis[d]) * (x(j, d) - axis[d]);
        if (h2 > reach * reach)
          return;
        for (int k = 0; k < n; ++k) {
          const int i = cand(k);
          if (x(j, Dim - 1) - x(i, Dim - 1) < clearance)
            continue;
          double d2 = 0.0;
          for (int d = 0; d < Dim - 1; ++d)
            d2 += (x(j, d) - x(i, d)) * (x(j, d) - x(i, d));
          if (d2 < column * column)
            covered(k) = 1; // every writer stores the same value
        }
      });
}

template class CraterProbe<2>;
template class CraterProbe<3>;

namespace detail {

// Kinetic energy of the owned fluid where in_part(i) holds, and of the rest.
template <int Dim, class InPart>
std::pair<double, double> kineticEnergyInAndOut(const Particles<Dim>& p, double mass,
                                                InPart in_part) {
  using Policy = Kokkos::RangePolicy<ExecSpace>;
  auto u = p.velocity;
  auto type = p.type;
  double in = 0.0, out = 0.0;
  Kokkos::parallel_reduce(
      "mpsk::CraterProbe::kineticEnergyIn", Policy(0, p.owned),
      KOKKOS_LAMBDA(int i, double& k) {
        if (type(i) == Fluid && in_part(i))
          k += 0.5 * mass * load<Dim>(u, i).norm2();
      },
      in);
  Kokkos::parallel_reduce(
      "mpsk::CraterProbe::kineticEnergyOut", Policy(0, p.owned),
      KOKKOS_LAMBDA(int i, double& k) {
        if (type(i) == Fluid && !in_part(i))
          k += 0.5 * mass * load<Dim>(u, i).norm2();
      },
      out);
  return {in, out};
}

} // namespace detail

template <int Dim>
KineticEnergySplit kineticEnergyBelowAndAbove(const Particles<Dim>& p, double mass, double split) {
  auto x = p.position;
  const auto [below, above] = detail::kineticEnergyInAndOut(
      p, mass, KOKKOS_LAMBDA(int i) { return x(i, Dim - 1) < split; });
  return {below, above};
}

template <int Dim> double fastestDownwardSpeed(const Particles<Dim>& p) {
  auto u = p.velocity;
  auto type = p.type;
  double fastest = 0.0;
  Kokkos::parallel_reduce(
      "mpsk::CraterProbe::fastestDownward", Kokkos::RangePolicy<ExecSpace>(0, p.owned),
      KOKKOS_LAMBDA(int i, double& v) {
        if (type(i) == Fluid)
          v = math::max(v, -u(i, Dim - 1));
      },
      Kokkos::Max<double>(fastest));
  return math::max(fastest, 0.0); // Kokkos::Max starts from the lowest double: no fluid
}

template <int Dim>
FallingFluid fallingFluid(const Particles<Dim>& p, double mass, double threshold) {
  auto u = p.velocity;
  auto x = p.position;
  auto type = p.type;
  FallingFluid f;
  const auto falling = KOKKOS_LAMBDA(int i) {
    return -u(i, Dim - 1) > threshold;
  };
  std::tie(f.falling_kinetic, f.pool_kinetic) = detail::kineticEnergyInAndOut(p, mass, falling);
  double lowest = 0.0;
  Kokkos::parallel_reduce(
      "mpsk::CraterProbe::lowestFalling", Kokkos::RangePolicy<ExecSpace>(0, p.owned),
      KOKKOS_LAMBDA(int i, double& z) {
        if (type(i) == Fluid && falling(i))
          z = math::min(z, x(i, Dim - 1));
      },
      Kokkos::Min<double>(lowest));
  // Kokkos::Min starts from the largest double: that value means no falling fluid.
  f.lowest = lowest < std::numeric_limits<double>::max() ? lowest
                                                         : std::numeric_limits<double>::infinity();
  return f;
}

template double fastestDownwardSpeed<2>(const Particles<2>&);
template double fastestDownwardSpeed<3>(const Particles<3>&);
template FallingFluid fallingFluid<2>(const Particles<2>&, double, double);
template FallingFluid fallingFluid<3>(const Particles<3>&, double, double);
template KineticEnergySplit kineticEnergyBelowAndAbove<2>(const Particles<2>&, double, double);
template KineticEnergySplit kineticEnergyBelowAndAbove<3>(const Particles<3>&, double, double);

namespace detail {

// The crater probe as the run sees it (crater.csv): sampled after every step, so that the run's
// maximum depth is the per-step one, and written at every frame, with the kinetic energy of the
// fluid below the pool's surface (level + l0/2) and above it. Until contact (falling fluid within
// 1.5 l0 of the top layer's centres, a gap of half a spacing: wider than a step's travel at
// Courant 1) it also follows, every step, the pool's kinetic energy over the falling fluid's:
// a pool that is not at rest before the impact (issue 25: below 1 %).
template <int Dim> class CraterDepth final : public Probe<Dim> {
public:
  explicit CraterDepth(const Deck& d)
      : _probe(*d.crater, craterSurfaceLevel(d), d.re_number_density, d.l0),
        _mass(d.density * std::pow(d.l0, Dim)), _split(_probe.level() + 0.5 * d.l0),
        _contact_height(_probe.level() + 1.5 * d.l0) {}
  std::string file() const override { return "crater.csv"; }
  std::vector<std::string> columns() const override {
    return {"crater_depth", "crater_floor_z", "kinetic_energy_below_surface",
            "kinetic_energy_above_surface"};
  }
  void begin(const Simulation<Dim>& sim) override { _last = sample(sim); }
  void afterStep(const Simulation<Dim>& sim) override {
    _last = sample(sim);
    if (_last->found && (!_max_depth || _last->depth > *_max_depth)) {
      _max_depth = _last->depth;
      _max_time = sim.time();
    }
    if (!_contact) {
      const FallingFluid f = falling(sim);
      if (f.lowest < _contact_height) {
        _contact = sim.time();
        return;
      }
      if (f.falling_kinetic > 0.0 &&
          (!_pool_ratio || f.pool_kinetic / f.falling_kinetic > *_pool_ratio)) {
        _pool_ratio = f.pool_kinetic / f.falling_kinetic;
        _pool_ratio_time = sim.time();
      }
    }
  }
  std::vector<double> row(const Simulation<Dim>& sim) override {
    if (!_last)
      return {};
    const KineticEnergySplit e = energies(sim);
    return {_last->depth, _last->z_min, e.below, e.above};
  }
  void save(Checkpoint& c) const override {
    if (_max_depth) {
      c.scalars["max_crater_depth"] = *_max_depth;
      c.scalars["max_crater_time"] = _max_time;
    }
    if (_contact)
      c.scalars["crater_contact_time"] = *_contact;
    if (_pool_ratio) {
      c.scalars["pool_kinetic_ratio"] = *_pool_ratio;
      c.scalars["pool_kinetic_ratio_time"] = _pool_ratio_time;
    }
    if (_last) {
      c.scalars["crater_depth"] = _last->depth;
      c.scalars["crater_z_min"] = _last->z_min;
      c.scalars["crater_found"] = _last->found ? 1.0 : 0.0;
    }
  }
  void restore(const Checkpoint& c) override {
    if (c.has("max_crater_depth")) {
      _max_depth = c.scalar("max_crater_depth");
      _max_time = c.scalar("max_crater_time");
    }
    if (c.has("crater_depth"))
      _last = CraterSample{c.scalar("crater_depth"), c.scalar("crater_z_min"),
                           c.scalar("crater_found") != 0.0};
    if (c.has("crater_contact_time"))
      _contact = c.scalar("crater_contact_time");
    if (c.has("pool_kinetic_ratio")) {
      _pool_ratio = c.scalar("pool_kinetic_ratio");
      _pool_ratio_time = c.scalar("pool_kinetic_ratio_time");
    }
  }
  std::string summary() const override {
    if (!_max_depth)
      return {};
    char line[320];
    int n =
        std::snprintf(line, sizeof line, "crater: maximum depth %.4g mm at t = %.4g s (crater.csv)",
                      1e3 * *_max_depth, _max_time);
    if (_pool_ratio && n > 0 && n < int(sizeof line))
      std::snprintf(
          line + n, sizeof line - n,
          "\ncrater: pool kinetic energy before contact at most %.4g %% of the falling "
          "fluid's (at t = %.4g s; contact, falling fluid within 1.5 l0 of the top layer, at "
          "t = %.4g s)",
          100.0 * *_pool_ratio, _pool_ratio_time, _contact ? *_contact : NAN);
    return line;
  }

private:
  CraterSample sample(const Simulation<Dim>& sim) const {
    CraterSample s = _probe.sample(sim.particles(), sim.neighbours().list());
    if (!sim.halo())
      return s;
    // The lowest open floor over every rank (a rank without one offers +infinity).
    const double inf = std::numeric_limits<double>::infinity();
    const double z = sim.globalMin(s.found ? s.z_min : inf);
    s.found = z < inf;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    s.z_min = s.found ? z : nan;
    s.depth = s.found ? _probe.level() - z : nan;
    return s;
  }

  KineticEnergySplit energies(const Simulation<Dim>& sim) const {
    const KineticEnergySplit e = kineticEnergyBelowAndAbove(sim.particles(), _mass, _split);
    return {sim.globalSum(e.below), sim.globalSum(e.above)};
  }
  FallingFluid falling(const Simulation<Dim>& sim) const {
    const double threshold = 0.5 * sim.globalMax(fastestDownwardSpeed(sim.particles()));
    const FallingFluid f = fallingFluid(sim.particles(), _mass, threshold);
    return {sim.globalSum(f.pool_kinetic), sim.globalSum(f.falling_kinetic),
            sim.globalMin(f.lowest)};
  }

  CraterProbe<Dim> _probe;
  double _mass, _split, _contact_height;
  std::optional<CraterSample> _last;
  std::optional<double> _max_depth, _contact, _pool_ratio;
  double _max_time = 0.0, _pool_ratio_time = 0.0;
};

} // namespace detail

template <int Dim> std::unique_ptr<Probe<Dim>> makeCraterDepth(const Deck& d) {
  return std::make_unique<detail::CraterDepth<Dim>>(d);
}

template std::unique_ptr<Probe<2>> makeCraterDepth<2>(const Deck&);
template std::unique_ptr<Probe<3>> makeCraterDepth<3>(const Deck&);

} // namespace mpsk
