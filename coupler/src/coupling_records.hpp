// The records the coupling engine writes to each side's HDF5 file
// (docs/OUTPUT.md): the interface record (both files, one row per recorded
// window start) and the iteration record (implicit scheme).
#pragma once

#include "cosim/common/recorder.hpp"
#include "cosim/coupler/interface_state.hpp"

#include <vector>

namespace cosim {

// /time, /step, /dt and /interface/{x, y, u, v, dp, payload_*}.
class InterfaceRecord {
 public:
  InterfaceRecord(Recorder& r, std::size_t n);
  void append(long step, double t, double dt, const InterfaceState& s, const std::vector<double>& dp);

 private:
  Recorder& r_;
  Recorder::SeriesId time_, step_, dt_, x_, y_, u_, v_, dp_, py_, pv_, pf_;
};

// /coupling/iterations and /coupling/residual (the structure, which does not
// measure the residual, writes 0).
class IterationRecord {
 public:
  explicit IterationRecord(Recorder& r);
  void append(long iterations, double residual);

 private:
  Recorder& r_;
  Recorder::SeriesId iterations_, residual_;
};

}  // namespace cosim
