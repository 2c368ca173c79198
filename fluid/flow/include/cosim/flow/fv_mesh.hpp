// Finite-volume metrics of a structured quadrilateral grid, per radian of a
// one-radian wedge (axisymmetric) or per metre of depth (planar).
//
// Cells (i, j), i < ni, j < nj, index i * nj + j; vertices (i,j) (i+1,j)
// (i+1,j+1) (i,j+1) counter-clockwise (the cosim::grid convention, x = r).
// Faces in one array: xi faces (edge (i,j)-(i,j+1), between cells (i-1,j) and
// (i,j)) first, index i * nj + j, then eta faces (edge (i,j)-(i+1,j), between
// (i,j-1) and (i,j)), index nxi + i * (nj + 1) + j. Every face's area vector
// points from its `minus` cell to its `plus` cell (+i or +j); a boundary face
// has -1 on its outer side.
//
// Axisymmetric (Pappus): V = A r_centroid, S = L n r_midpoint. Then for every
// cell the outward sum of S is (A, 0) exactly (the divergence theorem applied
// to grad r), which we store as `wedge`: the radial area of the wedge's two
// side faces. A uniform pressure exerts sum p S - p wedge e_r = 0 on a cell.
// In planar geometry the same sum is (0, 0) and wedge = 0, so the two
// geometries share one code.
#pragma once

#include "cosim/grid/structured_grid.hpp"

#include <vector>

namespace cosim::flow {

using grid::Geometry;
using grid::StructuredGrid;

enum class Side { West = 0, East = 1, South = 2, North = 3, Interior = 4 };  // i = 0, i = ni, j = 0, j = nj

struct FvMesh {
  int ni = 0, nj = 0;
  Geometry geometry = Geometry::Axisymmetric;

  // Cells.
  std::vector<double> volume;  // [m^3/rad] or [m^2]
  std::vector<double> xc, yc;  // area centroid [m]
  std::vector<double> wedge;   // outward sum of S_x over the cell's faces [m^2/rad] (axisymmetric) or 0
  // Faces.
  std::vector<double> sx, sy;        // area vector [m^2/rad] or [m]
  std::vector<double> fx, fy;        // edge midpoint [m]
  std::vector<double> area;          // |S| [m^2/rad] or [m]
  std::vector<int> minus, plus;      // cells on the -S and +S side, -1 outside
  std::vector<double> plus_weight;   // linear interpolation weight of the plus cell (interior faces)
  std::vector<double> normal_coeff;  // |S|^2 / (S . d), d = centre-to-centre (interior) or centre-to-face (boundary)

  int cells() const { return ni * nj; }
  int nxi() const { return (ni + 1) * nj; }
  int faces() const { return nxi() + ni * (nj + 1); }
  int cell(int i, int j) const { return i * nj + j; }
  int xi_face(int i, int j) const { return i * nj + j; }
  int eta_face(int i, int j) const { return nxi() + i * (nj + 1) + j; }
  // The four faces of cell c in the order W, E, S, N, and their outward signs -1, +1, -1, +1.
  void cell_faces(int c, int f[4]) const {
    int i = c / nj, j = c % nj;
    f[0] = xi_face(i, j), f[1] = xi_face(i + 1, j), f[2] = eta_face(i, j), f[3] = eta_face(i, j + 1);
  }
  // The boundary side of a face and its position k along that side (j for W/E, i for S/N).
  Side side(int f, int* k = nullptr) const;
  // The face at position k of a boundary side.
  int boundary_face(Side s, int k) const;
  int side_faces(Side s) const { return (s == Side::West || s == Side::East) ? nj : ni; }
  // The interior cell of a boundary face.
  int inner_cell(int f) const { return minus[f] >= 0 ? minus[f] : plus[f]; }
};

// Its members for a state list (state_fields.hpp).
template <class Field>
void visit_state(FvMesh& m, Field&& field) {
  field("ni", m.ni), field("nj", m.nj), field("geometry", m.geometry);
  field("volume", m.volume), field("xc", m.xc), field("yc", m.yc), field("wedge", m.wedge);
  field("sx", m.sx), field("sy", m.sy), field("fx", m.fx), field("fy", m.fy), field("area", m.area);
  field("minus", m.minus), field("plus", m.plus), field("plus_weight", m.plus_weight);
  field("normal_coeff", m.normal_coeff);
}

// Builds all metrics of grid g.
FvMesh build_mesh(const StructuredGrid& g, Geometry geometry);
// Recomputes the geometric metrics of m for grid g of the same size (the moved
// grid of the next step), reusing m's storage and its face-cell connectivity.
void update_mesh(const StructuredGrid& g, FvMesh& m);

// Signed first moment about the axis (axisymmetric) or area (planar) of a polygon.
double polygon_volume(const double* x, const double* y, int n, Geometry geometry);

}  // namespace cosim::flow
