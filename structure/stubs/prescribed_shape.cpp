// prescribed-shape: a structure-side stub whose canopy follows a given motion,
// whatever the loads. Velocities are the exact time derivatives of the
// positions it reports.
//
//   Run by cosim:  "structure": {"executable": "prescribed-shape", "law": ..., ...}
//   law "table":          file: shapes file (common/include/cosim/common/shape_sequence.hpp),
//                         interpolated in time by cubic Hermite with Catmull-Rom
//                         slopes; held at the first/last frame outside its range.
//   law "inflating_cap":  a spherical cap of fixed arc length length_m [m] with
//                         `nodes` nodes whose half-angle goes from
//                         half_angle_start_deg to half_angle_end_deg between
//                         ramp_start_s and ramp_end_s (cosine ramp).
//   Both: descent_velocity_m_per_s [0] translates everything along the axis
//   (negative = down); payload_offset_m [0] is the payload's axial position
//   relative to the apex (used when the table has no payload_position).
#include "cosim/common/geometry.hpp"
#include "cosim/common/shape_sequence.hpp"
#include "cosim/coupler/participant_main.hpp"

#include <algorithm>
#include <cmath>

namespace cosim::stubs {
namespace {

class PrescribedShape : public StructureAdapter {
 public:
  explicit PrescribedShape(const Config& c, const RunSettings& run) : t_(run.t_start) {
    table_ = c.string("law", {"table", "inflating_cap"}) == "table";
    if (table_) {
      std::string file = c.file_path("file");
      try {
        shapes_ = read_shape_sequence(file);
      } catch (const std::exception& e) {
        throw c.error("file", e.what());
      }
    } else {
      length_ = c.real("length_m", Bounds::positive());
      nodes_ = static_cast<int>(c.integer("nodes", 2, 100000));
      angle0_ = c.real("half_angle_start_deg", Bounds::closed(0, 180)) * M_PI / 180;
      angle1_ = c.real("half_angle_end_deg", Bounds::closed(0, 180)) * M_PI / 180;
      ramp0_ = c.real("ramp_start_s");
      ramp1_ = c.real("ramp_end_s");
      if (ramp1_ <= ramp0_) throw c.error("ramp_end_s", "must be greater than ramp_start_s");
    }
    descent_ = c.real_or("descent_velocity_m_per_s", 0.0);
    payload_offset_ = c.real_or("payload_offset_m", 0.0);
  }

  void start(Recorder&) override {}
  InterfaceState initial_state() override { return at(t_); }
  InterfaceState advance(const InterfaceLoads&, double t, double dt) override { return at(t_ = t + dt); }
  void record(long, double) override {}

  // Stateless but for the time: a repeated step returns the same shape.
  bool can_checkpoint() const override { return true; }
  void save_checkpoint() override { checkpoint_t_ = t_; }
  void restore_checkpoint() override { t_ = checkpoint_t_; }

 private:
  InterfaceState at(double t) const {
    InterfaceState s = table_ ? from_table(t) : from_cap(t);
    double shift = descent_ * (t - 0.0);
    for (double& y : s.y) y += shift;
    for (double& v : s.v) v += descent_;
    s.payload_position += shift;
    s.payload_velocity += descent_;
    return s;
  }

  // Cosine ramp of the half-angle and its rate.
  InterfaceState from_cap(double t) const {
    double tau = std::clamp((t - ramp0_) / (ramp1_ - ramp0_), 0.0, 1.0);
    double angle = angle0_ + (angle1_ - angle0_) * 0.5 * (1 - std::cos(M_PI * tau));
    double rate =
        (tau > 0 && tau < 1) ? (angle1_ - angle0_) * 0.5 * M_PI * std::sin(M_PI * tau) / (ramp1_ - ramp0_) : 0.0;
    Meridian p = spherical_cap(length_, angle, nodes_), d = spherical_cap_rate(length_, angle, nodes_);
    InterfaceState s;
    s.x = p.r;
    s.y = p.y;
    for (std::size_t i = 0; i < p.size(); ++i) {
      s.u.push_back(d.r[i] * rate);
      s.v.push_back(d.y[i] * rate);
    }
    s.payload_position = payload_offset_;
    return s;
  }

  // Cubic Hermite between frames k and k+1 with Catmull-Rom slopes.
  InterfaceState from_table(double t) const {
    const auto& time = shapes_.time;
    const std::size_t frames = shapes_.frames(), n = shapes_.nodes();
    InterfaceState s;
    auto slope = [&](const std::vector<std::vector<double>>& p, std::size_t k, std::size_t i) {
      if (frames < 2) return 0.0;
      std::size_t a = k == 0 ? 0 : k - 1, b = std::min(k + 1, frames - 1);
      return (p[b][i] - p[a][i]) / (time[b] - time[a]);
    };
    std::vector<double> payload = shapes_.payload_position;
    if (payload.empty()) payload.assign(frames, 0.0);
    auto interpolate = [&](const std::vector<std::vector<double>>& p, std::size_t i, double& value, double& rate) {
      if (frames == 1 || t <= time.front() || t >= time.back()) {
        value = t <= time.front() ? p.front()[i] : p.back()[i];
        rate = 0.0;
        return;
      }
      std::size_t k = static_cast<std::size_t>(std::upper_bound(time.begin(), time.end(), t) - time.begin()) - 1;
      double h = time[k + 1] - time[k], u = (t - time[k]) / h;
      double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u, h01 = -2 * u * u * u + 3 * u * u,
             h11 = u * u * u - u * u;
      double d00 = 6 * u * u - 6 * u, d10 = 3 * u * u - 4 * u + 1, d01 = -6 * u * u + 6 * u, d11 = 3 * u * u - 2 * u;
      double m0 = slope(p, k, i) * h, m1 = slope(p, k + 1, i) * h;
      value = h00 * p[k][i] + h10 * m0 + h01 * p[k + 1][i] + h11 * m1;
      rate = (d00 * p[k][i] + d10 * m0 + d01 * p[k + 1][i] + d11 * m1) / h;
    };
    s.x.resize(n), s.y.resize(n), s.u.resize(n), s.v.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      interpolate(shapes_.x, i, s.x[i], s.u[i]);
      interpolate(shapes_.y, i, s.y[i], s.v[i]);
    }
    std::vector<std::vector<double>> column(frames);
    for (std::size_t k = 0; k < frames; ++k)
      column[k] = {shapes_.payload_position.empty() ? shapes_.y[k][0] + payload_offset_ : payload[k]};
    interpolate(column, 0, s.payload_position, s.payload_velocity);
    return s;
  }

  bool table_ = true;
  ShapeSequence shapes_;
  double length_ = 1, angle0_ = 0, angle1_ = 0, ramp0_ = 0, ramp1_ = 1;
  int nodes_ = 2;
  double descent_ = 0, payload_offset_ = 0, t_ = 0, checkpoint_t_ = 0;
};

}  // namespace
}  // namespace cosim::stubs

int main(int argc, char** argv) {
  return cosim::structure_main(argc, argv, "prescribed-shape",
                               [](const cosim::Config& c, const cosim::RunSettings& r, cosim::ParticipantAir&) {
                                 return std::make_unique<cosim::stubs::PrescribedShape>(c, r);
                               });
}
