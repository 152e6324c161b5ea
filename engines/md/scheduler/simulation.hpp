// The scheduler of the event-driven MD engine (SPEC section 3; Pöschel & Schwager, "Computational
// Granular Dynamics", ch. 3, extended with a moving piston): exact free flight between events,
// one pending event per disk in the event queue, stale events discarded by per-disk event counters.
// Each disk also keeps its earliest predicted collision ("candidate") as a lower bound, so that a
// cell crossing only needs to look at the newly adjacent cells.
//
// The roles it ties together, each in its folder: the disks and the collision rule (dynamics/), the
// event queue (queues/, any EventQueue; the look-ahead for those that offer prefetch hints), the
// cells (cells/), the pair scans (scans/), the walls, periodic images and the piston (boundaries/),
// and the zero-time guard and progress line (scheduler/). Events are dispatched by a switch on their
// kind, in one flat loop: no virtual calls.
#pragma once
#include <cstdint>
#include <vector>

#include "boundaries/edges.hpp"
#include "boundaries/piston.hpp"
#include "cells/cell_grid.hpp"
#include "cells/cell_size.hpp"
#include "dynamics/collision_rule.hpp"
#include "dynamics/disks.hpp"
#include "dynamics/events.hpp"
#include "queues/calendar.hpp"
#include "queues/concepts.hpp"
#include "queues/heap.hpp"
#include "queues/look_ahead.hpp"
#include "sampling/strip_tally.hpp"
#include "scans/pair_scans.hpp"
#include "scheduler/progress.hpp"
#include "scheduler/zero_time_guard.hpp"

namespace granular::md {

template <EventQueue Queue>
class BasicSimulation {
 public:
  using Prefilter = md::Prefilter;
  // Periodic y: a scan takes the nearer image of each pair, which is the one through the adjacent
  // rows only if no two rows are adjacent both ways round; with 3 rows a pair approaching through
  // the far image was never tested. 5 rows leave the single-precision pre-test a margin too.
  static constexpr int kMinPeriodicRows = 5;

  // disks: initial state, all at local time t0, inside the box, not overlapping.
  BasicSimulation(const Box& box, const CollisionRule& rule, double up, double cell_size, Disks disks, double t0);

  // Processes every event with time <= t, then sets the clock to t.
  void advance_to(double t);
  // The piston starts moving at u_p at the current time (t = 0 of SPEC section 3); collisions
  // follow the threshold rule from now on (thermalisation is elastic).
  void start_piston();

  double now() const { return now_; }
  bool piston_moving() const { return piston_.moving(); }
  double piston_position(double t) const { return piston_.position(t); }
  double piston_velocity() const { return piston_.velocity(); }
  const Disks& disks() const { return s_; }
  const Box& box() const { return box_; }
  const CellGrid& cells() const { return cells_; }
  double cell_size() const { return std::min(cells_.wx, cells_.wy); }
  double kinetic_energy() const;
  // Rebuilds the cell grid with another side (>= d) at the current time and re-predicts every disk.
  void regrid(double cell_size);
  // Sets every disk's velocity by f(x, y, vx, vy) (its position at the current time; f changes vx,
  // vy), then re-predicts every disk (setup/modes.hpp).
  template <class F>
  void set_velocities(F&& f) {
    for (std::size_t i = 0; i < s_.size(); ++i) {
      Disk& di = s_[i];
      di.advance(now_);
      f(di.x, di.y, di.vx, di.vy);
      ++di.count;  // (events predicted with the old velocity are stale)
    }
    regrid(cell_size());
  }
  // Hysteresis of the cell crossings as a fraction of its largest value (w - d) / 2 (cells/cell_size.hpp;
  // default kCellHysteresis, 0: none, for benchmarks and tests; with periodic y and 5 rows the band
  // in y is smaller, see boundaries/edges.hpp). Takes effect at once: re-grids at the given side
  // (default the current one, min(w_x, w_y)).
  void set_hysteresis(double fraction, double side) {
    hysteresis_ = fraction;
    regrid(side);
  }
  void set_hysteresis(double fraction) { set_hysteresis(fraction, cell_size()); }
  // Widens the error bounds of the single-precision pre-test of the scans by a factor (tests: a
  // huge one lets every pair through to the double-precision test, which alone decides).
  void set_filter_margin(double margin) { scans_.set_margin(margin, s_.disk, now_); }
  void set_prefilter(Prefilter mode) { scans_.choose(mode, cell_size(), s_.disk, now_); }
  // Largest overlap d - |r_ij| over all pairs at the current time (<= 0: none), for tests.
  double max_overlap() const;

  Counters counters;
  double piston_work = 0.0;  // cumulative work done by the piston on the gas
  double dissipated = 0.0;   // cumulative energy lost in inelastic collisions
  StripTally* tally = nullptr;  // collisional sums of the current output interval, if sampling
  CollisionRule rule;
  bool progress = false;        // progress line on stderr, at most every 5 s of wall time
  bool look_ahead = false;      // prefetch the data of the coming events (set for large N; PrefetchingQueue only)

 private:
  // The look-ahead's view of the disks (queues/look_ahead.hpp): prefetches, no effect on results.
  friend class LookAhead;
  void fetch(std::int32_t id) const {
    __builtin_prefetch(&s_[id]);
    __builtin_prefetch(&kind_[id]);
  }
  void fetch_around(std::int32_t id) const;
  double next_time(std::int32_t id, double t) const;
  void fetch_scan_data(std::int32_t id) const;
  // The steps of the event loop marked always_inline are compiled into it: the loop's state stays in
  // registers (callgrind: 14 % fewer instructions per event; the calendar's find_min inlined as well
  // was 4 % worse).
  [[gnu::always_inline]] inline void process(std::int32_t i);
  [[gnu::always_inline]] inline void collide_pair(std::int32_t i, std::int32_t j);
  [[gnu::always_inline]] inline void cross_cell(std::int32_t i, EventKind kind);
  // After a velocity change by a wall or the piston: the disk's count moves on, and it is re-predicted.
  [[gnu::always_inline]] inline void after_bounce(std::int32_t i);
  // full: 3 x 3 cells; ``excluded``, a disk just in contact with i, is left out (see collide_pair)
  void predict(std::int32_t i, std::int32_t excluded = -1);
  [[gnu::always_inline]] inline void predict_after_crossing(std::int32_t i, EventKind dir);  // newly adjacent cells only
  [[gnu::always_inline]] inline Boundary next_boundary(std::int32_t i) const {
    return edges_.next(s_[i], s_[i].cx, s_[i].cy, now_, piston_);
  }
  // The disk's queue entry: the earlier of its boundary event and its predicted collision.
  [[gnu::always_inline]] inline void schedule(std::int32_t i, Boundary ahead);
  [[gnu::always_inline]] inline void prefetch_slot(double t) const {
    if constexpr (PrefetchingQueue<Queue>) queue_.prefetch_slot(t);
  }
  // An empty cell grid of the given side (>= d; periodic: at least kMinPeriodicRows rows) and its edges.
  void build_grid(double cell_size);
  // The 3 x 3 cells around cell (cx, cy), the empty cell for those outside the grid.
  [[gnu::always_inline]] inline void neighbourhood(int cx, int cy, int* cells) const;
  // ... around the cell disk i is in after its pending event (a crossing's new cell)
  void around_event(std::int32_t i, int* cells) const;

  Box box_;
  Piston piston_;
  double now_;
  double radius_;
  Disks s_;
  CellGrid cells_;
  Edges edges_;
  double hysteresis_ = kCellHysteresis;
  Queue queue_;  // pending events
  std::vector<EventKind> kind_;  // kind of each disk's pending event
  PairScans scans_;
  LookAhead ahead_;
  ZeroTimeGuard guard_;
  ProgressReport progress_report_;
};

// The scheduler with the calendar queue (O(1) per event; the heap gives identical runs).
using Simulation = BasicSimulation<CalendarQueue>;
extern template class BasicSimulation<CalendarQueue>;
extern template class BasicSimulation<HeapQueue>;

}  // namespace granular::md
