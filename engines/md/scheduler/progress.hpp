// The progress line of the event loop on stderr (--progress on), at most every 5 s of wall time.
#pragma once
#include <chrono>
#include <cstdio>

#include "dynamics/events.hpp"

namespace granular::md {

class ProgressReport {
 public:
  ProgressReport() : started_(std::chrono::steady_clock::now()), last_(started_) {}
  void report(double now, const Counters& counters) {
    const auto wall_now = std::chrono::steady_clock::now();
    if (wall_now - last_ < std::chrono::seconds(5)) return;
    last_ = wall_now;
    const double wall = std::chrono::duration<double>(wall_now - started_).count();
    std::fprintf(stderr, "granular-md: t = %.4f  events = %llu  collisions = %llu  events/s = %.3g\n", now,
                 static_cast<unsigned long long>(counters.events), static_cast<unsigned long long>(counters.collisions),
                 counters.events / wall);
  }

 private:
  std::chrono::steady_clock::time_point started_, last_;
};

}  // namespace granular::md
