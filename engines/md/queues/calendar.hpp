// A calendar (bucket) event queue for the MD engine, after R. Brown (1988) "Calendar queues" and
// G. Paul (2007) "A complexity O(1) priority queue for event driven molecular dynamics
// simulations", J. Comput. Phys. 221, 615: one pending event per disk, events in time buckets of
// width w, a bucket list covering the next B·w of time and an overflow list beyond it. Set and pop
// cost O(1) on average when w is matched to the event rate, which the queue re-tunes itself once
// per sweep of the calendar ("year"). An EventQueue (queues/concepts.hpp) that also offers prefetch
// hints (PrefetchingQueue): its buckets hold the coming events in order, which the look-ahead
// (queues/look_ahead.hpp) reads. Ties broken by disk index, so results are reproducible bit for bit
// and identical to the heap's.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "support/huge_pages.hpp"
#include "queues/concepts.hpp"
#include "support/select.hpp"

namespace granular::md {

class CalendarQueue {
 public:
  // n ids, all at +inf; width: initial bucket width (re-tuned automatically); no event will be
  // earlier than t0.
  void reset(std::size_t n, double width = 1e-3, double t0 = 0.0) {
    std::size_t b = 1;
    while (b < 2 * n) b <<= 1;  // window of about two mean event times per disk
    mask_ = static_cast<std::int64_t>(b) - 1;
    head_.assign(b + 1, -1);  // buckets, then the overflow list
    e_.assign(n + 1, Entry{});  // + the scratch entry
    scratch_ = static_cast<std::int32_t>(n);
    set_width(width);
    cur_ = bucket_of(t0);
    year_start_time_ = t0;
    min_valid_ = false;
    hint_ = -1;
    pops_ = 0;
  }
  std::size_t size() const { return e_.size() - 1; }
  double time(std::int32_t id) const { return e_[id].t; }

  std::int32_t top() {
    if (!min_valid_) find_min();
    return min_id_;
  }
  double top_time() { return e_[top()].t; }
  // An id likely to be popped soon (another entry of the current bucket, else the first of the next
  // two buckets), or -1: a prefetch hint.
  std::int32_t hint() const { return hint_; }
  // Look-ahead for the caller's prefetches: the current bucket, and the first id of a bucket at or
  // after it (-1: empty). Bucket cur + k holds events about k events ahead (the width is tuned).
  std::int64_t current_bucket() const { return cur_; }
  std::int32_t first_in(std::int64_t bucket) const { return head_[static_cast<std::size_t>(bucket & mask_)]; }
  void prefetch_entry(std::int32_t id) const { __builtin_prefetch(&e_[id]); }
  // The list neighbours of id (whose entry should be in cache), which the next set(id) unlinks.
  void prefetch_links(std::int32_t id) const {
    const Entry& e = e_[id];
    __builtin_prefetch(&e_[e.next & ~(e.next >> 31)]);
    __builtin_prefetch(&e_[e.prev & ~(e.prev >> 31)]);
  }

  // The entry after id in its bucket (< 0: none).
  std::int32_t next_in_bucket(std::int32_t id) const { return e_[id].next; }
  // The list set(id, t) would link id into (a bucket, or the overflow list), its first entry (< 0:
  // none), and a fetch of that head (a random line of the calendar).
  std::size_t slot_for(double t) const { return t < kInf ? slot_of(t) : head_.size() - 1; }
  std::int32_t head(std::size_t slot) const { return head_[slot]; }
  void prefetch_head(std::size_t slot) const { __builtin_prefetch(&head_[slot]); }
  void prefetch_slot(double t) const {
    if (t < kInf) prefetch_head(slot_of(t));
  }

  void set(std::int32_t id, double t) {
    if (e_[id].next != kUnlinked) unlink(id);
    e_[id].t = t;
    link(id);
    // the minimum stays known unless it was id itself (re-keyed); id may become it (no branches:
    // which case applies is a coin flip)
    const double tm = e_[min_id_].t;
    const bool known = min_valid_ & (id != min_id_);
    const bool earlier = (t < tm) | ((t == tm) & (id < min_id_));
    min_id_ = select(known & earlier, id, min_id_);
    min_valid_ = known;
  }

 private:
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  // next == kUnlinked: in no list. prev < 0: first of list -prev - 1 (a bucket slot, or the
  // overflow list, the last slot), so that no separate field is needed to unlink it.
  static constexpr std::int32_t kUnlinked = -2;
  static constexpr double kPerBucket = 1.0;  // events per bucket the width is tuned to
  // Per id: time and list links, 16 bytes (four to a cache line).
  struct alignas(16) Entry {
    double t = kInf;
    std::int32_t next = kUnlinked, prev = -1;
  };
  static_assert(sizeof(Entry) == 16);

  void set_width(double w) {
    w_ = w;
    inv_w_ = 1.0 / w;
  }
  std::int64_t bucket_of(double t) const { return static_cast<std::int64_t>(std::floor(t * inv_w_)); }
  // The list a finite time t goes to: its bucket within the calendar window, else the overflow list.
  std::size_t slot_of(double t) const {
    std::int64_t a = bucket_of(t);
    if (a < cur_) a = cur_;  // earlier than the current bucket (clock set back by a sample): keep it first
    return select(a - cur_ <= mask_, static_cast<std::uint64_t>(a & mask_), head_.size() - 1);
  }
  // Puts id into its bucket (or the overflow list, or nowhere if its time is +inf).
  void link(std::int32_t id) {
    Entry& e = e_[id];
    const double t = e.t;
    if (!(t < kInf)) {
      e.next = kUnlinked;
      return;
    }
    // (selects, not branches: whether a bucket is empty, or an entry first in it, is a coin flip;
    // writes that would go to no entry go to the scratch entry)
    const std::size_t slot = slot_of(t);
    e.prev = -static_cast<std::int32_t>(slot) - 1;
    e.next = head_[slot];
    e_[select(e.next >= 0, e.next, scratch())].prev = id;
    head_[slot] = id;
  }
  void unlink(std::int32_t id) {
    Entry& e = e_[id];
    const std::int32_t prev = e.prev, next = e.next;
    *select(prev >= 0, &e_[prev & ~(prev >> 31)].next, &head_[static_cast<std::size_t>(select(prev < 0, -prev - 1, 0))]) = next;
    e_[select(next >= 0, next, scratch())].prev = prev;
    e.next = kUnlinked;
  }
  std::int32_t scratch() const { return scratch_; }  // (the last entry)
  // Moves every overflow event now inside the calendar window [cur, cur + B) into its bucket.
  void spill_overflow() {
    std::int32_t id = head_.back();
    head_.back() = -1;
    while (id >= 0) {
      const std::int32_t nx = e_[id].next;
      e_[id].next = kUnlinked;
      link(id);
      id = nx;
    }
  }
  void find_min() {
    std::int64_t empty = 0;  // buckets found empty since the calendar was last refilled
    for (;;) {
      const std::int32_t first = head_[static_cast<std::size_t>(cur_ & mask_)];
      if (first >= 0) {
        std::int32_t best = first;
        double tb = e_[first].t;
        for (std::int32_t id = e_[first].next; id >= 0; id = e_[id].next)
          if (e_[id].t < tb || (e_[id].t == tb && id < best)) {
            best = id;
            tb = e_[id].t;
          }
        min_id_ = best;
        min_valid_ = true;
        ++pops_;
        // The next pops come from the following buckets: start fetching their first entries now,
        // while the caller processes this event (prefetches only, no effect on the order).
        hint_ = -1;
        for (std::int64_t k = 2; k >= 1; --k) {  // (no branches: whether a bucket is empty is a coin flip)
          const std::int32_t h = head_[static_cast<std::size_t>((cur_ + k) & mask_)];
          __builtin_prefetch(&e_[h >= 0 ? h : 0]);
          hint_ = h >= 0 ? h : hint_;
        }
        // ... unless this bucket holds another entry: that one comes first
        const std::int32_t other = select(best != first, first, e_[first].next);
        hint_ = select(other >= 0, other, hint_);
        return;
      }
      if (++empty > mask_) {  // a whole calendar empty: jump to the earliest overflow event
        if (head_.back() < 0) {  // nothing pending anywhere: every time is +inf
          min_id_ = 0;
          min_valid_ = true;
          return;
        }
        double tmin = kInf;
        for (std::int32_t id = head_.back(); id >= 0; id = e_[id].next) tmin = std::min(tmin, e_[id].t);
        cur_ = bucket_of(tmin);
        spill_overflow();
        empty = 0;
        continue;
      }
      ++cur_;
      if ((cur_ & mask_) == 0) {
        new_year();  // (refills buckets from the overflow list, or rebuilds: they are unseen again)
        empty = 0;
      }
    }
  }
  // Once per sweep: re-tune the width to about one event per bucket, then refill from overflow.
  void new_year() {
    const double now = cur_ * w_;
    const double span = now - year_start_time_;
    if (pops_ > 64 && span > 0) {
      const double target = kPerBucket * span / static_cast<double>(pops_);
      if (target < 0.5 * w_ || target > 2.0 * w_) {
        rebuild(target, now);
        return;
      }
    }
    year_start_time_ = now;
    pops_ = 0;
    spill_overflow();
  }
  void rebuild(double width, double now) {
    set_width(width);
    cur_ = bucket_of(now);
    year_start_time_ = cur_ * w_;
    pops_ = 0;
    std::fill(head_.begin(), head_.end(), -1);
    for (std::size_t id = 0; id < size(); ++id) {
      e_[id].next = kUnlinked;
      link(static_cast<std::int32_t>(id));
    }
  }

  std::vector<Entry, HugePageAllocator<Entry>> e_;
  std::vector<std::int32_t, HugePageAllocator<std::int32_t>> head_;
  std::int64_t mask_ = 0, cur_ = 0;
  double w_ = 1.0, inv_w_ = 1.0, year_start_time_ = 0.0;
  bool min_valid_ = false;
  std::int32_t min_id_ = 0;
  std::int32_t hint_ = -1;
  std::int32_t scratch_ = 0;
  std::uint64_t pops_ = 0;
};

static_assert(PrefetchingQueue<CalendarQueue>);

}  // namespace granular::md
