// Log-odds arithmetic for occupancy grids: l(p) = ln(p / (1 - p)) and back. Store log-odds and
// clamp on every update so a cell can change its mind (OctoMap updateNodeLogOdds).
#ifndef ODOLAB_MAPPER_LOG_ODDS_H_
#define ODOLAB_MAPPER_LOG_ODDS_H_

#include <cmath>

namespace odolab::mapper {

// Returns the log-odds of probability 'p' in (0, 1).
inline double LogOdds(double p) { return std::log(p / (1.0 - p)); }

// Returns the probability of log-odds 'l'.
inline double Probability(double l) { return 1.0 / (1.0 + std::exp(-l)); }

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_LOG_ODDS_H_
