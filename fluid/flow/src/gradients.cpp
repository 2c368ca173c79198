// Gauss gradients and the Barth–Jespersen limiter, see gradients.hpp. The
// velocity components share one pass over the faces (K = 2): same geometry,
// same sums per field as K = 1, so both give identical gradients.
#include "cosim/flow/gradients.hpp"

#include <algorithm>
#include <array>

namespace cosim::flow {
namespace {

template <int K>
struct Fields {
  std::array<const std::vector<double>*, K> phi, fv;
  std::array<std::vector<double>*, K> gx, gy;
};

template <int K>
void gauss(const FvMesh& m, const Fields<K>& F) {
  const int ni = m.ni, nj = m.nj, nc = m.cells();
  std::array<const double*, K> phi, fv;
  std::array<double*, K> gx, gy;
  for (int k = 0; k < K; ++k) {
    F.gx[k]->assign(nc, 0.0), F.gy[k]->assign(nc, 0.0);
    phi[k] = F.phi[k]->data(), fv[k] = F.fv[k]->data(), gx[k] = F.gx[k]->data(), gy[k] = F.gy[k]->data();
  }
  // Face by face in index order (xi faces, then eta faces), so that every cell
  // sums its faces W, E, S, N in the same order whatever the loop structure.
  auto boundary = [&](int f, int a, int b) {
    for (int k = 0; k < K; ++k) {
      const double value = fv[k][f];
      if (a >= 0) gx[k][a] += value * m.sx[f], gy[k][a] += value * m.sy[f];
      if (b >= 0) gx[k][b] -= value * m.sx[f], gy[k][b] -= value * m.sy[f];
    }
  };
  auto interior = [&](int f, int a, int b) {
    const double w = m.plus_weight[f], sx = m.sx[f], sy = m.sy[f];
    for (int k = 0; k < K; ++k) {
      const double value = phi[k][a] + w * (phi[k][b] - phi[k][a]);
      gx[k][a] += value * sx, gy[k][a] += value * sy;
      gx[k][b] -= value * sx, gy[k][b] -= value * sy;
    }
  };
  for (int j = 0; j < nj; ++j) boundary(m.xi_face(0, j), -1, m.cell(0, j));
  for (int i = 1; i < ni; ++i)
    for (int j = 0; j < nj; ++j) interior(m.xi_face(i, j), m.cell(i - 1, j), m.cell(i, j));
  for (int j = 0; j < nj; ++j) boundary(m.xi_face(ni, j), m.cell(ni - 1, j), -1);
  for (int i = 0; i < ni; ++i) {
    boundary(m.eta_face(i, 0), -1, m.cell(i, 0));
    for (int j = 1; j < nj; ++j) interior(m.eta_face(i, j), m.cell(i, j - 1), m.cell(i, j));
    boundary(m.eta_face(i, nj), m.cell(i, nj - 1), -1);
  }
  for (int c = 0; c < nc; ++c)
    for (int k = 0; k < K; ++k) {
      gx[k][c] = (gx[k][c] - phi[k][c] * m.wedge[c]) / m.volume[c];
      gy[k][c] /= m.volume[c];
    }
}

template <int K>
void limit(const FvMesh& m, const Fields<K>& F) {
  const int ni = m.ni, nj = m.nj;
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j < nj; ++j) {
      const int c = m.cell(i, j);
      const int faces[4] = {m.xi_face(i, j), m.xi_face(i + 1, j), m.eta_face(i, j), m.eta_face(i, j + 1)};
      double dx[4], dy[4];
      for (int n = 0; n < 4; ++n) dx[n] = m.fx[faces[n]] - m.xc[c], dy[n] = m.fy[faces[n]] - m.yc[c];
      for (int k = 0; k < K; ++k) {
        const std::vector<double>& phi = *F.phi[k];
        const std::vector<double>& fv = *F.fv[k];
        // Neighbour values W, E, S, N; on the boundary the face value.
        const double q[4] = {i > 0 ? phi[c - nj] : fv[faces[0]], i < ni - 1 ? phi[c + nj] : fv[faces[1]],
                             j > 0 ? phi[c - 1] : fv[faces[2]], j < nj - 1 ? phi[c + 1] : fv[faces[3]]};
        double lo = phi[c], hi = phi[c];
        for (double v : q) lo = std::min(lo, v), hi = std::max(hi, v);
        double& gx = (*F.gx[k])[c];
        double& gy = (*F.gy[k])[c];
        // psi = min(1, min over the faces of (hi - phi) / delta where delta > 0 and
        // of (lo - phi) / delta where delta < 0): with hi - phi >= 0 >= lo - phi
        // the smallest ratios are those of the largest rise and the deepest fall,
        // and a correctly rounded quotient is monotonic in its divisor, so two
        // divisions give the four's minimum to the bit.
        double rise = 0.0, fall = 0.0;
        for (int n = 0; n < 4; ++n) {
          const double delta = gx * dx[n] + gy * dy[n];
          if (delta > rise) rise = delta;
          else if (delta < fall)
            fall = delta;
        }
        double psi = 1.0;
        if (rise > 0) psi = std::min(psi, (hi - phi[c]) / rise);
        if (fall < 0) psi = std::min(psi, (lo - phi[c]) / fall);
        gx *= psi, gy *= psi;
      }
    }
}

}  // namespace

void gauss_gradient(const FvMesh& m, const std::vector<double>& phi, const std::vector<double>& fv,
                    std::vector<double>& gx, std::vector<double>& gy) {
  gauss<1>(m, Fields<1>{{&phi}, {&fv}, {&gx}, {&gy}});
}

void gauss_gradient_pair(const FvMesh& m, const std::vector<double>& u, const std::vector<double>& ub,
                         std::vector<double>& gux, std::vector<double>& guy, const std::vector<double>& v,
                         const std::vector<double>& vb, std::vector<double>& gvx, std::vector<double>& gvy) {
  gauss<2>(m, Fields<2>{{&u, &v}, {&ub, &vb}, {&gux, &gvx}, {&guy, &gvy}});
}

void limit_gradient_pair(const FvMesh& m, const std::vector<double>& u, const std::vector<double>& ub,
                         std::vector<double>& gux, std::vector<double>& guy, const std::vector<double>& v,
                         const std::vector<double>& vb, std::vector<double>& gvx, std::vector<double>& gvy) {
  limit<2>(m, Fields<2>{{&u, &v}, {&ub, &vb}, {&gux, &gvx}, {&guy, &gvy}});
}

}  // namespace cosim::flow
