// Full-field snapshots in fluid.h5 and an XDMF index beside it for ParaView.
//
//   /fields/NNNN/x, y   vertex coordinates [m], shape (ni+1, nj+1) (j fastest)
//   /fields/NNNN/u, v   velocity at the vertices [m/s] (cell values averaged by volume)
//   /fields/NNNN/p      pressure at the vertices [Pa]
//   attribute /fields/NNNN time [s]
// fluid.xdmf (rewritten after every snapshot) lists them as a temporal
// collection of 2DSMesh grids with X_Y geometry and node-centred attributes.
#pragma once

#include "cosim/common/recorder.hpp"
#include "cosim/flow/ale_solver.hpp"

#include <string>
#include <vector>

namespace cosim::flow {

class FieldWriter {
 public:
  // h5_file: the recorder's file; the XDMF file goes beside it with extension .xdmf.
  explicit FieldWriter(Recorder& recorder);
  void write(const AleFlowSolver& solver, double t);
  int count() const { return static_cast<int>(times_.size()); }
  // Restart: the snapshots' times (saved or loaded); on a load the snapshots
  // written after the checkpoint are removed and the index (of a grid of
  // ni x nj cells) rewritten.
  void archive(StateArchive& a, int ni, int nj);

 private:
  void write_xdmf(int ni, int nj) const;
  Recorder& recorder_;
  std::string h5_name_, xdmf_path_;
  std::vector<double> times_;
};

}  // namespace cosim::flow
