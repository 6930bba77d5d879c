#include "mpsk/io/output.hpp"

#include "mpsk/io/checkpoint.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace mpsk {

namespace fs = std::filesystem;

void ensureDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw OutputError("cannot create output directory " + dir + ": " + ec.message());
}

namespace {

void check(herr_t status, const std::string& what) {
  if (status < 0)
    throw OutputError("HDF5: " + what);
}

void writeDataset(hid_t file, const char* name, hid_t type, const void* data, std::size_t rows,
                  int cols) {
  hsize_t dims[2] = {static_cast<hsize_t>(rows), static_cast<hsize_t>(cols)};
  const hid_t space = H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr);
  const hid_t set = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (set < 0) {
    H5Sclose(space);
    throw OutputError(std::string("HDF5: cannot create dataset ") + name);
  }
  const herr_t status = rows ? H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) : 0;
  H5Dclose(set);
  H5Sclose(space);
  check(status, std::string("cannot write dataset ") + name);
}

template <class T> void writeAttribute(hid_t file, const char* name, hid_t type, T value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Awrite(attr, type, &value);
  H5Aclose(attr);
  H5Sclose(space);
  check(status, std::string("cannot write attribute ") + name);
}

// Writes `text` to `path` through a temporary file and an atomic rename.
void writeTextAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    out.flush();
    if (!out)
      throw OutputError("cannot write " + tmp);
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec)
    throw OutputError("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

// Creates `path` under a temporary name, lets `fill` write into it, then renames it: a reader
// (or a crash) never sees a half-written file.
template <class Fill> void writeHdf5Atomically(const std::string& path, Fill&& fill) {
  const std::string tmp = path + ".tmp";
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // errors become exceptions, not stderr dumps
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0)
    throw OutputError("HDF5: cannot create " + tmp);
  try {
    fill(file);
  } catch (...) {
    H5Fclose(file);
    std::remove(tmp.c_str());
    throw;
  }
  check(H5Fclose(file), "cannot close " + tmp);
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec)
    throw OutputError("cannot rename " + tmp + " to " + path + ": " + ec.message());
}

} // namespace

void FrameData::setContractField(const std::string& name, std::vector<double> values) {
  if (name == "position")
    position = std::move(values);
  else if (name == "velocity")
    velocity = std::move(values);
  else if (name == "pressure")
    pressure = std::move(values);
  else if (name == "number_density")
    number_density = std::move(values);
  else if (name == "type")
    type.assign(values.begin(), values.end());
  else
    throw std::invalid_argument("no frame dataset '" + name + "' in the output contract");
}

void writeFrameHdf5(const std::string& path, const FrameData& f) {
  writeHdf5Atomically(path, [&](hid_t file) {
    const std::size_t n = f.count();
    writeDataset(file, "position", H5T_NATIVE_DOUBLE, f.position.data(), n, f.dim);
    writeDataset(file, "velocity", H5T_NATIVE_DOUBLE, f.velocity.data(), n, f.dim);
    writeDataset(file, "pressure", H5T_NATIVE_DOUBLE, f.pressure.data(), n, 1);
    writeDataset(file, "number_density", H5T_NATIVE_DOUBLE, f.number_density.data(), n, 1);
    writeDataset(file, "type", H5T_NATIVE_INT, f.type.data(), n, 1);
    for (const auto& e : f.extras)
      writeDataset(file, e.name.c_str(), H5T_NATIVE_DOUBLE, e.values.data(), n, 1);
    writeAttribute(file, "time", H5T_NATIVE_DOUBLE, f.time);
    writeAttribute(file, "step", H5T_NATIVE_INT, f.step);
    writeAttribute(file, "dim", H5T_NATIVE_INT, f.dim);
    writeAttribute(file, "l0", H5T_NATIVE_DOUBLE, f.l0);
  });
}

namespace {

std::vector<hsize_t> datasetShape(hid_t file, const char* name) {
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  if (set < 0)
    throw OutputError(std::string("HDF5: no dataset ") + name);
  const hid_t space = H5Dget_space(set);
  const int rank = H5Sget_simple_extent_ndims(space);
  std::vector<hsize_t> dims(rank > 0 ? rank : 0);
  if (rank > 0)
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  H5Sclose(space);
  H5Dclose(set);
  return dims;
}

template <class T> std::vector<T> readDataset(hid_t file, const char* name, hid_t type) {
  const auto dims = datasetShape(file, name);
  std::size_t n = 1;
  for (auto d : dims)
    n *= d;
  std::vector<T> data(n);
  const hid_t set = H5Dopen2(file, name, H5P_DEFAULT);
  const herr_t status = n ? H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) : 0;
  H5Dclose(set);
  check(status, std::string("cannot read dataset ") + name);
  return data;
}

template <class T> T readAttribute(hid_t file, const char* name, hid_t type) {
  T value{};
  const hid_t attr = H5Aopen(file, name, H5P_DEFAULT);
  if (attr < 0)
    throw OutputError(std::string("HDF5: no attribute ") + name);
  const herr_t status = H5Aread(attr, type, &value);
  H5Aclose(attr);
  check(status, std::string("cannot read attribute ") + name);
  return value;
}

} // namespace

FrameData readFrameHdf5(const std::string& path, const std::vector<std::string>& extras) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0)
    throw OutputError("HDF5: cannot open " + path);
  FrameData f;
  try {
    f.dim = readAttribute<int>(file, "dim", H5T_NATIVE_INT);
    f.step = readAttribute<int>(file, "step", H5T_NATIVE_INT);
    f.time = readAttribute<double>(file, "time", H5T_NATIVE_DOUBLE);
    f.l0 = readAttribute<double>(file, "l0", H5T_NATIVE_DOUBLE);
    f.position = readDataset<double>(file, "position", H5T_NATIVE_DOUBLE);
    f.velocity = readDataset<double>(file, "velocity", H5T_NATIVE_DOUBLE);
    f.pressure = readDataset<double>(file, "pressure", H5T_NATIVE_DOUBLE);
    f.number_density = readDataset<double>(file, "number_density", H5T_NATIVE_DOUBLE);
    f.type = readDataset<int>(file, "type", H5T_NATIVE_INT);
    for (const auto& e : extras)
      f.extras.push_back({e, readDataset<double>(file, e.c_str(), H5T_NATIVE_DOUBLE)});
    const auto shape = datasetShape(file, "position");
    if (shape.size() != 2 || shape[1] != static_cast<hsize_t>(f.dim))
      throw OutputError("HDF5: " + path + ": position is not N x dim");
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  H5Fclose(file);
  return f;
}

std::string framePieceName(int frame, int rank) {
  char name[48];
  std::snprintf(name, sizeof name, "frame_%06d_rank%04d.h5", frame, rank);
  return name;
}

namespace {

// The per-rank pieces of frame `stem` (DIR/frame_NNNNNN) in rank order; none for a one-file frame.
std::vector<fs::path> piecesOf(const fs::path& stem) {
  std::vector<fs::path> pieces;
  const fs::path dir = stem.has_parent_path() ? stem.parent_path() : fs::path(".");
  const std::string prefix = stem.filename().string() + "_rank";
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) == 0 && e.path().extension() == ".h5")
      pieces.push_back(e.path());
  }
  std::sort(pieces.begin(), pieces.end());
  return pieces;
}

// Every frame's pieces in `dir` (frame_NNNNNN_rankRRRR.h5), by frame index, in rank order: one
// listing for a whole series.
std::map<int, std::vector<fs::path>> piecesByFrame(const fs::path& dir) {
  std::map<int, std::vector<fs::path>> pieces;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string(); // frame_NNNNNN_rankRRRR.h5
    if (name.size() == 24 && name.rfind("frame_", 0) == 0 && name.compare(12, 5, "_rank") == 0 &&
        e.path().extension() == ".h5")
      pieces[std::atoi(name.c_str() + 6)].push_back(e.path());
  }
  for (auto& [frame, files] : pieces)
    std::sort(files.begin(), files.end());
  return pieces;
}

// Where each particle of several pieces lies, (piece, row), in the order of their seed indices
// (`seed_indices[k]`: piece k's).
std::vector<std::pair<int, std::size_t>>
seedOrder(const std::vector<const std::vector<double>*>& seed_indices) {
  std::vector<std::pair<double, std::pair<int, std::size_t>>> order;
  for (int k = 0; k < int(seed_indices.size()); ++k)
    for (std::size_t i = 0; i < seed_indices[k]->size(); ++i)
      order.push_back({(*seed_indices[k])[i], {k, i}});
  std::sort(order.begin(), order.end());
  std::vector<std::pair<int, std::size_t>> at(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
    at[i] = order[i].second;
  return at;
}

std::size_t particlesIn(const fs::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0)
    throw OutputError("HDF5: cannot open " + file.string());
  std::size_t n = 0;
  try {
    n = std::size_t(datasetShape(f, "type").at(0));
  } catch (...) {
    H5Fclose(f);
    throw;
  }
  H5Fclose(f);
  return n;
}

} // namespace

FrameData readFrame(const std::string& path, const std::vector<std::string>& extras) {
  if (fs::exists(path))
    return readFrameHdf5(path, extras);
  const fs::path stem = fs::path(path).replace_extension();
  const auto pieces = piecesOf(stem);
  if (pieces.empty())
    throw OutputError("HDF5: cannot open " + path + " (nor per-rank pieces of it)");
  std::vector<std::string> wanted = extras;
  wanted.push_back("seed_index");
  std::vector<FrameData> parts;
  for (const auto& p : pieces)
    parts.push_back(readFrameHdf5(p.string(), wanted));
  FrameData f = parts.front();
  std::vector<const std::vector<double>*> seed_indices;
  for (const auto& part : parts)
    seed_indices.push_back(&part.extras.back().values);
  const auto order = seedOrder(seed_indices);
  const int d = f.dim;
  f.position.clear(), f.velocity.clear(), f.pressure.clear(), f.number_density.clear();
  f.type.clear();
  f.extras.pop_back();
  for (auto& e : f.extras)
    e.values.clear();
  for (const auto& [piece, i] : order) {
    const FrameData& p = parts[piece];
    f.position.insert(f.position.end(), p.position.begin() + i * d, p.position.begin() + i * d + d);
    f.velocity.insert(f.velocity.end(), p.velocity.begin() + i * d, p.velocity.begin() + i * d + d);
    f.pressure.push_back(p.pressure[i]);
    f.number_density.push_back(p.number_density[i]);
    f.type.push_back(p.type[i]);
    for (std::size_t e = 0; e < f.extras.size(); ++e)
      f.extras[e].values.push_back(p.extras[e].values[i]);
  }
  return f;
}

std::size_t FrameSeries::Entry::count() const {
  std::size_t n = 0;
  for (const auto& p : pieces)
    n += p.count;
  return n;
}

FrameSeries::FrameSeries(std::string directory, const Resume* resume) : _dir(std::move(directory)) {
  ensureDirectory(_dir);
  if (resume) {
    // A restart keeps the frames up to its checkpoint and rewrites any written after it.
    const auto written_in_pieces = piecesByFrame(_dir); // frames written on several ranks
    for (std::size_t k = 0; k < resume->times.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06zu", k);
      Entry e{{}, resume->times[k], resume->extras};
      const auto found = written_in_pieces.find(int(k));
      const std::vector<fs::path> pieces =
          found == written_in_pieces.end() ? std::vector<fs::path>{} : found->second;
      for (const auto& p : pieces)
        e.pieces.push_back({p.filename().string(), particlesIn(p)});
      if (pieces.empty())
        e.pieces.push_back({std::string(name) + ".h5", std::size_t(resume->counts[k])});
      else
        e.extras.push_back("seed_index");
      _entries.push_back(e);
    }
    for (const auto& entry : fs::directory_iterator(_dir)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".h5" &&
          std::atoi(name.c_str() + 6) >= frames())
        fs::remove(entry.path());
    }
    return;
  }
  // Frames of an earlier run in the same directory would mix with this run's in a file browser.
  for (const auto& entry : fs::directory_iterator(_dir)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("frame_", 0) == 0 && entry.path().extension() == ".h5")
      fs::remove(entry.path());
  }
}

FrameSeries::Resume FrameSeries::resumeState() const {
  Resume r;
  for (const auto& e : _entries) {
    r.times.push_back(e.time);
    r.counts.push_back(double(e.count()));
    r.extras.clear();
    for (const auto& x : e.extras)
      if (x != "seed_index") // written with the pieces of a frame, not a field the deck asked for
        r.extras.push_back(x);
  }
  return r;
}

std::string FrameSeries::write(const FrameData& f) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.h5", frames());
  const std::string path = (fs::path(_dir) / name).string();
  writeFrameHdf5(path, f);
  Entry e{{{name, f.count()}}, f.time, {}};
  for (const auto& x : f.extras)
    e.extras.push_back(x.name);
  _entries.push_back(e);
  writeXdmf(f.dim);
  return path;
}

void FrameSeries::addPieces(double time, int dim, const std::vector<Piece>& pieces,
                            const std::vector<std::string>& extras) {
  _entries.push_back({pieces, time, extras});
  writeXdmf(dim);
}

void FrameSeries::writeXdmf(int dim) const {
  std::ostringstream x;
  x.precision(17);
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
    << "<Xdmf Version=\"3.0\">\n <Domain>\n"
    << "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : _entries) {
    // One file's particles; a frame in pieces nests one such grid a rank in a spatial collection.
    const auto uniform = [&](const Piece& piece, const std::string& indent, bool timed) {
      const std::string n = std::to_string(piece.count);
      auto item = [&](const std::string& set, const std::string& dims, const char* type,
                      int precision) {
        std::ostringstream s;
        s << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\""
          << precision << "\" Format=\"HDF\">" << piece.file << ":/" << set << "</DataItem>";
        return s.str();
      };
      auto scalar = [&](const std::string& set, const char* type, int precision) {
        return indent + " <Attribute Name=\"" + set +
               "\" AttributeType=\"Scalar\" Center=\"Node\">" + item(set, n, type, precision) +
               "</Attribute>\n";
      };
      const std::string vdims = n + " " + std::to_string(dim);
      x << indent << "<Grid Name=\"" << piece.file << "\" GridType=\"Uniform\">\n";
      if (timed)
        x << indent << " <Time Value=\"" << e.time << "\"/>\n";
      x << indent << " <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
        << "\" NodesPerElement=\"1\"/>\n"
        << indent << " <Geometry GeometryType=\"" << (dim == 3 ? "XYZ" : "XY") << "\">"
        << item("position", vdims, "Float", 8) << "</Geometry>\n"
        << indent << " <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"
        << item("velocity", vdims, "Float", 8) << "</Attribute>\n"
        << scalar("pressure", "Float", 8) << scalar("number_density", "Float", 8)
        << scalar("type", "Int", 4);
      for (const auto& extra : e.extras)
        x << scalar(extra, "Float", 8);
      x << indent << "</Grid>\n";
    };
    if (e.pieces.size() == 1) {
      uniform(e.pieces.front(), "   ", true);
      continue;
    }
    x << "   <Grid Name=\"frame_" << &e - _entries.data()
      << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "    <Time Value=\"" << e.time << "\"/>\n";
    for (const auto& piece : e.pieces)
      uniform(piece, "    ", false);
    x << "   </Grid>\n";
  }
  x << "  </Grid>\n </Domain>\n</Xdmf>\n";
  writeTextAtomically((fs::path(_dir) / "series.xdmf").string(), x.str());
}

CsvSeries::CsvSeries(const std::string& path, const std::vector<std::string>& columns, bool append)
    : _columns(columns.size()), _path(path) {
  if (append && fs::exists(path) && fs::file_size(path) > 0) {
    _file = std::fopen(path.c_str(), "a");
    if (!_file)
      throw OutputError("cannot append to " + path);
    return;
  }
  _file = std::fopen(path.c_str(), "w");
  if (!_file)
    throw OutputError("cannot create " + path);
  for (std::size_t c = 0; c < columns.size(); ++c)
    std::fprintf(_file, "%s%s", c ? "," : "", columns[c].c_str());
  std::fputc('\n', _file);
  std::fflush(_file);
}

CsvSeries::~CsvSeries() {
  if (_file)
    std::fclose(_file);
}

void CsvSeries::row(const std::vector<double>& values) {
  if (values.size() != _columns)
    throw std::logic_error("CSV row of " + std::to_string(values.size()) + " values for " +
                           std::to_string(_columns) + " columns in " + _path);
  for (std::size_t c = 0; c < values.size(); ++c)
    std::fprintf(_file, "%s%.10g", c ? "," : "", values[c]);
  std::fputc('\n', _file);
}

void CsvSeries::flush() {
  if (std::fflush(_file) != 0)
    throw OutputError("cannot write " + _path);
}

namespace {

constexpr int checkpoint_version = 1;

std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& i : items)
    s += i + '\n';
  return s;
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> items;
  std::size_t start = 0;
  for (std::size_t end; (end = s.find('\n', start)) != std::string::npos; start = end + 1)
    items.push_back(s.substr(start, end - start));
  return items;
}

void writeText(hid_t file, const char* name, const std::string& text) {
  writeDataset(file, name, H5T_NATIVE_CHAR, text.data(), text.size(), 1);
}

std::string readText(hid_t file, const char* name) {
  const auto chars = readDataset<char>(file, name, H5T_NATIVE_CHAR);
  return std::string(chars.begin(), chars.end());
}

} // namespace

double Checkpoint::scalar(const std::string& name) const {
  const auto it = scalars.find(name);
  if (it == scalars.end())
    throw OutputError("checkpoint has no value '" + name + "'");
  return it->second;
}

const std::vector<double>& Checkpoint::array(const std::string& name) const {
  const auto it = arrays.find(name);
  if (it == arrays.end())
    throw OutputError("checkpoint has no array '" + name + "'");
  return it->second;
}

void writeCheckpoint(const std::string& path, const Checkpoint& c) {
  writeHdf5Atomically(path, [&](hid_t file) {
    writeAttribute(file, "mpsk_checkpoint_version", H5T_NATIVE_INT, checkpoint_version);
    writeAttribute(file, "dim", H5T_NATIVE_INT, c.dim);
    writeText(file, "deck_text", c.deck_text);
    writeText(file, "deck_source", c.deck_source);
    writeText(file, "overrides", join(c.overrides));
    std::vector<std::string> names;
    std::vector<double> values;
    for (const auto& [k, v] : c.scalars) {
      names.push_back(k);
      values.push_back(v);
    }
    writeText(file, "scalar_names", join(names));
    writeDataset(file, "scalar_values", H5T_NATIVE_DOUBLE, values.data(), values.size(), 1);
    names.clear();
    for (const auto& [k, v] : c.arrays) {
      names.push_back(k);
      writeDataset(file, ("array_" + k).c_str(), H5T_NATIVE_DOUBLE, v.data(), v.size(), 1);
    }
    writeText(file, "array_names", join(names));
  });
}

std::string checkpointPiecePath(const std::string& path, long step, int rank) {
  const fs::path p(path);
  char suffix[48];
  std::snprintf(suffix, sizeof suffix, "_step%08ld_rank%04d.h5", step, rank);
  return (p.parent_path() / (p.stem().string() + suffix)).string();
}

void removeCheckpointPieces(const std::string& path, long step, int from_rank, int to_rank) {
  std::error_code ec;
  for (int r = from_rank; r < to_rank; ++r)
    fs::remove(checkpointPiecePath(path, step, r), ec);
}

namespace {
Checkpoint readCheckpointFile(const std::string& path, const std::vector<std::string>& only = {});
} // namespace

Checkpoint readCheckpointPiece(const Checkpoint& c, int rank,
                               const std::vector<std::string>& only) {
  const int pieces = int(c.scalar("pieces"));
  const long step = long(c.scalar("pieces_step"));
  const std::string piece = checkpointPiecePath(c.path, step, rank);
  if (!fs::exists(piece))
    throw OutputError(c.path + " names " + std::to_string(pieces) + " pieces of step " +
                      std::to_string(step) + ", but " + piece + " is missing");
  Checkpoint part = readCheckpointFile(piece, only);
  if (long(part.scalar("step")) != step)
    throw OutputError(piece + " holds step " + std::to_string(long(part.scalar("step"))) + ", " +
                      c.path + " names step " + std::to_string(step));
  return part;
}

void joinCheckpointPieces(Checkpoint& c, const std::function<bool(const double* x)>& keep) {
  const int pieces = int(c.scalar("pieces"));
  std::map<std::string, std::vector<double>> rows; // the kept rows of every array, piece order
  std::map<std::string, std::size_t> widths;       // values per particle
  for (int r = 0; r < pieces; ++r) {               // one piece in memory at a time
    const Checkpoint part = readCheckpointPiece(c, r);
    const std::size_t n = part.array("seed_index").size();
    if (n == 0)
      continue;
    const std::vector<double>& x = part.array("position");
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < n; ++i)
      if (!keep || keep(&x[i * c.dim]))
        kept.push_back(i);
    for (const auto& [key, values] : part.arrays) {
      const std::size_t width = values.size() / n;
      if (values.size() != n * width || (widths.count(key) && widths[key] != width))
        throw OutputError(c.path + ": the pieces' array '" + key + "' differ in width");
      widths[key] = width;
      std::vector<double>& to = rows[key];
      for (std::size_t i : kept)
        to.insert(to.end(), values.begin() + i * width, values.begin() + (i + 1) * width);
    }
  }
  const std::vector<double>& seed_index = rows["seed_index"];
  if (!keep && std::size_t(c.scalar("particles")) != seed_index.size())
    throw OutputError(c.path + " holds " + std::to_string(long(c.scalar("particles"))) +
                      " particles, its pieces " + std::to_string(seed_index.size()));
  const auto order = seedOrder({&seed_index});
  for (auto& [key, values] : rows) {
    if (key == "seed_index" && !keep)
      continue;
    const std::size_t width = widths[key];
    if (values.size() != seed_index.size() * width)
      throw OutputError(c.path + ": the pieces' array '" + key + "' differ in width");
    std::vector<double> sorted(values.size());
    for (std::size_t k = 0; k < order.size(); ++k)
      std::copy_n(values.begin() + order[k].second * width, width, sorted.begin() + k * width);
    c.arrays[key] = std::move(sorted);
  }
  c.scalars["particles"] = double(seed_index.size());
}

Checkpoint readCheckpoint(const std::string& path, bool join) {
  Checkpoint c = readCheckpointFile(path);
  c.path = path;
  if (join && c.has("pieces"))
    joinCheckpointPieces(c);
  return c;
}

namespace {

Checkpoint readCheckpointFile(const std::string& path, const std::vector<std::string>& only) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0)
    throw OutputError("cannot open checkpoint " + path);
  Checkpoint c;
  try {
    const int version = readAttribute<int>(file, "mpsk_checkpoint_version", H5T_NATIVE_INT);
    if (version != checkpoint_version)
      throw OutputError(path + ": checkpoint version " + std::to_string(version) +
                        ", this mpsk reads version " + std::to_string(checkpoint_version));
    c.dim = readAttribute<int>(file, "dim", H5T_NATIVE_INT);
    c.deck_text = readText(file, "deck_text");
    c.deck_source = readText(file, "deck_source");
    c.overrides = split(readText(file, "overrides"));
    const auto names = split(readText(file, "scalar_names"));
    const auto values = readDataset<double>(file, "scalar_values", H5T_NATIVE_DOUBLE);
    if (names.size() != values.size())
      throw OutputError(path + ": scalar names and values differ in number");
    for (std::size_t i = 0; i < names.size(); ++i)
      c.scalars[names[i]] = values[i];
    for (const auto& k : split(readText(file, "array_names")))
      if (only.empty() || std::find(only.begin(), only.end(), k) != only.end())
        c.arrays[k] = readDataset<double>(file, ("array_" + k).c_str(), H5T_NATIVE_DOUBLE);
  } catch (const OutputError& e) {
    H5Fclose(file);
    throw OutputError(std::string(e.what()) + " (reading " + path + ")");
  }
  H5Fclose(file);
  return c;
}

} // namespace

void truncateCsv(const std::string& path, int step_column, double last_step) {
  std::ifstream in(path);
  if (!in)
    return;
  std::string header, line, kept;
  std::getline(in, header);
  while (std::getline(in, line)) {
    std::size_t pos = 0;
    for (int c = 0; c < step_column && pos != std::string::npos; ++c)
      if ((pos = line.find(',', pos)) != std::string::npos)
        ++pos;
    if (pos == std::string::npos)
      continue; // a row cut short by a kill
    const double step = std::strtod(line.c_str() + pos, nullptr);
    if (step <= last_step &&
        std::count(line.begin(), line.end(), ',') == std::count(header.begin(), header.end(), ','))
      kept += line + '\n';
  }
  in.close();
  writeTextAtomically(path, header + '\n' + kept);
}

} // namespace mpsk
