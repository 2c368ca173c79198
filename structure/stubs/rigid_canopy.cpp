// rigid-canopy: a structure-side stub. A fixed canopy (or body) shape moves
// along the axis as one rigid body, either freely under gravity and the axial
// force of the received pressure difference, or at a prescribed velocity.
//
//   Run by cosim:  "structure": {"executable": "rigid-canopy", ...}
//   Keys (SI):     shape (see stub_shape.hpp), motion "free" | "prescribed",
//                  mass_kg (free), gravity_m_per_s2 [9.80665], initial_velocity_m_per_s [0],
//                  velocity_m_per_s (prescribed; axial, negative = descending),
//                  payload_offset_m [0]: payload position relative to the first node.
//
// Free motion integrates the step exactly for loads held constant over it:
//   a_n = F(dp_n)/m - g,  y_{n+1} = y_n + v_n dt + a_n dt^2/2,  v_{n+1} = v_n + a_n dt.
// The reported payload force is the axial pressure force F [N]. With an
// interface added mass mu [kg/m^2] (coupling.added_mass) the body carries
// M_a = integral of mu n_y^2 dA implicitly: (m + M_a) a_n = F(dp_n) - m g, since
// a pressure -mu (a . n) on the surface pushes axially with -mu a n_y^2 dA.
// Checkpoints (implicit coupling) save displacement, velocity and force.
#include "cosim/coupler/participant_main.hpp"
#include "stub_shape.hpp"

#include <cmath>
#include <tuple>

namespace cosim::stubs {
namespace {

class RigidCanopy : public StructureAdapter {
 public:
  explicit RigidCanopy(const Config& c) {
    shape_ = parse_shape(c.section("shape"));
    free_ = c.string_or("motion", "free", {"free", "prescribed"}) == "free";
    if (free_) {
      mass_ = c.real("mass_kg", Bounds::positive());
      gravity_ = c.real_or("gravity_m_per_s2", 9.80665);
      velocity_ = c.real_or("initial_velocity_m_per_s", 0.0);
    } else {
      velocity_ = c.real("velocity_m_per_s");
    }
    payload_offset_ = c.real_or("payload_offset_m", 0.0);
  }

  void start(Recorder& r) override {
    recorder_ = &r;
    displacement_id_ = r.series("/rigid/displacement", "m", 0, "axial displacement from the initial shape");
    force_id_ = r.series("/rigid/pressure_force", "N", 0, "axial force of the pressure difference");
  }

  InterfaceState initial_state() override { return state(); }

  InterfaceState advance(const InterfaceLoads& loads, double, double dt) override {
    force_ = axial_pressure_force(shape_.r, loads.dp);
    if (free_) {
      double a = (force_ - mass_ * gravity_) / (mass_ + added_mass_);
      displacement_ += velocity_ * dt + 0.5 * a * dt * dt;
      velocity_ += a * dt;
    } else {
      displacement_ += velocity_ * dt;
    }
    return state();
  }

  void record(long, double) override {
    recorder_->append(displacement_id_, displacement_);
    recorder_->append(force_id_, force_);
  }

  ProgressValues progress() const override { return {{"payload_v", velocity_}, {"force", force_}}; }

  bool can_checkpoint() const override { return true; }
  void save_checkpoint() override { checkpoint_ = {displacement_, velocity_, force_}; }
  void restore_checkpoint() override { std::tie(displacement_, velocity_, force_) = checkpoint_; }
  bool can_save_state() const override { return true; }
  void archive_state(StateArchive& a) override {
    auto s = a.scope("rigid_canopy");
    a.field("displacement_m", displacement_), a.field("velocity_m_s", velocity_), a.field("force_n", force_);
  }

  bool can_add_interface_mass() const override { return free_; }
  void set_interface_added_mass(const std::vector<double>& mu) override {
    added_mass_ = 0.0;
    for (std::size_t i = 0; i + 1 < shape_.size(); ++i) {
      double dr = shape_.r[i + 1] - shape_.r[i], dy = shape_.y[i + 1] - shape_.y[i], ds = std::hypot(dr, dy);
      if (ds > 0) added_mass_ += 0.5 * (mu[i] + mu[i + 1]) * M_PI * (shape_.r[i] + shape_.r[i + 1]) * dr * dr / ds;
    }
  }

 private:
  InterfaceState state() const {
    InterfaceState s;
    s.x = shape_.r;
    s.y = shape_.y;
    for (double& y : s.y) y += displacement_;
    s.u.assign(s.x.size(), 0.0);
    s.v.assign(s.x.size(), velocity_);
    s.payload_position = shape_.y.front() + payload_offset_ + displacement_;
    s.payload_velocity = velocity_;
    s.payload_force = force_;
    return s;
  }

  Meridian shape_;
  bool free_ = true;
  double mass_ = 1, gravity_ = 0, velocity_ = 0, payload_offset_ = 0;
  double displacement_ = 0, force_ = 0, added_mass_ = 0;
  std::tuple<double, double, double> checkpoint_;
  Recorder* recorder_ = nullptr;
  Recorder::SeriesId displacement_id_ = 0, force_id_ = 0;
};

}  // namespace
}  // namespace cosim::stubs

int main(int argc, char** argv) {
  return cosim::structure_main(argc, argv, "rigid-canopy",
                               [](const cosim::Config& c, const cosim::RunSettings&, cosim::ParticipantAir&) {
                                 return std::make_unique<cosim::stubs::RigidCanopy>(c);
                               });
}
