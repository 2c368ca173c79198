// Cell gradients by the Gauss (Green) theorem on the wedge, and the
// Barth–Jespersen limiter used by the convection scheme (on both velocity components).
//
//   V grad(phi) = sum_f phi_f S_f - phi_c wedge e_r
// The wedge term (axisymmetric only) is the side faces' contribution, so a
// uniform field has zero gradient exactly. Interior face values are linear
// interpolations between the two cells; boundary face values are supplied.
#pragma once

#include "cosim/flow/fv_mesh.hpp"

#include <vector>

namespace cosim::flow {

// face_values: sized mesh.faces(); only the boundary entries are read.
void gauss_gradient(const FvMesh& mesh, const std::vector<double>& phi, const std::vector<double>& face_values,
                    std::vector<double>& gx, std::vector<double>& gy);

// gauss_gradient for both velocity components in one pass (the same results).
void gauss_gradient_pair(const FvMesh& mesh, const std::vector<double>& u, const std::vector<double>& u_faces,
                         std::vector<double>& gux, std::vector<double>& guy, const std::vector<double>& v,
                         const std::vector<double>& v_faces, std::vector<double>& gvx, std::vector<double>& gvy);
// Scales each cell's gradient of u and of v so that the reconstruction
// phi_c + g . (x_f - x_c) at its face midpoints stays within the range of the
// cell and its face neighbours (Barth & Jespersen 1989): keeps convection
// bounded at high Re.
void limit_gradient_pair(const FvMesh& mesh, const std::vector<double>& u, const std::vector<double>& u_faces,
                         std::vector<double>& gux, std::vector<double>& guy, const std::vector<double>& v,
                         const std::vector<double>& v_faces, std::vector<double>& gvx, std::vector<double>& gvy);

}  // namespace cosim::flow
