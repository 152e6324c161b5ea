// The event-driven scheduler (see simulation.hpp): prediction, validation by event counters and
// dispatch, following Pöschel & Schwager, "Computational Granular Dynamics" (2005), ch. 3.
#include "simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>

#if defined(__AVX__)
#include <immintrin.h>
#endif

#include "prediction.hpp"
#include "select.hpp"

namespace granular::md {

Simulation::Simulation(const Box& box, const CollisionRule& r, double up, double cell_size, Disks disks, double t0)
    : rule(r), box_(box), up_(up), now_(t0), radius_(0.5 * box.d), d2_(box.d * box.d), s_(std::move(disks)) {
  const std::size_t n = s_.size();
  build_grid(cell_size);
  for (std::size_t i = 0; i < n; ++i) {
    s_[i].t = t0;
    cells_.insert(s_.disk, static_cast<std::int32_t>(i), cells_.column_of(s_[i].x), cells_.row_of(s_[i].y));
  }
  size_scan_buffer();
  tracks_.resize(n);
  choose_scan();
  // Bucket width: about one event per bucket (~5 events per disk per unit time when dilute).
  queue_.reset(n, 0.2 / static_cast<double>(std::max<std::size_t>(n, 1)), t0);
  kind_.assign(n, EventKind::None);
  // Prefetching ahead pays where the data are far beyond the L2 (measured: 15 % faster at
  // N = 10^6, 8 % at 3·10^5; 5-20 % slower at 3·10^4; benchmarks/md/LOG.md).
  look_ahead = n * sizeof(Disk) > (std::size_t{8} << 20);
  for (std::size_t i = 0; i < n; ++i) predict(static_cast<std::int32_t>(i));
  started_ = last_report_ = std::chrono::steady_clock::now();
}

void Simulation::build_grid(double cell_size) {
  if (cell_size < box_.d) throw std::invalid_argument("cell size below the disk diameter");
  cells_.build(box_.lx, box_.ly, cell_size, s_.size());
  if (box_.periodic && cells_.ny < kMinPeriodicRows)
    throw std::invalid_argument("periodic walls need at least " + std::to_string(kMinPeriodicRows) +
                                " cell rows (cell size <= ly / " + std::to_string(kMinPeriodicRows) + ")");
  build_edges();
  extent_ = std::max(box_.lx, box_.ly) + box_.d + cells_.wy;
}

void Simulation::regrid(double cell_size) {
  const std::size_t n = s_.size();
  build_grid(cell_size);
  for (std::size_t i = 0; i < n; ++i) {
    Disk& di = s_[i];
    di.advance(now_);
    int iy = cells_.row_of(di.y);
    if (box_.periodic) {  // keep y in [0, ly) so that the row and the position agree
      if (di.y >= box_.ly) di.y -= box_.ly;
      else if (di.y < 0) di.y += box_.ly;
      iy = cells_.row_of(di.y);
    }
    cells_.insert(s_.disk, static_cast<std::int32_t>(i), cells_.column_of(di.x), iy);
  }
  size_scan_buffer();
  choose_scan();
  for (std::size_t i = 0; i < n; ++i) predict(static_cast<std::int32_t>(i));
}

void Simulation::rebase() {
  t_ref_ = now_;
  vmax_ = -1.0;  // (the first track sets the bounds)
  for (std::size_t i = 0; i < s_.size(); ++i) update_track(static_cast<std::int32_t>(i));
}

double Simulation::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < s_.size(); ++i) e += s_[i].vx * s_[i].vx + s_[i].vy * s_[i].vy;
  return 0.5 * e;
}

void Simulation::start_piston() {
  moving_ = true;
  t_start_ = now_;
  rule.elastic_only = false;
  // Only the piston events change: the candidates stay valid lower bounds.
  for (std::size_t i = 0; i < s_.size(); ++i) schedule(static_cast<std::int32_t>(i), next_boundary(static_cast<std::int32_t>(i)));
}

void Simulation::advance_to(double t) {
  while (queue_.top_time() <= t) {
    const std::int32_t i = queue_.top();
    const double te = queue_.top_time();
    // Guard against a zero-time loop: time must move on (by more than round-off) within a bounded
    // number of events. 2^22 events within 1e-9 of one time would take a rate of 4e15 events per
    // unit time; it is the inelastic collapse of a chain of touching disks (u* = 0 without the TC
    // model), which creeps on by a few ulps at a time.
    if (te > progress_time_ + 1e-9 * std::max(1.0, std::abs(progress_time_))) {
      progress_time_ = te;
      events_without_progress_ = 0;
    } else if (++events_without_progress_ > kMaxEventsWithoutProgress) {
      // Only inelastic collisions without the TC model can collapse; anything else is a bug.
      const bool collapse = !rule.elastic_only && rule.eps < 1.0 && rule.tc == 0.0;
      throw std::runtime_error("event loop stuck at t = " + std::to_string(te) + ": " +
                               std::to_string(kMaxEventsWithoutProgress) + " events without time moving on (" +
                               (collapse ? "inelastic collapse of touching disks; --tc, the TC model, prevents it"
                                         : "a zero-time loop: a bug, please report it with the command") + ")");
    }
    now_ = te;
    if ((now_ - t_ref_) * vmax_ > extent_) rebase();  // (rarely: keeps the pre-test's bounds tight)
    if (look_ahead) {
      prefetch_ahead();
    } else {
      const std::int32_t h = queue_.hint();
      __builtin_prefetch(&s_[h & ~(h >> 31)]);  // the next event's disk (or disk 0: no branch)
    }
    process(i);
    if ((++counters.events & 0xFFFF) == 0 && progress) report_progress();
  }
  now_ = t;
}

void Simulation::prefetch_ahead() {
  // Events come in time order from anywhere in the box: each one's data would be a chain of cache
  // (at large N, DRAM) misses: queue entry, disk, cell rows, the disks in them, the bucket it goes
  // to next. The calendar knows the coming events: a frontier kAhead buckets ahead hands each
  // bucket's first two disks, once, to three stages (the third for the first disk only), each
  // using what the one before brought in. Prefetches only: no effect on results.
  const std::int64_t cur = queue_.current_bucket();
  if (swept_ < cur + kNear || swept_ > cur + kAhead) swept_ = cur + kNear;  // after a jump of the clock
  auto fetch_event = [this](std::int32_t h) {  // a disk's line, event kind and queue entry
    const std::int32_t id = h & ~(h >> 31);  // (disk 0 for none: no branch)
    __builtin_prefetch(&s_[id]);
    __builtin_prefetch(&kind_[id]);
    queue_.prefetch_entry(id);
    return id;
  };
  while (swept_ < cur + kAhead) {
    const std::int64_t b = ++swept_;
    // (1) kAhead buckets ahead: the bucket's first disk; a bucket later, from its entry, the second
    // (a third of the events are not the first of their bucket)
    ahead_[b & kRing].first = fetch_event(queue_.first_in(b));
    Ahead& behind = ahead_[(b - 1) & kRing];
    behind.second = fetch_event(queue_.next_in_bucket(behind.first));
    // (2) kMid ahead: the rows of the cells around where the events happen, the queue neighbours;
    // and the bucket the first disk will go to next (a crossing keeps its velocity and candidate,
    // so its next event is known but for the new cells' disks)
    Ahead& mid = ahead_[(b - (kAhead - kMid)) & kRing];
    int cells[9];
    for (const std::int32_t m : {mid.first, mid.second}) {
      around_event(m, cells);
      for (int c = 0; c < 9; ++c) cells_.prefetch(cells[c]);
      queue_.prefetch_links(m);
    }
    const Disk& dm = s_[mid.first];
    const CellStep step = cell_step(kind_[mid.first]);
    const int cx = std::clamp(dm.cx + step.dx, 0, cells_.nx - 1), cy = std::clamp(dm.cy + step.dy, 0, cells_.ny - 1);
    mid.slot = queue_.slot_for(std::min(boundary_from(dm, cx, cy, queue_.time(mid.first)).t, dm.candidate.t));
    queue_.prefetch_head(mid.slot);
    // (3) kNear ahead: what the scans will read of the first disks of the first event's cells (their
    // tracks, four to a line, with the pre-test; else their disk lines), and the entry its disk
    // will be linked in front of
    const Ahead& near = ahead_[(b - (kAhead - kNear)) & kRing];
    around_event(near.first, cells);
    if (prefilter_) {
      for (int c = 0; c < 9; ++c)
        for (int k = 0; k < 3; ++k) __builtin_prefetch(&tracks_[cells_.first_id(cells[c], k)]);
    } else {
      for (int c = 0; c < 9; ++c) {
        __builtin_prefetch(&s_[cells_.first_id(cells[c], 0)]);
        __builtin_prefetch(&s_[cells_.first_id(cells[c], 1)]);
      }
    }
    const std::int32_t h = queue_.head(near.slot);
    queue_.prefetch_entry(h & ~(h >> 31));
  }
}

void Simulation::around_event(std::int32_t i, int* cells) const {
  // around the cell the disk is in after its pending event (a crossing's new cell)
  const CellStep step = cell_step(kind_[i]);
  neighbourhood(s_[i].cx + step.dx, s_[i].cy + step.dy, cells);
}

void Simulation::neighbourhood(int cx, int cy, int* cells) const {
  if (cx > 0 && cx < cells_.nx - 1 && cy > 0 && cy < cells_.ny - 1) {  // inside: fixed offsets
    const int c = cells_.index(cx, cy), nx = cells_.nx;
    for (int dy = -1, m = 0; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) cells[m++] = c + dy * nx + dx;
  } else {
    for (int dy = -1, m = 0; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) cells[m++] = cells_.cell_at(cx + dx, cy + dy, box_.periodic);
  }
}

void Simulation::report_progress() {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_report_ < std::chrono::seconds(5)) return;
  last_report_ = now;
  const double wall = std::chrono::duration<double>(now - started_).count();
  std::fprintf(stderr, "granular-md: t = %.4f  events = %llu  collisions = %llu  events/s = %.3g\n", now_,
               static_cast<unsigned long long>(counters.events), static_cast<unsigned long long>(counters.collisions),
               counters.events / wall);
}

void Simulation::process(std::int32_t i) {
  const Candidate e = s_[i].candidate;
  const EventKind kind = kind_[i];
  switch (kind) {
    case EventKind::Collision:
      if (e.partner < 0 || s_[e.partner].count != e.partner_count) {  // partner changed since prediction: stale
        ++counters.stale;
        predict(i);
      } else {
        collide(i, e.partner);
      }
      return;
    case EventKind::CellLeft:
    case EventKind::CellRight:
    case EventKind::CellDown:
    case EventKind::CellUp: {
      ++counters.cell_crossings;
      s_[i].advance(now_);
      const CellStep step = cell_step(kind);
      const int ix = s_[i].cx + step.dx;
      int iy = s_[i].cy + step.dy;
      if (iy < 0) { iy = cells_.ny - 1; s_[i].y += box_.ly; update_track(i); }  // periodic wrap
      else if (iy >= cells_.ny) { iy = 0; s_[i].y -= box_.ly; update_track(i); }
      cells_.move(s_.disk, i, ix, iy);
      size_scan_buffer();
      predict_after_crossing(i, kind);
      return;
    }
    case EventKind::FarWall:
      ++counters.wall_hits;
      s_[i].advance(now_);
      s_[i].vx = -s_[i].vx;
      ++s_[i].count;
      update_track(i);
      predict(i);
      return;
    case EventKind::BottomWall:
    case EventKind::TopWall:
      ++counters.wall_hits;
      s_[i].advance(now_);
      s_[i].vy = -s_[i].vy;
      ++s_[i].count;
      update_track(i);
      predict(i);
      return;
    case EventKind::Piston: {
      ++counters.piston_hits;
      s_[i].advance(now_);
      const double u = piston_velocity();
      const double v0 = s_[i].vx;
      const double v1 = piston_reflect(v0, u);
      s_[i].vx = v1;
      piston_work += 0.5 * (v1 * v1 - v0 * v0);  // work of the piston on the gas (m = 1)
      ++s_[i].count;
      update_track(i);
      predict(i);
      return;
    }
    case EventKind::None:
      predict(i);
      return;
  }
}

void Simulation::collide(std::int32_t i, std::int32_t j) {
  s_[i].advance(now_);
  s_[j].advance(now_);
  double rx = s_[j].x - s_[i].x, ry = s_[j].y - s_[i].y;
  if (box_.periodic) ry -= box_.ly * std::round(ry / box_.ly);
  const double dist = std::sqrt(rx * rx + ry * ry);
  const double nx = rx / dist, ny = ry / dist;
  const double g_n = (s_[i].vx - s_[j].vx) * nx + (s_[i].vy - s_[j].vy) * ny;
  if (!(g_n > 0.0)) {  // separating after all (round-off): never collide, just re-predict
    ++counters.stale;
    predict(i, j);
    return;
  }
  // SPEC section 1: e = ε above the threshold u*, else 1 (and the TC model).
  const double e = rule.tc > 0 ? rule.restitution(g_n, now_, s_.last[i], s_.last[j])
                                : rule.restitution(g_n, now_, -1e300, -1e300);
  const CollisionOutcome out = collision_outcome(g_n, e);
  s_[i].vx -= out.impulse * nx;
  s_[i].vy -= out.impulse * ny;
  s_[j].vx += out.impulse * nx;
  s_[j].vy += out.impulse * ny;
  dissipated += out.dissipated;
  ++counters.collisions;
  if (out.inelastic) ++counters.inelastic;
  if (tally) {
    // Virial: impulse J = impulse·n on j, r = r_j - r_i, at the contact point's strip.
    const double xc = 0.5 * (s_[i].x + s_[j].x) - piston_position(now_);
    tally->add(xc, out.impulse * nx * rx, out.impulse * ny * ry, out.dissipated, out.inelastic);
  }
  if (rule.tc > 0) s_.last[i] = s_.last[j] = now_;
  ++s_[i].count;
  ++s_[j].count;
  update_track(i);
  update_track(j);
  // Excluded partner: in exact arithmetic the pair now separates (or, at e = 0, slides in contact),
  // so it cannot meet again before one of them changes velocity. With round-off it can be found
  // "approaching" at contact again and again, a zero-time loop: after an impulse below the
  // round-off of the velocities (a grazing hit, g_n ~ 1e-16 |v|), or when the scan's approach test
  // (partner extrapolated) and the collision's (both advanced) disagree in the last bit, as in a
  // collapsing chain of touching disks at u* = 0. The same holds for a pair found separating above.
  predict(i, j);
  predict(j, i);
}

template <bool Periodic>
void Simulation::scan_prefiltered(std::int32_t i, const std::int32_t* ids, int len, Candidate& best,
                                  std::int32_t excluded) {
  const Disk& di = s_[i];
  const double xi = di.x, yi = di.y, vxi = di.vx, vyi = di.vy, now = now_, d2 = d2_, ly = box_.ly;
  const Track ti = tracks_[i];
  const float tau = static_cast<float>(now_ - t_ref_);
  for (int g = 0; g < len; g += 8) {
    // (1) Eight disks at once, in single precision on their tracks: which may meet disk i
    // (pair_filter.hpp; never i itself). Most do not.
    unsigned meet = may_meet8<Periodic>(tracks_.data(), ids + g, ti, tau, bounds_);
    // (2) Those that may: the test of prediction.hpp in double precision on the disks' own data
    // (approaching, b < 0, and meeting, disc > 0), then their contact time; the earliest is disk
    // i's candidate. Only disk i records it: also handing it to the partner was measured to cost
    // more than it saves, as it multiplies stale events.
    while (meet) {
      const int u = __builtin_ctz(meet);
      meet &= meet - 1;
      const std::int32_t j = ids[g + u];
      const Disk& dj = s_[j];
      const double dt = now - dj.t;
      const double rx = dj.x + dj.vx * dt - xi;
      double ry = dj.y + dj.vy * dt - yi;
      if constexpr (Periodic) {
        if (ry > 0.5 * ly) ry -= ly;
        if (ry < -0.5 * ly) ry += ly;
      }
      const double wx = dj.vx - vxi, wy = dj.vy - vyi;
      const double b = rx * wx + ry * wy;
      const double c = rx * rx + ry * ry - d2;
      const double disc = b * b - (wx * wx + wy * wy) * c;
      if (b < 0.0 && disc > 0.0) {
        const double t = now + contact_time(b, c, disc);
        if (t < best.t && j != excluded) best = {t, j, dj.count};
      }
    }
  }
}

namespace {
// Four doubles (one AVX register, two SSE2 ones): GCC/Clang vector extensions, element-wise IEEE
// arithmetic, so the results are bit for bit those of the scalar formulas.
using Double4 = double __attribute__((vector_size(32)));
using Mask4 = std::int64_t __attribute__((vector_size(32)));
}  // namespace

template <bool Periodic>
void Simulation::scan_direct(std::int32_t i, const std::int32_t* ids, int len, Candidate& best,
                             std::int32_t excluded) {
  const Disk* const disks = s_.disk.data();  // (held here: the writes to best could alias the vector's)
  const Disk& di = disks[i];
  const double xi = di.x, yi = di.y, vxi = di.vx, vyi = di.vy, now = now_, d2 = d2_, ly = box_.ly;
  for (int g = 0; g < len; g += 4) {
    // (1) Four disks at once, branch-free, all their lines fetched together: separation r and
    // relative velocity w at now, and the terms b, c, disc of prediction.hpp.
    const Disk& d0 = disks[ids[g]];
    const Disk& d1 = disks[ids[g + 1]];
    const Disk& d2k = disks[ids[g + 2]];
    const Disk& d3 = disks[ids[g + 3]];
    // (x, y, vx, vy lie side by side in a disk's line: four whole loads, transposed)
    Double4 r0, r1, r2, r3;
    std::memcpy(&r0, &d0.x, sizeof r0);
    std::memcpy(&r1, &d1.x, sizeof r1);
    std::memcpy(&r2, &d2k.x, sizeof r2);
    std::memcpy(&r3, &d3.x, sizeof r3);
    const Double4 lo01 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6), hi01 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);
    const Double4 lo23 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6), hi23 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);
    const Double4 x = __builtin_shufflevector(lo01, lo23, 0, 1, 4, 5), vx = __builtin_shufflevector(lo01, lo23, 2, 3, 6, 7);
    const Double4 y = __builtin_shufflevector(hi01, hi23, 0, 1, 4, 5), vy = __builtin_shufflevector(hi01, hi23, 2, 3, 6, 7);
    const Double4 dt = now - Double4{d0.t, d1.t, d2k.t, d3.t};
    const Double4 rx = x + vx * dt - xi;
    Double4 ry = y + vy * dt - yi;
    if constexpr (Periodic) {
      const Double4 zero = Double4{}, up = zero + ly;
      ry -= ry > 0.5 * ly ? up : zero;
      ry += ry < -0.5 * ly ? up : zero;
    }
    const Double4 wx = vx - vxi, wy = vy - vyi;
    const Double4 b = rx * wx + ry * wy;
    const Double4 c = rx * rx + ry * ry - d2;
    const Double4 disc = b * b - (wx * wx + wy * wy) * c;
    // approaching and meeting (never i itself: r = w = 0, so b = 0)
    const Mask4 m = (b < 0.0) & (disc > 0.0);
#if defined(__AVX__)
    int meet = _mm256_movemask_pd(reinterpret_cast<__m256d>(m));
#else
    int meet = static_cast<int>((m[0] & 1) | (m[1] & 2) | (m[2] & 4) | (m[3] & 8));
#endif
    // (2) those that meet: their contact time; the earliest is disk i's candidate
    while (meet) {
      const int u = __builtin_ctz(static_cast<unsigned>(meet));
      meet &= meet - 1;
      const double t = now + contact_time(b[u], c[u], disc[u]);
      if (t < best.t && ids[g + u] != excluded) best = {t, ids[g + u], disks[ids[g + u]].count};
    }
  }
}

template <int Count>
void Simulation::scan_cells(std::int32_t i, const int* cells, Candidate& best, std::int32_t excluded) {
  // The ids of the cells' disks in one buffer (whole rows copied, no branch on the counts),
  // padded with i itself to a multiple of eight (a disk never meets itself).
  std::int32_t* ids = scan_ids_.data();
  const int len = cells_.copy_members<Count>(cells, ids);
  for (int u = 0; u < 8; ++u) ids[len + u] = i;
  if (prefilter_) {
    if (box_.periodic) scan_prefiltered<true>(i, ids, len, best, excluded);
    else scan_prefiltered<false>(i, ids, len, best, excluded);
  } else {
    if (box_.periodic) scan_direct<true>(i, ids, len, best, excluded);
    else scan_direct<false>(i, ids, len, best, excluded);
  }
}

void Simulation::predict(std::int32_t i, std::int32_t excluded) {
  s_[i].advance(now_);
  // the boundary event first: its queue slot (the likely one) is fetched during the scan
  const Boundary ahead = next_boundary(i);
  queue_.prefetch_slot(ahead.t);
  Candidate best;
  int list[9];
  neighbourhood(s_[i].cx, s_[i].cy, list);
  scan_cells<9>(i, list, best, excluded);
  s_[i].candidate = best;
  schedule(i, ahead);
}

void Simulation::predict_after_crossing(std::int32_t i, EventKind dir) {
  // Disk i is at now_ a hysteresis band inside its new cell; its trajectory is unchanged, so its old
  // candidate bounds every collision with the old neighbours: only the new row/column is scanned.
  Candidate best = s_[i].candidate;
  const Boundary ahead = next_boundary(i);
  queue_.prefetch_slot(std::min(ahead.t, best.t));  // (see predict)
  // the column (or row) ahead, from one side of the disk's row (column) to the other
  const CellStep step = cell_step(dir);
  const int sx = step.dy != 0, sy = step.dx != 0;  // along the row ahead
  const int ix = s_[i].cx + step.dx - sx, iy = s_[i].cy + step.dy - sy;
  int list[3];
  const int ex = ix + 2 * sx, ey = iy + 2 * sy;  // the far end of the row
  if (ix >= 0 && iy >= 0 && ex < cells_.nx && ey < cells_.ny) {  // inside: fixed offsets
    const int c = cells_.index(ix, iy), stride = sx + sy * cells_.nx;
    for (int k = 0; k < 3; ++k) list[k] = c + k * stride;
  } else {
    for (int k = 0; k < 3; ++k) list[k] = cells_.cell_at(ix + k * sx, iy + k * sy, box_.periodic);
  }
  scan_cells<3>(i, list, best, -1);
  s_[i].candidate = best;
  schedule(i, ahead);
}

void Simulation::build_edges() {
  // Per column (row) and direction of motion: the boundary ahead and the event there. x: the next
  // cell edge, or the far wall (x = L_x - r) from the last column; nothing on the left of the first
  // column but the piston. y: the next cell edge, or from the first/last row the wrap (periodic)
  // or the wall (y = r, L_y - r).
  // Each edge moved a hysteresis band h past the cell (cell_size.hpp): a disk is within h of its
  // cell, disks two cells apart are more than d apart, and the 3 x 3 scans still see every disk that
  // can touch (about 20 % fewer events in both gases).
  const int nx = cells_.nx, ny = cells_.ny;
  const bool periodic = box_.periodic;
  const double hx = hysteresis_band(cells_.wx, box_.d, hysteresis_);
  double hy = hysteresis_band(cells_.wy, box_.d, hysteresis_);
  // Periodic y: disks in adjacent rows are up to 2 w + 2h apart, and the scans take the nearer
  // image, the right one only below L_y / 2: the band keeps them d short of that (with 5 rows
  // h <= w / 4 - d / 2; from 6 rows on this does not bind).
  if (periodic) hy = std::clamp(0.5 * (0.5 * box_.ly - box_.d - 2 * cells_.wy), 0.0, hy);
  x_edges_.resize(2 * static_cast<std::size_t>(nx));
  y_edges_.resize(2 * static_cast<std::size_t>(ny));
  for (int cx = 0; cx < nx; ++cx) {
    const bool last = cx == nx - 1;
    x_edges_[2 * cx] = {cx > 0 ? cx * cells_.wx - hx : -kNever, EventKind::CellLeft};
    x_edges_[2 * cx + 1] = {last ? box_.lx - radius_ : (cx + 1) * cells_.wx + hx, last ? EventKind::FarWall : EventKind::CellRight};
  }
  for (int cy = 0; cy < ny; ++cy) {
    const bool first = cy == 0, last = cy == ny - 1;
    y_edges_[2 * cy] = {first ? (periodic ? -hy : radius_) : cy * cells_.wy - hy,
                        first && !periodic ? EventKind::BottomWall : EventKind::CellDown};
    y_edges_[2 * cy + 1] = {last ? (periodic ? box_.ly + hy : box_.ly - radius_) : (cy + 1) * cells_.wy + hy,
                            last && !periodic ? EventKind::TopWall : EventKind::CellUp};
  }
}

Simulation::Boundary Simulation::next_boundary(std::int32_t i) const {
  return boundary_from(s_[i], s_[i].cx, s_[i].cy, now_);
}

Simulation::Boundary Simulation::boundary_from(const Disk& di, int cx, int cy, double now) const {
  // The signs of vx and vy are coin flips: the boundary ahead is picked by indexing, the event by
  // selects (compilers turn a ternary into a branch here), so that no branch depends on them.
  const double x = di.x_at(now), y = di.y_at(now), vx = di.vx, vy = di.vy;
  const Edge& ex = x_edges_[2 * static_cast<std::size_t>(cx) + (vx > 0.0)];
  Boundary first{now + boundary_time(ex.at, x, vx), ex.kind};
  auto consider = [&](double dt, EventKind kind) {
    const double t = now + dt;
    first.kind = static_cast<EventKind>(select(t < first.t, static_cast<std::int32_t>(kind), static_cast<std::int32_t>(first.kind)));
    first.t = std::min(t, first.t);  // (first of equal times kept, as the kind)
  };
  // the piston (the left wall, at rest at x = 0 until it starts)
  consider(piston_time(x, vx, piston_position(now), piston_velocity(), radius_), EventKind::Piston);
  const Edge& ey = y_edges_[2 * static_cast<std::size_t>(cy) + (vy > 0.0)];
  consider(boundary_time(ey.at, y, vy), ey.kind);
  return first;
}

void Simulation::schedule(std::int32_t i, Boundary ahead) {
  // the predicted collision unless a boundary comes first (at equal times the collision)
  const double tc = s_[i].candidate.t;
  const bool boundary = ahead.t < tc;
  kind_[i] = static_cast<EventKind>(select(boundary, static_cast<std::int32_t>(ahead.kind), static_cast<std::int32_t>(EventKind::Collision)));
  queue_.set(i, std::min(ahead.t, tc));
}

double Simulation::max_overlap() const {
  double worst = -kNever;
  for (std::size_t i = 0; i < s_.size(); ++i) {
    const double xi = s_[i].x_at(now_), yi = s_[i].y_at(now_);
    int cells[9];
    neighbourhood(s_[i].cx, s_[i].cy, cells);
    for (const int c : cells)
      cells_.for_each_member(c, [&](std::int32_t k) {
        if (static_cast<std::size_t>(k) == i) return;
        const double rx = s_[k].x_at(now_) - xi;
        double ry = s_[k].y_at(now_) - yi;
        if (box_.periodic) ry -= box_.ly * std::round(ry / box_.ly);
        worst = std::max(worst, box_.d - std::sqrt(rx * rx + ry * ry));
      });
    // walls and piston
    worst = std::max(worst, piston_position(now_) + radius_ - xi);
    worst = std::max(worst, xi + radius_ - box_.lx);
    if (!box_.periodic) worst = std::max({worst, radius_ - yi, yi + radius_ - box_.ly});
  }
  return worst;
}

}  // namespace granular::md
