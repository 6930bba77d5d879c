// The domain decomposition (MPI builds): the same deck on 1, 2, 3 and 4 ranks gives the same
// frames within the pressure solver's tolerance (frames are gathered in seed order, so particle
// k of one run is particle k of the other).
#include "run_mpsk.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mpsk::test {
namespace {

// `mpsk ARGS` on `ranks` MPI ranks of this machine, one OpenMP thread each.
RunResult runOnRanks(int ranks, const std::string& args, const fs::path& dir) {
  // This test process is an MPI singleton itself: its OpenMPI variables must not reach mpirun.
  const std::string clean =
      "for v in $(env | grep -o '^\\(OMPI\\|PMIX\\)[A-Za-z0-9_]*'); do unset $v; done; ";
  return runMpsk(args, dir,
                 clean + "OMP_NUM_THREADS=1 \"" + MPSK_MPIEXEC +
                     "\" --allow-run-as-root --oversubscribe --mca mpi_yield_when_idle 1 -np " +
                     std::to_string(ranks) + " ");
}

struct Difference {
  double pressure = 0.0; // largest |dp| over the largest |p|
  double position = 0.0; // largest |dx| in l0
  double velocity = 0.0; // largest |du| over the largest |u|
};

Difference compare(const FrameData& a, const FrameData& b) {
  EXPECT_EQ(a.count(), b.count());
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.type, b.type);
  Difference d;
  double p_max = 0.0, u_max = 0.0;
  for (std::size_t i = 0; i < std::min(a.count(), b.count()); ++i) {
    p_max = std::max(p_max, std::abs(a.pressure[i]));
    d.pressure = std::max(d.pressure, std::abs(a.pressure[i] - b.pressure[i]));
    for (int k = 0; k < a.dim; ++k) {
      const std::size_t j = i * a.dim + k;
      d.position = std::max(d.position, std::abs(a.position[j] - b.position[j]));
      u_max = std::max(u_max, std::abs(a.velocity[j]));
      d.velocity = std::max(d.velocity, std::abs(a.velocity[j] - b.velocity[j]));
    }
  }
  d.pressure /= p_max;
  d.velocity /= u_max;
  d.position /= a.l0;
  return d;
}

// Runs `deck` on each rank count and holds every later run's last frame against the first's.
void expectSameOnRanks(const std::string& name, const std::string& deck, const std::string& extra,
                       const std::vector<int>& ranks, double pressure_tolerance,
                       double position_tolerance) {
  const std::string args = "run \"" + sourcePath(deck) +
                           "\" --set pressure.solver=\"hypre-amg\" "
                           "--set simulation.reorder_interval=0 " +
                           extra;
  std::vector<RunResult> runs;
  for (int n : ranks) {
    const fs::path dir = workDir(name + "_" + std::to_string(n) + "ranks");
    runs.push_back(runOnRanks(n, args + " -o \"" + dir.string() + "\"", dir));
    ASSERT_EQ(runs.back().exit_code, 0) << logOf(runs.back());
    ASSERT_FALSE(runs.back().frames.empty());
  }
  const FrameData reference = readFrameHdf5(runs.front().frames.back().string());
  for (std::size_t k = 1; k < runs.size(); ++k) {
    ASSERT_EQ(runs[k].frames.size(), runs.front().frames.size());
    const Difference d = compare(reference, readFrameHdf5(runs[k].frames.back().string()));
    std::printf("%s on %d ranks against %d: pressure %.3g of max, positions %.3g l0, velocities "
                "%.3g of max\n",
                name.c_str(), ranks[k], ranks.front(), d.pressure, d.position, d.velocity);
    EXPECT_LT(d.pressure, pressure_tolerance) << ranks[k] << " ranks";
    EXPECT_LT(d.position, position_tolerance) << ranks[k] << " ranks";
  }
}

// Hydrostatic tank, 100 steps: measured 4.5e-9 (2 ranks) and 3.6e-9 (4 ranks) of the largest
// pressure, positions within 6.0e-10 l0 (the solver's tolerance is 1e-8).
TEST(Decomposition, HydrostaticTankIsTheSameOn1To4Ranks) {
  expectSameOnRanks("hydrostatic", "inputs/hydrostatic_2d.toml", "--set simulation.end_time=0.1",
                    {1, 2, 4}, 1e-6, 1e-6);
}

// Dam break to 0.1 s (122 steps; the front crosses the slab cuts, particles migrate): measured
// 1.8e-8 of the largest pressure, positions within 9.5e-9 l0 on 3 ranks. The solver's 1e-8
// differences grow with the flow later: 5.0e-5 (3 ranks) and 4.2e-4 (4 ranks) at 0.2 s.
TEST(Decomposition, DamBreakMigratesAndStaysTheSame) {
  expectSameOnRanks("dam_break", "inputs/dam_break_2d.toml", "--set simulation.end_time=0.1",
                    {1, 3}, 1e-5, 1e-5);
}

// The coarse drop impact (3D, 97k particles: Kondo's source and its history carried across
// ranks, Iribe's gradient, surface tension, air drag, the crater probe's minimum over ranks), 10
// steps on 2 ranks: measured 7.8e-8 of the largest pressure, positions within 3.2e-11 l0.
TEST(Decomposition, DropImpactSceneIsTheSameOn2Ranks) {
  expectSameOnRanks("drop", "inputs/droplet_impact_coarse.toml",
                    "--set simulation.end_time=0.0005 --set output.interval=0.00025", {1, 2}, 1e-6,
                    1e-6);
}

// The curvature surface-tension model chains three neighbour sums (colour, normal, curvature,
// balanced force), each refreshed on the ghosts: the static drop (cut through its centre) on 2
// and 3 ranks, 100 steps, measured 3.0e-10 and 2.8e-10 of the largest pressure.
TEST(Decomposition, StaticDropWithTheCurvatureModelIsTheSameOn1To3Ranks) {
  expectSameOnRanks("static_drop", "inputs/analytic/static_drop_2d.toml",
                    "--set simulation.end_time=0.05", {1, 2, 3}, 1e-6, 1e-6);
}

// A periodic axis cut into a ring of slabs (--slab-axis x; across it otherwise): the dam break's
// column collapsing on a floor periodic along x, to 0.1 s, half of it across the periodic face
// into the last slab. On 3 and 4 ranks the slabs are between one and two halos thick, so their
// middle particles are ghosts of both neighbours.
TEST(Decomposition, PeriodicFloorCutIntoARingIsTheSameOn1To4Ranks) {
  expectSameOnRanks("ring", "inputs/dam_break_2d.toml",
                    "--set simulation.end_time=0.1 --set simulation.periodic=[true,false] "
                    "--set simulation.domain_min=[0.0,-0.05] "
                    "--set simulation.domain_max=[0.4,0.4] --slab-axis x",
                    {1, 2, 3, 4}, 1e-5, 1e-5);
}

// The dam break to 0.1 s on one rank and on 3 whose slabs are re-cut as the flow moves (`extra`
// on both, `cut` on the 3), last frames compared.
void expectReCutSame(const std::string& name, const std::string& extra, const std::string& cut) {
  const std::string deck = "\"" + sourcePath("inputs/dam_break_2d.toml") + "\"";
  const std::string common =
      " --set pressure.solver=\"hypre-amg\" --set simulation.end_time=0.1 " + extra;
  const fs::path one_dir = workDir(name + "_1rank"), three_dir = workDir(name + "_3ranks");
  const RunResult one = runOnRanks(1,
                                   "run " + deck + " -o \"" + one_dir.string() + "\"" + common +
                                       " --set simulation.reorder_interval=0",
                                   one_dir);
  const RunResult three = runOnRanks(3,
                                     "run " + deck + " -o \"" + three_dir.string() + "\"" + common +
                                         " --set simulation.reorder_interval=10 " + cut,
                                     three_dir);
  ASSERT_EQ(one.exit_code, 0) << logOf(one);
  ASSERT_EQ(three.exit_code, 0) << logOf(three);
  // The summary: a check every 10 steps, and a re-cut means one saw a rank over 1.1x.
  const std::string log = logOf(three);
  int steps = 0;
  ASSERT_EQ(std::sscanf(log.c_str() + log.find("mpsk: done: "), "mpsk: done: %d steps", &steps), 1);
  const auto at = log.find("mpsk: balance: the fullest rank held at most ");
  ASSERT_NE(at, std::string::npos) << log;
  double worst = 0.0;
  int checks = 0, recuts = 0;
  ASSERT_EQ(std::sscanf(log.c_str() + at,
                        "mpsk: balance: the fullest rank held at most %lfx the mean particle count "
                        "at %d checks; slabs re-cut %d times",
                        &worst, &checks, &recuts),
            3)
      << log.substr(at, 160);
  EXPECT_EQ(checks, (steps - 1) / 10); // before steps 10, 20, ... that ran
  EXPECT_GE(recuts, 1);
  EXPECT_GT(worst, 1.1);
  std::printf("%s: %d checks, %d re-cuts, the fullest rank at most %.2fx the mean\n", name.c_str(),
              checks, recuts, worst);
  ASSERT_EQ(three.frames.size(), one.frames.size());
  const Difference d = compare(readFrameHdf5(one.frames.back().string()),
                               readFrameHdf5(three.frames.back().string()));
  std::printf("%s: re-cut slabs on 3 ranks: pressure %.3g of max, positions %.3g l0\n",
              name.c_str(), d.pressure, d.position);
  EXPECT_LT(d.pressure, 1e-5);
  EXPECT_LT(d.position, 1e-5);
}

// The slabs follow the flow: checked every 10 steps (the locality sorts' cadence), re-cut when a
// rank holds 10 % more than the mean; the frames still match one rank's.
TEST(Decomposition, DamBreakSlabsAreReCutAndStayTheSame) {
  expectReCutSame("recut", "", "");
}

// A ring is re-cut the same way (its outer cuts stay the periodic faces): the periodic floor of
// PeriodicFloorCutIntoARingIsTheSameOn1To4Ranks, measured 6.5e-8 of the largest pressure, 4.4e-8
// l0 after 2 re-cuts.
TEST(Decomposition, RingOfSlabsIsReCutAndStaysTheSame) {
  expectReCutSame("recut_ring",
                  "--set simulation.periodic=[true,false] --set simulation.domain_min=[0.0,-0.05] "
                  "--set simulation.domain_max=[0.4,0.4]",
                  "--slab-axis x");
}

// The dam break to 0.1 s on one rank (`one`), and to 0.05 s on `first_ranks` (`first`, with
// `first_extra`) continued from its checkpoint on `rest_ranks` to 0.1 s (`rest`, in `first`'s
// directory).
struct InterruptedRun {
  RunResult one, first, rest;
};
InterruptedRun runInterrupted(const std::string& name, int first_ranks, int rest_ranks,
                              const std::string& first_extra = "") {
  const std::string common = " --set pressure.solver=\"hypre-amg\" "
                             "--set simulation.reorder_interval=0";
  const std::string deck = "\"" + sourcePath("inputs/dam_break_2d.toml") + "\"";
  const fs::path whole = workDir(name + "_whole"), part = workDir(name + "_part");
  InterruptedRun r;
  r.one = runOnRanks(1,
                     "run " + deck + " -o \"" + whole.string() + "\"" + common +
                         " --set simulation.end_time=0.1",
                     whole);
  r.first = runOnRanks(first_ranks,
                       "run " + deck + " -o \"" + part.string() + "\"" + common +
                           " --set simulation.end_time=0.05 " + first_extra,
                       part);
  r.rest = runOnRanks(rest_ranks,
                      "run --restart \"" + (part / "checkpoint.h5").string() +
                          "\" --set simulation.end_time=0.1",
                      part);
  return r;
}

// A checkpoint holds the whole scene in seed order, whatever the ranks that wrote it: 51 steps on
// 2 ranks, continued on 3 to 0.1 s, against one rank's uninterrupted run (measured 2.1e-8 of the
// largest pressure, positions within 1.3e-8 l0).
// Both runs of `r` succeeded and the continued one ends where one rank's uninterrupted run does,
// within the solver's tolerance.
void expectContinuedAsOneRank(const InterruptedRun& r, const std::string& what) {
  ASSERT_EQ(r.one.exit_code, 0) << logOf(r.one);
  ASSERT_EQ(r.first.exit_code, 0) << logOf(r.first);
  ASSERT_EQ(r.rest.exit_code, 0) << logOf(r.rest);
  ASSERT_EQ(r.rest.frames.size(), r.one.frames.size());
  const Difference d = compare(readFrameHdf5(r.one.frames.back().string()),
                               readFrameHdf5(r.rest.frames.back().string()));
  std::printf("%s: pressure %.3g of max, positions %.3g l0\n", what.c_str(), d.pressure,
              d.position);
  EXPECT_LT(d.pressure, 1e-5) << what;
  EXPECT_LT(d.position, 1e-5) << what;
}

TEST(Decomposition, CheckpointOf2RanksContinuesOn3) {
  expectContinuedAsOneRank(runInterrupted("checkpoint", 2, 3),
                           "restart on 3 ranks of a 2-rank checkpoint");
}

// The checkpoint pieces beside `dir`/checkpoint.h5, by name.
std::vector<std::string> checkpointPieces(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    if (const std::string n = e.path().filename().string(); n.rfind("checkpoint_step", 0) == 0)
      names.push_back(n);
  std::sort(names.begin(), names.end());
  return names;
}

// output.checkpoints = "per_rank": each rank writes its particles (nothing gathered), rank 0's
// checkpoint.h5 names the pieces. Written on 3 ranks (every 0.01 s: the superseded pieces go)
// and continued on 2, written on 2 and continued on 1: each against one rank's uninterrupted
// run (measured 1.6e-8 / 1.4e-8 of the largest pressure, 9.7e-9 / 1.5e-8 l0); 3 pieces continued
// on 2 ranks, which read them one at a time, against a gathered checkpoint continued on 2: the
// same bits. A missing piece stops the restart before any work, naming it.
TEST(Decomposition, CheckpointsWrittenAPieceARankContinueOnOtherRanks) {
  const std::string pieces = "--set output.checkpoints=\"per_rank\" "
                             "--set output.checkpoint_interval=0.01";
  fs::path three_to_two;
  for (const auto& [first_ranks, rest_ranks] : {std::pair{3, 2}, std::pair{2, 1}}) {
    const std::string name = "ckpieces" + std::to_string(first_ranks);
    const InterruptedRun r = runInterrupted(name, first_ranks, rest_ranks, pieces);
    expectContinuedAsOneRank(r, "checkpoint in " + std::to_string(first_ranks) +
                                    " pieces continued on " + std::to_string(rest_ranks) +
                                    " ranks");
    if (HasFatalFailure())
      return;
    const RunResult& rest = r.rest;
    // Only the last checkpoint's pieces are left: one a rank (one rank writes a single file).
    const std::vector<std::string> left = checkpointPieces(rest.directory);
    ASSERT_EQ(left.size(), std::size_t(rest_ranks == 1 ? 0 : rest_ranks));
    for (std::size_t r = 0; r < left.size(); ++r) {
      const std::string step = left[0].substr(0, 23); // checkpoint_stepNNNNNNNN
      EXPECT_EQ(left[r], step + "_rank000" + std::to_string(r) + ".h5");
    }
    if (first_ranks == 3) {
      three_to_two = rest.directory;
      // Each of the 2 ranks read the 3 pieces one at a time and kept its slab's particles: the
      // same bits as the continuation of a gathered checkpoint, which every rank reads whole.
      EXPECT_EQ(logOf(rest).find("(as checkpointed)"), std::string::npos) << logOf(rest);
      const InterruptedRun g =
          runInterrupted("ckgathered3", 3, 2, "--set output.checkpoint_interval=0.01");
      ASSERT_EQ(g.rest.exit_code, 0) << logOf(g.rest);
      ASSERT_EQ(g.rest.frames.size(), rest.frames.size());
      const Difference d = compare(readFrameHdf5(g.rest.frames.back().string()),
                                   readFrameHdf5(rest.frames.back().string()));
      std::printf("3 pieces continued on 2 ranks against a gathered checkpoint's continuation: "
                  "pressure %.3g of max, positions %.3g l0\n",
                  d.pressure, d.position);
      EXPECT_EQ(d.pressure, 0.0);
      EXPECT_EQ(d.position, 0.0);
    }
  }
  // The 3-rank run's directory: checkpoint.h5 names the 2 pieces of its continuation. One goes.
  const std::vector<std::string> left = checkpointPieces(three_to_two);
  ASSERT_EQ(left.size(), 2u);
  fs::remove(three_to_two / left.back());
  const fs::path elsewhere = workDir("ckpieces_broken");
  const RunResult broken =
      runOnRanks(2,
                 "run --restart \"" + (three_to_two / "checkpoint.h5").string() + "\" -o \"" +
                     elsewhere.string() + "\" --set simulation.end_time=0.2",
                 elsewhere);
  EXPECT_EQ(broken.exit_code, 6) << logOf(broken);
  EXPECT_NE(logOf(broken).find(left.back() + " is missing"), std::string::npos) << logOf(broken);
}

// Restarted on as many ranks as wrote its pieces, each rank continues from its own piece in the
// checkpointed slabs and particle order, reading none of the others': the run goes on as if it
// had not stopped (2 ranks, the dam break to 0.05 s and on to 0.1 s with its locality sorts and
// re-cuts, against 2 ranks uninterrupted: measured 0 difference, the same bits).
TEST(Decomposition, CheckpointInPiecesContinuesOnAsManyRanksFromEachOwnPiece) {
  const std::string deck = "\"" + sourcePath("inputs/dam_break_2d.toml") + "\"";
  const std::string common = " --set pressure.solver=\"hypre-amg\" --set "
                             "output.checkpoints=\"per_rank\"";
  const fs::path whole = workDir("own_piece_whole"), part = workDir("own_piece_part");
  const RunResult uninterrupted = runOnRanks(2,
                                             "run " + deck + " -o \"" + whole.string() + "\"" +
                                                 common + " --set simulation.end_time=0.1",
                                             whole);
  const RunResult first = runOnRanks(2,
                                     "run " + deck + " -o \"" + part.string() + "\"" + common +
                                         " --set simulation.end_time=0.05",
                                     part);
  const RunResult rest = runOnRanks(2,
                                    "run --restart \"" + (part / "checkpoint.h5").string() +
                                        "\" --set simulation.end_time=0.1",
                                    part);
  ASSERT_EQ(uninterrupted.exit_code, 0) << logOf(uninterrupted);
  ASSERT_EQ(first.exit_code, 0) << logOf(first);
  ASSERT_EQ(rest.exit_code, 0) << logOf(rest);
  EXPECT_NE(logOf(rest).find("(as checkpointed)"), std::string::npos) << logOf(rest);
  ASSERT_EQ(rest.frames.size(), uninterrupted.frames.size());
  const Difference d = compare(readFrameHdf5(uninterrupted.frames.back().string()),
                               readFrameHdf5(rest.frames.back().string()));
  std::printf("continued from each rank's own piece against 2 ranks uninterrupted: pressure %.3g "
              "of max, positions %.3g l0\n",
              d.pressure, d.position);
  EXPECT_LT(d.pressure, 1e-12);
  EXPECT_LT(d.position, 1e-12);
}

// Particles leaving the domain: removed and counted over every rank (the same 120 as one rank),
// or, with leave_domain = "stop", the rank that found one reports it, every rank ends with exit
// code 5 and the frames written before stay complete.
TEST(Decomposition, EscapesAreCountedOrStopEveryRank) {
  const std::string deck = "\"" + sourcePath("tests/decks/escape_2d.toml") + "\"";
  const std::string amg = " --set pressure.solver=\"hypre-amg\"";
  const fs::path one_dir = workDir("escape_1rank"), two_dir = workDir("escape_2ranks");
  const RunResult one =
      runOnRanks(1, "run " + deck + " -o \"" + one_dir.string() + "\"" + amg, one_dir);
  const RunResult two =
      runOnRanks(2, "run " + deck + " -o \"" + two_dir.string() + "\"" + amg, two_dir);
  ASSERT_EQ(one.exit_code, 0) << logOf(one);
  ASSERT_EQ(two.exit_code, 0) << logOf(two);
  const std::string counted = "120 fluid particles left the domain and were removed";
  EXPECT_NE(logOf(one).find(counted), std::string::npos) << logOf(one);
  EXPECT_NE(logOf(two).find(counted), std::string::npos) << logOf(two);

  const fs::path stop_dir = workDir("escape_stop");
  const RunResult stop = runOnRanks(2,
                                    "run " + deck + " -o \"" + stop_dir.string() + "\"" + amg +
                                        " --set simulation.leave_domain=\"stop\"",
                                    stop_dir);
  EXPECT_EQ(stop.exit_code, 5) << logOf(stop);
  EXPECT_NE(logOf(stop).find("left the domain"), std::string::npos) << logOf(stop);
  EXPECT_TRUE(fs::exists(stop_dir / "failure.txt"));
  ASSERT_FALSE(stop.frames.empty());
  for (const auto& f : stop.frames)
    EXPECT_EQ(readFrameHdf5(f.string()).count(), 200u) << f; // every particle, every frame
}

// Halo messages handed to MPI in place (the default on a host backend) and copied through host
// buffers: the same bits, the run summary names the path taken (and where the ranks ran); an
// unknown path is refused before any work.
TEST(Decomposition, HaloTransferInPlaceAndThroughTheHostGiveTheSameBits) {
  const std::string deck = "\"" + sourcePath("inputs/dam_break_2d.toml") + "\"";
  const std::string common = " --set pressure.solver=\"hypre-amg\" --set simulation.end_time=0.05";
  std::vector<RunResult> runs;
  for (const std::string transfer : {"direct", "host"}) {
    const fs::path dir = workDir("halo_" + transfer);
    runs.push_back(runOnRanks(
        2, "run " + deck + " -o \"" + dir.string() + "\" --halo-transfer " + transfer + common,
        dir));
    ASSERT_EQ(runs.back().exit_code, 0) << logOf(runs.back());
  }
  EXPECT_NE(logOf(runs[0]).find("MPI reads the buffers in place"), std::string::npos)
      << logOf(runs[0]);
  EXPECT_NE(logOf(runs[1]).find("staged through the host"), std::string::npos) << logOf(runs[1]);
  EXPECT_NE(logOf(runs[0]).find("mpsk: 2 MPI ranks, 1 OpenMP threads each"), std::string::npos)
      << logOf(runs[0]);
  ASSERT_EQ(runs[0].frames.size(), runs[1].frames.size());
  const FrameData a = readFrameHdf5(runs[0].frames.back().string()),
                  b = readFrameHdf5(runs[1].frames.back().string());
  EXPECT_GT(a.step, 50);
  EXPECT_EQ(a.position, b.position);
  EXPECT_EQ(a.velocity, b.velocity);
  EXPECT_EQ(a.pressure, b.pressure);

  const fs::path bad = workDir("halo_unknown");
  const RunResult r = runOnRanks(
      2, "run " + deck + " -o \"" + bad.string() + "\" --halo-transfer device" + common, bad);
  EXPECT_EQ(r.exit_code, 1) << logOf(r);
  EXPECT_NE(logOf(r).find("expected \"auto\", \"direct\" or \"host\""), std::string::npos)
      << logOf(r);
  EXPECT_FALSE(fs::exists(bad / "frame_000000.h5"));
}

// Mpsk's CG on several ranks (dot products summed over ranks, ghost entries refreshed before each
// product with A, the polynomial preconditioner's included): the same iterations as one rank and
// the same frames to round-off (dam break, 122 steps, measured 8.5e-9 / 9.3e-9 Pa of 1.6e3 Pa on
// 2 / 3 ranks with Jacobi, 9.6e-9 / 8.2e-9 with the polynomial).
TEST(Decomposition, CgSolverGivesOneRanksResultOn2And3Ranks) {
  for (const std::string pc : {"jacobi", "polynomial"}) {
    const std::string args = "run \"" + sourcePath("inputs/dam_break_2d.toml") +
                             "\" --set simulation.reorder_interval=0 "
                             "--set simulation.end_time=0.1 --set pressure.preconditioner=\"" +
                             pc + "\"";
    std::vector<RunResult> runs;
    for (int n : {1, 2, 3}) {
      const fs::path dir = workDir("cg_" + pc + "_" + std::to_string(n) + "ranks");
      runs.push_back(runOnRanks(n, args + " -o \"" + dir.string() + "\"", dir));
      ASSERT_EQ(runs.back().exit_code, 0) << logOf(runs.back());
    }
    const auto iterations = [](const RunResult& r) {
      const std::string log = logOf(r);
      const auto at = log.find("CG iterations mean");
      return at == std::string::npos ? std::string() : log.substr(at, 30);
    };
    const FrameData one = readFrameHdf5(runs[0].frames.back().string());
    for (int k : {1, 2}) {
      ASSERT_EQ(runs[k].frames.size(), runs[0].frames.size());
      EXPECT_EQ(iterations(runs[k]), iterations(runs[0])) << pc;
      const Difference d = compare(one, readFrameHdf5(runs[k].frames.back().string()));
      std::printf("cg + %s on %d ranks against 1: pressure %.3g of max, positions %.3g l0\n",
                  pc.c_str(), k + 1, d.pressure, d.position);
      EXPECT_LT(d.pressure, 1e-9) << pc;
      EXPECT_LT(d.position, 1e-9) << pc;
    }
  }
}

// SGS on several ranks sweeps each rank's owned block (block Jacobi between ranks): a different
// preconditioner, so the frames agree to the solver tolerance (1e-8) rather than round-off and
// the iterations grow a little (dam break, 122 steps, measured 3.9e-8 / 8.7e-8 of the largest
// pressure on 2 / 3 ranks, CG mean 29.4 / 34.0 / 35.1 on 1 / 2 / 3 ranks).
TEST(Decomposition, SgsPreconditionerSweepsEachRanksBlockWithinTheTolerance) {
  const std::string args = "run \"" + sourcePath("inputs/dam_break_2d.toml") +
                           "\" --set simulation.reorder_interval=0 --set simulation.end_time=0.1 "
                           "--set pressure.preconditioner=\"sgs\"";
  std::vector<RunResult> runs;
  std::vector<double> mean;
  for (int n : {1, 2, 3}) {
    const fs::path dir = workDir("sgs_" + std::to_string(n) + "ranks");
    runs.push_back(runOnRanks(n, args + " -o \"" + dir.string() + "\"", dir));
    ASSERT_EQ(runs.back().exit_code, 0) << logOf(runs.back());
    const std::string log = logOf(runs.back());
    const auto at = log.find("CG iterations mean ");
    ASSERT_NE(at, std::string::npos) << log;
    mean.push_back(std::stod(log.substr(at + 19)));
  }
  const FrameData one = readFrameHdf5(runs[0].frames.back().string());
  for (int k : {1, 2}) {
    ASSERT_EQ(runs[k].frames.size(), runs[0].frames.size());
    const Difference d = compare(one, readFrameHdf5(runs[k].frames.back().string()));
    std::printf("cg + sgs on %d ranks against 1: pressure %.3g of max, positions %.3g l0, CG "
                "mean %.1f against %.1f\n",
                k + 1, d.pressure, d.position, mean[k], mean[0]);
    EXPECT_LT(d.pressure, 1e-6);
    EXPECT_LT(d.position, 1e-6);
    EXPECT_GE(mean[k], mean[0]);       // the blocks see less of the matrix
    EXPECT_LT(mean[k], 1.4 * mean[0]); // but most of it: a halo is thin
  }
}

// output.frames = "per_rank": no gather, every rank writes its particles (with their seed
// indices) and rank 0 a series.xdmf whose frames are spatial collections of the pieces. 3 ranks
// to 0.05 s, continued from the checkpoint on 2 to 0.1 s: the pieces joined in seed order are one
// rank's frames (measured 1.6e-8 of the largest pressure, positions 9.7e-9 l0), and the series
// lists the first run's frames in 3 pieces, the second's in 2.
TEST(Decomposition, FramesWrittenAPieceARankJoinToOneRanksAndRestartOnOtherRanks) {
  const auto [one, first, rest] =
      runInterrupted("pieces", 3, 2, "--set output.frames=\"per_rank\"");
  ASSERT_EQ(one.exit_code, 0) << logOf(one);
  ASSERT_EQ(first.exit_code, 0) << logOf(first);
  ASSERT_EQ(rest.exit_code, 0) << logOf(rest);
  const fs::path part = rest.directory;
  const std::size_t frames = one.frames.size(), early = 6; // frames to 0.05 s
  ASSERT_EQ(frames, 11u);
  EXPECT_EQ(rest.frames.size(), early * 3 + (frames - early) * 2); // files: one a rank a frame
  for (std::size_t k : {std::size_t(3), frames - 1}) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06zu.h5", k);
    EXPECT_FALSE(fs::exists(part / name)); // only the pieces
    const Difference d =
        compare(readFrameHdf5(one.frames[k].string()), readFrame((part / name).string()));
    std::printf("frame %zu in pieces against one rank's: pressure %.3g of max, positions %.3g "
                "l0\n",
                k, d.pressure, d.position);
    EXPECT_LT(d.pressure, 1e-5);
    EXPECT_LT(d.position, 1e-5);
  }
  const std::string xdmf = fileText(part / "series.xdmf");
  const auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto at = xdmf.find(what); at != std::string::npos; at = xdmf.find(what, at + 1))
      ++n;
    return n;
  };
  EXPECT_EQ(count("CollectionType=\"Spatial\""), frames) << xdmf;
  EXPECT_EQ(count("_rank0001.h5\" GridType=\"Uniform\""), frames) << xdmf;
  EXPECT_EQ(count("_rank0002.h5\" GridType=\"Uniform\""), early) << xdmf;
}

} // namespace
} // namespace mpsk::test
