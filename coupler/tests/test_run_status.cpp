// The final status message: what a participant sends is what the launcher
// reads, and a progress report is not taken for a status.
#include "cosim/coupler/run_status.hpp"

#include <gtest/gtest.h>

using namespace cosim;

TEST(RunStatus, CleanEndRoundTrip) {
  RunStatus s;
  s.role = "structure";
  s.program = "structure";
  s.scheme = cosim::SchemeKind::Implicit;
  s.summary.steps = 75;
  s.summary.t_end = 0.15;
  s.summary.iterations = 244;
  s.summary.wall_solver = 1.5;
  s.summary.wall_coupling = 3.25;
  s.wall_total = 5.0;
  s.values = {{"peak_payload_force_n", 81.3718}};
  std::optional<RunStatus> back = RunStatus::from_json(nlohmann::json::parse(s.to_json().dump()));
  ASSERT_TRUE(back);
  EXPECT_EQ(back->role, "structure");
  EXPECT_EQ(back->outcome, Outcome::Done);
  EXPECT_EQ(back->summary.steps, 75);
  EXPECT_EQ(back->summary.iterations, 244);
  EXPECT_DOUBLE_EQ(back->wall_other(), 0.25);  // 5 - 1.5 - 3.25
  EXPECT_DOUBLE_EQ(back->values.at("peak_payload_force_n"), 81.3718);
  EXPECT_EQ(back->summary_line(),
            "75 steps to t = 0.15 s; wall time in solver 1.5 s, in coupling 3.25 s; "
            "244 coupling iterations (3.25333 per step); other 0.25 s of 5 s");
}

TEST(RunStatus, FailureCarriesTheCodeAndWhetherThePeerCausedIt) {
  RunStatus s;
  s.role = "fluid";
  s.outcome = Outcome::Failed;
  s.exit_status = 1;
  s.error_code = proto::ErrorCode::PeerLost;
  s.error_text = "structure closed the connection";
  s.caused_by_peer = true;
  std::optional<RunStatus> back = RunStatus::from_json(s.to_json());
  ASSERT_TRUE(back);
  EXPECT_EQ(back->outcome, Outcome::Failed);
  EXPECT_EQ(back->exit_status, 1);
  EXPECT_EQ(back->error_code, proto::ErrorCode::PeerLost);
  EXPECT_EQ(s.to_json()["status"]["error"]["code"], "PEER_LOST");
  EXPECT_TRUE(back->caused_by_peer);
}

TEST(RunStatus, ProgressReportIsNotAStatus) {
  nlohmann::json report = {{"role", "fluid"}, {"step", 3}, {"t", 0.003}, {"values", {{"force", 1.0}}}};
  EXPECT_FALSE(RunStatus::from_json(report));
  EXPECT_FALSE(RunStatus::from_json(nlohmann::json::array()));
}

TEST(RunStatus, OutcomeTravelsAsItsSpelling) {
  RunStatus s;
  s.outcome = Outcome::Interrupted;
  EXPECT_EQ(s.to_json()["status"]["outcome"], "interrupted");
  EXPECT_EQ(RunStatus::from_json(s.to_json())->outcome, Outcome::Interrupted);
  EXPECT_EQ(outcome_of("done"), Outcome::Done);
  EXPECT_EQ(outcome_of("crashed"), Outcome::Failed);
  nlohmann::json no_outcome = s.to_json();
  no_outcome["status"].erase("outcome");
  EXPECT_EQ(RunStatus::from_json(no_outcome)->outcome, Outcome::Failed);
}
