// prescribed-pressure: a fluid-side stub that sends a pressure difference
// along the canopy given by a law instead of a flow solution, so the structure
// can be run and tested without the fluid.
//
//   Run by cosim:  "fluid": {"executable": "prescribed-pressure", "law": ..., ...}
//   law "uniform":        dp = dp_pa, ramped linearly from 0 over ramp_time_s [0].
//   law "spring":         dp = -stiffness_pa_per_m * (payload_position - reference_position_m [0]):
//                         with rigid-canopy this makes a harmonic oscillator.
//   law "quadratic_drag": dp = -rho v |v| C / 2 from the payload velocity v, with
//                         rho the case's air density (the "air" section; density_kg_per_m3
//                         here is its deprecated alias) and pressure_coefficient [1].
//   law "added_mass":     dp = -(added_mass_kg / reference_area_m2) a
//                              - stiffness_pa_per_m [0] (payload_position - reference_position_m [0]),
//                         a fluid of known added mass: a is the payload's
//                         acceleration over the last step, (v - v_start) / dt,
//                         so explicit coupling sees it one step late.
//   law "table":          dp(t, sigma) bilinear in time times_s [s] and normalised
//                         arc length from the apex arc_fractions [-], values
//                         dp_pa_table [Pa] (one row per time); held outside.
//   dt_s [run.dt_max_s]: the time step this stub proposes.
// dp is lower (inside) minus upper surface pressure [Pa], at the structure nodes
// of the state at the start of each step.
#include "cosim/common/mapping.hpp"
#include "cosim/coupler/participant_main.hpp"
#include "cosim/coupler/restart.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace cosim::stubs {
namespace {

enum class Law { Uniform, Spring, QuadraticDrag, AddedMass, Table };

// Index k and weight w with x between knots[k] and knots[k+1]; clamped outside.
void bracket(const std::vector<double>& knots, double x, std::size_t& k, double& w) {
  if (knots.size() == 1 || x <= knots.front()) {
    k = 0, w = 0;
    return;
  }
  if (x >= knots.back()) {
    k = knots.size() - 2, w = 1;
    return;
  }
  k = static_cast<std::size_t>(std::upper_bound(knots.begin(), knots.end(), x) - knots.begin()) - 1;
  w = (x - knots[k]) / (knots[k + 1] - knots[k]);
}

void require_increasing(const Config& c, const std::string& key, const std::vector<double>& v) {
  for (std::size_t i = 1; i < v.size(); ++i)
    if (!(v[i] > v[i - 1])) throw c.error(key + "." + std::to_string(i), "values must be strictly increasing");
}

class PrescribedPressure : public FluidAdapter {
 public:
  PrescribedPressure(const Config& c, const RunSettings& run, ParticipantAir& air) : t_(run.t_start) {
    std::string law = c.string("law", {"uniform", "spring", "quadratic_drag", "added_mass", "table"});
    if (law == "uniform") {
      law_ = Law::Uniform;
      dp_ = c.real("dp_pa");
      ramp_ = c.real_or("ramp_time_s", 0.0, Bounds::non_negative());
    } else if (law == "spring") {
      law_ = Law::Spring;
      stiffness_ = c.real("stiffness_pa_per_m");
      reference_ = c.real_or("reference_position_m", 0.0);
    } else if (law == "added_mass") {
      law_ = Law::AddedMass;
      mass_per_area_ =
          c.real("added_mass_kg", Bounds::non_negative()) / c.real("reference_area_m2", Bounds::positive());
      stiffness_ = c.real_or("stiffness_pa_per_m", 0.0);
      reference_ = c.real_or("reference_position_m", 0.0);
    } else if (law == "quadratic_drag") {
      law_ = Law::QuadraticDrag;
      density_ = air.density(c, "density_kg_per_m3");
      coefficient_ = c.real_or("pressure_coefficient", 1.0);
    } else {
      law_ = Law::Table;
      times_ = c.reals("times_s", {}, 1);
      fractions_ = c.reals("arc_fractions", Bounds::closed(0, 1), 2);
      require_increasing(c, "times_s", times_);
      require_increasing(c, "arc_fractions", fractions_);
      table_ = c.real_table("dp_pa_table");
      if (table_.size() != times_.size())
        throw c.error("dp_pa_table",
                      "has " + std::to_string(table_.size()) + " rows, times_s has " + std::to_string(times_.size()));
      if (table_.front().size() != fractions_.size())
        throw c.error("dp_pa_table.0", "has " + std::to_string(table_.front().size()) + " values, arc_fractions has " +
                                           std::to_string(fractions_.size()));
    }
    dt_ = c.real_or("dt_s", std::numeric_limits<double>::infinity(), Bounds::positive());
  }

  void start(Recorder&, const InterfaceState& initial) override { state_ = initial; }

  InterfaceLoads loads() override {
    const std::size_t n = state_.size();
    switch (law_) {
      case Law::Uniform:
        return {std::vector<double>(n, ramp_ > 0 ? dp_ * std::min(1.0, t_ / ramp_) : dp_)};
      case Law::Spring:
        return {std::vector<double>(n, -stiffness_ * (state_.payload_position - reference_))};
      case Law::AddedMass:
        return {std::vector<double>(
            n, -mass_per_area_ * acceleration_ - stiffness_ * (state_.payload_position - reference_))};
      case Law::QuadraticDrag: {
        double v = state_.payload_velocity;
        return {std::vector<double>(n, -0.5 * density_ * coefficient_ * v * std::abs(v))};
      }
      case Law::Table:
        break;
    }
    std::vector<double> sigma = normalized_arc_length(state_.x, state_.y), dp(n);
    std::size_t kt, ks;
    double wt, ws;
    bracket(times_, t_, kt, wt);
    std::size_t kt1 = std::min(kt + 1, times_.size() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      bracket(fractions_, sigma[i], ks, ws);
      auto at = [&](std::size_t row) { return (1 - ws) * table_[row][ks] + ws * table_[row][ks + 1]; };
      dp[i] = (1 - wt) * at(kt) + wt * at(kt1);
    }
    return {dp};
  }

  double stable_dt() override { return dt_; }
  void advance(const InterfaceState& next, double t, double dt) override {
    acceleration_ = (next.payload_velocity - state_.payload_velocity) / dt;
    state_ = next;
    t_ = t + dt;
  }
  void record(long, double) override {}

  bool can_checkpoint() const override { return true; }
  void save_checkpoint() override { checkpoint_ = {state_, t_, acceleration_}; }
  void restore_checkpoint() override { std::tie(state_, t_, acceleration_) = checkpoint_; }
  bool can_save_state() const override { return true; }
  void archive_state(StateArchive& a) override {
    auto s = a.scope("prescribed_pressure");
    archive_interface_state(a, "state", state_);
    a.field("t_s", t_), a.field("acceleration_m_s2", acceleration_);
  }

 private:
  Law law_ = Law::Uniform;
  double dp_ = 0, ramp_ = 0, stiffness_ = 0, reference_ = 0, density_ = 1.225, coefficient_ = 1;
  std::vector<double> times_, fractions_;
  std::vector<std::vector<double>> table_;
  double dt_ = 0, t_ = 0, mass_per_area_ = 0, acceleration_ = 0;
  InterfaceState state_;
  std::tuple<InterfaceState, double, double> checkpoint_;
};

}  // namespace
}  // namespace cosim::stubs

int main(int argc, char** argv) {
  return cosim::fluid_main(argc, argv, "prescribed-pressure",
                           [](const cosim::Config& c, const cosim::RunSettings& r, cosim::ParticipantAir& air) {
                             return std::make_unique<cosim::stubs::PrescribedPressure>(c, r, air);
                           });
}
