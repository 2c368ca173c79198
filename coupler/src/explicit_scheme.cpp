// The explicit (serial staggered) scheme as a strategy of the window engine:
// one exchange a window, nothing to repeat, no fields beyond version 1's
// (PROTOCOL.md §5). Its added-mass stabilisation is the engine's load
// correction (added_mass_correction.cpp), not part of the strategy.
#include "coupling_strategy.hpp"

namespace cosim {
namespace {

class ExplicitFluid : public FluidStrategy {
 public:
  const char* scheme() const override { return "explicit"; }
  void require(const FluidAdapter&) const override {}
  void create_records(Recorder&) override {}
  void record() override {}
  std::vector<double> open(const TimeWindow&, const std::vector<double>& dp) override { return dp; }
  void opened(FluidAdapter&) override {}
  void stamp_loads(proto::Message&, const TimeWindow&) const override {}
  void stamp_bye(proto::Message&) const override {}
  void check_reply(Participant&, const proto::Message&, const TimeWindow&) const override {}
  void before_repeat(FluidAdapter&) override {}
  bool iterate_again(std::vector<double>&, const std::vector<double>&, const TimeWindow&) override { return false; }
  void close(const TimeWindow&, const std::vector<double>&) override {}
  void add_progress(ProgressValues&, const TimeWindow&) const override {}
  void finish() const override {}
};

class ExplicitStructure : public StructureStrategy {
 public:
  const char* scheme() const override { return "explicit"; }
  void require(const StructureAdapter&) const override {}
  void create_records(Recorder&) override {}
  // The fluid never repeats a window: its next message always follows on.
  bool closes_window(const proto::Message&) const override { return true; }
  long iteration_of(const proto::Message&) const override { return 0; }
  void check_open(Participant&, const proto::Message&) const override {}
  void record_open(const TimeWindow&) override {}
  void opened(StructureAdapter&) override {}
  void repeat(Participant& link, StructureAdapter&, const proto::Message& loads, const TimeWindow& w) override {
    link.fail(proto::ErrorCode::UnexpectedType,
              describe(loads) + " repeats step " + std::to_string(w.step) + " of the explicit scheme");
  }
  void stamp_state(proto::Message&, const TimeWindow&) const override {}
  void closed(const TimeWindow&, long, const proto::Message&, const RunSettings&) override {}
  void add_progress(ProgressValues&, const TimeWindow&) const override {}
};

}  // namespace

std::unique_ptr<FluidStrategy> make_explicit_fluid_strategy() { return std::make_unique<ExplicitFluid>(); }
std::unique_ptr<StructureStrategy> make_explicit_structure_strategy() { return std::make_unique<ExplicitStructure>(); }

}  // namespace cosim
