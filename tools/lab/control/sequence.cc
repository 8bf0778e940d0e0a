#include "tools/lab/control/sequence.h"

#include "tools/lab/control/rotate_in_place.h"

namespace odolab::tools {

Sequence::Sequence(std::vector<std::unique_ptr<Controller>> steps) : steps_(std::move(steps)) {}

base::Twist Sequence::Command(const ControlInput& input) {
  while (current_ < steps_.size()) {
    const base::Twist twist = steps_[current_]->Command(input);
    if (!steps_[current_]->Done()) return twist;
    ++current_;  // the next step starts at this same tick
  }
  return {};
}

std::unique_ptr<Controller> MakeSquarePath(const SquarePathOptions& options) {
  std::vector<std::unique_ptr<Controller>> steps;
  for (int leg = 0; leg < 4; ++leg) {
    DriveStraightOptions straight;
    straight.distance_m = options.side_m;
    straight.speed_mps = options.speed_mps;
    straight.stop_by = options.stop_by;
    steps.push_back(std::make_unique<DriveStraight>(straight));
    RotateInPlaceOptions turn;
    turn.turns = options.direction == Direction::kCounterClockwise ? 0.25 : -0.25;
    turn.yaw_rate_radps = options.yaw_rate_radps;
    turn.stop_by = options.stop_by;
    steps.push_back(std::make_unique<RotateInPlace>(turn));
  }
  return std::make_unique<Sequence>(std::move(steps));
}

}  // namespace odolab::tools
