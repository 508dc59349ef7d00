// ReusePool: a lease gets back what the last lease left (its memory kept), as
// many objects are made as were leased at once, and leases from many threads
// never share one.
#include "common/reuse_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

namespace dancevo {
namespace {

struct Buffers {
  std::vector<double> values;
  bool in_use = false;
};

TEST(ReusePool, ALeaseGetsBackWhatTheLastLeft) {
  ReusePool<Buffers> pool;
  const double* kept = nullptr;
  {
    const auto lease = pool.lease();
    EXPECT_TRUE(lease->values.empty());  // a new one
    lease->values.assign(1000, 1.5);
    kept = lease->values.data();
  }
  const auto again = pool.lease();
  EXPECT_EQ(again->values.data(), kept);  // the same memory, not freed and taken again
  EXPECT_EQ(again->values.size(), 1000u);
}

TEST(ReusePool, LeasesAtOnceGetObjectsOfTheirOwn) {
  ReusePool<Buffers> pool;
  const auto first = pool.lease();
  const auto second = pool.lease();
  EXPECT_NE(&*first, &*second);
}

TEST(ReusePool, ThreadsNeverShareOneAndAsManyAreMadeAsWereLeasedAtOnce) {
  ReusePool<Buffers> pool;
  std::atomic<int> shared{0};
  std::vector<std::thread> threads;
  std::set<const Buffers*> seen;
  std::mutex seen_lock;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      for (int round = 0; round < 200; ++round) {
        const auto lease = pool.lease();
        if (lease->in_use) ++shared;
        lease->in_use = true;
        lease->values.push_back(round);
        std::this_thread::yield();
        lease->in_use = false;
        const std::lock_guard lock(seen_lock);
        seen.insert(&*lease);
      }
    });
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(shared.load(), 0);
  EXPECT_GE(seen.size(), 1u);
  EXPECT_LE(seen.size(), 4u);  // never more than the threads leasing at once
  std::size_t values = 0;
  std::vector<ReusePool<Buffers>::Lease> all;
  for (std::size_t n = 0; n < seen.size(); ++n) {
    all.emplace_back(pool.lease());
    values += all.back()->values.size();
  }
  EXPECT_EQ(values, 4u * 200u);  // every push landed in one of the kept objects
}

}  // namespace
}  // namespace dancevo
