// SPEC section 3: never loop on a zero-time event. Time must move on (by more than round-off) within
// a bounded number of events: 2^22 events within 1e-9 of one time would take a rate of 4e15 events
// per unit time. It is the inelastic collapse of a chain of touching disks (u* = 0 without the TC
// model), which creeps on by a few ulps at a time; anything else is a bug.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "dynamics/collision_rule.hpp"

namespace granular::md {

class ZeroTimeGuard {
 public:
  static constexpr std::uint64_t kMaxEventsWithoutProgress = 1ULL << 22;

  // Before the event at time te; throws if time has not moved on for too long.
  [[gnu::always_inline]] void check(double te, const CollisionRule& rule) {
    if (te > progress_time_ + 1e-9 * std::max(1.0, std::abs(progress_time_))) {
      progress_time_ = te;
      events_without_progress_ = 0;
    } else if (++events_without_progress_ > kMaxEventsWithoutProgress) {
      stuck(te, rule);
    }
  }

 private:
  [[noreturn]] static void stuck(double te, const CollisionRule& rule) {
    const bool collapse = !rule.elastic_only && rule.eps < 1.0 && rule.tc == 0.0;
    throw std::runtime_error("event loop stuck at t = " + std::to_string(te) + ": " +
                             std::to_string(kMaxEventsWithoutProgress) + " events without time moving on (" +
                             (collapse ? "inelastic collapse of touching disks; --tc, the TC model, prevents it"
                                       : "a zero-time loop: a bug, please report it with the command") + ")");
  }
  std::uint64_t events_without_progress_ = 0;
  double progress_time_ = -1e300;  // the last event time that moved time on
};

}  // namespace granular::md
