// cosim sweep's plan (coupler/launcher/sweep.hpp): the points of a product and
// of a zip, ranges with both ends, and sweep-file errors that name their path.
#include "sweep.hpp"

#include "cosim/common/threads.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace cosim;
using namespace cosim::launcher;

namespace {

// A sweep file and its base case in a fresh directory; returns the sweep file.
std::string write_sweep(const std::string& sweep_text) {
  static int n = 0;
  const std::string dir = std::filesystem::temp_directory_path().string() + "/cosim-sweep-test-" +
                          std::to_string(::getpid()) + "-" + std::to_string(n++);
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/base.json")
      << R"({"run": {"t_end_s": 1.0}, "structure": {"payload_mass_kg": 20, "k": [1, 2]}})";
  std::ofstream(dir + "/sweep.json") << sweep_text;
  return dir + "/sweep.json";
}

SweepPlan plan_of(const std::string& sweep_text) {
  const std::string file = write_sweep(sweep_text);
  return read_sweep(Config::load(file), file);
}

std::string error_path(const std::string& sweep_text) { return test_support::config_error_path(plan_of, sweep_text); }

}  // namespace

TEST(Sweep, ProductTakesEveryCombinationLastParameterFastest) {
  SweepPlan p = plan_of(R"({"base_case": "base.json", "parameters": [
      {"path": "structure.payload_mass_kg", "values": [10, 20]},
      {"path": "structure.k.1", "from": 1.0, "to": 2.0, "count": 3}]})");
  ASSERT_EQ(p.points.size(), 6u);
  EXPECT_EQ(p.points[0].name, "p000");
  EXPECT_EQ(p.points[5].name, "p005");
  EXPECT_EQ(p.points[0].values[0], 10);
  EXPECT_EQ(p.points[2].values[0], 10);
  EXPECT_EQ(p.points[3].values[0], 20);
  EXPECT_DOUBLE_EQ(p.points[1].values[1].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(p.points[2].values[1].get<double>(), 2.0);  // the range's end, exactly
  EXPECT_DOUBLE_EQ(p.points[5].values[1].get<double>(), 2.0);
  EXPECT_FALSE(p.zip);
  EXPECT_TRUE(std::filesystem::path(p.base_case).is_absolute());
}

TEST(Sweep, ZipPairsTheKthValues) {
  SweepPlan p = plan_of(R"({"base_case": "base.json", "combine": "zip", "set": {"run.t_end_s": 0.5},
      "parameters": [{"path": "structure.payload_mass_kg", "values": [10, 40]},
                     {"path": "run.t_end_s", "values": [0.1, 0.2]}]})");
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.points[1].values[0], 40);
  EXPECT_DOUBLE_EQ(p.points[1].values[1].get<double>(), 0.2);
  ASSERT_EQ(p.fixed.size(), 1u);
  EXPECT_EQ(p.fixed[0], "run.t_end_s=0.5");
}

TEST(Sweep, ErrorsNameTheirPath) {
  EXPECT_EQ(error_path(R"({"parameters": []})"), "base_case");
  EXPECT_EQ(error_path(R"({"base_case": "missing.json", "parameters": []})"), "base_case");
  EXPECT_EQ(error_path(R"({"base_case": "base.json", "parameters": []})"), "parameters");
  EXPECT_EQ(error_path(R"({"base_case": "base.json", "parameters": [{"path": "structure.mass", "values": [1]}]})"),
            "parameters.0.path");  // not in the base case
  EXPECT_EQ(error_path(R"({"base_case": "base.json", "parameters": [{"path": "run.t_end_s", "values": []}]})"),
            "parameters.0.values");
  EXPECT_EQ(error_path(R"({"base_case": "base.json",
                           "parameters": [{"path": "run.t_end_s", "from": 1, "to": 2, "count": 1}]})"),
            "parameters.0.count");
  EXPECT_EQ(error_path(R"({"base_case": "base.json", "parameters": [{"path": "run.t_end_s", "value": [1]}]})"),
            "parameters.0.value");
  EXPECT_EQ(error_path(R"({"base_case": "base.json", "combine": "zip", "parameters": [
                           {"path": "run.t_end_s", "values": [1, 2]},
                           {"path": "structure.payload_mass_kg", "values": [1]}]})"),
            "parameters.1.values");
  EXPECT_EQ(error_path(R"({"base_case": "base.json", "combine": "all", "parameters": [
                           {"path": "run.t_end_s", "values": [1]}]})"),
            "combine");
  EXPECT_EQ(error_path(R"({"base_case": "base.json", "paramters": [], "parameters": [
                           {"path": "run.t_end_s", "values": [1]}]})"),
            "paramters");
  EXPECT_EQ(error_path(R"({"base_case": "base.json", "parameters": [{"path": "run.t_end_s", "values": [1]},
                           {"path": "run.t_end_s", "values": [2]}]})"),
            "parameters.1.path");
}

// The points of a local sweep share the cores: OMP_NUM_THREADS = cores / jobs
// caps each run's compute threads, unless the user gave their own.
TEST(Sweep, PointsShareTheCoresThroughOmpNumThreads) {
  const char* had = std::getenv("OMP_NUM_THREADS");
  const std::string saved = had ? had : "";
  ::unsetenv("OMP_NUM_THREADS");
  const int cores = cosim::available_cores();
  EXPECT_EQ(cosim::launcher::sweep_point_environment(1).at("OMP_NUM_THREADS"), std::to_string(cores));
  EXPECT_EQ(cosim::launcher::sweep_point_environment(cores + 1).at("OMP_NUM_THREADS"), "1");
  for (int jobs = 1; jobs <= 4; ++jobs)
    EXPECT_LE(jobs * std::stoi(cosim::launcher::sweep_point_environment(jobs).at("OMP_NUM_THREADS")),
              std::max(cores, jobs));
  ::setenv("OMP_NUM_THREADS", "3", 1);
  EXPECT_TRUE(cosim::launcher::sweep_point_environment(2).empty());
  if (had) ::setenv("OMP_NUM_THREADS", saved.c_str(), 1);
  else
    ::unsetenv("OMP_NUM_THREADS");
}
