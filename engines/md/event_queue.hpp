// The event queue of the MD engine: one pending event per disk, keyed by its time, in an indexed
// binary min-heap (cost O(log N) per update; Pöschel & Schwager ch. 3 use the same structure).
// Interface kept tiny (reset / set / top) so that another queue (e.g. a calendar queue) can
// replace it. Ties are broken by disk index so that runs are reproducible bit for bit.
#pragma once
#include <cstdint>
#include <limits>
#include <vector>

namespace granular::md {

class EventQueue {
 public:
  void reset(std::size_t n) {
    heap_.resize(n);
    pos_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      heap_[i] = {std::numeric_limits<double>::infinity(), static_cast<std::int32_t>(i)};
      pos_[i] = static_cast<std::int32_t>(i);
    }
  }
  std::size_t size() const { return heap_.size(); }
  std::int32_t top() const { return heap_[0].id; }
  double top_time() const { return heap_[0].t; }
  double time(std::int32_t id) const { return heap_[pos_[id]].t; }

  // Sets the event time of disk id (up or down).
  void set(std::int32_t id, double t) {
    std::size_t p = static_cast<std::size_t>(pos_[id]);
    const Node node{t, id};
    if (p > 0 && less(node, heap_[(p - 1) / 2])) {
      do {  // sift up
        const std::size_t parent = (p - 1) / 2;
        if (!less(node, heap_[parent])) break;
        place(p, heap_[parent]);
        p = parent;
      } while (p > 0);
    } else {  // sift down
      const std::size_t n = heap_.size();
      for (;;) {
        std::size_t c = 2 * p + 1;
        if (c >= n) break;
        if (c + 1 < n && less(heap_[c + 1], heap_[c])) ++c;
        if (!less(heap_[c], node)) break;
        place(p, heap_[c]);
        p = c;
      }
    }
    place(p, node);
  }

 private:
  struct Node {
    double t;
    std::int32_t id;
  };
  static bool less(const Node& a, const Node& b) { return a.t < b.t || (a.t == b.t && a.id < b.id); }
  void place(std::size_t p, const Node& n) {
    heap_[p] = n;
    pos_[n.id] = static_cast<std::int32_t>(p);
  }
  std::vector<Node> heap_;
  std::vector<std::int32_t> pos_;
};

}  // namespace granular::md
