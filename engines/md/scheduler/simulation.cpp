// The event-driven scheduler (see simulation.hpp): prediction, validation by event counters and
// dispatch, following Pöschel & Schwager, "Computational Granular Dynamics" (2005), ch. 3.
#include "scheduler/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "boundaries/periodic.hpp"
#include "boundaries/walls.hpp"

namespace granular::md {

template <EventQueue Queue>
BasicSimulation<Queue>::BasicSimulation(const Box& box, const CollisionRule& r, double up, double cell_size, Disks disks,
                                        double t0)
    : rule(r), box_(box), piston_(up), now_(t0), radius_(0.5 * box.d), s_(std::move(disks)) {
  const std::size_t n = s_.size();
  build_grid(cell_size);
  for (std::size_t i = 0; i < n; ++i) {
    s_[i].t = t0;
    cells_.insert(s_.disk, static_cast<std::int32_t>(i), cells_.column_of(s_[i].x), cells_.row_of(s_[i].y));
  }
  scans_.size_buffer(cells_);
  scans_.reset(box_, n);
  scans_.choose(this->cell_size(), s_.disk, now_);
  // Bucket width: about one event per bucket (~5 events per disk per unit time when dilute).
  queue_.reset(n, 0.2 / static_cast<double>(std::max<std::size_t>(n, 1)), t0);
  kind_.assign(n, EventKind::None);
  // Prefetching ahead pays where the data are far beyond the L2 (measured: 15 % faster at
  // N = 10^6, 8 % at 3·10^5; 5-20 % slower at 3·10^4; benchmarks/md/LOG.md).
  look_ahead = PrefetchingQueue<Queue> && n * sizeof(Disk) > (std::size_t{8} << 20);
  for (std::size_t i = 0; i < n; ++i) predict(static_cast<std::int32_t>(i));
}

template <EventQueue Queue>
void BasicSimulation<Queue>::build_grid(double cell_size) {
  if (cell_size < box_.d) throw std::invalid_argument("cell size below the disk diameter");
  cells_.build(box_.lx, box_.ly, cell_size, s_.size());
  if (box_.periodic && cells_.ny < kMinPeriodicRows)
    throw std::invalid_argument("periodic walls need at least " + std::to_string(kMinPeriodicRows) +
                                " cell rows (cell size <= ly / " + std::to_string(kMinPeriodicRows) + ")");
  edges_.build(cells_, box_, hysteresis_);
  scans_.set_extent(std::max(box_.lx, box_.ly) + box_.d + cells_.wy);
}

template <EventQueue Queue>
void BasicSimulation<Queue>::regrid(double cell_size) {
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
  scans_.size_buffer(cells_);
  scans_.choose(this->cell_size(), s_.disk, now_);
  for (std::size_t i = 0; i < n; ++i) predict(static_cast<std::int32_t>(i));
}

template <EventQueue Queue>
double BasicSimulation<Queue>::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < s_.size(); ++i) e += s_[i].vx * s_[i].vx + s_[i].vy * s_[i].vy;
  return 0.5 * e;
}

template <EventQueue Queue>
void BasicSimulation<Queue>::start_piston() {
  piston_.start(now_);
  rule.elastic_only = false;
  // Only the piston events change: the candidates stay valid lower bounds.
  for (std::size_t i = 0; i < s_.size(); ++i) schedule(static_cast<std::int32_t>(i), next_boundary(static_cast<std::int32_t>(i)));
}

template <EventQueue Queue>
void BasicSimulation<Queue>::advance_to(double t) {
  while (queue_.top_time() <= t) {
    const std::int32_t i = queue_.top();
    const double te = queue_.top_time();
    guard_.check(te, rule);
    now_ = te;
    scans_.rebase_if_stale(s_.disk, now_);
    if constexpr (PrefetchingQueue<Queue>) {
      if (look_ahead) {
        ahead_.prefetch(queue_, *this);
      } else {
        const std::int32_t h = queue_.hint();
        __builtin_prefetch(&s_[h & ~(h >> 31)]);  // the next event's disk (or disk 0: no branch)
      }
    }
    process(i);
    if ((++counters.events & 0xFFFF) == 0 && progress) progress_report_.report(now_, counters);
  }
  now_ = t;
}

template <EventQueue Queue>
void BasicSimulation<Queue>::process(std::int32_t i) {
  const Candidate e = s_[i].candidate;
  const EventKind kind = kind_[i];
  switch (kind) {
    case EventKind::Collision:
      if (e.partner < 0 || s_[e.partner].count != e.partner_count) {  // partner changed since prediction: stale
        ++counters.stale;
        predict(i);
      } else {
        collide_pair(i, e.partner);
      }
      return;
    case EventKind::CellLeft:
    case EventKind::CellRight:
    case EventKind::CellDown:
    case EventKind::CellUp:
      cross_cell(i, kind);
      return;
    case EventKind::FarWall:
      ++counters.wall_hits;
      s_[i].advance(now_);
      reflect_from_far_wall(s_[i]);
      after_bounce(i);
      return;
    case EventKind::BottomWall:
    case EventKind::TopWall:
      ++counters.wall_hits;
      s_[i].advance(now_);
      reflect_from_side_wall(s_[i]);
      after_bounce(i);
      return;
    case EventKind::Piston:
      ++counters.piston_hits;
      s_[i].advance(now_);
      piston_work += piston_.hit(s_[i]);  // work of the piston on the gas
      after_bounce(i);
      return;
    case EventKind::None:
      predict(i);
      return;
  }
}

template <EventQueue Queue>
void BasicSimulation<Queue>::after_bounce(std::int32_t i) {
  ++s_[i].count;
  scans_.update(i, s_.disk, now_);
  predict(i);
}

template <EventQueue Queue>
void BasicSimulation<Queue>::cross_cell(std::int32_t i, EventKind kind) {
  ++counters.cell_crossings;
  s_[i].advance(now_);
  const CellStep step = cell_step(kind);
  const int ix = s_[i].cx + step.dx;
  int iy = s_[i].cy + step.dy;
  if (wrap_row(iy, s_[i].y, cells_.ny, box_.ly)) scans_.update(i, s_.disk, now_);  // (periodic y only)
  cells_.move(s_.disk, i, ix, iy);
  scans_.size_buffer(cells_);
  predict_after_crossing(i, kind);
}

template <EventQueue Queue>
void BasicSimulation<Queue>::collide_pair(std::int32_t i, std::int32_t j) {
  Disk& a = s_[i];
  Disk& b = s_[j];
  a.advance(now_);
  b.advance(now_);
  double rx = b.x - a.x, ry = b.y - a.y;
  if (box_.periodic) ry = nearest_image(ry, box_.ly);
  const double dist = std::sqrt(rx * rx + ry * ry);
  const double nx = rx / dist, ny = ry / dist;
  const double g_n = (a.vx - b.vx) * nx + (a.vy - b.vy) * ny;
  if (!(g_n > 0.0)) {  // separating after all (round-off): never collide, just re-predict
    ++counters.stale;
    predict(i, j);
    return;
  }
  // SPEC section 1: e = ε above the threshold u*, else 1 (and the TC model).
  const double e = rule.tc > 0 ? rule.restitution(g_n, now_, s_.last[i], s_.last[j])
                                : rule.restitution(g_n, now_, -1e300, -1e300);
  const CollisionOutcome out = collide(a, b, nx, ny, g_n, e);
  dissipated += out.dissipated;
  ++counters.collisions;
  if (out.inelastic) ++counters.inelastic;
  if (tally) {
    // Virial: impulse J = impulse·n on j, r = r_j - r_i, at the contact point's strip.
    const double xc = 0.5 * (a.x + b.x) - piston_.position(now_);
    tally->add(xc, out.impulse * nx * rx, out.impulse * ny * ry, out.dissipated, out.inelastic);
  }
  if (rule.tc > 0) s_.last[i] = s_.last[j] = now_;
  ++a.count;
  ++b.count;
  scans_.update(i, s_.disk, now_);
  scans_.update(j, s_.disk, now_);
  // Excluded partner: in exact arithmetic the pair now separates (or, at e = 0, slides in contact),
  // so it cannot meet again before one of them changes velocity. With round-off it can be found
  // "approaching" at contact again and again, a zero-time loop: after an impulse below the
  // round-off of the velocities (a grazing hit, g_n ~ 1e-16 |v|), or when the scan's approach test
  // (partner extrapolated) and the collision's (both advanced) disagree in the last bit, as in a
  // collapsing chain of touching disks at u* = 0. The same holds for a pair found separating above.
  predict(i, j);
  predict(j, i);
}

template <EventQueue Queue>
void BasicSimulation<Queue>::predict(std::int32_t i, std::int32_t excluded) {
  s_[i].advance(now_);
  // (No prefetch of the boundary's queue slot here, unlike after a crossing: after a collision the
  // scan's new candidate usually decides the slot, and the prefetch costs a fifth more of the
  // prediction's fixed instructions.)
  const Boundary ahead = next_boundary(i);
  Candidate best;
  int list[9];
  neighbourhood(s_[i].cx, s_[i].cy, list);
  scans_.template scan<9>(i, list, cells_, s_.disk, now_, best, excluded);
  s_[i].candidate = best;
  schedule(i, ahead);
}

template <EventQueue Queue>
void BasicSimulation<Queue>::predict_after_crossing(std::int32_t i, EventKind dir) {
  // Disk i is at now_ a hysteresis band inside its new cell; its trajectory is unchanged, so its old
  // candidate bounds every collision with the old neighbours: only the new row/column is scanned.
  Candidate best = s_[i].candidate;
  const Boundary ahead = next_boundary(i);
  prefetch_slot(std::min(ahead.t, best.t));  // fetched during the scan (the likely slot: the old candidate bounds the new)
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
  scans_.template scan<3>(i, list, cells_, s_.disk, now_, best, -1);
  s_[i].candidate = best;
  schedule(i, ahead);
}

template <EventQueue Queue>
void BasicSimulation<Queue>::schedule(std::int32_t i, Boundary ahead) {
  // the predicted collision unless a boundary comes first (at equal times the collision)
  const double tc = s_[i].candidate.t;
  const bool boundary = ahead.t < tc;
  kind_[i] = static_cast<EventKind>(select(boundary, static_cast<std::int32_t>(ahead.kind), static_cast<std::int32_t>(EventKind::Collision)));
  queue_.set(i, std::min(ahead.t, tc));
}

template <EventQueue Queue>
void BasicSimulation<Queue>::neighbourhood(int cx, int cy, int* cells) const {
  if (cx > 0 && cx < cells_.nx - 1 && cy > 0 && cy < cells_.ny - 1) {  // inside: fixed offsets
    const int c = cells_.index(cx, cy), nx = cells_.nx;
    for (int dy = -1, m = 0; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) cells[m++] = c + dy * nx + dx;
  } else {
    for (int dy = -1, m = 0; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) cells[m++] = cells_.cell_at(cx + dx, cy + dy, box_.periodic);
  }
}

template <EventQueue Queue>
void BasicSimulation<Queue>::around_event(std::int32_t i, int* cells) const {
  const CellStep step = cell_step(kind_[i]);
  neighbourhood(s_[i].cx + step.dx, s_[i].cy + step.dy, cells);
}

template <EventQueue Queue>
void BasicSimulation<Queue>::fetch_around(std::int32_t id) const {
  int cells[9];
  around_event(id, cells);
  for (int c = 0; c < 9; ++c) cells_.prefetch(cells[c]);
}

template <EventQueue Queue>
double BasicSimulation<Queue>::next_time(std::int32_t id, double t) const {
  const Disk& d = s_[id];
  const CellStep step = cell_step(kind_[id]);
  const int cx = std::clamp(d.cx + step.dx, 0, cells_.nx - 1), cy = std::clamp(d.cy + step.dy, 0, cells_.ny - 1);
  return std::min(edges_.next(d, cx, cy, t, piston_).t, d.candidate.t);
}

template <EventQueue Queue>
void BasicSimulation<Queue>::fetch_scan_data(std::int32_t id) const {
  int cells[9];
  around_event(id, cells);
  scans_.prefetch_first_members(cells, cells_, s_.disk);
}

template <EventQueue Queue>
double BasicSimulation<Queue>::max_overlap() const {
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
        if (box_.periodic) ry = nearest_image(ry, box_.ly);
        worst = std::max(worst, box_.d - std::sqrt(rx * rx + ry * ry));
      });
    // walls and piston
    worst = std::max(worst, piston_.position(now_) + radius_ - xi);
    worst = std::max(worst, xi + radius_ - box_.lx);
    if (!box_.periodic) worst = std::max({worst, radius_ - yi, yi + radius_ - box_.ly});
  }
  return worst;
}

template class BasicSimulation<CalendarQueue>;
template class BasicSimulation<HeapQueue>;

}  // namespace granular::md
