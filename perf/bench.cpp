// mpsk_bench: runs a deck for a fixed number of steps and prints one JSON record: time per step
// and per particle-step, the share of each phase, CG iterations, measured device memory, and the
// bandwidth of the PPE's SpMV and of copies run in the same process (the roof: the faster of a
// plain copy kernel and Kokkos::deep_copy). Each phase also gets a floor: the bytes it must move
// (perf/README.md) over the roof.
#include "mpsk/app/memory_estimate.hpp"
#include "mpsk/core/errors.hpp"
#include "mpsk/core/memory_meter.hpp"
#include "mpsk/io/deck_parser.hpp"
#include "mpsk/parallel/runtime.hpp"
#include "mpsk/probes/probe.hpp"
#include "mpsk/scene/geometry.hpp"
#include "mpsk/stepping/simulation.hpp"

#include <CLI/CLI.hpp>
#include <KokkosSparse_spmv.hpp>
#include <Kokkos_Core.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace mpsk;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Best time of `reps` runs of f, each fenced.
template <class F> double bestOf(int reps, F&& f) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    Kokkos::fence();
    const auto t0 = Clock::now();
    f();
    Kokkos::fence();
    best = std::min(best, seconds(t0, Clock::now()));
  }
  return best;
}

void copyKernel(const Scalars& a, const Scalars& b) {
  Kokkos::parallel_for(
      "mpsk::Bench::copy", Kokkos::RangePolicy<ExecSpace>(0, a.extent(0)),
      KOKKOS_LAMBDA(std::size_t i) { a(i) = b(i); });
}

// Copy bandwidth over two arrays far larger than the caches: read 8 bytes, write 8 bytes.
double copyBandwidth(std::size_t bytes_per_array) {
  const std::size_t n = bytes_per_array / sizeof(double);
  Scalars a("mpsk::Bench::copy_a", n), b("mpsk::Bench::copy_b", n);
  Kokkos::deep_copy(b, 1.0);
  copyKernel(a, b); // first touch
  return 2.0 * 8.0 * double(n) / bestOf(10, [&]() { copyKernel(a, b); });
}

double readKernel(const Scalars& b) {
  double sum = 0.0;
  Kokkos::parallel_reduce(
      "mpsk::Bench::read", Kokkos::RangePolicy<ExecSpace>(0, b.extent(0)),
      KOKKOS_LAMBDA(std::size_t i, double& s) { s += b(i); }, sum);
  return sum;
}

// Second opinions on the roof, same arrays: Kokkos::deep_copy (the vendor's device-to-device copy
// on a GPU) and a read-only sum (8 bytes an entry), so that a capped copy kernel shows.
struct RoofCheck {
  double deep_copy = 0.0, read = 0.0;
};
RoofCheck roofCheck(std::size_t bytes_per_array) {
  const std::size_t n = bytes_per_array / sizeof(double);
  Scalars a("mpsk::Bench::roof_a", n), b("mpsk::Bench::roof_b", n);
  Kokkos::deep_copy(b, 1.0);
  Kokkos::deep_copy(a, b);
  RoofCheck r;
  r.deep_copy = 2.0 * 8.0 * double(n) / bestOf(10, [&]() { Kokkos::deep_copy(a, b); });
  r.read = 8.0 * double(n) / bestOf(10, [&]() { readKernel(b); });
  return r;
}

// Wall time per kernel label (Kokkos Tools callbacks, fenced: serialises the GPU, so only for
// finding hot kernels, not for the figures of the record).
struct KernelClock {
  static std::map<std::string, std::pair<double, long>>& totals() {
    static std::map<std::string, std::pair<double, long>> t;
    return t;
  }
  static std::vector<std::pair<std::string, Clock::time_point>>& open() {
    static std::vector<std::pair<std::string, Clock::time_point>> o;
    return o;
  }
  static void begin(const char* name, uint32_t, uint64_t* id) {
    Kokkos::fence();
    *id = open().size();
    open().emplace_back(name, Clock::now());
  }
  static void end(uint64_t id) {
    Kokkos::fence();
    auto& [name, t0] = open()[id];
    auto& [sum, calls] = totals()[name];
    sum += seconds(t0, Clock::now());
    ++calls;
  }
  static void install() {
    namespace kt = Kokkos::Tools::Experimental;
    kt::set_begin_parallel_for_callback(begin);
    kt::set_begin_parallel_reduce_callback(begin);
    kt::set_begin_parallel_scan_callback(begin);
    kt::set_end_parallel_for_callback(end);
    kt::set_end_parallel_reduce_callback(end);
    kt::set_end_parallel_scan_callback(end);
  }
  static void report(int steps) {
    std::vector<std::pair<double, std::string>> rows;
    for (const auto& [name, v] : totals())
      rows.emplace_back(v.first, name);
    std::sort(rows.rbegin(), rows.rend());
    for (const auto& [t, name] : rows)
      std::fprintf(stderr, "kernel %-50s %9.3f ms per step, %6.1f calls per step\n", name.c_str(),
                   1e3 * t / steps, double(totals()[name].second) / steps);
  }
};

struct Record {
  std::ostringstream s;
  bool first = true;
  void key(const std::string& k) {
    s << (first ? "" : ", ") << '"' << k << "\": ";
    first = false;
  }
  void num(const std::string& k, double v) {
    key(k);
    s << v;
  }
  void str(const std::string& k, const std::string& v) {
    key(k);
    s << '"' << v << '"';
  }
  void raw(const std::string& k, const std::string& v) {
    key(k);
    s << v;
  }
  std::string text() const { return "{" + s.str() + "}"; }
};

struct Options {
  std::string deck, label;
  std::vector<std::string> overrides;
  int steps = 10, warmup = 2;
  double copy_mib = 256.0;
  bool memory_report = false, kernel_report = false;
};

template <int Dim> std::string bench(const Deck& deck, const Options& o) {
  const ParticleSeed seed = buildParticles(deck);
  const SceneCounts counts = countParticles(seed);
  // The roof is measured before and after the scene and the better kept: a shared machine's
  // neighbour would otherwise lower it for one measurement and flatter every ratio.
  const double copy_before = copyBandwidth(std::size_t(o.copy_mib * 1024 * 1024));
  DeviceMemoryMeter meter;
  Simulation<Dim> sim(deck, seed);
  auto probes = makeProbes<Dim>(deck); // sampled after each step and timed with it, as a run does
  for (auto& p : probes)
    p->begin(sim);
  auto step = [&]() {
    const StepReport r = sim.step();
    auto t = sim.phaseTimes().scope(Phase::Update);
    for (auto& p : probes)
      p->afterStep(sim);
    return r;
  };
  for (int s = 0; s < o.warmup; ++s)
    step();
  sim.phaseTimes().reset();
  if (o.kernel_report)
    KernelClock::install();
  long cg = 0;
  int cg_max = 0;
  const auto t0 = Clock::now();
  for (int s = 0; s < o.steps; ++s) {
    const StepReport r = step();
    cg += r.solve.iterations;
    cg_max = std::max(cg_max, r.solve.iterations);
  }
  Kokkos::fence();
  const double wall = seconds(t0, Clock::now());
  if (o.kernel_report)
    KernelClock::report(o.steps);
  const double peak_memory = meter.peakBytes();
  if (o.memory_report) {
    for (const auto& [label, bytes] : meter.bytesByLabel())
      std::fprintf(stderr, "memory %-45s %12.0f bytes %8.1f per particle\n", label.c_str(),
                   double(bytes), double(bytes) / counts.total());
    for (const auto& [label, bytes] : meter.peakBytesByLabel())
      std::fprintf(stderr, "memory at peak %-37s %12.0f bytes %8.1f per particle\n", label.c_str(),
                   double(bytes), double(bytes) / counts.total());
  }
  const PhaseTimes phases = sim.phaseTimes();

  // SpMV on the last assembled PPE: values and column indices (12 bytes per entry), row map,
  // x read once (the gather mostly hits cache for a cell-ordered matrix), y written.
  const CrsMatrix& a = sim.ppe().matrix();
  const double rows = a.numRows(), nnz = a.nnz();
  Scalars x("mpsk::Bench::x", a.numRows()), y("mpsk::Bench::y", a.numRows());
  Kokkos::deep_copy(x, 1.0);
  const double spmv_s = bestOf(20, [&]() { KokkosSparse::spmv("N", 1.0, a, x, 0.0, y); });
  const double spmv_bytes = 12.0 * nnz + 4.0 * (rows + 1) + 16.0 * rows;
  const double copy_bw =
      std::max(copy_before, copyBandwidth(std::size_t(o.copy_mib * 1024 * 1024)));
  // The floors' roof: the faster of the copy kernel and the vendor's copy (on one H100 the kernel
  // reached 0.58 of cudaMemcpy's 2.84 TB/s, 2026-12-24; on the host they agree).
  const RoofCheck roof = roofCheck(std::size_t(o.copy_mib * 1024 * 1024));
  const double roof_bw = std::max(copy_bw, roof.deep_copy);

  // Bytes each phase must move per step (perf/README.md derives them).
  const double n = counts.total(), d = Dim, pairs = sim.neighbours().list().pairs;
  const double cg_mean = double(cg) / o.steps;
  const int pair_effects = deck.viscosity_enabled + deck.surface_tension.has_value() +
                           deck.air_drag.has_value() + deck.collision.has_value();
  const double floor_bytes[PhaseCount] = {
      n * (8 * d + 8) + 4 * pairs,                                           // neighbours
      pair_effects * (4 * pairs + 24 * d * n) + 32 * d * n,                  // explicit
      8 * pairs + 16 * d * n + 12 * nnz + 60 * n,                            // assembly
      cg_mean * (sim.ppeSolver().spmvPerIteration() * spmv_bytes + 152 * n), // solve
      4 * pairs + 64 * d * n + 16 * n,                                       // update
      0.0};                                                                  // output (none here)

  Record r;
  r.str("label", o.label);
  r.str("deck", o.deck);
  r.str("backend", ExecSpace::name());
  r.num("concurrency", ExecSpace().concurrency());
  r.num("dim", Dim);
  r.num("l0", deck.l0);
  r.num("particles", n);
  r.num("fluid_particles", counts.fluid);
  r.num("steps", o.steps);
  r.num("seconds_per_step", wall / o.steps);
  r.num("seconds_per_particle_step", wall / (o.steps * n));
  r.num("cg_iterations_mean", cg_mean);
  r.num("cg_iterations_max", cg_max);
  r.str("solver", sim.ppeSolver().name());
  r.num("neighbour_pairs", pairs);
  r.num("ppe_nonzeros", nnz);
  r.num("memory_measured_bytes", peak_memory);
  r.num("memory_estimated_bytes", estimateMemoryBytes(deck, counts, sceneDomain(deck, seed)));
  r.num("copy_bandwidth", copy_bw);
  r.num("deep_copy_bandwidth", roof.deep_copy);
  r.num("read_bandwidth", roof.read);
  r.num("roof_bandwidth", roof_bw);
  r.num("spmv_seconds", spmv_s);
  r.num("spmv_bandwidth", spmv_bytes / spmv_s);
  r.num("spmv_over_floor", spmv_s / (spmv_bytes / roof_bw));
  std::ostringstream ph;
  ph << "{";
  double floor_total = 0.0;
  for (int p = 0; p < PhaseCount; ++p) {
    const double t = phases.seconds(Phase(p)) / o.steps, f = floor_bytes[p] / roof_bw;
    floor_total += f;
    ph << (p ? ", " : "") << '"' << phaseName(Phase(p)) << "\": {\"seconds_per_step\": " << t
       << ", \"share\": " << (wall > 0 ? phases.seconds(Phase(p)) / wall : 0.0)
       << ", \"floor_seconds\": " << f << "}";
  }
  ph << "}";
  r.raw("phases", ph.str());
  r.num("floor_seconds_per_step", floor_total);
  r.num("step_over_floor", (wall / o.steps) / floor_total);
  return r.text();
}

} // namespace

int main(int argc, char* argv[]) {
  setenv("OMP_PROC_BIND", "spread", 0); // as mpsk itself does
  setenv("OMP_PLACES", "threads", 0);
  const Runtime runtime(argc, argv);
  int code = ExitOk;
  {
    CLI::App app{"mpsk_bench: fixed-step timing of a deck, one JSON record on stdout"};
    Options o;
    app.add_option("deck", o.deck, "input deck (TOML)")->required();
    app.add_option("--set", o.overrides, "override a deck value: key=value (TOML syntax)");
    app.add_option("--steps", o.steps, "timed steps")->check(CLI::PositiveNumber);
    app.add_option("--warmup", o.warmup, "untimed steps first")->check(CLI::NonNegativeNumber);
    app.add_option("--label", o.label, "name of the run in the record");
    app.add_option("--copy-mib", o.copy_mib, "size of each copy-kernel array in MiB")
        ->check(CLI::PositiveNumber);
    app.add_flag("--kernel-report", o.kernel_report,
                 "print fenced time per kernel label (slows the run; figures then not comparable)");
    app.add_flag("--memory-report", o.memory_report, "print live device memory per label");
    try {
      app.parse(argc, argv);
      const Deck deck = loadDeck(o.deck, o.overrides);
      const std::string rec = deck.dim == 2 ? bench<2>(deck, o) : bench<3>(deck, o);
      std::printf("%s\n", rec.c_str());
    } catch (const CLI::ParseError& e) {
      code = app.exit(e) == 0 ? ExitOk : ExitUsage;
    } catch (const DeckError& e) {
      std::fprintf(stderr, "mpsk_bench: error: %s\n", e.what());
      code = ExitDeck;
    } catch (const RunError& e) {
      std::fprintf(stderr, "mpsk_bench: error: %s\n", e.what());
      code = e.code();
    }
  }
  return code;
}
