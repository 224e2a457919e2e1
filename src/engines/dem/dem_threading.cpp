// How the dem engine's two parallel loops share a step (work_split.h): thread t
// takes the disks [body_split_[t], body_split_[t+1]) and the pair slots whose
// first disk is in [contact_split_[t], contact_split_[t+1]), each split balanced by
// its own loop's time. The list is sorted by first disk, so each thread's slots are
// one contiguous range; results do not depend on the splits (every slot and every
// disk is written by one thread only).
#include <algorithm>

#include "engines/dem/dem_engine_impl.h"
#include "engines/dem/work_split.h"

namespace granbox::dem {

void DemEngine::split_slots() {
  for (int t = 0; t <= threads_; ++t)
    slot_split_[t] = static_cast<int>(
        std::lower_bound(list_.first.begin(), list_.first.end(), contact_split_[t]) -
        list_.first.begin());
}

void DemEngine::rebalance() {
  rebalance_split(body_split_, busy_);
  rebalance_split(contact_split_, contact_busy_);
  std::fill(busy_.begin(), busy_.end(), 0.0);
  std::fill(contact_busy_.begin(), contact_busy_.end(), 0.0);
  balance_steps_ = 0;
}

}  // namespace granbox::dem
