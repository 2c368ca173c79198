// The fluid's choice of the window length (PROTOCOL.md §6) and the end test.
#include "cosim/coupler/time_window.hpp"

#include "cosim/coupler/participant.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

using namespace cosim;

using test_support::run_settings;

TEST(TimeWindow, StepIsTheSmallerOfStableAndDtMax) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(next_time_step(inf, run_settings(1.0, 1e-3), 0.0, 0), 1e-3);
  EXPECT_EQ(next_time_step(4e-4, run_settings(1.0, 1e-3), 0.0, 0), 4e-4);
}

TEST(TimeWindow, LastTwoStepsAreSplitEvenly) {
  // R = 1.5e-3 left, h = 1e-3: R/2 < h < R, so two halves of 0.75e-3.
  EXPECT_NEAR(next_time_step(1.0, run_settings(1.0, 1e-3), 1.0 - 1.5e-3, 5), 0.75e-3, 1e-15);
  // R = 2.5e-3: h < R/2, the full step.
  EXPECT_EQ(next_time_step(1.0, run_settings(1.0, 1e-3), 1.0 - 2.5e-3, 5), 1e-3);
  // h within the rounding of R: exactly the rest, which ends on t_end.
  const double t = 1.0 - 1e-3 * (1 + 1e-12), dt = next_time_step(1.0, run_settings(1.0, 1e-3), t, 5);
  EXPECT_EQ(dt, 1.0 - t);
  EXPECT_TRUE(reached_end(t + dt, 1.0));
}

TEST(TimeWindow, NonPositiveStableStepIsASolverFailure) {
  for (double stable : {0.0, -1.0, std::nan("")}) {
    try {
      next_time_step(stable, run_settings(1.0, 1e-3), 0.0, 3);
      FAIL() << stable;
    } catch (const CouplingError& e) {
      EXPECT_EQ(e.code(), proto::ErrorCode::SolverFailure);
    }
  }
}

TEST(TimeWindow, EndIsReachedWithinRounding) {
  EXPECT_TRUE(reached_end(3.0 - 1e-13, 3.0));
  EXPECT_FALSE(reached_end(3.0 - 1e-10, 3.0));
  EXPECT_TRUE(reached_end(1e-13, 0.0));
}

TEST(TimeWindow, CloseStartsTheNextAtTheEnd) {
  TimeWindow w;
  w.t = 0.1;
  w.dt = 0.2;
  w.open = true;
  w.close();
  EXPECT_EQ(w.step, 1);
  EXPECT_EQ(w.t, 0.1 + 0.2);
  EXPECT_FALSE(w.open);
}

TEST(TimeWindow, StepThatDoesNotAdvanceTimeStopsTheRun) {
  // At t = 1e9 s a step of 1e-8 s is below the rounding of t (ulp 1.2e-7 s):
  // t + dt == t would repeat the same time for ever.
  const double t = 1e9;
  ASSERT_EQ(t + 1e-8, t);
  EXPECT_THROW(next_time_step(1e-8, run_settings(t + 1.0, 1.0), t, 7), CouplingError);
  EXPECT_GT(t + next_time_step(1e-6, run_settings(t + 1.0, 1.0), t, 7), t);
}
