// Gauss gradients and the Barth–Jespersen limiter, see gradients.hpp.
#include "cosim/flow/gradients.hpp"

#include <algorithm>

namespace cosim::flow {

void gauss_gradient(const FvMesh& m, const std::vector<double>& phi, const std::vector<double>& fv,
                    std::vector<double>& gx, std::vector<double>& gy) {
  const int nc = m.cells(), nf = m.faces();
  gx.assign(nc, 0.0), gy.assign(nc, 0.0);
  for (int f = 0; f < nf; ++f) {
    int a = m.minus[f], b = m.plus[f];
    double value;
    if (a >= 0 && b >= 0)
      value = phi[a] + m.plus_weight[f] * (phi[b] - phi[a]);
    else
      value = fv[f];
    if (a >= 0) gx[a] += value * m.sx[f], gy[a] += value * m.sy[f];
    if (b >= 0) gx[b] -= value * m.sx[f], gy[b] -= value * m.sy[f];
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
