#pragma once
// Frames as HDF5 files plus an XDMF series for ParaView, and CSV time series. Every file is
// written under a temporary name and renamed, so a crash never leaves a half-written frame.
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpsk {

// Host copy of one frame; vectors are N*dim, row-major.
struct FrameData {
  int dim = 0;
  int step = 0;
  double time = 0.0;
  double l0 = 0.0;
  std::vector<double> position, velocity, pressure, number_density;
  std::vector<int> type;
  struct Extra {
    std::string name;
    std::vector<double> values;
  };
  std::vector<Extra> extras;
  std::size_t count() const { return type.size(); }
  // Sets a dataset of the output contract by name (position, velocity, pressure,
  // number_density, type); throws std::invalid_argument for any other name.
  void setContractField(const std::string& name, std::vector<double> values);
};

// Thrown when output cannot be written; the run stops with the I/O exit code.
struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void writeFrameHdf5(const std::string& path, const FrameData& f);
// Reads a frame written by writeFrameHdf5 (contract datasets and attributes; extras by name).
FrameData readFrameHdf5(const std::string& path, const std::vector<std::string>& extras = {});

// A frame written by every rank of a decomposed run (output.frames = "per_rank"): rank r's
// particles in frame_NNNNNN_rankRRRR.h5, with their seed indices in `seed_index`.
std::string framePieceName(int frame, int rank);
// The frame at `path` (DIR/frame_NNNNNN.h5) in either layout: that file, or its per-rank pieces
// joined in seed order.
FrameData readFrame(const std::string& path, const std::vector<std::string>& extras = {});

class FrameSeries {
public:
  // The frames of a series so far, as a checkpoint keeps them.
  struct Resume {
    std::vector<double> times, counts;
    std::vector<std::string> extras;
  };
  // A new series deletes frames of an earlier run in `directory`; a resumed one keeps the frames
  // it lists and deletes later ones.
  explicit FrameSeries(std::string directory, const Resume* resume = nullptr);
  Resume resumeState() const;
  // Writes frame_NNNNNN.h5 and rewrites series.xdmf; returns the frame's path.
  std::string write(const FrameData& f);
  // One rank's file of a frame written in pieces, and how many particles it holds.
  struct Piece {
    std::string file;
    std::size_t count;
  };
  // Lists a frame whose pieces every rank has written (their files in the directory) and
  // rewrites series.xdmf, where its pieces form one spatial collection.
  void addPieces(double time, int dim, const std::vector<Piece>& pieces,
                 const std::vector<std::string>& extras);
  const std::string& directory() const { return _dir; }
  int frames() const { return static_cast<int>(_entries.size()); }

private:
  struct Entry {
    std::vector<Piece> pieces; // one file, or one a rank
    double time;
    std::vector<std::string> extras;
    std::size_t count() const;
  };
  void writeXdmf(int dim) const;
  std::string _dir;
  std::vector<Entry> _entries;
};

// A CSV file with a header row; rows are flushed so that a crash keeps what was written.
class CsvSeries {
public:
  // `append`: continue an existing file (a restart; its header is kept) instead of replacing it.
  CsvSeries(const std::string& path, const std::vector<std::string>& columns, bool append = false);
  ~CsvSeries();
  CsvSeries(const CsvSeries&) = delete;
  CsvSeries& operator=(const CsvSeries&) = delete;
  void row(const std::vector<double>& values);
  void flush();

private:
  std::FILE* _file = nullptr;
  std::size_t _columns;
  std::string _path;
};

void ensureDirectory(const std::string& dir);

} // namespace mpsk
