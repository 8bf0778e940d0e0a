// The grid's memory on a sparse run: what `odolab bench` and mapper_bench report of a map whose
// bounding box is far larger than what its scans observed.
//
// The run: a square grid at 5 cm, 'side_m' on a side; the robot drives a square loop of 0.8 of
// the side, centred (so that no two stretches of it share the rows' pages), a scan every 0.5 m,
// down a corridor whose walls stand 2 m either side, scanned by the default preset's 360 beams
// to 3.5 m. With Storage::kDense every page of the grid and of the inserter's stamps is touched
// up front: the plain arrays the grid was before it was allocated on first touch.
#ifndef ODOLAB_TOOLS_BENCH_SPARSE_RUN_H_
#define ODOLAB_TOOLS_BENCH_SPARSE_RUN_H_

#include "mapper/zero_pages.h"

namespace odolab::tools {

struct SparseRunBytes {
  double resident = 0.0;      // the pages the grid and the inserter's stamps hold when done
  double observed = 0.0;      // the log-odds and stamp bytes of the cells the run observed
  double plain_arrays = 0.0;  // log-odds and stamps as plain arrays of every cell
  double rss_growth = 0.0;    // this process's resident growth over the run
  int scans = 0;
};

SparseRunBytes RunSparseGrid(double side_m, mapper::Storage storage);

}  // namespace odolab::tools

#endif  // ODOLAB_TOOLS_BENCH_SPARSE_RUN_H_
