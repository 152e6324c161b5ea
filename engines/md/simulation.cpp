// The event-driven scheduler (see simulation.hpp): prediction, validation by event counters and
// dispatch, following Pöschel & Schwager, "Computational Granular Dynamics" (2005), ch. 3.
#include "simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "prediction.hpp"

namespace granular::md {

Simulation::Simulation(const Box& box, const CollisionRule& r, double up, double cell_size, Disks disks, double t0)
    : rule(r), box_(box), up_(up), now_(t0), radius_(0.5 * box.d), d2_(box.d * box.d), s_(std::move(disks)) {
  const std::size_t n = s_.size();
  if (cell_size < box_.d) throw std::invalid_argument("cell size below the disk diameter");
  cells_.build(box_.lx, box_.ly, cell_size);
  if (box_.periodic && cells_.ny < 3)
    throw std::invalid_argument("periodic walls need ly >= 3 cells (ly >= 3 d)");
  for (std::size_t i = 0; i < n; ++i) {
    s_[i].t = t0;
    cells_.insert(s_.disk, static_cast<std::int32_t>(i), cells_.column_of(s_[i].x), cells_.row_of(s_[i].y));
  }
  // Bucket width: about one event per bucket (~5 events per disk per unit time when dilute).
  queue_.reset(n, 0.2 / static_cast<double>(std::max<std::size_t>(n, 1)), t0);
  kind_.assign(n, EventKind::None);
  for (std::size_t i = 0; i < n; ++i) predict(static_cast<std::int32_t>(i));
  started_ = last_report_ = std::chrono::steady_clock::now();
}

void Simulation::regrid(double cell_size) {
  if (cell_size < box_.d) throw std::invalid_argument("cell size below the disk diameter");
  const std::size_t n = s_.size();
  cells_.build(box_.lx, box_.ly, cell_size);
  if (box_.periodic && cells_.ny < 3) throw std::invalid_argument("periodic walls need ly >= 3 cells");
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
  for (std::size_t i = 0; i < n; ++i) predict(static_cast<std::int32_t>(i));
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
  for (std::size_t i = 0; i < s_.size(); ++i) finish(static_cast<std::int32_t>(i));
}

void Simulation::advance_to(double t) {
  while (queue_.top_time() <= t) {
    const std::int32_t i = queue_.top();
    const double te = queue_.top_time();
    // Guard against a zero-time loop: time must advance within a bounded number of events.
    if (te == last_event_time_) {
      if (++same_time_events_ > 100000000ULL)
        throw std::runtime_error("event loop stuck at t = " + std::to_string(te));
    } else {
      same_time_events_ = 0;
      last_event_time_ = te;
    }
    now_ = te;
    if (const std::int32_t h = queue_.hint(); h >= 0) __builtin_prefetch(&s_[h]);  // the next event's disk
    process(i);
    if ((++counters.events & 0xFFFF) == 0 && progress) report_progress();
  }
  now_ = t;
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
  const Slot e = queue_.extra(i);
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
      int ix = s_[i].cx, iy = s_[i].cy;
      if (kind == EventKind::CellLeft) --ix;
      else if (kind == EventKind::CellRight) ++ix;
      else if (kind == EventKind::CellDown) {
        if (--iy < 0) { iy = cells_.ny - 1; s_[i].y += box_.ly; }  // periodic wrap
      } else {
        if (++iy >= cells_.ny) { iy = 0; s_[i].y -= box_.ly; }
      }
      cells_.move(s_.disk, i, ix, iy);
      predict_after_crossing(i, kind);
      return;
    }
    case EventKind::FarWall:
      ++counters.wall_hits;
      s_[i].advance(now_);
      s_[i].vx = -s_[i].vx;
      ++s_[i].count;
      predict(i);
      return;
    case EventKind::BottomWall:
    case EventKind::TopWall:
      ++counters.wall_hits;
      s_[i].advance(now_);
      s_[i].vy = -s_[i].vy;
      ++s_[i].count;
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
    predict(i);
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
  predict(i);
  predict(j);
}

template <bool Periodic>
[[gnu::always_inline]] inline void Simulation::scan_list(std::int32_t i, std::int32_t k, Candidate& best) {
  const Disk& di = s_[i];
  const double xi = di.x, yi = di.y, vxi = di.vx, vyi = di.vy, now = now_, d2 = d2_, ly = box_.ly;
  for (; k >= 0; k = s_[k].next) {
    if (k == i) continue;
    const Disk& dk = s_[k];
    const double dtk = now - dk.t;
    const double rx = dk.x + dk.vx * dtk - xi;
    double ry = dk.y + dk.vy * dtk - yi;
    if constexpr (Periodic) {
      if (ry > 0.5 * ly) ry -= ly;
      else if (ry < -0.5 * ly) ry += ly;
    }
    const double dt = pair_time(rx, ry, dk.vx - vxi, dk.vy - vyi, d2);
    if (dt == kNever) continue;
    const double t = now + dt;
    // Only disk i records the event: also handing it to the partner (when earlier than the
    // partner's own) was measured to cost more than it saves, as it multiplies stale events.
    if (t < best.t) best = {t, k, dk.count};
  }
}

void Simulation::scan_cells(std::int32_t i, const int* cells, int count, Candidate& best) {
  const std::int32_t* head = cells_.head.data();
  // Fetch the first disk of every cell at once, so that their memory latencies overlap.
  for (int c = 0; c < count; ++c)
    if (head[cells[c]] >= 0) __builtin_prefetch(&s_[head[cells[c]]]);
  if (box_.periodic) {
    for (int c = 0; c < count; ++c)
      if (head[cells[c]] >= 0) scan_list<true>(i, head[cells[c]], best);
  } else {
    for (int c = 0; c < count; ++c)
      if (head[cells[c]] >= 0) scan_list<false>(i, head[cells[c]], best);
  }
}

void Simulation::predict(std::int32_t i) {
  s_[i].advance(now_);
  Candidate best{kNever, -1, 0};
  const int cx = s_[i].cx, cy = s_[i].cy;
  const int x0 = std::max(cx - 1, 0), x1 = std::min(cx + 1, cells_.nx - 1);
  int list[9], m = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    int iy = cy + dy;
    if (iy < 0 || iy >= cells_.ny) {
      if (!box_.periodic) continue;
      iy = (iy + cells_.ny) % cells_.ny;
    }
    for (int ix = x0; ix <= x1; ++ix) list[m++] = cells_.index(ix, iy);
  }
  scan_cells(i, list, m, best);
  set_candidate(i, best);
  finish(i);
}

void Simulation::predict_after_crossing(std::int32_t i, EventKind dir) {
  // Disk i is at now_ on the boundary of its new cell; its trajectory is unchanged, so its old
  // candidate bounds every collision with the old neighbours: only the new row/column is scanned.
  Candidate best = candidate(i);
  const int cx = s_[i].cx, cy = s_[i].cy;
  int list[3], m = 0;
  if (dir == EventKind::CellLeft || dir == EventKind::CellRight) {
    const int ix = dir == EventKind::CellRight ? cx + 1 : cx - 1;
    if (ix >= 0 && ix < cells_.nx) {
      for (int dy = -1; dy <= 1; ++dy) {
        int iy = cy + dy;
        if (iy < 0 || iy >= cells_.ny) {
          if (!box_.periodic) continue;
          iy = (iy + cells_.ny) % cells_.ny;
        }
        list[m++] = cells_.index(ix, iy);
      }
    }
  } else {
    int iy = dir == EventKind::CellUp ? cy + 1 : cy - 1;
    bool ok = iy >= 0 && iy < cells_.ny;
    if (!ok && box_.periodic) {
      iy = (iy + cells_.ny) % cells_.ny;
      ok = true;
    }
    if (ok)
      for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, cells_.nx - 1); ++ix) list[m++] = cells_.index(ix, iy);
  }
  scan_cells(i, list, m, best);
  set_candidate(i, best);
  finish(i);
}

void Simulation::finish(std::int32_t i) {
  const double x = s_[i].x_at(now_), y = s_[i].y_at(now_);
  const double vx = s_[i].vx, vy = s_[i].vy;
  const int cx = s_[i].cx, cy = s_[i].cy;
  Slot& slot = queue_.extra(i);
  double best_t = slot.cand_t;
  EventKind best_kind = EventKind::Collision;
  auto consider = [&](double dt, EventKind kind) {
    const double t = now_ + dt;
    if (t < best_t) {
      best_t = t;
      best_kind = kind;
    }
  };
  // x: cell boundary or far wall
  if (vx > 0.0) {
    if (cx < cells_.nx - 1) consider(crossing_time(x, vx, (cx + 1) * cells_.wx), EventKind::CellRight);
    else consider(wall_time_up(x, vx, box_.lx, radius_), EventKind::FarWall);
  } else if (vx < 0.0 && cx > 0) {
    consider(crossing_time(x, vx, cx * cells_.wx), EventKind::CellLeft);
  }
  // the piston (the left wall, at rest at x = 0 until it starts)
  consider(piston_time(x, vx, piston_position(now_), piston_velocity(), radius_), EventKind::Piston);
  // y: cell boundary, reflective wall, or periodic wrap
  if (vy > 0.0) {
    if (cy < cells_.ny - 1) consider(crossing_time(y, vy, (cy + 1) * cells_.wy), EventKind::CellUp);
    else if (box_.periodic) consider(crossing_time(y, vy, box_.ly), EventKind::CellUp);
    else consider(wall_time_up(y, vy, box_.ly, radius_), EventKind::TopWall);
  } else if (vy < 0.0) {
    if (cy > 0) consider(crossing_time(y, vy, cy * cells_.wy), EventKind::CellDown);
    else if (box_.periodic) consider(crossing_time(y, vy, 0.0), EventKind::CellDown);
    else consider(wall_time_down(y, vy, 0.0, radius_), EventKind::BottomWall);
  }
  kind_[i] = best_kind;
  queue_.set(i, best_t);
}

double Simulation::max_overlap() const {
  double worst = -kNever;
  for (std::size_t i = 0; i < s_.size(); ++i) {
    const double xi = s_[i].x_at(now_), yi = s_[i].y_at(now_);
    const int cx = s_[i].cx, cy = s_[i].cy;
    for (int dy = -1; dy <= 1; ++dy) {
      int iy = cy + dy;
      if (iy < 0 || iy >= cells_.ny) {
        if (!box_.periodic) continue;
        iy = (iy + cells_.ny) % cells_.ny;
      }
      for (int ix = std::max(cx - 1, 0); ix <= std::min(cx + 1, cells_.nx - 1); ++ix)
        for (std::int32_t k = cells_.head[cells_.index(ix, iy)]; k >= 0; k = s_[k].next) {
          if (static_cast<std::size_t>(k) == i) continue;
          const double rx = s_[k].x_at(now_) - xi;
          double ry = s_[k].y_at(now_) - yi;
          if (box_.periodic) ry -= box_.ly * std::round(ry / box_.ly);
          worst = std::max(worst, box_.d - std::sqrt(rx * rx + ry * ry));
        }
    }
    // walls and piston
    worst = std::max(worst, piston_position(now_) + radius_ - xi);
    worst = std::max(worst, xi + radius_ - box_.lx);
    if (!box_.periodic) worst = std::max({worst, radius_ - yi, yi + radius_ - box_.ly});
  }
  return worst;
}

}  // namespace granular::md
