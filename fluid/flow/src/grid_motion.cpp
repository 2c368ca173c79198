// Swept face volumes for the ALE grid fluxes, see grid_motion.hpp.
#include "cosim/flow/grid_motion.hpp"

#include <stdexcept>

namespace cosim::flow {

std::vector<double> swept_face_volumes(const StructuredGrid& a, const StructuredGrid& b, Geometry geometry) {
  if (a.ni != b.ni || a.nj != b.nj) throw std::invalid_argument("swept_face_volumes: grids differ in size");
  const int ni = a.ni, nj = a.nj, nxi = (ni + 1) * nj;
  std::vector<double> swept(nxi + ni * (nj + 1));
  // Edge p -> q swept from (a) to (b). For a xi face (+i = the edge rotated
  // clockwise) the quadrilateral p_a, p_b, q_b, q_a is counter-clockwise when
  // the edge moves toward +i; for an eta face the order p_a, q_a, q_b, p_b is.
  auto quad = [&](double x0, double y0, double x1, double y1, double x2, double y2, double x3, double y3) {
    double x[4] = {x0, x1, x2, x3}, y[4] = {y0, y1, y2, y3};
    return polygon_volume(x, y, 4, geometry);
  };
  for (int i = 0; i <= ni; ++i)
    for (int j = 0; j < nj; ++j)
      swept[i * nj + j] =
          quad(a.X(i, j), a.Y(i, j), b.X(i, j), b.Y(i, j), b.X(i, j + 1), b.Y(i, j + 1), a.X(i, j + 1), a.Y(i, j + 1));
  for (int i = 0; i < ni; ++i)
    for (int j = 0; j <= nj; ++j)
      swept[nxi + i * (nj + 1) + j] =
          quad(a.X(i, j), a.Y(i, j), a.X(i + 1, j), a.Y(i + 1, j), b.X(i + 1, j), b.Y(i + 1, j), b.X(i, j), b.Y(i, j));
  return swept;
}

}  // namespace cosim::flow
