// Dot products summed in a fixed order with independent partial sums.
//
// A plain loop `s += a[k] * b[k]` is one chain of dependent additions: the
// compiler may not reorder it (that would change the rounding), so it runs at
// one addition per floating-point latency. Here lane l sums the terms
// k = l (mod kDotLanes) and the lanes are added pairwise at the end: the
// additions of different lanes overlap, the order is fixed by n alone (so a
// given binary sums identically on every run and machine), and the rounding
// error is that of a sum of n / kDotLanes terms.
#pragma once

#include <cstddef>

namespace cosim {

inline constexpr int kDotLanes = 8;

inline double dot_product(const double* a, const double* b, std::size_t n) {
  double lane[kDotLanes] = {};
  std::size_t k = 0;
  for (; k + kDotLanes <= n; k += kDotLanes)
    for (int l = 0; l < kDotLanes; ++l) lane[l] += a[k + l] * b[k + l];
  for (int l = 0; k < n; ++k, ++l) lane[l] += a[k] * b[k];
  for (int width = kDotLanes / 2; width > 0; width /= 2)
    for (int l = 0; l < width; ++l) lane[l] += lane[l + width];
  return lane[0];
}

}  // namespace cosim
