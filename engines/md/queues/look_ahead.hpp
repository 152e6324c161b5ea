// Look-ahead prefetching for a queue that knows its coming events (a PrefetchingQueue): events come
// in time order from anywhere in the box, so each one's data would be a chain of cache (at large N,
// DRAM) misses: queue entry, disk, cell rows, the disks in them, the bucket it goes to next. A
// frontier kAhead buckets ahead hands each bucket's first two disks, once, to three stages (the
// third for the first disk only), each using what the one before brought in. Prefetches only: no
// effect on results.
//
// The queue side is here; the disk side is the scheduler's (Events below), called inline:
//   fetch(id)             the disk's line and event kind
//   fetch_around(id)      the cell rows around where its event happens
//   next_time(id, t)      the time of its next event after the pending one at t (a crossing keeps
//                         its velocity and candidate, so that is known but for the new cells' disks)
//   fetch_scan_data(id)   what the scan after its event will read first
#pragma once
#include <cstddef>
#include <cstdint>

#include "queues/concepts.hpp"

namespace granular::md {

class LookAhead {
 public:
  template <PrefetchingQueue Queue, class Events>
  [[gnu::always_inline]] void prefetch(const Queue& queue, const Events& events) {
    const std::int64_t cur = queue.current_bucket();
    if (swept_ < cur + kNear || swept_ > cur + kAhead) swept_ = cur + kNear;  // after a jump of the clock
    auto fetch_event = [&](std::int32_t h) {  // a disk's line, event kind and queue entry
      const std::int32_t id = h & ~(h >> 31);  // (disk 0 for none: no branch)
      events.fetch(id);
      queue.prefetch_entry(id);
      return id;
    };
    while (swept_ < cur + kAhead) {
      const std::int64_t b = ++swept_;
      // (1) kAhead buckets ahead: the bucket's first disk; a bucket later, from its entry, the second
      // (a third of the events are not the first of their bucket)
      ring_[b & kRing].first = fetch_event(queue.first_in(b));
      Bucket& behind = ring_[(b - 1) & kRing];
      behind.second = fetch_event(queue.next_in_bucket(behind.first));
      // (2) kMid ahead: the cells around where the events happen, the queue neighbours, and the
      // bucket the first disk will go to next
      Bucket& mid = ring_[(b - (kAhead - kMid)) & kRing];
      for (const std::int32_t m : {mid.first, mid.second}) {
        events.fetch_around(m);
        queue.prefetch_links(m);
      }
      mid.slot = queue.slot_for(events.next_time(mid.first, queue.time(mid.first)));
      queue.prefetch_head(mid.slot);
      // (3) kNear ahead: what the scans will read of the first event's cells, and the entry its
      // disk will be linked in front of
      const Bucket& near = ring_[(b - (kAhead - kNear)) & kRing];
      events.fetch_scan_data(near.first);
      const std::int32_t h = queue.head(near.slot);
      queue.prefetch_entry(h & ~(h >> 31));
    }
  }

 private:
  // Stages 1, 2, 3 at these many buckets (about events) ahead.
  static constexpr int kAhead = 12, kMid = 6, kNear = 3, kRing = 15;
  struct Bucket {
    std::int32_t first = 0, second = 0;  // the bucket's first two disks (0 for none)
    std::size_t slot = 0;                // the queue slot the first one likely goes to next
  };
  std::int64_t swept_ = 0;  // last bucket handed to stage 1
  Bucket ring_[kRing + 1];  // per bucket (mod kRing + 1)
};

}  // namespace granular::md
