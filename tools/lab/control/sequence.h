// Sequence: controllers run one after another (a drive script, a UMBmark square).
#ifndef ODOLAB_TOOLS_LAB_CONTROL_SEQUENCE_H_
#define ODOLAB_TOOLS_LAB_CONTROL_SEQUENCE_H_

#include <memory>
#include <vector>

#include "tools/lab/control/controller.h"
#include "tools/lab/control/drive_straight.h"

namespace odolab::tools {

class Sequence : public Controller {
 public:
  explicit Sequence(std::vector<std::unique_ptr<Controller>> steps);
  base::Twist Command(const ControlInput& input) override;
  bool Done() const override { return current_ >= steps_.size(); }
  std::size_t current_step() const { return current_; }

 private:
  std::vector<std::unique_ptr<Controller>> steps_;
  std::size_t current_ = 0;
};

enum class Direction { kClockwise, kCounterClockwise };

struct SquarePathOptions {
  double side_m = 4.0;  // UMBmark's 4 m square
  Direction direction = Direction::kCounterClockwise;
  double speed_mps = 0.2;
  double yaw_rate_radps = 0.5;
  StopBy stop_by = StopBy::kOdometry;  // UMBmark: the robot drives the square by its odometry
};

// Returns four legs of 'side_m', each followed by an on-the-spot quarter turn (left for
// counter-clockwise, right for clockwise), ending where it started with the start heading.
std::unique_ptr<Controller> MakeSquarePath(const SquarePathOptions& options);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CONTROL_SEQUENCE_H_
