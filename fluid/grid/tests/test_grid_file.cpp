// The grid file (grid.h5): every frame written is read back bit for bit, and a
// file that cannot be created is an error naming it.
#include "cosim/common/recorder.hpp"
#include "cosim/grid/grid_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

using namespace cosim;
using namespace cosim::grid;

TEST(GridFile, FramesAndSeriesReadBackExactly) {
  const std::string file = testing::TempDir() + "grid_file_test.h5";
  SurfaceLayout layout;
  layout.ni = 4;
  layout.surface_cells = 2;
  StructuredGrid g(4, 3);
  QualityReport q;
  {
    GridFile out(file, layout, 3);
    for (int frame = 0; frame < 2; ++frame) {
      for (std::size_t v = 0; v < g.vertices(); ++v) g.x[v] = 0.1 * v + frame, g.y[v] = 1.0 / (v + 1.0) - frame;
      q.min_jacobian = 1e-3 * (frame + 1);
      out.append(0.5 * frame, g, 7 + frame, q);
    }
  }
  std::vector<std::size_t> dims;
  const std::vector<double> x = read_dataset(file, "/grid/x", dims);
  ASSERT_EQ(dims, (std::vector<std::size_t>{2, 5, 4}));
  const std::vector<double> y = read_dataset(file, "/grid/y", dims);
  for (std::size_t v = 0; v < g.vertices(); ++v) {
    EXPECT_EQ(x[g.vertices() + v], 0.1 * v + 1);  // the second frame
    EXPECT_EQ(y[v], 1.0 / (v + 1.0));             // the first
  }
  EXPECT_EQ(read_dataset(file, "/grid/time", dims), (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(read_dataset(file, "/grid/iterations", dims), (std::vector<double>{7.0, 8.0}));
  EXPECT_EQ(read_dataset(file, "/grid/min_jacobian", dims), (std::vector<double>{1e-3, 2e-3}));
  std::remove(file.c_str());
}

TEST(GridFile, UncreatableFileIsAnErrorNamingIt) {
  SurfaceLayout layout;
  layout.ni = 2;
  const std::string bad = testing::TempDir() + "no_such_directory/grid.h5";
  try {
    GridFile out(bad, layout, 2);
    FAIL() << "created " << bad;
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
  }
}
