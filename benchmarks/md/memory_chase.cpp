// The memory of this machine as the MD event loop sees it: random accesses, one 64-byte line each,
// in huge-page memory like the engine's per-disk arrays (engines/md/support/huge_pages.hpp).
// (1) Latency against the size of the data: one dependent chain over a random cyclic permutation
//     of the lines (each load's address is the previous load's value, as in a queue's links).
// (2) Memory-level parallelism: K independent chains over the largest size, interleaved; the time
//     per access falls as K grows until the core's outstanding misses (its fill buffers) are all in
//     use. Beyond that point a loop is bound by lines per step x latency / parallelism, however its
//     prefetches are placed (Little's law) -- the bound in benchmarks/md/LOG.md (2026-12-12).
// Usage: md-memory-chase [MAX_MB] [HOPS]   (default 256 MB, 4 million hops per measurement)
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <vector>

#include "support/huge_pages.hpp"

using granular::md::HugePageAllocator;

namespace {

struct alignas(64) Line {
  std::uint32_t next;
  std::uint32_t pad[15];
};

// A random cycle through lines [0, n): line k's next is the one after it in a shuffled order.
void make_cycle(std::vector<Line, HugePageAllocator<Line>>& lines, std::size_t n, std::mt19937_64& rng) {
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), rng);
  for (std::size_t k = 0; k < n; ++k) lines[order[k]].next = order[(k + 1) % n];
}

// ns per access of `chains` interleaved chains, `hops` accesses in all.
template <int Chains>
double chase(const Line* lines, std::size_t n, std::size_t hops) {
  std::uint32_t at[Chains];
  for (int c = 0; c < Chains; ++c) at[c] = static_cast<std::uint32_t>((c * (n / Chains)) % n);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t h = 0; h < hops / Chains; ++h)
    for (int c = 0; c < Chains; ++c) at[c] = lines[at[c]].next;
  const auto t1 = std::chrono::steady_clock::now();
  std::uint32_t sink = 0;
  for (int c = 0; c < Chains; ++c) sink ^= at[c];
  if (sink == 0xFFFFFFFFu) std::puts("");  // (keeps the loads)
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(hops);
}

}  // namespace

int main(int argc, char** argv) {
  const std::size_t max_mb = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 256;
  const std::size_t hops = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 4000000;
  if (max_mb < 1 || hops < 64) {
    std::fprintf(stderr, "md-memory-chase: MAX_MB must be >= 1 and HOPS >= 64\n");
    return 2;
  }
  std::mt19937_64 rng(1);
  std::vector<Line, HugePageAllocator<Line>> lines((max_mb << 20) / sizeof(Line));
  std::printf("# (1) latency: one dependent chain\n# size_MB  ns_per_access\n");
  for (std::size_t mb = 1; mb <= max_mb; mb *= 2) {
    const std::size_t n = (mb << 20) / sizeof(Line);
    make_cycle(lines, n, rng);
    chase<1>(lines.data(), n, hops / 4);  // (warm-up: pages, TLB)
    std::printf("%9zu %14.1f\n", mb, chase<1>(lines.data(), n, hops));
  }
  const std::size_t n = lines.size();
  make_cycle(lines, n, rng);
  std::printf("# (2) parallelism: K independent chains over %zu MB\n# K  ns_per_access  accesses_in_flight(latency/ns_per_access)\n", max_mb);
  const double latency = chase<1>(lines.data(), n, hops);
  auto row = [&](int k, double ns) { std::printf("%3d %14.1f %12.1f\n", k, ns, latency / ns); };
  row(1, latency);
  row(2, chase<2>(lines.data(), n, hops));
  row(4, chase<4>(lines.data(), n, hops));
  row(6, chase<6>(lines.data(), n, hops));
  row(8, chase<8>(lines.data(), n, hops));
  row(12, chase<12>(lines.data(), n, hops));
  row(16, chase<16>(lines.data(), n, hops));
  row(24, chase<24>(lines.data(), n, hops));
  row(32, chase<32>(lines.data(), n, hops));
  return 0;
}
