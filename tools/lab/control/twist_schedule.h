// TwistSchedule: constant twists for given durations, one after another (open loop).
#ifndef ODOLAB_TOOLS_LAB_CONTROL_TWIST_SCHEDULE_H_
#define ODOLAB_TOOLS_LAB_CONTROL_TWIST_SCHEDULE_H_

#include <vector>

#include "tools/lab/control/controller.h"

namespace odolab::tools {

struct TwistSegment {
  base::Twist twist;
  double duration_s = 0.0;
};

class TwistSchedule : public Controller {
 public:
  explicit TwistSchedule(std::vector<TwistSegment> segments);
  base::Twist Command(const ControlInput& input) override;
  bool Done() const override { return done_; }

 private:
  std::vector<TwistSegment> segments_;
  bool started_ = false;
  double start_s_ = 0.0;
  bool done_ = false;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CONTROL_TWIST_SCHEDULE_H_
