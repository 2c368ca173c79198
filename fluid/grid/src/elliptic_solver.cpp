#include "cosim/grid/elliptic_solver.hpp"

#include "cosim/common/tridiagonal.hpp"
#include "cosim/grid/clustering.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace cosim::grid {

SolverOptions SolverOptions::from(const GridSettings& s) {
  SolverOptions o;
  o.first_cell = s.first_cell_m;
  o.decay = s.control_decay;
  o.angle_decay = s.control_decay;
  o.relaxation = s.relaxation;
  o.tolerance = s.tolerance;
  return o;
}

namespace {

// |psi| < 2 keeps the eta-line systems diagonally dominant.
constexpr double kPsiLimit = 1.9;
// The residual measured during a sweep is mostly that of the grid before it;
// the grid after the sweep is measured once that is within this factor, and
// before that after every kCoarsePeriod sweeps (for the coarse-grid correction).
constexpr double kCheckFactor = 10.0;
constexpr int kCoarsePeriod = 5;
// The coarse-grid correction (a Newton step of the smooth part) is scaled
// down to at most this fraction of the coarse cell size: far from the
// solution the linearisation does not hold.
constexpr double kCoarseTrust = 0.25;
// Coarse-grid rebuild: after this wall displacement (first cells, relative to
// the far-field centre) or this many sweeps since the last build. Six first
// cells are still a small part of a coarse cell (about a tenth of the grid
// across): the C-9's fluid solver takes 3.5 % less time than with two, and the
// most sweeps of an update in the scripted inflation are the same (38; twelve
// first cells: 48).
constexpr double kRebuildWallShift = 6.0;
constexpr int kRebuildSweeps = 100;
// The coarse model leaves out the controls' influence where their decay
// factor is below this (the coupling would widen the coarse band for nothing).
constexpr double kControlCutoff = 1e-3;

// Length of (dx, dy); a plain square root, grid coordinates being far from
// over- and underflow (hypot's scaling costs more than the rest of a loop).
inline double length(double dx, double dy) { return std::sqrt(dx * dx + dy * dy); }

// max that propagates NaN, so a diverged sweep is never reported as converged.
inline double worse(double a, double b) { return (b > a || std::isnan(b)) ? b : a; }

// Max over rows first..last-1 of sqrt(r2 / s2) (r2 the squared residual,
// s2 the squared diagonal times the squared local cell size: the point-Jacobi
// correction per local cell size), with a division only at a new maximum; NaN
// when any residual is NaN, so a diverged sweep is never reported as converged.
double line_max(const double* r2, const double* s2, int first, int last) {
  double worst = 0.0, probe = 0.0;
  for (int j = first; j < last; ++j) {
    probe += r2[j];
    if (r2[j] > worst * s2[j]) worst = r2[j] / s2[j];
  }
  return std::isnan(probe) ? probe : std::sqrt(worst);
}

// The vectors of one line's tridiagonal systems: sub-, main and super-diagonal,
// the right-hand sides of x and y, the columns of the wall controls p (u)
// and q (v) in the x and y equations, the squared residuals and scales, and psi.
struct Line {
  double *a, *b, *c, *rx, *ry, *ux, *uy, *vx, *vy, *r2, *s2, *psi;
  Line(std::vector<double>& store, int n, int vectors) {
    store.resize(static_cast<std::size_t>(n) * vectors);
    double* v[12] = {};
    for (int k = 0; k < vectors; ++k) v[k] = store.data() + static_cast<std::size_t>(k) * n;
    a = v[0], b = v[1], c = v[2], rx = v[3], ry = v[4], ux = v[5], uy = v[6], vx = v[7], vy = v[8];
    r2 = v[9], s2 = v[10], psi = v[11];
  }
};

double psi_at(const SolverBackground& bg, const WallControl& c, int i, int j) {
  return std::clamp(bg.psi_line[i] + c.q[i] * bg.decay[j], -kPsiLimit, kPsiLimit);
}

double p_limit(const SolverBackground& bg, int i) { return 4.0 * (1.0 + bg.aspect[i]); }

// The equation of interior vertex (i, j) as a row of its eta line,
//   a x(j-1) + b x(j) + c x(j+1) = r   (and for y),
// its residual R, and what the wall controls' columns need.
struct EtaRow {
  double a, b, c, rx, ry, Rx, Ry, al, ga, xx, yx, xe, ye;
};

// psi: per row (clamped beforehand: a clamp inside the row loops keeps them
// from vectorising), p the line's angle control.
// xm .. yp: the columns i - 1, i, i + 1 of x and y.
inline EtaRow eta_row(const double* xm, const double* ym, const double* x0, const double* y0, const double* xp,
                      const double* yp, int j, double p, const double* psi, const double* decay_p) {
  EtaRow e;
  e.xe = 0.5 * (x0[j + 1] - x0[j - 1]), e.ye = 0.5 * (y0[j + 1] - y0[j - 1]);
  e.xx = 0.5 * (xp[j] - xm[j]), e.yx = 0.5 * (yp[j] - ym[j]);
  e.al = e.xe * e.xe + e.ye * e.ye, e.ga = e.xx * e.xx + e.yx * e.yx;
  const double be = e.xx * e.xe + e.yx * e.ye;
  const double xxe = 0.25 * (xp[j + 1] - xp[j - 1] - xm[j + 1] + xm[j - 1]);
  const double yxe = 0.25 * (yp[j + 1] - yp[j - 1] - ym[j + 1] + ym[j - 1]);
  const double phi = p * decay_p[j];
  e.a = e.ga * (1.0 - 0.5 * psi[j]), e.b = -2.0 * (e.al + e.ga), e.c = e.ga * (1.0 + 0.5 * psi[j]);
  e.rx = -e.al * (xp[j] + xm[j]) + 2.0 * be * xxe - e.al * phi * e.xx;
  e.ry = -e.al * (yp[j] + ym[j]) + 2.0 * be * yxe - e.al * phi * e.yx;
  e.Rx = e.a * x0[j - 1] + e.b * x0[j] + e.c * x0[j + 1] - e.rx;
  e.Ry = e.a * y0[j - 1] + e.b * y0[j] + e.c * y0[j + 1] - e.ry;
  return e;
}

// psi of rows 1..nj-1 of line i.
void line_psi(const WallControl& c, const SolverBackground& bg, int i, int nj, double* psi) {
  for (int j = 1; j < nj; ++j) psi[j] = std::clamp(bg.psi_line[i] + c.q[i] * bg.decay[j], -kPsiLimit, kPsiLimit);
}

// Residuals of interior eta line i, rows 1..nj-1 (columns xm .. yp), into rx,
// ry, and their squares r2 with the scales s2 (see line_max). Not inlined:
// the restrict parameters are what lets the row loop vectorise.
[[gnu::noinline]] void eta_residuals(const double* __restrict xm, const double* __restrict ym,
                                     const double* __restrict x0, const double* __restrict y0,
                                     const double* __restrict xp, const double* __restrict yp, double p,
                                     const double* __restrict psi, const double* __restrict decay_p, int nj,
                                     double* __restrict rx, double* __restrict ry, double* __restrict r2,
                                     double* __restrict s2) {
  for (int j = 1; j < nj; ++j) {
    const EtaRow e = eta_row(xm, ym, x0, y0, xp, yp, j, p, psi, decay_p);
    rx[j] = e.Rx, ry[j] = e.Ry;
    const double rxx = e.Rx * e.Rx, ryy = e.Ry * e.Ry;
    r2[j] = rxx > ryy ? rxx : ryy, s2[j] = e.b * e.b * (e.al < e.ga ? e.al : e.ga);
  }
}

// The tridiagonal systems of interior eta line i (rows 1..nj-1) with the
// columns of the controls, d/dp = alpha exp(-a j) x_xi and d/dq = gamma
// exp(-b j) x_eta (x_eta lagged), and the residuals' squares and scales.
// Not inlined (see eta_residuals).
[[gnu::noinline]] void eta_system(const double* __restrict xm, const double* __restrict ym, const double* __restrict x0,
                                  const double* __restrict y0, const double* __restrict xp, const double* __restrict yp,
                                  double p, const double* __restrict psi, const double* __restrict decay,
                                  const double* __restrict decay_p, int nj, double* __restrict a, double* __restrict b,
                                  double* __restrict cc, double* __restrict rx, double* __restrict ry,
                                  double* __restrict ux, double* __restrict uy, double* __restrict vx,
                                  double* __restrict vy, double* __restrict r2, double* __restrict s2) {
  for (int j = 1; j < nj; ++j) {
    const EtaRow e = eta_row(xm, ym, x0, y0, xp, yp, j, p, psi, decay_p);
    a[j] = e.a, b[j] = e.b, cc[j] = e.c, rx[j] = e.rx, ry[j] = e.ry;
    const double sp = e.al * decay_p[j], sq = e.ga * decay[j];
    ux[j] = sp * e.xx, uy[j] = sp * e.yx, vx[j] = sq * e.xe, vy[j] = sq * e.ye;
    const double rxx = e.Rx * e.Rx, ryy = e.Ry * e.Ry;
    r2[j] = rxx > ryy ? rxx : ryy, s2[j] = e.b * e.b * (e.al < e.ga ? e.al : e.ga);
  }
}

// Interior eta line i: the residual of rows 1..nj-1 (stored in rx_out,
// ry_out when not `modify`), then, if `modify`, the line solve: rows 2..nj-1
// with row 1 held at the target and the wall controls p(i), q(i) as two more
// unknowns closed by the row-1 equations. The equations are linear in p
// (through phi) and, with x_eta lagged, in q (through psi), so the line's x
// and y are the solution for the current controls minus the responses to
// changes dp, dq (two more right-hand sides of the same matrix), and the
// row-1 equations give the 2 x 2 system for dp, dq. The changes are limited
// per sweep (a trust region: the lag in x_eta), then over-relaxed with the line.
double interior_line(StructuredGrid& g, WallControl& c, const SolverBackground& bg, int i, double omega, bool modify,
                     Line& w, double* rx_out, double* ry_out) {
  const int nj = g.nj;
  double* x0 = &g.x[g.at(i, 0)];
  double* y0 = &g.y[g.at(i, 0)];
  const double* xm = &g.x[g.at(i - 1, 0)];
  const double* ym = &g.y[g.at(i - 1, 0)];
  const double* xp = &g.x[g.at(i + 1, 0)];
  const double* yp = &g.y[g.at(i + 1, 0)];
  line_psi(c, bg, i, nj, w.psi);
  if (!modify) {
    eta_residuals(xm, ym, x0, y0, xp, yp, c.p[i], w.psi, bg.decay_p.data(), nj, rx_out, ry_out, w.r2, w.s2);
    return line_max(w.r2, w.s2, 1, nj);
  }
  eta_system(xm, ym, x0, y0, xp, yp, c.p[i], w.psi, bg.decay.data(), bg.decay_p.data(), nj, w.a, w.b, w.c, w.rx, w.ry,
             w.ux, w.uy, w.vx, w.vy, w.r2, w.s2);
  const double residual = line_max(w.r2, w.s2, 1, nj);
  w.rx[2] -= w.a[2] * x0[1];
  w.ry[2] -= w.a[2] * y0[1];
  w.rx[nj - 1] -= w.c[nj - 1] * x0[nj];
  w.ry[nj - 1] -= w.c[nj - 1] * y0[nj];
  TridiagonalLU<6>{w.a, w.b, w.c, {w.rx, w.ry, w.ux, w.uy, w.vx, w.vy}}.solve_twisted(2, nj - 1);
  const double r1x = w.a[1] * x0[0] + w.b[1] * x0[1] + w.c[1] * w.rx[2] - w.rx[1];
  const double r1y = w.a[1] * y0[0] + w.b[1] * y0[1] + w.c[1] * w.ry[2] - w.ry[1];
  const double m11 = w.ux[1] - w.c[1] * w.ux[2], m12 = w.vx[1] - w.c[1] * w.vx[2];
  const double m21 = w.uy[1] - w.c[1] * w.uy[2], m22 = w.vy[1] - w.c[1] * w.vy[2];
  const double det = m11 * m22 - m12 * m21;
  const double limit = p_limit(bg, i);
  const double dp = std::clamp((-r1x * m22 + r1y * m12) / det, -0.1 * limit, 0.1 * limit);
  const double dq = std::clamp((-m11 * r1y + m21 * r1x) / det, -0.2, 0.2);
  for (int j = 2; j < nj; ++j) {
    x0[j] += omega * (w.rx[j] - dp * w.ux[j] - dq * w.vx[j] - x0[j]);
    y0[j] += omega * (w.ry[j] - dp * w.uy[j] - dq * w.vy[j] - y0[j]);
  }
  c.p[i] = std::clamp(c.p[i] + omega * dp, -limit, limit);
  c.q[i] = std::clamp(c.q[i] + omega * dq, -2.0 * kPsiLimit, 2.0 * kPsiLimit);
  return residual;
}

// Axis column i (0 or ni): x = 0; y from the mirror-symmetric equation
//   2 alpha (y(nb) - y) + gamma (y_etaeta + psi y_eta) = 0,
//   alpha = y_eta^2, gamma = x(nb)^2, nb the neighbouring column;
// solved like an interior line with q(i) the one control.
double axis_line(StructuredGrid& g, WallControl& c, const SolverBackground& bg, int i, double omega, bool modify,
                 Line& w, double* ry_out) {
  const int nj = g.nj;
  const int nb = i == 0 ? 1 : g.ni - 1;
  const double* xn = &g.x[g.at(nb, 0)];
  const double* yn = &g.y[g.at(nb, 0)];
  double* y0 = &g.y[g.at(i, 0)];
  for (int j = 1; j < nj; ++j) {
    const double ye = 0.5 * (y0[j + 1] - y0[j - 1]);
    const double al = ye * ye, ga = xn[j] * xn[j];
    const double psi = psi_at(bg, c, i, j);
    const double a = ga * (1.0 - 0.5 * psi), b = -2.0 * (al + ga), cc = ga * (1.0 + 0.5 * psi);
    const double ry = -2.0 * al * yn[j];
    const double R = a * y0[j - 1] + b * y0[j] + cc * y0[j + 1] - ry;
    w.r2[j] = R * R, w.s2[j] = b * b * std::min(al, ga);
    if (ry_out) ry_out[j] = R;
    w.a[j] = a, w.b[j] = b, w.c[j] = cc, w.ry[j] = ry;
    w.vy[j] = ga * bg.decay[j] * ye;
  }
  const double residual = line_max(w.r2, w.s2, 1, nj);
  if (!modify) return residual;
  w.ry[2] -= w.a[2] * y0[1];
  w.ry[nj - 1] -= w.c[nj - 1] * y0[nj];
  TridiagonalLU<2>{w.a, w.b, w.c, {w.ry, w.vy}}.solve_twisted(2, nj - 1);
  const double r1 = w.a[1] * y0[0] + w.b[1] * y0[1] + w.c[1] * w.ry[2] - w.ry[1];
  const double dq = std::clamp(-r1 / (w.vy[1] - w.c[1] * w.vy[2]), -0.2, 0.2);
  for (int j = 2; j < nj; ++j) y0[j] += omega * (w.ry[j] - dq * w.vy[j] - y0[j]);
  c.q[i] = std::clamp(c.q[i] + omega * dq, -2.0 * kPsiLimit, 2.0 * kPsiLimit);
  return residual;
}

// One xi line j (1 < j < nj) across all columns: x on 1..ni-1 (x = 0 on the
// axis), y on 0..ni with the mirror rows at the axis ends. The xi control
// term alpha phi x_xi stays explicit (phi may be large near the wall).
void xi_line(StructuredGrid& g, const WallControl& c, const SolverBackground& bg, int j, double omega, Line& w,
             Line& wy) {
  const int ni = g.ni;
  const std::size_t J = static_cast<std::size_t>(g.nj) + 1;
  for (int i = 0; i <= ni; ++i) {
    const std::size_t k = g.at(i, j);
    const double psi = psi_at(bg, c, i, j);
    if (i == 0 || i == ni) {
      const std::size_t kn = g.at(i == 0 ? 1 : ni - 1, j);
      const double ye = 0.5 * (g.y[k + 1] - g.y[k - 1]);
      const double al = ye * ye, ga = g.x[kn] * g.x[kn];
      // 2 al (y_nb - y) + ga (y(j+1) - 2 y + y(j-1)) + ga psi y_eta = 0
      wy.b[i] = -2.0 * (al + ga);
      wy.a[i] = i == ni ? 2.0 * al : 0.0;
      wy.c[i] = i == 0 ? 2.0 * al : 0.0;
      wy.ry[i] = -ga * (g.y[k + 1] + g.y[k - 1]) - ga * psi * ye;
      continue;
    }
    const double xe = 0.5 * (g.x[k + 1] - g.x[k - 1]), ye = 0.5 * (g.y[k + 1] - g.y[k - 1]);
    const double xx = 0.5 * (g.x[k + J] - g.x[k - J]), yx = 0.5 * (g.y[k + J] - g.y[k - J]);
    const double al = xe * xe + ye * ye, be = xx * xe + yx * ye, ga = xx * xx + yx * yx;
    const double xxe = 0.25 * (g.x[k + J + 1] - g.x[k + J - 1] - g.x[k - J + 1] + g.x[k - J - 1]);
    const double yxe = 0.25 * (g.y[k + J + 1] - g.y[k + J - 1] - g.y[k - J + 1] + g.y[k - J - 1]);
    const double phi = c.p[i] * bg.decay_p[j];
    w.a[i] = wy.a[i] = al;
    w.b[i] = wy.b[i] = -2.0 * (al + ga);
    w.c[i] = wy.c[i] = al;
    w.rx[i] = -ga * (g.x[k + 1] + g.x[k - 1]) - ga * psi * xe + 2.0 * be * xxe - al * phi * xx;
    wy.ry[i] = -ga * (g.y[k + 1] + g.y[k - 1]) - ga * psi * ye + 2.0 * be * yxe - al * phi * yx;
  }
  // x: columns 1..ni-1 with x = 0 at both axis ends (no boundary terms);
  // y: columns 0..ni with the axis rows; the two solved together.
  TridiagonalLU<1> sx{w.a, w.b, w.c, {w.rx}}, sy{wy.a, wy.b, wy.c, {wy.ry}};
  solve_twisted_pair(sx, 1, ni - 1, sy, 0, ni);
  for (int i = 0; i <= ni; ++i) {
    const std::size_t k = g.at(i, j);
    if (i > 0 && i < ni) g.x[k] += omega * (w.rx[i] - g.x[k]);
    g.y[k] += omega * (wy.ry[i] - g.y[k]);
  }
}

// Far-field vertices slide on the circle: each is the radial projection of
// its neighbour one row in, so the grid lines meet the far field at right
// angles wherever the body turns them. The axis ends stay put.
void slide_far_field(StructuredGrid& g) {
  const int ni = g.ni, nj = g.nj;
  const double centre = 0.5 * (g.Y(0, nj) + g.Y(ni, nj)), radius = 0.5 * (g.Y(0, nj) - g.Y(ni, nj));
  for (int i = 1; i < ni; ++i) {
    const double dx = g.X(i, nj - 1), dy = g.Y(i, nj - 1) - centre, len = length(dx, dy);
    if (!(len > 0) || !(dx > 0)) continue;
    g.X(i, nj) = radius * dx / len;
    g.Y(i, nj) = centre + radius * dy / len;
  }
}

// The first vertex off the wall at height d on the wall normal (the spacing
// and orthogonality conditions; held while the wall controls are solved for).
void place_first_row(StructuredGrid& g, const SolverBackground& bg, double d) {
  for (int i = 0; i <= g.ni; ++i) {
    if (i > 0 && i < g.ni) g.X(i, 1) = g.X(i, 0) - d * bg.ty[i];
    g.Y(i, 1) = g.Y(i, 0) + d * bg.tx[i];
  }
}

// Max over the wall of the first cell's height error |h - d| / d and (off
// the axis) tangential offset |s| / d: 0 to rounding with the first row held.
double wall_mismatch(const StructuredGrid& g, const SolverBackground& bg, double d) {
  double mismatch = 0.0;
  for (int i = 0; i <= g.ni; ++i) {
    const double ex = g.X(i, 1) - g.X(i, 0), ey = g.Y(i, 1) - g.Y(i, 0);
    const double h = -ex * bg.ty[i] + ey * bg.tx[i], s = ex * bg.tx[i] + ey * bg.ty[i];
    mismatch = worse(mismatch, std::abs(h - d) / d);
    if (i > 0 && i < g.ni) mismatch = worse(mismatch, std::abs(s) / d);
  }
  return mismatch;
}

// Newton linearisation of the grid equations at vertex (i, j), controls
// frozen: the 2 x 2 blocks (x, y equation) x (x, y unknown) of 9-point
// stencils and the derivatives by the column's controls, s[kJacobianSize]. alpha, beta and
// gamma depend on the neighbours, which adds (for the x equation, R_x =
// alpha D_xi + gamma D_eta - 2 beta x_xieta) D_xi d alpha + D_eta d gamma -
// 2 x_xieta d beta to the frozen-coefficient (Picard) stencil; for the smooth
// modes of a stretched grid these terms are the larger part.
void vertex_jacobian(const StructuredGrid& g, const WallControl& c, const SolverBackground& bg, int i, int j,
                     double* s) {
  auto X = [&](int a, int b) { return g.X(a, b); };
  auto Y = [&](int a, int b) { return g.Y(a, b); };
  const int ni = g.ni;
  std::fill(s, s + kJacobianSize, 0.0);
  double* sxx = s;
  double* sxy = s + 9;
  double* syx = s + 18;
  double* syy = s + 27;
  // stencil index (di + 1) * 3 + (dj + 1): W 1, E 7, S 3, N 5, C 4, SW 0, NW 2, SE 6, NE 8
  const double psi = psi_at(bg, c, i, j);
  if (i == 0 || i == ni) {
    const int nb = i == 0 ? 1 : ni - 1, e = i == 0 ? 7 : 1;
    const double ye = 0.5 * (Y(i, j + 1) - Y(i, j - 1));
    const double al = ye * ye, ga = X(nb, j) * X(nb, j);
    const double dyn = Y(i, j + 1) - 2.0 * Y(i, j) + Y(i, j - 1) + psi * ye;
    const double dya = Y(nb, j) - Y(i, j);
    syy[e] = 2.0 * al;
    syy[4] = -2.0 * (al + ga);
    syy[3] = ga * (1.0 - 0.5 * psi) - 2.0 * dya * ye;
    syy[5] = ga * (1.0 + 0.5 * psi) + 2.0 * dya * ye;
    syx[e] = 2.0 * X(nb, j) * dyn;
    if (bg.decay[j] >= kControlCutoff && std::abs(bg.psi_line[i] + c.q[i] * bg.decay[j]) < kPsiLimit)
      s[39] = ga * bg.decay[j] * ye;
    return;
  }
  const double xe = 0.5 * (X(i, j + 1) - X(i, j - 1)), ye = 0.5 * (Y(i, j + 1) - Y(i, j - 1));
  const double xx = 0.5 * (X(i + 1, j) - X(i - 1, j)), yx = 0.5 * (Y(i + 1, j) - Y(i - 1, j));
  const double al = xe * xe + ye * ye, be = xx * xe + yx * ye, ga = xx * xx + yx * yx;
  const double phi = c.p[i] * bg.decay_p[j];
  const double dxa = X(i + 1, j) + X(i - 1, j) - 2.0 * X(i, j) + phi * xx;
  const double dya = Y(i + 1, j) + Y(i - 1, j) - 2.0 * Y(i, j) + phi * yx;
  const double dxn = X(i, j + 1) + X(i, j - 1) - 2.0 * X(i, j) + psi * xe;
  const double dyn = Y(i, j + 1) + Y(i, j - 1) - 2.0 * Y(i, j) + psi * ye;
  const double cx = 0.25 * (X(i + 1, j + 1) - X(i + 1, j - 1) - X(i - 1, j + 1) + X(i - 1, j - 1));
  const double cy = 0.25 * (Y(i + 1, j + 1) - Y(i + 1, j - 1) - Y(i - 1, j + 1) + Y(i - 1, j - 1));
  for (double* t : {sxx, syy}) {
    t[1] = al * (1.0 - 0.5 * phi);
    t[7] = al * (1.0 + 0.5 * phi);
    t[3] = ga * (1.0 - 0.5 * psi);
    t[5] = ga * (1.0 + 0.5 * psi);
    t[4] = -2.0 * (al + ga);
    t[8] = t[0] = -0.5 * be;
    t[2] = t[6] = 0.5 * be;
  }
  // alpha depends on N and S, gamma on E and W, beta on all four: for the
  // unknown with eta and xi derivatives (own_e, own_x) of the equation with
  // the differences (d_xi, d_eta) and cross derivative cc.
  auto add = [](double* t, double d_xi, double d_eta, double cc, double own_e, double own_x) {
    t[5] += d_xi * own_e - cc * own_x;
    t[3] -= d_xi * own_e - cc * own_x;
    t[7] += d_eta * own_x - cc * own_e;
    t[1] -= d_eta * own_x - cc * own_e;
  };
  add(sxx, dxa, dxn, cx, xe, xx);
  add(sxy, dxa, dxn, cx, ye, yx);
  add(syx, dya, dyn, cy, xe, xx);
  add(syy, dya, dyn, cy, ye, yx);
  // The controls: phi = p exp(-a j), psi = psi_line + q exp(-b j) (unless clamped).
  if (bg.decay_p[j] >= kControlCutoff) s[36] = al * bg.decay_p[j] * xx, s[37] = al * bg.decay_p[j] * yx;
  if (bg.decay[j] >= kControlCutoff && std::abs(bg.psi_line[i] + c.q[i] * bg.decay[j]) < kPsiLimit)
    s[38] = ga * bg.decay[j] * xe, s[39] = ga * bg.decay[j] * ye;
}

// The far-field vertices follow row nj - 1 by radial projection onto the
// circle, e(i, nj) = (R / rho) (I - n n^T) e(i, nj - 1) (n the unit radius
// through (i, nj - 1), rho its distance from the centre; the axis ends are
// held): folds the far-field neighbours of a row nj - 1 stencil into row nj - 1.
void fold_far_field(const StructuredGrid& g, int i, double* s) {
  const int ni = g.ni, nj = g.nj;
  const double centre = 0.5 * (g.Y(0, nj) + g.Y(ni, nj)), radius = 0.5 * (g.Y(0, nj) - g.Y(ni, nj));
  for (int di = -1; di <= 1; ++di) {
    const int col = i + di;
    if (col < 0 || col > ni) continue;
    double m[4] = {0.0, 0.0, 0.0, 0.0};
    if (col > 0 && col < ni) {
      const double dx = g.X(col, nj - 1), dy = g.Y(col, nj - 1) - centre, rho = length(dx, dy);
      const double nx = dx / rho, ny = dy / rho, f = radius / rho;
      m[0] = f * (1.0 - nx * nx), m[1] = -f * nx * ny, m[2] = m[1], m[3] = f * (1.0 - ny * ny);
    }
    for (int ce = 0; ce < 2; ++ce) {
      double* sx = &s[(ce * 2 + 0) * 9 + (di + 1) * 3];
      double* sy = &s[(ce * 2 + 1) * 9 + (di + 1) * 3];
      sx[1] += sx[2] * m[0] + sy[2] * m[2];
      sy[1] += sx[2] * m[1] + sy[2] * m[3];
      sx[2] = sy[2] = 0.0;
    }
  }
}

}  // namespace

void EllipticSolver::make_background(const StructuredGrid& g, const SolverOptions& o) {
  const int ni = g.ni, nj = g.nj;
  SolverBackground& b = bg_;
  b.psi_line.assign(ni + 1, 0.0);
  b.tx.assign(ni + 1, 0.0);
  b.ty.assign(ni + 1, 0.0);
  b.aspect.assign(ni + 1, 0.0);
  if (static_cast<int>(log_ratio_.size()) != ni + 1) log_ratio_.assign(ni + 1, NAN);
  const double centre = 0.5 * (g.Y(0, nj) + g.Y(ni, nj)), radius = 0.5 * (g.Y(0, nj) - g.Y(ni, nj));
  for (int i = 0; i <= ni; ++i) {
    // Wall tangent x_xi; on the axis by the mirror condition x(-1) = -x(1).
    double xx, yx;
    if (i == 0) {
      xx = g.X(1, 0), yx = 0.0;
    } else if (i == ni) {
      xx = -g.X(ni - 1, 0), yx = 0.0;
    } else {
      xx = 0.5 * (g.X(i + 1, 0) - g.X(i - 1, 0)), yx = 0.5 * (g.Y(i + 1, 0) - g.Y(i - 1, 0));
    }
    const double len = length(xx, yx);
    if (!(len > 0)) throw std::invalid_argument("elliptic grid: coincident wall vertices at i = " + std::to_string(i));
    b.tx[i] = xx / len, b.ty[i] = yx / len;
    b.aspect[i] = len / o.first_cell;
    // Distance from the wall vertex to the far-field circle along its radius.
    const double reach = radius - length(g.X(i, 0), g.Y(i, 0) - centre);
    if (!(reach > 2.0 * o.first_cell))
      throw std::invalid_argument("elliptic grid: wall vertex " + std::to_string(i) +
                                  " is not well inside the far field");
    log_ratio_[i] = log_geometric_ratio(o.first_cell, reach, nj, log_ratio_[i]);
    b.psi_line[i] = -log_ratio_[i];
  }
  b.decay.resize(nj + 1);
  b.decay_p.resize(nj + 1);
  for (int j = 0; j <= nj; ++j) {
    b.decay[j] = std::exp(-o.decay * j);
    b.decay_p[j] = std::exp(-o.angle_decay * j);
  }
}

double EllipticSolver::measure(StructuredGrid& g, WallControl& c) {
  const int ni = g.ni;
  const std::size_t n = g.vertices();
  if (rx_.size() != n) rx_.assign(n, 0.0), ry_.assign(n, 0.0);  // rows 0 and nj, and x on the axis, stay 0
  Line w(line_, std::max(ni, g.nj) + 1, 12);
  double res = 0.0;
  for (int i = 0; i <= ni; ++i) {
    double* rx = &rx_[g.at(i, 0)];
    double* ry = &ry_[g.at(i, 0)];
    const double r = (i == 0 || i == ni) ? axis_line(g, c, bg_, i, 0.0, false, w, ry)
                                         : interior_line(g, c, bg_, i, 0.0, false, w, rx, ry);
    res = worse(res, r);
  }
  return res;
}

double EllipticSolver::sweep(StructuredGrid& g, WallControl& c, double omega, bool forward) {
  const int ni = g.ni, nj = g.nj;
  Line w(line_, std::max(ni, nj) + 1, 12), wy(line_y_, ni + 1, 5);
  double res = 0.0;
  for (int k = 0; k <= ni; ++k) {
    const int i = forward ? k : ni - k;
    const double r = (i == 0 || i == ni) ? axis_line(g, c, bg_, i, omega, true, w, nullptr)
                                         : interior_line(g, c, bg_, i, omega, true, w, nullptr, nullptr);
    res = worse(res, r);
  }
  for (int k = 2; k < nj; ++k) xi_line(g, c, bg_, forward ? k : nj + 1 - k, omega, w, wy);
  slide_far_field(g);
  return res;
}

bool EllipticSolver::coarse_is_stale(const StructuredGrid& g, const SolverOptions& o) const {
  if (!coarse_.ready() || static_cast<int>(coarse_wall_x_.size()) != g.ni + 1 || sweeps_since_build_ >= kRebuildSweeps)
    return true;
  const double centre = 0.5 * (g.Y(0, g.nj) + g.Y(g.ni, g.nj));
  const double shift = kRebuildWallShift * o.first_cell;
  for (int i = 0; i <= g.ni; ++i) {
    const double dx = g.X(i, 0) - coarse_wall_x_[i], dy = g.Y(i, 0) - centre - coarse_wall_y_[i];
    if (dx * dx + dy * dy > shift * shift) return true;
  }
  return false;
}

void EllipticSolver::build_coarse(const StructuredGrid& g, const WallControl& c) {
  const int ni = g.ni, nj = g.nj;
  jacobian_.assign(kJacobianSize * g.vertices(), 0.0);
  for (int i = 0; i <= ni; ++i)
    for (int j = 1; j < nj; ++j) {
      double* s = &jacobian_[kJacobianSize * g.at(i, j)];
      vertex_jacobian(g, c, bg_, i, j, s);
      if (j == nj - 1) fold_far_field(g, i, s);
    }
  // About 12 x 10 coarse cells whatever the grid, and coarse columns three
  // times closer where the wall intervals are shorter than a quarter of the
  // median one (the skirt edge of a thin shell, where the grid lines fan out
  // and the error varies on the scale of the fine cells).
  const int si = std::max(2, static_cast<int>(std::lround(ni / 12.0)));
  const int sj = std::max(2, static_cast<int>(std::lround(nj / 10.0)));
  std::vector<double> weight(ni), sorted(ni);
  for (int i = 0; i < ni; ++i) sorted[i] = weight[i] = length(g.X(i + 1, 0) - g.X(i, 0), g.Y(i + 1, 0) - g.Y(i, 0));
  std::nth_element(sorted.begin(), sorted.begin() + ni / 2, sorted.end());
  const double fine_interval = 0.25 * sorted[ni / 2];
  for (double& w : weight) w = w < fine_interval ? 3.0 : 1.0;
  coarse_.build(g, jacobian_, CoarseLines::columns(weight, si), CoarseLines::rows(nj, sj));
  std::vector<double>().swap(jacobian_);  // not kept: a grid's copies (checkpoints) need only the factors
  const double centre = 0.5 * (g.Y(0, nj) + g.Y(ni, nj));
  coarse_wall_x_.resize(ni + 1), coarse_wall_y_.resize(ni + 1);
  for (int i = 0; i <= ni; ++i) coarse_wall_x_[i] = g.X(i, 0), coarse_wall_y_[i] = g.Y(i, 0) - centre;
  sweeps_since_build_ = 0;
  ++coarse_builds_;
}

SolveReport EllipticSolver::solve(StructuredGrid& g, WallControl& c, const SolverOptions& o, int max_iterations) {
  const int ni = g.ni, nj = g.nj;
  if (ni < 3 || nj < 3) throw std::invalid_argument("elliptic grid: needs at least 3 x 3 cells");
  if (static_cast<int>(c.p.size()) != ni + 1 || static_cast<int>(c.q.size()) != ni + 1) c.reset(ni);
  make_background(g, o);
  place_first_row(g, bg_, o.first_cell);
  const double tol = o.tolerance;
  SolveReport r;
  r.wall_mismatch = wall_mismatch(g, bg_, o.first_cell);
  // Each measure: the local residual, the wall conditions and the coarse-grid
  // correction. The grid is accepted as measured, or it gets the correction
  // (within the trust region) and a sweep; a correction of a grid whose local
  // residual already passes is measured again first (it may be all that was
  // missing). Measured when the sweep's residual is within kCheckFactor, and
  // every kCoarsePeriod sweeps before that.
  bool measure_now = true, corrected_unswept = false;
  for (;;) {
    if (measure_now) {
      r.residual = measure(g, c);
      if (!std::isfinite(r.residual)) break;
      if (coarse_is_stale(g, o)) build_coarse(g, c);
      r.smooth_error = coarse_.solve(rx_, ry_);
      const bool local = r.residual <= tol && r.wall_mismatch <= tol;
      if (local && r.smooth_error <= tol) {
        r.converged = true;
        break;
      }
      coarse_.add_to(g, c.p, c.q, std::min(1.0, kCoarseTrust / r.smooth_error));
      slide_far_field(g);
      if (local && !corrected_unswept) {
        corrected_unswept = true;
        continue;
      }
    }
    if (r.iterations >= max_iterations) break;
    const double lagged = sweep(g, c, o.relaxation, r.iterations % 2 == 0);
    ++sweeps_since_build_;
    r.iterations += 1;
    corrected_unswept = false;
    if (!std::isfinite(lagged)) {
      r.residual = lagged;
      break;
    }
    measure_now = lagged <= kCheckFactor * tol || r.iterations % kCoarsePeriod == 0;
    r.residual = lagged;
  }
  return r;
}

SolveReport solve_elliptic(StructuredGrid& g, WallControl& c, const SolverOptions& o, int max_iterations) {
  EllipticSolver solver;
  return solver.solve(g, c, o, max_iterations);
}

}  // namespace cosim::grid
