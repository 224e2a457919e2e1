#include "engines/dem/thread_team.h"

#include <chrono>

namespace granbox::dem {
namespace {

inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// How long a member spins before it sleeps: longer than the serial work between two passes
// of a step, short against what the run does between samples.
constexpr auto kSpin = std::chrono::microseconds(200);

}  // namespace

ThreadTeam::ThreadTeam(int threads) : threads_(threads < 1 ? 1 : threads) {
  workers_.reserve(threads_ - 1);
  for (int m = 1; m < threads_; ++m) workers_.emplace_back([this, m] { work(m); });
}

ThreadTeam::~ThreadTeam() {
  if (workers_.empty()) return;
  stop_ = true;
  generation_.fetch_add(1, std::memory_order_seq_cst);
  wake(generation_);
  for (std::thread &w : workers_) w.join();
}

void ThreadTeam::wait_change(const std::atomic<std::uint32_t> &value, std::uint32_t seen) {
  const auto deadline = std::chrono::steady_clock::now() + kSpin;
  for (int spins = 0;; ++spins) {
    if (value.load(std::memory_order_acquire) != seen) return;
    cpu_relax();
    if ((spins & 255) == 255 && std::chrono::steady_clock::now() > deadline) break;
  }
  // Dekker with wake(): the waker changes value then reads sleepers_; this side counts itself
  // in sleepers_ then reads value (in wait), both sequentially consistent: one sees the other.
  sleepers_.fetch_add(1, std::memory_order_seq_cst);
  while (value.load(std::memory_order_seq_cst) == seen) value.wait(seen, std::memory_order_seq_cst);
  sleepers_.fetch_sub(1, std::memory_order_seq_cst);
}

void ThreadTeam::wake(std::atomic<std::uint32_t> &value) {
  if (sleepers_.load(std::memory_order_seq_cst) > 0) value.notify_all();
}

void ThreadTeam::work(int member) {
  std::uint32_t seen = 0;
  for (;;) {
    wait_change(generation_, seen);
    seen = generation_.load(std::memory_order_acquire);
    if (stop_) return;
    call_(job_, member);
    if (running_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      finished_.fetch_add(1, std::memory_order_seq_cst);
      wake(finished_);
    }
  }
}

void ThreadTeam::run_erased(void *job, Call call) {
  job_ = job, call_ = call;
  running_.store(threads_ - 1, std::memory_order_relaxed);
  const std::uint32_t finished = finished_.load(std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_seq_cst);  // publishes job_, call_, running_
  wake(generation_);
  call(job, 0);
  wait_change(finished_, finished);
}

void ThreadTeam::barrier() {
  const std::uint32_t round = barrier_round_.load(std::memory_order_acquire);
  if (arrived_.fetch_add(1, std::memory_order_acq_rel) == threads_ - 1) {
    arrived_.store(0, std::memory_order_relaxed);
    barrier_round_.fetch_add(1, std::memory_order_seq_cst);
    wake(barrier_round_);
  } else {
    wait_change(barrier_round_, round);
  }
}

}  // namespace granbox::dem
