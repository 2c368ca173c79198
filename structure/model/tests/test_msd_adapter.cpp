// The MSD structure as the coupling engine drives it (MsdAdapter): a step
// repeated after restore_checkpoint() gives the same state bit for bit, also
// after another trial load between the repeats (a coupling iterate): the CVODE
// history and the bulge angles' Newton warm start are part of the checkpoint;
// the fixed-step methods restart every step anyway. A state archived and
// loaded into a new adapter goes on as the uninterrupted one, bit for bit: the
// resume point (y and the two warm starts) is the whole state between windows.
#include "cosim/common/recorder.hpp"
#include "cosim/common/state_archive.hpp"
#include "cosim/common/state_fields.hpp"
#include "cosim/structure/msd_adapter.hpp"
#include "cosim/structure/msd_adapter_state.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace cosim;

namespace {
Config c9_case(const std::string& method) {
  auto j = nlohmann::json::parse(R"({
    "run": {"t_end_s": 0.02, "dt_max_s": 1e-3},
    "structure": {
      "gores": 28, "constructed_diameter_m": 4.2672, "canopy_nodes": 25, "line_nodes": 15,
      "line_length_m": 3.6576, "payload_mass_kg": 19.2777,
      "fabric_areal_density_kg_per_m2": 0.0373, "radial_linear_density_kg_per_m": 0.0016,
      "line_linear_density_kg_per_m": 0.0016, "fabric_stiffness_n_per_m": 3.0e4,
      "radial_stiffness_n": 1400, "line_stiffness_n": 1400,
      "meridional_damping_time_s": 2e-4, "line_damping_time_s": 2e-4,
      "line_diameter_m": 0.0016, "line_drag_coefficient": 1.2,
      "initial_shape": {"kind": "cone_cap", "line_angle_deg": 15},
      "integrator": {"relative_tolerance": 1e-8, "position_tolerance_m": 1e-10, "velocity_tolerance_m_per_s": 1e-8}
    }})");
  j["structure"]["integrator"]["method"] = method;
  return Config::from_json(j);
}

InterfaceLoads pressure(double scale, std::size_t n) {
  InterfaceLoads l;
  for (std::size_t k = 0; k < n; ++k) l.dp.push_back(scale * (40.0 + 10.0 * std::cos(0.3 * k)));
  return l;
}
}  // namespace

class MsdAdapterRepeat : public ::testing::TestWithParam<std::string> {};

TEST_P(MsdAdapterRepeat, RepeatedStepIsBitIdenticalToTheFirstAttempt) {
  const Config config = c9_case(GetParam());
  ParticipantAir air(CaseAir::parse(config));
  auto structure =
      structure::make_msd_adapter(config.section("structure"), RunSettings::parse(config.section("run")), air);
  Recorder recorder(::testing::TempDir() + "msd_adapter_checkpoint_" + GetParam() + ".h5", 10);
  structure->start(recorder);
  const std::size_t n = structure->initial_state().size();
  const double dt = 1e-3;
  double t = 0.0;
  for (int step = 1; step <= 5; ++step) {
    ASSERT_TRUE(structure->can_checkpoint());
    structure->save_checkpoint();
    const InterfaceState first = structure->advance(pressure(1.0, n), t, dt);
    for (double scale : {1.0, 1.7, 1.0}) {
      structure->restore_checkpoint();
      const InterfaceState again = structure->advance(pressure(scale, n), t, dt);
      if (scale == 1.0) {
        EXPECT_EQ(again.x, first.x) << "step " << step;
        EXPECT_EQ(again.v, first.v) << "step " << step;
        EXPECT_EQ(again.payload_force, first.payload_force) << "step " << step;
      } else {
        EXPECT_NE(again.x, first.x);  // the trial load moved the canopy differently
      }
    }
    structure->record(step, t + dt);
    t += dt;
  }
}

// With checkpoints (implicit coupling: every window restarts the integrator)
// and without (explicit coupling: archiving restarts CVODE at that window).
TEST_P(MsdAdapterRepeat, ArchivedStateGoesOnAsTheUninterruptedRun) {
  const Config config = c9_case(GetParam());
  for (bool checkpoints : {true, false}) {
    auto make = [&](const std::string& name, std::unique_ptr<Recorder>& recorder) {
      ParticipantAir air(CaseAir::parse(config));
      auto s = structure::make_msd_adapter(config.section("structure"), RunSettings::parse(config.section("run")), air);
      recorder = std::make_unique<Recorder>(::testing::TempDir() + "msd_adapter_archive_" + GetParam() + name + ".h5", 10);
      s->start(*recorder);
      return s;
    };
    std::unique_ptr<Recorder> whole_file, resumed_file;
    auto whole = make(checkpoints ? "_whole_cp" : "_whole", whole_file);
    const std::size_t n = whole->initial_state().size();
    const std::vector<double> start = whole->initial_state().x;
    const double dt = 1e-3;
    auto step = [&](StructureAdapter& s, int k) {
      if (checkpoints) s.save_checkpoint();
      return s.advance(pressure(1.0 + 0.1 * k, n), k * dt, dt);
    };
    for (int k = 0; k < 4; ++k) step(*whole, k);
    StateArchive saved = StateArchive::for_saving();
    whole->archive_state(saved);
    const std::string file = ::testing::TempDir() + "msd_adapter_" + GetParam() + ".state";
    saved.write(file);
    StateArchive loaded = StateArchive::load(file);
    auto resumed = make(checkpoints ? "_resumed_cp" : "_resumed", resumed_file);
    resumed->archive_state(loaded);
    for (int k = 4; k < 10; ++k) {
      const InterfaceState a = step(*whole, k), b = step(*resumed, k);
      EXPECT_EQ(b.x, a.x) << "step " << k << (checkpoints ? " (checkpoints)" : "");
      EXPECT_EQ(b.v, a.v) << "step " << k;
      EXPECT_EQ(b.payload_force, a.payload_force) << "step " << k;
    }
    EXPECT_NE(whole->initial_state().x, start);  // it moved: not a comparison of two resting states
  }
}

INSTANTIATE_TEST_SUITE_P(Integrators, MsdAdapterRepeat, ::testing::Values("cvode", "rk2", "rk3"));

// The structure's state list (msd_adapter_state.hpp): its visits name every
// member, so the checkpoint (a copy) and the restart archive (the visit) agree.
TEST(MsdStateList, EveryMemberIsVisited) {
  cosim::structure::MsdResumePoint resume;
  EXPECT_EQ(cosim::visited_field_count(resume), cosim::aggregate_field_count<cosim::structure::MsdResumePoint>());
  cosim::structure::BulgeAngleWarmStart warm;
  EXPECT_EQ(cosim::visited_field_count(warm), cosim::aggregate_field_count<cosim::structure::BulgeAngleWarmStart>());
  cosim::structure::IntegratorStats counts;
  EXPECT_EQ(cosim::visited_field_count(counts), cosim::aggregate_field_count<cosim::structure::IntegratorStats>());
}
