#include "mpsk/parallel/halo.hpp"

#include "mpsk/config/deck_error.hpp"
#include "mpsk/core/errors.hpp"

#include <mpi.h>
#if defined(OPEN_MPI) && __has_include(<mpi-ext.h>)
#include <mpi-ext.h> // MPIX_Query_cuda_support
#endif

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace mpsk {

using Policy = Kokkos::RangePolicy<ExecSpace>;

namespace {

// Whether MPI can read and write this build's View memory: 1 yes, 0 no, -1 the library does not
// say (only OpenMPI answers the question for CUDA).
int mpiReadsViewMemory() {
  if (Kokkos::SpaceAccessibility<Kokkos::HostSpace, MemSpace>::accessible)
    return 1;
#if defined(MPIX_CUDA_AWARE_SUPPORT) && MPIX_CUDA_AWARE_SUPPORT
  return MPIX_Query_cuda_support() == 1 ? 1 : 0;
#elif defined(MPIX_CUDA_AWARE_SUPPORT)
  return 0; // an OpenMPI built without CUDA (Debian's)
#else
  return -1;
#endif
}

} // namespace

HaloTransfer chooseHaloTransfer(const std::string& requested) {
  if (requested == "host")
    return HaloTransfer::Host;
  const int readable = mpiReadsViewMemory();
  if (requested == "auto")
    return readable == 1 ? HaloTransfer::Direct : HaloTransfer::Host;
  if (requested == "direct") {
    if (readable == 0)
      throw std::invalid_argument(
          "halo transfer \"direct\": this MPI library cannot read " +
          std::string(MemSpace::name()) +
          " memory (it was built without CUDA support); use \"auto\" or \"host\"");
    return HaloTransfer::Direct; // -1: the user vouches for the library
  }
  throw std::invalid_argument("halo transfer \"" + requested +
                              "\": expected \"auto\", \"direct\" or \"host\"");
}

const char* describe(HaloTransfer t) {
  return t == HaloTransfer::Direct ? "MPI reads the buffers in place" : "staged through the host";
}

namespace detail {

// Cuts `axis` at the particle-count quantiles, between two lattice planes; a periodic axis
// becomes a ring whose outer cuts are the domain's faces.
SlabLayout cutAxis(const AxisCounts& counts, int ranks, const std::array<Vec3, 2>& domain, int axis,
                   double halo, bool periodic) {
  SlabLayout s;
  s.halo = halo;
  s.axis = axis;
  s.ring = periodic;
  s.lo = domain[0][axis];
  s.hi = domain[1][axis];
  std::vector<double> x;     // the distinct coordinates, increasing
  std::vector<long> first{}; // the sorted index of each one's first particle, then n
  long n = 0;
  for (const auto& [at, by_type] : counts.sorted(axis)) {
    x.push_back(at);
    first.push_back(n);
    n += by_type[0] + by_type[1] + by_type[2];
  }
  first.push_back(n);
  const double inf = std::numeric_limits<double>::infinity();
  s.cuts.assign(ranks + 1, periodic ? s.lo : -inf);
  s.cuts[ranks] = periodic ? s.hi : inf;
  for (int r = 1; r < ranks && n > 0; ++r) {
    // The first distinct coordinate at or after the quantile, and the one below it.
    long q = std::min(n - 1, n * r / ranks);
    std::size_t k = std::upper_bound(first.begin(), first.end() - 1, q) - first.begin() - 1;
    if (q > first[k])
      q = first[++k];
    s.cuts[r] = q == 0 || q >= n ? x[q == 0 ? 0 : x.size() - 1] : 0.5 * (x[k - 1] + x[k]);
  }
  return s;
}

// The thinnest slab that has two faces (a row's outer slabs are open).
double thinnest(const std::vector<double>& cuts, bool ring) {
  double t = std::numeric_limits<double>::infinity();
  for (std::size_t r = ring ? 0 : 1; r + (ring ? 1 : 2) < cuts.size(); ++r)
    t = std::min(t, cuts[r + 1] - cuts[r]);
  return t;
}

// How thick every slab must be: one halo, so that ghosts come from the neighbours only; two on a
// ring of two, whose neighbours are one rank.
double thinnestAllowed(const SlabLayout& s) {
  return s.ring && s.cuts.size() == 3 ? 2.0 * s.halo : s.halo;
}

// The slab holding coordinate x (outer slabs take what lies beyond them).
int slabHolding(const std::vector<double>& cuts, double x) {
  return int(std::upper_bound(cuts.begin() + 1, cuts.end() - 1, x) - cuts.begin()) - 1;
}

} // namespace detail

void AxisCounts::add(const double* x, int type) {
  for (int d = 0; d < dim; ++d)
    ++at[d][x[d]][type];
}

std::array<Vec3, 2> AxisCounts::bounds() const {
  std::array<Vec3, 2> b{Vec3{0, 0, 0}, Vec3{0, 0, 0}};
  for (int d = 0; d < dim; ++d) {
    const auto [lo, hi] = std::minmax_element(
        at[d].begin(), at[d].end(), [](const auto& a, const auto& c) { return a.first < c.first; });
    if (lo != at[d].end())
      b[0][d] = lo->first, b[1][d] = hi->first;
  }
  return b;
}

std::vector<std::pair<double, std::array<long, 3>>> AxisCounts::sorted(int d) const {
  std::vector<std::pair<double, std::array<long, 3>>> v(at[d].begin(), at[d].end());
  std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return v;
}

AxisCounts axisCounts(const ParticleSeed& seed) {
  AxisCounts c;
  c.dim = seed.dim;
  for (std::size_t i = 0; i < seed.count(); ++i)
    c.add(&seed.position[i * seed.dim], seed.type[i]);
  return c;
}

SlabLayout chooseSlabs(const ParticleSeed& seed, int ranks, const std::array<Vec3, 2>& domain,
                       const std::array<bool, 3>& periodic, double halo, int axis) {
  return chooseSlabs(axisCounts(seed), ranks, domain, periodic, halo, axis);
}

SlabLayout chooseSlabs(const AxisCounts& counts, int ranks, const std::array<Vec3, 2>& domain,
                       const std::array<bool, 3>& periodic, double halo, int axis) {
  // Of the axes allowed, the cut that copies the fewest ghosts.
  std::optional<SlabLayout> best;
  long best_ghosts = 0;
  double thinnest = 0.0, needed = 0.0;
  int tried = -1;
  for (int d = 0; d < counts.dim; ++d) {
    if (axis >= 0 && d != axis)
      continue;
    SlabLayout s = detail::cutAxis(counts, ranks, domain, d, halo, periodic[d]);
    const double t = detail::thinnest(s.cuts, s.ring);
    if (tried < 0 || t > thinnest) {
      thinnest = t;
      needed = detail::thinnestAllowed(s);
      tried = d;
    }
    if (!(t >= detail::thinnestAllowed(s)))
      continue;
    long ghosts = 0;
    for (const auto& c : slabCounts(counts, s))
      ghosts += c[1];
    if (!best || ghosts < best_ghosts) {
      best = std::move(s);
      best_ghosts = ghosts;
    }
  }
  if (!best) {
    std::ostringstream m;
    m << "a domain decomposition over " << ranks << " ranks cuts "
      << (axis >= 0 ? std::string("xyz").substr(axis, 1) : std::string("every axis"))
      << " into slabs thinner than " << (needed > halo ? "twice " : "") << "the neighbour cutoff ("
      << halo << " m; the thickest cut, along "
      << "xyz"[tried] << ", leaves one of " << thinnest << " m): run on fewer ranks"
      << (axis >= 0 ? " or cut another axis (--slab-axis)" : "");
    throw DeckError(m.str());
  }
  return *best;
}

int slabOwning(const SlabLayout& s, const double* x) {
  return detail::slabHolding(s.cuts, x[s.axis]);
}

int slabAxisNamed(const std::string& name, int dim) {
  if (name == "auto")
    return -1;
  const std::string axes = std::string("xyz").substr(0, dim);
  if (name.size() == 1 && axes.find(name[0]) != std::string::npos)
    return int(axes.find(name[0]));
  std::string expected;
  for (char a : axes)
    expected += std::string("\"") + a + "\", ";
  throw std::invalid_argument("slab axis \"" + name + "\": expected " + expected + "or \"auto\"");
}

std::string describe(const SlabLayout& s) {
  const int ranks = int(s.cuts.size()) - 1;
  std::ostringstream m;
  m << ranks << " slabs along "
    << "xyz"[s.axis] << ", cut at ";
  for (int r = 1; r < ranks; ++r)
    m << (r > 1 ? ", " : "") << s.cuts[r];
  m << " m";
  if (s.ring)
    m << ", a ring ("
      << "xyz"[s.axis] << " is periodic)";
  return m.str();
}

namespace detail {

// Calls hold(rank, owned, particles by type) for the slab owning the particles at each
// coordinate of the cut axis and each slab they are ghosts of (a ring's end slabs border each
// other; a row's outer faces are at infinity).
template <class F> void forEachHolder(const AxisCounts& counts, const SlabLayout& s, F&& hold) {
  const int ranks = int(s.cuts.size()) - 1;
  for (const auto& [x, by_type] : counts.at[s.axis]) {
    const int r = slabHolding(s.cuts, x);
    hold(r, true, by_type);
    if ((r > 0 || s.ring) && x < s.cuts[r] + s.halo)
      hold(r > 0 ? r - 1 : ranks - 1, false, by_type);
    if ((r + 1 < ranks || s.ring) && x >= s.cuts[r + 1] - s.halo)
      hold(r + 1 < ranks ? r + 1 : 0, false, by_type);
  }
}

} // namespace detail

std::vector<std::array<long, 2>> slabCounts(const AxisCounts& counts, const SlabLayout& s) {
  std::vector<std::array<long, 2>> held(s.cuts.size() - 1, {0, 0});
  detail::forEachHolder(counts, s, [&](int r, bool owned, const std::array<long, 3>& n) {
    held[r][owned ? 0 : 1] += n[0] + n[1] + n[2];
  });
  return held;
}

std::vector<std::array<long, 2>> slabCounts(const ParticleSeed& seed, const SlabLayout& s) {
  return slabCounts(axisCounts(seed), s);
}

std::vector<SceneCounts> slabScenes(const AxisCounts& counts, const SlabLayout& s) {
  std::vector<SceneCounts> held(s.cuts.size() - 1);
  detail::forEachHolder(counts, s, [&](int r, bool, const std::array<long, 3>& n) {
    held[r].fluid += n[Fluid];
    held[r].wall += n[Wall];
    held[r].dummy += n[Dummy];
  });
  return held;
}

std::vector<SceneCounts> slabScenes(const ParticleSeed& seed, const SlabLayout& s) {
  return slabScenes(axisCounts(seed), s);
}

std::array<double, 2> slabBinned(const SlabLayout& s, int rank) {
  const double lo = s.cuts[rank] - 2.0 * s.halo, hi = s.cuts[rank + 1] + 2.0 * s.halo;
  const double inf = std::numeric_limits<double>::infinity();
  if (s.ring && !(lo > s.lo && hi < s.hi))
    return {-inf, inf}; // a stretch that reaches a periodic face would have to wrap
  return {lo, hi};
}

std::array<Vec3, 2> slabBinned(const SlabLayout& s, int rank, const std::array<Vec3, 2>& domain) {
  std::array<Vec3, 2> b = domain;
  const auto [lo, hi] = slabBinned(s, rank);
  b[0][s.axis] = std::max(domain[0][s.axis], lo);
  b[1][s.axis] = std::min(domain[1][s.axis], hi);
  return b;
}

ParticleSeed slabSeed(const ParticleSeed& seed, const SlabLayout& s, int rank,
                      std::vector<int>& ids) {
  ParticleSeed out;
  out.dim = seed.dim;
  ids.clear();
  for (std::size_t i = 0; i < seed.count(); ++i) {
    if (detail::slabHolding(s.cuts, seed.position[i * seed.dim + s.axis]) != rank)
      continue;
    ids.push_back(static_cast<int>(i));
    out.type.push_back(seed.type[i]);
    for (int d = 0; d < seed.dim; ++d) {
      out.position.push_back(seed.position[i * seed.dim + d]);
      out.velocity.push_back(seed.velocity[i * seed.dim + d]);
    }
  }
  return out;
}

namespace detail {

// Adds the wall time of a scope to a total.
struct Stopwatch {
  double& total;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  ~Stopwatch() {
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

// A particle as it travels: the fields of the table that travel, then the carried model state.
template <int Dim> int recordFields() {
  return Particles<Dim>::travellingComponents();
}

using HostDoubles = Kokkos::View<double*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>;

// The first n entries of a View.
Scalars head(const Scalars& v, std::size_t n) {
  return Kokkos::subview(v, Kokkos::make_pair(std::size_t(0), n));
}

// Where MPI finds n doubles packed into `packed`: the View itself, or its copy in `host`.
const double* sendable(HaloTransfer t, const Scalars& packed, std::size_t n,
                       std::vector<double>& host) {
  if (t == HaloTransfer::Direct) {
    Kokkos::fence(); // MPI reads what the kernel wrote
    return packed.data();
  }
  host.resize(n);
  Kokkos::deep_copy(HostDoubles(host.data(), n), head(packed, n));
  return host.data();
}

// Where MPI writes n doubles bound for `incoming`: the View itself, or `host` (see `landed`).
double* receivable(HaloTransfer t, const Scalars& incoming, std::size_t n,
                   std::vector<double>& host) {
  if (t == HaloTransfer::Direct)
    return incoming.data();
  host.resize(n);
  return host.data();
}

// Moves what MPI wrote into `host` to `incoming` (HaloTransfer::Host).
void landed(HaloTransfer t, const Scalars& incoming, const std::vector<double>& host) {
  if (t == HaloTransfer::Host)
    Kokkos::deep_copy(head(incoming, host.size()),
                      Kokkos::View<const double*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(
                          host.data(), host.size()));
}

// A View of at least n doubles (never empty, so that its data pointer is valid).
void ensure(Scalars& v, std::size_t n, const char* label) {
  if (v.extent(0) < std::max<std::size_t>(n, 1))
    v = Scalars(Kokkos::view_alloc(Kokkos::WithoutInitializing, std::string(label)), n + n / 8 + 1);
}

template <int Dim>
void packRecords(const Particles<Dim>& p, const Indices& which, int count, int width,
                 const std::vector<Scalars*>& carried, const Scalars& buf) {
  Kokkos::parallel_for(
      "mpsk::Halo::pack", Policy(0, count), KOKKOS_LAMBDA(int k) {
        const int i = which(k);
        double* r = &buf(std::size_t(k) * width);
        p.forEachTravellingValue(i, [&](int c, const auto& value) { r[c] = value; });
      });
  for (std::size_t e = 0; e < carried.size(); ++e) {
    auto c = *carried[e];
    const int f = recordFields<Dim>() + int(e);
    Kokkos::parallel_for(
        "mpsk::Halo::packCarried", Policy(0, count),
        KOKKOS_LAMBDA(int k) { buf(std::size_t(k) * width + f) = c(which(k)); });
  }
}

template <int Dim>
void unpackRecords(Particles<Dim>& p, int at, int count, int width,
                   const std::vector<Scalars*>& carried, const Scalars& buf) {
  const Particles<Dim> q = p; // a kernel's copy of the arrays
  Kokkos::parallel_for(
      "mpsk::Halo::unpack", Policy(0, count), KOKKOS_LAMBDA(int k) {
        const int i = at + k;
        const double* r = &buf(std::size_t(k) * width);
        q.forEachTravellingValue(
            i, [&](int c, auto& value) { value = std::decay_t<decltype(value)>(r[c]); });
      });
  for (std::size_t e = 0; e < carried.size(); ++e) {
    auto c = *carried[e];
    const int f = recordFields<Dim>() + int(e);
    Kokkos::parallel_for(
        "mpsk::Halo::unpackCarried", Policy(0, count),
        KOKKOS_LAMBDA(int k) { c(at + k) = buf(std::size_t(k) * width + f); });
  }
}

// Sends `to_left` / `to_right` and receives `from_left` / `from_right` (sized by the caller).
void swapWithNeighbours(int left, int right, const double* to_left, int n_to_left,
                        const double* to_right, int n_to_right, double* from_left, int n_from_left,
                        double* from_right, int n_from_right) {
  MPI_Sendrecv(to_left, n_to_left, MPI_DOUBLE, left, 1, from_right, n_from_right, MPI_DOUBLE, right,
               1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  MPI_Sendrecv(to_right, n_to_right, MPI_DOUBLE, right, 2, from_left, n_from_left, MPI_DOUBLE, left,
               2, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}

void swapCounts(int left, int right, int to_left, int to_right, int& from_left, int& from_right) {
  from_left = from_right = 0;
  MPI_Sendrecv(&to_left, 1, MPI_INT, left, 3, &from_right, 1, MPI_INT, right, 3, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
  MPI_Sendrecv(&to_right, 1, MPI_INT, right, 4, &from_left, 1, MPI_INT, left, 4, MPI_COMM_WORLD,
               MPI_STATUS_IGNORE);
}

// The records of particles `which`, packed into a View.
template <int Dim>
Scalars recordsOf(const Particles<Dim>& p, const std::vector<Scalars*>& carried,
                  const std::vector<int>& which, int width) {
  const int n = int(which.size());
  Scalars buf;
  ensure(buf, std::size_t(n) * width, "mpsk::Halo::records");
  if (n == 0)
    return buf;
  Indices list(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Halo::list"), n);
  Kokkos::deep_copy(list, Kokkos::View<const int*, Kokkos::HostSpace>(which.data(), n));
  packRecords(p, list, n, width, carried, buf);
  return buf;
}

// Appends `got` records of `in` at index `at`, growing the arrays (and the carried ones) as
// needed.
template <int Dim>
void appendRecords(Particles<Dim>& p, const std::vector<Scalars*>& carried, const Scalars& in,
                   int got, int width, int at) {
  const int need = at + got;
  if (need > p.capacity())
    p.reserve(need + need / 8);
  for (Scalars* c : carried) // a model's arrays may be shorter than the particles' capacity
    growKeeping(*c, p.capacity(), at);
  if (got > 0)
    unpackRecords(p, at, got, width, carried, in);
}

// Sends the records of `which` (the first `to_left` of them to the left) and appends what the
// neighbours send at index `at`; returns how many arrived.
template <int Dim>
int tradeRecords(Particles<Dim>& p, const std::vector<Scalars*>& carried,
                 const std::vector<int>& which, int to_left, int left, int right, int at,
                 int* arrived_left, HaloTransfer transfer) {
  const int width = recordFields<Dim>() + int(carried.size());
  const int to_right = int(which.size()) - to_left;
  int from_left = 0, from_right = 0;
  swapCounts(left, right, to_left, to_right, from_left, from_right);
  const Scalars packed = recordsOf(p, carried, which, width);
  const std::size_t got = std::size_t(from_left + from_right) * width;
  Scalars incoming;
  ensure(incoming, got, "mpsk::Halo::records");
  std::vector<double> out_host, in_host;
  const double* out = sendable(transfer, packed, which.size() * width, out_host);
  double* in = receivable(transfer, incoming, got, in_host);
  swapWithNeighbours(left, right, out, to_left * width, out + std::size_t(to_left) * width,
                     to_right * width, in, from_left * width, in + std::size_t(from_left) * width,
                     from_right * width);
  landed(transfer, incoming, in_host);
  appendRecords(p, carried, incoming, from_left + from_right, width, at);
  *arrived_left = from_left;
  return from_left + from_right;
}

// Per owned particle (on the host): bit 1 below lo, bit 2 at or above hi; both in a slab
// thinner than two halos.
constexpr int near_left = 1, near_right = 2;
template <int Dim>
std::vector<int> slabSide(const Particles<Dim>& p, int axis, double lo, double hi) {
  Indices side(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Halo::side"), p.owned);
  auto x = p.position;
  Kokkos::parallel_for(
      "mpsk::Halo::classify", Policy(0, p.owned), KOKKOS_LAMBDA(int i) {
        const double c = x(i, axis);
        side(i) = (c < lo ? near_left : 0) | (c >= hi ? near_right : 0);
      });
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), side);
  return std::vector<int>(h.data(), h.data() + p.owned);
}

// The rank whose slab holds each owned particle (on the host).
template <int Dim> std::vector<int> slabOf(const Particles<Dim>& p, const SlabLayout& s) {
  Kokkos::View<double*, MemSpace> cuts("mpsk::Halo::cuts", s.cuts.size());
  Kokkos::deep_copy(cuts,
                    Kokkos::View<const double*, Kokkos::HostSpace>(s.cuts.data(), s.cuts.size()));
  const int ranks = int(s.cuts.size()) - 1, axis = s.axis;
  Indices dest(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Halo::dest"), p.owned);
  auto x = p.position;
  Kokkos::parallel_for(
      "mpsk::Halo::slabOf", Policy(0, p.owned), KOKKOS_LAMBDA(int i) {
        const double c = x(i, axis);
        int r = 0;
        while (r + 1 < ranks && c >= cuts(r + 1))
          ++r;
        dest(i) = r;
      });
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), dest);
  return std::vector<int>(h.data(), h.data() + p.owned);
}

template <int Dim>
std::vector<long> histogram(const Particles<Dim>& p, int axis, double lo, double hi, int bins) {
  Kokkos::View<long*, MemSpace> counts("mpsk::Halo::histogram", bins);
  auto x = p.position;
  const double scale = bins / (hi - lo);
  Kokkos::parallel_for(
      "mpsk::Halo::histogram", Policy(0, p.owned), KOKKOS_LAMBDA(int i) {
        int b = int((x(i, axis) - lo) * scale);
        b = b < 0 ? 0 : (b >= bins ? bins - 1 : b);
        Kokkos::atomic_add(&counts(b), 1L); // atomic_increment: deprecated in Kokkos 4
      });
  auto h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), counts);
  return std::vector<long>(h.data(), h.data() + bins);
}

template <class V> void packValues(const V& v, const Indices& send, int count, const Scalars& buf) {
  const int w = V::rank == 2 ? int(v.extent(1)) : 1;
  Kokkos::parallel_for(
      "mpsk::Halo::packGhosts", Policy(0, count), KOKKOS_LAMBDA(int k) {
        for (int d = 0; d < w; ++d)
          buf(std::size_t(k) * w + d) = double(v.access(send(k), d));
      });
}

template <class V> void unpackValues(const V& v, int at, int count, const Scalars& buf) {
  const int w = V::rank == 2 ? int(v.extent(1)) : 1;
  using T = typename V::non_const_value_type;
  Kokkos::parallel_for(
      "mpsk::Halo::unpackGhosts", Policy(0, count), KOKKOS_LAMBDA(int k) {
        for (int d = 0; d < w; ++d)
          v.access(at + k, d) = T(buf(std::size_t(k) * w + d));
      });
}

} // namespace detail

template <int Dim>
SlabHalo<Dim>::SlabHalo(SlabLayout layout, int rank, int ranks, HaloTransfer transfer)
    : _layout(std::move(layout)), _rank(rank), _ranks(ranks),
      _left(rank > 0 ? rank - 1 : (_layout.ring ? ranks - 1 : MPI_PROC_NULL)),
      _right(rank + 1 < ranks ? rank + 1 : (_layout.ring ? 0 : MPI_PROC_NULL)),
      _transfer(transfer) {}

template <int Dim> void SlabHalo<Dim>::migrate(Particles<Dim>& p, const Carried& carried) {
  const detail::Stopwatch clock{_seconds};
  p.count = p.owned; // ghosts are rebuilt after the move
  const std::vector<int> dest = detail::slabOf(p, _layout);
  // Leavers grouped by the rank they entered (usually a neighbour; any after a re-cut).
  std::vector<int> leave, stay, to(_ranks, 0);
  for (int i = 0; i < p.owned; ++i)
    if (dest[i] == _rank)
      stay.push_back(i);
    else
      ++to[dest[i]];
  std::vector<int> start(_ranks + 1, 0);
  for (int r = 0; r < _ranks; ++r)
    start[r + 1] = start[r] + to[r];
  leave.resize(start[_ranks]);
  {
    std::vector<int> cursor(start.begin(), start.end() - 1);
    for (int i = 0; i < p.owned; ++i)
      if (dest[i] != _rank)
        leave[cursor[dest[i]]++] = i;
  }
  std::vector<int> from(_ranks, 0);
  MPI_Alltoall(to.data(), 1, MPI_INT, from.data(), 1, MPI_INT, MPI_COMM_WORLD);
  const int width = detail::recordFields<Dim>() + int(carried.size());
  const int kept = int(stay.size()), sent = int(leave.size());
  int got = 0;
  std::vector<int> send_counts(_ranks), send_starts(_ranks), recv_counts(_ranks),
      recv_starts(_ranks);
  for (int r = 0; r < _ranks; ++r) {
    send_counts[r] = to[r] * width;
    send_starts[r] = start[r] * width;
    recv_counts[r] = from[r] * width;
    recv_starts[r] = got * width;
    got += from[r];
  }
  // The leavers' records first, then the stayers close ranks.
  const Scalars packed = detail::recordsOf(p, carried, leave, width);
  if (sent > 0) {
    Indices perm(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Halo::perm"), kept);
    Kokkos::deep_copy(perm, Kokkos::View<const int*, Kokkos::HostSpace>(stay.data(), kept));
    p.permute(perm);
    for (Scalars* c : carried)
      *c = permuted(*c, perm);
  }
  Scalars incoming;
  detail::ensure(incoming, std::size_t(got) * width, "mpsk::Halo::records");
  std::vector<double> out_host, in_host;
  const double* out = detail::sendable(_transfer, packed, std::size_t(sent) * width, out_host);
  double* in = detail::receivable(_transfer, incoming, std::size_t(got) * width, in_host);
  MPI_Alltoallv(out, send_counts.data(), send_starts.data(), MPI_DOUBLE, in, recv_counts.data(),
                recv_starts.data(), MPI_DOUBLE, MPI_COMM_WORLD);
  detail::landed(_transfer, incoming, in_host);
  detail::appendRecords(p, carried, incoming, got, width, kept);
  const int need = kept + got;
  p.count = p.owned = _owned = need;
}

template <int Dim> bool SlabHalo<Dim>::rebalance(Particles<Dim>& p, const Carried& carried) {
  p.count = p.owned;
  const long mine = p.owned;
  long most = 0, total = 0;
  MPI_Allreduce(&mine, &most, 1, MPI_LONG, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(&mine, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  if (total == 0)
    return false;
  ++_balance_checks;
  _worst_imbalance = std::max(_worst_imbalance, double(most) * _ranks / double(total));
  if (double(most) * _ranks <= (1.0 + _layout.tolerance) * double(total))
    return false;
  // A histogram of the axis coordinates over every rank, in bins a quarter of the halo wide.
  const double lo = _layout.lo, hi = _layout.hi;
  const int bins = std::max(1, int(std::ceil(4.0 * (hi - lo) / _layout.halo)));
  const std::vector<long> local = detail::histogram(p, _layout.axis, lo, hi, bins);
  std::vector<long> counts(bins);
  MPI_Allreduce(local.data(), counts.data(), bins, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  std::vector<double> cuts(_ranks + 1);
  cuts[0] = _layout.cuts[0];
  cuts[_ranks] = _layout.cuts[_ranks];
  long below = 0;
  int r = 1;
  for (int b = 0; b < bins && r < _ranks; ++b) {
    below += counts[b];
    while (r < _ranks && below * _ranks >= long(r) * total)
      cuts[r++] = lo + (hi - lo) * (b + 1) / bins;
  }
  for (; r < _ranks; ++r)
    cuts[r] = hi;
  // Cuts at bin ends can leave a slab up to a bin short of the halo: push them apart, the last
  // inner one first (a row's outer slabs may be as thin as they come).
  const double need = detail::thinnestAllowed(_layout) * (1.0 + 1e-12);
  for (int k = 1; k < _ranks; ++k)
    if (k > 1 || _layout.ring)
      cuts[k] = std::max(cuts[k], cuts[k - 1] + need);
  for (int k = _ranks - 1; k >= 1; --k)
    if (k < _ranks - 1 || _layout.ring)
      cuts[k] = std::min(cuts[k], cuts[k + 1] - need);
  if (!(detail::thinnest(cuts, _layout.ring) >= detail::thinnestAllowed(_layout)))
    return false; // a slab thinner than the halo: keep the old cuts
  _layout.cuts = cuts;
  migrate(p, carried);
  return true;
}

template <int Dim> void SlabHalo<Dim>::buildGhosts(Particles<Dim>& p, const Carried& carried) {
  const detail::Stopwatch clock{_seconds};
  p.count = p.owned;
  _owned = p.owned;
  const double lo = _layout.cuts[_rank], hi = _layout.cuts[_rank + 1];
  const auto side = detail::slabSide(p, _layout.axis, lo + _layout.halo, hi - _layout.halo);
  std::vector<int> send;
  if (_left != MPI_PROC_NULL)
    for (int i = 0; i < p.owned; ++i)
      if (side[i] & detail::near_left)
        send.push_back(i);
  _send_left = int(send.size());
  if (_right != MPI_PROC_NULL)
    for (int i = 0; i < p.owned; ++i)
      if (side[i] & detail::near_right)
        send.push_back(i);
  _send_right = int(send.size()) - _send_left;
  const int got = detail::tradeRecords(p, carried, send, _send_left, _left, _right, p.owned,
                                       &_ghosts_left, _transfer);
  _ghosts_right = got - _ghosts_left;
  p.count = p.owned + got;
  if (int(_send.extent(0)) < int(send.size()))
    _send = Indices(Kokkos::view_alloc(Kokkos::WithoutInitializing, "mpsk::Halo::send"),
                    send.size() + send.size() / 8 + 1);
  Kokkos::deep_copy(Kokkos::subview(_send, Kokkos::make_pair(std::size_t(0), send.size())),
                    Kokkos::View<const int*, Kokkos::HostSpace>(send.data(), send.size()));
  _send_host = std::move(send);
}

template <int Dim> template <class V> void SlabHalo<Dim>::exchange(const V& v) const {
  const detail::Stopwatch clock{_seconds};
  const int w = V::rank == 2 ? int(v.extent(1)) : 1;
  const std::size_t sent = std::size_t(_send_left + _send_right) * w,
                    got = std::size_t(ghosts()) * w;
  detail::ensure(_outgoing, sent, "mpsk::Halo::outgoing");
  detail::ensure(_incoming, got, "mpsk::Halo::incoming");
  detail::packValues(v, _send, _send_left + _send_right, _outgoing);
  const double* out = detail::sendable(_transfer, _outgoing, sent, _out_host);
  double* in = detail::receivable(_transfer, _incoming, got, _in_host);
  detail::swapWithNeighbours(_left, _right, out, _send_left * w, out + std::size_t(_send_left) * w,
                             _send_right * w, in, _ghosts_left * w,
                             in + std::size_t(_ghosts_left) * w, _ghosts_right * w);
  detail::landed(_transfer, _incoming, _in_host);
  detail::unpackValues(v, _owned, ghosts(), _incoming);
}

template <int Dim> void SlabHalo<Dim>::refresh(const Indices& v) const {
  exchange(v);
}
template <int Dim> void SlabHalo<Dim>::refresh(const Scalars& v) const {
  exchange(v);
}
template <int Dim> void SlabHalo<Dim>::refresh(const Vectors<2>& v) const {
  exchange(v);
}
template <int Dim> void SlabHalo<Dim>::refresh(const Vectors<3>& v) const {
  exchange(v);
}

template <int Dim> void SlabHalo<Dim>::refreshHost(double* v) const {
  const detail::Stopwatch clock{_seconds};
  std::vector<double> out(_send_host.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    out[k] = v[_send_host[k]];
  detail::swapWithNeighbours(_left, _right, out.data(), _send_left, out.data() + _send_left,
                             _send_right, v + _owned, _ghosts_left, v + _owned + _ghosts_left,
                             _ghosts_right);
}

template <int Dim> long SlabHalo<Dim>::sum(long v) const {
  long all = 0;
  MPI_Allreduce(&v, &all, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return all;
}
template <int Dim> double SlabHalo<Dim>::sum(double v) const {
  double all = 0;
  MPI_Allreduce(&v, &all, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return all;
}

template <int Dim> double SlabHalo<Dim>::min(double v) const {
  double all = 0;
  MPI_Allreduce(&v, &all, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return all;
}

template <int Dim> std::vector<long> SlabHalo<Dim>::gatherCounts(long n) const {
  std::vector<long> all(_rank == 0 ? _ranks : 0);
  MPI_Gather(&n, 1, MPI_LONG, all.data(), 1, MPI_LONG, 0, MPI_COMM_WORLD);
  return all;
}

template <int Dim>
std::vector<double> SlabHalo<Dim>::gatherInSeedOrder(const std::vector<double>& local, int width,
                                                     const Indices& ids) const {
  const int n = _owned;
  std::vector<int> counts(_ranks), starts(_ranks), values(_ranks), value_starts(_ranks);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < _ranks; ++r) {
    starts[r] = total;
    values[r] = counts[r] * width;
    value_starts[r] = total * width;
    total += counts[r];
  }
  std::vector<double> id(_rank == 0 ? total : 0), all(_rank == 0 ? std::size_t(total) * width : 0);
  const std::vector<double> mine = hostCopy(ids, n);
  MPI_Gatherv(mine.data(), n, MPI_DOUBLE, id.data(), counts.data(), starts.data(), MPI_DOUBLE, 0,
              MPI_COMM_WORLD);
  MPI_Gatherv(local.data(), n * width, MPI_DOUBLE, all.data(), values.data(), value_starts.data(),
              MPI_DOUBLE, 0, MPI_COMM_WORLD);
  if (_rank != 0)
    return {};
  // Sorted by seed index (particles removed on leaving the domain leave gaps).
  std::vector<int> order(total);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return id[a] < id[b]; });
  std::vector<double> ordered(all.size());
  for (int k = 0; k < total; ++k)
    for (int d = 0; d < width; ++d)
      ordered[std::size_t(k) * width + d] = all[std::size_t(order[k]) * width + d];
  return ordered;
}

template <int Dim>
FrameData SlabHalo<Dim>::gather(const FrameData& local, const Indices& ids) const {
  FrameData f;
  f.dim = local.dim;
  f.step = local.step;
  f.time = local.time;
  f.l0 = local.l0;
  f.position = gatherInSeedOrder(local.position, Dim, ids);
  f.velocity = gatherInSeedOrder(local.velocity, Dim, ids);
  f.pressure = gatherInSeedOrder(local.pressure, 1, ids);
  f.number_density = gatherInSeedOrder(local.number_density, 1, ids);
  const auto type =
      gatherInSeedOrder(std::vector<double>(local.type.begin(), local.type.end()), 1, ids);
  f.type.assign(type.begin(), type.end());
  for (const auto& e : local.extras)
    f.extras.push_back({e.name, gatherInSeedOrder(e.values, 1, ids)});
  return f;
}

template class SlabHalo<2>;
template class SlabHalo<3>;

} // namespace mpsk
