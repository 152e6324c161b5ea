# Plausible bugs of the MD engine, one per entry: (id, file under engines/md/, exact text, its mutant,
# what it does). Used by tests/mutation/run_md.py; an entry whose text no longer occurs once is stale.
M = [
# the collision rule (SPEC section 1)
("R1", "dynamics/collision_rule.hpp", "if (!(g_n > ustar)) return 1.0;", "if (!(g_n >= ustar)) return 1.0;", "threshold g_n > u* as >="),
("R2", "dynamics/collision_rule.hpp", "return eps;\n", "return eps * eps;\n", "restitution applied as eps^2"),
("R3", "dynamics/collision_rule.hpp", "0.25 * (1.0 - e * e) * g_n * g_n", "0.5 * (1.0 - e * e) * g_n * g_n", "dissipated energy factor 1/2 instead of 1/4"),
("R4", "dynamics/collision_rule.hpp", "(now - last_i < tc || now - last_j < tc)", "(now - last_i < tc)", "TC model tests only the first disk"),
("R5", "dynamics/collision_rule.hpp", "{ return 2.0 * up - vx; }", "{ return -vx; }", "piston reflects in the lab frame"),
# the collision (scheduler/simulation.cpp, dynamics/collision_rule.hpp)
("C1", "scheduler/simulation.cpp", ": rule.restitution(g_n, now_, -1e300, -1e300);",
 ": rule.restitution(std::hypot(a.vx - b.vx, a.vy - b.vy), now_, -1e300, -1e300);", "threshold on |g| instead of g_n"),
("C2", "dynamics/collision_rule.hpp", "  i.vx -= out.impulse * nx;", "  i.vx -= 2.0 * out.impulse * nx;", "impulse doubled on one component"),
("C3", "scheduler/simulation.cpp", "  if (box_.periodic) ry = nearest_image(ry, box_.ly);\n  const double dist", "  const double dist", "periodic minimum image dropped in the collision"),
("C4", "scheduler/simulation.cpp", "if (!(g_n > 0.0)) {", "if (false) {", "separating-pair guard removed"),
("C5", "scheduler/simulation.cpp", "const double xc = 0.5 * (a.x + b.x) - piston_.position(now_);", "const double xc = 0.5 * (a.x + b.x);", "virial tallied at the lab-frame contact point"),
("C6", "scheduler/simulation.cpp", "out.impulse * nx * rx, out.impulse * ny * ry,", "out.impulse * nx * rx, out.impulse * nx * rx,", "J_y r_y tallied as J_x r_x"),
("C7", "scheduler/simulation.cpp", "if (rule.tc > 0) s_.last[i] = s_.last[j] = now_;", "if (rule.tc > 0 && out.inelastic) s_.last[i] = s_.last[j] = now_;", "TC time kept only for inelastic collisions"),
("C8", "scheduler/simulation.cpp", "if (e.partner < 0 || s_[e.partner].count != e.partner_count) {", "if (e.partner < 0) {", "stale collision carried out (partner counter not compared)"),
# the cells' crossing hysteresis (cells/cell_size.hpp, boundaries/edges.hpp)
("H1", "cells/cell_size.hpp", "inline constexpr double kCellHysteresis = 0.98;", "inline constexpr double kCellHysteresis = 1.3;", "hysteresis band wider than (L - d) / 2"),
("H2", "boundaries/edges.hpp", "{cx > 0 ? cx * cells.wx - hx : -kNever, EventKind::CellLeft}", "{cx > 0 ? cx * cells.wx + hx : -kNever, EventKind::CellLeft}", "left edge moved into the cell instead of past it"),
("H3", "boundaries/edges.hpp", "{first ? (periodic ? -hy : radius_) : cy * cells.wy - hy,", "{first ? (periodic ? 0.0 : radius_) : cy * cells.wy - hy,", "periodic wrap at the seam, not past it (harmless: every disk stays within its band)"),
("H4", "cells/cell_size.cpp", "return std::max(u / L, speed / (L + h * L * speed / diffusion));", "return std::max(u / L, speed / L);", "cost model ignores the hysteresis"),
# prediction
("P1", "dynamics/prediction.hpp", "const double t = c / (-b + std::sqrt(disc));", "const double t = (-b + std::sqrt(disc)) / (b * b - disc) * c;", "contact time: the later root"),
("P2", "dynamics/prediction.hpp", "const double t = (x - r - xp) / closing;", "const double t = (x - xp) / closing;", "piston contact without the radius"),
# sampling (SPEC section 3)
("S1", "sampling/sampler.cpp", "const double dt = t - interval_start_;", "const double dt = t;", "collisional pressure over t, not the output interval"),
("S2", "sampling/sampler.cpp", "const double width = std::clamp(box_.lx - xp - k * c_.dx, 0.0, c_.dx);",
 "const double width = std::clamp(box_.lx - xp - k * c_.dx, 0.0, c_.dx) > 0 ? c_.dx : 0.0;", "the partial last strip counted whole"),
("S3", "sampling/sampler.cpp", "const double txx = a.sxx / a.n - u * u, tyy = a.syy / a.n - w * w;", "const double txx = a.sxx / a.n, tyy = a.syy / a.n;", "temperature without the mean velocity"),
("S4", "sampling/sampler.cpp", "const double Pxx = a.n * txx / area + tally_.jxrx[k] / (area * dt);", "const double Pxx = a.n * txx / area + 0.5 * tally_.jxrx[k] / (area * dt);", "collisional p_xx halved"),
# set-up
("U1", "setup/setup.cpp", "const double a = 2.0 * std::numbers::pi * rng.uniform();", "const double a = std::numbers::pi * rng.uniform();", "initial directions only in [0, pi)"),
("U2", "setup/setup.cpp", "            if (box.periodic) ry -= box.ly * std::round(ry / box.ly);\n", "", "placement ignores the periodic image"),
]
