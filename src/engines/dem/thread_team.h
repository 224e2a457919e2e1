#pragma once
// The dem engine's team of threads for its two parallel loops: threads - 1 workers started
// once, and the calling thread as member 0. A pass hands every member its job and waits for
// them; between the two loops the members meet at a barrier. Members wait by spinning for a
// short while, then sleep (std::atomic wait), so a pass of a few tens of microseconds starts
// and ends without a system call: an OpenMP parallel region with a barrier makes three (futex
// wakes), each several microseconds on a virtual machine, a quarter of a small pass.
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

namespace granbox::dem {

class ThreadTeam {
 public:
  explicit ThreadTeam(int threads);  // threads >= 1; starts threads - 1 workers
  ~ThreadTeam();                     // stops and joins them
  ThreadTeam(const ThreadTeam &) = delete;
  ThreadTeam &operator=(const ThreadTeam &) = delete;

  int size() const { return threads_; }

  // Calls job(member) on every member (member 0 on the calling thread) and returns when all
  // have returned.
  template <class F>
  void run(F &&job) {
    if (threads_ == 1) return job(0);
    run_erased(&job, [](void *f, int member) { (*static_cast<F *>(f))(member); });
  }

  // Inside run: returns when every member has reached it.
  void barrier();

 private:
  using Call = void (*)(void *, int);
  void run_erased(void *job, Call call);
  void work(int member);
  // Waits until value leaves seen: spins, then sleeps (counted in sleepers_).
  void wait_change(const std::atomic<std::uint32_t> &value, std::uint32_t seen);
  void wake(std::atomic<std::uint32_t> &value);

  int threads_;
  void *job_ = nullptr;
  Call call_ = nullptr;
  bool stop_ = false;
  std::atomic<std::uint32_t> generation_{0};  // one more per pass (and at the stop)
  std::atomic<int> running_{0};               // workers still in the current pass
  std::atomic<std::uint32_t> finished_{0};    // one more per pass, when running_ reaches 0
  std::atomic<int> arrived_{0};               // members at the barrier
  std::atomic<std::uint32_t> barrier_round_{0};
  std::atomic<int> sleepers_{0};  // members inside a std::atomic wait
  std::vector<std::thread> workers_;
};

}  // namespace granbox::dem
