// Loads mapping from the CFD surface to the structure nodes (surface_loads.hpp):
// exact for a uniform pressure difference; the conservative mapping does the
// same work on any structure motion as the CFD wall pressure does on the wall
// motion that the structure imposes through the kinematic map.
#include "cosim/common/mapping.hpp"
#include "cosim/flow/surface_loads.hpp"
#include "cosim/grid/grid_settings.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <iostream>

using namespace cosim;
using namespace cosim::flow;

namespace {
// A 25-node spherical cap meridian (apex on the axis) like the C-9's.
Meridian cap(int n = 25, double radius = 1.5, double half_angle = 1.2) {
  Meridian m;
  for (int i = 0; i < n; ++i) {
    const double a = half_angle * i / (n - 1);
    m.r.push_back(radius * std::sin(a));
    m.y.push_back(radius * std::cos(a));
  }
  return m;
}

grid::SurfaceLayout c9_layout() {
  grid::GridSettings s;  // defaults: 70 x 60 thin shell
  return grid::make_layout(s);
}

SurfacePressure field(const grid::SurfaceLayout& L, double (*upper)(double), double (*lower)(double)) {
  SurfacePressure sp;
  for (double sigma : L.sigma) sp.upper.push_back(upper(sigma)), sp.lower.push_back(lower(sigma));
  return sp;
}
}  // namespace

TEST(LoadsMapping, UniformPressureDifferenceMapsExactly) {
  const grid::SurfaceLayout L = c9_layout();
  SurfacePressure sp = field(
      L, [](double) { return -3.0; }, [](double) { return 9.5; });
  for (bool axisymmetric : {true, false}) {
    NodeLoads c = conservative_node_loads(sp, L, cap(), 1, axisymmetric);
    for (double dp : c.dp) EXPECT_NEAR(dp, 12.5, 1e-12);
  }
  NodeLoads i = node_loads(sp, L, cap(), 3);
  for (double dp : i.dp) EXPECT_NEAR(dp, 12.5, 1e-12);
}

// Virtual work: for a normal structure velocity w_i at the nodes, the CFD
// surface moves with (N w)_k; the work rate of dp there, sum_k dp_k A_k (N w)_k,
// equals sum_i dp_i a_i w_i with a_i = (N^T A)_i, the nodes' share of the area.
TEST(LoadsMapping, ConservativeMappingDoesTheWorkOfTheCfdPressure) {
  const grid::SurfaceLayout L = c9_layout();
  const Meridian s = cap();
  SurfacePressure sp = field(
      L, [](double x) { return std::sin(7 * x) - x; }, [](double x) { return std::cos(13 * x); });
  for (int degree : {1, 3}) {
    NodeLoads loads = conservative_node_loads(sp, L, s, degree, true);
    LagrangeMap N(normalized_arc_length(s.r, s.y), L.sigma, degree);
    std::vector<double> r, y;
    resample_curve(s.r, s.y, L.sigma, degree, r, y);
    std::vector<double> area(r.size(), 0.0);
    for (std::size_t k = 0; k + 1 < r.size(); ++k) {
      const double half = 0.5 * std::hypot(r[k + 1] - r[k], y[k + 1] - y[k]), mid = 0.5 * (r[k] + r[k + 1]);
      area[k] += M_PI * (r[k] + mid) * half;
      area[k + 1] += M_PI * (r[k + 1] + mid) * half;
    }
    const std::vector<double> node_area = N.apply_transpose(area);
    std::vector<double> w(s.r.size());
    for (std::size_t i = 0; i < w.size(); ++i) w[i] = std::cos(3.0 * i) + 0.1 * i;  // node-scale and smooth parts
    const std::vector<double> wall = N.apply(w);
    double cfd_work = 0.0, structure_work = 0.0;
    for (std::size_t k = 0; k < wall.size(); ++k) cfd_work += (sp.lower[k] - sp.upper[k]) * area[k] * wall[k];
    for (std::size_t i = 0; i < w.size(); ++i) structure_work += loads.dp[i] * node_area[i] * w[i];
    EXPECT_NEAR(structure_work, cfd_work, 1e-12 * std::abs(cfd_work)) << "degree " << degree;
  }
}

// The added-mass operator the structure feels, for a fluid whose pressure
// answers the wall's normal acceleration locally, dp_k = -mu (N a)_k: the
// structure's node forces are F_i = s_i dp_i (s_i its node areas), so
// M_s = -dF/da. Conservative: M_s = mu N^T A N, symmetric positive
// semi-definite. Interpolating (P: CFD surface -> nodes): M_s = mu S P A' N,
// which on the C-9 layout has modes of negative added mass (an acceleration
// the pressure pushes along): the node-scale instability of the coupled run.
Eigen::MatrixXd structure_added_mass(bool conservative, const grid::SurfaceLayout& L, const Meridian& s) {
  const std::size_t n = s.r.size();
  LagrangeMap N(normalized_arc_length(s.r, s.y), L.sigma, 1);
  std::vector<double> r, y;
  resample_curve(s.r, s.y, L.sigma, 1, r, y);
  Eigen::MatrixXd M(n, n);
  for (std::size_t j = 0; j < n; ++j) {
    std::vector<double> a(n, 0.0);
    a[j] = 1.0;
    const std::vector<double> wall = N.apply(a);
    SurfacePressure sp;
    for (double w : wall) sp.upper.push_back(0.5 * w), sp.lower.push_back(-0.5 * w);  // dp = -1 kg/m^2 x (N a)
    NodeLoads loads = conservative ? conservative_node_loads(sp, L, s, 1, true) : node_loads(sp, L, s, 1);
    for (std::size_t i = 0; i < n; ++i) M(i, j) = -loads.dp[i];
  }
  // Node areas s_i: the structure's share of the surface, the same for both.
  std::vector<double> area(r.size(), 0.0);
  for (std::size_t k = 0; k + 1 < r.size(); ++k) {
    const double half = 0.5 * std::hypot(r[k + 1] - r[k], y[k + 1] - y[k]), mid = 0.5 * (r[k] + r[k + 1]);
    area[k] += M_PI * (r[k] + mid) * half;
    area[k + 1] += M_PI * (r[k + 1] + mid) * half;
  }
  const std::vector<double> node_area = N.apply_transpose(area);
  for (std::size_t i = 0; i < n; ++i) M.row(i) *= node_area[i];
  return M.bottomRightCorner(n - 1, n - 1);  // the apex node moves along the axis only
}

double smallest_eigenvalue_of_symmetric_part(const Eigen::MatrixXd& M) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (M + M.transpose()));
  return eig.eigenvalues().minCoeff();
}

TEST(LoadsMapping, ConservativeAddedMassIsPositiveInterpolatedIsNot) {
  const grid::SurfaceLayout L = c9_layout();
  const Meridian s = cap();
  const Eigen::MatrixXd conservative = structure_added_mass(true, L, s);
  const Eigen::MatrixXd interpolated = structure_added_mass(false, L, s);
  const double scale = conservative.diagonal().maxCoeff();
  const double lc = smallest_eigenvalue_of_symmetric_part(conservative) / scale;
  const double li = smallest_eigenvalue_of_symmetric_part(interpolated) / scale;
  std::cout << "smallest added-mass eigenvalue / largest diagonal: conservative " << lc << ", interpolation " << li
            << "\n";
  EXPECT_LT((conservative - conservative.transpose()).norm(), 1e-12 * conservative.norm());
  EXPECT_GT(lc, -1e-12);
  EXPECT_LT(li, -1e-3);
}
