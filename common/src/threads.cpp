// Thread count of the compute kernels, see threads.hpp.
#include "cosim/common/threads.hpp"

#include <sched.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace cosim {
namespace {
int current_threads = 1;

// OMP_NUM_THREADS as a positive integer (its first entry: "2,1" is a list of
// nested levels), or 0 when unset or not a number.
int environment_cap() {
  const char* text = std::getenv("OMP_NUM_THREADS");
  if (!text || !*text) return 0;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(text, &end, 10);
  if (errno != 0 || end == text || n < 1) return 0;
  return static_cast<int>(std::min<long>(n, 1024));
}
}  // namespace

int available_cores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

int resolve_threads(int requested) {
  int n = requested >= 1 ? requested : available_cores();
  if (const int cap = environment_cap(); cap > 0) n = std::min(n, cap);
  return std::max(1, n);
}

int set_compute_threads(int threads) {
  current_threads = std::max(1, threads);
#ifdef _OPENMP
  omp_set_num_threads(current_threads);
#endif
  return current_threads;
}

int compute_threads() { return current_threads; }

}  // namespace cosim
