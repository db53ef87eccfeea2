// This thread's number inside an OpenMP parallel region (0 without OpenMP): the index of the
// per-thread tallies, ranges and overflow buffers of the force passes.
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace fragdem::engine {

inline int thread_index() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

}  // namespace fragdem::engine
