#include "mpsk/run/run_loop.hpp"

#include "mpsk/core/errors.hpp"
#include "mpsk/io/output.hpp"
#include "mpsk/parallel/runtime.hpp"
#include "mpsk/probes/probe.hpp"
#include "mpsk/run/frames.hpp"
#include "mpsk/run/state.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

namespace mpsk {

namespace detail {

volatile std::sig_atomic_t stop_signal = 0;

struct Progress {
  using Clock = std::chrono::steady_clock;
  Clock::time_point start = Clock::now(), last = start;
  double interval;
  explicit Progress(double s) : interval(s) {}
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start).count(); }
  void maybePrint(const StepReport& r, double end_time) {
    if (interval <= 0.0)
      return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last).count() < interval)
      return;
    last = now;
    const double wall = elapsed();
    const double rate = r.step / std::max(wall, 1e-9);
    const double eta = r.time > 0 ? wall * (end_time - r.time) / r.time : 0.0;
    std::fprintf(stderr,
                 "mpsk: t = %.6g / %.6g s  step %d  %.1f steps/s  ETA %d:%02d:%02d  CG %d it "
                 "(res %.1e)  max speed %.3g m/s\n",
                 r.time, end_time, r.step + 1, rate, int(eta) / 3600, int(eta) / 60 % 60,
                 int(eta) % 60, r.solve.iterations, r.solve.relative_residual, r.max_speed);
  }
};

} // namespace detail

template <int Dim> RunSummary runLoop(Simulation<Dim>& sim, const RunOptions& options) {
  const Deck& deck = sim.deck();
  const auto* halo = sim.halo();
  RunSummary sum;
  sum.directory =
      options.output_directory.empty() ? deck.output_directory : options.output_directory;
  namespace fs = std::filesystem;
  auto csvPath = [&](const char* name) { return (fs::path(sum.directory) / name).string(); };
  const Checkpoint* restart = options.restart;
  // The deck's probes, each with its own CSV (probes/probe.hpp).
  auto probes = makeProbes<Dim>(deck);
  std::vector<std::string> probeFiles;
  for (const auto& p : probes)
    probeFiles.push_back(p->file());
  std::optional<FrameSeries::Resume> resume;
  const bool writer = !halo || Runtime::rank() == 0;
  if (restart && writer) {
    ensureDirectory(sum.directory);
    resume = FrameSeries::Resume{restart->array("frame_times"), restart->array("frame_counts"),
                                 deck.extra_fields};
    // Rows written after the checkpoint (a run killed later) are dropped, then appended anew.
    truncateCsv(csvPath("timeseries.csv"), 0, sim.stepIndex() - 1);
    for (const std::string& file : probeFiles)
      truncateCsv(csvPath(file.c_str()), 1, sim.stepIndex());
  }
  // On a decomposed run rank 0 writes every file (frames gathered to it) and the others none.
  std::optional<FrameSeries> frames;
  if (writer)
    frames.emplace(sum.directory, restart ? &*resume : nullptr);
  // output.frames = "per_rank": every rank writes its particles, rank 0 the series that joins them.
  const bool in_pieces = halo && deck.per_rank_frames;
  int frame_index = restart ? int(restart->array("frame_times").size()) : 0;
  if (in_pieces)
    halo->sum(0L); // no rank writes before rank 0 has cleared an earlier run's frames
  const bool iribe = deck.gradient == GradientModel::Iribe;
  std::vector<std::string> step_columns = {"step",
                                           "time",
                                           "dt",
                                           "cg_iterations",
                                           "cg_relative_residual",
                                           "surface_particles",
                                           "unconnected_particles",
                                           "wall_corrections",
                                           "max_speed",
                                           "max_pressure"};
  if (iribe)
    step_columns.push_back("gradient_fallbacks");
  if (deck.remove_escaped)
    step_columns.push_back("removed_particles");
  std::optional<CsvSeries> steps;
  if (writer)
    steps.emplace(csvPath("timeseries.csv"), step_columns, restart);
  std::vector<std::unique_ptr<CsvSeries>> probe_series;
  if (writer)
    for (const auto& p : probes) {
      std::vector<std::string> columns = {"time", "step"};
      for (auto& c : p->columns())
        columns.push_back(std::move(c));
      probe_series.push_back(
          std::make_unique<CsvSeries>(csvPath(p->file().c_str()), columns, restart));
    }
  double last_output = -1.0;
  double next_output = deck.output_interval;
  const double never = std::numeric_limits<double>::infinity();
  double next_checkpoint = deck.checkpoint_interval > 0 ? deck.checkpoint_interval : never;
  long cg_total = 0;
  long particle_steps = 0;
  double wall_before = 0.0; // wall time of the run's earlier parts (restarts)
  if (restart) {
    last_output = restart->scalar("last_output");
    next_output = restart->scalar("next_output");
    next_checkpoint = deck.checkpoint_interval > 0 ? restart->scalar("next_checkpoint") : never;
    cg_total = long(restart->scalar("cg_total"));
    particle_steps = long(restart->scalar("particle_steps"));
    sum.max_cg_iterations = int(restart->scalar("max_cg_iterations"));
    wall_before = restart->scalar("wall_seconds");
    for (auto& p : probes)
      p->restore(*restart);
  } else
    for (auto& p : probes)
      p->begin(sim);

  // Probe k's row now, for the probes with their own interval that are due (due(k)) or, at a
  // frame, for those written at frames (collective, as the frame is; rank 0 writes).
  auto writeProbeRows = [&](auto&& due, bool frame) {
    std::vector<std::vector<double>> rows(probes.size());
    bool any = false;
    for (std::size_t k = 0; k < probes.size(); ++k)
      if (frame ? probes[k]->interval() < 0.0 : probes[k]->interval() >= 0.0 && due(k)) {
        rows[k] = probes[k]->row(sim);
        any = true;
      }
    if (!writer || !any)
      return;
    for (std::size_t k = 0; k < probes.size(); ++k) {
      if (rows[k].empty())
        continue;
      std::vector<double> row = {sim.time(), double(sim.stepIndex())};
      row.insert(row.end(), rows[k].begin(), rows[k].end());
      probe_series[k]->row(row);
      probe_series[k]->flush();
    }
  };
  // The probes with their own interval: the index of each one's next row in units of its interval
  // (a function of the time alone, so that a restart continues the uninterrupted run's rows).
  auto nextRowIndex = [](double time, double interval) {
    return std::floor(time / interval + 1e-9) + 1.0;
  };
  std::vector<double> next_row(probes.size(), 0.0);
  for (std::size_t k = 0; k < probes.size(); ++k)
    if (probes[k]->interval() > 0.0)
      next_row[k] = nextRowIndex(sim.time(), probes[k]->interval());
  auto dueNow = [&](std::size_t k) {
    const double interval = probes[k]->interval();
    if (interval == 0.0)
      return true;
    if (sim.time() / interval + 1e-9 < next_row[k])
      return false;
    next_row[k] = nextRowIndex(sim.time(), interval);
    return true;
  };

  auto writeOutput = [&]() {
    auto t = sim.phaseTimes().scope(Phase::Output);
    const FrameData f = takeFrame(sim); // collective on a decomposed run, as are the energies
    if (in_pieces)
      writeFramePiece(sim, f, frame_index, sum.directory, frames ? &*frames : nullptr);
    else if (frames)
      frames->write(f);
    ++frame_index;
    writeProbeRows([](std::size_t) { return false; }, true);
    last_output = sim.time();
    if (writer)
      steps->flush();
  };

  detail::Progress progress(options.progress ? deck.progress_interval : 0.0);
  const std::string checkpoint_path = csvPath("checkpoint.h5");
  // The pieces (step, count) that checkpoint.h5 names: the restart's, where it was in this
  // directory, and later this run's.
  std::optional<std::pair<long, int>> named_pieces;
  std::error_code same_error;
  if (restart && restart->has("pieces") &&
      fs::equivalent(fs::path(restart->path).parent_path().empty()
                         ? fs::path(".")
                         : fs::path(restart->path).parent_path(),
                     sum.directory, same_error))
    named_pieces.emplace(long(restart->scalar("pieces_step")), int(restart->scalar("pieces")));
  auto writeCheckpointNow = [&]() {
    auto t = sim.phaseTimes().scope(Phase::Output);
    if (writer) {
      steps->flush(); // the checkpoint never refers to rows that are not on disk
      for (auto& series : probe_series)
        series->flush();
    }
    Checkpoint c;
    saveState(sim, c); // collective on a decomposed run
    sim.setUpSolverAfresh();
    const bool in_pieces = halo && deck.per_rank_checkpoints;
    if (in_pieces) { // this rank's particles to its piece, the rest to rank 0's checkpoint.h5
      Checkpoint piece;
      piece.dim = Dim;
      auto keys = checkpointedArrays(sim);
      keys.push_back({"seed_index", 1});
      for (const auto& key : keys)
        if (auto it = c.arrays.find(key.first); it != c.arrays.end()) {
          piece.arrays[key.first] = std::move(it->second);
          c.arrays.erase(it);
        }
      piece.scalars["step"] = sim.stepIndex();
      piece.scalars["particles"] = sim.particles().owned;
      writeCheckpoint(checkpointPiecePath(checkpoint_path, sim.stepIndex(), Runtime::rank()),
                      piece);
      sim.globalSum(0L); // every piece is on disk before checkpoint.h5 names them
      c.scalars["pieces"] = Runtime::ranks();
      c.scalars["pieces_step"] = sim.stepIndex();
      // The slabs, so that a restart on as many ranks continues each from its own piece.
      const SlabLayout& slabs = halo->layout();
      c.arrays["slab_cuts"] = slabs.cuts;
      c.scalars["slab_axis"] = slabs.axis;
      c.scalars["slab_ring"] = slabs.ring ? 1.0 : 0.0;
      c.scalars["slab_halo"] = slabs.halo;
      c.scalars["slab_lo"] = slabs.lo;
      c.scalars["slab_hi"] = slabs.hi;
      c.scalars["slab_tolerance"] = slabs.tolerance;
    }
    if (!writer)
      return;
    const FrameSeries::Resume series = frames->resumeState();
    c.arrays["frame_times"] = series.times;
    c.arrays["frame_counts"] = series.counts;
    c.scalars["last_output"] = last_output;
    c.scalars["next_output"] = next_output;
    c.scalars["next_checkpoint"] = next_checkpoint;
    c.scalars["cg_total"] = double(cg_total);
    c.scalars["particle_steps"] = double(particle_steps);
    c.scalars["max_cg_iterations"] = sum.max_cg_iterations;
    c.scalars["wall_seconds"] = wall_before + progress.elapsed();
    for (const auto& p : probes)
      p->save(c);
    writeCheckpoint(checkpoint_path, c);
    // The pieces of the checkpoint it replaced, unless these are the same files.
    if (named_pieces) {
      const auto [step, count] = *named_pieces;
      removeCheckpointPieces(
          checkpoint_path, step,
          in_pieces && step == sim.stepIndex() ? std::min(count, Runtime::ranks()) : 0, count);
    }
    named_pieces.reset();
    if (in_pieces)
      named_pieces.emplace(long(sim.stepIndex()), Runtime::ranks());
  };

  if (!restart) {
    writeOutput();
    writeProbeRows([](std::size_t) { return true; }, false); // t = 0
  }
  // A failing step leaves its report beside the last good frame and checkpoint.
  auto guardedStep = [&]() {
    try {
      return sim.step();
    } catch (const RunError& e) {
      if (steps)
        steps->flush();
      const std::string path = csvPath("failure.txt");
      if (std::FILE* f = std::fopen(path.c_str(), "w")) {
        std::fprintf(f, "%s\n", e.what());
        std::fclose(f);
      }
      const std::string what = e.what();
      throw RunError(e.code(), what + (what.back() == '\n' ? "" : " ") + "(also in " + path + ")");
    }
  };
  while (sim.time() < deck.end_time - 1e-12 * deck.end_time) {
    StepReport r = guardedStep();
    particle_steps += halo ? sim.globalSum(long(sim.particles().owned)) : sim.particles().count;
    cg_total += r.solve.iterations;
    sum.max_cg_iterations = std::max(sum.max_cg_iterations, r.solve.iterations);
    std::vector<double> row = {double(r.step),
                               r.time,
                               r.dt,
                               double(r.solve.iterations),
                               r.solve.relative_residual,
                               double(r.surface),
                               double(r.ppe.unconnected),
                               double(r.wall_corrections),
                               r.max_speed,
                               r.max_pressure};
    if (iribe)
      row.push_back(r.gradient_fallbacks);
    if (deck.remove_escaped)
      row.push_back(r.removed);
    if (steps)
      steps->row(row);
    if (!probes.empty()) { // timed with the update, where the step sampled its probes before
      auto t = sim.phaseTimes().scope(Phase::Update);
      for (auto& p : probes)
        p->afterStep(sim);
      writeProbeRows(dueNow, false);
    }
    if (sim.time() >= next_output - 1e-9 * r.dt) {
      writeOutput();
      while (next_output <= sim.time() + 1e-9 * r.dt)
        next_output += deck.output_interval;
    }
    if (sim.time() >= next_checkpoint - 1e-9 * r.dt) {
      while (next_checkpoint <= sim.time() + 1e-9 * r.dt)
        next_checkpoint += deck.checkpoint_interval;
      writeCheckpointNow();
    }
    // Every rank stops at the same step: a signal that reached one reaches all.
    if (halo ? sim.globalSum(long(detail::stop_signal)) != 0 : detail::stop_signal != 0) {
      if (last_output < sim.time())
        writeOutput();
      writeCheckpointNow();
      std::ostringstream s;
      s << "stopped by signal " << int(detail::stop_signal) << " after step " << sim.stepIndex()
        << " (t = " << sim.time() << " s); the last frame and " << checkpoint_path
        << " hold the state: continue with mpsk run --restart " << checkpoint_path;
      throw RunError(ExitInterrupted, s.str());
    }
    progress.maybePrint(r, deck.end_time);
  }
  if (last_output < sim.time())
    writeOutput();
  if (deck.checkpoint_interval > 0)
    writeCheckpointNow(); // lets a finished run be extended (--restart with a later end_time)
  sum.steps = sim.stepIndex();
  sum.time = sim.time();
  sum.wall_seconds = wall_before + progress.elapsed();
  sum.seconds_per_particle_step = particle_steps ? sum.wall_seconds / particle_steps : 0.0;
  sum.mean_cg_iterations = sim.stepIndex() ? double(cg_total) / sim.stepIndex() : 0.0;
  sum.frames = frames ? frames->frames() : 0;
  sum.solver_failures = sim.solverFailures();
  sum.removed = sim.globalSum(sim.removedHere());
  sum.rebalances = sim.rebalances();
  if (halo) {
    sum.halo_seconds = sim.globalMax(halo->seconds());
    sum.balance_checks = halo->balanceChecks();
    sum.worst_imbalance = halo->worstImbalance();
    sum.halo_transfer = halo->transferName();
  }
  sum.phases = sim.phaseTimes();
  sum.solver_line = sim.ppeSolver().summary();
  for (const auto& p : probes) {
    std::istringstream lines(p->summary());
    for (std::string line; std::getline(lines, line);)
      if (!line.empty())
        sum.probe_lines.push_back(line);
  }
  return sum;
}

void requestStop(int signal) {
  detail::stop_signal = signal;
}

template RunSummary runLoop<2>(Simulation<2>&, const RunOptions&);
template RunSummary runLoop<3>(Simulation<3>&, const RunOptions&);

} // namespace mpsk
