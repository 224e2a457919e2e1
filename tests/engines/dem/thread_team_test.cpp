// The dem engine's thread team (engines/dem/thread_team.h): every member runs its job once per
// pass, the barrier holds every member until all have reached it, and the team survives
// passes far apart (its members asleep) and being destroyed asleep or busy.
#include "engines/dem/thread_team.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>
#include <vector>

namespace granbox::dem {
namespace {

TEST(ThreadTeam, EveryMemberRunsItsJobOncePerPass) {
  for (int threads : {1, 2, 3}) {
    ThreadTeam team(threads);
    EXPECT_EQ(team.size(), threads);
    std::vector<int> runs(threads, 0);
    for (int pass = 0; pass < 2000; ++pass) team.run([&](int m) { ++runs[m]; });
    for (int m = 0; m < threads; ++m) EXPECT_EQ(runs[m], 2000) << "member " << m;
  }
}

TEST(ThreadTeam, TheBarrierHoldsEveryMemberUntilAllArrive) {
  constexpr int kThreads = 3;
  ThreadTeam team(kThreads);
  std::atomic<int> before{0};
  std::atomic<int> early{0};  // members that passed the barrier before all had arrived
  for (int pass = 0; pass < 500; ++pass) {
    before = 0;
    team.run([&](int m) {
      if (m == pass % kThreads) std::this_thread::sleep_for(std::chrono::microseconds(50));
      before.fetch_add(1);
      team.barrier();
      if (before.load() != kThreads) early.fetch_add(1);
    });
  }
  EXPECT_EQ(early.load(), 0);
}

TEST(ThreadTeam, PassesFarApartWakeSleepingMembers) {
  ThreadTeam team(2);
  std::vector<int> runs(2, 0);
  for (int pass = 0; pass < 5; ++pass) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));  // past the spin: members sleep
    team.run([&](int m) {
      ++runs[m];
      team.barrier();
    });
  }
  EXPECT_EQ(runs[0], 5);
  EXPECT_EQ(runs[1], 5);
}

TEST(ThreadTeam, AResultIsSeenByTheCallerAfterTheRun) {
  ThreadTeam team(2);
  std::vector<double> out(2, 0.0);
  for (int pass = 1; pass <= 1000; ++pass) {
    team.run([&](int m) { out[m] = pass * (m + 1); });
    ASSERT_EQ(out[0], pass);
    ASSERT_EQ(out[1], 2.0 * pass);
  }
}

TEST(ThreadTeam, IsDestroyedWhileItsMembersSleepOrSpin) {
  { ThreadTeam team(2); }  // never ran
  {
    ThreadTeam team(2);
    team.run([](int) {});
  }  // members spinning
  {
    ThreadTeam team(2);
    team.run([](int) {});
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }  // members asleep
  SUCCEED();
}

}  // namespace
}  // namespace granbox::dem
