// The codec: round trips, and every malformed input is a typed error.
#include "cosim/proto/codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

using namespace cosim::proto;

namespace {

Message loads(long count) {
  Message m;
  m.type = MessageType::Loads;
  m.step = 7;
  m.t = 0.0123456789012345;
  m.dt = 1e-4;
  m.count = count;
  std::vector<double> dp(count);
  for (long i = 0; i < count; ++i) dp[i] = 0.1 * i - 3.0;
  m.add_array("dp", dp);
  return m;
}

std::vector<zmq::message_t> frames_with_header(const std::string& header, std::vector<std::vector<double>> arrays) {
  std::vector<zmq::message_t> f;
  f.emplace_back(header.data(), header.size());
  for (auto& a : arrays) f.emplace_back(a.data(), a.size() * sizeof(double));
  return f;
}

ErrorCode code_of(const std::vector<zmq::message_t>& frames) {
  Decoded d = decode(frames);
  EXPECT_FALSE(d.ok());
  return d.error.code;
}

}  // namespace

TEST(Codec, LoadsRoundTripBitExact) {
  Message m = loads(25);
  Decoded d = decode(encode(m));
  ASSERT_TRUE(d.ok()) << d.error.text;
  EXPECT_EQ(d.message->type, MessageType::Loads);
  EXPECT_EQ(d.message->step, 7);
  EXPECT_EQ(d.message->t, m.t);
  EXPECT_EQ(d.message->dt, m.dt);
  EXPECT_EQ(d.message->array("dp"), m.array("dp"));
}

TEST(Codec, StateRoundTripWithScalarsAndExtraArrays) {
  Message m;
  m.type = MessageType::State;
  m.step = 3;
  m.count = 2;
  for (const char* n : {"x", "y", "u", "v", "extra"}) m.add_array(n, {1.5, -2.25});
  m.scalars = {{"payload_position", -1.0 / 3.0}, {"payload_velocity", 2.0}, {"payload_force", 1e-300}};
  Decoded d = decode(encode(m));
  ASSERT_TRUE(d.ok()) << d.error.text;
  EXPECT_EQ(d.message->scalars.at("payload_position"), -1.0 / 3.0);
  EXPECT_EQ(d.message->scalars.at("payload_force"), 1e-300);
  EXPECT_EQ(d.message->array("extra")[1], -2.25);
}

TEST(Codec, HandshakeAndErrorRoundTrip) {
  Message h;
  h.type = MessageType::Hello;
  h.role = "structure";
  h.token = "abc";
  h.name = "rigid-canopy";
  h.count = 25;
  Decoded d = decode(encode(h));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.message->token, "abc");
  EXPECT_EQ(d.message->count, 25);
  Message e;
  e.type = MessageType::Error;
  e.code = ErrorCode::StepMismatch;
  e.text = "step 4, expected 5";
  d = decode(encode(e));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.message->code, ErrorCode::StepMismatch);
  EXPECT_EQ(d.message->text, "step 4, expected 5");
}

TEST(Codec, RejectsTruncatedArrayFrame) {
  auto f = encode(loads(25));
  zmq::message_t short_frame(f[1].data(), f[1].size() - 3);
  f[1] = std::move(short_frame);
  EXPECT_EQ(code_of(f), ErrorCode::BadMessage);
}

TEST(Codec, RejectsMissingAndExtraFrames) {
  auto f = encode(loads(4));
  f.pop_back();
  EXPECT_EQ(code_of(f), ErrorCode::BadMessage);
  f = encode(loads(4));
  f.emplace_back(8);
  EXPECT_EQ(code_of(f), ErrorCode::BadMessage);
  EXPECT_EQ(code_of({}), ErrorCode::BadMessage);
}

TEST(Codec, RejectsNonFiniteValues) {
  Message m = loads(5);
  m.arrays[0].second[3] = std::nan("");
  EXPECT_EQ(code_of(encode(m)), ErrorCode::NonFinite);
  m = loads(5);
  m.arrays[0].second[0] = INFINITY;
  EXPECT_EQ(code_of(encode(m)), ErrorCode::NonFinite);
  m = loads(5);
  m.t = NAN;  // JSON has no NaN: it is written as null
  EXPECT_EQ(code_of(encode(m)), ErrorCode::NonFinite);
}

TEST(Codec, RejectsWrongVersionUnknownTypeAndBadJson) {
  std::vector<double> dp{1.0};
  EXPECT_EQ(code_of(frames_with_header(
                R"({"type":"LOADS","version":3,"step":0,"t":0,"dt":1,"count":1,"arrays":["dp"]})", {dp})),
            ErrorCode::VersionMismatch);
  EXPECT_EQ(code_of(frames_with_header(R"({"type":"FORCES","version":1})", {})), ErrorCode::BadMessage);
  EXPECT_EQ(code_of(frames_with_header(R"({"type":"LOADS", version})", {})), ErrorCode::BadMessage);
  EXPECT_EQ(code_of(frames_with_header(R"([1,2])", {})), ErrorCode::BadMessage);
  EXPECT_EQ(code_of(frames_with_header(
                R"({"type":"LOADS","version":1,"step":-1,"t":0,"dt":1,"count":1,"arrays":["dp"]})", {dp})),
            ErrorCode::BadMessage);
}

TEST(Codec, Version2CarriesIterationDecisionAndScheme) {
  Message m = loads(3);
  m.version = 2;
  m.iteration = 4;
  m.decision = "CONTINUE";
  Decoded d = decode(encode(m));
  ASSERT_TRUE(d.ok()) << d.error.text;
  EXPECT_EQ(*d.message->iteration, 4);
  EXPECT_EQ(d.message->decision, "CONTINUE");
  m.version = 1;  // version 1 knows neither: they are not written
  d = decode(encode(m));
  ASSERT_TRUE(d.ok());
  EXPECT_FALSE(d.message->iteration.has_value());
  std::vector<double> a{1.0};
  EXPECT_EQ(
      code_of(frames_with_header(
          R"({"type":"LOADS","version":2,"step":0,"t":0,"dt":1,"count":1,"arrays":["dp"],"decision":"MAYBE"})", {a})),
      ErrorCode::BadMessage);
  Message h;
  h.type = MessageType::Hello;
  h.version = 2;
  h.role = "structure";
  h.scheme = "implicit";
  d = decode(encode(h));
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d.message->scheme, "implicit");
}

TEST(Codec, RejectsMissingRequiredArraysAndScalars) {
  std::vector<double> a{1.0};
  EXPECT_EQ(code_of(frames_with_header(R"({"type":"LOADS","version":1,"step":0,"t":0,"dt":1,"count":1,"arrays":["p"]})",
                                       {a})),
            ErrorCode::BadMessage);
  EXPECT_EQ(
      code_of(frames_with_header(
          R"({"type":"STATE","version":1,"step":0,"t":0,"dt":1,"count":1,"arrays":["x","y","u","v"],"scalars":{"payload_position":0}})",
          {a, a, a, a})),
      ErrorCode::BadMessage);
  EXPECT_EQ(code_of(frames_with_header(
                R"({"type":"LOADS","version":1,"step":0,"t":0,"dt":1,"count":1,"arrays":["dp","dp"]})", {a, a})),
            ErrorCode::BadMessage);
}
