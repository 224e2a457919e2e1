#include "render/frame_schedule.h"

#include <cmath>
#include <stdexcept>

namespace granbox::render {

FrameSchedule::FrameSchedule(double every_s, double first_s)
    : every_(every_s), first_(first_s), next_(first_s) {
  if (!(every_s > 0) || !std::isfinite(every_s))
    throw std::invalid_argument("frame interval 'every' must be a positive number of seconds");
}

bool FrameSchedule::due(double time_s) {
  const double tolerance = 1e-9 * every_;  // sample times accumulate rounding errors
  if (time_s + tolerance < next_) return false;
  const double periods = std::floor((time_s + tolerance - first_) / every_);
  next_ = first_ + (periods + 1) * every_;
  return true;
}

}  // namespace granbox::render
