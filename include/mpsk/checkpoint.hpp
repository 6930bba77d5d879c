#pragma once
// The complete state of a run in one HDF5 file, so that `mpsk run --restart FILE` continues it
// exactly: particle arrays (as doubles, bit for bit), model state (Kondo's n^k, n^{k-1}), the
// step counters and probe histories, and the deck text with its overrides. Written through a
// temporary name and renamed, like frames.
#include <map>
#include <string>
#include <vector>

namespace mpsk {

struct Checkpoint {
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
Checkpoint readCheckpoint(const std::string& path);

// Keeps the header and the rows of a CSV file whose column `step_column` is at most `last_step`
// (the rows a restarted run must not repeat are dropped); a missing file stays missing.
void truncateCsv(const std::string& path, int step_column, double last_step);

} // namespace mpsk
