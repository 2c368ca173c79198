// The state list (state_fields.hpp): the member count of an aggregate, a
// visit that misses a member is seen, and the archive of nested structs,
// enums and arrays round-trips every value under its name.
#include "cosim/common/state_fields.hpp"

#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

namespace cosim {
namespace {

enum class Phase { Filling, Breathing };

struct Inner {
  std::vector<double> values;
  long count = 0;
};
template <class F>
void visit_state(Inner& s, F&& field) {
  field("values", s.values), field("count", s.count);
}

struct Outer {
  double t = 0.0;
  Inner inner;
  Phase phase = Phase::Filling;
  std::array<double, 2> pair{};
  std::array<Inner, 2> inners;
  bool flag = false;
  std::string name;
};
template <class F>
void visit_state(Outer& s, F&& field) {
  field("t_s", s.t), field("inner", s.inner), field("phase", s.phase), field("pair", s.pair);
  field("inners", s.inners), field("flag", s.flag), field("name", s.name);
}

// A struct whose visit forgets its last member.
struct Forgetful {
  double kept = 0.0, forgotten = 0.0;
};
template <class F>
void visit_state(Forgetful& s, F&& field) {
  field("kept", s.kept);
}

TEST(StateFields, CountsTheMembersOfAnAggregate) {
  static_assert(aggregate_field_count<Inner>() == 2);
  static_assert(aggregate_field_count<Outer>() == 7);
  static_assert(aggregate_field_count<Forgetful>() == 2);
  Outer o;
  EXPECT_EQ(visited_field_count(o), aggregate_field_count<Outer>());
}

TEST(StateFields, AVisitThatMissesAMemberIsCounted) {
  Forgetful f;
  EXPECT_EQ(visited_field_count(f), 1u);
  EXPECT_NE(visited_field_count(f), aggregate_field_count<Forgetful>());
}

TEST(StateFields, ArchiveRoundTripsNestedEnumsAndArrays) {
  Outer saved;
  saved.t = 1.25, saved.inner = {{1.0, 2.0, 3.0}, 7}, saved.phase = Phase::Breathing, saved.pair = {0.5, -0.5};
  saved.inners = {Inner{{4.0}, 1}, Inner{{}, 2}}, saved.flag = true, saved.name = "c9";
  StateArchive a = StateArchive::for_saving();
  archive_fields(a, saved);
  EXPECT_TRUE(a.has("inner/values"));
  EXPECT_TRUE(a.has("inners/1/count"));
  EXPECT_TRUE(a.has("pair/0"));
  const std::string file = ::testing::TempDir() + "state_fields_test.state";
  a.write(file);

  StateArchive b = StateArchive::load(file);
  Outer loaded;
  archive_fields(b, loaded);
  EXPECT_EQ(loaded.t, saved.t);
  EXPECT_EQ(loaded.inner.values, saved.inner.values);
  EXPECT_EQ(loaded.inner.count, 7);
  EXPECT_EQ(loaded.phase, Phase::Breathing);
  EXPECT_EQ(loaded.pair, saved.pair);
  EXPECT_EQ(loaded.inners[0].values, saved.inners[0].values);
  EXPECT_EQ(loaded.inners[1].count, 2);
  EXPECT_TRUE(loaded.flag);
  EXPECT_EQ(loaded.name, "c9");
}

}  // namespace
}  // namespace cosim
