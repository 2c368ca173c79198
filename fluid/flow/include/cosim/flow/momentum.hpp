// The momentum predictor's explicit terms on the moving grid (ALE form):
//
//   d/dt (V u) = R(u) - V grad(p)/rho,
//   R(u) = - sum_f (F_f - G_f) u_f + nu sum_f grad(u)_f . S_f + hoop + V f
//
// F_f is the fluid volume flux of the last projection, G_f the grid's (swept
// volume / dt), so convection acts on the velocity relative to the grid.
// Convected face values: linear upwind, u_f = u_U + psi_U grad(u)_U . (x_f - x_U),
// with the Barth–Jespersen limiter psi (bounded at Re ~ 1e6 without tuning).
// Viscous face flux: over-relaxed split of grad(u)_f . S into the implicit-like
// two-point part a_f (u_N - u_P), a_f = |S|^2 / (S . d), and the non-orthogonal
// correction from the interpolated cell gradients, second order on smooth grids.
// Axisymmetric radial momentum adds the hoop viscous stress -nu u_r V / r^2
// (= -nu u_r wedge / r_c). nu is the molecular viscosity, or with a turbulence
// model the effective one by face and cell (viscosity.hpp). The radial pressure source p V / r_c is part of the
// wedge-aware Gauss gradient (gradients.hpp).
#pragma once

#include "cosim/flow/boundary_conditions.hpp"
#include "cosim/flow/fv_mesh.hpp"
#include "cosim/flow/viscosity.hpp"

#include <vector>

namespace cosim::flow {

struct MomentumWorkspace {
  std::vector<double> ub, vb;              // boundary face velocities (by face)
  std::vector<double> gux, guy, gvx, gvy;  // unlimited cell gradients
  std::vector<double> lux, luy, lvx, lvy;  // limited gradients for convection
};

// R(u) for both components [m^4/s^2 per radian, i.e. V times an acceleration].
void momentum_rate(const FvMesh& mesh, const Boundaries& bc, const Viscosity& nu,
                   const std::vector<double>& relative_flux, const std::vector<double>& u, const std::vector<double>& v,
                   MomentumWorkspace& work, std::vector<double>& ru, std::vector<double>& rv);

}  // namespace cosim::flow
