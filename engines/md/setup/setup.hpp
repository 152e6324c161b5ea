// Initial state of SPEC section 3: random non-overlapping positions (random sequential addition on
// a bin grid), all speeds equal to u_rms1 = 1 with uniformly random directions. Seeded with a
// portable generator (mt19937_64 and explicit bit-to-double conversion), so a seed gives the same
// disks on every platform.
#pragma once
#include <cstdint>
#include <random>
#include <stdexcept>

#include "dynamics/disks.hpp"

namespace granular::md {

class Random {
 public:
  explicit Random(std::uint64_t seed) : g_(seed) {}
  double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }  // [0, 1)
 private:
  std::mt19937_64 g_;
};

// The highest packing fraction granular-md sets up: random sequential addition jams near η = 0.547
// (Hinrichsen, Feder & Jøssang 1986) and slows down long before; 0.53 was placed in seconds.
inline constexpr double kMaxSetupPacking = 0.53;

// The box of SPEC section 3 for n disks at packing fraction eta and height ly: diameter d(eta),
// length L_x = n / (n(eta) ly).
Box gas_box(std::size_t n, double eta, double ly, bool periodic);

// Random sequential addition could not place the disks: η too high for it (it jams near 0.547), or,
// between reflective walls a few d apart, lower (η = 0.5 fails at L_y = 3.5 d).
struct SetupJammed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// n disks in box; throws SetupJammed if random addition cannot place them.
Disks random_disks(const Box& box, std::size_t n, std::uint64_t seed);

}  // namespace granular::md
