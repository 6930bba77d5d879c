#pragma once
// The complete state of a run in one HDF5 file, so that `mpsk run --restart FILE` continues it
// exactly: particle arrays (as doubles, bit for bit), model state (Kondo's n^k, n^{k-1}), the
// step counters and probe histories, and the deck text with its overrides. Written through a
// temporary name and renamed, like frames.
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace mpsk {

struct Checkpoint {
  std::string path; // where it was read from (its pieces lie beside it)
  int dim = 0;
  std::string deck_text, deck_source;
  std::vector<std::string> overrides;
  std::map<std::string, double> scalars;
  std::map<std::string, std::vector<double>> arrays;

  // Throw OutputError naming the missing entry (a checkpoint of another version).
  double scalar(const std::string& name) const;
  const std::vector<double>& array(const std::string& name) const;
  bool has(const std::string& name) const { return scalars.count(name) || arrays.count(name); }
};

void writeCheckpoint(const std::string& path, const Checkpoint& c);
// Reads a checkpoint; one written a piece a rank comes back joined, its particles in seed order
// (unless `join` is false: then without its particles, for readCheckpointPiece or
// joinCheckpointPieces).
Checkpoint readCheckpoint(const std::string& path, bool join = true);

// A decomposed run's checkpoint a piece a rank (output.checkpoints = "per_rank"): rank r writes
// its particles' arrays and seed indices ("seed_index") to checkpointPiecePath(path, step, r),
// then rank 0 writes the rest to `path`, naming the pieces (scalars "pieces", "pieces_step"), so
// that `path` only ever refers to pieces that are complete.
std::string checkpointPiecePath(const std::string& path, long step, int rank);
// Adds the particles of every piece that `c` (read with join = false) names, in seed order,
// reading one piece at a time; with `keep`, only those whose position it takes, with their seed
// indices ("seed_index"), and "particles" counts them.
void joinCheckpointPieces(Checkpoint& c,
                          const std::function<bool(const double* x)>& keep = nullptr);
// Piece `rank` of the checkpoint `c` names: that rank's particle arrays and their seed indices
// (only the arrays named in `only`, when it is not empty: a pass that needs the positions).
Checkpoint readCheckpointPiece(const Checkpoint& c, int rank,
                               const std::vector<std::string>& only = {});
// Deletes pieces from_rank .. to_rank - 1 of the checkpoint of `step` beside `path` (superseded
// once `path` names other pieces).
void removeCheckpointPieces(const std::string& path, long step, int from_rank, int to_rank);

// Keeps the header and the rows of a CSV file whose column `step_column` is at most `last_step`
// (the rows a restarted run must not repeat are dropped); a missing file stays missing.
void truncateCsv(const std::string& path, int step_column, double last_step);

} // namespace mpsk
