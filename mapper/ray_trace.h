// Grid cells crossed by a beam, two ways:
//   BresenhamLine   the 8-connected line between two cells, both ends included, exactly as
//                   scikit-image's skimage.draw.line (which the ROB521 lab mapper used)
//   TraceRay        every cell the segment between two points passes through, in order, start
//                   and end cells included: the exact 4-connected traversal of Amanatides & Woo
//                   ("A Fast Voxel Traversal Algorithm for Ray Tracing", 1987), as OctoMap's
//                   computeRayKeys
#ifndef ODOLAB_MAPPER_RAY_TRACE_H_
#define ODOLAB_MAPPER_RAY_TRACE_H_

#include <vector>

namespace odolab::mapper {

struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell&) const = default;
};

// Appends to 'out' the cells of the 8-connected Bresenham line from 'from' to 'to', both ends
// included (|dx| or |dy| + 1 cells, the major axis stepping one cell at a time).
void BresenhamLine(const Cell& from, const Cell& to, std::vector<Cell>& out);

// Appends to 'out' the cells that the segment from (x0, y0) to (x1, y1) passes through, in grid
// units (cell (i, j) spans [i, i+1) x [j, j+1)), from the start's cell to the end's cell.
void TraceRay(double x0, double y0, double x1, double y1, std::vector<Cell>& out);

}  // namespace odolab::mapper

#endif  // ODOLAB_MAPPER_RAY_TRACE_H_
