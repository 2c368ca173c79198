// Restart state files: what is saved is loaded bit for bit, a damaged or
// foreign file is refused, and a recorder continued from a checkpoint's rows
// holds exactly those rows and what follows.
#include "cosim/common/recorder.hpp"
#include "cosim/common/state_archive.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace {

std::string temp_file(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + std::to_string(::getpid()))).string();
}

// Members of some solver, listed once for saving and loading.
struct Members {
  double t = 0;
  long step = 0;
  bool flag = false;
  std::vector<double> u;
  std::vector<int> cells;
  std::string note;
  void archive(cosim::StateArchive& a) {
    auto s = a.scope("solver");
    a.field("t", t), a.field("step", step), a.field("flag", flag), a.field("u", u), a.field("cells", cells);
    a.field("note", note);
  }
};

}  // namespace

TEST(StateArchive, SavedMembersLoadBitForBit) {
  const std::string file = temp_file("state-archive");
  Members saved{0.1 + 0.2, 123456789012L,
                true,      {1.0 / 3.0, -0.0, std::numeric_limits<double>::denorm_min(), 1e308},
                {-1, 7},   "a note, with spaces"};
  cosim::StateArchive out = cosim::StateArchive::for_saving();
  out.header()["step"] = 42;
  saved.archive(out);
  out.write(file);
  EXPECT_FALSE(std::filesystem::exists(file + ".tmp"));

  cosim::StateArchive in = cosim::StateArchive::load(file);
  EXPECT_EQ(in.header()["step"], 42);
  EXPECT_EQ(cosim::StateArchive::read_header(file)["step"], 42);
  EXPECT_TRUE(in.has("solver/u"));
  Members loaded;
  loaded.archive(in);
  EXPECT_EQ(std::memcmp(&loaded.t, &saved.t, sizeof saved.t), 0);
  EXPECT_EQ(loaded.step, saved.step);
  EXPECT_TRUE(loaded.flag);
  ASSERT_EQ(loaded.u.size(), saved.u.size());
  EXPECT_EQ(std::memcmp(loaded.u.data(), saved.u.data(), 8 * saved.u.size()), 0);  // -0.0 stays -0.0
  EXPECT_EQ(loaded.cells, saved.cells);
  EXPECT_EQ(loaded.note, saved.note);
  std::filesystem::remove(file);
}

TEST(StateArchive, MissingEntryNamesItAndTheFile) {
  const std::string file = temp_file("state-archive-missing");
  cosim::StateArchive out = cosim::StateArchive::for_saving();
  double t = 1.0;
  out.field("t", t);
  out.write(file);
  cosim::StateArchive in = cosim::StateArchive::load(file);
  Members m;
  try {
    m.archive(in);
    FAIL() << "a missing entry was loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no entry 'solver/t'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
  std::filesystem::remove(file);
}

TEST(StateArchive, DamagedOrForeignFileIsRefused) {
  const std::string file = temp_file("state-archive-damaged");
  cosim::StateArchive out = cosim::StateArchive::for_saving();
  std::vector<double> u(100, 2.5);
  out.field("u", u);
  out.write(file);
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    f.put('\x7f');  // one byte of a value
  }
  EXPECT_THROW(cosim::StateArchive::load(file), std::runtime_error);
  std::ofstream(file) << "{\"not\": \"a state file\"}";
  EXPECT_THROW(cosim::StateArchive::load(file), std::runtime_error);
  std::filesystem::remove(file);
}

TEST(Recorder, ContinuedFromACheckpointCutsEverySeriesToItsRows) {
  const std::string file = temp_file("recorder-continue") + ".h5";
  cosim::Recorder::RowCounts rows;
  {
    cosim::Recorder r(file, 2);
    auto t = r.series("/time", "s");
    auto x = r.series("/interface/x", "m", 3);
    for (int k = 0; k < 10; ++k) {
      r.append(t, 0.1 * k), r.append(x, {1.0 * k, 2.0 * k, 3.0 * k});
      r.end_step();
      if (k == 3) rows = r.rows();  // the checkpoint: rows 0..3
    }
    r.write_matrix("/fixed", "1", {1.0, 2.0}, 2, 0);
  }
  EXPECT_EQ(rows.at("/time"), 4u);
  {
    cosim::Recorder r(file, 2, rows);
    auto t = r.series("/time", "s");
    auto x = r.series("/interface/x", "m", 3);
    r.write_matrix("/fixed", "1", {1.0, 2.0}, 2, 0);  // fixed data written again replaces the old
    for (int k = 4; k < 6; ++k) {
      r.append(t, 0.1 * k + 100), r.append(x, {-1.0, -2.0, -3.0});
      r.end_step();
    }
  }
  std::vector<std::size_t> dims;
  auto t = cosim::read_dataset(file, "/time", dims);
  ASSERT_EQ(dims, std::vector<std::size_t>{6});
  EXPECT_EQ(t[3], 0.1 * 3);
  EXPECT_EQ(t[4], 0.1 * 4 + 100);
  auto x = cosim::read_dataset(file, "/interface/x", dims);
  ASSERT_EQ(dims, (std::vector<std::size_t>{6, 3}));
  EXPECT_EQ(x[3 * 3 + 2], 9.0);
  EXPECT_EQ(x[5 * 3], -1.0);
  cosim::Recorder::RowCounts none;
  EXPECT_THROW(
      {
        cosim::Recorder r(file, 2, none);
        r.series("/time", "s");
      },
      std::runtime_error);
  std::filesystem::remove(file);
}
