// The two event queues (indexed 4-ary heap and calendar queue) against each other and against a
// brute-force minimum, under the access pattern of the scheduler: the top is re-keyed to a later
// time, other keys move up or down, some become +inf, time spans vary by orders of magnitude.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "queues/calendar.hpp"
#include "queues/heap.hpp"

using namespace granular::md;

namespace {
// The two queues, given the same keys.
struct BothQueues {
  HeapQueue heap;
  CalendarQueue cal;
  BothQueues(std::size_t n, double width) {
    heap.reset(n);
    cal.reset(n, width, 0.0);
  }
  void set(std::size_t i, double t) {
    heap.set(static_cast<std::int32_t>(i), t);
    cal.set(static_cast<std::int32_t>(i), t);
  }
};
}  // namespace

TEST(EventQueues, AgreeWithBruteForce) {
  const std::size_t n = 500;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  BothQueues q(n, 1e-3);
  HeapQueue& heap = q.heap;
  CalendarQueue& cal = q.cal;
  std::vector<double> key(n, std::numeric_limits<double>::infinity());
  auto rekey = [&](std::size_t i, double t) {
    key[i] = t;
    q.set(i, t);
  };
  double now = 0.0;
  for (std::size_t i = 0; i < n; ++i) rekey(i, now + u(rng));
  for (int step = 0; step < 200000; ++step) {
    // brute-force minimum, ties by index
    std::size_t best = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (key[i] < key[best]) best = i;
    ASSERT_EQ(heap.top(), static_cast<std::int32_t>(best)) << "step " << step;
    ASSERT_EQ(cal.top(), static_cast<std::int32_t>(best)) << "step " << step;
    ASSERT_EQ(cal.top_time(), key[best]);
    now = key[best];
    // the event rate changes over the run, so the calendar must re-tune its width
    const double scale = step < 100000 ? 1.0 : 1e-3;
    rekey(best, u(rng) < 0.01 ? std::numeric_limits<double>::infinity() : now + scale * u(rng));
    const std::size_t other = static_cast<std::size_t>(u(rng) * n);
    if (u(rng) < 0.5) rekey(other, now + scale * u(rng) * u(rng));
    if (u(rng) < 0.01) {  // an exact tie with the current time
      rekey(other, now);
    }
    if (u(rng) < 0.001) rekey(other, now + 1e3 * u(rng));  // far future: overflow list
    // keep every disk alive: revive +inf keys now and then
    const std::size_t third = static_cast<std::size_t>(u(rng) * n);
    if (!(key[third] < std::numeric_limits<double>::infinity())) rekey(third, now + scale * u(rng));
  }
}

TEST(EventQueues, AllInfiniteReturnsInfinity) {
  CalendarQueue cal;
  cal.reset(10, 1e-3, 0.0);
  EXPECT_EQ(cal.top_time(), std::numeric_limits<double>::infinity());
  cal.set(3, 5.0);
  EXPECT_EQ(cal.top(), 3);
  cal.set(3, std::numeric_limits<double>::infinity());
  EXPECT_EQ(cal.top_time(), std::numeric_limits<double>::infinity());
}

TEST(EventQueues, CrowdedBucketsStillAgree) {
  // Bursts of events far closer together than the bucket width (dense clusters, exact ties), so
  // that a bucket holds many of them: the order must stay that of the heap.
  const std::size_t n = 300;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  BothQueues q(n, 1e-2);
  const HeapQueue& heap = q.heap;
  CalendarQueue& cal = q.cal;
  double now = 0.0;
  auto rekey = [&](std::size_t i, double t) { q.set(i, t); };
  for (std::size_t i = 0; i < n; ++i) rekey(i, 1.0 + 1e-9 * std::floor(10 * u(rng)));  // ten distinct times
  for (int step = 0; step < 100000; ++step) {
    ASSERT_EQ(cal.top(), heap.top()) << "step " << step;
    ASSERT_EQ(cal.top_time(), heap.top_time()) << "step " << step;
    now = heap.top_time();
    const std::size_t i = static_cast<std::size_t>(heap.top());
    // mostly a burst right after now (same bucket), sometimes a normal step, now and then a tie
    const double r = u(rng);
    rekey(i, r < 0.7 ? now + 1e-9 * u(rng) : (r < 0.95 ? now + u(rng) : now));
    if (u(rng) < 0.3) rekey(static_cast<std::size_t>(u(rng) * n), now + 1e-9 * u(rng));
  }
}

// A handful of disks: the whole calendar (2 n buckets) is often empty, the next event sits in the
// overflow list or in buckets just refilled from it, widths re-tune, times jump by orders of
// magnitude. The calendar must still agree with the heap at every step (it once counted the empty
// buckets seen before a refill and jumped past the refilled ones).
TEST(EventQueues, FewEntriesAndLongJumpsAgree) {
  {  // the case that showed it: disk 1's event refilled into the calendar, then skipped
    BothQueues q(2, 1.0);
    q.set(0, 0.5);
    q.set(1, 1.5);
    q.set(static_cast<std::size_t>(q.heap.top()), 100.0);
    q.set(static_cast<std::size_t>(q.cal.top()), 6.5);
    EXPECT_EQ(q.cal.top(), q.heap.top());
    EXPECT_EQ(q.cal.top_time(), q.heap.top_time());
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (const std::size_t n : {2, 3, 5, 17}) {
    BothQueues q(n, 1.0);
    for (std::size_t i = 0; i < n; ++i) q.set(i, 2.0 * u(rng));
    for (int step = 0; step < 20000; ++step) {
      ASSERT_EQ(q.cal.top(), q.heap.top()) << "n " << n << " step " << step;
      ASSERT_EQ(q.cal.top_time(), q.heap.top_time()) << "n " << n << " step " << step;
      const double now = q.heap.top_time();
      const double r = u(rng);
      const double ahead = r < 0.6 ? u(rng) : (r < 0.9 ? 10.0 * u(rng) : 1e3 * u(rng));
      q.set(static_cast<std::size_t>(q.heap.top()), now + ahead);
      if (u(rng) < 0.2) q.set(static_cast<std::size_t>(u(rng) * n), now + 100.0 * u(rng) * u(rng));
    }
  }
}

// The calendar's look-ahead accessors name the list an entry goes to: after set(id, t), id heads the
// list slot_for(t) (a bucket, or the overflow list beyond the window), and the entry it was linked
// in front of follows it.
TEST(CalendarQueue, SlotForIsTheListSetLinksInto) {
  const std::size_t n = 2000;
  CalendarQueue cal;
  cal.reset(n, 1e-3, 0.0);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int step = 0; step < 20000; ++step) {
    const auto id = static_cast<std::int32_t>(rng() % n);
    // mostly inside the window (2 n buckets of width 1e-3 from the current one), some far beyond
    const double t = cal.top_time() < std::numeric_limits<double>::infinity() && step % 7 == 0
                         ? cal.top_time() + 100.0 * u(rng)
                         : (cal.top_time() < std::numeric_limits<double>::infinity() ? cal.top_time() : 0.0) + 2.0 * u(rng);
    const std::size_t slot = cal.slot_for(t);
    const std::int32_t before = cal.head(slot);
    cal.set(id, t);
    ASSERT_EQ(cal.head(slot), id) << "step " << step;
    if (before != id) {
      ASSERT_EQ(cal.next_in_bucket(id), before) << "step " << step;
    }
    if (step % 3 == 0) cal.set(cal.top(), cal.top_time() + 1e-3 * u(rng));  // pops move the window on
  }
}
