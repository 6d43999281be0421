#pragma once
// The one loop of every camera pass (an image's passes, its pilot, the bidirectional
// receivers'): the rows in blocks of kRowsPerBlock, a block's rows traced in parallel, each into
// a RowTally of its own (its visibility points, …), then handed on in row order before the next
// block starts, so what is kept does not depend on the threads and a block bounds the memory.
#include <tbb/parallel_for.h>

#include <algorithm>
#include <type_traits>
#include <vector>

#include "lampyris/trace/path/embree_scene.h"

namespace lampyris {

constexpr int kRowsPerBlock = 8;

// traceRow(int row, RowTally&) on any thread; takeRow(RowTally&) in row order, and when it
// returns a bool, false ends the loop after this block (a probe that has seen enough). Returns
// the rays the rows cast.
template <typename RowTally, typename TraceRow, typename TakeRow>
long traceRowBlocks(int height, TraceRow&& traceRow, TakeRow&& takeRow) {
  long rays = 0;
  bool more = true;
  for (int first = 0; first < height && more; first += kRowsPerBlock) {
    const int rows = std::min(kRowsPerBlock, height - first);
    std::vector<RowTally> tallies(static_cast<size_t>(rows));
    std::vector<long> rowRays(static_cast<size_t>(rows), 0);
    tbb::parallel_for(0, rows, [&](int r) {
      const long before = EmbreeScene::raysCastOnThisThread();
      traceRow(first + r, tallies[size_t(r)]);
      rowRays[size_t(r)] = EmbreeScene::raysCastOnThisThread() - before;
    });
    for (size_t r = 0; r < tallies.size(); ++r) {
      rays += rowRays[r];
      if constexpr (std::is_same_v<decltype(takeRow(tallies[r])), bool>)
        more = takeRow(tallies[r]) && more;
      else
        takeRow(tallies[r]);
    }
  }
  return rays;
}

}  // namespace lampyris
