// Geometric multigrid V-cycle and preconditioned CG, see multigrid.hpp.
#include "cosim/flow/multigrid.hpp"

#include "cosim/common/reduction.hpp"
#include "cosim/common/threads.hpp"
#include "cosim/common/tridiagonal.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace cosim::flow {

// The loops below marked `omp for` are shared out among the threads of the
// V-cycle's parallel region (precondition()) or of the CG's (solve_cg());
// called outside one they run serially. Each iteration writes its own cells
// and sums in the serial order, so a V-cycle's result does not depend on the
// number of threads; only the CG's dot products (dot()) sum in another order
// on more than one thread.

// Only the linked cells: the others' terms stay the zero set_links gave them.
void Multigrid::Level::gather_links(const std::vector<double>& x) {
  const int n = static_cast<int>(linked_cells.size());
#pragma omp for schedule(static)
  for (int k = 0; k < n; ++k) {
    const int c = linked_cells[k];
    double s = 0.0;
    for (int l = link_start[c]; l < link_start[c + 1]; ++l) s += link_k[l] * x[link_cell[l]];
    link_rhs[c] = s;
  }
}

// Lines colour, colour + 2, ... of `count`: interior ones in groups of
// eight, four or two (as many as are left, largest first), the end lines (one
// neighbour only) and a last odd line alone. The lines of one colour are
// independent, so the groups are shared out among the threads.
static std::vector<Multigrid::LineGroup> colour_items(int count, int colour) {
  std::vector<Multigrid::LineGroup> items;
  int k = colour;
  while (k < count) {
    int size = 0;
    while (size < Multigrid::kGroupLines && k > 0 && k + 2 * size < count - 1) ++size;
    int group = 1;
    while (2 * group <= size) group *= 2;
    items.push_back({k, group});
    k += 2 * group;
  }
  return items;
}

double Multigrid::Level::link_diag(int c) const {
  double d = 0;
  if (has_links())
    for (int l = link_start[c]; l < link_start[c + 1]; ++l) d += link_k[l];
  return d;
}

// Links merged per cell pair, stored both ways by cell: a cell's partners in
// the order they first appear in `links`, each sum in the order of `links`.
// Rebuilt for every operator, in the level's own storage (no allocation once
// it has held as many links).
void Multigrid::set_links(Level& L, const std::vector<PressureLink>& links) {
  const int n = L.ni * L.nj;
  L.link_start.assign(n + 1, 0), L.link_cell.clear(), L.link_k.clear(), L.link_rhs.clear(), L.linked_cells.clear();
  // Both ends of every link, counted per cell, then placed in link order (a
  // counting sort keeps the order of `links` within each cell).
  for (const PressureLink& l : links)
    if (l.a != l.b) ++L.link_start[l.a + 1], ++L.link_start[l.b + 1];
  for (int c = 0; c < n; ++c) L.link_start[c + 1] += L.link_start[c];
  const int ends = L.link_start[n];
  if (ends == 0) return;
  L.link_cell.resize(ends), L.link_k.resize(ends);
  std::vector<int>& next = L.link_fill;
  next.assign(L.link_start.begin(), L.link_start.end() - 1);
  for (const PressureLink& l : links) {
    if (l.a == l.b) continue;
    L.link_cell[next[l.a]] = l.b, L.link_k[next[l.a]++] = l.coefficient;
    L.link_cell[next[l.b]] = l.a, L.link_k[next[l.b]++] = l.coefficient;
  }
  // Merge the repeated partners of each cell onto their first appearance, in place.
  int out = 0;
  for (int c = 0; c < n; ++c) {
    const int begin = L.link_start[c], end = L.link_start[c + 1], first = out;
    for (int l = begin; l < end; ++l) {
      int m = first;
      while (m < out && L.link_cell[m] != L.link_cell[l]) ++m;
      if (m < out) {
        L.link_k[m] += L.link_k[l];
      } else {
        L.link_cell[out] = L.link_cell[l], L.link_k[out] = L.link_k[l];
        ++out;
      }
    }
    L.link_start[c] = first;
    if (out > first) L.linked_cells.push_back(c);
  }
  L.link_start[n] = out;
  L.link_cell.resize(out), L.link_k.resize(out);
  L.link_rhs.assign(n, 0.0);
}

// Only the linked cells (the others have no terms).
void Multigrid::add_links(const Level& L, const std::vector<double>& x, std::vector<double>& y) {
  if (!L.has_links()) return;
  const int n = static_cast<int>(L.linked_cells.size());
#pragma omp for schedule(static)
  for (int k = 0; k < n; ++k) {
    const int c = L.linked_cells[k];
    for (int l = L.link_start[c]; l < L.link_start[c + 1]; ++l) y[c] -= L.link_k[l] * x[L.link_cell[l]];
  }
}

// The CG operator: level 0 and, when the levels do not carry them, the links.
void Multigrid::apply_operator(const std::vector<double>& x, std::vector<double>& y) const {
  y.resize(x.size());
  const int threads = compute_threads();
  run_parallel(threads, [&] {
    apply(0, x, y);
    if (!links_in_levels_ && operator_links_.has_links()) {
      const int n = static_cast<int>(x.size());
#pragma omp for schedule(static)
      for (int c = 0; c < n; ++c) y[c] += operator_links_.link_diag(c) * x[c];
      add_links(operator_links_, x, y);
    }
  });
}

void Multigrid::set_operator(const FvMesh& m, const std::vector<PressureLink>& links, bool links_in_preconditioner) {
  bool same = !levels_.empty() && levels_[0].ni == m.ni && levels_[0].nj == m.nj;
  if (!same) levels_.assign(1, Level{});
  Level& L = levels_[0];
  L.ni = m.ni, L.nj = m.nj;
  const int nc = m.cells();
  L.axi.assign((m.ni + 1) * m.nj, 0.0), L.aeta.assign(m.ni * (m.nj + 1), 0.0), L.diag.assign(nc, 0.0);
  for (int f = 0; f < m.faces(); ++f) {
    int a = m.minus[f], b = m.plus[f];
    if (a < 0 || b < 0) continue;
    double c = m.normal_coeff[f];
    if (f < m.nxi()) L.axi[f] = c;
    else
      L.aeta[f - m.nxi()] = c;
    L.diag[a] += c, L.diag[b] += c;
  }
  L.diag[nc - 1] *= 2;  // the same level tie as the IC path
  operator_links_.ni = m.ni, operator_links_.nj = m.nj;
  set_links(operator_links_, links);
  links_in_levels_ = links_in_preconditioner;
  set_links(L, links_in_preconditioner ? links : std::vector<PressureLink>{});
  if (L.has_links())
    for (int c = 0; c < nc; ++c) L.diag[c] += L.link_diag(c);
  build_hierarchy();
}

// The coarse levels are rebuilt for every operator in the storage of the last
// hierarchy (the same sizes every time on one grid: no allocation).
void Multigrid::build_hierarchy() {
  std::size_t depth = 1;
  for (;; ++depth) {
    const Level& last = levels_[depth - 1];
    if (last.ni * last.nj <= 256 || last.ni < 4 || last.nj < 4) break;
    if (levels_.size() <= depth) levels_.emplace_back();
    const Level& F = levels_[depth - 1];
    Level& C = levels_[depth];
    C.ni = (F.ni + 1) / 2, C.nj = (F.nj + 1) / 2;
    C.axi.assign((C.ni + 1) * C.nj, 0.0), C.aeta.assign(C.ni * (C.nj + 1), 0.0), C.diag.assign(C.ni * C.nj, 0.0);
    for (int I = 1; I < C.ni; ++I)
      for (int J = 0; J < C.nj; ++J)
        for (int j = 2 * J; j < std::min(2 * J + 2, F.nj); ++j) C.axi[I * C.nj + J] += 0.5 * F.axi[2 * I * F.nj + j];
    for (int I = 0; I < C.ni; ++I)
      for (int J = 1; J < C.nj; ++J)
        for (int i = 2 * I; i < std::min(2 * I + 2, F.ni); ++i)
          C.aeta[I * (C.nj + 1) + J] += 0.5 * F.aeta[i * (F.nj + 1) + 2 * J];
    for (int I = 0; I < C.ni; ++I)
      for (int J = 0; J < C.nj; ++J)
        C.diag[I * C.nj + J] = C.axi[I * C.nj + J] + C.axi[(I + 1) * C.nj + J] + C.aeta[I * (C.nj + 1) + J] +
                               C.aeta[I * (C.nj + 1) + J + 1];
    // Carry the level tie: half the fine cell's extra diagonal.
    const int fl = F.ni * F.nj - 1;
    double fine_faces = F.axi[(F.ni - 1) * F.nj + F.nj - 1] + F.axi[F.ni * F.nj + F.nj - 1] +
                        F.aeta[(F.ni - 1) * (F.nj + 1) + F.nj - 1] + F.aeta[(F.ni - 1) * (F.nj + 1) + F.nj];
    C.diag.back() += 0.5 * (F.diag[fl] - F.link_diag(fl) - fine_faces);
    if (F.has_links()) {  // each fine link onto its cells' parents
      std::vector<PressureLink> coarse;
      for (int c = 0; c < F.ni * F.nj; ++c)
        for (int l = F.link_start[c]; l < F.link_start[c + 1]; ++l) {
          const int other = F.link_cell[l];
          if (other < c) continue;  // each link once
          const int a = (c / F.nj / 2) * C.nj + (c % F.nj) / 2, b = (other / F.nj / 2) * C.nj + (other % F.nj) / 2;
          coarse.push_back({a, b, F.link_k[l]});
        }
      set_links(C, coarse);
      for (int c = 0; c < C.ni * C.nj; ++c) C.diag[c] += C.link_diag(c);
    } else {
      set_links(C, {});
    }
  }
  levels_.resize(depth);
  for (std::size_t k = 0; k < levels_.size(); ++k) {
    Level& L = levels_[k];
    int n = L.ni * L.nj;
    L.x.assign(n, 0), L.b.assign(n, 0), L.r.assign(n, 0);
    factor_lines(L);
    for (int colour = 0; colour < 2; ++colour) L.eta_items[colour] = colour_items(L.ni, colour);
    if (k + 1 < levels_.size()) {  // the nearer neighbour of each fine line's parent (mirrored at the ends)
      const Level& C = levels_[k + 1];
      L.near_i.resize(L.ni), L.near_j.resize(L.nj);
      for (int i = 0; i < L.ni; ++i) L.near_i[i] = std::clamp(i / 2 + (i % 2 == 0 ? -1 : 1), 0, C.ni - 1);
      for (int j = 0; j < L.nj; ++j) L.near_j[j] = std::clamp(j / 2 + (j % 2 == 0 ? -1 : 1), 0, C.nj - 1);
    }
  }
  const Level& C = levels_.back();
  const int n = C.ni * C.nj;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < C.ni; ++i)
    for (int j = 0; j < C.nj; ++j) {
      int c = i * C.nj + j;
      A(c, c) = C.diag[c];
      if (i > 0) A(c, c - C.nj) = -C.axi[i * C.nj + j];
      if (i < C.ni - 1) A(c, c + C.nj) = -C.axi[(i + 1) * C.nj + j];
      if (j > 0) A(c, c - 1) = -C.aeta[i * (C.nj + 1) + j];
      if (j < C.nj - 1) A(c, c + 1) = -C.aeta[i * (C.nj + 1) + j + 1];
      if (C.has_links())
        for (int l = C.link_start[c]; l < C.link_start[c + 1]; ++l) A(c, C.link_cell[l]) -= C.link_k[l];
    }
  coarsest_.compute(A);
}

void Multigrid::apply(int level, const std::vector<double>& x, std::vector<double>& y) const {
  const Level& L = levels_[level];
  const int ni = L.ni, nj = L.nj;
  // Row by row, the neighbours' terms in the order W, E, S, N for every cell
  // (y has the level's size: the callers size it outside the parallel region).
#pragma omp for schedule(static)
  for (int i = 0; i < ni; ++i) {
    const int o = i * nj;
    const double* xc = x.data() + o;
    const double* d = L.diag.data() + o;
    const double* a_west = L.axi.data() + o;
    const double* a_east = L.axi.data() + o + nj;
    const double* a_eta = L.aeta.data() + i * (nj + 1);
    const double* west = i > 0 ? xc - nj : nullptr;
    const double* east = i < ni - 1 ? xc + nj : nullptr;
    double* yc = y.data() + o;
    for (int j = 0; j < nj; ++j) {
      double s = d[j] * xc[j];
      if (west) s -= a_west[j] * west[j];
      if (east) s -= a_east[j] * east[j];
      if (j > 0) s -= a_eta[j] * xc[j - 1];
      if (j < nj - 1) s -= a_eta[j + 1] * xc[j + 1];
      yc[j] = s;
    }
  }
  add_links(L, x, y);
}

// Thomas factors of the line systems diag x_k - lower_k x_(k-1) - upper_k x_(k+1)
// (the ratio form of cosim/common/tridiagonal.hpp): the operator is fixed for a whole pressure solve, so the
// elimination chain is factored once per operator and every smoothing sweep
// only multiplies and adds.
void Multigrid::factor_lines(Level& L) {
  const int ni = L.ni, nj = L.nj, n = ni * nj;
  // Every entry is written below (every row of every line).
  L.j_inv.resize(n), L.j_low.resize(n), L.j_ratio.resize(n);
  L.i_inv.resize(n), L.i_low.resize(n), L.i_ratio.resize(n);
  // eta lines: line i's cells i * nj + 0..nj-1, coupled through its eta faces
  // i * (nj + 1) + 1..nj-1; its end faces 0 and nj are boundary faces, whose
  // coefficients are zero on every level. Two lines are factored together.
  auto eta_line = [&](int i) -> RatioFactors {
    const double* faces = L.aeta.data() + i * (nj + 1);
    const int o = i * nj;
    return {faces, L.diag.data() + o, faces + 1, &L.j_inv[o], &L.j_low[o], &L.j_ratio[o]};
  };
  int line = 0;
  for (; line + 1 < ni; line += 2) factor_ratio<2>(nj, {eta_line(line), eta_line(line + 1)});
  if (line < ni) factor_ratio<1>(nj, {eta_line(line)});
  // xi lines: all of them row by row (each row one vector loop), their
  // factors in the cells' order i * nj + j; each line's arithmetic is
  // factor_ratio's (identical factors).
  for (int i = 0; i < ni; ++i) {
    const double* west = L.axi.data() + i * nj;
    const double* east = west + nj;
    const int o = i * nj;
    for (int j = 0; j < nj; ++j) {
      const double lower = i > 0 ? west[j] : 0.0, upper = i < ni - 1 ? east[j] : 0.0;
      const double pivot = ratio_pivot(lower, L.diag[o + j], i > 0 ? L.i_ratio[o - nj + j] : 0.0);
      L.i_inv[o + j] = 1.0 / pivot;
      L.i_low[o + j] = lower * L.i_inv[o + j];
      L.i_ratio[o + j] = upper / pivot;
    }
  }
}

// Line Gauss-Seidel on eta line i: the xi neighbours (lines i -+ 1) are the
// latest iterate, the line itself is solved exactly, in place. Any line,
// including the end lines with one neighbour; interior lines of one colour go
// in groups (line_j_group).
void Multigrid::line_j(Level& L, int i) {
  const int nj = L.nj, ni = L.ni, o = i * nj;
  double* x = L.x.data() + o;
  const double* b = L.b.data() + o;
  const double* west = i > 0 ? x - nj : nullptr;
  const double* east = i < ni - 1 ? x + nj : nullptr;
  const double* a_west = L.axi.data() + o;
  const double* a_east = L.axi.data() + o + nj;
  const double *inv = &L.j_inv[o], *low = &L.j_low[o], *ratio = &L.j_ratio[o];
  const double* links = L.has_links() ? L.link_rhs.data() + o : nullptr;
  double y = 0;
  for (int j = 0; j < nj; ++j) {
    double s = b[j];
    if (west) s += a_west[j] * west[j];
    if (east) s += a_east[j] * east[j];
    if (links) s += links[j];
    x[j] = y = factored_forward(s, inv[j], low[j], y);
  }
  for (int j = nj - 2; j >= 0; --j) x[j] = ratio_back(x[j], ratio[j], x[j + 1]);
}

// K interior eta lines of the same colour (0 < i < ni - 1) swept together.
// Each line's right-hand sides go first into its own x, one vector loop per
// line (its xi neighbours are the other colour); then the K elimination
// chains run side by side, overlapping instead of waiting on each other.
// Each line's arithmetic is line_j's (identical results). An eta line's cells,
// its xi faces and its factors share the index i * nj + j.
template <int K>
void Multigrid::line_j_group(Level& L, int first) {
  const int nj = L.nj;
  double* x = L.x.data();
  const double *inv = L.j_inv.data(), *low = L.j_low.data(), *ratio = L.j_ratio.data();
  int o[K];
  for (int k = 0; k < K; ++k) o[k] = (first + 2 * k) * nj;
  for (int k = 0; k < K; ++k) {
    double* xc = x + o[k];
    const double *b = L.b.data() + o[k], *west = L.axi.data() + o[k], *east = west + nj;
    if (L.has_links()) {
      const double* links = L.link_rhs.data() + o[k];
#pragma omp simd
      for (int j = 0; j < nj; ++j) xc[j] = b[j] + west[j] * xc[j - nj] + east[j] * xc[j + nj] + links[j];
    } else {
#pragma omp simd
      for (int j = 0; j < nj; ++j) xc[j] = b[j] + west[j] * xc[j - nj] + east[j] * xc[j + nj];
    }
  }
  double y[K] = {};
  for (int j = 0; j < nj; ++j)
    for (int k = 0; k < K; ++k) {
      const int c = o[k] + j;
      x[c] = y[k] = factored_forward(x[c], inv[c], low[c], y[k]);
    }
  for (int j = nj - 2; j >= 0; --j)
    for (int k = 0; k < K; ++k) {
      const int c = o[k] + j;
      x[c] = ratio_back(x[c], ratio[c], x[c + 1]);
    }
}

// The same on xi line j (stride nj in the cell numbering; its factors are
// in the cells' order too).
void Multigrid::line_i(Level& L, int j) {
  const int nj = L.nj, ni = L.ni;
  double* x = L.x.data();
  const double* b = L.b.data();
  const double *inv = L.i_inv.data(), *low = L.i_low.data(), *ratio = L.i_ratio.data();
  const bool south = j > 0, north = j < nj - 1;
  const double* links = L.has_links() ? L.link_rhs.data() : nullptr;
  double y = 0;
  for (int i = 0; i < ni; ++i) {
    int c = i * nj + j;
    double s = b[c];
    if (south) s += L.aeta[i * (nj + 1) + j] * x[c - 1];
    if (north) s += L.aeta[i * (nj + 1) + j + 1] * x[c + 1];
    if (links) s += links[c];
    x[c] = y = factored_forward(s, inv[c], low[c], y);
  }
  for (int i = ni - 2; i >= 0; --i) x[i * nj + j] = ratio_back(x[i * nj + j], ratio[i * nj + j], x[(i + 1) * nj + j]);
}

// The interior xi lines first, first + 2, ..., last of one colour (0 < j <
// nj - 1) swept together row by row. A row's cells of these lines are
// independent (their eta neighbours are the other colour), so each row is
// one vector loop, and the eliminations run down the rows side by side.
// Each cell's arithmetic is line_i's (identical results). Cell (i, j) is
// i * nj + j, its eta faces i * (nj + 1) + j and + 1.
template <bool Links>
static void xi_rows(Multigrid::Level& L, int first, int last) {
  const int ni = L.ni, nj = L.nj, count = (last - first) / 2 + 1;
  double* x = L.x.data();
  for (int i = 0; i < ni; ++i) {
    const int o = i * nj + first;
    double* xc = x + o;
    const double *b = L.b.data() + o, *a = L.aeta.data() + i * (nj + 1) + first;
    const double *inv = L.i_inv.data() + o, *low = L.i_low.data() + o;
    const double* links = Links ? L.link_rhs.data() + o : nullptr;
    // The elimination's value of row i - 1 (none in the first row).
    auto row = [&](auto y_before) {
#pragma omp simd
      for (int m = 0; m < count; ++m) {
        const int j = 2 * m;
        double s = b[j] + a[j] * xc[j - 1] + a[j + 1] * xc[j + 1];
        if constexpr (Links) s += links[j];
        xc[j] = factored_forward(s, inv[j], low[j], y_before(j));
      }
    };
    const double* y = xc - nj;
    if (i == 0) row([](int) { return 0.0; });
    else
      row([y](int j) { return y[j]; });
  }
  for (int i = ni - 2; i >= 0; --i) {
    const int o = i * nj + first;
    double* xc = x + o;
    const double* ratio = L.i_ratio.data() + o;
#pragma omp simd
    for (int m = 0; m < count; ++m) {
      const int j = 2 * m;
      xc[j] = ratio_back(xc[j], ratio[j], xc[j + nj]);
    }
  }
}

// xi lines first, first + 2, ..., last of one colour: the end lines (one eta
// neighbour) alone, the interior ones together.
void Multigrid::xi_block(Level& L, int first, int last) {
  if (first == 0) line_i(L, 0), first += 2;
  if (last == L.nj - 1) line_i(L, last), last -= 2;
  if (first > last) return;
  if (L.has_links()) xi_rows<true>(L, first, last);
  else
    xi_rows<false>(L, first, last);
}

// The eta lines of one colour, its groups shared out among the threads.
// With links, their terms are gathered first from the iterate before the
// colour, so that the lines of the colour stay independent.
void Multigrid::eta_lines(Level& L, int colour) {
  if (L.has_links()) L.gather_links(L.x);
  const std::vector<LineGroup>& groups = L.eta_items[colour];
  const int n_groups = static_cast<int>(groups.size());
#pragma omp for schedule(static)
  for (int n = 0; n < n_groups; ++n) {
    const LineGroup& g = groups[n];
    switch (g.lines) {
      case 8:
        line_j_group<8>(L, g.first);
        break;
      case 4:
        line_j_group<4>(L, g.first);
        break;
      case 2:
        line_j_group<2>(L, g.first);
        break;
      default:
        line_j(L, g.first);
    }
  }
}

// The lines of one colour in as many contiguous blocks as there are threads.
void Multigrid::xi_lines(Level& L, int colour) {
  if (L.has_links()) L.gather_links(L.x);
  const int count = (L.nj - colour + 1) / 2, parts = omp_get_num_threads();
#pragma omp for schedule(static)
  for (int p = 0; p < parts; ++p) {
    const int begin = count * p / parts, end = count * (p + 1) / parts;
    if (begin < end) xi_block(L, colour + 2 * begin, colour + 2 * (end - 1));
  }
}

// Zebra line Gauss-Seidel: eta lines (even, odd colour), then xi lines; the
// post-smoother runs the same blocks in reverse order, which keeps the V-cycle
// symmetric.
void Multigrid::smooth(int level, bool forward) {
  Level& L = levels_[level];
  if (forward) {
    eta_lines(L, 0), eta_lines(L, 1);
    xi_lines(L, 0), xi_lines(L, 1);
  } else {
    xi_lines(L, 1), xi_lines(L, 0);
    eta_lines(L, 1), eta_lines(L, 0);
  }
}

// Bilinear weights of fine cell (i, j): 9/16 on its parent (I, J), 3/16 on
// the parents (I2, J) and (I, J2) nearer to it, 1/16 on (I2, J2).
constexpr double w_parent = 9.0 / 16, w_side = 3.0 / 16, w_corner = 1.0 / 16;

// The terms of fine line r on coarse line b, whose parent line and/or nearer
// parent line b is. Each coarse cell sums its terms in the order of the fine
// cells j, and of a fine cell's terms as the scatter over the fine cells
// would (the parent's first): interior coarse cells J (0 < J < nj - 1) take
// cells 2J - 1 .. 2J + 2 in one vector loop, the end cells (mirrored
// neighbours) from the scatter itself.
template <bool Parent, bool Near>
static void restrict_interior(const double* r, int coarse_nj, double* b) {
#pragma omp simd
  for (int J = 1; J < coarse_nj - 1; ++J) {
    const double* f = r + 2 * J;
    double s = b[J];
    if constexpr (Parent) s += w_side * f[-1];
    if constexpr (Near) s += w_corner * f[-1];
    if constexpr (Parent) s += w_parent * f[0];
    if constexpr (Near) s += w_side * f[0];
    if constexpr (Parent) s += w_parent * f[1];
    if constexpr (Near) s += w_side * f[1];
    if constexpr (Parent) s += w_side * f[2];
    if constexpr (Near) s += w_corner * f[2];
    b[J] = s;
  }
}

void Multigrid::restrict_line(const Level& F, const double* r, bool parent, bool near, int coarse_nj, double* b) {
  // The scatter's terms of fine cells j in [first, last) that fall on coarse cell `target`.
  auto scatter = [&](int first, int last, int target) {
    for (int j = first; j < last; ++j) {
      const int J = j / 2, J2 = F.near_j[j];
      if (J == target && parent) b[J] += w_parent * r[j];
      if (J == target && near) b[J] += w_side * r[j];
      if (J2 == target && parent) b[J2] += w_side * r[j];
      if (J2 == target && near) b[J2] += w_corner * r[j];
    }
  };
  const int last = coarse_nj - 1;
  scatter(0, std::min(F.nj, 3), 0);
  if (parent && near) restrict_interior<true, true>(r, coarse_nj, b);
  else if (parent)
    restrict_interior<true, false>(r, coarse_nj, b);
  else
    restrict_interior<false, true>(r, coarse_nj, b);
  scatter(std::max(0, 2 * last - 1), F.nj, last);
}

// The bilinear correction of fine line x from its parent coarse line and its
// nearer one: interior pairs of fine cells (2J, 2J + 1) in one vector loop,
// the end cells with their mirrored neighbours alone; each cell's sum is the
// same wherever it is taken.
// The correction of a fine cell whose parent is coarse cell J and whose nearer
// parent is J2, on the parent coarse line and the nearer one.
static inline double bilinear_correction(const double* x_parent, const double* x_near, int J, int J2) {
  double e = 0;
  e += w_parent * x_parent[J], e += w_side * x_near[J], e += w_side * x_parent[J2], e += w_corner * x_near[J2];
  return e;
}

void Multigrid::prolong_line(const Level& F, const double* x_parent, const double* x_near, int coarse_nj, double* x) {
  auto cell = [&](int j) { x[j] += bilinear_correction(x_parent, x_near, j / 2, F.near_j[j]); };
  cell(0), cell(1);
#pragma omp simd
  for (int J = 1; J < coarse_nj - 1; ++J) {
    x[2 * J] += bilinear_correction(x_parent, x_near, J, J - 1);
    x[2 * J + 1] += bilinear_correction(x_parent, x_near, J, J + 1);
  }
  for (int j = 2 * (coarse_nj - 1); j < F.nj; ++j) cell(j);
}

// Levels of fewer cells run on one thread (the others wait for it at the end
// of the `single`): their lines are too short to pay for the barriers after
// every colour. Its own one-thread region makes the loops below run serially.
constexpr int kThreadedCells = 2000;

void Multigrid::vcycle(int level) {
  Level& F = levels_[level];
  if (level > 0 && F.ni * F.nj < kThreadedCells && omp_get_num_threads() > 1) {
#pragma omp single
    {
#pragma omp parallel num_threads(1)
      vcycle(level);
    }
    return;
  }
  if (level + 1 == static_cast<int>(levels_.size())) {
#pragma omp single
    {
      Eigen::Map<const Eigen::VectorXd> b(F.b.data(), F.b.size());
      Eigen::Map<Eigen::VectorXd>(F.x.data(), F.x.size()) = coarsest_.solve(b);
    }
    return;
  }
  smooth(level, true);
  apply(level, F.x, F.r);
  const int n = static_cast<int>(F.r.size());
#pragma omp for schedule(static)
  for (int c = 0; c < n; ++c) F.r[c] = F.b[c] - F.r[c];
  Level& C = levels_[level + 1];
  // Restriction, the transpose of the prolongation (restrict_line): coarse
  // line I gathers from the fine lines whose parent or nearer parent it is,
  // in the order of the fine lines.
#pragma omp for schedule(static)
  for (int I = 0; I < C.ni; ++I) {
    double* b = C.b.data() + I * C.nj;
    std::fill(b, b + C.nj, 0.0);
    for (int i = std::max(0, 2 * I - 2); i <= std::min(F.ni - 1, 2 * I + 3); ++i) {
      const bool parent = i / 2 == I, near = F.near_i[i] == I;
      if (parent || near) restrict_line(F, F.r.data() + i * F.nj, parent, near, C.nj, b);
    }
  }
  const int nc = static_cast<int>(C.x.size());
#pragma omp for schedule(static)
  for (int c = 0; c < nc; ++c) C.x[c] = 0.0;
  vcycle(level + 1);
#pragma omp for schedule(static)
  for (int i = 0; i < F.ni; ++i)
    prolong_line(F, C.x.data() + (i / 2) * C.nj, C.x.data() + F.near_i[i] * C.nj, C.nj, F.x.data() + i * F.nj);
  smooth(level, false);
}

// One V-cycle in one parallel region: the loops of the levels share its threads.
void Multigrid::precondition(const std::vector<double>& r, std::vector<double>& z) {
  Level& L = levels_[0];
  const int n = static_cast<int>(r.size()), threads = compute_threads();
  z.resize(n);
  run_parallel(threads, [&] {
#pragma omp for schedule(static)
    for (int c = 0; c < n; ++c) L.b[c] = r[c], L.x[c] = 0.0;
    vcycle(0);
#pragma omp for schedule(static)
    for (int c = 0; c < n; ++c) z[c] = L.x[c];
  });
}

// p . q: on one thread dot_product's lanes (cosim/common/reduction.hpp); on
// more, fixed blocks summed in block order, so that the result does not
// depend on how many.
double Multigrid::dot(const std::vector<double>& p, const std::vector<double>& q) {
  const int n = static_cast<int>(p.size()), threads = compute_threads();
  if (threads == 1) return dot_product(p.data(), q.data(), p.size());
  constexpr int block = 1024;
  const int blocks = (n + block - 1) / block;
  dot_blocks_.resize(blocks);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int b = 0; b < blocks; ++b) {
    const int first = b * block, last = std::min(n, (b + 1) * block);
    dot_blocks_[b] = dot_product(p.data() + first, q.data() + first, static_cast<std::size_t>(last - first));
  }
  double s = 0;
  for (double v : dot_blocks_) s += v;
  return s;
}

PressureSolveReport Multigrid::solve_cg(const std::vector<double>& b, std::vector<double>& x, double reference,
                                        double tolerance, int max_iterations) {
  const std::size_t n = b.size();
  PressureSolveReport rep;
  if (!(reference > 0)) reference = std::max(std::sqrt(dot(b, b)), 1e-300);
  apply_operator(x, cg_r_);
  for (std::size_t k = 0; k < n; ++k) cg_r_[k] = b[k] - cg_r_[k];
  double target = tolerance * reference;
  double rnorm = std::sqrt(dot(cg_r_, cg_r_));
  int it = 0;
  if (rnorm > target) {
    precondition(cg_r_, cg_z_);
    cg_p_ = cg_z_;
    double rz = dot(cg_r_, cg_z_);
    for (it = 1; it <= max_iterations; ++it) {
      apply_operator(cg_p_, cg_q_);
      double alpha = rz / dot(cg_p_, cg_q_);
      for (std::size_t k = 0; k < n; ++k) x[k] += alpha * cg_p_[k], cg_r_[k] -= alpha * cg_q_[k];
      rnorm = std::sqrt(dot(cg_r_, cg_r_));
      if (rnorm <= target) break;
      precondition(cg_r_, cg_z_);
      double rz_new = dot(cg_r_, cg_z_);
      double beta = rz_new / rz;
      rz = rz_new;
      for (std::size_t k = 0; k < n; ++k) cg_p_[k] = cg_z_[k] + beta * cg_p_[k];
    }
    it = std::min(it, max_iterations);
  }
  // The residual check of every step: recomputed, not the recursive one.
  apply_operator(x, cg_q_);
  for (std::size_t k = 0; k < n; ++k) cg_q_[k] = b[k] - cg_q_[k];
  rep.iterations = it;
  rep.residual = std::sqrt(dot(cg_q_, cg_q_)) / reference;
  rep.converged = rep.residual <= 10 * tolerance;
  return rep;
}

}  // namespace cosim::flow
