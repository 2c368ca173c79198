// The porous baffle's law, links and fluxes, see porous_wall.hpp.
#include "cosim/flow/porous_wall.hpp"

#include "cosim/flow/projection.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim::flow {

double PorousLaw::pressure_difference(double w) const { return (linear + quadratic * std::abs(w)) * w; }

double PorousLaw::resistance(double w) const { return linear + quadratic * std::abs(w); }

double PorousLaw::velocity(double dp) const {
  // b |w| w + a w - dp = 0 on the side of dp's sign; the root without cancellation.
  const double d = std::abs(dp);
  const double w = quadratic > 0 ? 2 * d / (linear + std::sqrt(linear * linear + 4 * quadratic * d)) : d / linear;
  return dp < 0 ? -w : w;
}

PorousLaw porous_law_from_rating(double rated_flow, double rated_dp, double f) {
  if (!(rated_flow >= 0) || !(rated_dp > 0) || !(f >= 0 && f < 1))
    throw std::invalid_argument("porous_law_from_rating: rated flow >= 0, rated dp > 0, quadratic fraction in [0, 1)");
  PorousLaw law;
  if (rated_flow == 0) return law;
  law.linear = (1 - f) * rated_dp / rated_flow;
  law.quadratic = f * rated_dp / (rated_flow * rated_flow);
  return law;
}

PorousBaffle::PorousBaffle(const PorousLaw& law, std::vector<PorousFacePair> pairs)
    : law_(law), pairs_(std::move(pairs)) {}

void PorousBaffle::check(const FvMesh& m, const Boundaries& bc) const {
  std::vector<char> used(m.faces(), 0);
  for (std::size_t k = 0; k < pairs_.size(); ++k)
    for (int f : {pairs_[k].from, pairs_[k].to}) {
      const std::string where = "porous baffle pair " + std::to_string(k) + ", face " + std::to_string(f);
      if (f < 0 || f >= m.faces() || (m.minus[f] >= 0 && m.plus[f] >= 0))
        throw std::invalid_argument(where + ": not a boundary face");
      if (bc[m.side(f)].kind != BoundaryKind::Wall) throw std::invalid_argument(where + ": not on a Wall side");
      if (used[f]++) throw std::invalid_argument(where + ": used twice");
    }
}

namespace {
// Sizes the through-velocity arrays of the sides the pairs use.
void size_through(const FvMesh& m, const std::vector<PorousFacePair>& pairs, Boundaries& bc) {
  for (const PorousFacePair& p : pairs)
    for (int f : {p.from, p.to}) {
      BoundarySide& side = bc[m.side(f)];
      if (side.through.empty()) side.through.assign(side.u.size(), 0.0);
    }
}

}  // namespace

void PorousBaffle::reset(const FvMesh& m, Boundaries& bc, State& state) const {
  state.velocity.assign(pairs_.size(), 0.0), state.flow.assign(pairs_.size(), 0.0);
  size_through(m, pairs_, bc);
  for (BoundarySide& side : bc.sides) std::fill(side.through.begin(), side.through.end(), 0.0);
}

std::vector<PressureLink> PorousBaffle::prepare(const FvMesh& m, const std::vector<double>& p,
                                                const std::vector<double>& gx, const std::vector<double>& gy,
                                                double dt_over_rho, const State& state, std::vector<double>& F) {
  const std::size_t n = pairs_.size();
  lagged_.assign(n, 0.0), link_.assign(n, 0.0);
  std::vector<PressureLink> links(n);
  for (std::size_t k = 0; k < n; ++k) {
    const PorousFacePair& pr = pairs_[k];
    const double S = pair_area(m, pr), R = law_.resistance(state.velocity[k]);
    const double dp =
        extrapolated_face_pressure(m, pr.from, p, gx, gy) - extrapolated_face_pressure(m, pr.to, p, gx, gy);
    lagged_[k] = S * dp / R;
    link_[k] = S / (R * dt_over_rho);
    links[k] = {m.inner_cell(pr.from), m.inner_cell(pr.to), link_[k]};
    F[pr.from] += outward(m, pr.from) * lagged_[k];
    F[pr.to] -= outward(m, pr.to) * lagged_[k];
  }
  return links;
}

void PorousBaffle::correct(const FvMesh& m, const std::vector<double>& q, std::vector<double>& F, Boundaries& bc,
                           State& state) {
  size_through(m, pairs_, bc);
  for (std::size_t k = 0; k < pairs_.size(); ++k) {
    const PorousFacePair& pr = pairs_[k];
    const double dq = link_[k] * (q[m.inner_cell(pr.from)] - q[m.inner_cell(pr.to)]);
    const double Q = lagged_[k] + dq;
    F[pr.from] += outward(m, pr.from) * dq;
    F[pr.to] -= outward(m, pr.to) * dq;
    state.flow[k] = Q;
    state.velocity[k] = Q / pair_area(m, pr);
    int i = 0, j = 0;
    const Side from_side = m.side(pr.from, &i), to_side = m.side(pr.to, &j);
    bc[from_side].through[i] = Q / m.area[pr.from];  // out of the fluid at from
    bc[to_side].through[j] = -Q / m.area[pr.to];     // into the fluid at to
  }
}

double PorousBaffle::total_flow(const State& state) {
  double sum = 0;
  for (double Q : state.flow) sum += Q;
  return sum;
}

std::vector<PorousFacePair> thin_shell_pairs(const FvMesh& m, int surface_cells) {
  if (surface_cells < 1 || 2 * surface_cells > m.ni)
    throw std::invalid_argument("thin_shell_pairs: surface cells out of range");
  std::vector<PorousFacePair> pairs;
  pairs.reserve(surface_cells);
  for (int k = 0; k < surface_cells; ++k)
    pairs.push_back({m.boundary_face(Side::South, m.ni - 1 - k), m.boundary_face(Side::South, k)});
  return pairs;
}

}  // namespace cosim::flow
