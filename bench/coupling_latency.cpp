// coupling_latency: the cost of one coupling step on the wire.
//
// Measures the median round trip of one explicit coupling step (LOADS with a
// 25-node dp out, STATE with x, y, u, v and the payload scalars back), sent
// and validated through coupler/Participant, over ipc and tcp on loopback,
// beside the raw libzmq round trip of multipart messages of the same frame
// sizes, and prints their ratio (target <= 1.5). The two sides are two
// processes (fork), as in a real run. Raw and coupled round trips alternate in
// blocks, so that both see the same load on a shared machine.
//
//   build/bin/bench/coupling_latency [round_trips=20000]
//
// BENCH_WORK_S=F,S makes each side compute (busy) for F (fluid) and S
// (structure) seconds before each of its sends, as the solvers do in a run
// (the C-9: 3e-3,1.3e-3); the structure's part is subtracted from the round
// trip, so what is printed is still the cost of the two messages.
#include "cosim/common/command_line.hpp"
#include "cosim/coupler/coupling_engine.hpp"
#include "cosim/coupler/participant.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <zmq_addon.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace cosim;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kNodes = 25;
constexpr int kBlock = 250;  // round trips per block; raw and coupled blocks alternate

double work_fluid = 0.0, work_structure = 0.0;  // BENCH_WORK_S [s]
volatile double work_sink = 0.0;

// Computes for `seconds` (a stand-in for a solver step between two messages).
void busy(double seconds) {
  if (seconds <= 0) return;
  const auto until = Clock::now() + std::chrono::duration<double>(seconds);
  double x = 1.0;
  while (Clock::now() < until)
    for (int i = 0; i < 64; ++i) x = std::sqrt(x + 1.0);
  work_sink = x;
}

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

InterfaceState sample_state() {
  InterfaceState s;
  for (int i = 0; i < kNodes; ++i) {
    s.x.push_back(0.1 * i), s.y.push_back(-0.01 * i), s.u.push_back(0.5), s.v.push_back(-3.0);
  }
  return s;
}

std::vector<zmq::message_t> copy(const std::vector<zmq::message_t>& frames) {
  std::vector<zmq::message_t> out;
  out.reserve(frames.size());
  for (const auto& f : frames) out.emplace_back(f.data(), f.size());
  return out;
}

proto::Message loads_message(long step, double t, double dt) {
  proto::Message m;
  m.type = proto::MessageType::Loads;
  m.step = step;
  m.t = t;
  m.dt = dt;
  m.count = kNodes;
  m.add_array("dp", std::vector<double>(kNodes, 1.0));
  return m;
}

ParticipantOptions options(Role role, const std::string& endpoint) {
  ParticipantOptions o;
  o.role = role;
  o.endpoint = endpoint;
  o.token = "bench";
  o.name = role == Role::Fluid ? "bench-fluid" : "bench-structure";
  o.timeout = 10;
  return o;
}

// The structure side: echoes raw frames on one socket and answers LOADS with
// STATE through a Participant on the other, block by block.
void echo_side(const std::string& raw_endpoint, const std::string& coupled_endpoint, int blocks) {
  zmq::context_t ctx(1);
  zmq::socket_t raw(ctx, zmq::socket_type::pair);
  raw.connect(raw_endpoint);
  Participant link(options(Role::Structure, coupled_endpoint));
  link.handshake(kNodes);
  InterfaceState s = sample_state();
  std::vector<zmq::message_t> state_frames = proto::encode(state_message(1, 1e-4, 1e-4, s));
  long step = 0;
  double t = 0;
  for (int b = 0; b < blocks; ++b)
    for (int k = 0; k < kBlock; ++k) {
      if (b % 2 == 0) {
        std::vector<zmq::message_t> in;
        (void)zmq::recv_multipart(raw, std::back_inserter(in));
        busy(work_structure);
        zmq::send_multipart(raw, copy(state_frames));
      } else {
        proto::Message loads = link.receive_step({proto::MessageType::Loads}, step, t, -1.0);
        t += loads.dt;
        busy(work_structure);
        link.send(state_message(++step, t, loads.dt, s));
      }
    }
}

void measure(const std::string& name, const std::string& raw_endpoint, const std::string& coupled_endpoint,
             int round_trips) {
  const int blocks = 2 * std::max(1, round_trips / kBlock);
  pid_t child = fork();
  if (child == 0) {
    echo_side(raw_endpoint, coupled_endpoint, blocks);  // sockets close here, so the last reply goes out
    _exit(0);
  }
  zmq::context_t ctx(1);
  zmq::socket_t raw(ctx, zmq::socket_type::pair);
  raw.bind(raw_endpoint);
  Participant link(options(Role::Fluid, coupled_endpoint));
  link.handshake(0);
  std::vector<zmq::message_t> loads_frames = proto::encode(loads_message(0, 0.0, 1e-4));
  std::vector<double> raw_times, coupled_times;
  long step = 0;
  double t = 0, dt = 1e-4;
  for (int b = 0; b < blocks; ++b)
    for (int k = 0; k < kBlock; ++k) {
      busy(work_fluid);
      auto t0 = Clock::now();
      if (b % 2 == 0) {
        zmq::send_multipart(raw, copy(loads_frames));
        std::vector<zmq::message_t> in;
        (void)zmq::recv_multipart(raw, std::back_inserter(in));
      } else {
        link.send(loads_message(step, t, dt));
        InterfaceState next = state_from_message(link.receive_step({proto::MessageType::State}, step + 1, t + dt, dt));
        ++step;
        t += dt;
      }
      double elapsed = std::chrono::duration<double>(Clock::now() - t0).count() - work_structure;
      if (b >= 2) (b % 2 == 0 ? raw_times : coupled_times).push_back(elapsed);  // first pair: warm-up
    }
  waitpid(child, nullptr, 0);
  double r = median(raw_times), c = median(coupled_times);
  std::printf("%-6s %14.1f %14.1f %8.2f\n", name.c_str(), r * 1e6, c * 1e6, c / r);
}

}  // namespace

int main(int argc, char** argv) {
  int round_trips = 20000;
  CLI::App app{"Median round trip of one 25-node coupling step through Participant beside raw libzmq, ipc and tcp",
               "coupling_latency"};
  app.add_option("ROUND_TRIPS", round_trips, "round trips per transport (at least " + std::to_string(2 * kBlock) + ")")
      ->check(CLI::Range(2 * kBlock, 100000000))
      ->capture_default_str();
  app.footer("Environment: BENCH_WORK_S=F,S, each side's compute [s] before each send (fluid, structure).");
  if (const int status = cosim::parse_command_line(app, argc, argv); status >= 0) return status;
  if (const char* w = std::getenv("BENCH_WORK_S")) {
    if (std::sscanf(w, "%lf,%lf", &work_fluid, &work_structure) != 2 || work_fluid < 0 || work_structure < 0) {
      std::fprintf(stderr, "coupling_latency: BENCH_WORK_S must be F,S (seconds, >= 0), got '%s'\n", w);
      return 2;
    }
    std::printf("each side computes %.3g s (fluid) and %.3g s (structure) before each send\n", work_fluid,
                work_structure);
  }
  std::string ipc = "ipc:///tmp/cosim-bench-" + std::to_string(getpid());
  int port = 20000 + getpid() % 20000;
  std::printf(
      "coupling_latency: %d round trips of a %d-node coupling step each way, median, raw and coupled "
      "alternating in blocks of %d\n",
      round_trips, kNodes, kBlock);
  std::printf("%-6s %14s %14s %8s\n", "", "raw zmq [us]", "coupled [us]", "ratio");
  measure("ipc", ipc + "-raw", ipc + "-coupled", round_trips);
  measure("tcp", "tcp://127.0.0.1:" + std::to_string(port), "tcp://127.0.0.1:" + std::to_string(port + 1), round_trips);
  return 0;
}
