// An event queue of the MD engine (queues/concepts.hpp, EventQueue): one pending event per disk,
// keyed by its time, in an indexed 4-ary min-heap (cost O(log N) per update; the four children of a
// node share one cache line). Ties are broken by disk index, so runs are reproducible bit for bit and
// identical to those of the calendar queue. It knows nothing of the events after the first, so it
// offers no prefetch hints (no look-ahead).
#pragma once
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "queues/concepts.hpp"

namespace granular::md {

class HeapQueue {
 public:
  void reset(std::size_t n, double /*width*/ = 0, double /*t0*/ = 0) {
    n_ = n;
    store_.assign(n + kOffset + 4, Node{std::numeric_limits<double>::infinity(), -1});
    pos_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      node(i) = {std::numeric_limits<double>::infinity(), static_cast<std::int32_t>(i)};
      pos_[i] = static_cast<std::int32_t>(i);
    }
  }
  std::size_t size() const { return n_; }
  std::int32_t top() const { return node(0).id; }
  double top_time() const { return node(0).t; }
  double time(std::int32_t id) const { return node(pos_[id]).t; }

  // Sets the event time of disk id (up or down).
  void set(std::int32_t id, double t) {
    std::size_t p = static_cast<std::size_t>(pos_[id]);
    const Node nd{t, id};
    if (p > 0 && less(nd, node((p - 1) / 4))) {
      do {  // sift up
        const std::size_t parent = (p - 1) / 4;
        if (!less(nd, node(parent))) break;
        place(p, node(parent));
        p = parent;
      } while (p > 0);
    } else {  // sift down
      for (;;) {
        const std::size_t c0 = 4 * p + 1;
        if (c0 >= n_) break;
        std::size_t c = c0;
        const std::size_t cend = c0 + 4 < n_ ? c0 + 4 : n_;
        for (std::size_t k = c0 + 1; k < cend; ++k)
          if (less(node(k), node(c))) c = k;
        if (!less(node(c), nd)) break;
        place(p, node(c));
        p = c;
      }
    }
    place(p, nd);
  }

 private:
  struct Node {
    double t;
    std::int32_t id;
  };
  // Node p lives at store_[p + kOffset]: children 4p+1..4p+4 then start at a multiple of 4.
  static constexpr std::size_t kOffset = 3;
  Node& node(std::size_t p) { return store_[p + kOffset]; }
  const Node& node(std::size_t p) const { return store_[p + kOffset]; }
  static bool less(const Node& a, const Node& b) { return a.t < b.t || (a.t == b.t && a.id < b.id); }
  void place(std::size_t p, const Node& n) {
    node(p) = n;
    pos_[n.id] = static_cast<std::int32_t>(p);
  }
  std::size_t n_ = 0;
  std::vector<Node> store_;
  std::vector<std::int32_t> pos_;
};

static_assert(EventQueue<HeapQueue>);

}  // namespace granular::md
