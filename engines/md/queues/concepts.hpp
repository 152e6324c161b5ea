// What the scheduler needs of an event queue (one pending event per disk, keyed by its time), and
// what a queue offers on top if it knows which events come next: hints the look-ahead
// (queues/look_ahead.hpp) uses to prefetch their data. Queues: queues/heap.hpp (EventQueue) and
// queues/calendar.hpp (PrefetchingQueue). Ties must be broken by disk index, so that every queue
// gives the same run bit for bit.
#pragma once
#include <concepts>
#include <cstddef>
#include <cstdint>

namespace granular::md {

template <class Q>
concept EventQueue = requires(Q q, const Q cq, std::size_t n, std::int32_t id, double t) {
  q.reset(n, t, t);  // n ids, all at +inf; an initial bucket width (if it has buckets); no event before t0
  q.set(id, t);      // the event time of id, up or down (+inf: none)
  { q.top() } -> std::same_as<std::int32_t>;  // the id of the earliest event
  { q.top_time() } -> std::same_as<double>;
  { cq.time(id) } -> std::same_as<double>;
  { cq.size() } -> std::same_as<std::size_t>;
};

template <class Q>
concept PrefetchingQueue = EventQueue<Q> && requires(const Q q, std::int32_t id, double t, std::int64_t bucket,
                                                     std::size_t slot) {
  { q.hint() } -> std::same_as<std::int32_t>;              // an id likely popped soon (-1: none)
  { q.current_bucket() } -> std::same_as<std::int64_t>;    // bucket k ahead: about k events ahead
  { q.first_in(bucket) } -> std::same_as<std::int32_t>;    // its first id (-1: empty)
  { q.next_in_bucket(id) } -> std::same_as<std::int32_t>;  // the id after id in its bucket (< 0: none)
  { q.slot_for(t) } -> std::same_as<std::size_t>;          // the list set(id, t) links into
  { q.head(slot) } -> std::same_as<std::int32_t>;
  q.prefetch_entry(id);  // fetches: an id's entry, its list neighbours, a list head, the slot of t
  q.prefetch_links(id);
  q.prefetch_head(slot);
  q.prefetch_slot(t);
};

}  // namespace granular::md
