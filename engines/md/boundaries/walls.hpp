// The static walls (SPEC section 1): the far wall x = L_x and, unless y is periodic, the bottom and
// top walls y = 0 and y = L_y. Elastic: a disk whose centre comes within a radius of one reverses
// its normal velocity. (Where a disk meets them: boundaries/edges.hpp.)
#pragma once
#include "dynamics/disks.hpp"

namespace granular::md {

inline void reflect_from_far_wall(Disk& d) { d.vx = -d.vx; }
inline void reflect_from_side_wall(Disk& d) { d.vy = -d.vy; }

}  // namespace granular::md
