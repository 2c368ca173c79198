// Gauss gradients and the Barth–Jespersen limiter, see gradients.hpp.
#include "cosim/flow/gradients.hpp"

#include <algorithm>

namespace cosim::flow {

void gauss_gradient(const FvMesh& m, const std::vector<double>& phi, const std::vector<double>& fv,
                    std::vector<double>& gx, std::vector<double>& gy) {
  const int ni = m.ni, nj = m.nj, nc = m.cells();
  gx.assign(nc, 0.0), gy.assign(nc, 0.0);
  // Face by face in index order (xi faces, then eta faces), so that every cell
  // sums its faces W, E, S, N in the same order whatever the loop structure.
  auto add = [&](int f, int a, int b, double value) {
    if (a >= 0) gx[a] += value * m.sx[f], gy[a] += value * m.sy[f];
    if (b >= 0) gx[b] -= value * m.sx[f], gy[b] -= value * m.sy[f];
  };
  auto interior = [&](int f, int a, int b) {
    double value = phi[a] + m.plus_weight[f] * (phi[b] - phi[a]);
    gx[a] += value * m.sx[f], gy[a] += value * m.sy[f];
    gx[b] -= value * m.sx[f], gy[b] -= value * m.sy[f];
  };
  for (int j = 0; j < nj; ++j) add(m.xi_face(0, j), -1, m.cell(0, j), fv[m.xi_face(0, j)]);
  for (int i = 1; i < ni; ++i)
    for (int j = 0; j < nj; ++j) interior(m.xi_face(i, j), m.cell(i - 1, j), m.cell(i, j));
  for (int j = 0; j < nj; ++j) add(m.xi_face(ni, j), m.cell(ni - 1, j), -1, fv[m.xi_face(ni, j)]);
  for (int i = 0; i < ni; ++i) {
    add(m.eta_face(i, 0), -1, m.cell(i, 0), fv[m.eta_face(i, 0)]);
    for (int j = 1; j < nj; ++j) interior(m.eta_face(i, j), m.cell(i, j - 1), m.cell(i, j));
    add(m.eta_face(i, nj), m.cell(i, nj - 1), -1, fv[m.eta_face(i, nj)]);
  }
  for (int c = 0; c < nc; ++c) {
    gx[c] = (gx[c] - phi[c] * m.wedge[c]) / m.volume[c];
    gy[c] /= m.volume[c];
  }
}

void limit_gradient(const FvMesh& m, const std::vector<double>& phi, const std::vector<double>& fv,
                    std::vector<double>& gx, std::vector<double>& gy) {
  const int ni = m.ni, nj = m.nj;
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j < nj; ++j) {
      const int c = m.cell(i, j);
      const int faces[4] = {m.xi_face(i, j), m.xi_face(i + 1, j), m.eta_face(i, j), m.eta_face(i, j + 1)};
      // Neighbour values W, E, S, N; on the boundary the face value.
      const double q[4] = {i > 0 ? phi[c - nj] : fv[faces[0]], i < ni - 1 ? phi[c + nj] : fv[faces[1]],
                           j > 0 ? phi[c - 1] : fv[faces[2]], j < nj - 1 ? phi[c + 1] : fv[faces[3]]};
      double lo = phi[c], hi = phi[c];
      for (double v : q) lo = std::min(lo, v), hi = std::max(hi, v);
      double psi = 1.0;
      for (int f : faces) {
        double delta = gx[c] * (m.fx[f] - m.xc[c]) + gy[c] * (m.fy[f] - m.yc[c]);
        if (delta > 0)
          psi = std::min(psi, (hi - phi[c]) / delta);
        else if (delta < 0)
          psi = std::min(psi, (lo - phi[c]) / delta);
      }
      gx[c] *= psi, gy[c] *= psi;
    }
}

}  // namespace cosim::flow
