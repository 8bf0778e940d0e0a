// DriveStraight: drive forward (or back, for a negative distance) with zero commanded yaw rate,
// on a trapezoidal speed profile, and stop by time, by odometry or by truth.
//   stop by time:      the profile is played open loop for the time it takes to cover the distance
//   stop by odometry:  decelerate on sqrt(2 a d) of the distance left by the robot's odometry
//   stop by truth:     the same with the true distance (a tape measure on the floor)
// Distance is measured along the heading at the start, from the start position.
#ifndef ODOLAB_TOOLS_LAB_CONTROL_DRIVE_STRAIGHT_H_
#define ODOLAB_TOOLS_LAB_CONTROL_DRIVE_STRAIGHT_H_

#include "tools/lab/control/controller.h"

namespace odolab::tools {

enum class StopBy { kTime, kOdometry, kTruth };

struct DriveStraightOptions {
  double distance_m = 1.0;
  double speed_mps = 0.2;
  double acceleration_mps2 = 0.2;  // gentle: well inside the traction limit of a tile floor
  StopBy stop_by = StopBy::kOdometry;
};

class DriveStraight : public Controller {
 public:
  explicit DriveStraight(const DriveStraightOptions& options);
  base::Twist Command(const ControlInput& input) override;
  bool Done() const override { return done_; }

 private:
  DriveStraightOptions options_;
  Ramp ramp_;
  bool started_ = false;
  double start_s_ = 0.0;
  base::Pose2 start_odometry_;
  base::Pose2 start_truth_;
  double stopped_at_s_ = -1.0;
  bool done_ = false;
};

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CONTROL_DRIVE_STRAIGHT_H_
