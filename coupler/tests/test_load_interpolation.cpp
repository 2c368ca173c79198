// The loads the structure is given within a window (load_interpolation.hpp):
// "constant" is no load part, and the implicit scheme hands on the iterate's loads; "linear" adds the window's start
// loads as the ramp's start; "blend" holds w dp_n+1 + (1 - w) dp_n, the first
// window its own loads; the start loads belong to the window (the same for
// every iterate and repeat), are the last iterate's own loads, not the
// blended ones, and survive a restart archive.
#include "cosim/coupler/coupling_scheme.hpp"
#include "cosim/coupler/load_interpolation.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace cosim;

namespace {

ImplicitSettings settings(const std::string& profile, double weight = 1.0) {
  ImplicitSettings s;
  s.linear_loads = profile == "linear";
  s.end_load_weight = profile == "blend" ? weight : 1.0;
  return s;
}

// The window from one state to the next, which the interpolation does not look at.
void close_window(LoadPart& part) { part.window_closed(InterfaceState{}, InterfaceState{}, 0.1); }

InterfaceLoads loads(double a, double b) { return InterfaceLoads{{a, b}}; }

}  // namespace

TEST(LoadInterpolation, ConstantHandsOnTheIteratesLoads) {
  EXPECT_EQ(make_load_interpolation(settings("constant")), nullptr);
  std::unique_ptr<StructureScheme> held = make_implicit_structure_scheme(settings("constant"));
  held->window_loads(loads(1.0, 2.0));
  held->window_closed(InterfaceState{}, InterfaceState{}, 0.1);
  const InterfaceLoads given = held->window_loads(loads(3.0, -1.0));
  EXPECT_EQ(given.dp, (std::vector<double>{3.0, -1.0}));
  EXPECT_TRUE(given.dp_start.empty());
}

TEST(LoadInterpolation, LinearGivesTheWindowsStartLoads) {
  LoadInterpolation ramp(settings("linear"));
  EXPECT_TRUE(ramp.window_loads(loads(1.0, 2.0)).dp_start.empty());  // the first window holds
  close_window(ramp);
  const InterfaceLoads given = ramp.window_loads(loads(5.0, 6.0));
  EXPECT_EQ(given.dp, (std::vector<double>{5.0, 6.0}));
  EXPECT_EQ(given.dp_start, (std::vector<double>{1.0, 2.0}));
}

TEST(LoadInterpolation, BlendHoldsTheWeightedMeanOfTheWindowsEndLoads) {
  LoadInterpolation blend(settings("blend", 0.75));
  EXPECT_EQ(blend.window_loads(loads(4.0, 8.0)).dp, (std::vector<double>{4.0, 8.0}));  // the first window holds
  blend.window_loads(loads(2.0, 4.0));  // its last iterate: the next window starts from these
  close_window(blend);
  // Every iterate of the next window blends with the same start loads.
  for (int iterate = 0; iterate < 2; ++iterate) {
    const InterfaceLoads given = blend.window_loads(loads(6.0, -4.0));
    EXPECT_TRUE(given.dp_start.empty());
    EXPECT_DOUBLE_EQ(given.dp[0], 0.75 * 6.0 + 0.25 * 2.0);
    EXPECT_DOUBLE_EQ(given.dp[1], 0.75 * -4.0 + 0.25 * 4.0);
  }
  // The window after starts from that window's own loads, not from its blend.
  close_window(blend);
  EXPECT_DOUBLE_EQ(blend.window_loads(loads(6.0, -4.0)).dp[0], 6.0);

  // A restart archive carries the start loads.
  StateArchive saved = StateArchive::for_saving();
  blend.archive(saved);
  const std::string file = testing::TempDir() + "load_interpolation_state.bin";
  saved.write(file);
  LoadInterpolation resumed(settings("blend", 0.75));
  StateArchive loaded = StateArchive::load(file);
  resumed.archive(loaded);
  EXPECT_DOUBLE_EQ(resumed.window_loads(loads(10.0, 0.0)).dp[0], 0.75 * 10.0 + 0.25 * 6.0);
}
