#include "cosim/common/mapping.hpp"

#include "cosim/common/geometry.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace cosim {
namespace {

void require_increasing(const std::vector<double>& p, const char* which) {
  for (std::size_t i = 1; i < p.size(); ++i)
    if (!(p[i] > p[i - 1]))
      throw std::invalid_argument(std::string("LagrangeMap: ") + which + " parameters not strictly increasing at " +
                                  std::to_string(i));
}

}  // namespace

LagrangeMap::LagrangeMap(const std::vector<double>& source, const std::vector<double>& target, int degree)
    : degree_(degree) {
  const int n = static_cast<int>(source.size());
  if (degree < 1) throw std::invalid_argument("LagrangeMap: degree must be >= 1");
  if (n < degree + 1)
    throw std::invalid_argument("LagrangeMap: degree " + std::to_string(degree) + " needs at least " +
                                std::to_string(degree + 1) + " source points, got " + std::to_string(n));
  require_increasing(source, "source");
  require_increasing(target, "target");
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(target.size() * (degree + 1));
  for (std::size_t k = 0; k < target.size(); ++k) {
    const double x = target[k];
    // The interval holding x, then a stencil of degree+1 points centred on it.
    int interval = static_cast<int>(std::upper_bound(source.begin(), source.end(), x) - source.begin()) - 1;
    interval = std::clamp(interval, 0, n - 2);
    int first = std::clamp(interval - (degree - 1) / 2, 0, n - degree - 1);
    for (int a = first; a <= first + degree; ++a) {
      double w = 1.0;
      for (int b = first; b <= first + degree; ++b)
        if (b != a) w *= (x - source[b]) / (source[a] - source[b]);
      entries.emplace_back(static_cast<int>(k), a, w);
    }
  }
  weights_.resize(static_cast<Eigen::Index>(target.size()), n);
  weights_.setFromTriplets(entries.begin(), entries.end());
}

std::vector<double> LagrangeMap::apply(const std::vector<double>& values) const {
  if (values.size() != source_size())
    throw std::invalid_argument("LagrangeMap::apply: " + std::to_string(values.size()) + " values for " +
                                std::to_string(source_size()) + " source points");
  std::vector<double> out(target_size());
  Eigen::Map<const Eigen::VectorXd> in(values.data(), static_cast<Eigen::Index>(values.size()));
  Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size())) = weights_ * in;
  return out;
}

std::vector<double> LagrangeMap::apply_transpose(const std::vector<double>& values) const {
  if (values.size() != target_size())
    throw std::invalid_argument("LagrangeMap::apply_transpose: " + std::to_string(values.size()) + " values for " +
                                std::to_string(target_size()) + " target points");
  std::vector<double> out(source_size());
  Eigen::Map<const Eigen::VectorXd> in(values.data(), static_cast<Eigen::Index>(values.size()));
  Eigen::Map<Eigen::VectorXd>(out.data(), static_cast<Eigen::Index>(out.size())) = weights_.transpose() * in;
  return out;
}

std::vector<double> normalized_arc_length(const std::vector<double>& r, const std::vector<double>& y) {
  std::vector<double> s = arc_length(r, y);
  if (s.size() < 2 || !(s.back() > 0)) throw std::invalid_argument("normalized_arc_length: degenerate polyline");
  for (double& v : s) v /= s.back();
  s.back() = 1.0;
  return s;
}

void resample_curve(const std::vector<double>& r, const std::vector<double>& y, const std::vector<double>& targets,
                    int degree, std::vector<double>& r_out, std::vector<double>& y_out) {
  LagrangeMap map(normalized_arc_length(r, y), targets, degree);
  r_out = map.apply(r);
  y_out = map.apply(y);
}

}  // namespace cosim
