// Pressure projection on the moving grid (incremental fractional step with
// Rhie–Chow face fluxes).
//
// Continuity of a moving cell is dV/dt + sum_f (F_f - G_f) = 0; the GCL gives
// dV/dt = sum_f G_f, so the fluid fluxes alone must satisfy sum_f F_f = 0.
//  1. Predictor fluxes (Rhie & Chow 1983, in the incremental form):
//       F*_f = u*_f . S_f + (dt/rho) a_f [ grad(p^n)_f . d_f - (p^n_N - p^n_P) ]
//     the interpolated velocity plus a third-difference pressure term that
//     couples neighbouring pressures (no checkerboard). Boundary fluxes are
//     prescribed: a wall carries its grid flux (non-porous), a far-field face
//     its velocity, the axis nothing.
//  2. Pressure increment, q = dt dp / rho:  sum_f a_f (q_P - q_N) = -sum_f F*_f.
//  3. Correction: F_f = F*_f - a_f (q_N - q_P) (divergence-free to the solver
//     tolerance), u = u* - grad(q), p^{n+1} = p^n + rho q / dt.
// The non-orthogonal part of the pressure increment is carried by p^{n+1} into
// the next step's fluxes, so steady states satisfy the full operator.
#pragma once

#include "cosim/flow/boundary_conditions.hpp"
#include "cosim/flow/fv_mesh.hpp"

#include <vector>

namespace cosim::flow {

// Face values of a pressure-like field for gradients: interior faces are not
// touched; boundary faces extrapolate p_c + g_c . (x_f - x_c) with the given
// (lagged) cell gradient, or p_c when gx is empty.
void pressure_boundary_values(const FvMesh& mesh, const std::vector<double>& p, const std::vector<double>& gx,
                              const std::vector<double>& gy, std::vector<double>& face_values);

// The pressure at boundary face f, extrapolated from its cell with the cell
// gradient: the wall pressure the loads and the porous baffle take.
inline double extrapolated_face_pressure(const FvMesh& m, int f, const std::vector<double>& p,
                                         const std::vector<double>& gx, const std::vector<double>& gy) {
  const int c = m.inner_cell(f);
  return p[c] + gx[c] * (m.fx[f] - m.xc[c]) + gy[c] * (m.fy[f] - m.yc[c]);
}

// Step 1: F* on every face. grid_flux is G (per face), used on walls.
void predictor_fluxes(const FvMesh& mesh, const Boundaries& bc, const std::vector<double>& u,
                      const std::vector<double>& v, const std::vector<double>& p, const std::vector<double>& gpx,
                      const std::vector<double>& gpy, double dt_over_rho, const std::vector<double>& grid_flux,
                      std::vector<double>& flux);

// Outward sum of the fluxes of each cell [m^3/s per radian].
void divergence(const FvMesh& mesh, const std::vector<double>& flux, std::vector<double>& div);

// Step 3 for the fluxes and the cell velocities.
void correct_fluxes(const FvMesh& mesh, const std::vector<double>& q, std::vector<double>& flux);
void correct_velocity(const FvMesh& mesh, const std::vector<double>& q, std::vector<double>& u, std::vector<double>& v,
                      std::vector<double>& work_faces, std::vector<double>& gx, std::vector<double>& gy);

}  // namespace cosim::flow
