// The HDF5 recorder: rows appended are read back exactly, also from a file
// whose writer has not closed it yet (a run that stops early).
#include "cosim/common/recorder.hpp"
#include "cosim/common/shape_sequence.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace {
std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()) + ".h5")).string();
}
}  // namespace

TEST(Recorder, AppendsRowsAndReadsBack) {
  std::string file = temp_file("recorder");
  {
    cosim::Recorder r(file, 3);
    auto t = r.series("/time", "s");
    auto x = r.series("/interface/x", "m", 2);
    for (int k = 0; k < 10; ++k) {
      r.append(t, 0.1 * k);
      r.append(x, {1.0 * k, -2.0 * k});
      r.end_step();
    }
  }
  std::vector<std::size_t> dims;
  auto t = cosim::read_dataset(file, "/time", dims);
  ASSERT_EQ(dims, (std::vector<std::size_t>{10}));
  EXPECT_DOUBLE_EQ(t[7], 0.7);
  auto x = cosim::read_dataset(file, "/interface/x", dims);
  ASSERT_EQ(dims, (std::vector<std::size_t>{10, 2}));
  EXPECT_DOUBLE_EQ(x[2 * 9 + 1], -18.0);
  std::remove(file.c_str());
}

TEST(Recorder, FlushedRowsAreReadableWhileOpen) {
  std::string file = temp_file("recorder_open");
  cosim::Recorder r(file, 2);
  auto t = r.series("/time", "s");
  for (int k = 0; k < 6; ++k) r.append(t, k), r.end_step();
  std::vector<std::size_t> dims;
  auto values = cosim::read_dataset(file, "/time", dims);
  // The first row at once (a kill before the first block leaves a readable
  // file), then every 2: flushed after steps 1, 3 and 5; step 6 still buffered.
  EXPECT_EQ(values.size(), 5u);
  EXPECT_THROW(cosim::read_dataset(file, "/absent", dims), std::runtime_error);
  std::remove(file.c_str());
}

TEST(Recorder, RejectsRowOfWrongWidth) {
  std::string file = temp_file("recorder_width");
  cosim::Recorder r(file, 1);
  auto x = r.series("/x", "m", 3);
  EXPECT_THROW(r.append(x, {1.0, 2.0}), std::invalid_argument);
  std::remove(file.c_str());
}

TEST(ShapeSequence, RoundTripsAndValidates) {
  std::string file = temp_file("shapes");
  cosim::ShapeSequence s;
  s.time = {0.0, 0.5};
  s.x = {{0, 1, 2}, {0, 1.5, 2.5}};
  s.y = {{0, -0.1, -0.2}, {0, -0.3, -0.6}};
  cosim::write_shape_sequence(file, s);
  cosim::ShapeSequence back = cosim::read_shape_sequence(file);
  EXPECT_EQ(back.frames(), 2u);
  EXPECT_EQ(back.nodes(), 3u);
  EXPECT_DOUBLE_EQ(back.y[1][2], -0.6);
  EXPECT_TRUE(back.payload_position.empty());
  s.time = {0.5, 0.5};
  cosim::write_shape_sequence(file, s);
  EXPECT_THROW(cosim::read_shape_sequence(file), std::runtime_error);
  std::remove(file.c_str());
}
