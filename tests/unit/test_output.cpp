// Output contract: HDF5 datasets and attributes, atomic writes, an XDMF series that names frames.
#include "mpsk/io/output.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using namespace mpsk;

FrameData sampleFrame(int dim, int n) {
  FrameData f;
  f.dim = dim;
  f.step = 42;
  f.time = 0.125;
  f.l0 = 0.01;
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) {
      f.position.push_back(i + 0.1 * d);
      f.velocity.push_back(-i - 0.1 * d);
    }
    f.pressure.push_back(100.0 * i);
    f.number_density.push_back(6.5 + i);
    f.type.push_back(i % 3);
  }
  f.extras.push_back({"free_surface", std::vector<double>(n, 1.0)});
  return f;
}

TEST(Output, FrameRoundTripsThroughHdf5) {
  const fs::path dir = fs::temp_directory_path() / "mpsk_test_output";
  fs::remove_all(dir);
  for (int dim : {2, 3}) {
    FrameSeries series(dir.string());
    const FrameData f = sampleFrame(dim, 17);
    const std::string path = series.write(f);
    const FrameData g = readFrameHdf5(path, {"free_surface"});
    EXPECT_EQ(g.dim, dim);
    EXPECT_EQ(g.step, 42);
    EXPECT_DOUBLE_EQ(g.time, 0.125);
    EXPECT_DOUBLE_EQ(g.l0, 0.01);
    EXPECT_EQ(g.position, f.position);
    EXPECT_EQ(g.velocity, f.velocity);
    EXPECT_EQ(g.pressure, f.pressure);
    EXPECT_EQ(g.number_density, f.number_density);
    EXPECT_EQ(g.type, f.type);
    ASSERT_EQ(g.extras.size(), 1u);
    EXPECT_EQ(g.extras[0].values, f.extras[0].values);
    for (const auto& e : fs::directory_iterator(dir))
      EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    std::ifstream xdmf(dir / "series.xdmf");
    std::stringstream text;
    text << xdmf.rdbuf();
    EXPECT_NE(text.str().find("frame_000000.h5:/position"), std::string::npos);
    EXPECT_NE(text.str().find(dim == 3 ? "GeometryType=\"XYZ\"" : "GeometryType=\"XY\""),
              std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(Output, CsvHasHeaderAndRows) {
  const fs::path file = fs::temp_directory_path() / "mpsk_test.csv";
  {
    CsvSeries csv(file.string(), {"time", "value"});
    csv.row({0.5, 2.0});
    EXPECT_THROW(csv.row({1.0}), std::logic_error);
  }
  std::ifstream in(file);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header, "time,value");
  EXPECT_EQ(row, "0.5,2");
  fs::remove(file);
}

TEST(Output, UnwritableDirectoryIsAnError) {
  EXPECT_THROW(FrameSeries("/proc/mpsk-cannot-write-here"), OutputError);
}

} // namespace
