// Summary statistics of repeated trials: mean, sample standard deviation, and the 95 % confidence
// interval of the mean from Student's t distribution.
#ifndef ODOLAB_TOOLS_LAB_CALIBRATION_STATISTICS_H_
#define ODOLAB_TOOLS_LAB_CALIBRATION_STATISTICS_H_

#include <vector>

namespace odolab::tools {

struct Summary {
  int n = 0;
  double mean = 0.0;
  double stddev = 0.0;  // sample (n - 1); 0 for a single trial
  double ci95_lo = 0.0;
  double ci95_hi = 0.0;  // mean +- t(0.975, n - 1) stddev / sqrt(n); the mean itself for n = 1
};

// Returns the two-sided 97.5 % quantile of Student's t with 'dof' degrees of freedom (dof >= 1):
// a table to 30, then the Cornish-Fisher expansion (error < 1e-4).
double StudentT975(int dof);

Summary Summarize(const std::vector<double>& values);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_LAB_CALIBRATION_STATISTICS_H_
