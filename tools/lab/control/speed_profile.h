// The speed profiles the motion controllers share, as pure functions: a trapezoid timed to cover
// a distance (or an angle), and the speed from which the robot can still stop in what is left.
#ifndef ODOLAB_TOOLS_LAB_CONTROL_SPEED_PROFILE_H_
#define ODOLAB_TOOLS_LAB_CONTROL_SPEED_PROFILE_H_

#include <algorithm>
#include <cmath>

namespace odolab::tools {

struct ProfilePoint {
  double speed = 0.0;   // commanded now (m/s or rad/s)
  double left_s = 0.0;  // time until the profile ends; <= 0 once over
};

// Returns the trapezoid (a triangle when 'goal' is too short to reach 'max_speed') that covers
// 'goal' (m or rad, > 0) accelerating and decelerating at 'acceleration', 't_s' after its start.
inline ProfilePoint TimedTrapezoid(double goal, double max_speed, double acceleration, double t_s) {
  const double peak = std::min(max_speed, std::sqrt(goal * acceleration));
  const double duration = goal / peak + peak / acceleration;
  return {std::max(0.0, std::min({peak, acceleration * t_s, acceleration * (duration - t_s)})),
          duration - t_s};
}

// Returns the largest speed, at most 'max_speed', from which decelerating at 'deceleration'
// stops within 'left' (m or rad; none left gives 0).
inline double StoppingSpeed(double left, double max_speed, double deceleration) {
  return std::min(max_speed, std::sqrt(2.0 * deceleration * std::max(0.0, left)));
}

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CONTROL_SPEED_PROFILE_H_
