// Interface mapping: Lagrange interpolation along arc length between two
// ordered polylines (both from apex to skirt).
//
// Each polyline is parametrised by its normalised arc length sigma = s / s_end
// in [0, 1]. A value at a target parameter is interpolated by the Lagrange
// polynomial through the `degree + 1` source points nearest to it (the stencil
// is shifted inward at the ends), so the map is exact for any polynomial in
// sigma of degree <= `degree`. The weights are computed once; apply() is a
// sparse matrix-vector product.
#pragma once

#include <Eigen/Sparse>

#include <vector>

namespace cosim {

class LagrangeMap {
 public:
  // Source and target parameters must each be strictly increasing.
  LagrangeMap(const std::vector<double>& source_param, const std::vector<double>& target_param, int degree);
  std::vector<double> apply(const std::vector<double>& source_values) const;
  // W^T v: spreads values at the target points back onto the source points
  // with the same weights (the work-conjugate of apply, for conservative loads).
  std::vector<double> apply_transpose(const std::vector<double>& target_values) const;
  int degree() const { return degree_; }
  std::size_t source_size() const { return static_cast<std::size_t>(weights_.cols()); }
  std::size_t target_size() const { return static_cast<std::size_t>(weights_.rows()); }

 private:
  Eigen::SparseMatrix<double, Eigen::RowMajor> weights_;
  int degree_;
};

// Normalised arc length of a polyline: s_i / s_{n-1}.
std::vector<double> normalized_arc_length(const std::vector<double>& r, const std::vector<double>& y);

// Resamples the curve (r, y) at the normalised arc lengths `targets`; this is
// how the fluid places its surface nodes on the structure's midline.
void resample_curve(const std::vector<double>& r, const std::vector<double>& y, const std::vector<double>& targets,
                    int degree, std::vector<double>& r_out, std::vector<double>& y_out);

}  // namespace cosim
