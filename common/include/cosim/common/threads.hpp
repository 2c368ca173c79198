// The threads of a participant's compute kernels (OpenMP), one setting per
// process. A kernel that runs on several threads either gives results
// identical to one thread's (a loop whose iterations are independent) or, where the order of
// a sum or of a Gauss–Seidel sweep had to change, results that agree within
// the solver's tolerance; such kernels use the one-thread order when the
// setting is 1, so that a run with one thread is bit for bit a serial one.
#pragma once

namespace cosim {

// Cores this process may run on: its CPU affinity mask (taskset, a batch
// system's allocation), at least 1.
int available_cores();

// The thread count for a requested one: requested >= 1 as given, 0 = all
// available cores; either capped by OMP_NUM_THREADS when it is set (a
// launcher that runs several jobs at once gives each its share of the cores
// that way). At least 1.
int resolve_threads(int requested);

// Sets the kernels' thread count (omp_set_num_threads) and returns it.
int set_compute_threads(int threads);

// The kernels' thread count: 1 until set_compute_threads is called.
int compute_threads();

// Runs body() as an OpenMP parallel region on `threads` threads, or, on one,
// as a plain call: its worksharing loops, barriers and `single` blocks then
// run outside any region, serially, without the team set-up and barrier
// calls that even a one-thread region makes (a V-cycle has about a hundred).
// (A file compiled without OpenMP runs body() once, serially.)
template <class Body>
void run_parallel(int threads, Body&& body) {
#ifdef _OPENMP
  if (threads > 1) {
#pragma omp parallel num_threads(threads)
    body();
    return;
  }
#endif
  (void)threads;
  body();
}

}  // namespace cosim
