// The scan matcher's benchmark workload, shared by `odolab bench` and tests/bench/mapper_bench:
// the 256 scans of TurtlebotScans() (bench.h), each matched against the 5 cm `default`-preset
// map of all of them at their true poses, from a prediction 6 cm and 0.08 rad off, at the
// matcher's defaults (window +-0.1 m and +-0.2 rad, sigma 5 cm), its likelihood field built per
// scan as `odolab map` does.
#ifndef ODOLAB_TOOLS_BENCH_MATCH_SCANS_H_
#define ODOLAB_TOOLS_BENCH_MATCH_SCANS_H_

#include <cstdint>

namespace odolab::tools {

// Matches 'count' scans (cycling through the set, from scan 'first'): the fast search
// (ScanMatcher::Match) or the plain one (CorrelativeSearchReference, then Refine). Returns how
// many were matched back to within 1 cm and 5 mrad of the truth.
std::int64_t MatchTurtlebotScans(bool fast, std::int64_t first, std::int64_t count);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_BENCH_MATCH_SCANS_H_
