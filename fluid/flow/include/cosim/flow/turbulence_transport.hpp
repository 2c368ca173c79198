// The Spalart–Allmaras working variable nu~ on the moving grid (the closure:
// cosim/physics/spalart_allmaras.hpp), one backward-Euler step per flow step,
// after the projection, in ALE form:
//
//   V^{n+1} nu~^{n+1} - V^n nu~^n + dt sum_f (F_f - G_f) nu~_f
//     = dt sum_f ((nu + nu~_f) / sigma) grad(nu~)_f . S_f
//       + dt V^{n+1} (P + (c_b2 / sigma) |grad nu~|^2 - r_d nu~^{n+1}),
//
// convection first-order upwind on the relative flux (whose face sum is
// -(V^{n+1} - V^n) / dt, so a uniform nu~ stays uniform: the GCL), diffusion by
// the two-point normal part a_f = |S|^2 / (S . d) with the face coefficient
// lagged, production P and the c_b2 term explicit (both >= 0) and the
// destruction rate r_d implicit. Every row is then an M-matrix row with a
// non-negative right-hand side: nu~ stays >= 0 without clipping, to the
// solver's tolerance. Solved by line Gauss–Seidel along eta (tridiagonal
// lines, the wall-normal direction of the C-grid), sweeping i both ways.
//
// Boundaries: a Wall face has nu~ = 0 (both surfaces of the fabric; what flows
// in through a porous face carries none); a FarField face nu~_inf =
// freestream_ratio nu where the air comes in, upwind where it leaves; the
// axis and symmetry sides carry no flux of nu~.
#pragma once

#include "cosim/flow/boundary_conditions.hpp"
#include "cosim/flow/fv_mesh.hpp"
#include "cosim/flow/viscosity.hpp"
#include "cosim/grid/structured_grid.hpp"
#include "cosim/physics/spalart_allmaras.hpp"

#include <vector>

namespace cosim::flow {

enum class TurbulenceModel { None, SpalartAllmaras };

struct TurbulenceSettings {
  TurbulenceModel model = TurbulenceModel::None;
  double freestream_ratio = 3.0;  // nu~ / nu of the air coming in at the far field (and the initial field)
  double tolerance = 1e-6;        // line sweeps stop at max |change| / max nu~ below this
  int max_sweeps = 200;
  bool active() const { return model != TurbulenceModel::None; }
};

struct TurbulenceReport {
  int sweeps = 0;
  double max_eddy_viscosity_ratio = 0.0;  // max nu_t / nu over the cells
};

class SaTransport {
 public:
  explicit SaTransport(const TurbulenceSettings& settings = {}) : settings_(settings) {}

  // The distance of every cell centre to the walls (the grid's Wall sides,
  // both surfaces of a thin shell), after each grid motion [m].
  void update_distance(const StructuredGrid& grid, const FvMesh& mesh, const Boundaries& bc);
  const std::vector<double>& distance() const { return distance_; }

  // nu + nu_t at every face and cell from nu~ (wall faces: nu, nu~ = 0 there).
  void effective_viscosity(const FvMesh& mesh, const Boundaries& bc, double nu, const std::vector<double>& nu_tilde,
                           std::vector<double>& at_faces, std::vector<double>& at_cells) const;

  // One step of nu~ (the header's equation): volume_before is V^n, relative
  // flux F - G of this step's grid motion (its face sum -(V^{n+1} - V^n) / dt),
  // vorticity the cells' |du_r/dy - du_y/dr| [1/s] that production sees (the
  // flow step's own velocity gradient). Throws DivergenceError naming the step
  // and the first cell where nu~ is negative or not finite.
  TurbulenceReport advance(const FvMesh& mesh, const Boundaries& bc, double nu, double dt,
                           const std::vector<double>& volume_before, const std::vector<double>& relative_flux,
                           const std::vector<double>& vorticity, std::vector<double>& nu_tilde, long step, double t);

  double freestream(double nu) const { return settings_.freestream_ratio * nu; }

 private:
  void assemble(const FvMesh& m, const Boundaries& bc, double nu, double dt, const std::vector<double>& volume_before,
                const std::vector<double>& relative_flux, const std::vector<double>& vorticity,
                const std::vector<double>& nu_tilde);
  void factor_lines(const FvMesh& m);
  int solve(const FvMesh& m, std::vector<double>& nu_tilde);

  TurbulenceSettings settings_;
  physics::SpalartAllmaras closure_;
  std::vector<double> distance_;
  // The step's rows: diag_ nu~_c - sum to_*_ nu~_nb = rhs_.
  std::vector<double> diag_, rhs_, to_minus_, to_plus_;
  // By cell: the couplings to the eta neighbours below and above, the lines'
  // factors of them, and the couplings to the xi neighbours before and after.
  std::vector<double> below_, above_, inv_pivot_, l_over_pivot_, g_, before_, after_;
  // Work arrays: nu~'s boundary face values and gradient, a line's forward sweep.
  std::vector<double> nb_, gnx_, gny_, y_;
};

}  // namespace cosim::flow
