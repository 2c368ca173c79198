#include "cosim/coupler/coupling_settings.hpp"

#include "spellings.hpp"

#include <arpa/inet.h>
#include <netdb.h>
#include <sys/socket.h>
#include <sys/un.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <utility>
#include <vector>

namespace cosim {
namespace {

template <class E>
using Spellings = std::vector<Spelling<E>>;

constexpr std::array<Spelling<SchemeKind>, 2> kSchemes{
    {{"explicit", SchemeKind::Explicit}, {"implicit", SchemeKind::Implicit}}};
constexpr std::array<Spelling<Transport>, 2> kTransports{{{"ipc", Transport::Ipc}, {"tcp", Transport::Tcp}}};

// The value of c[key], one of `table`'s spellings (fallback when absent); an
// error naming the key and the accepted spellings otherwise (Config::string_or).
template <class E, class Table>
E choice(const Config& c, const std::string& key, E fallback, const Table& table) {
  std::vector<std::string> accepted;
  for (const auto& entry : table) accepted.emplace_back(entry.first);
  const std::string chosen = c.string_or(key, spelling_of(table, fallback), accepted);
  if (const std::optional<E> value = value_of(table, chosen)) return *value;
  throw c.error(key, "'" + chosen + "' has no value");  // unreachable: string_or checked it
}

bool is_ipv4_address(const std::string& host) {
  in_addr address{};
  return inet_pton(AF_INET, host.c_str(), &address) == 1;
}

bool resolves(const std::string& host) {
  addrinfo hints{}, *found = nullptr;
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  if (getaddrinfo(host.c_str(), nullptr, &hints, &found) != 0) return false;
  freeaddrinfo(found);
  return true;
}

// A ZeroMQ endpoint both sides can use: the fluid binds it, the structure
// connects to it. Checked here so that a typo is a case-file error, not a
// lost peer at run time.
void check_endpoint(const Config& c, const std::string& endpoint, Transport transport) {
  const std::string rest = endpoint.substr(std::string(to_string(transport)).size() + 3);
  if (transport == Transport::Tcp) {
    const auto colon = rest.rfind(':');
    const std::string host = colon == std::string::npos ? rest : rest.substr(0, colon);
    const std::string port = colon == std::string::npos ? "" : rest.substr(colon + 1);
    if (host.empty() || port.empty()) throw c.error("endpoint", "'" + endpoint + "' is not tcp://HOST:PORT");
    if (!is_ipv4_address(host) && !resolves(host))
      throw c.error("endpoint",
                    "'" + endpoint + "': host '" + host + "' is neither an IPv4 address nor a name that resolves");
    const bool digits = port.size() <= 5 && port.find_first_not_of("0123456789") == std::string::npos;
    if (!digits || std::stol(port) < 1 || std::stol(port) > 65535)
      throw c.error("endpoint", "'" + endpoint + "': port '" + port + "' is not in [1, 65535]");
  } else {
    // The path of a Unix socket, at most sizeof(sockaddr_un::sun_path) - 1 bytes,
    // in a directory that exists.
    if (rest.empty()) throw c.error("endpoint", "'" + endpoint + "' names no socket path");
    if (rest.size() >= sizeof(sockaddr_un{}.sun_path))
      throw c.error("endpoint", "'" + endpoint + "': the socket path is longer than " +
                                    std::to_string(sizeof(sockaddr_un{}.sun_path) - 1) + " bytes");
    const std::filesystem::path parent = std::filesystem::path(rest).parent_path();
    std::error_code ec;
    if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
      throw c.error("endpoint", "'" + endpoint + "': directory '" + parent.string() + "' does not exist");
  }
}

ImplicitSettings parse_implicit(const Config& c) {
  ImplicitSettings s;
  s.max_iterations = static_cast<int>(c.integer_or("max_iterations", s.max_iterations, 1, 10000));
  s.min_iterations = static_cast<int>(c.integer_or("min_iterations", s.min_iterations, 1, s.max_iterations));
  s.relative_tolerance = c.real_or("relative_tolerance", s.relative_tolerance, Bounds::non_negative());
  s.absolute_tolerance = c.real_or("absolute_tolerance_pa", s.absolute_tolerance, Bounds::non_negative());
  s.stop_at_max = choice(c, "on_max_iterations", true, Spellings<bool>{{"stop", true}, {"warn", false}});
  s.extrapolation_order = static_cast<int>(c.integer_or("extrapolation_order", s.extrapolation_order, 0, 2));
  s.extrapolate_from_accepted =
      choice(c, "extrapolation_base", false, Spellings<bool>{{"fluid_loads", false}, {"accepted_loads", true}});
  enum class Profile { Constant, Linear, Blend };
  const Spellings<Profile> profiles{
      {"constant", Profile::Constant}, {"linear", Profile::Linear}, {"blend", Profile::Blend}};
  const Profile profile = choice(c, "load_interpolation", Profile::Constant, profiles);
  s.linear_loads = profile == Profile::Linear;
  if (profile == Profile::Blend) s.end_load_weight = c.real_or("load_blend_weight", 0.5, Bounds::closed(0.5, 1.0));
  else if (c.has("load_blend_weight"))
    throw c.error("load_blend_weight", std::string("is used only with load_interpolation \"blend\" (this case has \"") +
                                           spelling_of(profiles, profile) + "\")");
  Config a = c.optional_section("acceleration");
  s.acceleration.type = choice(a, "type", s.acceleration.type,
                               Spellings<AccelerationType>{{"constant", AccelerationType::Constant},
                                                           {"aitken", AccelerationType::Aitken},
                                                           {"iqn-ils", AccelerationType::IqnIls}});
  s.acceleration.relaxation = a.real_or("relaxation", s.acceleration.relaxation, {0.0, 2.0, true, false});
  s.acceleration.reuse_steps = static_cast<int>(a.integer_or("reuse_steps", s.acceleration.reuse_steps, 0, 1000));
  s.acceleration.filter_epsilon = a.real_or("filter_epsilon", s.acceleration.filter_epsilon, {0.0, 1.0, true, true});
  return s;
}

AddedMassSettings parse_added_mass(const Config& c, ParticipantAir& air) {
  AddedMassSettings s;
  s.enabled = true;
  bool per_area = c.has("mass_per_area_kg_per_m2"), disk = c.has("disk_radius_m");
  if (per_area == disk)
    throw c.error("mass_per_area_kg_per_m2", "give either mass_per_area_kg_per_m2 or disk_radius_m");
  if (per_area) {
    s.mass_per_area = c.real("mass_per_area_kg_per_m2", Bounds::non_negative());
  } else {
    // A disk of radius a moving normal to itself carries (8/3) rho a^3 of fluid
    // (Lamb, Hydrodynamics, art. 108); spread over its area pi a^2.
    double a = c.real("disk_radius_m", Bounds::positive());
    double rho = air.density(c, "density_kg_per_m3");
    s.mass_per_area = 8.0 * rho * a / (3.0 * M_PI);
  }
  return s;
}

// coupling.spin_wait_s: a number for both sides, or one per side. Per side,
// because polling pays on the side whose peer answers fast, and costs a core
// the other side's threads could use (README, "The fluid on two cores").
void parse_spin_wait(const Config& c, CouplingSettings& s) {
  const Bounds range = Bounds::closed(0.0, 1.0);
  if (c.has("spin_wait_s") && c.json().at("spin_wait_s").is_object()) {
    const Config sides = c.section("spin_wait_s");
    s.spin_wait_fluid = sides.real_or("fluid", 0.0, range);
    s.spin_wait_structure = sides.real_or("structure", 0.0, range);
    return;
  }
  s.spin_wait_fluid = s.spin_wait_structure = c.real_or("spin_wait_s", 0.0, range);
}

}  // namespace

const char* to_string(SchemeKind scheme) { return spelling_of(kSchemes, scheme); }
const char* to_string(Transport transport) { return spelling_of(kTransports, transport); }

std::optional<SchemeKind> scheme_kind_of(const std::string& name) { return value_of(kSchemes, name); }

CouplingSettings CouplingSettings::parse(const Config& c, ParticipantAir& air) {
  CouplingSettings s;
  s.scheme = choice(c, "scheme", s.scheme, kSchemes);
  s.transport = choice(c, "transport", s.transport, kTransports);
  const std::string transport = to_string(s.transport);
  const std::string endpoint = c.string_or("endpoint", "auto");
  if (endpoint != "auto") {
    if (endpoint.rfind(transport + "://", 0) != 0)
      throw c.error("endpoint", "'" + endpoint + "' does not match coupling.transport '" + transport +
                                    "' (expected auto or " + transport + "://...)");
    check_endpoint(c, endpoint, s.transport);
    s.endpoint = endpoint;
  }
  s.host = c.string_or("host", s.host);
  if (!is_ipv4_address(s.host))
    throw c.error("host", "'" + s.host + "' is not an IPv4 address of this machine (such as 127.0.0.1)");
  // From a millisecond (the resolution of ZeroMQ's timeouts) to a day (the
  // millisecond count must fit ZeroMQ's int options).
  const Bounds timeout_range = Bounds::closed(CouplingSettings::kMinTimeout, CouplingSettings::kMaxTimeout);
  s.timeout = c.real_or("timeout_s", s.timeout, timeout_range);
  s.handshake_timeout = c.real_or("handshake_timeout_s", s.handshake_timeout, timeout_range);
  s.curve = c.boolean_or("curve", s.curve);
  parse_spin_wait(c, s);
  // Read and checked with either scheme (used by "implicit" only), so that a
  // case switches scheme with one --set coupling.scheme=....
  s.implicit = parse_implicit(c.optional_section("implicit"));
  if (c.has("added_mass")) {
    if (s.scheme != SchemeKind::Explicit) throw c.error("added_mass", "applies only with coupling.scheme \"explicit\"");
    s.added_mass = parse_added_mass(c.section("added_mass"), air);
  }
  return s;
}

}  // namespace cosim
