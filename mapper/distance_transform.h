// Exact Euclidean distance transform of a binary grid (Felzenszwalb & Huttenlocher, "Distance
// Transforms of Sampled Functions", Theory of Computing 8, 2012): for every cell, the distance in
// cells to the nearest marked cell (+inf when no cell is marked).
#ifndef ODOLAB_MAPPER_DISTANCE_TRANSFORM_H_
#define ODOLAB_MAPPER_DISTANCE_TRANSFORM_H_

#include <cstdint>
#include <vector>

namespace odolab::mapper {

// 'marked' is row-major width x height; returns the distances, same layout.
std::vector<double> DistanceTransform(const std::vector<std::uint8_t>& marked, int width,
                                      int height);

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_DISTANCE_TRANSFORM_H_
