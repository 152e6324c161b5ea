// CPU seconds of this process: the work done, whatever else shares the cores (the figure the MD
// benchmarks use, as the wall clock of a shared machine drifts).
#pragma once
#include <ctime>

namespace granular::md {

inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace granular::md
