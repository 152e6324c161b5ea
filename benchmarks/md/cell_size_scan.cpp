// Cost of the MD event loop against the cell size, measured within one run: an equilibrium gas
// is re-gridded to each size in turn, segment after segment, so that every size sees the same load
// of a shared machine (runs of separate processes drift by 20-40 % here); each size with the scans'
// single-precision pre-test and without it. Prints, per size and scan, the median and the lowest
// CPU ns per collision over the segments, and events per collision.
// Used to fit the cost model of engines/md/cells/cell_size.cpp.
// Usage: cell_size_scan [-L] [-H] N ETA LY SEGMENT ROUNDS SIZE...   (sizes in the units of SPEC section 1;
// -L: each variant also with the look-ahead prefetching of large runs on and off; -H: also without
// the cell crossings' hysteresis)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "support/cpu_time.hpp"
#include "setup/setup.hpp"
#include "scheduler/simulation.hpp"

using namespace granular;
using namespace granular::md;

constexpr double kSettle = 1.0;  // time run unmeasured after each regrid

int main(int argc, char** argv) {
  // -L: every variant also with the look-ahead prefetching on and off (else as the engine sets it)
  bool both_look_ahead = false, both_hysteresis = false;
  for (; argc > 1 && (std::string(argv[1]) == "-L" || std::string(argv[1]) == "-H"); --argc, ++argv)
    (std::string(argv[1]) == "-L" ? both_look_ahead : both_hysteresis) = true;
  if (argc < 7) {
    std::fprintf(stderr, "usage: cell_size_scan [-L] [-H] N ETA LY SEGMENT ROUNDS SIZE...\n");
    return 2;
  }
  const std::size_t n = std::strtoul(argv[1], nullptr, 10);
  const double eta = std::atof(argv[2]), ly = std::atof(argv[3]), segment = std::atof(argv[4]);
  const int rounds = std::atoi(argv[5]);
  std::vector<double> sizes;
  for (int k = 6; k < argc; ++k) sizes.push_back(std::atof(argv[k]));
  const Box box = gas_box(n, eta, ly, false);
  Simulation sim(box, CollisionRule{1.0, 0.0, 0.0, false}, 0.0, sizes[0], random_disks(box, n, 1), 0.0);
  sim.advance_to(5.0);  // relax the initial equal speeds
  struct Variant {
    double size;
    bool prefilter, look_ahead, hysteresis;
  };
  std::vector<Variant> variants;
  for (const double size : sizes)
    for (const bool prefilter : {true, false})
      for (const bool look_ahead : {sim.look_ahead, !sim.look_ahead})
        for (const bool hysteresis : {true, false})
          if ((both_look_ahead || look_ahead == sim.look_ahead) && (both_hysteresis || hysteresis))
            variants.push_back({size, prefilter, look_ahead, hysteresis});
  const std::size_t runs = variants.size();
  std::vector<std::vector<double>> cost(runs);
  std::vector<double> events(runs, 0.0), collisions(runs, 0.0);
  double t = sim.now();
  for (int r = 0; r < rounds; ++r) {
    for (std::size_t k = 0; k < runs; ++k) {
      sim.set_prefilter(variants[k].prefilter ? Simulation::Prefilter::On : Simulation::Prefilter::Off);
      sim.look_ahead = variants[k].look_ahead;
      sim.set_hysteresis(variants[k].hysteresis ? kCellHysteresis : 0.0, variants[k].size);  // (re-grids)
      // A regrid puts every disk in the middle of its hysteresis band, so its first crossing comes
      // late: let that pass (one mean free time) before measuring.
      sim.advance_to(t += kSettle);
      const Counters before = sim.counters;
      const double c0 = process_cpu_seconds();
      sim.advance_to(t += segment);
      const double c1 = process_cpu_seconds();
      const double coll = static_cast<double>(sim.counters.collisions - before.collisions);
      cost[k].push_back(1e9 * (c1 - c0) / coll);
      events[k] += static_cast<double>(sim.counters.events - before.events);
      collisions[k] += coll;
    }
  }
  std::printf("# N %zu eta %g ly %g d %g: %d rounds of %g per variant\n"
              "# size  size/d  pretest  look-ahead  hysteresis  median_ns  lowest_ns  events/collision\n", n, eta, ly, box.d, rounds, segment);
  for (std::size_t k = 0; k < runs; ++k) {
    std::vector<double> c = cost[k];
    std::sort(c.begin(), c.end());
    const Variant& v = variants[k];
    std::printf("%8.4f %7.2f %7s %11s %11s %10.0f %10.0f %8.2f\n", v.size, v.size / box.d, v.prefilter ? "on" : "off",
                v.look_ahead ? "on" : "off", v.hysteresis ? "on" : "off", c[c.size() / 2], c.front(), events[k] / collisions[k]);
  }
  return 0;
}
