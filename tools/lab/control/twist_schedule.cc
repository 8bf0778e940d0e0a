#include "tools/lab/control/twist_schedule.h"

namespace odolab::tools {

TwistSchedule::TwistSchedule(std::vector<TwistSegment> segments) : segments_(std::move(segments)) {}

base::Twist TwistSchedule::Command(const ControlInput& input) {
  if (!started_) {
    started_ = true;
    start_s_ = input.t_s;
  }
  double elapsed = input.t_s - start_s_;
  for (const TwistSegment& segment : segments_) {
    if (elapsed < segment.duration_s) return segment.twist;
    elapsed -= segment.duration_s;
  }
  done_ = true;
  return {};
}

}  // namespace odolab::tools
