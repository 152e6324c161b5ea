// The events of a disk in the event-driven MD engine (SPEC section 3): a disk-disk collision, a cell
// crossing (one of four directions), a static wall (far, bottom, top) or the piston; and the counts of
// the events processed, by type.
#pragma once
#include <cstdint>

namespace granular::md {

enum class EventKind : std::uint8_t {
  None, Collision, CellLeft, CellRight, CellDown, CellUp, FarWall, BottomWall, TopWall, Piston
};

// The cell step of an event (a crossing's direction; 0, 0 for the others), by table lookup: the
// direction of a crossing is a coin flip, a branch on it would be mispredicted half the time.
struct CellStep {
  int dx, dy;
};
inline CellStep cell_step(EventKind kind) {
  static constexpr CellStep kSteps[10] = {{0, 0}, {0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}, {0, 0}, {0, 0}, {0, 0}, {0, 0}};
  return kSteps[static_cast<int>(kind)];
}

struct Counters {
  std::uint64_t events = 0, collisions = 0, inelastic = 0, cell_crossings = 0, wall_hits = 0,
                piston_hits = 0, stale = 0;
};

}  // namespace granular::md
