// Sampling and output of the MD engine (SPEC sections 3 and 7); see sampler.hpp.
#include "sampling/sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "closures.hpp"

namespace granular::md {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
std::size_t bins(double length, double width) {
  return static_cast<std::size_t>(std::ceil(length / width - 1e-9));
}
// Per strip and output time: count, collisions, inelastic (int32); five moments, two virial sums,
// dissipation and eight derived fields (double). The 2D field: a bin per disk and output time, and
// the counts per bin made from them when written (int32). Per output time: 13 diagnostics. Per disk
// of a snapshot: x, y, vx, vy and the disk coordinate written with them.
constexpr double kStripBytes = 3 * 4 + 16 * 8, kInt = 4, kDiagnosticBytes = 13 * 8, kSnapshotDiskBytes = 5 * 8;
}  // namespace

OutputBytes output_bytes(const Box& box, const SamplerConfig& c, std::size_t n) {
  const double strips = static_cast<double>(bins(box.lx, c.dx)), rows = static_cast<double>(bins(box.ly, c.dx));
  const double records = static_cast<double>(c.records);
  return {kStripBytes * strips * records, kInt * (strips * rows + static_cast<double>(n)) * records,
          kSnapshotDiskBytes * static_cast<double>(n) * static_cast<double>(c.snapshots), kDiagnosticBytes * records};
}

Sampler::Sampler(const Box& box, const SamplerConfig& config, std::size_t n)
    : box_(box), c_(config), n_(n), ns_(bins(box.lx, config.dx)), ny2_(bins(box.ly, config.dx)) {
  tally_.dx = c_.dx;
  tally_.resize(ns_);
  const std::size_t cells = ns_ * c_.records;
  for (auto* v : {&count_, &collisions_, &inelastic_}) v->reserve(cells);
  for (auto* v : {&sum_vx_, &sum_vy_, &sum_vxx_, &sum_vyy_, &sum_vxy_, &virial_xx_, &virial_yy_, &dissipation_, &density_,
                  &ux_, &uy_, &T_, &Txx_, &Tyy_, &p_, &pxx_})
    v->reserve(cells);
  field_bins_.reserve(c_.records * n_);
  times_.reserve(c_.records);
  for (auto* v : {&diag_.time, &diag_.kinetic_energy, &diag_.piston_work, &diag_.dissipated, &diag_.collisions,
                  &diag_.inelastic_collisions, &diag_.events, &diag_.cell_crossings, &diag_.wall_hits,
                  &diag_.piston_hits, &diag_.stale_events, &diag_.wall_seconds, &diag_.cell_size})
    v->reserve(c_.records);
  snapshots_.reserve(c_.snapshots);
}

void Sampler::reset(double t) {
  tally_.clear();
  interval_start_ = t;
}

void Sampler::set_origin(const Simulation& sim) {
  origin_ = sim.counters;
  origin_work_ = sim.piston_work;
  origin_dissipated_ = sim.dissipated;
}

void Sampler::record(const Simulation& sim, double t, double wall_seconds) {
  const Disks& s = sim.disks();
  const double xp = sim.piston_position(t);
  times_.push_back(t);
  // Raw moments per strip (piston-frame velocities), and the bins of the 2D field.
  std::vector<Moments> moments(ns_);
  const std::size_t b0 = field_bins_.size();
  field_bins_.resize(b0 + s.size());
  std::int32_t* const bins = field_bins_.data() + b0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = s[i].x_at(t) - xp;
    double y = s[i].y_at(t);
    if (box_.periodic) y -= box_.ly * std::floor(y / box_.ly);
    const double vx = s[i].vx - c_.up, vy = s[i].vy;
    const std::size_t k = std::min(static_cast<std::size_t>(std::max(x, 0.0) / c_.dx), ns_ - 1);
    const std::size_t j = std::min(static_cast<std::size_t>(std::max(y, 0.0) / c_.dx), ny2_ - 1);
    Moments& a = moments[k];
    a.n += 1;
    a.sx += vx;
    a.sy += vy;
    a.sxx += vx * vx;
    a.syy += vy * vy;
    a.sxy += vx * vy;
    bins[i] = static_cast<std::int32_t>(k * ny2_ + j);
  }
  record_strips(moments, xp, t);
  record_diagnostics(sim, t, wall_seconds);
  reset(t);
}

void Sampler::record_strips(const std::vector<Moments>& moments, double xp, double t) {
  const double dt = t - interval_start_;
  states_.assign(ns_, StripState{0, 0, 0, 0});
  // This output time's row of each series (the derived fields NaN unless the strip has disks).
  auto row = [this](auto& series, auto fill) {
    series.resize(series.size() + ns_, fill);
    return series.data() + series.size() - ns_;
  };
  std::int32_t *count = row(count_, 0), *collisions = row(collisions_, 0), *inelastic = row(inelastic_, 0);
  double *sx = row(sum_vx_, 0.0), *sy = row(sum_vy_, 0.0), *sxx = row(sum_vxx_, 0.0), *syy = row(sum_vyy_, 0.0),
         *sxy = row(sum_vxy_, 0.0), *dissipation = row(dissipation_, 0.0), *vxx = row(virial_xx_, 0.0),
         *vyy = row(virial_yy_, 0.0), *density = row(density_, 0.0);
  double *ux = row(ux_, kNaN), *uy = row(uy_, kNaN), *T = row(T_, kNaN), *Txx = row(Txx_, kNaN), *Tyy = row(Tyy_, kNaN),
         *p = row(p_, kNaN), *pxx = row(pxx_, kNaN);
  for (std::size_t k = 0; k < ns_; ++k) {
    const Moments& a = moments[k];
    count[k] = static_cast<std::int32_t>(a.n);
    sx[k] = a.sx;
    sy[k] = a.sy;
    sxx[k] = a.sxx;
    syy[k] = a.syy;
    sxy[k] = a.sxy;
    collisions[k] = tally_.collisions[k];
    inelastic[k] = tally_.inelastic[k];
    dissipation[k] = tally_.dissipation[k];
    vxx[k] = tally_.jxrx[k];
    vyy[k] = tally_.jyry[k];
    // Area of the strip inside the box: the far wall is at x' = L_x - x_p.
    const double width = std::clamp(box_.lx - xp - k * c_.dx, 0.0, c_.dx);
    const double area = width * box_.ly;
    if (area <= 0.0) continue;  // (density 0, the rest NaN)
    density[k] = a.n / area / c_.n1;
    if (a.n == 0) continue;
    const double u = a.sx / a.n, w = a.sy / a.n;
    const double txx = a.sxx / a.n - u * u, tyy = a.syy / a.n - w * w;  // m <c_x²>, m = 1
    ux[k] = u;
    uy[k] = w;
    states_[k] = {a.n, a.n / area, 0.5 * (txx + tyy), u + c_.up};
    Txx[k] = txx / kT1;
    Tyy[k] = tyy / kT1;
    T[k] = 0.5 * (txx + tyy) / kT1;
    // Pressure tensor: kinetic n<c_a c_a> plus collisional Σ J_a r_a / (A Δt); no interval (t = 0
    // of a run without thermalisation), no collisional part: NaN rather than the kinetic part alone.
    const double Pxx = a.n * txx / area + tally_.jxrx[k] / (area * dt);
    const double Pyy = a.n * tyy / area + tally_.jyry[k] / (area * dt);
    pxx[k] = dt > 0 ? Pxx / c_.p1 : kNaN;
    p[k] = dt > 0 ? 0.5 * (Pxx + Pyy) / c_.p1 : kNaN;
  }
}

void Sampler::record_diagnostics(const Simulation& sim, double t, double wall_seconds) {
  // (counts cumulative from t = 0)
  const Counters& k = sim.counters;
  diag_.time.push_back(t);
  diag_.kinetic_energy.push_back(sim.kinetic_energy());
  diag_.piston_work.push_back(sim.piston_work - origin_work_);
  diag_.dissipated.push_back(sim.dissipated - origin_dissipated_);
  diag_.collisions.push_back(static_cast<double>(k.collisions - origin_.collisions));
  diag_.inelastic_collisions.push_back(static_cast<double>(k.inelastic - origin_.inelastic));
  diag_.events.push_back(static_cast<double>(k.events - origin_.events));
  diag_.cell_crossings.push_back(static_cast<double>(k.cell_crossings - origin_.cell_crossings));
  diag_.wall_hits.push_back(static_cast<double>(k.wall_hits - origin_.wall_hits));
  diag_.piston_hits.push_back(static_cast<double>(k.piston_hits - origin_.piston_hits));
  diag_.stale_events.push_back(static_cast<double>(k.stale - origin_.stale));
  diag_.wall_seconds.push_back(wall_seconds);
  diag_.cell_size.push_back(sim.cell_size());
}

void Sampler::snapshot(const Simulation& sim, double t) {
  const Disks& s = sim.disks();
  const double xp = sim.piston_position(t);
  Snapshot snap{t, {}, {}, {}, {}};
  snap.x.resize(s.size());
  snap.y.resize(s.size());
  snap.vx.resize(s.size());
  snap.vy.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    double y = s[i].y_at(t);
    if (box_.periodic) y -= box_.ly * std::floor(y / box_.ly);
    snap.x[i] = s[i].x_at(t) - xp;
    snap.y[i] = y;
    snap.vx[i] = s[i].vx - c_.up;
    snap.vy[i] = s[i].vy;
  }
  snapshots_.push_back(std::move(snap));
}

std::vector<std::int32_t> Sampler::field2d() const {
  const std::size_t bins = ns_ * ny2_;
  std::vector<std::int32_t> field(times_.size() * bins, 0);
  for (std::size_t r = 0; r < times_.size(); ++r) {
    std::int32_t* counts = field.data() + r * bins;
    for (std::size_t i = r * n_; i < (r + 1) * n_; ++i) ++counts[field_bins_[i]];
  }
  return field;
}

void Sampler::write(H5Group& root) const {
  std::vector<double> x(ns_), y(ny2_);
  for (std::size_t k = 0; k < ns_; ++k) x[k] = (k + 0.5) * c_.dx;
  for (std::size_t j = 0; j < ny2_; ++j) y[j] = (j + 0.5) * c_.dx;
  const std::string L = "lambda1", U = "u_rms1", TU = "lambda1/u_rms1";
  {
    auto g = root.group("profiles");
    g.coordinate("time", times_, TU, "time since the piston started");
    g.coordinate("x", x, L, "strip centre, distance from the piston face (piston frame)");
    const std::vector<std::string> tx{"time", "x"};
    g.variable("count", tx, count_, "1", "disks in the strip");
    g.variable("sum_vx", tx, sum_vx_, U, "sum of piston-frame v_x");
    g.variable("sum_vy", tx, sum_vy_, U, "sum of v_y");
    g.variable("sum_vxx", tx, sum_vxx_, "u_rms1^2", "sum of v_x^2 (piston frame)");
    g.variable("sum_vyy", tx, sum_vyy_, "u_rms1^2", "sum of v_y^2");
    g.variable("sum_vxy", tx, sum_vxy_, "u_rms1^2", "sum of v_x v_y (piston frame)");
    g.variable("sum_virial_xx", tx, virial_xx_, "m u_rms1 lambda1",
               "collisional virial sum of J_x r_x over (t_{k-1}, t_k], by contact point");
    g.variable("sum_virial_yy", tx, virial_yy_, "m u_rms1 lambda1",
               "collisional virial sum of J_y r_y over (t_{k-1}, t_k], by contact point");
    g.variable("density", tx, density_, "rho1", "density rho/rho1");
    g.variable("ux", tx, ux_, U, "mean x velocity, piston frame");
    g.variable("uy", tx, uy_, U, "mean y velocity");
    g.variable("T", tx, T_, "T1", "granular temperature T/T1");
    g.variable("Txx", tx, Txx_, "T1", "T_xx/T1");
    g.variable("Tyy", tx, Tyy_, "T1", "T_yy/T1");
    g.variable("p", tx, p_, "p1", "measured pressure (kinetic + collisional virial), p/p1");
    g.variable("pxx", tx, pxx_, "p1", "measured P_xx/p1");
    g.variable("collisions", tx, collisions_, "1", "collisions in (t_{k-1}, t_k], by contact point");
    g.variable("inelastic_collisions", tx, inelastic_, "1", "inelastic collisions in (t_{k-1}, t_k]");
    g.variable("dissipation", tx, dissipation_, "m u_rms1^2", "energy dissipated in (t_{k-1}, t_k]");
  }
  {
    auto g = root.group("field2d");
    g.coordinate("time", times_, TU, "time since the piston started");
    g.coordinate("x", x, L, "bin centre, distance from the piston face");
    g.coordinate("y", y, L, "bin centre");
    g.variable("count", {"time", "x", "y"}, field2d(), "1", "disks per bin");
    g.attribute("bin", c_.dx);
  }
  {
    auto g = root.group("snapshots");
    for (std::size_t i = 0; i < snapshots_.size(); ++i) {
      const Snapshot& s = snapshots_[i];
      auto h = g.group(std::to_string(i));
      std::vector<double> disk(s.x.size());
      for (std::size_t k = 0; k < disk.size(); ++k) disk[k] = static_cast<double>(k);
      h.coordinate("disk", disk, "1", "disk index");
      h.variable("x", {"disk"}, s.x, L, "distance from the piston face");
      h.variable("y", {"disk"}, s.y, L, "y");
      h.variable("vx", {"disk"}, s.vx, U, "v_x, piston frame");
      h.variable("vy", {"disk"}, s.vy, U, "v_y");
      h.attribute("time", s.time);
    }
  }
  {
    auto g = root.group("diagnostics");
    g.coordinate("time", diag_.time, TU, "time since the piston started");
    const std::vector<std::string> t{"time"};
    g.variable("kinetic_energy", t, diag_.kinetic_energy, "m u_rms1^2", "total kinetic energy (lab frame)");
    g.variable("piston_work", t, diag_.piston_work, "m u_rms1^2", "cumulative work of the piston on the gas");
    g.variable("dissipated", t, diag_.dissipated, "m u_rms1^2", "cumulative energy dissipated");
    g.variable("collisions", t, diag_.collisions, "1", "cumulative disk-disk collisions");
    g.variable("inelastic_collisions", t, diag_.inelastic_collisions, "1", "cumulative inelastic collisions");
    g.variable("events", t, diag_.events, "1", "cumulative events of every type");
    g.variable("cell_crossings", t, diag_.cell_crossings, "1", "cumulative cell-crossing events");
    g.variable("wall_hits", t, diag_.wall_hits, "1", "cumulative static-wall events");
    g.variable("piston_hits", t, diag_.piston_hits, "1", "cumulative piston events");
    g.variable("stale_events", t, diag_.stale_events, "1", "cumulative invalidated events");
    g.variable("wall_seconds", t, diag_.wall_seconds, "s", "wall-clock seconds since the start");
    g.variable("cell_size", t, diag_.cell_size, "lambda1", "side of the cell grid during the last interval");
  }
}

}  // namespace granular::md
