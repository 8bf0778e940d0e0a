// The relative pose error of a trajectory against the ground-truth relations of the SLAM
// benchmark of Kümmerle et al., "On measuring the accuracy of SLAM algorithms", Autonomous Robots
// 27 (2009): a relations file holds one relation per line,
//   timestamp1 timestamp2 x y z roll pitch yaw
// the pose of the robot at timestamp2 in its frame at timestamp1 (m, rad; in 2D z = roll =
// pitch = 0), the timestamps those of the log's laser lines (Cartographer's
// ground_truth/relations_text_file.cc reads the same eight fields). For each relation whose two
// timestamps are both among the estimate's, the error is
//   e = delta*^-1 (x_1^-1 x_2)
// and the metric the mean (and spread) of its translational and rotational parts, as the paper's
// eq. 2 (its mean squared errors) and the benchmark's tables (mean +- standard deviation).
#ifndef ODOLAB_MAPPER_RELATIONS_H_
#define ODOLAB_MAPPER_RELATIONS_H_

#include <string>
#include <vector>

#include "mapper/base/pose2.h"

namespace odolab::mapper {

struct Relation {
  int line = 0;  // in the file, for messages
  double t1_s = 0.0, t2_s = 0.0;
  base::Pose2 delta;  // the pose at t2 in the frame at t1
};

// Parses a relations file (blank lines and lines starting with '#' skipped). Throws
// base::InputError naming the file and line on a line that is not eight numbers, or on a
// relation outside the plane (z, roll or pitch beyond 1e-6).
std::vector<Relation> ParseRelations(const std::string& text, const std::string& file);
std::vector<Relation> ReadRelations(const std::string& path);

struct ErrorStats {
  double mean = 0.0, stddev = 0.0, mean_squared = 0.0, max = 0.0;
};
struct RelativePoseError {
  int relations = 0;  // in the file
  int used = 0;       // both timestamps found among the estimate's
  ErrorStats translation_m;
  ErrorStats rotation_rad;
};

// The error of the poses 'poses' (robot frame, one per entry of 'stamps_s') against
// 'relations'. A relation's timestamp matches an estimate's when they differ by at most
// 'tolerance_s' (the logs print microseconds); a timestamp held by several poses (a log's laser
// lines step backwards) matches the first.
RelativePoseError CompareToRelations(const std::vector<Relation>& relations,
                                     const std::vector<double>& stamps_s,
                                     const std::vector<base::Pose2>& poses,
                                     double tolerance_s = 1e-4);

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_RELATIONS_H_
