// RotateInPlace: turn on the spot through N turns (negative: clockwise) with zero commanded
// forward speed, decelerating on sqrt(2 alpha theta) of the angle left, and stop by
//   truth:     the "laser pointer": stop when the true heading has turned N * 2 pi within the
//              tolerance (a pointer on the robot meeting a mark on the wall)
//   odometry:  when the robot's odometry says so
//   time:      after the time the profile takes (open loop)
// The angle is accumulated (unwrapped) from the pose source's heading changes.
#ifndef ODOLAB_TOOLS_LAB_CONTROL_ROTATE_IN_PLACE_H_
#define ODOLAB_TOOLS_LAB_CONTROL_ROTATE_IN_PLACE_H_

#include "tools/lab/control/controller.h"
#include "tools/lab/control/drive_straight.h"

namespace odolab::tools {

struct RotateInPlaceOptions {
  double turns = 1.0;
  double yaw_rate_radps = 1.0;
  double angular_acceleration_radps2 = 1.0;
  StopBy stop_by = StopBy::kTruth;
  double tolerance_rad = 0.002;  // about 0.1 degree: a laser dot 2 mm off a mark 1 m away
};

class RotateInPlace : public Controller {
 public:
  explicit RotateInPlace(const RotateInPlaceOptions& options);
  base::Twist Command(const ControlInput& input) override;
  bool Done() const override { return done_; }
  // The angle turned so far by the pose source, radians (signed).
  double turned_rad() const { return turned_; }

 private:
  RotateInPlaceOptions options_;
  Ramp ramp_;
  bool started_ = false;
  double start_s_ = 0.0;
  double last_yaw_ = 0.0;
  double turned_ = 0.0;
  double stopped_at_s_ = -1.0;
  bool done_ = false;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CONTROL_ROTATE_IN_PLACE_H_
